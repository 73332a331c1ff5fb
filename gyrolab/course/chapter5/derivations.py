"""Derivations of «Поза практикумом»: the formulas of :mod:`.formulas` from the full models' own equations.

* :func:`compass_dimensions`, :func:`float_dimensions` — every term of the models' equations checked by the units
  system (:func:`gyrolab.mechanics.dimensions.check_dimensions`);
* :func:`linear_compass` — the settling compass's equations of :func:`gyrolab.mechanics.instruments.compass_equations`
  to first order in α, β, V_N, a_N and the tilt ω_pl sin φ/K of its equilibrium;
* :func:`derive_settling_compass` — from them: the characteristic equation, ω₀, ζ, the envelope's rate, the
  equilibrium and its damping error, the axis's jump in a short manoeuvre (the first- and second-kind ballistic
  deviations, the Schuler condition), each identity checked by sympy against :mod:`.formulas`;
* :func:`derive_integrating_gyro` — the floated gyro's equation linearised, solved (sympy's ``dsolve``) for a step
  and a ramp of the input rate, set against :mod:`.formulas`;
* :func:`derive_coning` — coning: the body rates of the coning attitude (its quaternion), the rectified rate, and
  the drift of the one- and two-sample attitude algorithms from Bortz's equation, set against :mod:`.formulas`.

Examples
--------
>>> compass_dimensions(), float_dimensions()
([6, 4, 2], [5])
>>> d = derive_settling_compass()
>>> d.title
'Гірокомпас з ексцентричним демпфером: лінійна теорія'
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation
from gyrolab.core.invariants import check
from gyrolab.course.chapter5 import formulas as F
from gyrolab.mechanics.dimensions import check_dimensions
from gyrolab.mechanics.instruments import COMPASS_UNITS, FLOAT_UNITS, compass_equations, float_equation

__all__ = [
    "compass_dimensions",
    "float_dimensions",
    "linear_compass",
    "derive_settling_compass",
    "derive_integrating_gyro",
    "derive_coning",
]

_t = sp.Symbol("t")


def _units(table: dict) -> dict:
    return {**table, _t: "s"}


def compass_dimensions() -> list:
    """How many terms of each residual of the settling compass were checked (N·m, N·m, m/s²); raises on a wrong one."""
    residuals, _, _ = compass_equations()
    units = _units(COMPASS_UNITS)
    out = []
    for k, (residual, expected) in enumerate(zip(residuals, ("N*m", "N*m", "m/s^2"))):
        terms = check_dimensions(residual, units, expected, name=f"рівняння {k + 1} гірокомпаса")
        out.append(len(terms))
    return out


def float_dimensions() -> list:
    """How many terms of the floated gyro's equation (N·m) were checked; raises on a wrong one."""
    residual, _ = float_equation()
    return [len(check_dimensions(residual, _units(FLOAT_UNITS), "N*m", name="рівняння поплавця"))]


def linear_compass() -> tuple:
    """(α̇, β̇) to first order: α, β, V_N, a_N, ω_pl sin φ and ε·a_N small (a bookkeeping factor λ, kept to λ¹).

    Returns ``(rates, (alpha, beta, V_N, a_N))``: sympy expressions of plain symbols.
    """
    residuals, (alpha, beta, V_N), _ = compass_equations()
    a, b, V, A, lam = sp.symbols("alpha beta V_N a_N lambda")
    ad, bd = sp.symbols("alpha_dot beta_dot")
    names = {s.name: s for r in residuals for s in r.free_symbols}
    phi = names["varphi"]
    w = names["omega_pl"]
    plain = [
        r.subs({alpha.diff(_t): ad, beta.diff(_t): bd}).subs({alpha: a, beta: b, V_N: V}).subs(names["a_N"], A)
        for r in residuals[:2]
    ]
    small = {a: lam * a, b: lam * b, V: lam * V, A: lam * A, sp.sin(phi): lam * sp.sin(phi), ad: lam * ad, bd: lam * bd}
    rates = []
    solved = sp.solve(plain, [ad, bd], dict=True)[0]
    for rate in (solved[ad], solved[bd]):
        scaled = rate.subs(sp.tan(phi), sp.sin(phi) / sp.cos(phi)).xreplace(small)
        # every term is small: the rate vanishes at λ = 0, and its first order is the λ-derivative there (what
        # sp.series(scaled / λ, λ, 0, 1) gives, term for term, in 0.01–0.02 s instead of 0.8–0.9 s a rate)
        order_0 = scaled.subs(lam, 0)
        check(order_0 == 0, f"the linear compass: a rate has a term of order 0, {order_0}")
        first = sp.diff(scaled, lam).subs(lam, 0)
        rates.append(sp.expand(first.subs(names["V_E"], 0)))
    check(all(r.has(w) for r in rates), "the linear compass lost the planet's rate")
    return tuple(rates), (a, b, V, A)


@disk_cached
def derive_settling_compass() -> Derivation:
    """The linear theory of the settling compass, each step checked against the model's own linearised equations."""
    (rate_a, rate_b), (a, b, V, A) = linear_compass()
    H, m, g, l, R, w, phi, eps = (
        sp.Symbol(n) for n in ("H", "m", "g_pl", "l", "R_pl", "omega_pl", "varphi", "epsilon_d")
    )
    sym = {s.name: s for s in (rate_a.free_symbols | rate_b.free_symbols)}
    H, m, g, l, R, w, phi, eps = (sym.get(x.name, x) for x in (H, m, g, l, R, w, phi, eps))
    to_formula = {
        sym[n]: getattr(F, n) for n in ("H", "m", "g_pl", "l", "R_pl", "omega_pl", "varphi", "epsilon_d") if n in sym
    }
    W, K = w * sp.cos(phi), m * g * l / H
    s = sp.Symbol("s")
    d = Derivation("Гірокомпас з ексцентричним демпфером: лінійна теорія")
    d.step(
        r"рівняння гірокомпаса, лінеаризовані (малі $\alpha$, $\beta$, $V_N$, $a_N$, $\omega_{pl}\sin\varphi$)",
        sp.Eq(
            sp.Matrix([sp.Symbol(r"\dot\alpha"), sp.Symbol(r"\dot\beta")]), sp.Matrix([rate_a, rate_b]), evaluate=False
        ),
    )
    homogeneous = sp.Matrix([rate_a, rate_b]).subs({V: 0, A: 0, sp.sin(phi): 0}).jacobian([a, b])
    char = sp.expand((s * sp.eye(2) - homogeneous).det())
    d.step(
        r"характеристичне рівняння: $s^2 + 2\zeta\omega_0 s + \omega_0^2 = 0$",
        sp.Eq(char, 0),
        check=sp.Eq(char, s**2 + eps * K * s + W * (K + W)),
    )
    omega0 = F.damped_compass_frequency.expr.xreplace({v: k for k, v in to_formula.items()})
    zeta = F.compass_damping_ratio.expr.xreplace({v: k for k, v in to_formula.items()})
    d.step(
        r"частота $\omega_0$", sp.Eq(sp.Symbol(r"\omega_0") ** 2, omega0**2), check=sp.Eq(omega0**2, char.subs(s, 0))
    )
    d.step(
        r"відносне загасання $\zeta$",
        sp.Eq(sp.Symbol(r"\zeta"), zeta),
        check=sp.Eq(2 * zeta * omega0, char.diff(s).subs(s, 0)),
    )
    d.step(
        r"обвідна спадає як $e^{-\zeta\omega_0 t}$",
        sp.Eq(sp.Symbol(r"\zeta\omega_0"), eps * K / 2),
        check=sp.Eq(zeta * omega0, eps * K / 2),
    )
    equilibrium = sp.solve([rate_a, rate_b], [a, b], dict=True)[0]
    error = F.damping_error.expr.xreplace({v: k for k, v in to_formula.items()})
    d.step(
        r"рівновага на нерухомій основі: азимут відхилено на схід на $\alpha_з$",
        sp.Eq(sp.Symbol(r"\alpha^*"), equilibrium[a].subs({V: 0, A: 0})),
        check=sp.Eq(equilibrium[a].subs({V: 0, A: 0}), error),
    )
    shift = sp.diff(equilibrium[a], V)
    d.step(
        r"рух на північ зсуває рівновагу на $-V_N/(R\omega\cos\varphi)$ (4.16)",
        sp.Eq(sp.Symbol(r"\partial\alpha^*/\partial V_N"), shift),
        check=sp.Eq(shift, -1 / (R * W)),
    )
    # A short manoeuvre: over its duration only the a_N terms count; ∫a_N dt = ΔV
    dV = sp.Symbol("Delta_V")
    jump_a, jump_b = sp.diff(rate_a, A) * dV, sp.diff(rate_b, A) * dV
    first = F.first_kind_deviation.expr.xreplace({v: k for k, v in to_formula.items()}).subs(F.Delta_V, dV)
    d.step(r"за короткий маневр вісь повертається на $\Delta\alpha$", sp.Eq(sp.Symbol(r"\Delta\alpha"), jump_a))
    d.step(
        r"нова рівновага мінус положення осі після маневру — балістична девіація першого роду",
        sp.Eq(sp.Symbol(r"\alpha_{\mathrm{I}}"), first),
        check=sp.Eq(first, -(jump_a - shift * dV)),
    )
    tuned = F.schuler_momentum.expr.xreplace({v: k for k, v in to_formula.items()})
    check(sp.simplify(first.subs(H, tuned)) == 0, "the first-kind deviation does not vanish at H = mlRω cos φ")
    d.step(
        r"вона зникає, коли $H = H_{\text{Sh}}$; тоді $\omega_0^2 = g/R + (\omega_{pl}\cos\varphi)^2$",
        sp.Eq(sp.Symbol(r"H_{\text{Sh}}"), tuned),
        check=sp.Eq((omega0**2).subs(H, tuned), g / R + W**2),
    )
    d.step(
        r"демпфер нахиляє вісь на $\Delta\beta$ — звідси девіація другого роду",
        sp.Eq(sp.Symbol(r"\Delta\beta"), jump_b),
        check=sp.Eq(jump_b, -eps * m * l * dV / H),
    )
    # the free motion from (0, Δβ): α = −Δβ (W + K)/ω_d · e^{−σt} sin ω_d t; its first extremum
    tt, db = sp.Symbol("t", positive=True), sp.Symbol("Delta_beta")
    sigma, wd = eps * K / 2, sp.sqrt(omega0**2 - (eps * K / 2) ** 2)
    alpha_t = -db * (W + K) / wd * sp.exp(-sigma * tt) * sp.sin(wd * tt)
    beta_t = -sp.diff(alpha_t, tt) / (W + K)  # β follows from α̇ = −(W + K)β
    residual = sp.diff(beta_t, tt) - homogeneous[1, 0] * alpha_t - homogeneous[1, 1] * beta_t
    residual = residual.rewrite(sp.exp)  # a rational function of exponentials: cancel proves it zero, else simplify
    check(
        sp.cancel(residual) == 0 or sp.simplify(residual) == 0,
        "the free motion from (0, Δβ) does not satisfy the β equation",
    )
    d.step(
        r"вільний рух з $(0, \Delta\beta)$ (задовольняє обидва рівняння)",
        sp.Eq(sp.Symbol(r"\alpha(t)"), alpha_t),
    )
    check(sp.simplify(beta_t.subs(tt, 0) - db) == 0, "the free motion does not start from Δβ")
    return d


@disk_cached
def derive_integrating_gyro() -> Derivation:
    """The floated gyro's equation linearised and solved for a step and a ramp of the input rate (c = 0)."""
    residual, theta = float_equation()
    names = {s.name: s for s in residual.free_symbols}
    H, J, D, c, w0, k = (names[n] for n in ("H", "J", "D", "c", "omega_in", "k_in"))
    lam = sp.Symbol("lambda")
    small = residual.subs(theta, lam * theta).doit()
    # the λ¹ coefficient of the expansion about λ = 0: the λ-derivative there (as sp.series gives it, faster)
    linear = sp.expand(sp.diff(small.subs({w0: lam * w0, k: lam * k}), lam).subs(lam, 0))
    d = Derivation("Інтегрувальний гіроскоп: рівняння поплавця та його розв’язки")
    d.step(
        r"рівняння поплавця, лінеаризоване (малі $\theta$ і $\omega$)",
        sp.Eq(linear, 0),
        check=sp.Eq(linear, J * theta.diff(_t, 2) + D * theta.diff(_t) + c * theta - H * (w0 + k * _t)),
    )
    for name, inputs, formula in (
        ("стрибок", {k: 0}, F.step_response),
        ("лінійне зростання", {w0: 0}, F.ramp_response),
    ):
        ode = linear.subs({c: 0, **inputs})
        sol = sp.dsolve(ode, theta, ics={theta.subs(_t, 0): 0, theta.diff(_t).subs(_t, 0): 0}).rhs
        ours = formula.expr.xreplace({F.H: H, F.J: J, F.D: D, F.omega_in: w0, F.k_in: k, F.t: _t})
        d.step(
            f"{name} вхідної кутової швидкості, з нульового стану",
            sp.Eq(theta, ours),
            check=sp.Eq(sp.expand(sol.rewrite(sp.exp)), sp.expand(ours)),
        )
    positive = {x: sp.Symbol(x.name, positive=True) for x in (F.D, F.J, F.t)}
    rate = sp.limit(sp.diff(F.step_response.expr.xreplace(positive), positive[F.t]), positive[F.t], sp.oo)
    rate = rate.xreplace({v: k for k, v in positive.items()})
    d.step(
        r"після перехідного процесу $\dot\theta = (H/D)\,\omega$",
        sp.Eq(sp.Symbol(r"\dot\theta"), rate),
        check=sp.Eq(rate, F.integrating_gain.expr * F.omega_in),
    )
    return d


def _quaternion_product(p: sp.Matrix, q: sp.Matrix) -> sp.Matrix:
    """p ⊗ q of quaternions (scalar first)."""
    pv, qv = p[1:, 0], q[1:, 0]
    return sp.Matrix([p[0] * q[0] - pv.dot(qv), *(p[0] * qv + q[0] * pv + pv.cross(qv))])


@disk_cached
def derive_coning() -> Derivation:
    """Coning: the body turned by α about an axis that turns in its y–z plane at Ω (from y towards −z: the rectified
    rate is then positive about x). The body rates from the attitude's
    quaternion; the rectified rate; the drift of the one- and two-sample algorithms (the rotation vector of a step by
    Bortz's equation to second order, φ = Δθ + ½∫θ × ω dt, against what each algorithm takes for it)."""
    W, a, h = F.Omega_con, F.alpha_con, F.h_step
    per_step = {F.gamma_step: F.coning_step_angle.expr}  # γ_h = Ω_кон h
    t0, tau = sp.symbols("t_0 tau")
    half = a / 2
    q = sp.Matrix([sp.cos(half), 0, sp.sin(half) * sp.cos(W * _t), -sp.sin(half) * sp.sin(W * _t)])
    conjugate = sp.Matrix([q[0], -q[1], -q[2], -q[3]])
    product = 2 * _quaternion_product(conjugate, q.diff(_t))
    check(sp.simplify(product[0]) == 0, f"the scalar part of 2 q̄ ⊗ q̇ is {product[0]}, not 0: q is no unit quaternion")
    rates = product[1:, 0]
    omega = sp.Matrix([W * (1 - sp.cos(a)), -W * sp.sin(a) * sp.sin(W * _t), -W * sp.sin(a) * sp.cos(W * _t)])
    d = Derivation("Конічний рух: кутова швидкість тіла і дрейф алгоритму орієнтації")
    d.step(
        r"кватерніон орієнтації: поворот на $\alpha_{\text{кон}}$ навколо осі "
        r"$(0,\ \cos\Omega_{\text{кон}} t,\ -\sin\Omega_{\text{кон}} t)$",
        sp.Eq(sp.Symbol("q"), q, evaluate=False),
    )
    d.step(
        "кутова швидкість в осях тіла (з кватерніона і його похідної)",
        sp.Eq(sp.Symbol(r"\boldsymbol\omega"), omega, evaluate=False),
        check=sp.Eq(sp.Matrix(rates).applyfunc(sp.expand_trig), omega.applyfunc(sp.expand_trig), evaluate=False),
    )
    d.step(
        r"складова вздовж осі конуса стала, хоча тіло навколо неї в середньому не повертається",
        sp.Eq(sp.Symbol(F.coning_rectified_rate.symbol), omega[0]),
        check=sp.Eq(omega[0], F.coning_rectified_rate.expr),
    )
    # integrated with Ω, h positive (sympy's integrals are otherwise piecewise in Ω = 0), then given back their names
    Wp, hp = sp.Symbol(W.name, positive=True), sp.Symbol(h.name, positive=True)
    back = {Wp: W, hp: h}
    omega_p = omega.xreplace({W: Wp})
    theta = omega_p.subs(_t, tau).integrate((tau, t0, _t))
    cross = sp.simplify(theta.cross(omega_p)[0]).xreplace(back)
    d.step(
        r"$(\boldsymbol\theta \times \boldsymbol\omega)_x$, де $\boldsymbol\theta$ — приріст кута "
        r"від початку кроку $t_0$",
        sp.Eq(sp.Symbol(r"(\boldsymbol\theta\times\boldsymbol\omega)_x"), cross),
        check=sp.Eq(cross, -W * sp.sin(a) ** 2 * (1 - sp.cos(W * (_t - t0)))),
    )
    d.step(
        "кут, на який вісь повороту корпусу обертається за крок",
        sp.Eq(sp.Symbol(F.coning_step_angle.symbol), F.coning_step_angle.expr),
    )
    missed = (sp.integrate(cross.xreplace({W: Wp}), (_t, t0, t0 + hp)) / 2).xreplace(back)
    d.step(
        r"один приріст на крок губить член рівняння Бортца, половину інтеграла "
        r"$\boldsymbol\theta\times\boldsymbol\omega$ за крок, однаковий на кожному кроці: орієнтація щокроку "
        r"відходить на мінус цей член, дрейф",
        sp.Eq(sp.Symbol(F.coning_drift_one_sample.symbol), F.coning_drift_one_sample.expr),
        check=sp.Eq(-missed / h, F.coning_drift_one_sample.expr.xreplace(per_step)),
    )
    first = omega_p.integrate((_t, t0, t0 + hp / 2))
    second = omega_p.integrate((_t, t0 + hp / 2, t0 + hp))
    correction = (sp.Rational(2, 3) * first.cross(second)[0]).xreplace(back)
    d.step(
        r"поправка двох приростів $\tfrac23(\Delta\boldsymbol\theta_1\times\Delta\boldsymbol\theta_2)_x$ "
        r"забирає майже весь цей член: дрейф",
        sp.Eq(sp.Symbol(F.coning_drift_two_sample.symbol), F.coning_drift_two_sample.expr),
        check=sp.Eq((correction - missed) / h, F.coning_drift_two_sample.expr.xreplace(per_step)),
    )
    for name, formula, order, leading in (
        ("одного приросту", F.coning_drift_one_sample, 3, W**3 * h**2 * sp.sin(a) ** 2 / 12),
        ("двох приростів", F.coning_drift_two_sample, 5, W**5 * h**4 * sp.sin(a) ** 2 / 960),
    ):
        series = sp.series(formula.expr.xreplace(per_step), h, 0, order).removeO()
        d.step(
            f"за малого кроку (ряд за степенями $h$): дрейф {name}",
            sp.Eq(sp.Symbol(formula.symbol), leading + sp.Order(h ** (order + 1)), evaluate=False),
            check=sp.Eq(sp.expand(series), leading),
        )
    return d
