"""Figures of the book (matplotlib); every number plotted comes from gyrolab.

Each function returns a :class:`matplotlib.figure.Figure` and does not call
``plt.show()``, so notebooks display it and tests can inspect it.

Examples
--------
>>> fig = low_orbit_period_vs_density()
>>> len(fig.axes[0].collections) >= 1
True
"""
from __future__ import annotations

from types import MappingProxyType

import numpy as np
import sympy as sp
from matplotlib.figure import Figure

from gyrolab.core.units import Q_
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.course.chapter1.formulas import low_orbit_period, low_orbit_period_from_density
from gyrolab.course.chapter1.tasks import rolling_data, solve_rolling
from gyrolab.course.planets import all_planets, gravitational_constant
from gyrolab.mechanics.rotations import AXIS_NAMES, GIMBAL_AXIS_NAMES, RotationSequence
from gyrolab.present.figures import MIN_TEXT_PT, image, math_symbol
from gyrolab.present.views import view

__all__ = [
    "low_orbit_period_vs_density",
    "rolling_energy_split",
    "planet_on_density_plot",
    "rotation_picture",
    "rotation_picture_for",
    "nutation_trace",
    "step_nutation_plot",
    "impulse_nutation_plot",
    "gimbal_picture",
    "gimbal_chain_picture",
    "rolling_energy",
    "gimbal_chain",
]


#: Label offsets (points) that keep the crowded planet names apart.
PLANET_LABEL_OFFSETS = MappingProxyType({"uranus": (-4, 6), "jupiter": (5, -12), "venus": (-4, 6), "mercury": (5, 3), "earth": (5, -13)})


def label_planets_on_density_axis(ax, planets, rho, values, grid, highlight: str | None = None, offsets=PLANET_LABEL_OFFSETS) -> None:
    """Name each planet's point (``offsets``: points from the point, by planet id), ring the highlighted one, and put
    a few round densities on the log density axis."""
    fontsize = MIN_TEXT_PT
    for p, x, y in zip(planets, rho, values):
        offset = offsets.get(p.id, (4, 4))
        ax.annotate(p.name_uk, (x, y), textcoords="offset points", xytext=offset, fontsize=fontsize, ha="left" if offset[0] >= 0 else "right")
        if p.id == highlight:
            ax.scatter([x], [y], s=160, facecolors="none", edgecolors="C3", lw=2, zorder=4, label=p.name_uk)
    ax.set_xscale("log")
    ax.minorticks_off()  # a few plain labels read better, and draw much faster, than log minor labels
    ax.set_xticks([t for t in (500, 700, 1000, 1500, 2000, 3000, 5000, 7000) if grid[0] <= t <= grid[-1]])
    ax.set_xlabel(r"середня густина $\rho$, кг/м³")


def low_orbit_period_vs_density(highlight: str | None = None, source: str = "practicum") -> Figure:
    """Low-orbit period of every planet against its mean density, with the law T_c = √(3π/(γρ)).

    Parameters
    ----------
    highlight : str, optional
        Planet id to mark (the reader's variant).
    source : {"practicum", "formula_sheet"}
        Which planet table to plot.
    """
    planets = all_planets(source)
    gamma = gravitational_constant()
    rho = np.array([p.mean_density.to("kg/m^3").magnitude for p in planets])
    period = np.array(
        [low_orbit_period.evaluate(R=p.radius, g=p.gravity).to("min").magnitude for p in planets]
    )
    grid = np.geomspace(rho.min() * 0.8, rho.max() * 1.2, 100)
    law = low_orbit_period_from_density.evaluate(rho=Q_(grid, "kg/m^3"), gamma=gamma).to("min").magnitude

    # fixed margins: a layout engine would double the drawing time of every redraw in a picker
    fig = Figure(figsize=(6.4, 4.2))
    fig.subplots_adjust(left=0.13, right=0.97, bottom=0.13, top=0.97)
    ax = fig.add_subplot()
    T_c = symbol_latex("T_c")
    ax.plot(grid, law, color="0.4", lw=1.5, label=rf"закон ${T_c} = \sqrt{{3\pi/(\gamma\rho)}}$")
    ax.scatter(rho, period, color="C0", zorder=3, label=rf"${T_c} = 2\pi\sqrt{{R/g}}$ з таблиці")
    label_planets_on_density_axis(ax, planets, rho, period, grid, highlight)
    ax.set_yscale("log")
    ax.set_yticks([t for t in (60, 80, 100, 120, 150, 200, 250, 300) if law.min() * 0.9 <= t <= law.max() * 1.1])
    ax.set_ylabel(f"період низького супутника {math_symbol('T_c')}, хв")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    return fig


def rolling_energy_split(speed=Q_(1, "m/s")) -> Figure:
    """Kinetic energy of tasks 1.3–1.5 split into translation and rotation, as fractions of the total."""
    fig = Figure(figsize=(6.4, 3.2))
    fig.subplots_adjust(left=0.24, right=0.97, bottom=0.17, top=0.85)
    ax = fig.add_subplot()
    labels, trans, rot = [], [], []
    for task_id in ("1.3", "1.4", "1.5"):
        data = rolling_data(task_id)
        data["speed"] = speed
        s = solve_rolling(task_id, **data)
        total = s.results["T"].to("J").magnitude
        labels.append(f"{task_id}")
        trans.append(s.results["T_1"].to("J").magnitude / total)
        rot.append(s.results["T_2"].to("J").magnitude / total)
    y = np.arange(len(labels))
    ax.barh(y, trans, color="C0", label=f"поступальний рух {math_symbol('T_1')}")
    ax.barh(y, rot, left=trans, color="C1", hatch="//", edgecolor="white", label=f"обертання {math_symbol('T_2')}")
    for yi, a, b in zip(y, trans, rot):
        for x, share in ((a / 2, a), (a + b / 2, b)):
            ax.text(x, yi, f"{reader_text(100 * share, '.0f')}\u00a0%", ha="center", va="center", color="white", weight="bold",
                    bbox={"boxstyle": "round,pad=0.15", "facecolor": "0.2", "edgecolor": "none", "alpha": 0.55})
    ax.set_yticks(y, ["суцільна куля\n(задача 1.3)", "порожня куля\n(задача 1.4)", "велосипед\n(задача 1.5)"])
    ax.set_xlim(0, 1)
    ax.set_xlabel("частка повної кінетичної енергії")
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2, frameon=False)
    return fig


def planet_on_density_plot(task, solution) -> Figure:
    """Renderer for a planet picker: the low-orbit plot with the chosen planet marked."""
    return low_orbit_period_vs_density(highlight=solution.variant)


# --- chapter 2 ---------------------------------------------------------------------------------------
#: Table 2.1: which axis of the initial frame is drawn vertical (variant 1: ξ, 2: η, 3: ζ).
VERTICAL_AXIS_OPTIONS = {1: "ξ", 2: "η", 3: "ζ"}


def text_label(latex_name: str) -> str:
    r"""A symbol of the pictures (an axis, an angle), given in TeX, as mathtext: as the page's formulas set it.

    >>> text_label(r"\xi_1"), text_label("x_c")
    ('$\\xi_1$', '$x_c$')
    """
    return f"${latex_name}$"


def _draw_rotation_frames(ax, sequence, vertical: int, angles_deg, names=None) -> None:

    names = names or AXIS_NAMES
    if vertical not in VERTICAL_AXIS_OPTIONS:
        raise ValueError(f"vertical axis option must be 1, 2 or 3 (the axis of the initial frame drawn up), got {vertical!r}")
    # a cyclic permutation of (ξ, η, ζ) that puts the chosen axis up (keeps the picture right-handed)
    order = {3: (0, 1, 2), 2: (2, 0, 1), 1: (1, 2, 0)}[vertical]
    numeric = RotationSequence(sequence.axes, tuple(sp.Float(v) for v in np.radians(angles_deg)))
    frames = [np.eye(3)] + [np.array(numeric.dcm_between(0, k), dtype=float) for k in (1, 2, 3)]
    # S, T, K, P: the two intermediate frames differ by line style, not only by hue (grayscale, colour-blind readers)
    styles = [("black", 2.0, "-"), ("#006BA4", 1.2, "--"), ("#FF800E", 1.6, ":"), ("tab:red", 2.0, "-")]
    for k, (A, (color, width, ls)) in enumerate(zip(frames, styles)):
        for j in range(3):
            v = A[:, j][list(order)]
            ax.plot([0, v[0]], [0, v[1]], [0, v[2]], color=color, lw=width, ls=ls)
            ax.text(*(1.1 * v), text_label(names[k][j]), color=color, fontsize=MIN_TEXT_PT, ha="center", va="center")
    # the angle of each rotation: an arc in its rotation plane from an old axis to its new position
    in_plane = {1: (1, 2), 2: (2, 0), 3: (0, 1)}  # (p, q) indices with (n, p, q) right-handed
    for k, (axis, angle) in enumerate(zip(sequence.axes, np.radians(angles_deg))):
        p_idx, q_idx = in_plane[axis]
        p, q = frames[k][:, p_idx], frames[k][:, q_idx]
        t = np.linspace(0, angle, 20)
        radius = 0.35 + 0.12 * k
        arc = radius * (np.outer(np.cos(t), p) + np.outer(np.sin(t), q))[:, list(order)]
        ax.plot(arc[:, 0], arc[:, 1], arc[:, 2], color="tab:purple", lw=1.2)
        mid = arc[len(t) // 2] * 1.15
        ax.text(*mid, text_label(symbol_latex(sequence.angles[k].name)), color="tab:purple", fontsize=MIN_TEXT_PT, ha="center", va="center")
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-1, 1)
    ax.set_box_aspect((1, 1, 1), zoom=1.45)  # the frames fill the panel: 3D axes leave a wide margin
    ax.set_axis_off()
    ax.view_init(elev=20, azim=30)
    ax.set_title(f"вертикаль — {text_label(names[0][vertical - 1])}", pad=0)


def rotation_picture(sequence, verticals=(1, 2, 3), angles_deg=(35.0, 25.0, 30.0), names=None) -> Figure:
    """The frames of a rotation sequence in 3D — S (black), T (dashed), K (dotted), P (red) — one panel per
    vertical-axis option of Table 2.1 (ξ, η or ζ up).

    Parameters
    ----------
    sequence : RotationSequence
    verticals : options of Table 2.1 to draw (1: ξ, 2: η, 3: ζ vertical).
    angles_deg : three angles used for the picture (the DCM itself is symbolic).
    """
    # three panels fill the page's width (6,6 in, 594 px): nothing shrinks below the style's text sizes on a phone
    fig = Figure(figsize=(2.2 * len(verticals), 2.7) if len(verticals) > 1 else (3.4, 3.4))
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.84 if len(verticals) > 1 else 0.8, wspace=0.0)
    for n, vertical in enumerate(verticals, start=1):
        _draw_rotation_frames(fig.add_subplot(1, len(verticals), n, projection="3d"), sequence, vertical, angles_deg, names)
    angles = ", ".join(f"{text_label(symbol_latex(a.name))} = {reader_text(d, '.0f')}°" for a, d in zip(sequence.angles, np.asarray(angles_deg)))
    fig.suptitle(f"послідовність {sequence.label};{' ' if len(verticals) > 1 else chr(10)}{angles}")
    return fig


def nutation_trace(omega_pr: float, lam: float, theta_impulse: float = 0.0, periods: float = 3.0) -> Figure:
    """Apex of the main axis from the approximate theory (2.18)–(2.21), angles in arcseconds.

    A step moment gives the cycloid α = ω_pr(t − sin λt/λ), β = ω_pr(1 − cos λt)/λ; an impulse
    (``theta_impulse`` = ϑ_m of (2.19)) gives a circle of that radius about the new angular momentum.
    One or the other: each is drawn in the axes of its own figure of the book, and those two pairs of axes
    are mirror images (the simulations check each in its own axes, ``simulation_plots._IMPULSE_AXES`` and
    ``_STEP_AXES``), so a sum of the two would circle the wrong way for one of them.
    """
    if lam <= 0:
        raise ValueError(f"nutation frequency must be positive, got {lam!r}")
    if omega_pr != 0 and theta_impulse != 0:
        raise ValueError(f"nutation_trace draws a step moment (omega_pr={omega_pr!r}) or an impulse "
                         f"(theta_impulse={theta_impulse!r}), not both: their axes are mirror images")
    t = np.linspace(0, periods * 2 * np.pi / lam, 600)
    arcsec = 180 / np.pi * 3600
    alpha = omega_pr * (t - np.sin(lam * t) / lam) + theta_impulse * np.sin(lam * t)  # one term is zero
    beta = omega_pr * (1 - np.cos(lam * t)) / lam + theta_impulse * (1 - np.cos(lam * t))
    fig = Figure(figsize=(6.4, 3.0))
    fig.subplots_adjust(left=0.17, right=0.97, bottom=0.18, top=0.9)
    ax = fig.add_subplot()
    ax.plot(alpha * arcsec, beta * arcsec, color="C0")
    ax.set_aspect("equal", adjustable="datalim")
    ax.locator_params(nbins=6)  # a tick in the standard form (2·10⁻⁴) is wide: fewer of them
    ax.set_xlabel(r"$\alpha$, ″")
    ax.set_ylabel(r"$\beta$, ″")
    ax.grid(alpha=0.3)
    return fig


def step_nutation_plot(task, solution) -> Figure:
    """Renderer for the 2.13 picker: the apex trace for the chosen variant."""
    r = solution.results
    fig = nutation_trace(r["omega_pr"].to("rad/s").magnitude, r["lambda"].to("rad/s").magnitude)
    fig.axes[0].set_title(f"задача 2.13, варіант {solution.variant}: прецесія з нутацією (циклоїда)")
    return fig


def rotation_picture_for(task, solution) -> Figure:
    """Renderer for the 2.1/2.3 pickers: the chosen sequence with each vertical-axis option of Table 2.1."""
    return rotation_picture(solution.symbolic["sequence"])


def gimbal_picture(task, solution) -> Figure:
    """Renderer for the 2.5 picker: the gimbal chain with the base axis of the chosen variant (Table 2.4) up."""
    return rotation_picture(solution.symbolic["sequence"], verticals=(solution.symbolic["vertical"],), names=GIMBAL_AXIS_NAMES)


def gimbal_chain_picture(task, solution) -> Figure:
    """Renderer for task 3.3: the gimbal chain of task 2.5 on a fixed base, the base's axis Z up."""
    return rotation_picture(solution.symbolic["sequence"], verticals=(3,), names=GIMBAL_AXIS_NAMES)


def impulse_nutation_plot(task, solution) -> Figure:
    """Renderer for the 2.12 picker: after an impulse the apex circles the new angular momentum (2.18)–(2.19)."""
    r = solution.results
    fig = nutation_trace(0.0, r["lambda"].to("rad/s").magnitude, theta_impulse=r["theta_m"].to("rad").magnitude, periods=1.0)
    fig.axes[0].set_title(f"задача 2.12, варіант {solution.variant}: нутаційний конус після удару")
    return fig


# --- the figures as the chapters show them (kept on disk: gyrolab.present.figures) ------------------------------
def rolling_energy():
    """Chapter 1's figure: the kinetic energy of the rolling bodies of tasks 1.3–1.5, translation against rotation."""
    return image(rolling_energy_split)


def gimbal_chain(task_id: str = "3.3", variant: str = "1"):
    """Chapter 3's picture of the gimbal gyroscope of task 3.3: the chain of task 2.5 on a fixed base, Z up."""
    return view(gimbal_chain_picture, task_id, variant)
