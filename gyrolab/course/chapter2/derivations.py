"""The derivations of chapter 2: the symbolic solutions of tasks 2.1–2.7 and the regression of the Moon's nodes (2.15*).

A variant of tasks 2.1–2.2 is a row of table 2.2 (three rotation axes, ``data/tasks_2_1.csv``), of tasks 2.3–2.4
a row of table 2.3 (``data/tasks_2_3.csv``); tasks 2.5–2.6 are the gimbal gyroscope, whose variants are the
vertical axis of the base.  Each solution carries symbolic results (``Solution.symbolic``): the DCM by the matrix
product (2.9) and by the spherical law of cosines (2.10), the angular velocity projections; the views
(:mod:`gyrolab.present.kinematics_views`) typeset them.  Task 2.7 is a point moving in a rotating body (table 2.5,
``data/tasks_2_7.csv``), solved by the rule (2.11) with its relative, transport and Coriolis parts;
:func:`methods_agree` checks it against the fixed-frame method of section 2.3.2 (both from
:mod:`gyrolab.mechanics.kinematics`).

Examples
--------
>>> s = solve_dcm("2.1", "3")
>>> s.symbolic["sequence"].label, s.labels["methods_agree"], s.labels["orthogonal"]
('1-2-1', 'так', 'так')
>>> SEQUENCES_TABLE_2_2[3]
('ξ', 'η1', 'ξ2')
>>> solve_point("1").symbolic["velocity"].T
Matrix([[2*a*t + v, 0, -a*omega*t**2 - omega*t*v]])
>>> methods_agree("1"), solve_point("1").labels["parts_add_up"]
(True, 'так')
"""

from __future__ import annotations

import re
from functools import lru_cache

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation
from gyrolab.core.invariants import check
from gyrolab.core.notation.tex import subscript
from gyrolab.core.tables import read_table
from gyrolab.core.task import Solution
from gyrolab.mechanics.kinematics import by_differentiation_rule, by_fixed_frame, omega, t
from gyrolab.mechanics.rotations import (
    GIMBAL,
    GIMBAL_AXIS_NAMES,
    RotationSequence,
    SphericalPicture,
    is_orthogonal,
    matrix_trig_zero,
)

__all__ = [
    "SEQUENCES_TABLE_2_2",
    "SEQUENCES_TABLE_2_3",
    "GIMBAL_FRAMES",
    "table_sequence",
    "sequence_labels",
    "former_sequence_labels",
    "methods_agree",
    "period_average",
    "derive_node_regression",
]


# --- tasks 2.1–2.6: orientation of a rigid body -------------------------------------------------------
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
_TABLES = {
    "2.1": SEQUENCES_TABLE_2_2,
    "2.2": SEQUENCES_TABLE_2_2,
    "2.3": SEQUENCES_TABLE_2_3,
    "2.4": SEQUENCES_TABLE_2_3,
}


@lru_cache(maxsize=None)
def _sequence(variant: str, task_id: str = "2.1") -> RotationSequence:
    angles = VEHICLE_ANGLES if task_id in ("2.3", "2.4") else None
    return RotationSequence.from_names(*_TABLES[task_id][int(variant)], angles=angles)


#: Frame letters of the gimbal chain: base (c), outer gimbal (2), inner gimbal (1), rotor (r).
GIMBAL_FRAMES = ("c", "2", "1", "r")


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_dcm(task_id: str, variant: str) -> Solution:
    seq = _sequence(variant, task_id)
    agree = matrix_trig_zero(seq.dcm - seq.dcm_spherical)
    orthogonal = is_orthogonal(seq.dcm)
    return Solution(
        task_id,
        variant,
        (),
        (),
        {},
        {"methods_agree": "так" if agree else "ні", "orthogonal": "так" if orthogonal else "ні"},
        {"sequence": seq, "dcm": seq.dcm, "dcm_spherical": seq.dcm_spherical, "picture": SphericalPicture(seq)},
    )


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_angular_velocity(task_id: str, variant: str) -> Solution:
    seq = _sequence(variant, task_id)
    frames = (0, 2, 3) if task_id == "2.2" else (0, 3)
    return Solution(
        task_id,
        variant,
        (),
        (),
        {},
        {},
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


VERTICAL_C = {"1": "x_c", "2": "y_c", "3": "z_c"}


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_gimbal_dcm(variant: str) -> Solution:
    seq = GIMBAL
    return Solution(
        "2.5",
        variant,
        (),
        (),
        {},
        {
            "methods_agree": "так" if matrix_trig_zero(seq.dcm - seq.dcm_spherical) else "ні",
            "orthogonal": "так" if is_orthogonal(seq.dcm) else "ні",
            "vertical": VERTICAL_C[variant],
        },
        {
            "sequence": seq,
            "dcm": seq.dcm,
            "dcm_spherical": seq.dcm_spherical,
            "picture": SphericalPicture(seq, GIMBAL_AXIS_NAMES),
            "names": GIMBAL_AXIS_NAMES,
            "frames": GIMBAL_FRAMES,
            "vertical": int(variant),
        },
    )


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_gimbal_rates(variant: str) -> Solution:
    seq = GIMBAL
    rates = {
        "зовнішньої рамки на її осі": (seq.angular_velocity(1, of=1), 1),
        "внутрішньої рамки на її осі": (seq.angular_velocity(2, of=2), 2),
        "ротора на осі внутрішньої рамки": (seq.angular_velocity(2, of=3), 2),
    }
    return Solution("2.6", variant, (), (), {}, {}, {"sequence": seq, "rates": rates})


# --- task 2.7: a point moving in a rotating body ---------------------------------------------------------
a, v, b, lam = sp.symbols("a v b lambda")
#: The symbols of Table 2.5 (``lam`` in the data file is λ).
SYMBOLS = {"t": t, "a": a, "v": v, "b": b, "lam": lam, "omega": omega}


def _position(row) -> sp.Matrix:
    return sp.Matrix([sp.sympify(row[c], locals=SYMBOLS) for c in ("x", "y", "z")])


@disk_cached
def solve_point(variant: str) -> Solution:
    row = read_table("tasks_2_7.csv").row("variant", variant)
    r = _position(row)
    rule = by_differentiation_rule(r, row["omega_axis"])
    split = matrix_trig_zero(rule["acceleration"] - rule["w_rel"] - rule["w_tr"] - rule["w_cor"])
    return Solution(
        "2.7",
        variant,
        (),
        (),
        {},
        {"parts_add_up": "так" if split else "ні"},
        {"r": r, "axis": row["omega_axis"], **rule},
    )


@disk_cached
def methods_agree(variant: str) -> bool:
    """The second method (fixed frame, 2.3.2) gives the same velocity and acceleration as the rule (2.11).

    Computed on demand (the picker's variant, and every variant in the tests), not for every listing.
    """
    s = solve_point(variant)
    brute = by_fixed_frame(s.symbolic["r"], s.symbolic["axis"])
    return matrix_trig_zero(s.symbolic["velocity"] - brute["velocity"]) and matrix_trig_zero(
        s.symbolic["acceleration"] - brute["acceleration"]
    )


# --- 2.15*: the regression of the Moon's nodes -----------------------------------------------------------
def period_average(expr, angles) -> sp.Expr:
    """Mean of a trigonometric polynomial over full periods of ``angles``: its constant harmonic.

    With z = e^{iθ} every cos θ, sin θ becomes a Laurent polynomial in z; after expanding, the
    terms free of every z are the mean (all others average to zero over a period).  Exact.

    >>> x = sp.Symbol("x")
    >>> period_average(sp.sin(x) ** 2 + 3 * sp.cos(x), (x,))
    1/2
    """
    zs = sp.symbols(f"_z0:{len(angles)}")
    mapping = {}
    for theta, z in zip(angles, zs):
        mapping[sp.cos(theta)] = (z + 1 / z) / 2
        mapping[sp.sin(theta)] = (z - 1 / z) / (2 * sp.I)
    laurent = sp.expand(sp.expand(expr).xreplace(mapping))
    mean = sum((term for term in sp.Add.make_args(laurent) if not term.has(*zs)), sp.Integer(0))
    return sp.factor(sp.expand(mean))


@disk_cached
def derive_node_regression():
    """2.15*: the Sun's tidal torque on the Moon's orbit, taken as a ring, averaged over the orbit and the year.

    Returns the derivation; its last step is the regression rate (3/4)·n_S²/n_M·cos i, checked by sympy.
    """
    u, lon, i_, r_, m_, nS, nM = sp.symbols("u lambda i r m n_S n_M", positive=True)
    # ecliptic frame; the Moon's orbit plane is tilted by i about the line of nodes (the ecliptic x axis)
    rho = r_ * sp.Matrix([sp.cos(u), sp.sin(u) * sp.cos(i_), sp.sin(u) * sp.sin(i_)])
    s_hat = sp.Matrix([sp.cos(lon), sp.sin(lon), 0])
    tidal = nS**2 * (3 * rho.dot(s_hat) * s_hat - rho)  # G M_S / R³ = n_S² (Kepler's third law)
    torque = m_ * rho.cross(tidal)
    averaged = torque.applyfunc(lambda e: period_average(e, (u, lon)))
    H_ring = m_ * r_**2 * nM
    # the averaged torque lies along the line of nodes (x) and turns the orbit's normal about the ecliptic normal
    check(
        averaged[1] == 0 and averaged[2] == 0,
        f"the averaged tidal torque should lie along the line of nodes, got {averaged}",
    )
    rate = sp.cancel(
        -averaged[0] / (H_ring * sp.sin(i_))
    )  # a quotient of monomials: cancel is exact, simplify took 0.2 s
    d = Derivation("Прецесія площини місячної орбіти (2.15*)")
    d.step(
        r"Місяць на орбіті — кільце радіуса $r$; припливна сила Сонця на одиницю маси, $GM_\odot/R^3 = n_\odot^2$",
        sp.Eq(
            sp.Symbol(r"\mathbf f"),
            sp.Symbol(r"n_\odot^2\,(3(\boldsymbol\rho\cdot\hat{\mathbf{s}})\hat{\mathbf{s}} - \boldsymbol\rho)"),
        ),
    )
    d.step(
        r"момент $\bar{\mathbf{M}}$, усереднений за обертом Місяця ($u$) і за роком ($\lambda$), в осях "
        r"екліптики (вісь $x$ — лінія вузлів)",
        averaged,
    )
    d.step(
        r"кінетичний момент кільця $H = m r^2 n_☾$; із закону прецесії $\omega_{\text{pr}} = \bar{M}/(H\sin i)$",
        sp.Eq(sp.Symbol("omega_pr"), rate),
    )
    d.step(
        "збігається з формулою періоду регресії вузлів",
        sp.Eq(rate, sp.Rational(3, 4) * nS**2 / nM * sp.cos(i_), evaluate=False),
        check=True,
    )
    return d
