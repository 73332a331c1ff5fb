"""The claims of «Поза практикумом» about how its instruments move, each checked against the full model (coning's
against the exact attitude and the strapdown algorithm that follows it).

The compass's from the nonlinear precession equations with the damper and the manoeuvre
(:mod:`gyrolab.course.confirmations.beyond`), the floated gyro's from its own equation of motion; never from the
formula the sentence explains.  The measurements are module functions, so that the tests plant contradicting ones.

Examples
--------
>>> [c.id for c in CLAIMS][:2]
['5-spiral', '5-factor-constant']
>>> print(CLAIMS[0].verify())  # doctest: +ELLIPSIS
half-swing ratios ... with the damper, ... without
"""

from __future__ import annotations

import math

import numpy as np

from gyrolab.core.claim import Claim
from gyrolab.core.invariants import check
from gyrolab.course.confirmations import beyond as B

__all__ = ["CLAIMS", "CHAPTER4_CLAIMS", "schuler_no_first_kind"]


# --- the measurements (the tests replace them) ----------------------------------------------------------------------
def _settling(schuler: bool = True, damper: bool = True) -> dict:
    c = B.compass()
    return B.settling(c["H_Sh"] if schuler else c["H"], B.EPSILON if damper else 0.0, periods=3.0)


def _latitudes() -> tuple:
    return B.damping_error_over_latitude(B.compass()["H_Sh"])


def _manoeuvre(kind: str) -> dict:
    c = B.compass()
    H, eps = {"reference": (c["H"], 0.0), "schuler": (c["H_Sh"], 0.0), "damped": (c["H_Sh"], B.EPSILON)}[kind]
    return B.manoeuvre(H, eps)


def _integrating(stiffness: bool = False) -> dict:
    return B.integrating_response("step", 0.01, span=40.0 if stiffness else 10.0, stiffness=stiffness)


# --- the settling compass ---------------------------------------------------------------------------------------
def _spiral() -> str:
    damped, free = _settling(), _settling(damper=False)
    check(min(damped["factors"]) > 1.5, f"the damped swing's half-swing ratios {damped['factors'][:3]} do not shrink")
    check(
        max(abs(r - 1) for r in free["factors"]) < 1e-4, f"the undamped swing's ratios {free['factors'][:3]} are not 1"
    )
    return f"half-swing ratios {damped['factors'][0]:.4g} with the damper, {free['factors'][0]:.6g} without"


def _factor_constant() -> str:
    ratios = np.array(_settling()["factors"])
    spread = float(np.ptp(ratios) / np.mean(ratios))
    check(spread < 1e-3, f"the half-swing ratios {ratios} differ by {spread:.3g}")
    return f"{len(ratios)} half-swing ratios within {spread:.1e} of each other"


def _settling_formula_longer() -> str:
    """Both compasses of the page's table settle sooner than the formula says, by less than a half swing."""
    out = []
    for schuler in (False, True):
        r = _settling(schuler=schuler)
        f = r["formulas"]
        half = math.pi / f["omega_d"]
        check(
            r["settling"] < f["settling"],
            f"the run settles in {r['settling']:.4g} s, the envelope's {f['settling']:.4g} s",
        )
        check(f["settling"] - r["settling"] < half, "the envelope's settling time is more than a half swing longer")
        out.append(f"{r['settling'] / 3600:.3f} h against the formula's {f['settling'] / 3600:.3f} h")
    return "settled at " + "; ".join(out)


def _envelope_ratio(run: dict) -> tuple[np.ndarray, np.ndarray]:
    """|α − α*| of a run over the curve α₀e^{−ζω₀t} the formula counts the settling time by: at each sample, and at
    the extremes of the swing."""
    f, t = run["formulas"], np.array(run["t"])
    dev = np.abs(np.array(run["alpha"]) - run["alpha_eq"])
    ratio = dev / (dev[0] * np.exp(-f["zeta"] * f["omega_0"] * t))
    inner = (dev[1:-1] >= dev[:-2]) & (dev[1:-1] >= dev[2:]) & (dev[1:-1] > 1e-3 * dev[0])
    return ratio, ratio[1:-1][inner]


def _extremes_on_envelope() -> str:
    """The swing's largest deviations lie on α₀e^{−ζω₀t} (the swing starts at one)."""
    ratio, at_extremes = _envelope_ratio(_settling())
    off = float(np.max(np.abs(at_extremes - 1)))
    check(len(at_extremes) >= 4 and off < 5e-3, f"the extremes lie {off:.3g} off the curve")
    return f"{len(at_extremes)} extremes within {off:.1e} of α₀e^(−ζω₀t)"


def _outside_between_extremes() -> str:
    """Between the extremes |α − α*| rises above the curve, by up to 1/√(1 − ζ²)."""
    run = _settling()
    ratio, _ = _envelope_ratio(run)
    zeta = run["formulas"]["zeta"]
    bound = 1 / math.sqrt(1 - zeta**2)
    largest = float(np.max(ratio[np.array(run["t"]) < run["settling"]]))
    check(
        1 < largest <= bound * (1 + 5e-3) and largest > 1 + 0.9 * (bound - 1),
        f"|α − α*| reaches {largest:.5g} of the curve",
    )
    return f"|α − α*| up to {largest:.5f} of the curve; 1/√(1 − ζ²) = {bound:.5f} (ζ = {zeta:.4f})"


#: Dampers that give the Schuler-tuned compass a ζ of 0,10…0,20 (ε_д = 0,03 gives 0,36).
_OTHER_EPSILONS = (0.008, 0.010, 0.012, 0.013, 0.014, 0.016)


def _later_for_other_zeta() -> str:
    """For another damper, the motion may settle later than the formula: the last 5 % extreme falls after t_з."""
    H = B.compass()["H_Sh"]
    later = []
    for epsilon in _OTHER_EPSILONS:
        r = B.settling(H, epsilon, periods=5.0)
        if r["settling"] > r["formulas"]["settling"]:
            later.append((r["formulas"]["zeta"], r["settling"] / r["formulas"]["settling"]))
    check(bool(later), f"every damper of {_OTHER_EPSILONS} settles before the formula's time")
    return "later than the formula at " + ", ".join(f"ζ = {z:.3f} (× {k:.3f})" for z, k in later)


def _settles_in_hours() -> str:
    latitude = math.degrees(B.compass()["varphi"])
    hours = _settling()["settling"] / 3600
    check(abs(latitude - 45) < 1e-9, f"the page's compass is at {latitude:.4g}°, not 45°")
    check(hours < 2, f"the Schuler compass with the damper settles in {hours:.3g} h")
    return f"{hours:.3f} h at {latitude:g}°"


def _error_east_grows() -> str:
    rows = _latitudes()
    errors = [model for _, model, _ in rows]
    check(abs(errors[0]) < 1e-12, f"at the equator the equilibrium is {errors[0]:.3g} rad off the meridian")
    check(all(e > 0 for e in errors[1:]), f"an equilibrium west of the meridian: {errors}")
    check(all(b > a for a, b in zip(errors, errors[1:])), f"the damping error does not grow with latitude: {errors}")
    return "α* = " + ", ".join(f"{lat:g}°: {math.degrees(e) * 60:.3g}′" for lat, e, _ in rows)


# --- the manoeuvre ----------------------------------------------------------------------------------------------
def _step(run: dict) -> float:
    return run["alpha_new"] - run["alpha_start"]


def schuler_no_first_kind() -> str:
    """The compass with H = mlRω cos φ after the manoeuvre: its largest deviation from the new equilibrium is below
    10⁻³ of the equilibrium's step (chapter 4's Schuler sentence and this page's)."""
    run = _manoeuvre("schuler")
    share = abs(run["largest"] / _step(run))
    check(share < 1e-3, f"the Schuler compass swings by {share:.3g} of the step")
    return f"largest deviation {math.degrees(abs(run['largest'])) * 60:.3g}′ = {share:.1e} of the step"


def _reference_overshoots() -> str:
    run = _manoeuvre("reference")
    share = run["largest"] / _step(run)
    check(share > 0.5, f"the reference compass's deviation is {share:.3g} of the step (an overshoot is > 0)")
    return f"overshoot {share:.3f} of the step, at {run['largest_at'] / 60:.0f} min"


def _damper_second_kind() -> str:
    run = _manoeuvre("damped")
    tuned = _manoeuvre("schuler")
    check(abs(run["largest"]) > 100 * abs(tuned["largest"]), "the damper adds no deviation to the Schuler compass")
    damped, free = (math.degrees(abs(r["largest"])) * 60 for r in (run, tuned))
    return f"{damped:.3g}′ with the damper, {free:.2g}′ without"


# --- the floated gyro -------------------------------------------------------------------------------------------
def _integrating_lag() -> str:
    r = _integrating()
    t, theta = r["t"][-1], r["theta"][-1]
    rate = 0.01
    lag = r["gain"] * rate * t - theta
    expected = r["gain"] * rate * r["tau"]
    check(abs(lag / expected - 1) < 1e-3, f"the lag is {lag:.4g} rad, (H/D)ωτ = {expected:.4g} rad")
    return f"lag {lag:.5g} rad against (H/D)ωτ = {expected:.5g} rad at 10τ"


def _ramp() -> dict:
    """The floated gyro after a ramp of input rate, ω = k·t (k = 0,01 рад/с²), over 10 time constants."""
    return B.integrating_response("ramp", 0.01)


def _integrating_ramp_lag() -> str:
    """Under a ramp ω = k·t the lag behind (H/D)∫ω dt is (H/D)τ(ω − ω̇τ): it grows with ω."""
    r = _ramp()
    k, tau, gain = 0.01, r["tau"], r["gain"]
    lags = []
    for i in (-201, -1):  # at 5τ and 10τ
        t, theta = r["t"][i], r["theta"][i]
        lag = gain * k * t**2 / 2 - theta
        expected = gain * tau * (k * t - k * tau)
        check(abs(lag / expected - 1) < 1e-2, f"at t = {t:.4g} s the lag is {lag:.4g} rad, not {expected:.4g} rad")
        lags.append(lag)
    check(lags[1] > 1.5 * lags[0], f"the lag does not grow: {lags}")
    return f"lag {lags[0]:.4g} rad at 5τ, {lags[1]:.4g} rad at 10τ: (H/D)τ(ω − ω̇τ)"


def _period_near_schuler() -> str:
    """The Schuler-tuned compass without the damper swings with ω₀² = g/R + (ω cos φ)²: a little faster than Schuler's
    2π√(R/g)."""
    c = B.compass()
    run = _settling(damper=False)
    schuler = 2 * math.pi * math.sqrt(c["R"] / c["g"])
    exact = 2 * math.pi / math.sqrt(c["g"] / c["R"] + (c["omega"] * math.cos(c["varphi"])) ** 2)
    check(run["period"] < schuler, f"the period {run['period']:.6g} s is not shorter than Schuler's {schuler:.6g} s")
    check(abs(run["period"] / exact - 1) < 2e-4, f"the period {run['period']:.6g} s is not 2π/ω₀ = {exact:.6g} s")
    check(1 - run["period"] / schuler < 5e-3, f"the period is {1 - run['period'] / schuler:.3g} shorter than Schuler's")
    return f"{run['period'] / 60:.3f} min against Schuler's {schuler / 60:.3f} min (2π/ω₀ = {exact / 60:.3f} min)"


def _rate_gyro_settles() -> str:
    spring, free = _integrating(True), _integrating()
    end = np.array(spring["theta"][-40:])
    check(float(np.ptp(end)) < 1e-4 * abs(end[-1]), "the rate gyro's angle still moves at 40τ")
    speeds = np.diff(free["theta"][-40:]) / np.diff(free["t"][-40:])
    check(float(np.ptp(speeds)) < 1e-3 * abs(speeds[-1]), "the integrating gyro's angle does not grow steadily")
    return f"rate gyro θ → {end[-1]:.4g} rad; integrating gyro θ̇ → {speeds[-1]:.4g} rad/s"


# --- coning ---------------------------------------------------------------------------------------------------
def _coning(**changes) -> dict:
    return B.coning(**{**B.CONING, **changes})


def _coning_reading() -> str:
    r = _coning()
    check(r["returns"] < 1e-12, f"the true attitude is {r['returns']:.3g} rad away from its start after a period")
    check(abs(r["reading"]) > 0, "the gyro along the cone's axis reads nothing")
    check(
        abs(r["reading"] / r["formulas"]["reading"] - 1) < 1e-12,
        f"the gyro reads {r['reading']:.6g} rad/s, the formula gives {r['formulas']['reading']:.6g}",
    )
    return f"reading {r['reading']:.5g} rad/s; the attitude back within {r['returns']:.1e} rad every period"


def _coning_one_sample() -> str:
    r = _coning()
    check(r["drift_one"] * r["reading"] > 0, "the one-sample drift turns against the gyro's reading")
    share = r["drift_one"] / r["formulas"]["drift_one"] - 1
    check(abs(share) < 1e-4, f"the one-sample drift {r['drift_one']:.6g} rad/s is {share:.2g} off the formula's")
    return f"drift {r['drift_one']:.5g} rad/s, the formula's {r['formulas']['drift_one']:.5g}"


def _coning_two_sample() -> str:
    r = _coning()
    ratio = r["drift_one"] / r["drift_two"]
    check(100 <= ratio < 1000, f"the two-sample algorithm's drift is {ratio:.4g} times smaller, not two orders")
    share = r["drift_two"] / r["formulas"]["drift_two"] - 1
    check(abs(share) < 1e-4, f"the two-sample drift {r['drift_two']:.6g} rad/s is {share:.2g} off the formula's")
    return f"{ratio:.4g} times smaller"


def _coning_square() -> str:
    small, large = _coning(), _coning(alpha_arcmin=2 * B.CONING["alpha_arcmin"])
    ratio = large["drift_one"] / small["drift_one"]
    check(abs(ratio - 4) < 1e-2, f"doubling the cone's angle multiplies the drift by {ratio:.5g}, not 4")
    return f"doubling α multiplies the drift by {ratio:.5g}"


def _body_rates() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The coning body's rates about y and z over one cone period, read off the true attitude itself (the body-frame
    turn between successive attitudes, 4 000 steps), not the derived rates."""
    c = B.CONING
    alpha, Omega = math.radians(c["alpha_arcmin"] / 60), 2 * math.pi * c["f_con"]
    t = np.linspace(0.0, 2 * math.pi / Omega, 4001)
    attitude = B.coning_attitude(alpha, Omega, t)
    rates = (attitude[:-1].inv() * attitude[1:]).as_rotvec() / np.diff(t)[:, None]
    return (t[:-1] + t[1:]) / 2, rates[:, 1], rates[:, 2]


def _coning_body_rates() -> str:
    """ω_y and ω_z are harmonics of the cone's frequency with one amplitude, a quarter period apart."""
    t, y, z = _body_rates()
    Omega = 2 * math.pi * B.CONING["f_con"]
    basis = np.column_stack([np.sin(Omega * t), np.cos(Omega * t)])
    (ys, yc), (zs, zc) = (np.linalg.lstsq(basis, v, rcond=None)[0] for v in (y, z))
    amplitude_y, amplitude_z = math.hypot(ys, yc), math.hypot(zs, zc)
    shift = (math.atan2(yc, ys) - math.atan2(zc, zs)) % (2 * math.pi)
    residual = max(float(np.max(np.abs(y - basis @ (ys, yc)))), float(np.max(np.abs(z - basis @ (zs, zc)))))
    check(residual < 1e-3 * amplitude_y, f"the rates are not harmonics: residual {residual:.3g} rad/s")
    check(abs(amplitude_y / amplitude_z - 1) < 1e-6, f"amplitudes {amplitude_y:.6g} and {amplitude_z:.6g} rad/s")
    check(abs(abs(shift - math.pi) - math.pi / 2) < 1e-6, f"the rates are {math.degrees(shift):.4f}° apart")
    return f"amplitudes {amplitude_y:.6g} and {amplitude_z:.6g} rad/s, {math.degrees(shift):.3f}° apart"


def _coning_step_powers() -> str:
    """Halving the step: the one-increment drift × 1/4 (h²), the two-increment drift × 1/16 (h⁴), for a small step."""
    base, fine = _coning(), _coning(f_samp=2 * B.CONING["f_samp"])
    one, two = fine["drift_one"] / base["drift_one"], fine["drift_two"] / base["drift_two"]
    check(abs(one * 4 - 1) < 0.05, f"halving the step multiplies the one-increment drift by {one:.4g}, not 1/4")
    check(abs(two * 16 - 1) < 0.05, f"halving the step multiplies the two-increment drift by {two:.4g}, not 1/16")
    return f"halving h: ε₁ × {one:.4f} (h²: 0,25), ε₂ × {two:.4f} (h⁴: 0,0625)"


CLAIMS = tuple(
    Claim(claim_id, "chapter5", words, check_)
    for claim_id, words, check_ in (
        ("5-spiral", "вісь описує спіраль, що сходиться до рівноваги, а не еліпс", _spiral),
        ("5-factor-constant", "сусідніх відхилень однакове для кожного півколивання", _factor_constant),
        (
            "5-settling-envelope",
            "Для обох приладів таблиці формула дає час заспокоєння трохи більшим, ніж моделювання",
            _settling_formula_longer,
        ),
        ("5-extremes-on-envelope", "найбільші відхилення лежать на кривій", _extremes_on_envelope),
        ("5-outside-between", "кут ненадовго виходить за цю криву", _outside_between_extremes),
        ("5-later-other-zeta", "моделювання може дати й трохи більший час", _later_for_other_zeta),
        (
            "5-settles-in-hours",
            "На широті 45° налаштований на період Шулера компас з цим демпфером заспокоюється менш ніж за дві години",
            _settles_in_hours,
        ),
        (
            "5-damping-error",
            "осі зміщена на схід від меридіана, тим більше, чим більша широта, а на екваторі зміщення немає",
            _error_east_grows,
        ),
        (
            "5-schuler-straight",
            "вісь компаса, налаштованого на період Шулера, переходить у нове положення без коливань",
            schuler_no_first_kind,
        ),
        ("5-reference-overshoots", "еталонного приладу проскакує нове положення", _reference_overshoots),
        ("5-damper-second-kind", "відхиляє вісь і в налаштованого компаса", _damper_second_kind),
        (
            "5-integrating-lag",
            "відстає від $(H/D)\\int\\omega\\,dt$ на сталий кут $(H/D)\\omega\\tau$",
            _integrating_lag,
        ),
        ("5-integrating-ramp-lag", "за змінної — на $(H/D)\\tau(\\omega - \\dot\\omega\\tau)$", _integrating_ramp_lag),
        ("5-period-near-schuler", "лише трохи коротший за період Шулера", _period_near_schuler),
        (
            "5-coning-reading",
            "показує сталу кутову швидкість, хоча тіло навколо цієї осі в середньому не повертається",
            _coning_reading,
        ),
        ("5-coning-one-sample", "накопичує дрейф у той самий бік", _coning_one_sample),
        ("5-coning-two-sample", "зменшує дрейф на два порядки", _coning_two_sample),
        ("5-coning-square", "пропорційний квадрату кута конуса", _coning_square),
        (
            "5-coning-body-rates",
            "Кутові швидкості навколо осей $y$ і $z$ — коливання однакової амплітуди, зсунуті на чверть періоду",
            _coning_body_rates,
        ),
        (
            "5-coning-step-powers",
            "ще й квадрату кроку (один приріст) чи його четвертому степеню (два прирости)",
            _coning_step_powers,
        ),
        ("5-turn-equals-shift", "поворот осі за маневр точно дорівнює зсуву рівноваги", schuler_no_first_kind),
        (
            "5-rate-gyro-settles",
            "гіротахометр виходить на сталий кут, а інтегрувальний гіроскоп — на сталу швидкість зміни кута",
            _rate_gyro_settles,
        ),
    )
)

#: Chapter 4's Schuler sentence (the inventory's 4-T53), checked by this page's manoeuvre.
CHAPTER4_CLAIMS = (
    Claim("4-schuler-no-first-kind", "chapter4", "не має балістичної девіації першого роду", schuler_no_first_kind),
)
