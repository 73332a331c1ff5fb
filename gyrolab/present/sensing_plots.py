"""Figures of chapter 4 (matplotlib), drawn from :mod:`gyrolab.course.figure_data` (the formulas of
:mod:`gyrolab.course.chapter4.formulas` and the planet tables).

As in :mod:`.plots`: ``draw_<what>(ax, data, …)`` draws a figure on the axes it is given, ``<what>(…)`` is the book's
figure of it.

Examples
--------
>>> fig = schuler_periods()
>>> len(fig.axes[0].lines)
2
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np
from matplotlib.figure import Figure

from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.figure_data import (
    GyropendulumData,
    compass_velocity_error_data,
    gimbal_impact_data,
    gyropendulum_frequencies_data,
    schuler_period_data,
)
from gyrolab.course.planets import get_planet
from gyrolab.present.captions import variant_title
from gyrolab.present.figures import MIN_TEXT_PT, math_symbol
from gyrolab.present.plots import draw_planet_labels

__all__ = [
    "draw_gyropendulum_frequencies",
    "gyropendulum_frequencies",
    "draw_compass_velocity_error",
    "compass_velocity_error",
    "draw_schuler_periods",
    "schuler_periods",
    "draw_gimbal_impact",
    "gimbal_impact",
]


#: Label offsets (points) of the planet names on the Schuler plot, whose linear period axis crowds the dense planets.
_SCHULER_LABEL_OFFSETS = MappingProxyType(
    {
        "uranus": (-4, 6),
        "jupiter": (-6, -14),
        "neptune": (7, -3),
        "moon": (-5, 6),
        "mars": (5, -13),
        "venus": (-5, 6),
        "mercury": (5, 3),
        "earth": (5, -13),
    }
)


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


def draw_gyropendulum_frequencies(ax, data: GyropendulumData, n_mark=None, title: str = "") -> None:
    """Both frequencies of a gyropendulum against the spin rate: exact (solid) and (4.2)/(4.3) (dashed)
    (:func:`~gyrolab.course.figure_data.gyropendulum_frequencies_data`); ``n_mark``, a spin rate to mark (rev/min).

    The approximations cross where H² = J′ₑ·mgl; near and below it they fail, while the exact frequencies stay apart.
    """
    x, exact, approx = data.n, data.exact, data.approx
    for k, (e, a) in enumerate(zip(exact, approx)):
        # ω₁ and ω₂ differ by marker as well as hue (grayscale, colour-blind readers)
        mark = {"marker": "os"[k], "markevery": 12, "ms": 3.5}
        omega = math_symbol(f"omega_{k + 1}")
        ax.plot(x, e, color=f"C{k}", lw=2, label=f"{omega} точно", **mark)
        ax.plot(x, a, color=f"C{k}", lw=1, ls="--", label=f"{omega} за ({('4.2', '4.3')[k]})", **mark)
    ax.axvline(data.n_cross, color="0.5", lw=1, ls=":")
    ax.annotate(
        f"$H^2 = {symbol_latex(S.J_ep.name)} m g l$",
        (data.n_cross, min(exact[0].min(), approx[0].min())),
        xytext=(4, 8),
        textcoords="offset points",
        fontsize=MIN_TEXT_PT,
    )
    if n_mark is not None:
        ax.axvline(n_mark, color="C3", lw=1.5, label="варіант")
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


def gyropendulum_frequencies(task, solution) -> Figure:
    """The 4.1 picker's figure: the variant's gyropendulum across spin rates, its own rate marked."""
    v = {g.symbol: g.value for g in solution.given}
    fig, ax = _figure()
    draw_gyropendulum_frequencies(
        ax,
        gyropendulum_frequencies_data(v["J"], v["J_e"], v["m"], v["l"], v["g_pl"]),
        n_mark=v["n"].to("rpm").magnitude,
        title=f"задача 4.1, {variant_title(task, solution.variant)}",
    )
    return fig


def draw_compass_velocity_error(ax, data, planet_name: str) -> None:
    """The gyrocompass's velocity error (4.16) against latitude, a curve per northward speed
    (:func:`~gyrolab.course.figure_data.compass_velocity_error_data`), on the planet named ``planet_name``."""
    latitude, errors = data
    for k, (v, beta) in enumerate(errors.items()):
        ax.plot(
            latitude, beta, color=f"C{k}", ls=("-", "--", "-.", ":")[k % 4], label=f"{reader_text(v, 'g')}\u00a0км/год"
        )
    ax.set_yscale("log")
    ax.minorticks_off()
    _decade_ticks(ax, "y", [b.min() for b in errors.values()] + [b.max() for b in errors.values()])
    ax.set_xlabel(f"широта {math_symbol('varphi')}, °")
    ax.set_ylabel(f"швидкісна похибка $|{symbol_latex('beta^*')}|$, °")
    ax.set_title(f"гірокомпас, курс на північ ({planet_name})")
    ax.legend()
    ax.grid(True, which="major", alpha=0.3)


def compass_velocity_error(planet_id: str = "earth", speeds_kmh=(10, 20, 40, 60)) -> Figure:
    """Chapter 4's figure of the gyrocompass's velocity error (4.16) against latitude, for a few ship speeds."""
    fig, ax = _figure()
    draw_compass_velocity_error(ax, compass_velocity_error_data(planet_id, speeds_kmh), get_planet(planet_id).name_uk)
    return fig


def draw_schuler_periods(ax, data) -> None:
    """The Schuler period of every planet from its g and R against its mean density, with (4.21) corrected and as
    printed (:func:`~gyrolab.course.figure_data.schuler_period_data`)."""
    for law, style, label in zip(
        data.laws,
        ("-", "--"),
        (
            r"$2\pi/\omega$, $\omega = 2\sqrt{\pi\gamma\rho/3}$",
            r"як надруковано в (4.21): $\omega = 2\sqrt{\gamma\rho/3}$",
        ),
    ):
        ax.plot(data.grid, law, color="0.4", ls=style, lw=1.4, label=label)
    ax.scatter(data.rho, data.period, color="C0", zorder=3, label=r"$2\pi\sqrt{R/g}$ з таблиці")
    draw_planet_labels(ax, data, data.period, offsets=_SCHULER_LABEL_OFFSETS)
    ax.set_ylabel("період Шулера, хв")
    ax.legend()
    ax.grid(True, which="major", alpha=0.3)


def schuler_periods() -> Figure:
    """Chapter 4's figure: the Schuler period of every planet against its mean density."""
    fig, ax = _figure(4.0)
    draw_schuler_periods(ax, schuler_period_data())
    return fig


def draw_gimbal_impact(ax, data, ratio: float) -> None:
    """4.20*: the apex trace (α, β) in units of S/H after the same impulse about the outer and the inner axis
    (:func:`~gyrolab.course.figure_data.gimbal_impact_data`), the inertias' ratio A/J₃ ``ratio`` in the title."""
    for k, (axis, label) in enumerate(
        (("outer", "удар навколо\nзовнішньої осі"), ("inner", "удар навколо\nвнутрішньої осі"))
    ):
        alpha, beta = data[axis]
        ax.plot(alpha, beta, color=f"C{k}", ls=("-", "--")[k], label=label)
        # the two means differ by their cross as well as by hue (grayscale)
        ax.scatter([np.mean(alpha)], [np.mean(beta)], color=f"C{k}", marker=("x", "+")[k], s=(36, 64)[k])
    ax.scatter([0], [0], color="k", s=12, label="до удару")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(r"$\alpha \cdot H/S$")
    ax.set_ylabel(r"$\beta \cdot H/S$")
    ax.set_title(
        f"${symbol_latex('A')}/{symbol_latex('J_3')}$ = {reader_text(ratio, '.4g')}: хрестики — середнє "
        "положення осі після удару",
        loc="left",
    )
    ax.legend(loc="upper left", bbox_to_anchor=(1.04, 1.0), borderaxespad=0)
    ax.grid(alpha=0.3)


def gimbal_impact(A: float = 3.0, J3: float = 1.0) -> Figure:
    """Task 4.20*'s figure: the motion after an impact about the inner and about the outer axis (``A``, ``J3``: the
    moments of inertia about the outer and the inner axis, any unit)."""
    fig, ax = _figure(4.0, right=0.62)  # the legend at the right: inside, it would cover an ellipse
    draw_gimbal_impact(ax, gimbal_impact_data(A, J3), A / J3)
    return fig
