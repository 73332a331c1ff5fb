"""Derivations of chapter 4: the exact gyropendulum frequencies and the starred tasks 4.19*, 4.20*, and (4.13).

* :func:`derive_gyropendulum_frequencies` — both natural frequencies of a gyropendulum (or a top) exactly, and
  (4.2)/(4.3) as their limits for a fast rotor; :func:`exact_gyropendulum_frequencies` gives them as formulas;
* :func:`derive_thin_rim_impact` — 4.19*: a thin-rim rotor half as wide, nutation after an impact;
* :func:`derive_gimbal_impacts` — 4.20*: an impact about the inner axis against one about the outer axis;
* :func:`derive_rate_gyro_vibration_error` — (4.13) from the rate gyro's output equation, quasi-statically;
* :func:`gimbal_massless_limit` — λ of (4.4) when the gimbal frames have no inertia (the erratum T-4.4-J2).

Every claimed identity is checked by sympy when the derivation is built (:class:`~gyrolab.core.derivation.Derivation`).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation
from gyrolab.core.formula import Formula
from gyrolab.core.invariants import InvariantError
from gyrolab.core.notation.expressions import expression_latex
from gyrolab.course.chapter2.derivations import period_average
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4.formulas import H, J_ep, g_pl, l, m

__all__ = [
    "derive_gyropendulum_frequencies",
    "exact_gyropendulum_frequencies",
    "derive_thin_rim_impact",
    "derive_gimbal_impacts",
    "derive_rate_gyro_vibration_error",
    "gimbal_massless_limit",
]


@disk_cached
def derive_gyropendulum_frequencies(centre_below: bool = True):
    """Both natural frequencies of a gyropendulum (centre of mass below the support) or a top (above), exactly.

    From the linearised equations of small oscillations about the vertical,
    ``J'_e·α̈ + H·β̇ ± mgl·α = 0`` and ``J'_e·β̈ − H·α̇ ± mgl·β = 0``: the characteristic
    equation, its positive roots, and the two approximations (4.2)/(4.3) as their
    limits for a fast rotor.  Returns ``(derivation, (ω₁, ω₂))`` (cached); every claimed
    identity is checked by sympy.

    Examples
    --------
    >>> d, (w1, w2) = derive_gyropendulum_frequencies()
    >>> sp.simplify(w1 * w2)
    g_pl*l*m/{J'_e}
    """
    Hp, Jp, mglp = sp.symbols(["H", J_ep.name, "mgl"], positive=True)
    s, w = sp.symbols("s omega", positive=True)
    sign = 1 if centre_below else -1
    system = sp.Matrix([[Jp * s**2 + sign * mglp, Hp * s], [-Hp * s, Jp * s**2 + sign * mglp]])
    characteristic = sp.expand(system.det())
    # s = iω: the polynomial becomes (sign·mgl − J'ω²)² − H²ω² = 0, a product of two quadratics
    on_axis = sp.expand(characteristic.subs(s, sp.I * w))
    sample = {Hp: 10, Jp: 1, mglp: 1}  # any fast rotor orders the roots
    roots = sorted((r for r in sp.solve(on_axis, w) if r.subs(sample) > 0), key=lambda r: float(r.subs(sample)))
    name = "гіромаятника (центр мас нижче точки підвісу)" if centre_below else "дзиги (центр мас вище точки опори)"
    d = Derivation(f"Частоти власних коливань {name}")
    d.step(
        r"лінеаризовані рівняння малих коливань навколо вертикалі, $\alpha, \beta \sim e^{st}$; визначник системи",
        sp.Eq(sp.Symbol(r"\Delta(s)"), characteristic),
        check=sp.Eq(system.det(), characteristic),
    )
    d.step(r"коливання без наростання: $s = i\omega$", sp.Eq(on_axis, 0))
    if len(roots) != 2:
        raise InvariantError(f"expected two positive frequencies, got {roots}")
    w1, w2 = roots
    d.step("два додатні корені", sp.Eq(sp.Symbol(r"\omega_{1,2}"), sp.Tuple(w1, w2)))
    d.step(r"їх добуток не залежить від $H$", sp.Eq(w1 * w2, mglp / Jp), check=True)
    stable = mglp / (Jp * w2)
    d.step(
        r"отже $\omega_1 = mgl/(J'_e\omega_2)$ — та сама частота без різниці близьких чисел (для швидкого ротора)",
        sp.Eq(sp.Symbol(r"\omega_1"), stable),
        check=sp.Eq(w1, stable),
    )
    w1 = stable
    slow = sp.limit(w1 * Hp, Hp, sp.oo)
    fast = sp.limit(w2 / Hp, Hp, sp.oo)
    d.step(
        r"швидкий ротор, $H \to \infty$: менша частота — (4.2)",
        sp.Eq(sp.Limit(w1 * Hp, Hp, sp.oo), mglp),
        check=sp.Eq(slow, mglp),
    )
    d.step(r"більша частота — (4.3)", sp.Eq(sp.Limit(w2 / Hp, Hp, sp.oo), 1 / Jp), check=sp.Eq(fast, 1 / Jp))
    plain = {Hp: H, Jp: J_ep, mglp: m * g_pl * l}
    return d, (w1.subs(plain), w2.subs(plain))


def exact_gyropendulum_frequencies(centre_below: bool = True) -> tuple[Formula, Formula]:
    """The exact frequencies of :func:`derive_gyropendulum_frequencies` as formulas (cached)."""
    return _exact_formulas(centre_below)


@lru_cache(maxsize=None)  # in memory: a Formula compiles its numeric function once; disk keeps the derivation
def _exact_formulas(centre_below: bool) -> tuple[Formula, Formula]:
    _, (w1, w2) = derive_gyropendulum_frequencies(centre_below)
    condition = "точно для лінеаризованих рівнянь" + (
        "" if centre_below else r"; коливання стійкі, якщо $H^2 > 4J'_e mgl$"
    )
    # H, J'_e and mgl are positive (the derivation's assumptions); the top's roots are real only while it is stable
    domain = tuple((name, "positive") for name in ("H", J_ep.name, "m", "g_pl", "l"))
    if not centre_below:
        domain += ((H**2 - 4 * J_ep * m * g_pl * l, "positive"),)
    return (
        Formula(
            "omega_1",
            w1,
            "rad/s",
            "4.2",
            "менша частота (точно)",
            domain,
            condition_uk=condition,
            section="4.1.1",
            note="точно",
        ),
        Formula(
            "omega_2",
            w2,
            "rad/s",
            "4.3",
            "більша частота (точно)",
            domain,
            condition_uk=condition,
            section="4.1.1",
            note="точно",
        ),
    )


@disk_cached
def derive_thin_rim_impact():
    """4.19*: a thin-rim rotor whose width b is halved; how nutation after an impact changes.

    Returns ``(derivation, frequency ratio, amplitude ratio)``.
    """
    r, b, delta, rho, Omega, impulse = sp.symbols("r b delta rho Omega S", positive=True)
    mass = 2 * sp.pi * r * b * delta * rho
    J = mass * r**2
    J_e = mass * r**2 / 2 + mass * b**2 / 12
    lam = J * Omega / J_e
    theta = impulse / (J * Omega)
    lam_ratio = sp.simplify(lam.subs(b, b / 2) / lam)
    theta_ratio = sp.simplify(theta.subs(b, b / 2) / theta)
    x = sp.Symbol("x", positive=True)  # b/r
    d = Derivation("Задача 4.19*: ротор-обід удвічі вужчий")
    d.step(
        r"обід радіуса $r$, ширини $b$, товщини $\delta$: маса і моменти інерції",
        sp.Eq(sp.Tuple(sp.Symbol("m"), sp.Symbol("J"), sp.Symbol("J_e")), sp.Tuple(mass, J, J_e)),
    )
    d.step(
        r"частота нутації (4.1) $\lambda = J\Omega/J_e$ і амплітуда після удару (2.19) $\vartheta_m = S/H$ "
        r"(на стільки ж зсувається й середнє положення осі)",
        sp.Eq(sp.Tuple(sp.Symbol("lambda"), sp.Symbol("vartheta_m")), sp.Tuple(sp.simplify(lam), theta)),
    )
    d.step(r"відношення частот після і до ($b \to b/2$)", sp.Eq(sp.Symbol(r"{\lambda'}/{\lambda}"), lam_ratio))
    in_x = sp.cancel(lam_ratio.subs(b, x * r))  # a rational function of x = b/r, regular at 0
    series = in_x.subs(x, 0) + sp.cancel(in_x.diff(x, 2)).subs(x, 0) / 2 * x**2
    d.step(
        r"для вузького обода ($x = b/r \ll 1$) частота майже не змінюється, наближено (для довгої труби, $b "
        r"\gg r$, відношення прямує до 4)",
        sp.Eq(sp.Symbol(r"{\lambda'}/{\lambda}"), series),
        check=sp.Eq(in_x.subs(x, 0), 1),
    )
    d.step(
        r"відношення амплітуд: маса, а з нею $H$, удвічі менші",
        sp.Eq(sp.Symbol(r"{\vartheta_m'}/{\vartheta_m}"), theta_ratio),
        check=sp.Eq(theta_ratio, 2),
    )
    return d, lam_ratio, theta_ratio


@disk_cached
def derive_gimbal_impacts():
    """4.20*: an impact about the inner axis vs the same impact about the outer axis (frames perpendicular, β = 0).

    Linearised equations of the gimbal gyroscope at β = 0 (the formula sheet's system with
    J₁ + J₂ = A): ``A·α̈ + H·β̇ = N``, ``J₃·β̈ − H·α̇ = L``.  An impulse S about an axis gives
    that axis an initial rate S/A or S/J₃.  For the rates p = α̇, q = β̇ the system is
    ``p′ = −(H/A)q``, ``q′ = (H/J₃)p``: a harmonic oscillation with λ² = H²/(AJ₃); its
    solution is written from the initial rates, integrated once, and checked against the
    equations.  Returns ``(derivation, {axis: (alpha(t), beta(t))})``.
    """
    t = sp.Symbol("t", nonnegative=True)
    A, J3, H, impulse = sp.symbols("A J_3 H S", positive=True)
    alpha, beta = sp.Function("alpha")(t), sp.Function("beta")(t)
    equations = (A * alpha.diff(t, 2) + H * beta.diff(t), J3 * beta.diff(t, 2) - H * alpha.diff(t))
    lam = H / sp.sqrt(A * J3)
    d = Derivation("Задача 4.20*: удар навколо внутрішньої і навколо зовнішньої осі")
    d.step(
        r"лінеаризовані рівняння після удару ($\beta = 0$, $A = J_1 + J_2$)",
        sp.Tuple(*(sp.Eq(e, 0) for e in equations)),
    )
    d.step(
        r"для швидкостей $p = \dot\alpha$, $q = \dot\beta$: $\ddot q = -\lambda^2 q$ — гармонічні коливання "
        r"з частотою (4.4) за $\beta^* = 0$",
        sp.Eq(sp.Symbol("lambda"), lam),
    )
    motions = {}
    for axis, (p0, q0) in (("outer", (impulse / A, 0)), ("inner", (0, impulse / J3))):
        p = p0 * sp.cos(lam * t) - H / (A * lam) * q0 * sp.sin(lam * t)
        q = q0 * sp.cos(lam * t) + H / (J3 * lam) * p0 * sp.sin(lam * t)
        a_t, b_t = (sp.integrate(r, (t, 0, t)) for r in (p, q))
        residuals = [sp.expand(e.subs({alpha: a_t, beta: b_t}).doit()) for e in equations]
        if residuals != [0, 0] or a_t.diff(t).subs(t, 0) != p0 or b_t.diff(t).subs(t, 0) != q0:
            raise InvariantError(f"4.20*: the {axis}-axis motion does not solve the equations: {residuals}")
        motions[axis] = (a_t, b_t)
        where = "зовнішньої" if axis == "outer" else "внутрішньої"
        d.step(
            f"удар навколо {where} осі: $\\dot\\alpha(0) = {expression_latex(p0)}$, $\\dot\\beta(0) = "
            f"{expression_latex(q0)}$; розв’язок (підстановка в рівняння дає нуль)",
            sp.Eq(sp.Tuple(sp.Symbol("alpha"), sp.Symbol("beta")), sp.Tuple(a_t, b_t)),
        )
    mean = {
        axis: tuple(sp.cancel(sp.integrate(q, (t, 0, 2 * sp.pi / lam)) * lam / (2 * sp.pi)) for q in m)
        for axis, m in motions.items()
    }
    d.step(
        r"середнє за період (зсув осі): удар змінює середній кут *іншої* осі на $S/H$",
        sp.Eq(
            sp.Tuple(
                *(
                    sp.Symbol(rf"{{\bar\{angle}_{{\text{{{axis}}}}}}}")
                    for axis in ("зовн", "внутр")
                    for angle in ("alpha", "beta")
                )
            ),
            sp.Tuple(*mean["outer"], *mean["inner"]),
        ),
        check=sp.Eq(sp.Tuple(*mean["outer"], *mean["inner"]), sp.Tuple(0, impulse / H, -impulse / H, 0)),
    )
    return d, motions


def gimbal_massless_limit(J2: Formula) -> sp.Expr:
    """λ of (4.4) with a given J₂ formula when the gimbal frames have no inertia and β* = 0."""
    frames = {S.J_2X: 0, S.J_1X: 0, S.J_1Y: 0, S.J_1Z: 0}
    A = S.gimbal_A.expr.subs({S.J_1: S.gimbal_J1.expr, S.J_2: J2.expr}).subs(frames).subs(S.beta_s, 0)
    J3 = S.gimbal_J3.expr.subs(frames)
    return sp.simplify(
        sp.powdenest(S.gimbal_nutation_frequency.expr.subs({S.A: A, S.J_3: J3, S.beta_s: 0}), force=True)
    )


@disk_cached
def derive_rate_gyro_vibration_error():
    """(4.13) from the rate gyro's output equation, quasi-static:
    the mean error under angular vibration about the 45° axis.

    The output angle β obeys c·β = −H(u_x cos β + u_z sin β) when the vibration is slow compared with the natural
    frequency; u_x (input axis) and u_z (spin axis) are the components of u = u_m sin νt along the 45° axis.
    To second order in u_m, the indicated rate −cβ/H differs from u_x by −H·u_x·u_z/c; its mean over a period is
    the error.  Returns ``(derivation, mean error)``.
    """
    H, c, u_m, theta = sp.symbols("H c u_m theta", positive=True)
    u_x = u_z = u_m * sp.sin(theta) / sp.sqrt(2)
    beta_1 = -H * u_x / c
    beta_2 = beta_1 - H * u_z * beta_1 / c  # u_x cos β + u_z sin β ≈ u_x + u_z β to second order
    error = sp.expand(-c * beta_2 / H - u_x)
    mean = period_average(error, (theta,))
    d = Derivation("Похибка гіротахометра від кутової вібрації (4.13)")
    d.step(
        r"складові кутової швидкості уздовж вхідної осі й осі обертання, $u = u_m\sin\nu t$ під 45°",
        sp.Eq(sp.Symbol("u_x"), u_x),
    )
    d.step(
        r"квазістатичний показ: $c\beta = -H(u_x + u_z\beta)$, до другого порядку",
        sp.Eq(sp.Symbol(r"\beta"), sp.expand(beta_2)),
    )
    d.step(r"похибка показу $-c\beta/H - u_x$", sp.Eq(sp.Symbol(r"\Delta{}u"), error))
    d.step(
        "середнє за період",
        sp.Eq(sp.Symbol(r"\langle\Delta{}u\rangle"), mean),
        check=sp.Eq(sp.Abs(mean), H * u_m**2 / (4 * c)),
    )
    return d, mean
