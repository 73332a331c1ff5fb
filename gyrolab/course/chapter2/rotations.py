"""Tasks 2.1–2.6: orientation of a rigid body — the direction cosine matrix two ways and the angular velocity.

A variant of tasks 2.1–2.2 is a row of table 2.2 (three rotation axes, ``data/tasks_2_1.csv``), of tasks 2.3–2.4
a row of table 2.3 (``data/tasks_2_3.csv``); tasks 2.5–2.6 are the gimbal gyroscope, whose variants are the
vertical axis of the base.  The solution carries symbolic results (``Solution.symbolic``): the DCM by the
matrix product (2.9) and by the spherical law of cosines (2.10), the angular velocity projections; the views
(:mod:`gyrolab.present.kinematics_views`) typeset them.  The practicum's printed matrices (2.19) and (2.20) of
section 2.3 are kept as printed: :func:`book_euler_matrix`, :func:`book_krylov_matrix`.

Examples
--------
>>> from gyrolab import get_task
>>> s = get_task("2.1").solve("3")
>>> s.symbolic["sequence"].label
'1-2-1'
>>> s.labels["methods_agree"], s.labels["orthogonal"]
('так', 'так')
>>> SEQUENCES_TABLE_2_2[3]
('ξ', 'η1', 'ξ2')
"""
from __future__ import annotations

import re
from functools import lru_cache, partial

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.notation.tex import plain_text, subscript
from gyrolab.core.tables import read_table
from gyrolab.core.task import Quantity, Solution, Task, symbolic_solver
from gyrolab.mechanics.rotations import (
    EULER,
    GIMBAL,
    GIMBAL_AXIS_NAMES,
    KRYLOV,
    RotationSequence,
    SphericalPicture,
    is_orthogonal,
    matrix_trig_zero,
)

__all__ = ["TASKS", "sequence_labels", "former_sequence_labels", "SEQUENCES_TABLE_2_2", "SEQUENCES_TABLE_2_3", "VEHICLE_ANGLES", "GIMBAL_FRAMES", "table_sequence",
           "book_euler_matrix", "book_krylov_matrix"]


def _sequences(filename: str) -> dict:
    """A table of rotation sequences: variant number → the three axes as printed (``("ξ", "ζ1", "η2")``)."""
    return {int(row["variant"]): (row["first"], row["second"], row["third"]) for row in read_table(filename).rows}


#: Table 2.2 (task 2.1): variant number → the three rotation axes, as printed (ξ, ζ1, η2 …).
SEQUENCES_TABLE_2_2 = _sequences("tasks_2_1.csv")
#: Table 2.3 (task 2.3): the vehicle's sequences (all three axes different).
SEQUENCES_TABLE_2_3 = _sequences("tasks_2_3.csv")


def table_sequence(variant) -> RotationSequence:
    """The sequence of a variant of table 2.2 (task 2.1), angles α, β, γ.

    >>> table_sequence(3).label
    '1-2-1'
    >>> table_sequence(13)
    Traceback (most recent call last):
    ...
    ValueError: table 2.2 has variants 1–12, got 13
    """
    try:
        names = SEQUENCES_TABLE_2_2[int(variant)]
    except (KeyError, ValueError, TypeError):
        raise ValueError(f"table 2.2 has variants 1–12, got {variant!r}") from None
    return RotationSequence.from_names(*names)


#: Task 2.3 names the vehicle's angles ψ, ϑ, φ (heading, pitch, roll in the book's order).
VEHICLE_ANGLES = tuple(sp.symbols("psi vartheta varphi"))
_TABLES = {"2.1": SEQUENCES_TABLE_2_2, "2.2": SEQUENCES_TABLE_2_2, "2.3": SEQUENCES_TABLE_2_3, "2.4": SEQUENCES_TABLE_2_3}


@lru_cache(maxsize=None)
def _sequence(variant: str, task_id: str = "2.1") -> RotationSequence:
    angles = VEHICLE_ANGLES if task_id in ("2.3", "2.4") else None
    return RotationSequence.from_names(*_TABLES[task_id][int(variant)], angles=angles)


#: Frame letters of the gimbal chain: base (c), outer gimbal (2), inner gimbal (1), rotor (r).
GIMBAL_FRAMES = ("c", "2", "1", "r")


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


def sequence_labels(table) -> dict:
    """The Ukrainian labels of a sequence table's variants, the axes with their subscripts: ``"1: ξ → ζ₁ → η₂"``.

    >>> sequence_labels({1: ("ξ", "ζ1", "η2")})
    {'1': '1: ξ → ζ₁ → η₂'}
    """
    axis = lambda name: re.sub(r"(?<=\D)(\d+)$", lambda m: subscript(m.group(1)), name)  # noqa: E731
    return {str(v): f"{v}: {' → '.join(axis(n) for n in names)}" for v, names in table.items()}


def former_sequence_labels(table) -> dict:
    """The labels the variants were shown under before (plain digits, ``"1: ξ → ζ1 → η2"``) → variant id."""
    return {f"{v}: {a} → {b} → {c}": str(v) for v, (a, b, c) in table.items()}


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


def _gimbal_task(task_id: str, title_uk: str, solver, quantities) -> Task:
    """Tasks 2.5–2.6: the variants are the vertical axis of the base (the table after task 2.5)."""
    return Task(
        id=task_id, title_uk=title_uk, variants=tuple(_VERTICAL_C),
        variant_labels={v: f"{v}: вертикальна вісь {plain_text(f'${n}$')}" for v, n in _VERTICAL_C.items()},
        former_labels={f"{v}: вертикально {n}": v for v, n in _VERTICAL_C.items()}, solver=symbolic_solver(task_id, solver),
        quantities=quantities,
    )


def _kinematics_task(task_id: str, title_uk: str, solver, quantities) -> Task:
    table = _TABLES[task_id]
    return Task(
        id=task_id,
        title_uk=title_uk,
        variants=tuple(str(v) for v in table),
        variant_labels=sequence_labels(table),
        former_labels=former_sequence_labels(table),
        solver=symbolic_solver(task_id, partial(solver, task_id)),
        quantities=quantities,
    )


_DCM_CHECKS = (Quantity("methods_agree", "обидва способи дають ту саму матрицю", ""), Quantity("orthogonal", "матриця ортогональна", ""))

TASKS = (
    _kinematics_task("2.1", "Матриця напрямних косинусів двома способами", _solve_dcm, _DCM_CHECKS),
    _kinematics_task("2.2", "Проєкції кутової швидкості", _solve_angular_velocity, ()),
    _kinematics_task("2.3", "Орієнтація рухомого об’єкта", _solve_dcm, _DCM_CHECKS),
    _kinematics_task("2.4", "Кутова швидкість рухомого об’єкта", _solve_angular_velocity, ()),
    _gimbal_task("2.5", "Гіроскоп у кардановому підвісі: матриця ротор–основа", _solve_gimbal_dcm, _DCM_CHECKS),
    _gimbal_task("2.6", "Гіроскоп у кардановому підвісі: кутові швидкості рамок і ротора", _solve_gimbal_rates, ()),
)


def book_krylov_matrix() -> sp.Matrix:
    """The practicum's matrix (2.20) for the Krylov angles, transcribed as printed."""
    psi, th, ph = KRYLOV.angles
    s, c = sp.sin, sp.cos
    return sp.Matrix(
        [
            [c(th) * c(ph), c(th) * s(ph), s(th)],
            [-c(psi) * s(ph) + s(psi) * c(ph) * s(th), c(psi) * c(ph) + s(psi) * s(ph) * s(th), -s(psi) * c(th)],
            [-s(psi) * s(ph) - c(psi) * c(ph) * s(th), s(psi) * c(ph) - c(psi) * s(ph) * s(th), c(psi) * c(th)],
        ]
    )


def book_euler_matrix() -> sp.Matrix:
    """The practicum's matrix (2.19) for the Euler angles, transcribed as printed."""
    psi, th, ph = EULER.angles
    s, c = sp.sin, sp.cos
    return sp.Matrix(
        [
            [c(th), s(th) * s(ph), s(th) * c(ph)],
            [s(psi) * s(th), c(psi) * c(ph) - s(psi) * s(ph) * c(th), -c(psi) * s(ph) - s(psi) * c(ph) * c(th)],
            [-c(psi) * s(th), s(psi) * c(ph) + c(psi) * s(ph) * c(th), -s(psi) * s(ph) + c(psi) * c(ph) * c(th)],
        ]
    )
