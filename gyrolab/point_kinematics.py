"""Velocity and acceleration of a point that moves in a rotating body (practicum 2.1.4, 2.3.2; task 2.7).

Two independent methods, as the book shows them:

1. the rule of differentiating a vector given in a moving frame (2.11)/(2.12):
   v = d̃r/dt + ω × r, w = d̃v/dt + ω × v, split into the relative, transport and Coriolis parts;
2. brute force (2.3.2): a fixed frame that coincides with the body frame at t = 0, the point's
   fixed-frame coordinates R_S = A(t)·R_P, differentiated twice and projected back on the body axes.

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

from functools import lru_cache

import sympy as sp

from .cache import disk_cached
from .display import CachedView
from .rotations import elementary_dcm, matrix_trig_zero, parse_axis
from .tables import read_table
from .task import Solution, Task, symbolic_solver

__all__ = ["by_differentiation_rule", "by_fixed_frame", "methods_agree", "TASKS", "PointKinematicsView", "PointKinematicsTable", "SYMBOLS"]

t, a, v, b, lam, omega = sp.symbols("t a v b lambda omega")
#: The symbols of Table 2.5 (``lam`` in the data file is λ).
SYMBOLS = {"t": t, "a": a, "v": v, "b": b, "lam": lam, "omega": omega}


def _omega_vector(axis) -> sp.Matrix:
    w = sp.zeros(3, 1)
    w[parse_axis(axis) - 1] = omega
    return w


def by_differentiation_rule(r: sp.Matrix, axis) -> dict:
    """Method 1: (2.11) applied to r and then to v; returns every part separately."""
    w = _omega_vector(axis)
    r_dot, r_ddot = r.diff(t), r.diff(t, 2)
    parts = {
        "v_rel": r_dot,
        "v_tr": w.cross(r),
        "w_rel": r_ddot,
        "w_tr": w.cross(w.cross(r)),
        "w_cor": 2 * w.cross(r_dot),
    }
    velocity = parts["v_rel"] + parts["v_tr"]
    acceleration = velocity.diff(t) + w.cross(velocity)
    return {"velocity": velocity.applyfunc(sp.expand), "acceleration": acceleration.applyfunc(sp.expand), **parts}


def by_fixed_frame(r: sp.Matrix, axis) -> dict:
    """Method 2: R_S = A(t) R_P with A(t) the rotation by ωt about ``axis``; differentiate, project back."""
    A = elementary_dcm(parse_axis(axis), omega * t)
    R_S = A * r
    return {
        "velocity": (A.T * R_S.diff(t)).applyfunc(sp.expand),
        "acceleration": (A.T * R_S.diff(t, 2)).applyfunc(sp.expand),
    }


def _position(row) -> sp.Matrix:
    return sp.Matrix([sp.sympify(row[c], locals=SYMBOLS) for c in ("x", "y", "z")])


@lru_cache(maxsize=None)
@disk_cached
def _solve(variant: str) -> Solution:
    row = read_table("tasks_2_7.csv").row("variant", variant)
    r = _position(row)
    rule = by_differentiation_rule(r, row["omega_axis"])
    split = matrix_trig_zero(rule["acceleration"] - rule["w_rel"] - rule["w_tr"] - rule["w_cor"])
    return Solution("2.7", variant, (), (), {}, {"parts_add_up": "так" if split else "ні"}, {"r": r, "axis": row["omega_axis"], **rule})


@lru_cache(maxsize=None)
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


class PointKinematicsTable(CachedView):
    """All variants of task 2.7: r, v and w in the body axes (the rule (2.11)); the static book's listing."""

    def __init__(self, task):
        super().__init__(task, None)

    @property
    def solutions(self) -> list:
        return [self.task.solve(v) for v in self.task.variants]

    def _markdown(self) -> str:
        vec = lambda m: ",\\ ".join(sp.latex(e) for e in m)  # noqa: E731
        lines = ["| варіант | $\\boldsymbol\\omega$ | $\\mathbf r$ | $\\mathbf v$ | $\\mathbf w$ |", "|---|---|---|---|---|"]
        for s in self.solutions:
            sym = s.symbolic
            lines.append(
                f"| {s.variant} | $\\omega\\,\\mathbf{{{sym['axis']}}}^0$ | $({vec(sym['r'])})$ | $({vec(sym['velocity'])})$ | $({vec(sym['acceleration'])})$ |"
            )
        return "\n".join(lines)

    def _text(self) -> str:
        return "\n".join(f"{s.variant}: v = {sp.sstr(list(s.symbolic['velocity']))}" for s in self.solutions)


class PointKinematicsView(CachedView):
    """Task 2.7 for one variant: the point's motion, the formulas, and the projections with their parts."""

    def _markdown(self) -> str:
        s = self.solution.symbolic
        vec = lambda m: r"\begin{pmatrix}" + r" \\ ".join(sp.latex(sp.factor(e)) for e in m) + r"\end{pmatrix}"  # noqa: E731
        lines = [
            f"**Задача 2.7, варіант {self.solution.variant}**: "
            f"$\\mathbf r = {vec(s['r'])}$, $\\boldsymbol\\omega = \\omega\\,\\mathbf{{{s['axis']}}}^0$ (стала)",
            "",
            r"$$ \mathbf v = \underbrace{\tfrac{\tilde d\mathbf r}{dt}}_{\text{відносна}} + \underbrace{\boldsymbol\omega\times\mathbf r}_{\text{переносна}} = "
            + vec(s["v_rel"]) + " + " + vec(s["v_tr"]) + " = " + vec(s["velocity"]) + " $$",
            "",
            r"$$ \mathbf w = \underbrace{\tfrac{\tilde d^2\mathbf r}{dt^2}}_{\text{відносне}} + \underbrace{\boldsymbol\omega\times(\boldsymbol\omega\times\mathbf r)}_{\text{переносне}} + \underbrace{2\boldsymbol\omega\times\tfrac{\tilde d\mathbf r}{dt}}_{\text{коріолісове}} = "
            + vec(s["acceleration"]) + " $$",
            "",
            f"Той самий результат прямим диференціюванням у нерухомій системі (п. 2.3.2): **{'так' if methods_agree(self.solution.variant) else 'ні'}**; "
            f"три частини прискорення в сумі дають повне: **{self.solution.labels['parts_add_up']}**.",
        ]
        return "\n".join(lines)

    def _text(self) -> str:
        s = self.solution.symbolic
        return f"Задача 2.7, варіант {self.solution.variant}: v = {sp.sstr(list(s['velocity']))}, w = {sp.sstr(list(s['acceleration']))}"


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
