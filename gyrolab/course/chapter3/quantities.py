"""Tasks 3.1–3.3: momentum, angular momentum and energies of the practicum's bodies on their frame chains.

3.1 — a balanced symmetric body on the last frame of a sequence of table 2.2; 3.2 — the same body with its
centre of mass at ``l`` along the figure axis from the fixed suspension point (and the potential energy for
each vertical axis of table 2.1); 3.3 — the gimbal gyroscope.  The quantities come from
:class:`~gyrolab.mechanics.bodies.BodySystem`; each variant's :class:`~gyrolab.core.task.Solution` holds them
as symbolic results.

Examples
--------
>>> from gyrolab.mechanics.bodies import dotted
>>> r = task_3_1(3)
>>> r["Q"][0].T, dotted(r["K"][3]).T
(Matrix([[0, 0, 0]]), Matrix([[J*(\\dot{\\alpha}*cos(beta) + \\dot{\\gamma}), J_e*(\\dot{\\alpha}*sin(beta)*sin(gamma) + \\dot{\\beta}*cos(gamma)), J_e*(\\dot{\\alpha}*sin(beta)*cos(gamma) - \\dot{\\beta}*sin(gamma))]]))
"""
from __future__ import annotations

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.task import Solution
from gyrolab.course.chapter2.rotations import table_sequence
from gyrolab.mechanics.bodies import collect_by_first_atom
from gyrolab.mechanics.models import J_AXIAL, J_E, MASS, OFFSET, gimbal_gyroscope, symmetric_top

__all__ = ["task_3_1", "task_3_2", "task_3_3", "solve_bodies"]


def task_3_1(variant) -> dict:
    """Task 3.1: balanced symmetric body on the final frame of sequence ``variant`` of table 2.2.

    Returns the momentum (zero: the centre of mass is the fixed point), the angular momentum projected on
    the final axes xyz (P), the companion axes ξ₂η₂ζ₂ (K) and the fixed axes ξηζ (S), and T through the
    generalized coordinates and velocities.
    """
    system = symmetric_top(table_sequence(variant))
    frames = (3, 2, 0)
    return {
        "system": system,
        "Q": {f: system.momentum(frame=f) for f in frames},
        "K": {f: _factored(system.angular_momentum(frame=f)) for f in frames},
        "T": system.kinetic_energy(),
    }


def _factored(vector: sp.Matrix) -> sp.Matrix:
    """Each projection with its inertia factored out where that shortens it (J_e(…) instead of J_e… + J_e…).

    ``sympy.collect(e, [J_e, J, m])`` on the terms of a tidied projection, without its pattern matching (tests
    compare the two for every variant of tasks 3.1–3.3): sums inside a term are left as they are, as collect
    leaves them here — tidy has already taken their common factors out."""
    return vector.applyfunc(lambda e: collect_by_first_atom(e, [J_E, J_AXIAL, MASS], lambda c: c) if e != 0 else e)


def task_3_2(variant, vertical=1, up=True) -> dict:
    """Task 3.2: the same body with its centre of mass at ``l`` along the figure axis from the fixed suspension point.

    Q and K (about the suspension point) on the fixed (S) and companion (K) axes, T and Π; ``vertical`` is the
    variant of table 2.1 (1 = ξ, 2 = η, 3 = ζ).  The moments about the suspension point are J'_e = J_e + m l²
    (the axial one is unchanged).
    """
    system = symmetric_top(table_sequence(variant), offset=OFFSET, vertical=vertical, up=up)
    frames = (0, 2)
    return {
        "system": system,
        "Q": {f: system.momentum(frame=f) for f in frames},
        "K": {f: _factored(system.angular_momentum(frame=f)) for f in frames},
        "T": system.kinetic_energy(),
        "Pi": system.potential_energy(),
        "inertia_about_pole": system.bodies[0].inertia_about_pole,
    }


def task_3_3() -> dict:
    """Task 3.3: K₂ of the outer gimbal on its axes, K₁ of the inner gimbal on its axes, K of the rotor on the
    inner gimbal's axes, and the kinetic energy of the gimbal gyroscope."""
    system = gimbal_gyroscope()
    outer, inner, rotor = system.bodies
    return {
        "system": system,
        "K2": system.angular_momentum(outer, 1),
        "K1": system.angular_momentum(inner, 2),
        "K": _factored(system.angular_momentum(rotor, 2)),
        "T": system.kinetic_energy(),
    }


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_bodies(task_id: str, variant: str) -> Solution:
    if task_id == "3.1":
        r = task_3_1(int(variant))
        symbolic = {"sequence": r["system"].chain, "Q": r["Q"], "K": r["K"], "T": r["T"]}
    elif task_id == "3.2":
        r = task_3_2(int(variant), vertical=1)
        chain = r["system"].chain
        # Π for the other vertical axes of table 2.1: only the potential energy changes
        potential = {v: symmetric_top(chain, offset=OFFSET, vertical=v, up=True).potential_energy() for v in (2, 3)}
        symbolic = {
            "sequence": chain, "Q": r["Q"], "K": r["K"], "T": r["T"],
            "Pi": {1: r["Pi"], **potential}, "inertia_about_pole": r["inertia_about_pole"],
        }
    else:
        r = task_3_3()
        symbolic = {"sequence": r["system"].chain, "K": {"outer": r["K2"], "inner": r["K1"], "rotor": r["K"]}, "T": r["T"]}
    return Solution(task_id, variant, (), (), {}, {}, symbolic)
