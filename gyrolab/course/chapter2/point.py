"""Task 2.7: velocity and acceleration of a point that moves in a rotating body (practicum 2.1.4, 2.3.2).

A variant is a row of table 2.5 (``data/tasks_2_7.csv``): the point's coordinates in the body frame as
functions of time and the axis of the body's constant angular velocity.  The solution is found by the rule
(2.11) with its relative, transport and Coriolis parts; :func:`methods_agree` checks it against the fixed-frame
method of section 2.3.2 (both from :mod:`gyrolab.mechanics.kinematics`).

Examples
--------
>>> from gyrolab import get_task
>>> s = get_task("2.7").solve("1")
>>> s.symbolic["velocity"].T
Matrix([[2*a*t + v, 0, -a*omega*t**2 - omega*t*v]])
>>> methods_agree("1"), s.labels["parts_add_up"]
(True, 'так')
"""
from __future__ import annotations

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.tables import read_table
from gyrolab.core.task import Solution, Task, symbolic_solver
from gyrolab.mechanics.kinematics import by_differentiation_rule, by_fixed_frame, omega, t
from gyrolab.mechanics.rotations import matrix_trig_zero

__all__ = ["methods_agree", "TASKS", "SYMBOLS"]

a, v, b, lam = sp.symbols("a v b lambda")
#: The symbols of Table 2.5 (``lam`` in the data file is λ).
SYMBOLS = {"t": t, "a": a, "v": v, "b": b, "lam": lam, "omega": omega}


def _position(row) -> sp.Matrix:
    return sp.Matrix([sp.sympify(row[c], locals=SYMBOLS) for c in ("x", "y", "z")])


@disk_cached
def _solve(variant: str) -> Solution:
    row = read_table("tasks_2_7.csv").row("variant", variant)
    r = _position(row)
    rule = by_differentiation_rule(r, row["omega_axis"])
    split = matrix_trig_zero(rule["acceleration"] - rule["w_rel"] - rule["w_tr"] - rule["w_cor"])
    return Solution("2.7", variant, (), (), {}, {"parts_add_up": "так" if split else "ні"}, {"r": r, "axis": row["omega_axis"], **rule})


@disk_cached
def methods_agree(variant: str) -> bool:
    """The second method (fixed frame, 2.3.2) gives the same velocity and acceleration as the rule (2.11).

    Computed on demand (the picker's variant, and every variant in the tests), not for every listing.
    """
    s = _solve(variant)
    brute = by_fixed_frame(s.symbolic["r"], s.symbolic["axis"])
    return matrix_trig_zero(s.symbolic["velocity"] - brute["velocity"]) and matrix_trig_zero(
        s.symbolic["acceleration"] - brute["acceleration"]
    )


TASKS = (
    Task(
        id="2.7",
        title_uk="Швидкість і прискорення точки в обертовому тілі",
        variants=tuple(read_table("tasks_2_7.csv").column("variant")),
        variant_labels={r["variant"]: f"варіант {r['variant']}" for r in read_table("tasks_2_7.csv").rows},
        solver=symbolic_solver("2.7", _solve),
        quantities=(),
    ),
)
