"""Figures of the full nonlinear motion against the approximate theory (chapters 2 and 4).

As in :mod:`.plots`, ``draw_<what>(ax, data, …)`` draws on the axes it is given and ``<what>(…)`` is the book's figure:

* :func:`draw_impulse_apex`, :func:`draw_step_apex` — the apex of the main axis from the full simulation on top of
  the approximate trace (:func:`gyrolab.course.figure_data.nutation_apex_data`, the curve
  :func:`~gyrolab.present.plots.draw_nutation_apex` draws);
* :func:`apex_traces` — both cases side by side, for ipywidgets sliders (spin, impulse, moment);
* :func:`nutation_comparison` — the 2.12 / 2.13 variant pickers' figure;
* :func:`draw_formula_error`, :func:`formula_error` — for one family of formulas, the simulated value against the
  formula across a parameter range: the relative error on log axes, with the validity condition marked.

The apex is drawn as the projections of the main axis e on two fixed unit vectors, in arcseconds, chosen as
:func:`~gyrolab.course.figure_data.nutation_apex_data` gives each case: after an impulse of moment S, along S × e₀
and S (the apex starts along the first and circles the new angular momentum); under a step moment M, along M and
M × e₀ (the apex precesses along the first and falls along the second).  These two pictures are seen from opposite
sides of the apex — that is how the approximate theory's two formulas draw them (they correspond to opposite senses
of the nutation); in each panel the simulated and the approximate traces are drawn the same way.

Examples
--------
>>> fig = apex_traces(3000, 0.01, 0.5)
>>> [len(ax.lines) for ax in fig.axes]
[2, 2]
"""

from __future__ import annotations

import math
from types import MappingProxyType

import numpy as np
from matplotlib.figure import Figure

from gyrolab.core.cache import disk_cached
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.core.units import Q_
from gyrolab.course import experiments as sim
from gyrolab.course.chapter2.formulas import impulse_nutation_amplitude, nutation_frequency, precession_rate
from gyrolab.course.chapter4.formulas import J_ep
from gyrolab.course.figure_data import nutation_apex_data
from gyrolab.mechanics.seam import DEFAULT_RTOL
from gyrolab.present.figures import MIN_TEXT_PT, math_symbol, signed

__all__ = [
    "draw_impulse_apex",
    "draw_step_apex",
    "apex_traces",
    "nutation_comparison",
    "draw_formula_error",
    "formula_error",
]

ARCSEC = 180 / math.pi * 3600
#: The rotor of task 2.12, variant 1 (J, J_e in kg·m²): the sliders' default.
DEFAULT_ROTOR = (5e-4, 3e-4)

#: The approximate theory under the full equations' line: a broad grey band, 3,4:1 on white as composed (WCAG 2.1,
#: 1.4.11; it was 0.6 at alpha 0.6, 1,8:1), where the band crosses itself a shade darker.
_APPROXIMATE_BAND = MappingProxyType({"color": "0.25", "lw": 3.5, "alpha": 0.6})


def _apex(run, u, v):
    """Projections (arcsec) of the main axis on the fixed unit vectors u, v (given on ξ, η, ζ)."""
    e = np.vstack([run["e_xi"], run["e_eta"], run["e_zeta"]])
    return np.asarray(u) @ e * ARCSEC, np.asarray(v) @ e * ARCSEC


# the balanced gyroscope's impulse and moment act about the inner Résal axis y₂ (= η at the start; e₀ = ζ)
_IMPULSE_AXES = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0))  # S × e₀ = ξ, S = η
_STEP_AXES = ((0.0, -1.0, 0.0), (-1.0, 0.0, 0.0))  # M = −η (M_y = −M), M × e₀ = −ξ


def _axes(figsize=(6.4, 3.6), panels: int = 1, legend_right: bool = False, top: float = 0.78):
    """A figure of ``panels`` axes side by side; ``legend_right`` leaves the right part of a single panel's figure to
    its legend (an apex trace is round: a legend inside would cover it)."""
    fig = Figure(figsize=figsize)
    if panels == 1:
        fig.subplots_adjust(left=0.14, right=0.6 if legend_right else 0.97, bottom=0.15, top=top)
    else:  # room below for the figure's legend
        fig.subplots_adjust(left=0.1, right=0.98, bottom=0.22, top=0.76, wspace=0.38)
    return fig, [fig.add_subplot(1, panels, k + 1) for k in range(panels)]


#: Angle units for the apex axes: (arcseconds per unit, label).
_ANGLE_UNITS = ((3600.0, "°"), (60.0, "′"), (1.0, "″"))
#: The symbols the titles and legends write (the book's, from the table of symbols), as mathtext.
_THETA_M, _OMEGA_PR, _LAMBDA = math_symbol("theta_m"), math_symbol("omega_pr"), math_symbol("lambda")


def _number(x: float, digits: int = 4) -> str:
    """A computed value in a title, as the book writes it (``digits`` significant, trailing zeros dropped)."""
    return reader_text(x, f".{digits}g")


def _difference(x: float) -> str:
    """A relative difference in a title, its sign always shown: ``+2,0·10⁻³``."""
    return signed(reader_text(x, ".1e"))


def _style_apex(ax, title: str, legend: bool = True) -> None:
    """Equal axes in the largest of °, ′, ″ that keeps the numbers ≥ 1, the legend at the right (``legend``), the
    title from the axes' left edge."""
    extent = max((float(np.max(np.abs(line.get_xydata()))) for line in ax.lines), default=1.0)
    factor, label = next(((f, u) for f, u in _ANGLE_UNITS if extent >= 2 * f), _ANGLE_UNITS[-1])
    if factor != 1.0:
        for line in ax.lines:
            x, y = line.get_data()
            line.set_data(np.asarray(x) / factor, np.asarray(y) / factor)
        ax.relim()
        ax.autoscale_view()
    ax.set_aspect("equal", adjustable="datalim")
    ax.locator_params(nbins=5)
    ax.set_xlabel(f"уздовж першого напряму, {label}")
    ax.set_ylabel(f"уздовж другого, {label}")
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(loc="upper left", bbox_to_anchor=(1.04, 1.0), borderaxespad=0)
        ax.set_title(title, loc="left")
    else:
        ax.set_title(title)


def _impulse_data(J, J_e, spin, impulse, duration=0.0, periods=2.0) -> dict:
    """An impulse's apex: by the approximate theory, by the full equations for a kick and (``duration`` > 0) a pulse."""
    H = J * spin
    lam = nutation_frequency.evaluate(H=Q_(H, "N*m*s"), J_e=Q_(J_e, "kg*m^2")).to("rad/s").magnitude
    theta = impulse_nutation_amplitude.evaluate(M_e_dt=Q_(impulse, "N*m*s"), H=Q_(H, "N*m*s")).to("rad").magnitude
    data = {
        "approximate": nutation_apex_data(0.0, lam, theta_impulse=theta, periods=periods),
        "kick": _impulse_trace(J, J_e, spin, impulse, 0.0, periods),
    }
    if duration > 0:
        data["pulse"] = _impulse_trace(J, J_e, spin, impulse, duration, periods)
        data["duration"] = duration
    return data


def draw_impulse_apex(ax, data: dict) -> None:
    """The apex after an impulse: the approximate circle (2.18), (2.19), the simulated kick and, if ``data`` has it, a
    pulse of some duration."""
    ax.plot(*data["approximate"], **_APPROXIMATE_BAND, label="наближена теорія\n(2.18), (2.19)")
    ax.plot(*data["kick"]["apex"], color="C0", lw=1.0, label="повні рівняння:\nмиттєвий удар")
    if "pulse" in data:
        ax.plot(
            *data["pulse"]["apex"],
            color="C3",
            lw=1.0,
            ls="--",
            label=f"повні рівняння: удар\nтривалістю {_number(data['duration'])}\u00a0с",
        )


def _trace(result: dict, axes) -> dict:
    """A scenario's measured values with the apex path (arcsec) instead of the whole trajectory: what a figure needs,
    small enough to keep on disk."""
    return {**{k: v for k, v in result.items() if k != "run"}, "apex": _apex(result["run"], *axes)}


@disk_cached
def _impulse_trace(J: float, J_e: float, spin: float, impulse: float, duration: float, periods: float) -> dict:
    return _trace(
        sim.impulse_nutation(J, J_e, spin, impulse, duration=duration, periods=periods, samples_per_period=240),
        _IMPULSE_AXES,
    )


@disk_cached
def _step_trace(J: float, J_e: float, spin: float, moment: float, periods: float) -> dict:
    return _trace(sim.step_nutation(J, J_e, spin, moment, periods=periods, samples_per_period=200), _STEP_AXES)


def _step_data(J, J_e, spin, moment, periods=3.0) -> dict:
    """A step moment's apex: by the approximate theory and by the full equations."""
    H = J * spin
    w = precession_rate.evaluate(M=Q_(moment, "N*m"), H=Q_(H, "N*m*s")).to("rad/s").magnitude
    lam = nutation_frequency.evaluate(H=Q_(H, "N*m*s"), J_e=Q_(J_e, "kg*m^2")).to("rad/s").magnitude
    return {
        "approximate": nutation_apex_data(w, lam, periods=periods),
        "step": _step_trace(J, J_e, spin, moment, periods),
    }


def draw_step_apex(ax, data: dict) -> None:
    """The apex under a suddenly applied moment: the approximate cycloid (2.20), (2.21) and the simulation."""
    ax.plot(*data["approximate"], **_APPROXIMATE_BAND, label="наближена теорія\n(2.20), (2.21)")
    ax.plot(*data["step"]["apex"], color="C0", lw=1.0, label="повні рівняння")


def apex_traces(
    spin_rpm: float, impulse: float, moment: float, *, J: float = DEFAULT_ROTOR[0], J_e: float = DEFAULT_ROTOR[1]
) -> Figure:
    """For sliders: the apex after an impulse (left) and under a step moment (right), simulated and approximate.

    Parameters
    ----------
    spin_rpm : rotor speed, rev/min
    impulse : impulse of moment S, N·m·s
    moment : the suddenly applied moment M, N·m
    J, J_e : the rotor's axial and equatorial moments of inertia, kg·m² (task 2.12, variant 1 by default)
    """
    spin = Q_(spin_rpm, "rpm").to("rad/s").magnitude
    if spin <= 0:
        raise ValueError(f"the spin must be positive, got {spin_rpm!r} rpm")
    fig, (left, right) = _axes(figsize=(6.6, 4.6), panels=2)
    impulse_data = _impulse_data(J, J_e, spin, impulse)
    draw_impulse_apex(left, impulse_data)
    k = impulse_data["kick"]
    _style_apex(
        left,
        f"удар $S$ = {_number(impulse)}\u00a0Н·м·с;\nвідносна різниця:\n{_LAMBDA} {_difference(k['lambda_error'])}, "
        f"{_THETA_M} {_difference(k['theta_m_error'])}",
        legend=False,
    )
    step_data = _step_data(J, J_e, spin, moment)
    draw_step_apex(right, step_data)
    s = step_data["step"]
    _style_apex(
        right,
        f"раптовий момент $M$ = {_number(moment)}\u00a0Н·м;\nвідносна різниця:\n{_OMEGA_PR} "
        f"{_difference(s['omega_pr_error'])}, {_THETA_M} {_difference(s['theta_m_error'])}",
        legend=False,
    )
    for ax in (left, right):  # one legend for both: the same two kinds of line (the equations are in the captions)
        for line, label in zip(ax.lines, ("наближена теорія", "повні рівняння")):
            line.set_label(label)
    fig.legend(handles=left.lines[:2], loc="lower center", ncols=2, frameon=False)
    fig.suptitle(f"$n$ = {_number(spin_rpm, 6)}\u00a0об/хв, $H$ = {_number(J * spin)}\u00a0Н·м·с")
    return fig


def nutation_comparison(task, solution) -> Figure:
    """The 2.12 / 2.13 pickers' figure: the variant's apex, simulated over the approximate trace."""
    if solution.task_id not in ("2.12", "2.13"):
        raise ValueError(f"nutation_comparison draws tasks 2.12 and 2.13, got {solution.task_id!r}")
    res = solution.results
    given = {g.symbol: g.value for g in solution.given}
    J, J_e = (given[s].to("kg*m^2").magnitude for s in ("J", "J_e"))
    spin = res["Omega"].to("rad/s").magnitude
    if solution.task_id == "2.12":
        fig, (ax,) = _axes(legend_right=True)
        r = _impulse_data(
            J, J_e, spin, res["M_e_dt"].to("N*m*s").magnitude, duration=given["Delta_t"].to("s").magnitude
        )
        draw_impulse_apex(ax, r)
        k, p = r["kick"], r["pulse"]
        _style_apex(
            ax,
            f"задача 2.12, варіант {solution.variant}\nмиттєвий удар: {_THETA_M} = "
            f"{_number(k['theta_m'] * ARCSEC, 3)}″ (формула {_number(k['theta_m_formula'] * ARCSEC, 3)}″)\nудар "
            f"тривалістю {math_symbol('Delta_t')} = {_number(given['Delta_t'].to('s').magnitude)}\u00a0с: {_THETA_M} "
            f"= {_number(p['theta_m'] * ARCSEC, 3)}″",
        )
        return fig
    fig, (ax,) = _axes(legend_right=True)
    r = _step_data(J, J_e, spin, given["M"].to("N*m").magnitude)
    draw_step_apex(ax, r)
    s = r["step"]
    _style_apex(
        ax,
        f"задача 2.13, варіант {solution.variant}\nвідносна різниця моделювання і формул:\n"
        f"{_OMEGA_PR} {_difference(s['omega_pr_error'])}, {_LAMBDA} {_difference(s['lambda_error'])}, "
        f"{_THETA_M} {_difference(s['theta_m_error'])}",
    )
    return fig


# --- relative error of each formula across a parameter range ------------------------------------------------------
#: Integration tolerance of each sweep.  A sweep plots formula errors of 1e-3 … 1, so it needs far less than the
#: simulation's default 1e-10; each value here is the loosest that moves no plotted error by more than 1e-3 of
#: itself against the default (tests/test_seam.py checks this), and makes the plot 3–4× quicker to draw.
#: The step family keeps the default: its errors fall faster than 1/H² and reach the integration's own level.
#: The symbols of the sweeps' legends and conditions (TeX, inside mathtext).
_T, _JE = symbol_latex("theta_m"), symbol_latex("J_e")
_NUTATION_FREQUENCY = rf"${symbol_latex('lambda')} = H/{_JE}$ (2.18)"
_SPIN_LABEL = f"частота обертання ротора {math_symbol('n')}, об/хв"


def _rotor(J: float, J_e: float) -> str:
    """The rotor of a sweep in its title: «J = 5·10⁻⁴, Jₑ = 3·10⁻⁴ кг·м²»."""
    return f"{math_symbol('J')} = {_number(J)}, {math_symbol('J_e')} = {_number(J_e)}\u00a0кг·м²"


SWEEP_RTOL = MappingProxyType(
    {"impulse": 1e-9, "step": DEFAULT_RTOL, "gyropendulum": sim.FREQUENCY_RTOL, "gimbal": 1e-9, "gyrocompass": 1e-8}
)


@disk_cached
def _sweep_impulse(points=6, J=5e-4, J_e=3e-4, impulse=0.01, rtol=None):
    spins = np.geomspace(100.0, 3000.0, points)
    rows = [sim.impulse_nutation(J, J_e, w, impulse, rtol=rtol or SWEEP_RTOL["impulse"]) for w in spins]
    return {
        "x": spins * 60 / (2 * math.pi),
        "xlabel": _SPIN_LABEL,
        "errors": {
            _NUTATION_FREQUENCY: [r["lambda_error"] for r in rows],
            rf"${_T} = S/H$ (2.19)": [r["theta_m_error"] for r in rows],
        },
        "ratio": J * spins / impulse,
        "condition": rf"$H/S = 1/{_T}$",
        "title": f"удар $S$ = {_number(impulse)}\u00a0Н·м·с; {_rotor(J, J_e)}",
    }


@disk_cached
def _sweep_step(points=6, J=5e-4, J_e=3e-4, moment=1.0, rtol=None):
    spins = np.geomspace(100.0, 1500.0, points)
    rows = [sim.step_nutation(J, J_e, w, moment, rtol=rtol or SWEEP_RTOL["step"]) for w in spins]
    return {
        "x": spins * 60 / (2 * math.pi),
        "xlabel": _SPIN_LABEL,
        "errors": {
            rf"${symbol_latex('omega_pr')} = M/H$ (2.20)": [r["omega_pr_error"] for r in rows],
            _NUTATION_FREQUENCY: [r["lambda_error"] for r in rows],
            rf"${_T} = M {_JE}/H^2$ (2.21)": [r["theta_m_error"] for r in rows],
        },
        "ratio": (J * spins) ** 2 / (moment * J_e),
        "condition": rf"$H^2/(M {_JE}) = 1/{_T}$",
        "title": f"раптовий момент $M$ = {_number(moment)}\u00a0Н·м; {_rotor(J, J_e)}",
    }


@disk_cached
def _sweep_gyropendulum(points=5, J=5e-4, J_e=4e-4, m=0.5, l=0.02, g=9.8062, rtol=None):
    spins = np.geomspace(8.0, 300.0, points)
    rows = [
        sim.gyropendulum_frequencies(
            J, J_e, m, l, g, w, slow_periods=3.0, fast_periods=4.0, rtol=rtol or SWEEP_RTOL["gyropendulum"]
        )
        for w in spins
    ]
    return {
        "x": spins * 60 / (2 * math.pi),
        "xlabel": _SPIN_LABEL,
        "errors": {
            rf"${symbol_latex('omega_1')} = m g l/H$ (4.2)": [r["omega_1_error"] for r in rows],
            rf"${symbol_latex('omega_2')} = H/{symbol_latex(J_ep.name)}$ (4.3)": [r["omega_2_error"] for r in rows],
        },
        "ratio": (J * spins) ** 2 / (4 * (J_e + m * l * l) * m * g * l),
        "condition": rf"$H^2/(4 {symbol_latex(J_ep.name)} m g l)$",
        "title": f"гіромаятник: {_rotor(J, J_e)}, $m$ = {_number(m)}\u00a0кг, $l$ = {_number(l)}\u00a0м",
    }


@disk_cached
def _sweep_gimbal(points=5, spin=2000.0, rtol=None):
    inertias = dict(J_2X=4e-5, J_1X=2e-5, J_1Y=3e-5, J_1Z=1.5e-5)
    J, J_e = 1e-4, 6e-5
    kicks = np.geomspace(5.0, 200.0, points)
    rows = [
        sim.gimbal_nutation(inertias, J, J_e, spin, 0.5, a, periods=12, rtol=rtol or SWEEP_RTOL["gimbal"])
        for a in kicks
    ]
    return {
        "x": kicks,
        "xlabel": "початкова кутова швидкість навколо зовнішньої осі, рад/с",
        "errors": {
            rf"{_LAMBDA} (4.4)": [r["lambda_error"] for r in rows],
            "дрейф Магнуса (4.9)": [r["drift_error"] for r in rows],
        },
        "ratio": np.array([r["lambda"] / r["a"] for r in rows]),
        "condition": rf"${symbol_latex('lambda')}/a$ (мала нутація)",
        "title": f"гіроскоп у кардановому підвісі, {math_symbol('Omega')} = {_number(spin)}\u00a0рад/с, "
        f"{math_symbol('beta^*')} ≈ {_number(0.5)}\u00a0рад",
        "reverse": True,
    }


@disk_cached
def _sweep_compass(points=6, m=0.5, l=0.02, g=9.8062, omega=7.292e-5, latitude=math.radians(45), R=6.378e6, rtol=None):
    Hs = np.geomspace(0.5, 500.0, points)
    rows = [
        sim.gyrocompass_motion(
            H, m, l, g, omega, latitude, R, V_N=10.0, periods=3, rtol=rtol or SWEEP_RTOL["gyrocompass"]
        )
        for H in Hs
    ]
    return {
        "x": Hs,
        "xlabel": f"кінетичний момент {math_symbol('H')}, Н·м·с",
        "errors": {
            f"{math_symbol('omega_0')} (4.8)": [r["omega_0_error"] for r in rows],
            "швидкісна похибка (4.16)": [r["heading_error"] for r in rows],
        },
        "ratio": m * g * l / (Hs * omega * math.cos(latitude)),
        "condition": r"$m g l/(H \omega \cos\varphi)$",
        "title": f"маятниковий гірокомпас, {math_symbol('varphi')} = {_number(math.degrees(latitude))}°, "
        f"{math_symbol('V_N')} = {_number(10.0)}\u00a0м/с",
        "reverse": True,
    }


#: The families of :func:`formula_error` (read-only: the figures are kept on disk by family name).
SWEEPS = MappingProxyType(
    {
        "impulse": _sweep_impulse,
        "step": _sweep_step,
        "gyropendulum": _sweep_gyropendulum,
        "gimbal": _sweep_gimbal,
        "gyrocompass": _sweep_compass,
    }
)


def _mark_condition(ax, x, ratio, condition: str) -> None:
    """Vertical lines where the validity ratio equals 1 and 10 (interpolated on log scales)."""
    order = np.argsort(ratio)
    lr, lx = np.log(np.asarray(ratio)[order]), np.log(np.asarray(x)[order])
    for level, style in ((1.0, ":"), (10.0, "--")):
        if lr[0] <= math.log(level) <= lr[-1]:
            xv = math.exp(np.interp(math.log(level), lr, lx))
            ax.axvline(xv, color="0.35", ls=style, lw=1)
            ax.text(
                xv,
                0.03,
                f" {condition} = {_number(level)}",
                transform=ax.get_xaxis_transform(),
                fontsize=MIN_TEXT_PT,
                va="bottom",
                ha="right",
                rotation=90,
                color="0.35",
            )


def _plain_log_ticks(ax) -> None:
    """Decade ticks (1, 2, 5 × decades on a short range), labelled by the figure's reader ticks (no minor labels)."""
    ax.relim()
    ax.autoscale_view()
    for lim, setter, limiter in (
        (ax.get_xlim(), ax.set_xticks, ax.set_xlim),
        (ax.get_ylim(), ax.set_yticks, ax.set_ylim),
    ):
        lo, hi = (math.log10(v) for v in lim)
        decades = range(math.floor(lo), math.ceil(hi) + 1)
        if hi - lo < 2.5:
            ticks = [m * 10.0**k for k in decades for m in (1, 2, 5) if lo <= math.log10(m * 10.0**k) <= hi]
        else:
            step = max(1, round((hi - lo) / 6))
            ticks = [10.0**k for k in decades if lo <= k <= hi and k % step == 0]
        setter(ticks)
        limiter(lim)


def draw_formula_error(ax, data: dict) -> None:
    """|simulated / formula − 1| across a parameter range for one family of formulas (a sweep of :data:`SWEEPS`), on
    log axes, with the validity condition: the ratio named in the legend, ≫ 1 where the formula holds; lines mark 1
    and 10."""
    # each family's curves differ by marker and line style too, not only by hue (grayscale, colour-blind readers);
    # the condition lines are grey, apart from every curve
    for k, (label, errors) in enumerate(data["errors"].items()):
        marker, ls = (("o", "-"), ("s", "--"), ("^", "-."))[k % 3]
        ax.plot(
            data["x"],
            np.maximum(np.abs(errors), 1e-16),
            marker=marker,
            ms=3.5,
            lw=1.2,
            ls=ls,
            color=f"C{k}",
            label=label,
        )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.minorticks_off()
    _plain_log_ticks(ax)
    _mark_condition(ax, data["x"], data["ratio"], data["condition"])
    ax.set_xlabel(data["xlabel"])
    ax.set_ylabel("|моделювання / формула − 1|")
    ax.set_title(data["title"])
    ax.grid(alpha=0.3)
    ax.legend(loc="best")


def formula_error(kind: str, **options) -> Figure:
    """The book's figure of the relative error of a family of formulas against the full motion.

    ``kind``: one of :data:`SWEEPS` — ``"impulse"`` (2.18, 2.19 against the spin), ``"step"`` (2.18, 2.20, 2.21),
    ``"gyropendulum"`` (4.2, 4.3), ``"gimbal"`` (4.4, 4.9 against the nutation's size), ``"gyrocompass"`` (4.8, 4.16
    against H).  ``options`` go to the sweep (``points``, the fixed parameters).
    """
    if kind not in SWEEPS:
        raise ValueError(f"unknown family {kind!r}; known: {', '.join(SWEEPS)}")
    fig, (ax,) = _axes(figsize=(6.4, 3.6), top=0.9)
    draw_formula_error(ax, SWEEPS[kind](**options))
    return fig
