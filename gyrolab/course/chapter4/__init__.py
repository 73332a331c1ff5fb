"""Chapter 4: gyroscopic sensing elements — natural frequencies, drifts and errors; tasks 4.1–4.20.

The chapter template (as every chapter of :mod:`gyrolab.course`):

* :mod:`.formulas` — the formulas (4.1)–(4.22) of section 4.1, with units, domains and conditions;
* :mod:`.tasks` — tasks 4.1–4.18, each made from its variant table, and the "how does it change" tasks as
  symbolic ratios;
* :mod:`.derivations` — the exact gyropendulum frequencies, (4.13), and the starred tasks 4.19*, 4.20*;
* :mod:`.errata` — the chapter's text errata and their proofs.

This module is the chapter's manifest: :data:`TASKS`, :data:`FORMULAS`, :data:`DERIVED_FORMULAS` and :data:`PROOFS`.

Examples
--------
>>> [t.id for t in TASKS][:3], len(TASKS)
(['4.1', '4.2', '4.3'], 18)
>>> sorted(PROOFS)
['T-4.13', 'T-4.21', 'T-4.4-J2']
>>> [f.symbol for derive in DERIVED_FORMULAS for f in derive()]
['omega_1', 'omega_2']
"""

from __future__ import annotations

from gyrolab.course.chapter4 import derivations, errata, formulas, tasks

__all__ = ["TASKS", "FORMULAS", "DERIVED_FORMULAS", "PROOFS"]

#: The chapter's tasks in the book's order.
TASKS = tasks.TASKS
#: The chapter's formulas: section 4.1's list (with chapter 2's spin rate, angular momentum and (4.1) = (2.18)), the
#: printed forms kept beside the corrected ones, and the helpers of task 4.9.
FORMULAS = (
    *formulas.FORMULAS,
    formulas.gimbal_J2_printed,
    formulas.rate_gyro_vibration_error_printed,
    formulas.schuler_frequency_from_density_printed,
    tasks.overload_x,
    tasks.overload_z,
    tasks.drift_rate_magnitude,
)
#: Functions without arguments that derive further formulas (seconds each: called when the formula index is built):
#: the exact frequencies of the gyropendulum.
DERIVED_FORMULAS = (derivations.exact_gyropendulum_frequencies,)
#: The chapter's text errata: erratum id → the function that proves it.
PROOFS = dict(errata.PROOFS)
