"""Figures of chapters 1–3 (matplotlib); every number plotted comes from gyrolab.

Each figure is drawn by ``draw_<what>(ax, data, …)`` on the axes it is given, from data the course computes
(:mod:`gyrolab.course.figure_data`); ``<what>(…)`` is the book's figure of it, a :class:`matplotlib.figure.Figure`
of the book's size — of a task's variant, ``<what>(task, solution)``, what a picker and
:func:`~gyrolab.present.rendering.view` call; else of its parameters, what :func:`~gyrolab.present.figures.image` and a
slider call.  Nothing calls ``plt.show()``: notebooks display the figure and tests inspect it.

Examples
--------
>>> from gyrolab import get_task
>>> fig = low_orbit_periods(get_task("1.1"), get_task("1.1").solve("earth"))
>>> len(fig.axes[0].collections) >= 1
True
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np
from matplotlib.figure import Figure

from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.core.notation.units import unit_text
from gyrolab.core.task import Curves
from gyrolab.core.units import Q_
from gyrolab.course.figure_data import (
    DensityData,
    low_orbit_period_data,
    nutation_apex_data,
    rolling_energy_data,
    rotation_frames_data,
)
from gyrolab.mechanics.rotations import AXIS_NAMES, GIMBAL_AXIS_NAMES
from gyrolab.present.figures import MIN_TEXT_PT, math_symbol

__all__ = [
    "draw_low_orbit_periods",
    "low_orbit_periods",
    "draw_rolling_energy",
    "rolling_energy",
    "draw_rotation_frames",
    "rotation_frames",
    "gimbal_frames",
    "gimbal_chain",
    "draw_nutation_apex",
    "step_nutation",
    "impulse_nutation",
    "draw_planet_labels",
    "draw_curves",
    "task_curves",
]


#: Label offsets (points) that keep the crowded planet names apart.
_PLANET_LABEL_OFFSETS = MappingProxyType(
    {"uranus": (-4, 6), "jupiter": (5, -12), "venus": (-4, 6), "mercury": (5, 3), "earth": (5, -13)}
)


def draw_planet_labels(
    ax, data: DensityData, values, highlight: str | None = None, offsets=_PLANET_LABEL_OFFSETS
) -> None:
    """Name each planet's point (``offsets``: points from the point, by planet id), ring the highlighted one, and put
    a few round densities on the log density axis."""
    fontsize = MIN_TEXT_PT
    for p, x, y in zip(data.planets, data.rho, values):
        offset = offsets.get(p.id, (4, 4))
        ax.annotate(
            p.name_uk,
            (x, y),
            textcoords="offset points",
            xytext=offset,
            fontsize=fontsize,
            ha="left" if offset[0] >= 0 else "right",
        )
        if p.id == highlight:
            ax.scatter([x], [y], s=160, facecolors="none", edgecolors="C3", lw=2, zorder=4, label=p.name_uk)
    ax.set_xscale("log")
    ax.minorticks_off()  # a few plain labels read better, and draw much faster, than log minor labels
    ax.set_xticks([t for t in (500, 700, 1000, 1500, 2000, 3000, 5000, 7000) if data.grid[0] <= t <= data.grid[-1]])
    ax.set_xlabel(r"середня густина $\rho$, кг/м³")


def draw_low_orbit_periods(ax, data: DensityData, highlight: str | None = None) -> None:
    """Task 1.1: the low-orbit period of every planet against its mean density, with the law T_c = √(3π/(γρ))
    (:func:`~gyrolab.course.figure_data.low_orbit_period_data`); ``highlight``, a planet id to mark (the variant)."""
    (law,) = data.laws
    T_c = symbol_latex("T_c")
    ax.plot(data.grid, law, color="0.4", lw=1.5, label=rf"закон ${T_c} = \sqrt{{3\pi/(\gamma\rho)}}$")
    ax.scatter(data.rho, data.period, color="C0", zorder=3, label=rf"${T_c} = 2\pi\sqrt{{R/g}}$ з таблиці")
    draw_planet_labels(ax, data, data.period, highlight)
    ax.set_yscale("log")
    ax.set_yticks([t for t in (60, 80, 100, 120, 150, 200, 250, 300) if law.min() * 0.9 <= t <= law.max() * 1.1])
    ax.set_ylabel(f"період низького супутника {math_symbol('T_c')}, хв")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)


def low_orbit_periods(task, solution) -> Figure:
    """The 1.1 picker's figure: the low-orbit periods of the planets, the variant's planet marked."""
    # fixed margins: a layout engine would double the drawing time of every redraw in a picker
    fig = Figure(figsize=(6.4, 4.2))
    fig.subplots_adjust(left=0.13, right=0.97, bottom=0.13, top=0.97)
    draw_low_orbit_periods(fig.add_subplot(), low_orbit_period_data(), highlight=solution.variant)
    return fig


def draw_rolling_energy(ax, data) -> None:
    """Tasks 1.3–1.5: each body's kinetic energy split into translation and rotation, as fractions of the total
    (:func:`~gyrolab.course.figure_data.rolling_energy_data`)."""
    labels, trans, rot = data
    y = np.arange(len(labels))
    ax.barh(y, trans, color="C0", label=f"поступальний рух {math_symbol('T_1')}")
    ax.barh(y, rot, left=trans, color="C1", hatch="//", edgecolor="white", label=f"обертання {math_symbol('T_2')}")
    for yi, a, b in zip(y, trans, rot):
        for x, share in ((a / 2, a), (a + b / 2, b)):
            ax.text(
                x,
                yi,
                f"{reader_text(100 * share, '.0f')}\u00a0%",
                ha="center",
                va="center",
                color="white",
                weight="bold",
                bbox={"boxstyle": "round,pad=0.15", "facecolor": "0.2", "edgecolor": "none", "alpha": 0.55},
            )
    ax.set_yticks(y, ["суцільна куля\n(задача 1.3)", "порожня куля\n(задача 1.4)", "велосипед\n(задача 1.5)"])
    ax.set_xlim(0, 1)
    ax.set_xlabel("частка повної кінетичної енергії")
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2, frameon=False)


def rolling_energy(speed=Q_(1, "m/s")) -> Figure:
    """Chapter 1's figure: the kinetic energy of the rolling bodies of tasks 1.3–1.5, translation against rotation."""
    fig = Figure(figsize=(6.4, 3.2))
    fig.subplots_adjust(left=0.24, right=0.97, bottom=0.17, top=0.85)
    draw_rolling_energy(fig.add_subplot(), rolling_energy_data(speed))
    return fig


# --- a task's figure from its data (Task.figure: Curves), for a new task without a drawing of its own ------------
_LINE_STYLES = ("-", "--", "-.", ":")
_MARKERS = ("o", "s", "^", "D", "v")


def draw_curves(ax, curves: Curves) -> None:
    """A task's figure from its data (:class:`~gyrolab.core.task.Curves`): each curve y(x), told apart by its line
    style and marker as well as its colour (legible in print), the variant's own point ringed, the axes labelled with
    the book's symbols and Ukrainian units.

    Examples
    --------
    >>> fig = Figure()
    >>> draw_curves(
    ...     fig.add_subplot(),
    ...     Curves("n", "rpm", (0.0, 1000.0), "T", "kJ", (("варіант 1", (0.0, 2.74)),), point=(1000.0, 2.74)),
    ... )
    >>> ax = fig.axes[0]; ax.get_xlabel(), ax.get_ylabel(), [t.get_text() for t in ax.get_legend().get_texts()]
    ('$n$, об/хв', '$T$, кДж', ['варіант 1', 'відповідь варіанта'])
    """
    for k, (label, values) in enumerate(curves.lines):
        ax.plot(
            curves.x_values,
            values,
            ls=_LINE_STYLES[k % len(_LINE_STYLES)],
            marker=_MARKERS[k % len(_MARKERS)],
            markevery=max(1, len(curves.x_values) // 8),
            color=f"C{k}",
            label=label,
        )
    if curves.point is not None:
        ax.scatter(
            [curves.point[0]],
            [curves.point[1]],
            s=120,
            facecolors="none",
            edgecolors="C3",
            lw=2,
            zorder=4,
            label="відповідь варіанта",
        )
    ax.set_xlabel(f"{math_symbol(curves.x)}, {unit_text(curves.x_unit)}")
    ax.set_ylabel(f"{math_symbol(curves.y)}, {unit_text(curves.y_unit)}")
    ax.legend()
    ax.grid(True, alpha=0.3)


def task_curves(task, solution) -> Figure:
    """A picker's figure of a task that computes its own (:attr:`~gyrolab.core.task.Task.figure`): the curves of the
    variant's solution, drawn by :func:`draw_curves`.

    Raises
    ------
    ValueError
        If the task has no figure.
    """
    if task.figure is None:
        raise ValueError(f"task {task.id} has no figure: give Task(figure=…) a function solution → Curves")
    fig = Figure(figsize=(6.4, 4.2))
    fig.subplots_adjust(left=0.13, right=0.97, bottom=0.13, top=0.97)
    draw_curves(fig.add_subplot(), task.figure(solution))
    return fig


# --- chapter 2 ---------------------------------------------------------------------------------------
#: Table 2.1: which axis of the initial frame is drawn vertical (variant 1: ξ, 2: η, 3: ζ).
_VERTICAL_AXIS_OPTIONS = {1: "ξ", 2: "η", 3: "ζ"}
#: The second intermediate frame K (dotted) and the rotations' angles (arcs): the orange 4,8:1 on white, and the purple
#: L* 22 from the body frame's red and 24 from the base's black (tests/test_contrast.py: apart in grayscale).
_FRAME_ORANGE, _ANGLE_PURPLE = "#c05000", "#4a1f86"


def _label(latex_name: str) -> str:
    r"""A symbol of the pictures (an axis, an angle), given in TeX, as mathtext: as the page's formulas set it.

    >>> _label(r"\xi_1"), _label("x_c")
    ('$\\xi_1$', '$x_c$')
    """
    return f"${latex_name}$"


def draw_rotation_frames(ax, frames, sequence, vertical: int, angles_deg, names=None) -> None:
    """The frames S (black), T (dashed), K (dotted), P (red) of a rotation sequence on 3D axes ``ax``, the axis
    ``vertical`` of S (Table 2.1: 1 ξ, 2 η, 3 ζ) up, each rotation's angle as an arc; ``frames`` from
    :func:`~gyrolab.course.figure_data.rotation_frames_data` for ``angles_deg``."""
    names = names or AXIS_NAMES
    if vertical not in _VERTICAL_AXIS_OPTIONS:
        raise ValueError(
            f"vertical axis option must be 1, 2 or 3 (the axis of the initial frame drawn up), got {vertical!r}"
        )
    # a cyclic permutation of (ξ, η, ζ) that puts the chosen axis up (keeps the picture right-handed)
    order = {3: (0, 1, 2), 2: (2, 0, 1), 1: (1, 2, 0)}[vertical]
    # S, T, K, P: the two intermediate frames differ by line style, not only by hue (grayscale, colour-blind readers);
    # every colour 3:1 on white at least, the axes' labels in it 4,5:1 (tests/test_contrast.py)
    styles = [("black", 2.0, "-"), ("#006BA4", 1.2, "--"), (_FRAME_ORANGE, 1.6, ":"), ("tab:red", 2.0, "-")]
    for k, (A, (color, width, ls)) in enumerate(zip(frames, styles)):
        for j in range(3):
            v = A[:, j][list(order)]
            ax.plot([0, v[0]], [0, v[1]], [0, v[2]], color=color, lw=width, ls=ls)
            ax.text(*(1.1 * v), _label(names[k][j]), color=color, fontsize=MIN_TEXT_PT, ha="center", va="center")
    # the angle of each rotation: an arc in its rotation plane from an old axis to its new position
    in_plane = {1: (1, 2), 2: (2, 0), 3: (0, 1)}  # (p, q) indices with (n, p, q) right-handed
    for k, (axis, angle) in enumerate(zip(sequence.axes, np.radians(angles_deg))):
        p_idx, q_idx = in_plane[axis]
        p, q = frames[k][:, p_idx], frames[k][:, q_idx]
        t = np.linspace(0, angle, 20)
        radius = 0.35 + 0.12 * k
        arc = radius * (np.outer(np.cos(t), p) + np.outer(np.sin(t), q))[:, list(order)]
        ax.plot(arc[:, 0], arc[:, 1], arc[:, 2], color=_ANGLE_PURPLE, lw=1.2)
        mid = arc[len(t) // 2] * 1.15
        ax.text(
            *mid,
            _label(symbol_latex(sequence.angles[k].name)),
            color=_ANGLE_PURPLE,
            fontsize=MIN_TEXT_PT,
            ha="center",
            va="center",
        )
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-1, 1)
    ax.set_box_aspect((1, 1, 1), zoom=1.45)  # the frames fill the panel: 3D axes leave a wide margin
    ax.set_axis_off()
    ax.view_init(elev=20, azim=30)
    ax.set_title(f"вертикаль — {_label(names[0][vertical - 1])}", pad=0)


def _rotation_figure(sequence, verticals=(1, 2, 3), angles_deg=(35.0, 25.0, 30.0), names=None) -> Figure:
    """The frames of a rotation sequence in 3D, one panel per vertical-axis option of Table 2.1 (ξ, η or ζ up); the
    angles of the picture ``angles_deg`` (the DCM itself is symbolic)."""
    # three panels fill the page's width (6,6 in, 594 px): nothing shrinks below the style's text sizes on a phone
    fig = Figure(figsize=(2.2 * len(verticals), 2.7) if len(verticals) > 1 else (3.4, 3.4))
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.84 if len(verticals) > 1 else 0.8, wspace=0.0)
    frames = rotation_frames_data(sequence, angles_deg)
    for n, vertical in enumerate(verticals, start=1):
        draw_rotation_frames(
            fig.add_subplot(1, len(verticals), n, projection="3d"), frames, sequence, vertical, angles_deg, names
        )
    angles = ", ".join(
        f"{_label(symbol_latex(a.name))} = {reader_text(d, '.0f')}°"
        for a, d in zip(sequence.angles, np.asarray(angles_deg))
    )
    fig.suptitle(f"послідовність {sequence.label};{' ' if len(verticals) > 1 else chr(10)}{angles}")
    return fig


def rotation_frames(task, solution) -> Figure:
    """The 2.1, 2.3 and 3.1 pickers' figure: the variant's sequence with each vertical-axis option of Table 2.1."""
    return _rotation_figure(solution.symbolic["sequence"])


def gimbal_frames(task, solution) -> Figure:
    """The 2.5 picker's figure: the gimbal chain with the base axis of the variant (Table 2.4) up."""
    return _rotation_figure(
        solution.symbolic["sequence"], verticals=(solution.symbolic["vertical"],), names=GIMBAL_AXIS_NAMES
    )


def gimbal_chain(task, solution) -> Figure:
    """Task 3.3's figure: the gimbal chain of task 2.5 on a fixed base, the base's axis Z up."""
    return _rotation_figure(solution.symbolic["sequence"], verticals=(3,), names=GIMBAL_AXIS_NAMES)


def draw_nutation_apex(ax, data) -> None:
    """The apex of the main axis by the approximate theory (2.18)–(2.21), its angles in arcseconds
    (:func:`~gyrolab.course.figure_data.nutation_apex_data`: a step moment's cycloid or an impulse's circle)."""
    alpha, beta = data
    ax.plot(alpha, beta, color="C0")
    ax.set_aspect("equal", adjustable="datalim")
    ax.locator_params(nbins=6)  # a tick in the standard form (2·10⁻⁴) is wide: fewer of them
    ax.set_xlabel(r"$\alpha$, ″")
    ax.set_ylabel(r"$\beta$, ″")
    ax.grid(alpha=0.3)


def _nutation_figure(data, title: str) -> Figure:
    fig = Figure(figsize=(6.4, 3.0))
    fig.subplots_adjust(left=0.17, right=0.97, bottom=0.18, top=0.9)
    ax = fig.add_subplot()
    draw_nutation_apex(ax, data)
    ax.set_title(title)
    return fig


def step_nutation(task, solution) -> Figure:
    """The 2.13 picker's figure: the apex under the variant's step moment, precession with nutation (a cycloid)."""
    r = solution.results
    data = nutation_apex_data(r["omega_pr"].to("rad/s").magnitude, r["lambda"].to("rad/s").magnitude)
    return _nutation_figure(data, f"задача 2.13, варіант {solution.variant}: прецесія з нутацією (циклоїда)")


def impulse_nutation(task, solution) -> Figure:
    """The 2.12 picker's figure: after the variant's impulse the apex circles the new angular momentum (2.18)–(2.19)."""
    r = solution.results
    data = nutation_apex_data(
        0.0, r["lambda"].to("rad/s").magnitude, theta_impulse=r["theta_m"].to("rad").magnitude, periods=1.0
    )
    return _nutation_figure(data, f"задача 2.12, варіант {solution.variant}: нутаційний конус після удару")
