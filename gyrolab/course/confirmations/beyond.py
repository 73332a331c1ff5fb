"""«Поза практикумом» beside the full motion: the settling compass, the manoeuvre, the rate-integrating gyro, coning.

Each experiment integrates the nonlinear equations of :mod:`gyrolab.mechanics.instruments` (scipy's ``solve_ivp``,
DOP853) and measures the motion; beside every measured value stands the formula of
:mod:`gyrolab.course.chapter5.formulas` (derived in :mod:`gyrolab.course.chapter5.derivations`), both in SI units.

The instruments: the chapter 4 reference instrument (task 4.1, variant 1: m = 0,5 кг, l = 2 см, H = JΩ, latitude
45°, the Earth) — and the same pendulum with the rotor's H raised to Schuler's H = mlRω cos φ; the damper's offset
ratio ε = s/d = 0,03 is our choice (:data:`EPSILON`).

Coning (:func:`coning`) is no equation to integrate: its attitude is known exactly (the quaternion of
:func:`gyrolab.course.chapter5.derivations.derive_coning`), and so are the gyros' angle increments over every step
(the integrals of its body rates); the strapdown algorithm of :mod:`gyrolab.mechanics.strapdown` composes them, and
the drift is measured between the attitude it computes and the true one.

Examples
--------
>>> c = compass()
>>> round(c["H"], 4), round(c["H_Sh"], 3)
(1.5708, 3.289)
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.optimize import fsolve
from scipy.spatial.transform import Rotation

from gyrolab.core.cache import disk_cached
from gyrolab.core.invariants import check
from gyrolab.core.tables import read_table
from gyrolab.core.units import Q_
from gyrolab.course.chapter4.tasks import planet_angular_rate, reference_instrument
from gyrolab.course.chapter5 import formulas as F
from gyrolab.course.planets import get_planet
from gyrolab.mechanics.instruments import float_gyro, settling_gyrocompass
from gyrolab.mechanics.seam import IntegrationError, Trajectory, jacobian, simulate
from gyrolab.mechanics.strapdown import compose, drift_rate, two_sample

__all__ = [
    "EPSILON",
    "MANOEUVRE",
    "FLOAT",
    "compass",
    "compass_formulas",
    "compass_model",
    "equilibrium",
    "settling_run",
    "settling",
    "damping_error_over_latitude",
    "manoeuvre_run",
    "manoeuvre",
    "integrating_response",
    "CONING",
    "coning_attitude",
    "coning_increments",
    "coning",
    "settling_spiral_data",
    "manoeuvre_data",
    "integrating_gyro_data",
]

_CONING_TABLE = read_table("tasks_5_4.csv")
#: The damper's offset ratio s/d (our choice: a pin offset 3 % of its depth below the axis).
EPSILON = 0.03
#: The manoeuvre: the north velocity rises by ΔV m/s at a constant acceleration over t_a s.
MANOEUVRE = {"Delta_V": 10.0, "t_a": 60.0}
#: Coning, the page's example: variant 1 of task 5.4 (tasks_5_4.csv) — the cone's frequency f_кон Гц and half-angle
#: α_кон кутових хвилин, the rate f_дискр Гц at which the algorithm takes the gyros' increments.
CONING = {
    name: float(_CONING_TABLE.quantity(_CONING_TABLE.row("variant", "1"), column).to(unit).magnitude)
    for name, column, unit in (
        ("f_con", "f_con", "Hz"),
        ("alpha_arcmin", "alpha_con", "arcmin"),
        ("f_samp", "f_samp", "Hz"),
    )
}
#: The floated gyro (our choice, a small instrument): H N·m·s, J, A, C kg·m², D N·m·s (τ = 10 мс, H/D = 2),
#: and the stiffness c N·m of a rate gyro with the same float, for contrast.
FLOAT = {"H": 0.02, "J": 1e-4, "A": 1.2e-4, "C": 0.8e-4, "D": 0.01, "c": 0.2}


@lru_cache(maxsize=None)
def compass() -> dict:
    """The reference instrument's pendulum on the Earth, SI: m, l, g, R, ω, φ, its H and Schuler's H = mlRω cos φ."""
    ref = reference_instrument()
    earth = get_planet("earth")
    out = {
        "m": ref["m"][0].to("kg").magnitude,
        "l": ref["l"][0].to("m").magnitude,
        "varphi": ref["varphi"][0].to("rad").magnitude,
        "g": earth.gravity.to("m/s^2").magnitude,
        "R": earth.radius.to("m").magnitude,
        "omega": planet_angular_rate(earth).to("rad/s").magnitude,
    }
    out["H"] = (ref["J"][0] * ref["n"][0]).to("N*m*s").magnitude
    out["H_Sh"] = out["m"] * out["l"] * out["R"] * out["omega"] * math.cos(out["varphi"])
    return out


def compass_model(H: float, epsilon: float, latitude: float | None = None, **more):
    """The settling compass bound to :func:`compass`'s pendulum with rotor ``H``, offset ratio ``epsilon``."""
    c = compass()
    phi = c["varphi"] if latitude is None else latitude
    return settling_gyrocompass().bind(
        H=H, m=c["m"], g_pl=c["g"], l=c["l"], omega_pl=c["omega"], R_pl=c["R"], varphi=phi, epsilon_d=epsilon, **more
    )


def compass_formulas(H: float, epsilon: float, latitude: float | None = None, Delta_V: float = 0.0) -> dict:
    """Every compass formula of :mod:`.formulas` for this compass, SI (rad, s)."""
    c = compass()
    phi = c["varphi"] if latitude is None else latitude
    q = {
        "H": Q_(H, "N*m*s"),
        "m": Q_(c["m"], "kg"),
        "g_pl": Q_(c["g"], "m/s^2"),
        "l": Q_(c["l"], "m"),
        "omega_pl": Q_(c["omega"], "rad/s"),
        "R_pl": Q_(c["R"], "m"),
        "varphi": Q_(phi, "rad"),
        "epsilon_d": Q_(epsilon, ""),
        "Delta_V": Q_(Delta_V, "m/s"),
    }

    def value(formula, unit, **extra):
        names = {s.name for s in formula.parameters}
        return formula.evaluate(**{k: v for k, v in {**q, **extra}.items() if k in names}).to(unit).magnitude

    zeta = value(F.compass_damping_ratio, "")
    out = {"omega_0": value(F.damped_compass_frequency, "rad/s"), "zeta": zeta}
    out["factor"] = value(F.compass_damping_factor, "", zeta=Q_(zeta, ""))
    out["settling"] = value(F.settling_time, "s") if epsilon > 0 else math.inf
    out["damping_error"] = value(F.damping_error, "rad")
    out["first_kind"] = value(F.first_kind_deviation, "rad")
    out["second_kind"] = value(F.second_kind_deviation, "rad", zeta=Q_(zeta, "")) if epsilon > 0 else 0.0
    out["omega_d"] = out["omega_0"] * math.sqrt(1 - zeta**2)
    return out


def equilibrium(model, V_N: float = 0.0) -> np.ndarray:
    """The state (α*, β*, V_N) where α and β stand still at the north velocity ``V_N`` (V_N itself is a state).

    scipy's hybrid root finder on the first two rates, then Newton steps with the Jacobian's 2×2 block; raises
    :class:`~gyrolab.mechanics.seam.IntegrationError` when the rates do not fall below 10⁻¹⁷ rad/s.
    """

    def rates(x):
        return model.rhs(0.0, np.array([x[0], x[1], V_N]))[:2]

    x = fsolve(rates, np.array([-V_N / (compass()["R"] * compass()["omega"]), 0.0]), xtol=1e-13)
    for _ in range(3):
        y = np.array([x[0], x[1], V_N])
        x = x - np.linalg.solve(jacobian(model, y)[:2, :2], rates(x))
    residual = float(np.max(np.abs(rates(x))))
    if not residual <= 1e-17:
        raise IntegrationError(f"{model.name}: no equilibrium at V_N = {V_N} (|rates| = {residual:.3g})")
    return np.array([x[0], x[1], V_N])


def _extremes(t, x) -> tuple:
    """Times and values of the local extremes of a densely sampled x(t) (parabola through three samples)."""
    k = np.nonzero((x[1:-1] - x[:-2]) * (x[2:] - x[1:-1]) < 0)[0] + 1
    times, values = [], []
    for i in k:
        y0, y1, y2 = x[i - 1], x[i], x[i + 1]
        denom = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / denom if denom else 0.0
        times.append(t[i] + shift * (t[i + 1] - t[i]))
        values.append(y1 - 0.25 * (y0 - y2) * shift)
    return np.array(times), np.array(values)


def settling_run(
    H: float, epsilon: float = EPSILON, offset: float = math.radians(2.0), periods: float = 5.0, n_points: int = 2001
) -> Trajectory:
    """The compass started ``offset`` east of its equilibrium, ``periods`` damped periods on a uniform grid."""
    model = compass_model(H, epsilon)
    t_end = periods * 2 * math.pi / compass_formulas(H, epsilon)["omega_d"]
    y0 = equilibrium(model) + np.array([offset, 0.0, 0.0])
    return simulate(model, y0, (0.0, t_end), n_points=n_points, atol=1e-10 * np.array([1, 1, 1]))


@disk_cached
def settling(H: float, epsilon: float = EPSILON, offset: float = math.radians(2.0), periods: float = 5.0) -> dict:
    """The compass started ``offset`` east of its equilibrium: the measured spiral beside the formulas.

    Measured: the equilibrium (nonlinear), the half-swing factor (the mean ratio of successive extremes of α − α*),
    the decay rate of the extremes (a fit of their logarithm), the period (between extremes of one side), and the
    settling time (the last time |α − α*| exceeds 5 % of ``offset``).
    """
    model = compass_model(H, epsilon)
    y_eq = equilibrium(model)
    f = compass_formulas(H, epsilon)
    run = settling_run(H, epsilon, offset, periods, int(400 * periods) + 1)
    dev = run["alpha"] - y_eq[0]
    times, values = _extremes(run.t, dev)
    keep = np.abs(values) > 1e-4 * abs(offset)  # later extremes are at the integrator's tolerance
    times, values = times[keep], values[keep]
    check(len(values) >= 4, f"only {len(values)} extremes of the compass's swing in {periods} periods")
    ratios = -values[:-1] / values[1:]
    check(bool(np.all(ratios > 0)), "successive extremes of the swing are not on opposite sides")
    decay = -np.polyfit(times, np.log(np.abs(values)), 1)[0]
    outside = np.nonzero(np.abs(dev) > 0.05 * abs(offset))[0]
    settled = float(run.t[outside[-1] + 1]) if len(outside) and outside[-1] + 1 < len(run.t) else math.nan
    eigen = np.linalg.eigvals(jacobian(model, y_eq)[:2, :2])
    return {
        "H": H,
        "epsilon": epsilon,
        "alpha_eq": float(y_eq[0]),
        "beta_eq": float(y_eq[1]),
        "factor": float(np.mean(ratios[:3])),
        "factors": tuple(float(r) for r in ratios),
        "decay": float(decay),
        "period": float(np.mean(np.diff(times[::2]))),
        "settling": settled,
        "eigenvalues": tuple(complex(e) for e in eigen),
        "t": tuple(float(x) for x in run.t),
        "alpha": tuple(float(x) for x in run["alpha"]),
        "beta": tuple(float(x) for x in run["beta"]),
        "formulas": f,
    }


@disk_cached
def damping_error_over_latitude(H: float, epsilon: float = EPSILON, latitudes_deg: tuple = (0, 15, 30, 45, 60, 70)):
    """The equilibrium's azimuth (nonlinear) on a fixed base at each latitude, beside the formula α_з, rad."""
    rows = []
    for lat in latitudes_deg:
        phi = math.radians(lat)
        y_eq = equilibrium(compass_model(H, epsilon, phi))
        rows.append((float(lat), float(y_eq[0]), compass_formulas(H, epsilon, phi)["damping_error"]))
    return tuple(rows)


def manoeuvre_run(
    H: float,
    epsilon: float,
    Delta_V: float = MANOEUVRE["Delta_V"],
    t_a: float = MANOEUVRE["t_a"],
    periods: float = 3.0,
    step: float = 30.0,
):
    """From rest at its equilibrium, the north velocity rises by ``Delta_V`` over ``t_a`` s: the trajectory, sampled
    every ``step`` s (a uniform grid through t_a, so that a player can show it), the two stages integrated apart."""
    still = compass_model(H, epsilon)
    moving = compass_model(H, epsilon, a_N=Delta_V / t_a)
    f = compass_formulas(H, epsilon, Delta_V=Delta_V)
    count = int(math.ceil((t_a + periods * 2 * math.pi / f["omega_d"]) / step))
    grid = np.arange(count + 1) * step
    if not np.any(np.isclose(grid, t_a)):
        raise ValueError(f"t_a = {t_a:g} s must be a multiple of the step {step:g} s")
    atol = 1e-10 * np.array([1, 1, 1e4])
    first = simulate(moving, equilibrium(still), (0.0, t_a), t_eval=grid[grid <= t_a + 1e-9], atol=atol)
    second = simulate(still, first.y[:, -1], (t_a, grid[-1]), t_eval=grid[grid >= t_a - 1e-9], atol=atol)
    return Trajectory(
        still,
        np.concatenate([first.t, second.t[1:]]),
        np.hstack([first.y, second.y[:, 1:]]),
        second.method,
        second.rtol,
        second.atol,
        first.nfev + second.nfev,
    )


@disk_cached
def manoeuvre(
    H: float, epsilon: float, Delta_V: float = MANOEUVRE["Delta_V"], t_a: float = MANOEUVRE["t_a"], periods: float = 3.0
) -> dict:
    """:func:`manoeuvre_run` measured: the new equilibrium (nonlinear, at V_N = ΔV), the largest deviation of α from it
    after the manoeuvre (the ballistic deviation) and its time."""
    run = manoeuvre_run(H, epsilon, Delta_V, t_a, periods, step=5.0)
    y0, y_new = run.y[:, 0], equilibrium(compass_model(H, epsilon), Delta_V)
    dev = np.asarray(run["alpha"]) - y_new[0]
    k = int(np.argmax(np.abs(dev) * (run.t >= t_a)))
    return {
        "H": H,
        "epsilon": epsilon,
        "alpha_start": float(y0[0]),
        "alpha_new": float(y_new[0]),
        "largest": float(dev[k]),
        "largest_at": float(run.t[k]),
        "t": tuple(float(x) for x in run.t),
        "alpha": tuple(float(x) for x in run["alpha"]),
        "beta": tuple(float(x) for x in run["beta"]),
        "formulas": compass_formulas(H, epsilon, Delta_V=Delta_V),
    }


@disk_cached
def integrating_response(kind: str, rate: float, span: float = 10.0, stiffness: bool = False) -> dict:
    """The floated gyro (:data:`FLOAT`) from rest: θ(t) of its own equation beside the formula, SI.

    ``kind`` = "step" (ω = ``rate`` rad/s from t = 0) or "ramp" (ω = ``rate``·t, rate in rad/s²); ``span`` time
    constants.  ``stiffness`` adds the spring c (a rate gyro: θ settles at Hω/c).
    """
    if kind not in ("step", "ramp"):
        raise ValueError(f"kind = {kind!r}: expected 'step' or 'ramp'")
    p = dict(FLOAT)
    spring = p.pop("c")
    spring = spring if stiffness else 0.0
    inputs = {"omega_in": rate} if kind == "step" else {"k_in": rate}
    model = float_gyro().bind(**p, c=spring, **inputs)
    tau = p["J"] / p["D"]
    run = simulate(model, np.zeros(2), (0.0, span * tau), n_points=401)
    formula = F.step_response if kind == "step" else F.ramp_response
    values = {"H": Q_(p["H"], "N*m*s"), "J": Q_(p["J"], "kg*m^2"), "D": Q_(p["D"], "N*m*s"), "t": Q_(run.t[1:], "s")}
    values["omega_in" if kind == "step" else "k_in"] = Q_(rate, "rad/s" if kind == "step" else "rad/s^2")
    ours = np.concatenate([[0.0], formula.evaluate(**values).to("rad").magnitude])  # θ(0) = 0: at rest
    return {
        "kind": kind,
        "tau": tau,
        "gain": p["H"] / p["D"],
        "stiffness": spring,
        "t": tuple(float(x) for x in run.t),
        "theta": tuple(float(x) for x in run["theta"]),
        "formula": tuple(float(x) for x in ours),
    }


# --- coning -----------------------------------------------------------------------------------------------------
def coning_attitude(alpha: float, Omega: float, times) -> Rotation:
    """The true attitude of the coning body at ``times``: turned by ``alpha`` rad about (0, cos Ωt, −sin Ωt)."""
    t = np.asarray(times, dtype=float)
    half = alpha / 2
    # scipy's quaternions are scalar last
    return Rotation.from_quat(
        np.stack(
            [
                np.zeros_like(t),
                math.sin(half) * np.cos(Omega * t),
                -math.sin(half) * np.sin(Omega * t),
                np.full_like(t, math.cos(half)),
            ],
            axis=1,
        )
    )


def coning_increments(alpha: float, Omega: float, start, end) -> np.ndarray:
    """The gyros' angle increments ∫ω dt from ``start`` to ``end`` (arrays of times): the integrals of the body
    rates ω = (Ω(1 − cos α), −Ω sin α sin Ωt, −Ω sin α cos Ωt) of :func:`derive_coning`."""
    s, e = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    return np.stack(
        [
            Omega * (1 - math.cos(alpha)) * (e - s),
            math.sin(alpha) * (np.cos(Omega * e) - np.cos(Omega * s)),
            -math.sin(alpha) * (np.sin(Omega * e) - np.sin(Omega * s)),
        ],
        axis=1,
    )


@lru_cache(maxsize=8)
def coning(f_con: float, alpha_arcmin: float, f_samp: float, periods: float = 50.0) -> dict:
    """Coning at ``f_con`` Гц with the half-angle ``alpha_arcmin``, the algorithm at ``f_samp`` Гц, over ``periods``
    cones: the x gyro's mean reading, the drift of the one- and two-sample algorithms about the cone's axis
    (measured: the slope of the attitude error), the true attitude's return after each period, and the formulas'
    values; all rad/s, positive about the cone's axis x."""
    for name, value in (("f_con", f_con), ("alpha_arcmin", alpha_arcmin), ("f_samp", f_samp), ("periods", periods)):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} = {value!r}: expected a positive number")
    alpha, Omega, h = math.radians(alpha_arcmin / 60), 2 * math.pi * f_con, 1 / f_samp
    n = int(round(periods * f_samp / f_con))
    t = np.arange(n + 1) * h
    start = coning_attitude(alpha, Omega, t[:1])[0]
    true = coning_attitude(alpha, Omega, t[1:])
    one = coning_increments(alpha, Omega, t[:-1], t[1:])
    mid = t[:-1] + h / 2
    two = two_sample(coning_increments(alpha, Omega, t[:-1], mid), coning_increments(alpha, Omega, mid, t[1:]))
    drifts = {
        name: float(drift_rate(t[1:], compose(steps, start), true)[0]) for name, steps in (("one", one), ("two", two))
    }
    cone = int(round(f_samp / f_con))  # steps a period, when f_samp is a multiple of f_con
    returns = (start.inv() * true[cone - 1 :: cone]).magnitude() if cone * f_con == f_samp else np.array([np.nan])
    # the formulas' side from the data alone, through the page's own chain Ω_кон, h, γ_h
    values = {"alpha_con": Q_(alpha_arcmin, "arcmin")}
    values["Omega_con"] = F.coning_angular_frequency.evaluate(f_con=Q_(f_con, "Hz"))
    values["h_step"] = F.algorithm_step.evaluate(f_samp=Q_(f_samp, "Hz"))
    values["gamma_step"] = F.coning_step_angle.evaluate(**values)
    return {
        "reading": float(one[:, 0].sum() / t[-1]),
        "drift_one": drifts["one"],
        "drift_two": drifts["two"],
        "returns": float(np.max(returns)),
        "formulas": {
            "reading": float(F.coning_rectified_rate.evaluate(**values).to("rad/s").magnitude),
            "drift_one": float(F.coning_drift_one_sample.evaluate(**values).to("rad/s").magnitude),
            "drift_two": float(F.coning_drift_two_sample.evaluate(**values).to("rad/s").magnitude),
        },
    }


# --- the page's figures: their arrays, in the units they show ------------------------------------------------------
def settling_spiral_data() -> dict:
    """Рис. 5.1: (label, α, β) in arcminutes for the Schuler compass with and without the damper, 2° off."""
    H = compass()["H_Sh"]
    damped, free = settling(H, EPSILON, periods=3.0), settling(H, 0.0, periods=3.0)
    curves = tuple(
        (label, tuple(np.degrees(run["alpha"]) * 60), tuple(np.degrees(run["beta"]) * 60))
        for label, run in (("з демпфером", damped), ("без демпфера", free))
    )
    return {
        "curves": curves,
        "equilibrium": (math.degrees(damped["alpha_eq"]) * 60, math.degrees(damped["beta_eq"]) * 60),
    }


def manoeuvre_data() -> dict:
    """Рис. 5.2: (label, t min, α − α₀ arcmin, the new equilibrium − α₀ arcmin) for the three compasses."""
    c = compass()
    out = []
    for label, H, eps in (
        ("еталонний прилад", c["H"], 0.0),
        ("період Шулера", c["H_Sh"], 0.0),
        ("період Шулера, демпфер", c["H_Sh"], EPSILON),
    ):
        run = manoeuvre(H, eps)
        alpha = (np.array(run["alpha"]) - run["alpha_start"]) * 180 / math.pi * 60
        new = (run["alpha_new"] - run["alpha_start"]) * 180 / math.pi * 60
        out.append((label, tuple(np.array(run["t"]) / 60), tuple(alpha), new))
    return {"curves": tuple(out)}


def integrating_gyro_data() -> tuple:
    """Рис. 5.3: two panels (a step of 0,01 рад/с, a ramp of 1 рад/с²): t in τ, θ in degrees, simulated and by the
    formula; the step's panel adds the rate gyro (the same float on the spring c)."""
    panels = []
    for kind, rate, title in (("step", 0.01, "стрибок ω"), ("ramp", 1.0, "лінійне зростання ω")):
        run = integrating_response(kind, rate)
        rate_gyro = integrating_response(kind, rate, stiffness=True)["theta"] if kind == "step" else None
        panels.append(
            {
                "title": title,
                "t": tuple(np.array(run["t"]) / run["tau"]),
                "theta": tuple(np.degrees(run["theta"])),
                "formula": tuple(np.degrees(run["formula"])),
                "rate_gyro": None if rate_gyro is None else tuple(np.degrees(rate_gyro)),
            }
        )
    return tuple(panels)
