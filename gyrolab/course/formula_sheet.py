"""The lecture formula sheet (seed 001) as sympy, compared with the equations gyrolab derives.

Each :class:`SheetEntry` is one equation or system of the sheet, transcribed as residuals (lhs − rhs) with the
units of its symbols.  :func:`compare_all` compares each with our derived system after the same substitutions
(H = J ω_z for the spin, J'_e = J_e + m l², J₁, J₂, J₃ of (4.4)) and reports one of

* ``reproduced`` — term by term (after the stated substitutions), or up to a stated factor per equation;
* ``differs`` — with the terms that differ and the cause;
* ``not derivable`` — outside our models (a moving base, averaged or linearised forms); then what is checked
  instead: the dimension of every term, and a limit case that our models do reach.

Examples
--------
>>> r = {c.key: c.verdict for c in compare_all()}
>>> r["СЗГ"], r["ГМ, кути Ейлера"], r["ГМ, кути осциляції"], r["ГКП"]
('reproduced', 'reproduced', 'differs', 'reproduced')
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.invariants import InvariantError, check
from gyrolab.core.notation.expressions import expression_latex, expression_text
from gyrolab.core.notation.tex import plain_text
from gyrolab.course.chapter2.derivations import table_sequence
from gyrolab.course.chapter3.derivations import J1, J2, J3, task_3_4, task_3_6
from gyrolab.mechanics.bodies import BodySystem, cross, dotted, symmetric_body, tidy
from gyrolab.mechanics.dimensions import check_dimensions
from gyrolab.mechanics.lagrange import (
    H,
    LagrangeModel,
    lagrange_equations,
    moment_law,
    spin_form,
    spin_substitution,
    with_spin,
)
from gyrolab.mechanics.models import GIMBAL_MOMENTS, J_AXIAL, J_E, MASS, OFFSET, symmetric_top
from gyrolab.mechanics.rotations import EULER, RotationSequence, trig_zeros

__all__ = ["VERDICTS_UK", "compare_all", "comparison", "PROOFS"]

t = sp.Symbol("t")
s, c = sp.sin, sp.cos
J_e_prime = J_E + MASS * OFFSET**2  # J'_e of (4.3)
g = sp.Symbol("g", positive=True)


@dataclass
class SheetComparison:
    """One entry of the formula sheet and how it compares with our derivation."""

    key: str
    title_uk: str
    sheet: list  # the sheet's equations as sympy Eq
    verdict: str  # reproduced / differs / not derivable
    detail: str
    checks: dict = field(default_factory=dict)

    def __repr__(self) -> str:
        return f"{self.key}: {VERDICTS_UK[self.verdict]} — {plain_text(self.detail)}"


#: The verdicts of a comparison in the reader's words.
VERDICTS_UK = {
    "reproduced": "відтворено нашим виведенням",
    "differs": "розходиться з нашим виведенням",
    "not derivable": "поза моделями курсу",
}


def _residuals(eqs) -> sp.Matrix:
    return sp.Matrix([e.lhs - e.rhs for e in eqs])


def _termwise(sheet: sp.Matrix, ours: sp.Matrix) -> list:
    """Indices (1-based) of the equations whose residuals differ, by the exact trigonometric test."""
    return [k + 1 for k, zero in enumerate(trig_zeros(sheet - ours)) if not zero]


def _dims(eqs, units, expected) -> int:
    """Check every term of every equation; return the number of terms checked."""
    return sum(len(check_dimensions(e, units, expected, name=f"рівняння {k + 1}")) for k, e in enumerate(eqs))


def gyroscopic_power(residuals: sp.Matrix, rates, Hf) -> sp.Expr:
    """Σ q̇_k · (terms of equation k linear in H and the rates): zero for true gyroscopic forces (they do no work)."""
    total = 0
    for r, q in zip(residuals, rates):
        gyro = sum(
            (term for term in sp.Add.make_args(sp.expand(r)) if term.has(Hf) and not term.has(Hf.diff(t))),
            sp.Integer(0),
        )
        total += q * gyro
    return tidy(total)


def _units_base() -> dict:
    return {t: "s", J_E: "kg*m^2", J_AXIAL: "kg*m^2", MASS: "kg", OFFSET: "m", g: "m/s^2", H: "N*m*s"}


# --- the balanced symmetric gyroscope ------------------------------------------------------------------------
def _szg() -> SheetComparison:
    """Рівняння руху СЗГ: the companion (Résal) axes of the sequence ξ → η₁ → ζ₂ (variant 2): α, β, spin about z."""
    r = task_3_4(2)
    system = r["system"]
    alpha, beta, gamma = system.coordinates
    Mx, My, Mz = sp.symbols("M_x M_y M_z")
    a, b = alpha.diff(t), beta.diff(t)
    sheet = [
        sp.Eq(J_E * alpha.diff(t, 2) * c(beta) - 2 * J_E * a * b * s(beta) + H(t) * b, Mx),
        sp.Eq(J_E * beta.diff(t, 2) + J_E * a**2 * s(beta) * c(beta) - H(t) * a * c(beta), My),
        sp.Eq(H(t).diff(t), Mz),
    ]
    _, _, _, rules = spin_substitution(system, "тіло")
    ours = r["companion"].residuals.applyfunc(lambda e: with_spin(e, rules))
    units = {**_units_base(), alpha: "rad", beta: "rad", Mx: "N*m", My: "N*m", Mz: "N*m"}
    n = _dims(sheet, units, "N*m")
    differ = _termwise(_residuals(sheet), ours)
    verdict = "reproduced" if not differ else "differs"
    return SheetComparison(
        "СЗГ",
        "Рівняння руху СЗГ",
        sheet,
        verdict,
        r"закон моментів у супутніх осях $\xi_2\eta_2\zeta_2$ послідовності $\xi \to \eta_1 \to \zeta_2$ з "
        r"$H = J(\dot\gamma + \dot\alpha\sin\beta)$ збігається з рівняннями аркуша почленно"
        if not differ
        else f"відрізняються рівняння {_numbers(differ)}",
        {"terms_dimensioned": n},
    )


def _bulgakov() -> SheetComparison:
    """Bulgakov's form: the moment law for the vector K along z of the frame turned by α_K about ξ and β_K about η₁."""
    aK, bK = sp.Function("alpha_K")(t), sp.Function("beta_K")(t)
    K = sp.Function("K")(t)
    MX, MY, MZ = sp.symbols("M_XK M_YK M_ZK")
    chain = RotationSequence((1, 2, 3), (sp.Symbol("alpha_K"), sp.Symbol("beta_K"), sp.Symbol("gamma_K")))
    omega = chain.angular_velocity(2, t, of=2)
    law = moment_law(sp.Matrix([0, 0, K]), omega, sp.Matrix([MX, MY, MZ]), t, frame="K")
    sheet = [sp.Eq(bK.diff(t), MX / K), sp.Eq(aK.diff(t), -MY / (K * c(bK))), sp.Eq(K.diff(t), MZ)]
    factors = [sp.cancel(o / e) for o, e in zip(law.residuals, _residuals(sheet))]
    ok = all(not f.has(sp.Derivative) and not f.free_symbols & {MX, MY, MZ} for f in factors)
    units = {t: "s", aK: "rad", bK: "rad", K: "N*m*s", MX: "N*m", MY: "N*m", MZ: "N*m"}
    n = sum(len(check_dimensions(e, units, u)) for e, u in zip(sheet, ("1/s", "1/s", "N*m")))
    return SheetComparison(
        "Булгаков",
        "Рівняння руху СЗГ у формі Булгакова",
        sheet,
        "reproduced" if ok else "differs",
        r"закон моментів (3.10) для $\mathbf K = K\mathbf z^0_K$ в осях K дає рівняння аркуша, помножені на "
        + ", ".join(f"${expression_latex(f)}$" for f in factors)
        + " відповідно",
        {"factors": factors, "terms_dimensioned": n},
    )


def _precession_law() -> SheetComparison:
    """Закон прецесії: ω × H = M with H constant along Z of the Résal axes: ω_Y = M_X/H, ω_X = −M_Y/H."""
    Hs = sp.Symbol("H")
    wX, wY, wZ = sp.symbols("omega_X omega_Y omega_Z")
    MX, MY, MZ = sp.symbols("M_X M_Y M_Z")
    lhs = cross(sp.Matrix([wX, wY, wZ]), sp.Matrix([0, 0, Hs]))  # the moment law with a constant H: local derivative 0
    sheet = [sp.Eq(wY, MX / Hs), sp.Eq(wX, -MY / Hs)]
    solved = sp.solve([lhs[0] - MX, lhs[1] - MY], [wX, wY], dict=True)[0]
    ok = sp.simplify(solved[wY] - MX / Hs) == 0 and sp.simplify(solved[wX] + MY / Hs) == 0 and lhs[2] == 0
    units = {wX: "rad/s", wY: "rad/s", MX: "N*m", MY: "N*m", Hs: "N*m*s"}
    n = sum(len(check_dimensions(e, units, "rad/s")) for e in sheet)
    return SheetComparison(
        "прецесія",
        "Закон прецесії",
        sheet,
        "reproduced" if ok else "differs",
        r"закон моментів зі сталим $H$ уздовж осі $Z$ осей Резаля: $\boldsymbol\omega \times \mathbf H = \mathbf M$, "
        r"звідки $\omega_Y = M_X/H$, $\omega_X = -M_Y/H$",
        {"terms_dimensioned": n},
    )


def _differentiation_rule() -> SheetComparison:
    """Диференціювання вектора в рухомій системі: A^{SP}ᵀ d(A^{SP} a_P)/dt = da_P/dt + ω × a_P, component form."""
    a = sp.Matrix([sp.Function(f"a_{k}")(t) for k in (1, 2, 3)])
    seq = RotationSequence(EULER.axes, tuple(sp.Function(str(q))(t) for q in EULER.angles))
    w = EULER.angular_velocity(3, t)
    exact = seq.dcm.T * (seq.dcm * a).diff(t)
    sheet_rows = [
        a[0].diff(t) + w[1] * a[2] - w[2] * a[1],
        a[1].diff(t) + w[2] * a[0] - w[0] * a[2],
        a[2].diff(t) + w[0] * a[1] - w[1] * a[0],
    ]
    differ = [k + 1 for k, zero in enumerate(trig_zeros(exact - sp.Matrix(sheet_rows))) if not zero]
    sheet = [sp.Eq(sp.Symbol(f"(da/dt)_{k + 1}P"), r) for k, r in enumerate(sheet_rows)]
    return SheetComparison(
        "диференціювання",
        "Диференціювання вектора, заданого в рухомій системі координат",
        sheet,
        "reproduced" if not differ else "differs",
        r"проєкції повної похідної $(A^{SP})^{T}\,\frac{d}{dt}\left(A^{SP}\mathbf a_P\right)$ для кутів Ейлера "
        "збігаються з формулою аркуша",
        {},
    )


# --- the gyropendulum --------------------------------------------------------------------------------------------
def _gyropendulum(angles, variant, forces_names):
    chain = RotationSequence(table_sequence(variant).axes, sp.symbols(angles))
    system = symmetric_top(chain, offset=OFFSET, vertical=1, up=True)
    q = system.coordinates
    names = sp.symbols(forces_names)
    eom = lagrange_equations(LagrangeModel.from_system(system, dict(zip(q, names))))
    return system, q, names, spin_form(system, eom, "тіло")


def _sign_conventions_matching(sheet: sp.Matrix, ours: sp.Matrix, angles, moments) -> list:
    """The sign conventions (δ₁ → ±δ₁, δ₂ → ±δ₂, H → ±H) under which the sheet's first two equations, each up to
    its sign, equal ours with the moments set to zero (a different convention, not an error, would show up here)."""
    found = []
    zero = {m: 0 for m in moments}
    for s1, s2, sH in itertools.product((1, -1), repeat=3):
        flipped = (
            sheet.subs({angles[0]: s1 * angles[0], angles[1]: s2 * angles[1]}).subs(H(t), sH * H(t)).doit().subs(zero)
        )
        target = ours.subs(zero)
        if all(any(trig_zeros(sp.Matrix([flipped[k] - sign * target[k]]))[0] for sign in (1, -1)) for k in (0, 1)):
            found.append((s1, s2, sH))
    return found


def _gm_oscillation() -> SheetComparison:
    """ГМ на нерухомій основі в кутах осциляції: δ₁ about η, δ₂ about Z, spin about X (variant 6), vertical ξ up."""
    system, (d1, d2, _), (M_eta, M_Z, M_X), ours = _gyropendulum("delta_1 delta_2 varphi", 6, "M_eta M_Z M_X")
    a, b = d1.diff(t), d2.diff(t)
    mgl = MASS * g * OFFSET
    sheet = [
        sp.Eq(
            J_e_prime * d1.diff(t, 2) * c(d2) ** 2 - 2 * J_e_prime * a * b * s(d2) * c(d2) + H(t) * b * c(d2),
            mgl * s(d1) * c(d2) + M_eta - M_X * s(d2),
        ),
        sp.Eq(
            J_e_prime * d2.diff(t, 2) + J_e_prime * a**2 * s(d2) * c(d2) + H(t) * a * c(d2), mgl * s(d2) * c(d1) + M_Z
        ),
        sp.Eq(H(t).diff(t), M_X),
    ]
    units = {**_units_base(), d1: "rad", d2: "rad", M_eta: "N*m", M_Z: "N*m", M_X: "N*m"}
    n = _dims(sheet, units, "N*m")
    res_sheet, res_ours = _residuals(sheet), ours.residuals
    differ = _termwise(res_sheet, res_ours)
    rates = (a, b)
    power_sheet = gyroscopic_power(res_sheet[:2, 0], rates, H(t))
    power_ours = gyroscopic_power(res_ours[:2, 0], rates, H(t))
    difference = [tidy(res_sheet[k - 1] - res_ours[k - 1]) for k in differ]
    conventions = _sign_conventions_matching(res_sheet, res_ours, (d1, d2), (M_eta, M_Z, M_X))
    detail = (
        (
            f"відрізняється рівняння {_numbers(differ)}: аркуш мінус наше дає "
            + ", ".join(f"${expression_latex(dotted(e))}$" for e in difference)
            + r". Знак гіроскопічного члена $H\dot\delta_1\cos\delta_2$ у другому рівнянні має бути «−»: "
            r"потужність гіроскопічних "
            f"членів за аркушем ${expression_latex(dotted(power_sheet))} \\ne 0$ (вони виконували б роботу), "
            f"у нас — ${expression_latex(power_ours)}$. "
            + (
                "Жодна з восьми змін знаків δ₁, δ₂, H не дає рівнянь аркуша: симетрична матриця зв’язку "
                "лишається симетричною. "
                if not conventions
                else f"Збіг за інших знаків (δ₁, δ₂, H): {conventions}. "
            )
            + r"Решта членів (і $\Pi = mgl\cos\delta_1\cos\delta_2$, вертикаль ξ угору, центр мас на $+l$ осі "
            r"фігури X) збігається"
        )
        if differ
        else "збігається почленно"
    )
    return SheetComparison(
        "ГМ, кути осциляції",
        "Рівняння руху ГМ на нерухомій основі у кутах осциляції",
        sheet,
        "differs" if differ else "reproduced",
        detail,
        {
            "differ": differ,
            "difference": difference,
            "power_sheet": power_sheet,
            "power_ours": power_ours,
            "sign_conventions_matching": conventions,
            "terms_dimensioned": n,
        },
    )


def _gm_euler() -> SheetComparison:
    """ГМ на нерухомій основі в кутах Ейлера: ψ about ξ, ϑ about η₁, φ about ξ₂ = X (variant 3), vertical ξ up."""
    system, (psi, th, _), (M_xi, M_Y, M_X), ours = _gyropendulum("psi vartheta varphi", 3, "M_xi M_Y M_X")
    a, b = psi.diff(t), th.diff(t)
    mgl = MASS * g * OFFSET
    sheet = [
        sp.Eq(
            J_e_prime * psi.diff(t, 2) * s(th) ** 2 + 2 * J_e_prime * a * b * s(th) * c(th) - H(t) * b * s(th),
            M_xi - M_X * c(th),
        ),
        sp.Eq(J_e_prime * th.diff(t, 2) - J_e_prime * a**2 * s(th) * c(th) + H(t) * a * s(th), mgl * s(th) + M_Y),
        sp.Eq(H(t).diff(t), M_X),
    ]
    units = {**_units_base(), psi: "rad", th: "rad", M_xi: "N*m", M_Y: "N*m", M_X: "N*m"}
    n = _dims(sheet, units, "N*m")
    differ = _termwise(_residuals(sheet), ours.residuals)
    return SheetComparison(
        "ГМ, кути Ейлера",
        "Рівняння руху ГМ на нерухомій основі у кутах Ейлера",
        sheet,
        "differs" if differ else "reproduced",
        r"рівняння Лагранжа і Жильбера з $H = J(\dot\varphi + \dot\psi\cos\vartheta)$, $J'_e = J_e + ml^2$, $Q_\psi "
        r"= M_\xi$, $Q_\vartheta = M_Y$, $Q_\varphi = M_X$ і $\Pi = mgl\cos\vartheta$ (вертикаль ξ угору, центр мас "
        r"на $+l$ осі X) збігаються з рівняннями аркуша почленно"
        if not differ
        else f"відрізняються рівняння {_numbers(differ)}",
        {"terms_dimensioned": n},
    )


# --- the gimbal gyroscope -----------------------------------------------------------------------------------------
def _gimbal_sheet(alpha, beta):
    N, L, R, M_st = GIMBAL_MOMENTS
    a, b = alpha.diff(t), beta.diff(t)
    return [
        sp.Eq(
            (J1 + J2 * c(beta) ** 2) * alpha.diff(t, 2) - 2 * J2 * a * b * s(beta) * c(beta) + H(t) * b * c(beta),
            N - R * s(beta),
        ),
        sp.Eq(J3 * beta.diff(t, 2) + J2 * a**2 * s(beta) * c(beta) - H(t) * a * c(beta), L),
        sp.Eq(H(t).diff(t), R + sp.Symbol("M_st")),
    ]


def _gkp(result=None) -> SheetComparison:
    r = result or task_3_6()
    alpha, beta, _ = r["system"].coordinates
    sheet = _gimbal_sheet(alpha, beta)
    n = _dims(sheet, r["reduced"].units, "N*m")
    differ = _termwise(_residuals(sheet), r["reduced"].residuals)
    ins = r["inertias"]
    return SheetComparison(
        "ГКП",
        "Рівняння руху ГКП на нерухомій основі",
        sheet,
        "differs" if differ else "reproduced",
        f"рівняння Лагранжа, закон моментів і метод Ейлера–Ішлинського з H і $J_1 = {expression_latex(ins['J1'])}$, "
        f"$J_2 = {expression_latex(ins['J2'])}$, $J_3 = {expression_latex(ins['J3'])}$ збігаються з "
        "рівняннями аркуша почленно, "
        r"якщо $R$ — момент двигуна внутрішньої рамки на ротор (реакція $-R$ на рамці), а $M_{\text{st}}$ — "
        r"зовнішній момент на ротор "
        r"навколо головної осі. $J_2$ тут — коефіцієнт з кінетичної енергії; надруковане в (4.4) $J_2 = "
        r"J_{1X} + J_{1Y} - J_e$ "
        "відрізняється від нього (див. помилку практикуму в означенні J₂ після (4.4) на сторінці помилок)"
        if not differ
        else f"відрізняються рівняння {_numbers(differ)}",
        {"terms_dimensioned": n, "J2": ins["J2"]},
    )


def _gkp_precession_relative(result=None) -> SheetComparison:
    """Precession equations on a moving base (relative coordinates): the base's rate u is outside our models;
    limit u = 0 with the inertia terms dropped (J1 = J2 = J3 = 0) is our system solved for α̇, β̇."""
    r = result or task_3_6()
    alpha, beta, _ = r["system"].coordinates
    N, L, R, M_st = GIMBAL_MOMENTS
    ux, uy, uz = sp.symbols("u_x_c u_y_c u_z_c")
    sheet = [
        sp.Eq(alpha.diff(t), -ux + (uz * c(alpha) - uy * s(alpha)) * sp.tan(beta) - L / (H(t) * c(beta))),
        sp.Eq(beta.diff(t), -(uy * c(alpha) + uz * s(alpha)) + (N - R * s(beta)) / (H(t) * c(beta))),
        sp.Eq(H(t).diff(t), R + M_st),
    ]
    units = {**r["reduced"].units, ux: "rad/s", uy: "rad/s", uz: "rad/s"}
    n = sum(len(check_dimensions(e, units, u)) for e, u in zip(sheet, ("rad/s", "rad/s", "N*m")))
    precession = [tidy(e.subs({J1: 0, J2: 0, J3: 0})) for e in r["reduced"].residuals[:2, 0]]
    solved = sp.solve(precession, [alpha.diff(t), beta.diff(t)], dict=True)[0]
    limit = [e.rhs.subs({ux: 0, uy: 0, uz: 0}) for e in sheet[:2]]
    ok = all(sp.simplify(solved[v] - w) == 0 for v, w in zip((alpha.diff(t), beta.diff(t)), limit))
    return SheetComparison(
        "ГКП, прецесійні (відносні)",
        "Прецесійні рівняння руху ГКП на рухомій основі у відносних координатах",
        sheet,
        "not derivable",
        "основа в наших моделях нерухома; перевірено розмірності всіх членів і граничний випадок нашої системи "
        f"(u = 0, J₁ = J₂ = J₃ = 0) — {'збігається' if ok else 'НЕ ЗБІГАЄТЬСЯ'}",
        {"terms_dimensioned": n, "limit_ok": ok},
    )


def _gkp_precession_reference() -> SheetComparison:
    a, b, gm = (sp.Function(n)(t) for n in ("alpha^o", "beta^o", "gamma^o"))
    beta = sp.Function("beta")(t)
    N, L, R, M_st = GIMBAL_MOMENTS
    ux, uy, uz = sp.symbols("u_xi u_eta u_zeta")
    sheet = [
        sp.Eq(
            a.diff(t),
            -ux
            + (uz * c(a) - uy * s(a)) * sp.tan(b)
            - L / (H(t) * c(b)) * c(gm)
            - (N - R * s(beta)) / (H(t) * c(b) * c(beta)) * s(gm),
        ),
        sp.Eq(b.diff(t), -(uy * c(a) + uz * s(a)) - L / H(t) * s(gm) + (N - R * s(beta)) / (H(t) * c(beta)) * c(gm)),
        sp.Eq(H(t).diff(t), R + M_st),
    ]
    units = {
        t: "s",
        H: "N*m*s",
        a: "rad",
        b: "rad",
        gm: "rad",
        beta: "rad",
        ux: "rad/s",
        uy: "rad/s",
        uz: "rad/s",
        N: "N*m",
        L: "N*m",
        R: "N*m",
        M_st: "N*m",
    }
    n = sum(len(check_dimensions(e, units, u)) for e, u in zip(sheet, ("rad/s", "rad/s", "N*m")))
    return SheetComparison(
        "ГКП, прецесійні (опорні)",
        "Прецесійні рівняння руху ГКП на рухомій основі в опорних координатах",
        sheet,
        "not derivable",
        "рухома основа й опорні координати поза нашими моделями; перевірено розмірності всіх членів",
        {"terms_dimensioned": n},
    )


def _dg() -> SheetComparison:
    """Two-degree gyro on a moving base: limit u = 0 is our gimbal's β-equation with the outer
    gimbal held (α̇ = α̈ = 0)."""
    beta = sp.Function("beta")(t)
    Jd1, Jd2 = sp.symbols("J_1 J_2", positive=True)
    ux, uy, uz = (sp.Function(n)(t) for n in ("u_x_c", "u_y_c", "u_z_c"))
    Hs, M = sp.Symbol("H"), sp.Symbol("M_y1")
    sheet = [
        sp.Eq(
            Jd1 * (beta.diff(t, 2) + uy.diff(t))
            + (Hs - Jd2 * (ux * c(beta) - uz * s(beta))) * (uz * c(beta) + ux * s(beta)),
            M,
        )
    ]
    units = {
        t: "s",
        beta: "rad",
        Jd1: "kg*m^2",
        Jd2: "kg*m^2",
        ux: "rad/s",
        uy: "rad/s",
        uz: "rad/s",
        Hs: "N*m*s",
        M: "N*m",
    }
    n = len(check_dimensions(sp.Eq(sp.expand(sheet[0].lhs), sheet[0].rhs), units, "N*m"))
    r = task_3_6()
    alpha, beta_g, _ = r["system"].coordinates
    held = r["reduced"].residuals[1].subs({alpha.diff(t, 2): 0}).subs({alpha.diff(t): 0})
    limit = sheet[0].subs({ux: 0, uy: 0, uz: 0}).doit()
    ok = sp.expand(held.subs({J3: Jd1, sp.Symbol("L"): M}).subs(beta_g, beta) - (limit.lhs - limit.rhs)) == 0
    return SheetComparison(
        "ДГ",
        "Рівняння руху ДГ на рухомій основі",
        sheet,
        "not derivable",
        f"рухома основа поза нашими моделями; перевірено розмірності всіх {n} членів і граничний випадок u = 0: "
        "рівняння для β гіроскопа в кардановому підвісі з нерухомою зовнішньою рамкою — "
        f"{'збігається' if ok else 'НЕ ЗБІГАЄТЬСЯ'}",
        {"terms_dimensioned": n, "limit_ok": ok},
    )


def _gm_precession_moving() -> SheetComparison:
    al, be = sp.Function("alpha")(t), sp.Function("beta")(t)
    w0p, w0, R3, gg = sp.symbols("omega_0' omega_0 R_3 g")
    VE, VN = sp.Function("V_aE")(t), sp.Function("V_aN")(t)
    MY1, Mxi, Hs = sp.symbols("M_Y1 M_xi H")
    sheet = [
        sp.Eq(al.diff(t) + w0p * be, -VE / R3 - w0 * VN.diff(t) / gg + MY1 / Hs),
        sp.Eq(be.diff(t) - w0p * al, VN / R3 - w0 * VE.diff(t) / gg - Mxi / Hs),
    ]
    units = {
        t: "s",
        al: "rad",
        be: "rad",
        w0p: "rad/s",
        w0: "rad/s",
        R3: "m",
        gg: "m/s^2",
        VE: "m/s",
        VN: "m/s",
        MY1: "N*m",
        Mxi: "N*m",
        Hs: "N*m*s",
    }
    n = _dims(sheet, units, "rad/s")
    return SheetComparison(
        "ГМ, прецесійні (рухома основа)",
        "Прецесійні рівняння руху ГМ на рухомій основі",
        sheet,
        "not derivable",
        f"рухома основа і лінеаризація поза нашими моделями; перевірено розмірності всіх {n} членів",
        {"terms_dimensioned": n},
    )


def _mgk() -> SheetComparison:
    al, be = sp.Function("alpha")(t), sp.Function("beta")(t)
    m, gg, l, Hs, w3, phi, V, R3, K = sp.symbols("m g l H omega_3 varphi_g V R_3 K")
    wxi, wzeta, Mz1, Meta = sp.symbols("w_xi w_zeta M_z1 M_eta")
    gamma = wzeta / gg
    sheet = [
        sp.Eq(
            al.diff(t) - (m * gg * l / Hs + w3 * c(phi) + V / R3 * s(K)) * be,
            -w3 * s(phi) + V / R3 * s(K) * sp.tan(phi) + m * l / Hs * (wxi - wzeta * al) - Mz1 / Hs,
        ),
        sp.Eq(
            be.diff(t) + (w3 * c(phi) + V / R3 * s(K)) * al,
            V / R3 * c(K) + m * l / Hs * (wzeta * be + wxi * gamma) + Meta / Hs,
        ),
    ]
    units = {
        t: "s",
        al: "rad",
        be: "rad",
        m: "kg",
        gg: "m/s^2",
        l: "m",
        Hs: "N*m*s",
        w3: "rad/s",
        phi: "rad",
        V: "m/s",
        R3: "m",
        K: "rad",
        wxi: "m/s^2",
        wzeta: "m/s^2",
        Mz1: "N*m",
        Meta: "N*m",
    }
    n = _dims([sp.Eq(sp.expand(e.lhs), sp.expand(e.rhs)) for e in sheet], units, "rad/s")
    return SheetComparison(
        "МГК",
        "Прецесійні рівняння руху МГК на рухомій основі",
        sheet,
        "not derivable",
        f"рухома основа поза нашими моделями; перевірено розмірності всіх {n} членів "
        + r"($\gamma = w_\zeta/g$ безрозмірне)",
        {"terms_dimensioned": n},
    )


def _free_top_limits() -> SheetComparison:
    """РПР, РНР, РВР: motion of the figure axis about the vector K — not derived; checked in the free limit M = 0
    with our symmetric top (Euler angles about the fixed K along ξ): ψ̇ = K/J_e, ϑ̇ = 0, φ̇ = (1/J − 1/J_e) K cos ϑ."""
    psi, th = sp.Function("psi")(t), sp.Function("vartheta")(t)
    K = sp.Symbol("K", positive=True)
    MX, MY = sp.symbols("M_XK M_YK")
    lam = sp.Symbol("lambda")
    bK = sp.Function("beta_K")(t)
    x, y, z = (sp.Function(n)(t) for n in "xyz")
    sheet = [
        sp.Eq(psi.diff(t), lam - (MY * c(psi) - MX * s(psi)) / (K * sp.tan(th))),
        sp.Eq(th.diff(t), -(MX * c(psi) + MY * s(psi)) / K),
        sp.Eq(
            sp.Function("phi")(t).diff(t),
            (1 / J_AXIAL - 1 / J_E) * K * c(th) + (MY * c(psi) - MX * s(psi)) / (K * s(th)),
        ),
        sp.Eq(lam, K / J_E + MY / K * sp.tan(bK)),
        sp.Eq(x.diff(t) + lam * y, -MX / K * z),
        sp.Eq(y.diff(t) - lam * x, -MY / K * z),
    ]
    units = {
        t: "s",
        psi: "rad",
        th: "rad",
        "phi": "rad",
        K: "N*m*s",
        MX: "N*m",
        MY: "N*m",
        lam: "rad/s",
        bK: "rad",
        J_AXIAL: "kg*m^2",
        J_E: "kg*m^2",
        x: "1",
        y: "1",
        z: "1",
    }
    n = _dims(sheet, units, "rad/s")
    top = BodySystem(EULER, [symmetric_body("тіло", 3, 1, J_E, J_AXIAL)])
    ps, tt, ph = top.coordinates
    K_K = top.angular_momentum(frame=2)
    K_along_xi = sp.Matrix([K * c(tt), 0, K * s(tt)])  # ξ on the companion axes, times K
    rates = sp.solve(list(K_K - K_along_xi), [q.diff(t) for q in top.coordinates], dict=True)[0]
    limits = {
        "psi": sp.simplify(rates[ps.diff(t)] - K / J_E) == 0,
        "vartheta": rates[tt.diff(t)] == 0,
        "phi": sp.simplify(rates[ph.diff(t)] - (1 / J_AXIAL - 1 / J_E) * K * c(tt)) == 0,
    }
    ok = all(limits.values())
    return SheetComparison(
        "РПР, РНР, РВР",
        "Рівняння прецесійного, нутаційного руху і РВР",
        sheet,
        "not derivable",
        f"не виводяться нашими моделями; перевірено розмірності всіх {n} членів і вільний рух (M = 0) симетричного "
        r"тіла навколо нерухомого $\mathbf K$: $\dot\psi = K/J_e$, $\dot\vartheta = 0$, $\dot\varphi = (1/J "
        r"- 1/J_e)K\cos\vartheta$ — " + ("збігається" if ok else "НЕ ЗБІГАЄТЬСЯ"),
        {"terms_dimensioned": n, "limits": limits},
    )


#: The sheet's entries in its order: key → the function that transcribes and compares it.
_ENTRIES = {
    "диференціювання": _differentiation_rule,
    "прецесія": _precession_law,
    "СЗГ": _szg,
    "Булгаков": _bulgakov,
    "РПР, РНР, РВР": _free_top_limits,
    "ГМ, кути осциляції": _gm_oscillation,
    "ГМ, кути Ейлера": _gm_euler,
    "ГКП": lambda: _gkp(task_3_6()),
    "ГКП, прецесійні (опорні)": _gkp_precession_reference,
    "ГКП, прецесійні (відносні)": lambda: _gkp_precession_relative(task_3_6()),
    "ГМ, прецесійні (рухома основа)": _gm_precession_moving,
    "МГК": _mgk,
    "ДГ": _dg,
}


def _numbers(equations) -> str:
    """The numbers of equations that differ, as a reader lists them: «2», «1 і 3»."""
    numbers = [str(k) for k in equations]
    return " і ".join([", ".join(numbers[:-1]), numbers[-1]]) if len(numbers) > 1 else numbers[0]


@disk_cached
def comparison(key: str) -> SheetComparison:
    """One entry by its key (see :func:`compare_all`), kept on disk (:mod:`gyrolab.core.cache`)."""
    if key not in _ENTRIES:
        raise KeyError(f"no formula-sheet entry {key!r}; entries: {', '.join(_ENTRIES)}")
    entry = _ENTRIES[key]()
    if entry.key != key:
        raise InvariantError(f"the builder of {key!r} produced entry {entry.key!r}")
    return entry


def compare_all() -> list:
    """Every transcribed entry of the sheet with its verdict, in the sheet's order."""
    return [comparison(key) for key in _ENTRIES]


@disk_cached
def _check_sheet_gyropendulum_oscillation() -> str:
    c = comparison("ГМ, кути осциляції")
    check(
        c.verdict == "differs" and c.checks["differ"] == [2],
        f"the sheet's gyropendulum should differ from ours in equation 2: {c}",
    )
    check(
        not c.checks["sign_conventions_matching"],
        "no change of the signs of δ₁, δ₂, H should give the sheet's equations",
    )
    check(
        c.checks["power_ours"] == 0 and c.checks["power_sheet"] != 0,
        f"only the sheet's gyroscopic terms should do work: {c.checks}",
    )
    return (
        f"друге рівняння аркуша мінус наше = {expression_text(c.checks['difference'][0])}; потужність гіроскопічних "
        f"членів за аркушем — {expression_text(c.checks['power_sheet'])}, у нас — "
        f"{expression_text(c.checks['power_ours'])}; жодна зміна знаків δ₁, δ₂, H не дає рівнянь аркуша"
    )


#: The text errata of the formula sheet found by these comparisons, and the functions that prove them.
PROOFS = {"T-sheet-GM-oscillation": _check_sheet_gyropendulum_oscillation}
