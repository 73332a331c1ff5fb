"""Tasks 2.1–2.2 (rotation kinematics) as tasks of the spine, and their renderings.

A variant is a row of Table 2.2 (the three rotation axes).  The solution carries
symbolic results (``Solution.symbolic``): the DCM by both methods and the angular
velocity projections; the views typeset them.

Examples
--------
>>> from gyrolab import get_task
>>> s = get_task("2.1").solve("3")
>>> s.symbolic["sequence"].label
'1-2-1'
>>> s.labels["methods_agree"], s.labels["orthogonal"]
('так', 'так')
"""
from __future__ import annotations

from functools import lru_cache, partial

import sympy as sp

from .cache import disk_cached
from .rotations import (
    AXIS_NAMES,
    FRAME_NAMES,
    GIMBAL,
    GIMBAL_AXIS_NAMES,
    SEQUENCES_TABLE_2_2,
    SEQUENCES_TABLE_2_3,
    RotationSequence,
    SphericalPicture,
    is_orthogonal,
    matrix_trig_zero,
    trig_zeros,
)
from .display import CachedView
from .task import Quantity, Solution, Task, symbolic_solver

__all__ = ["TASKS", "DcmView", "AngularVelocityView", "GimbalRatesView", "MatrixComparison", "sequence_latex", "dcm_table_latex"]

_VERTICAL = {"1": "ξ", "2": "η", "3": "ζ"}


#: Task 2.3 names the vehicle's angles ψ, ϑ, φ (heading, pitch, roll in the book's order).
VEHICLE_ANGLES = tuple(sp.symbols("psi vartheta varphi"))
_TABLES = {"2.1": SEQUENCES_TABLE_2_2, "2.2": SEQUENCES_TABLE_2_2, "2.3": SEQUENCES_TABLE_2_3, "2.4": SEQUENCES_TABLE_2_3}


@lru_cache(maxsize=None)
def _sequence(variant: str, task_id: str = "2.1") -> RotationSequence:
    angles = VEHICLE_ANGLES if task_id in ("2.3", "2.4") else None
    return RotationSequence.from_names(*_TABLES[task_id][int(variant)], angles=angles)


#: Frame letters of the gimbal chain: base (c), outer gimbal (2), inner gimbal (1), rotor (r).
GIMBAL_FRAMES = ("c", "2", "1", "r")


def sequence_latex(seq: RotationSequence, names=AXIS_NAMES, frames=FRAME_NAMES) -> str:
    """The book's arrow notation: S →(α, ξ) T →(β, ζ₁) K →(γ, η₂) P."""
    parts = [frames[0]]
    for k, (axis, angle) in enumerate(zip(seq.axes, seq.angles)):
        parts.append(rf"\xrightarrow[{names[k][axis - 1]}]{{{sp.latex(angle)}}} {frames[k + 1]}")
    return " ".join(parts)


def dcm_table_latex(A: sp.Matrix, rows: int = 0, cols: int = 3, names=AXIS_NAMES, frames=FRAME_NAMES) -> str:
    """A DCM as the book's table: the rows labelled by the axes of frame ``rows``, the columns by ``cols``."""
    head = " & ".join(names[cols])
    body = r" \\ ".join(names[rows][i] + " & " + " & ".join(sp.latex(A[i, j]) for j in range(3)) for i in range(3))
    return rf"\begin{{array}}{{c|ccc}} A^{{{frames[rows]}{frames[cols]}}} & {head} \\ \hline {body} \end{{array}}"


@disk_cached  # in memory, Task.solve keeps each variant's solution
def _solve_dcm(task_id: str, variant: str) -> Solution:
    seq = _sequence(variant, task_id)
    agree = matrix_trig_zero(seq.dcm - seq.dcm_spherical)
    orthogonal = is_orthogonal(seq.dcm)
    return Solution(
        task_id, variant, (), (), {},
        {"methods_agree": "так" if agree else "ні", "orthogonal": "так" if orthogonal else "ні"},
        {"sequence": seq, "dcm": seq.dcm, "dcm_spherical": seq.dcm_spherical, "picture": SphericalPicture(seq)},
    )


@disk_cached  # in memory, Task.solve keeps each variant's solution
def _solve_angular_velocity(task_id: str, variant: str) -> Solution:
    seq = _sequence(variant, task_id)
    frames = (0, 2, 3) if task_id == "2.2" else (0, 3)
    return Solution(
        task_id, variant, (), (), {}, {},
        {"sequence": seq, "omega": {frame: seq.angular_velocity(frame) for frame in frames}},
    )


def _labels(table) -> dict:
    return {str(v): f"{v}: {a} → {b} → {c}" for v, (a, b, c) in table.items()}


class DcmView(CachedView):
    """Task 2.1 for one sequence: the elementary matrices, their product, and the spherical method element by element."""

    def _markdown(self) -> str:
        seq = self.solution.symbolic["sequence"]
        picture = self.solution.symbolic["picture"]
        A = self.solution.symbolic["dcm"]
        names = self.solution.symbolic.get("names", AXIS_NAMES)
        frames = self.solution.symbolic.get("frames", FRAME_NAMES)
        lines = [
            f"**Задача {self.solution.task_id}, варіант {self.solution.variant}: послідовність {seq.label}**",
            "",
            f"$$ {sequence_latex(seq, names, frames)} $$",
            "",
        ]
        lines += ["*Матричний спосіб* (2.9): матриці окремих поворотів і їх добуток", ""]
        for k, E in enumerate(seq.frame_dcms()):
            lines.append(f"$$ {dcm_table_latex(E, k, k + 1, names, frames)} $$")
        lines += ["", f"$$ {dcm_table_latex(A, names=names, frames=frames)} $$", ""]
        lines += ["*Спосіб сферичного трикутника* (2.10): кожен косинус окремо", ""]
        for i in range(3):
            for j in range(3):
                lines.append(f"- ${picture.explain_text((0, i + 1), (3, j + 1))}$")
        lines += [
            "",
            f"Обидва способи дають ту саму матрицю: **{self.solution.labels['methods_agree']}**. "
            f"Умови ортогональності (2.6)–(2.8) $A A^T = E$, $\\det A = 1$ виконуються: **{self.solution.labels['orthogonal']}**.",
        ]
        return "\n".join(lines)

    def _text(self) -> str:
        seq = self.solution.symbolic["sequence"]
        return f"Задача {self.solution.task_id}, варіант {self.solution.variant} ({seq.label}): A_SP = {sp.sstr(self.solution.symbolic['dcm'].tolist())}"


def _dotted(expr):
    """α(t) → α and dα/dt → α̇, for display."""
    derivs = {d: sp.Symbol(rf"\dot{{{sp.latex(sp.Symbol(d.expr.func.__name__))}}}") for d in expr.atoms(sp.Derivative)}
    expr = expr.xreplace(derivs)
    funcs = {f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef)}
    return expr.xreplace(funcs)


class AngularVelocityView(CachedView):
    """Task 2.2 for one sequence: ω projected on S, on the second intermediate frame K and on P."""

    def _markdown(self) -> str:
        seq = self.solution.symbolic["sequence"]
        lines = [f"**Задача {self.solution.task_id}, варіант {self.solution.variant}: послідовність {seq.label}**", "", f"$$ {sequence_latex(seq)} $$", ""]
        for frame, omega in self.solution.symbolic["omega"].items():
            names = AXIS_NAMES[frame]
            comps = r" \\ ".join(rf"\omega_{{{names[i]}}} &= {sp.latex(_dotted(omega[i]))}" for i in range(3))
            lines += [f"На осі системи {FRAME_NAMES[frame]}:", "", rf"$$ \begin{{aligned}} {comps} \end{{aligned}} $$", ""]
        return "\n".join(lines)

    def _text(self) -> str:
        om = self.solution.symbolic["omega"]
        return f"Задача {self.solution.task_id}, варіант {self.solution.variant}: ω_P = {sp.sstr(list(om[3]))}"


_VERTICAL_C = {"1": "x_c", "2": "y_c", "3": "z_c"}


@disk_cached  # in memory, Task.solve keeps each variant's solution
def _solve_gimbal_dcm(variant: str) -> Solution:
    seq = GIMBAL
    return Solution(
        "2.5", variant, (), (), {},
        {
            "methods_agree": "так" if matrix_trig_zero(seq.dcm - seq.dcm_spherical) else "ні",
            "orthogonal": "так" if is_orthogonal(seq.dcm) else "ні",
            "vertical": _VERTICAL_C[variant],
        },
        {
            "sequence": seq, "dcm": seq.dcm, "dcm_spherical": seq.dcm_spherical,
            "picture": SphericalPicture(seq, GIMBAL_AXIS_NAMES), "names": GIMBAL_AXIS_NAMES, "frames": GIMBAL_FRAMES,
            "vertical": int(variant),
        },
    )


@disk_cached  # in memory, Task.solve keeps each variant's solution
def _solve_gimbal_rates(variant: str) -> Solution:
    seq = GIMBAL
    rates = {
        "зовнішньої рамки на її осі": (seq.angular_velocity(1, of=1), 1),
        "внутрішньої рамки на її осі": (seq.angular_velocity(2, of=2), 2),
        "ротора на осі внутрішньої рамки": (seq.angular_velocity(2, of=3), 2),
    }
    return Solution("2.6", variant, (), (), {}, {}, {"sequence": seq, "rates": rates})


class GimbalRatesView(CachedView):
    """Task 2.6: the angular velocities of the outer gimbal, the inner gimbal and the rotor."""

    def _markdown(self) -> str:
        lines = [
            "**Задача 2.6: кутові швидкості в кардановому підвісі** (основа нерухома)",
            "",
            f"$$ {sequence_latex(GIMBAL, GIMBAL_AXIS_NAMES, GIMBAL_FRAMES)} $$",
            "",
        ]
        for title, (omega, frame) in self.solution.symbolic["rates"].items():
            names = GIMBAL_AXIS_NAMES[frame]
            comps = r" \\ ".join(rf"\omega_{{{names[i]}}} &= {sp.latex(_dotted(omega[i]))}" for i in range(3))
            lines += [f"Кутова швидкість {title}:", "", rf"$$ \begin{{aligned}} {comps} \end{{aligned}} $$", ""]
        return "\n".join(lines)

    def _text(self) -> str:
        return "; ".join(f"{t}: {sp.sstr(list(w))}" for t, (w, _) in self.solution.symbolic["rates"].items())


def _gimbal_task(task_id: str, title_uk: str, solver, quantities) -> Task:
    """Tasks 2.5–2.6: the variants are the vertical axis of the base (the table after task 2.5)."""
    return Task(
        id=task_id, title_uk=title_uk, variants=tuple(_VERTICAL_C),
        variant_labels={v: f"{v}: вертикально {n}" for v, n in _VERTICAL_C.items()}, solver=symbolic_solver(task_id, solver),
        quantities=quantities,
    )


def _kinematics_task(task_id: str, title_uk: str, solver, quantities) -> Task:
    table = _TABLES[task_id]
    return Task(
        id=task_id,
        title_uk=title_uk,
        variants=tuple(str(v) for v in table),
        variant_labels=_labels(table),
        solver=symbolic_solver(task_id, partial(solver, task_id)),
        quantities=quantities,
    )


_DCM_CHECKS = (Quantity("methods_agree", "два способи збігаються", ""), Quantity("orthogonal", "ортогональність", ""))

TASKS = (
    _kinematics_task("2.1", "Матриця напрямних косинусів двома способами", _solve_dcm, _DCM_CHECKS),
    _kinematics_task("2.2", "Проєкції кутової швидкості", _solve_angular_velocity, ()),
    _kinematics_task("2.3", "Орієнтація рухомого об'єкта", _solve_dcm, _DCM_CHECKS),
    _kinematics_task("2.4", "Кутова швидкість рухомого об'єкта", _solve_angular_velocity, ()),
    _gimbal_task("2.5", "Гіроскоп у кардановому підвісі: матриця ротор–основа", _solve_gimbal_dcm, _DCM_CHECKS),
    _gimbal_task("2.6", "Гіроскоп у кардановому підвісі: кутові швидкості рамок і ротора", _solve_gimbal_rates, ()),
)


class MatrixComparison:
    """Our DCM beside a printed one, with the elements that differ marked.

    >>> from gyrolab.rotations import KRYLOV
    >>> from gyrolab.chapter2 import book_krylov_matrix
    >>> MatrixComparison("Крилов", KRYLOV.dcm, book_krylov_matrix(), "(2.20)").differing
    [(1, 2), (2, 1), (2, 2), (3, 1), (3, 2)]
    """

    def __init__(self, title: str, ours: sp.Matrix, printed: sp.Matrix, printed_label: str):
        self.title, self.ours, self.printed, self.printed_label = title, ours, printed, printed_label
        self.differing = [(i // 3 + 1, i % 3 + 1) for i, zero in enumerate(trig_zeros(ours - printed)) if not zero]

    def _repr_markdown_(self) -> str:
        verdict = (
            "збігаються" if not self.differing else "різняться в елементах " + ", ".join(f"$a_{{{i}{j}}}$" for i, j in self.differing)
        )
        return "\n".join(
            [
                f"**{self.title}**: наша матриця і надрукована {self.printed_label} {verdict}.",
                "",
                f"$$ {dcm_table_latex(self.ours)} $$",
                "",
                f"$$ {dcm_table_latex(self.printed).replace('A^{SP}', 'A^{SP}_{' + self.printed_label + '}')} $$",
            ]
        )

    def __repr__(self) -> str:
        return f"{self.title}: differing elements {self.differing}"
