"""Text errata of chapter 4, each proved by computation (``data/errata_text.csv``; :data:`PROOFS`).

* T-4.4-J2 — (4.4) prints J₂ = J_1X + J_1Y − J_e; the gimbal gyroscope's kinetic energy (chapter 3) gives
  J₂ = J_1X + J_e − J_1Z, and only that one reduces to (4.1) when the frames have no inertia;
* T-4.13 — the rate gyro's vibration error (4.13) is printed with 2c; the quasi-static derivation gives 4c
  (unless u_m is the amplitude of each component);
* T-4.21 — the Schuler frequency through the density is printed without π.

Examples
--------
>>> e = j2_evidence()
>>> e["J2"], e["printed_J2"], e["printed_minus_ours"]
(J_1X - J_1Z + J_e, J_1X + J_1Y - J_e, J_1Y + J_1Z - 2*J_e)
"""

from __future__ import annotations

import math

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.invariants import check
from gyrolab.core.notation.expressions import expression_latex, expression_text
from gyrolab.core.notation.numbers import reader_text
from gyrolab.course.chapter3.derivations import gimbal_inertia_coefficients
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4.derivations import derive_rate_gyro_vibration_error, gimbal_massless_limit
from gyrolab.course.planets import all_planets, gravitational_constant
from gyrolab.mechanics.models import GIMBAL_INERTIAS, J_E

__all__ = ["PROOFS", "j2_evidence"]


def j2_evidence() -> dict:
    """Evidence for the erratum of (4.4): the coefficient of α̇²/2 in T against the printed J₂ = J_1X + J_1Y − J_e.

    >>> e = j2_evidence()
    >>> e["J1_agrees"], e["J3_agrees"], e["A_at_beta_0"]
    (True, True, J_1X + J_2X + J_e)
    """
    c = gimbal_inertia_coefficients()
    J2X, J2Y, J2Z, J1X, J1Y, J1Z = GIMBAL_INERTIAS
    printed = {"J1": J2X + J1Z, "J2": J1X + J1Y - J_E, "J3": J1Y + J_E}
    beta = sp.Function("beta")(sp.Symbol("t"))
    return {
        "A": c["A"],
        "J1": c["J1"],
        "J2": c["J2"],
        "J3": c["J3"],
        "printed_J2": printed["J2"],
        "printed_minus_ours": sp.expand(printed["J2"] - c["J2"]),
        "J1_agrees": sp.expand(printed["J1"] - c["J1"]) == 0,
        "J3_agrees": sp.expand(printed["J3"] - c["J3"]) == 0,
        # at β = 0 every body's x-axis lies along the outer axis: the moment about it is read off directly
        "A_at_beta_0": sp.expand(c["A"].subs(beta, 0)),
    }


def j2_erratum_text() -> str:
    """The evidence as one Ukrainian line, for a text erratum's check function: its formulas in TeX (``$J_{1X}$``), so
    that a page sets their indices (``J<sub>1X</sub>``: Unicode has no subscript X)."""
    e = j2_evidence()
    check(e["printed_minus_ours"] != 0, "the printed J₂ should differ from the one in T")
    check(e["J1_agrees"] and e["J3_agrees"], "the printed J₁ and J₃ should be the ones in T")
    text = {k: f"${expression_latex(e[k])}$" for k in ("J1", "J2", "printed_J2", "printed_minus_ours", "A_at_beta_0")}
    return (
        f"коефіцієнт при α̇²/2 у кінетичній енергії гіроскопа в кардановому підвісі — A(β) = {text['J1']} + "
        f"({text['J2']}) cos²β, отже J₂ = {text['J2']}, а надруковане J₂ = {text['printed_J2']} більше на "
        f"{text['printed_minus_ours']}; за β = 0 момент інерції навколо зовнішньої осі A(0) = {text['A_at_beta_0']}; "
        "J₁ і J₃ збігаються"
    )


@disk_cached
def _check_gimbal_J2() -> str:
    printed, ours = gimbal_massless_limit(S.gimbal_J2_printed), gimbal_massless_limit(S.gimbal_J2)
    check(
        sp.simplify(ours - S.H / S.J_e) == 0, f"with the J₂ from T, λ should be H/J_e for massless frames; got {ours}"
    )
    check(
        printed.has(sp.I) or sp.simplify(printed - S.H / S.J_e) != 0,
        f"the printed J₂ should not give H/J_e; got {printed}",
    )
    # the same J₂ comes out of the gimbal gyroscope's kinetic energy (chapter 3)
    derived = j2_evidence()["J2"]
    by_name = {sym.name: sym for sym in derived.free_symbols}  # the same names, maybe other assumptions
    check(
        sp.expand(
            derived
            - S.gimbal_J2.expr.xreplace({sym: by_name.get(sym.name, sym) for sym in S.gimbal_J2.expr.free_symbols})
        )
        == 0,
        f"the J₂ of (4.4) as corrected should be the one in T, {derived}",
    )
    return (
        f"для рамок без інерції за β* = 0 надруковане J₂ дає λ = {expression_text(printed)} — уявну частоту (A = −Jₑ "
        f"< 0), а J₂ = $J_{{1X}} + J_e - J_{{1Z}}$ дає λ = {expression_text(ours)}, тобто (4.1). Кінетична енергія "
        f"(розділ 3): {j2_erratum_text()}"
    )


@disk_cached
def _check_rate_gyro_vibration() -> str:
    _, mean = derive_rate_gyro_vibration_error()
    H, c, u_m = (sp.Symbol(n, positive=True) for n in ("H", "c", "u_m"))
    printed = S.rate_gyro_vibration_error_printed.expr.subs({S.H: H, S.c: c, S.u_m: u_m})
    check(sp.simplify(sp.Abs(mean) - printed / 2) == 0, f"the mean error should be half the printed (4.13); got {mean}")
    per_component = sp.simplify(sp.Abs(mean).subs(u_m, sp.sqrt(2) * u_m))  # u_m as each component's amplitude
    check(
        sp.simplify(per_component - printed) == 0, "with u_m per component the mean error should be the printed (4.13)"
    )
    return (
        f"середня квазістатична похибка |⟨Δu⟩| = {expression_text(sp.Abs(mean))}, удвічі менша за надруковану "
        f"{expression_text(printed)}; надрукована виходить, якщо uₘ — амплітуда кожної складової, за віссю x і за "
        "віссю z, а не вібрації навколо осі під 45°"
    )


@disk_cached
def _check_schuler_density() -> str:
    gamma = gravitational_constant()
    rows = []
    for p in all_planets():
        from_g = S.schuler_frequency.evaluate(g_pl=p.gravity, R_pl=p.radius)
        printed = S.schuler_frequency_from_density_printed.evaluate(gamma=gamma, rho_pl=p.mean_density)
        corrected = S.schuler_frequency_from_density.evaluate(gamma=gamma, rho_pl=p.mean_density)
        rows.append((p, float(printed / from_g), float(corrected / from_g)))
    printed_ratios, corrected_ratios = [r for _, r, _ in rows], [c for _, _, c in rows]
    # the printed form misses √π ≈ 1.77 for every planet; the corrected one agrees with √(g/R) as well as
    # the tables' own g, R and ρ agree with each other (within 2 % for the terrestrial planets; Saturn's ρ is erratum
    # D-saturn-density)
    check(
        all(abs(r - 1) > 0.35 for r in printed_ratios),
        f"the printed (4.21) should miss √π for every planet: {printed_ratios}",
    )
    check(
        all(abs(c - 1) < 0.02 for p, _, c in rows if p.id in ("mercury", "venus", "earth", "moon", "mars")),
        f"the corrected (4.21) should agree with √(g/R) within 2 % for the terrestrial planets: {corrected_ratios}",
    )
    earth = next(r for r in rows if r[0].id == "earth")
    return (
        f"для Землі 2√(γρ/3)/√(g/R) = {reader_text(earth[1], '.3f')} ≈ 1/√π = "
        f"{reader_text(1 / math.sqrt(math.pi), '.3f')}, а 2√(πγρ/3)/√(g/R) = {reader_text(earth[2], '.3f')}. Для "
        "всіх планет надрукована форма дає "
        f"{reader_text(min(printed_ratios), '.2f')}–{reader_text(max(printed_ratios), '.2f')} від √(g/R), виправлена "
        f"— {reader_text(min(corrected_ratios), '.2f')}–{reader_text(max(corrected_ratios), '.2f')}"
    )


#: The text errata of chapter 4 and the functions that prove them (each returns its evidence as one line).
PROOFS = {"T-4.4-J2": _check_gimbal_J2, "T-4.13": _check_rate_gyro_vibration, "T-4.21": _check_schuler_density}
