"""Figures of chapter 4 (matplotlib); every plotted number comes from :mod:`gyrolab.course.chapter4.formulas` and the planet tables.

Examples
--------
>>> fig = schuler_period_vs_density()
>>> len(fig.axes[0].lines)
2
"""
from __future__ import annotations

import math
from types import MappingProxyType

import numpy as np
import sympy as sp
from matplotlib.figure import Figure

from gyrolab.core.units import Q_
from gyrolab.present.captions import variant_title
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4.derivations import derive_gimbal_impacts, exact_gyropendulum_frequencies
from gyrolab.course.chapter4.tasks import planet_angular_rate
from gyrolab.course.planets import all_planets, get_planet, gravitational_constant
from gyrolab.present.figures import MIN_TEXT_PT, image, math_symbol
from gyrolab.present.plots import label_planets_on_density_axis

__all__ = ["gyropendulum_frequencies_vs_spin", "gyropendulum_frequencies_plot", "compass_velocity_error_plot", "schuler_period_vs_density", "gimbal_impact_plot",
           "compass_velocity_error", "schuler_period", "gimbal_impact"]


#: Label offsets (points) of the planet names on the Schuler plot, whose linear period axis crowds the dense planets.
SCHULER_LABEL_OFFSETS = MappingProxyType({"uranus": (-4, 6), "jupiter": (-6, -14), "neptune": (7, -3), "moon": (-5, 6),
                                          "mars": (5, -13), "venus": (-5, 6), "mercury": (5, 3), "earth": (5, -13)})


def _figure(height: float = 3.8, right: float = 0.97) -> tuple[Figure, object]:
    # fixed margins: a layout engine would double the drawing time of every redraw in a picker
    fig = Figure(figsize=(6.4, height))
    fig.subplots_adjust(left=0.13, right=right, bottom=0.14, top=0.9)
    return fig, fig.add_subplot()


def _decade_ticks(ax, which: str, values, most: int = 8) -> None:
    """Decade ticks spanning ``values``, every decade or every second one so that at most ``most`` are drawn; their
    labels are the figure's reader ticks (:mod:`gyrolab.present.figures`), 10⁻², 1, 10³."""
    values = np.asarray(values, dtype=float)
    lo, hi = np.floor(np.log10(values[values > 0].min())), np.ceil(np.log10(values.max()))
    step = int(np.ceil((hi - lo + 1) / most))
    exps = [e for e in range(int(lo), int(hi) + 1) if e % step == 0]
    (ax.set_xticks if which == "x" else ax.set_yticks)(10.0 ** np.array(exps, dtype=float))


def gyropendulum_frequencies_vs_spin(J, J_e, m, l, g_pl, n_mark=None, title: str = "") -> Figure:
    """Both frequencies of a gyropendulum against the spin rate: exact (solid) and (4.2)/(4.3) (dashed).

    The approximations cross where H² = J′ₑ·mgl; near and below it they fail, while the exact
    frequencies stay apart (their product is always mgl/J′ₑ).  Quantities in any units.
    """
    J_ep = S.suspension_inertia.evaluate(J_e=J_e, m=m, l=l)
    mgl = (m * g_pl * l).to("N*m")
    H_cross = np.sqrt((J_ep * mgl).to("(N*m*s)^2").magnitude)
    n_cross = Q_(H_cross, "N*m*s") / J
    n_grid = np.geomspace(n_cross.to("rpm").magnitude / 30, n_cross.to("rpm").magnitude * 3000, 120) * Q_(1, "rpm")
    H = (J * n_grid).to("N*m*s")
    values = {"H": H, S.J_ep.name: J_ep, "m": m, "g_pl": g_pl, "l": l}
    exact = [f.evaluate(**{s.name: values[s.name] for s in f.parameters}).to("rad/s").magnitude for f in exact_gyropendulum_frequencies()]
    approx = [
        S.gyropendulum_slow_frequency.evaluate(m=m, g_pl=g_pl, l=l, H=H).to("rad/s").magnitude,
        S.gyropendulum_fast_frequency.evaluate(H=H, **{S.J_ep.name: J_ep}).to("rad/s").magnitude,
    ]
    fig, ax = _figure()
    x = n_grid.to("rpm").magnitude
    for k, (e, a) in enumerate(zip(exact, approx)):
        # ω₁ and ω₂ differ by marker as well as hue (grayscale, colour-blind readers)
        mark = {"marker": "os"[k], "markevery": 12, "ms": 3.5}
        omega = math_symbol(f"omega_{k + 1}")
        ax.plot(x, e, color=f"C{k}", lw=2, label=f"{omega} точно", **mark)
        ax.plot(x, a, color=f"C{k}", lw=1, ls="--", label=f"{omega} за ({('4.2', '4.3')[k]})", **mark)
    ax.axvline(n_cross.to("rpm").magnitude, color="0.5", lw=1, ls=":")
    ax.annotate(f"$H^2 = {symbol_latex(S.J_ep.name)} m g l$", (n_cross.to("rpm").magnitude, min(exact[0].min(), approx[0].min())),
                xytext=(4, 8), textcoords="offset points", fontsize=MIN_TEXT_PT)
    if n_mark is not None:
        ax.axvline(n_mark.to("rpm").magnitude, color="C3", lw=1.5, label="варіант")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.minorticks_off()  # log minor labels cost more to draw than the curves
    _decade_ticks(ax, "x", x)
    _decade_ticks(ax, "y", np.concatenate([*exact, *approx]))
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(min(e.min() for e in exact) / 2, max(a.max() for a in approx) * 2)
    ax.set_xlabel(f"частота обертання ротора {math_symbol('n')}, об/хв")
    ax.set_ylabel("кутова частота, рад/с")
    ax.set_title(title)
    ax.legend(ncol=3, loc="upper left")
    ax.grid(True, which="major", alpha=0.3)
    return fig


def gyropendulum_frequencies_plot(task, solution) -> Figure:
    """Renderer for the 4.1 picker: the variant's gyropendulum across spin rates."""
    v = {g.symbol: g.value for g in solution.given}
    return gyropendulum_frequencies_vs_spin(
        v["J"], v["J_e"], v["m"], v["l"], v["g_pl"], n_mark=v["n"], title=f"задача 4.1, {variant_title(task, solution.variant)}"
    )


def compass_velocity_error_plot(planet_id: str = "earth", speeds_kmh=(10, 20, 40, 60)) -> Figure:
    """The gyrocompass's velocity error (4.16) against latitude, for several northward speeds."""

    planet = get_planet(planet_id)
    latitude = np.linspace(0, 85, 171)
    fig, ax = _figure()
    for k, v in enumerate(speeds_kmh):
        beta = S.compass_velocity_error.evaluate(
            V_N=Q_(v, "km/h"), R_pl=planet.radius, omega_pl=planet_angular_rate(planet), varphi_g=Q_(latitude, "deg")
        ).to("deg").magnitude
        ax.plot(latitude, -beta, color=f"C{k}", ls=("-", "--", "-.", ":")[k % 4], label=f"{reader_text(v, 'g')}\u00a0км/год")
    ax.set_yscale("log")
    ax.minorticks_off()
    _decade_ticks(ax, "y", [line.get_ydata().min() for line in ax.lines] + [line.get_ydata().max() for line in ax.lines])
    ax.set_xlabel(f"широта {math_symbol('varphi')}, °")
    ax.set_ylabel(f"швидкісна похибка $|{symbol_latex('beta^*')}|$, °")
    ax.set_title(f"гірокомпас, курс на північ ({planet.name_uk})")
    ax.legend()
    ax.grid(True, which="major", alpha=0.3)
    return fig


def schuler_period_vs_density() -> Figure:
    """Schuler period of every planet from its g and R, against its mean density, with (4.21) as printed and corrected."""
    planets = all_planets()
    gamma = gravitational_constant()
    rho = np.array([p.mean_density.to("kg/m^3").magnitude for p in planets])
    period = np.array([(2 * math.pi / S.schuler_frequency.evaluate(g_pl=p.gravity, R_pl=p.radius)).to("min").magnitude for p in planets])
    grid = np.geomspace(rho.min() * 0.8, rho.max() * 1.2, 60)
    fig, ax = _figure(4.0)
    for formula, style, label in (
        (S.schuler_frequency_from_density, "-", r"$2\pi/\omega$, $\omega = 2\sqrt{\pi\gamma\rho/3}$"),
        (S.schuler_frequency_from_density_printed, "--", r"як надруковано в (4.21): $\omega = 2\sqrt{\gamma\rho/3}$"),
    ):
        w = formula.evaluate(gamma=gamma, rho_pl=Q_(grid, "kg/m^3")).to("rad/s").magnitude
        ax.plot(grid, 2 * math.pi / w / 60, color="0.4", ls=style, lw=1.4, label=label)
    ax.scatter(rho, period, color="C0", zorder=3, label=r"$2\pi\sqrt{R/g}$ з таблиці")
    label_planets_on_density_axis(ax, planets, rho, period, grid, offsets=SCHULER_LABEL_OFFSETS)
    ax.set_ylabel("період Шулера, хв")
    ax.legend()
    ax.grid(True, which="major", alpha=0.3)
    return fig


def gimbal_impact_plot(A: float = 3.0, J3: float = 1.0) -> Figure:
    """4.20*: the apex trace (α, β) in units of S/H after the same impulse about the outer and the inner axis.

    ``A`` and ``J3`` are the moments of inertia about the outer and the inner axis (any unit, only
    their ratio matters); the curves come from :func:`gyrolab.course.chapter4.derivations.derive_gimbal_impacts`.
    """

    _, motions = derive_gimbal_impacts()
    t = sp.Symbol("t", nonnegative=True)
    As, J3s, Hs, Ss = sp.symbols("A J_3 H S", positive=True)
    values = {As: A, J3s: J3, Hs: 1.0, Ss: 1.0}
    period = 2 * math.pi * math.sqrt(A * J3)
    times = np.linspace(0, period, 200)
    fig, ax = _figure(4.0, right=0.62)  # the legend at the right: inside, it would cover an ellipse
    for k, (axis, label) in enumerate((("outer", "удар навколо\nзовнішньої осі"), ("inner", "удар навколо\nвнутрішньої осі"))):
        alpha, beta = (sp.lambdify(t, q.subs(values), "numpy")(times) for q in motions[axis])
        ax.plot(alpha * np.ones_like(times), beta * np.ones_like(times), color=f"C{k}", ls=("-", "--")[k], label=label)
        ax.scatter([np.mean(alpha)], [np.mean(beta)], color=f"C{k}", marker="x")
    ax.scatter([0], [0], color="k", s=12, label="до удару")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(r"$\alpha \cdot H/S$")
    ax.set_ylabel(r"$\beta \cdot H/S$")
    ax.set_title(f"${symbol_latex('A')}/{symbol_latex('J_3')}$ = {reader_text(A / J3, '.4g')}: хрестики — середнє положення осі після удару",
                 loc="left")
    ax.legend(loc="upper left", bbox_to_anchor=(1.04, 1.0), borderaxespad=0)
    ax.grid(alpha=0.3)
    return fig


# --- the figures as chapter 4 shows them (kept on disk: gyrolab.present.figures) -------------------------------
def compass_velocity_error():
    """The gyrocompass's velocity error (4.16) against latitude, for a few ship speeds, on the Earth."""
    return image(compass_velocity_error_plot)


def schuler_period():
    """The Schuler period of every planet against its mean density."""
    return image(schuler_period_vs_density)


def gimbal_impact(A: float = 3.0, J3: float = 1.0):
    """Task 4.20*: the motion after an impact about the inner and about the outer axis."""
    return image(gimbal_impact_plot, A=A, J3=J3)
