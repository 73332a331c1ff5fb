"""The book's approximate formulas beside the full motion: the experiments behind chapters 2 and 4.

The course's formulas — the precession law (2.20), the nutation frequency (2.18)/(4.1) and amplitudes (2.19),
(2.21), the gyropendulum's two frequencies (4.2)/(4.3), the gimbal gyroscope's nutation (4.4) and Magnus
drift (4.9), the pendulous gyrocompass's period (4.8) and velocity error (4.16) — are approximations.  Each
experiment here integrates the full equations of one model of :mod:`gyrolab.mechanics.models`, measures the
motion (:mod:`gyrolab.mechanics.measure`) and returns the measured values beside the formula's, both in SI
units, with their relative errors.  :func:`textbook_comparison` does so for the variants of tasks 2.12, 2.13
and 4.1 and adds the book's printed answers.

Examples
--------
>>> r = impulse_nutation(5e-4, 3e-4, 200.0, 0.01)
>>> round(r["lambda_error"], 4), round(r["theta_m_error"], 4)
(0.005, -0.0033)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from gyrolab.core.cache import disk_cached
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.units import Q_
from gyrolab.course.chapter2.formulas import (
    impulse_nutation_amplitude,
    nutation_frequency,
    precession_rate,
    step_nutation_amplitude,
)
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4.derivations import exact_gyropendulum_frequencies
from gyrolab.course.registry import get_task
from gyrolab.mechanics import measure
from gyrolab.mechanics.models import balanced_gyroscope, gimbal_model, gyropendulum, pendulous_gyrocompass
from gyrolab.mechanics.seam import (
    DEFAULT_RTOL,
    IntegrationError,
    Model,
    equilibrium,
    linear_modes,
    modal_state,
    simulate,
    simulate_segments,
)

__all__ = [
    "impulse_nutation",
    "step_nutation",
    "FREQUENCY_RTOL",
    "gyropendulum_frequencies",
    "gimbal_formulas",
    "gimbal_nutation",
    "gyrocompass_motion",
    "textbook_comparison",
]


def _relative(simulated, formula) -> float:
    return float(simulated / formula - 1.0)


def _rotor_model(J: float, J_e: float, M_y: float = 0.0) -> Model:
    return balanced_gyroscope().bind(J=J, J_e=J_e, M_y=M_y)


def impulse_nutation(
    J: float,
    J_e: float,
    spin: float,
    impulse: float,
    *,
    duration: float = 0.0,
    periods: float = 10.0,
    samples_per_period: int = 64,
    rtol: float = DEFAULT_RTOL,
) -> dict:
    """The balanced gyroscope spinning at ``spin`` (rad/s, about ζ₂) after an impulse of moment ``impulse`` (N·m·s).

    The impulse acts about the inner Résal axis y₂ (the fixed η at the start).  ``duration`` = 0: instantaneous —
    the initial angular-rate kick β̇(0) = S/J_e.  ``duration`` = Δt > 0: the rectangular moment pulse M_y = S/Δt
    during Δt, integrated piecewise (the integrator never steps across the switch).  The formulas assume
    Δt ≪ 2π/λ; the pulse shows what a finite Δt does.

    Measured after the impulse: the nutation frequency ``lambda`` (zero crossings of β̇) and the amplitude
    ``theta_m`` = arcsin of half the range of e_ξ (the main axis circles the angular momentum, which lies in the
    ηζ plane, so e_ξ swings between ±sin θ).  Beside them: (2.18) λ = H/J_e and (2.19) ϑ_m = S/H through
    :mod:`gyrolab.course.chapter2.formulas`, and their relative errors.  For the kick the exact values are λ = √(H² +
    S²)/J_e and θ = arctg(S/H): both errors are of order (S/H)² ∝ 1/H².

    Examples
    --------
    >>> r = impulse_nutation(5e-4, 3e-4, 200.0, 0.01)
    >>> round(r["lambda_error"], 4), round(r["theta_m_error"], 4)
    (0.005, -0.0033)
    """
    H = J * spin
    qH = Q_(H, "N*m*s")
    lam_formula = nutation_frequency.evaluate(H=qH, J_e=Q_(J_e, "kg*m^2")).to("rad/s").magnitude
    theta_formula = impulse_nutation_amplitude.evaluate(M_e_dt=Q_(impulse, "N*m*s"), H=qH).to("rad").magnitude
    period = 2 * math.pi / lam_formula
    t_end = duration + periods * period
    n_points = int(samples_per_period * t_end / period) + 1
    atol = rtol * _state_scale(theta_formula, lam_formula, spin, t_end)
    free = _rotor_model(J, J_e)
    if duration > 0:
        pulse = _rotor_model(J, J_e, M_y=impulse / duration)
        run = simulate_segments(
            [(pulse, duration), (free, t_end)],
            free.initial_state(gamma_dot=spin),
            n_points=n_points,
            rtol=rtol,
            atol=atol,
        )
    else:
        y0 = free.initial_state(beta_dot=impulse / J_e, gamma_dot=spin)
        run = simulate(free, y0, (0.0, t_end), n_points=n_points, rtol=rtol, atol=atol)
    after = run.t >= duration
    lam = measure.frequency_from_crossings(run.t[after], run["beta_dot"][after])
    theta = float(np.arcsin(min(measure.amplitude(run["e_xi"][after], detrend=None), 1.0)))
    return {
        "lambda": lam,
        "lambda_formula": lam_formula,
        "lambda_error": _relative(lam, lam_formula),
        "theta_m": theta,
        "theta_m_formula": theta_formula,
        "theta_m_error": _relative(theta, theta_formula),
        "H": H,
        "drift": run.relative_drift(),
        "run": run,
    }


def _state_scale(angle: float, rate: float, spin: float, t_end: float) -> np.ndarray:
    """Typical sizes of (α, β, γ, α̇, β̇, γ̇): atol = rtol·scale keeps tiny nutations resolved."""
    a = max(abs(angle), 1e-300)
    return np.array([a, a, max(abs(spin) * t_end, 1.0), a * rate, a * rate, max(abs(spin), 1.0)])


def step_nutation(
    J: float,
    J_e: float,
    spin: float,
    moment: float,
    *,
    periods: float = 10.0,
    samples_per_period: int = 64,
    rtol: float = DEFAULT_RTOL,
) -> dict:
    """The balanced gyroscope, spinning at ``spin``, under a moment ``moment`` (N·m) suddenly applied at t = 0.

    The moment acts about the inner Résal axis y₂, M_y = −moment·sign(spin): the main axis precesses along +α
    for either sense of the spin.  Measured: the mean precession rate (a fit of α with the nutation harmonics), the
    nutation frequency (zero crossings of β̇) and amplitude (half the range of β); formulas (2.20), (2.18), (2.21).
    """
    H = J * abs(spin)
    qH, qJe, qM = Q_(H, "N*m*s"), Q_(J_e, "kg*m^2"), Q_(abs(moment), "N*m")
    w_formula = precession_rate.evaluate(M=qM, H=qH).to("rad/s").magnitude
    lam_formula = nutation_frequency.evaluate(H=qH, J_e=qJe).to("rad/s").magnitude
    theta_formula = step_nutation_amplitude.evaluate(M=qM, J_e=qJe, H=qH).to("rad").magnitude
    period = 2 * math.pi / lam_formula
    t_end = periods * period
    model = _rotor_model(J, J_e, M_y=-moment * math.copysign(1.0, spin))
    scale = _state_scale(max(theta_formula, w_formula * t_end), lam_formula, spin, t_end)
    run = simulate(
        model,
        model.initial_state(gamma_dot=spin),
        (0.0, t_end),
        n_points=int(samples_per_period * periods) + 1,
        rtol=rtol,
        atol=rtol * scale,
    )
    lam = measure.frequency_from_crossings(run.t, run["beta_dot"])
    rate = measure.mean_rate(run.t, run["alpha"], omega=lam, harmonics=2)
    theta = measure.amplitude(run["beta"], detrend=None)
    return {
        "omega_pr": rate,
        "omega_pr_formula": w_formula,
        "omega_pr_error": _relative(abs(rate), w_formula),
        "lambda": lam,
        "lambda_formula": lam_formula,
        "lambda_error": _relative(lam, lam_formula),
        "theta_m": theta,
        "theta_m_formula": theta_formula,
        "theta_m_error": _relative(theta, theta_formula),
        "H": H,
        "drift": run.relative_drift(),
        "run": run,
    }


#: Tolerance of the frequency measurements: below the ~1e-7 to which a finite-amplitude run defines a linear frequency.
FREQUENCY_RTOL = 1e-8


def gyropendulum_frequencies(
    J: float,
    J_e: float,
    m: float,
    l: float,
    g: float,
    spin: float,
    *,
    amplitude: float = 1e-3,
    fast_periods: float = 10.0,
    slow_periods: float = 3.0,
    samples_per_period: int = 64,
    rtol: float = FREQUENCY_RTOL,
) -> dict:
    """Both natural frequencies of a gyropendulum, simulated, beside the exact linear roots and (4.2)/(4.3).

    The equilibrium — the figure axis down the vertical, spinning at ``spin`` — is linearised numerically
    (:func:`linear_modes`: the Jacobian of the full equations); each mode is then excited alone with a largest
    angle ``amplitude`` and the full nonlinear equations are integrated: the fast (nutation) mode with DOP853
    over ``fast_periods``, the slow (precession) mode with Radau over ``slow_periods`` — its step is not bound
    by the fast period (L-stable), and the modal start leaves the fast mode unexcited.  Each frequency is measured
    from the zero crossings of δ₁.

    ``rtol`` is :data:`FREQUENCY_RTOL` by default: a frequency read from zero crossings of a finite-amplitude run
    agrees with the exact linear root only to ~1e-7 (the amplitude's own effect), and 1e-8 gives the same
    frequencies as 1e-10 to that level at a quarter of the cost (the slow mode's Radau steps dominate).

    Returns ``omega_1``, ``omega_2`` (simulated), ``omega_1_exact``, ``omega_2_exact`` (the exact roots of the
    linearised equations, :func:`~gyrolab.course.chapter4.formulas.exact_gyropendulum_frequencies`),
    ``omega_1_formula``, ``omega_2_formula`` ((4.2), (4.3)), ``omega_*_linear`` (the Jacobian's), the invariants' drift
    of both runs.
    """
    H = J * spin
    values = {"H": Q_(H, "N*m*s"), "m": Q_(m, "kg"), "g_pl": Q_(g, "m/s^2"), "l": Q_(l, "m")}
    values[S.J_ep.name] = S.suspension_inertia.evaluate(J_e=Q_(J_e, "kg*m^2"), m=values["m"], l=values["l"])
    exact = [
        f.evaluate(**{p.name: values[p.name] for p in f.parameters}).to("rad/s").magnitude
        for f in exact_gyropendulum_frequencies()
    ]
    formula = [
        f.evaluate(**{p.name: values[p.name] for p in f.parameters}).to("rad/s").magnitude
        for f in (S.gyropendulum_slow_frequency, S.gyropendulum_fast_frequency)
    ]
    model = gyropendulum().bind(J=J, J_e=J_e, m=m, l=l, g=g)
    y_eq = model.initial_state(varphi_dot=spin)
    modes = linear_modes(model, y_eq)
    if len(modes) != 2:
        raise IntegrationError(f"expected two oscillatory modes of the gyropendulum, found {len(modes)}")
    out = {
        "omega_1_exact": exact[0],
        "omega_2_exact": exact[1],
        "omega_1_formula": formula[0],
        "omega_2_formula": formula[1],
        "omega_1_linear": modes[0][0],
        "omega_2_linear": modes[1][0],
        "H": H,
        "drift": {},
    }
    for key, (w, vector), periods, method in (
        ("omega_1", modes[0], slow_periods, "Radau"),
        ("omega_2", modes[1], fast_periods, "DOP853"),
    ):
        t_end = periods * 2 * math.pi / w
        scale = np.array(
            [
                amplitude,
                amplitude,
                max(spin * t_end, 1.0),
                amplitude * modes[1][0],
                amplitude * modes[1][0],
                max(spin, 1.0),
            ]
        )
        run = simulate(
            model,
            modal_state(y_eq, vector, 3, amplitude),
            (0.0, t_end),
            method=method,
            rtol=rtol,
            atol=rtol * scale,
            n_points=int(samples_per_period * periods) + 1,
        )
        out[key] = measure.frequency_from_crossings(run.t, run["delta_1"], detrend="mean")
        out[f"{key}_error"] = _relative(out[key], out[f"{key}_formula"])
        out[f"{key}_error_exact"] = _relative(out[key], out[f"{key}_exact"])
        out["drift"][key] = run.relative_drift()
        out[f"run_{key}"] = run
    return out


def gimbal_formulas(inertias: dict, J: float, J_e: float, H: float, beta_mean: float, a: float) -> dict:
    """(4.4) with the corrected J₂ and with the printed J₂, and (4.9),
    through :mod:`gyrolab.course.chapter4.formulas`."""
    kg = lambda x: Q_(x, "kg*m^2")  # noqa: E731
    q = {k: kg(v) for k, v in inertias.items()}
    beta = Q_(beta_mean, "rad")
    J1 = S.gimbal_J1.evaluate(J_2X=q["J_2X"], J_1Z=q["J_1Z"])
    J3 = S.gimbal_J3.evaluate(J_1Y=q["J_1Y"], J_e=kg(J_e))
    out = {}
    for key, J2 in (
        ("lambda", S.gimbal_J2.evaluate(J_1X=q["J_1X"], J_e=kg(J_e), J_1Z=q["J_1Z"])),
        ("lambda_printed_J2", S.gimbal_J2_printed.evaluate(J_1X=q["J_1X"], J_1Y=q["J_1Y"], J_e=kg(J_e))),
    ):
        A = S.gimbal_A.evaluate(J_1=J1, J_2=J2, **{"beta^*": beta})
        out[key] = (
            S.gimbal_nutation_frequency.evaluate(H=Q_(H, "N*m*s"), A=A, J_3=J3, **{"beta^*": beta})
            .to("rad/s")
            .magnitude
        )
    out["drift"] = (
        S.magnus_drift.evaluate(J_1=J1, a=Q_(a, "rad/s"), H=Q_(H, "N*m*s"), **{"beta^*": beta}).to("rad/s").magnitude
    )
    return out


def gimbal_nutation(
    inertias: dict,
    J: float,
    J_e: float,
    spin: float,
    beta0: float,
    kick: float,
    *,
    periods: float = 20.0,
    samples_per_period: int = 64,
    rtol: float = DEFAULT_RTOL,
) -> dict:
    """The gimbal gyroscope at β = ``beta0`` given a rate ``kick`` (rad/s) about the outer axis; its nutation and drift.

    ``inertias``: J_2X, J_1X, J_1Y, J_1Z (kg·m²).  The rotor's rate is set so that H = J·``spin``.  Measured over
    ``periods`` nutation periods: the frequency λ (zero crossings of β), the mean angle β* (the level of β), the
    amplitude a of the oscillation of α̇ (first harmonic of a fit) and the mean drift ⟨α̇⟩ (a fit of α with the
    nutation harmonics).  Beside them (4.4) at the measured β* — with the J₂ from the kinetic energy and with the
    printed J₂ — and (4.9) at the measured β*, a.
    """
    model = gimbal_model().bind(J=J, J_e=J_e, **inertias)
    H = J * spin
    first = gimbal_formulas(inertias, J, J_e, H, beta0, kick)
    t_end = periods * 2 * math.pi / first["lambda"]
    y0 = model.initial_state(beta=beta0, alpha_dot=kick, gamma_dot=spin - kick * math.sin(beta0))
    amp = max(abs(kick) / first["lambda"], 1e-300)
    scale = np.array([amp, amp, max(spin * t_end, 1.0), abs(kick) or 1.0, abs(kick) or 1.0, max(spin, 1.0)])
    run = simulate(
        model, y0, (0.0, t_end), rtol=rtol, atol=rtol * scale, n_points=int(samples_per_period * periods) + 1
    )
    lam = measure.frequency_from_crossings(run.t, run["beta"], detrend="mean")
    beta_mean = measure.mean_level(run.t, run["beta"], omega=lam, harmonics=3)
    a = measure.sine_fit(run.t, run["alpha_dot"], lam, harmonics=3)["amplitude"]
    drift = measure.mean_rate(run.t, run["alpha"], omega=lam, harmonics=3)
    f = gimbal_formulas(inertias, J, J_e, H, beta_mean, a)
    return {
        "lambda": lam,
        "lambda_formula": f["lambda"],
        "lambda_error": _relative(lam, f["lambda"]),
        "lambda_printed_J2": f["lambda_printed_J2"],
        "lambda_printed_J2_error": _relative(lam, f["lambda_printed_J2"]),
        "beta_mean": beta_mean,
        "a": a,
        "drift": drift,
        "drift_formula": f["drift"],
        "drift_error": _relative(drift, f["drift"]),
        "H": H,
        "invariant_drift": run.relative_drift(),
        "run": run,
    }


def gyrocompass_motion(
    H: float,
    m: float,
    l: float,
    g: float,
    omega: float,
    latitude: float,
    R: float,
    *,
    V_N: float = 0.0,
    offset: float = math.radians(1.0),
    periods: float = 5.0,
    samples_per_period: int = 64,
    rtol: float = DEFAULT_RTOL,
) -> dict:
    """The pendulous gyrocompass started ``offset`` (rad) east of its equilibrium; its period and mean heading.

    The equilibrium (α*, β*) is found from the nonlinear equations (α* ≠ 0 when the base moves north with
    ``V_N``), the oscillation about it is integrated, and the frequency (zero crossings of α) and the mean
    heading ⟨α⟩ are measured.  Beside them: (4.8) ω₀ ≈ √(m g l ω cos φ / H), the Jacobian's linear frequency
    √((mgl/H + ω cos φ)·ω cos φ) (the term ω cos φ that (4.8) neglects), and (4.16) β* = −V_N/(R ω cos φ)
    (the book calls the heading error β*).  ``latitude`` in rad, ``omega`` the planet's rate, SI units.
    """
    model = pendulous_gyrocompass().bind(H=H, m=m, g_pl=g, l=l, omega_pl=omega, R_pl=R, varphi=latitude, V_N=V_N)
    y_eq = equilibrium(model, np.zeros(2), rate_scale=omega)
    modes = linear_modes(model, y_eq)
    w_linear = modes[0][0]
    phi = Q_(latitude, "rad")
    w_formula = (
        S.pendulous_compass_frequency.evaluate(
            m=Q_(m, "kg"), g_pl=Q_(g, "m/s^2"), l=Q_(l, "m"), omega_pl=Q_(omega, "rad/s"), varphi=phi, H=Q_(H, "N*m*s")
        )
        .to("rad/s")
        .magnitude
    )
    error_formula = (
        S.compass_velocity_error.evaluate(
            V_N=Q_(V_N, "m/s"), R_pl=Q_(R, "m"), omega_pl=Q_(omega, "rad/s"), varphi_g=phi
        )
        .to("rad")
        .magnitude
    )
    t_end = periods * 2 * math.pi / w_linear
    y0 = y_eq + np.array([offset, 0.0])
    run = simulate(
        model,
        y0,
        (0.0, t_end),
        rtol=rtol,
        atol=rtol * np.array([abs(offset), abs(offset)]),
        n_points=int(samples_per_period * periods) + 1,
    )
    w = measure.frequency_from_crossings(run.t, run["alpha"], detrend="mean")
    heading = measure.mean_level(run.t, run["alpha"], omega=w, harmonics=3)
    return {
        "omega_0": w,
        "omega_0_formula": w_formula,
        "omega_0_linear": w_linear,
        "omega_0_error": _relative(w, w_formula),
        "period": 2 * math.pi / w,
        "period_formula": 2 * math.pi / w_formula,
        "heading": heading,
        "heading_equilibrium": float(y_eq[0]),
        "tilt_equilibrium": float(y_eq[1]),
        "heading_formula": error_formula,
        "heading_error": _relative(heading, error_formula) if error_formula else float("nan"),
        "run": run,
    }


@dataclass(frozen=True)
class ComparisonRow:
    """One quantity of a textbook variant: simulated, by the approximate formula, as printed (all in ``unit``)."""

    quantity: str
    label_uk: str
    unit: str
    simulated: float
    formula: float
    printed: float | None = None
    other: dict = field(default_factory=dict)
    note_uk: str = ""

    @property
    def relative_error(self) -> float:
        """(simulated − formula)/formula."""
        return self.simulated / self.formula - 1.0


@dataclass(frozen=True)
class SimulationComparison:
    """The simulated values of one textbook variant beside the formulas and the printed answers."""

    task_id: str
    variant: str
    rows: tuple

    def row(self, quantity: str) -> ComparisonRow:
        for r in self.rows:
            if r.quantity == quantity:
                return r
        raise KeyError(f"no quantity {quantity!r}; have {', '.join(r.quantity for r in self.rows)}")


def _printed(task, variant: str, quantity: str):
    entry = task.printed_answers().get(str(variant), {}).get(quantity)
    return None if entry is None else float(entry[0].value)


def _given(solution, symbol: str):
    for g in solution.given:
        if g.symbol == symbol:
            return g.value
    raise KeyError(f"task {solution.task_id} has no given {symbol!r}")


def _si(q, unit: str) -> float:
    return float(q.to(unit).magnitude)


@disk_cached
def textbook_comparison(task_id: str, variant) -> SimulationComparison:
    """Simulate a variant of task 2.12, 2.13 or 4.1 and set the measured values beside the formulas and the book.

    * 2.12: the kick (Δt → 0, the formulas' assumption) and the rectangular pulse of the given Δt;
    * 2.13: the suddenly applied moment;
    * 4.1: both frequencies (the printed answers are errata: π was dropped converting rpm to rad/s).

    Examples
    --------
    >>> c = textbook_comparison("2.13", "1")
    >>> abs(c.row("omega_pr").relative_error) < 1e-6, c.row("omega_pr").printed
    (True, 262.0)
    """
    task = get_task(task_id)
    variant = task.check_variant(variant)
    sol = task.solve(variant)
    res = sol.results
    J, J_e = _si(_given(sol, "J"), "kg*m^2"), _si(_given(sol, "J_e"), "kg*m^2")
    spin = _si(res["Omega"], "rad/s")
    hz = 1 / (2 * math.pi)
    arcsec = 180 / math.pi * 3600
    if task_id == "2.12":
        S_ = _si(res["M_e_dt"], "N*m*s")
        dt = _si(_given(sol, "Delta_t"), "s")
        kick = impulse_nutation(J, J_e, spin, S_)
        pulse = impulse_nutation(J, J_e, spin, S_, duration=dt)
        lam_dt = kick["lambda_formula"] * dt
        rows = (
            ComparisonRow(
                "f",
                "частота нутації f = λ/2π",
                "Hz",
                kick["lambda"] * hz,
                _si(res["f"], "Hz"),
                _printed(task, variant, "f"),
                {"імпульс тривалістю Δt": pulse["lambda"] * hz},
            ),
            ComparisonRow(
                "theta_m",
                "амплітуда нутації ϑₘ",
                "arcsec",
                kick["theta_m"] * arcsec,
                _si(res["theta_m"], "arcsec"),
                _printed(task, variant, "theta_m"),
                {"імпульс тривалістю Δt": pulse["theta_m"] * arcsec},
                f"λΔt = {reader_text(lam_dt, '.3g')}, а формула (2.19) вимагає λΔt ≪ 1; прямокутний імпульс "
                "дає ϑₘ|sin(λΔt/2)/(λΔt/2)|",
            ),
        )
    elif task_id == "2.13":
        M = _si(_given(sol, "M"), "N*m")
        r = step_nutation(J, J_e, spin, M)
        rows = (
            ComparisonRow(
                "f",
                "частота нутації f = λ/2π",
                "Hz",
                r["lambda"] * hz,
                _si(res["f"], "Hz"),
                _printed(task, variant, "f"),
            ),
            ComparisonRow(
                "theta_m",
                "амплітуда нутації ϑₘ",
                "arcsec",
                r["theta_m"] * arcsec,
                _si(res["theta_m"], "arcsec"),
                _printed(task, variant, "theta_m"),
            ),
            ComparisonRow(
                "omega_pr",
                "кутова швидкість прецесії",
                "deg/h",
                abs(r["omega_pr"]) * 180 / math.pi * 3600,
                _si(res["omega_pr"], "deg/h"),
                _printed(task, variant, "omega_pr"),
            ),
        )
    elif task_id == "4.1":
        m, l, g = _si(_given(sol, "m"), "kg"), _si(_given(sol, "l"), "m"), _si(_given(sol, "g_pl"), "m/s^2")
        r = gyropendulum_frequencies(J, J_e, m, l, g, spin)
        lost = "π загублено під час переведення об/хв у рад/с, тобто в H (помилка у відповідях практикуму)"
        rows = tuple(
            ComparisonRow(
                k,
                label,
                "rad/s",
                r[k],
                _si(res[k], "rad/s"),
                _printed(task, variant, k),
                {"точний корінь лінійних рівнянь": r[f"{k}_exact"]},
                f"надруковане в π разів {how}: {lost}",
            )
            for k, label, how in (
                ("omega_1", "менша частота ω₁ (4.2)", "більше"),
                ("omega_2", "більша частота ω₂ (4.3)", "менше"),
            )
        )
    else:
        raise ValueError(f"textbook comparisons exist for tasks 2.12, 2.13 and 4.1, got {task_id!r}")
    return SimulationComparison(task_id, variant, rows)
