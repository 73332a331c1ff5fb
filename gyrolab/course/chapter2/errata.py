"""Text errata of chapter 2, each proved by computation (``data/errata_text.csv``; :data:`PROOFS`).

* T-2.20 — the printed Krylov matrix (2.20) of section 2.3 is the matrix of A₁(ψ)A₂(ϑ)A₃(−φ): the sign of φ is
  flipped (the Euler matrix (2.19) beside it is right);
* T-2.10-unit — task 2.10 asks for a force, but HU sin φ is a moment: the units system refuses it as newtons.

Examples
--------
>>> print(PROOFS["T-2.20"]())
(2.20) = A₁(ψ)A₂(ϑ)A₃(−φ) і відрізняється від A₁(ψ)A₂(ϑ)A₃(φ) в елементах a₁₂, a₂₁, a₂₂, a₃₁, a₃₂; (2.19) збігається з
нашою матрицею
"""

from __future__ import annotations

from gyrolab.core.cache import disk_cached
from gyrolab.core.formula import Formula, FormulaDimensionError
from gyrolab.core.invariants import InvariantError, check
from gyrolab.core.notation.numbers import quantity_text
from gyrolab.core.notation.tex import subscript
from gyrolab.core.units import Q_
from gyrolab.course.chapter2.formulas import book_euler_matrix, book_krylov_matrix, horizontal_holding_moment
from gyrolab.mechanics.rotations import EULER, KRYLOV, RotationSequence, is_orthogonal, matrix_trig_zero, trig_zeros

__all__ = ["PROOFS"]


@disk_cached
def _check_krylov_sign() -> str:
    printed = book_krylov_matrix()
    psi, th, ph = KRYLOV.angles
    mirrored = RotationSequence(KRYLOV.axes, (psi, th, -ph)).dcm
    differs = [(i // 3 + 1, i % 3 + 1) for i, zero in enumerate(trig_zeros(printed - KRYLOV.dcm)) if not zero]
    check(is_orthogonal(printed), "the printed (2.20) should be orthogonal")
    check(matrix_trig_zero(printed - mirrored), "the printed (2.20) should be A₁(ψ)A₂(ϑ)A₃(−φ)")
    check(differs, "the printed (2.20) should differ from A₁(ψ)A₂(ϑ)A₃(φ)")
    check(matrix_trig_zero(book_euler_matrix() - EULER.dcm), "the printed (2.19) should be the Euler matrix")
    elements = ", ".join(f"a{subscript(i)}{subscript(j)}" for i, j in differs)
    return (
        f"(2.20) = A₁(ψ)A₂(ϑ)A₃(−φ) і відрізняється від A₁(ψ)A₂(ϑ)A₃(φ) в елементах {elements}; (2.19) "
        "збігається з нашою матрицею"
    )


@disk_cached
def _check_holding_moment_unit() -> str:
    value = horizontal_holding_moment.evaluate(H=Q_(1, "N*m*s"), U=Q_(7.29e-5, "rad/s"), varphi=Q_(90, "deg"))
    try:
        Formula("M", horizontal_holding_moment.expr, "N").evaluate(
            H=Q_(1, "N*m*s"), U=Q_(7.29e-5, "rad/s"), varphi=Q_(90, "deg")
        )
    except FormulaDimensionError:
        return f"HU sin φ = {quantity_text(value, 'N*m')} за φ = 90°; як силу (Н) цей вираз система одиниць відкидає"
    raise InvariantError("HU sin φ passed the units check as a force")


#: The text errata of chapter 2 and the functions that prove them (each returns its evidence as one line).
PROOFS = {"T-2.20": _check_krylov_sign, "T-2.10-unit": _check_holding_moment_unit}
