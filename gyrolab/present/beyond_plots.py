"""Figures and animations of «Поза практикумом»: the settling compass, the manoeuvre, the rate-integrating gyro.

As in :mod:`.plots`, ``draw_<what>(ax, data)`` draws on the axes it is given and ``<what>()`` is the book's figure;
the data come from the course (:mod:`gyrolab.course.confirmations.beyond`'s ``<what>_data``), the nonlinear runs:

* :func:`draw_settling_spiral`, :func:`settling_spiral` — the axis's azimuth and tilt: the damped compass's converging
  spiral beside the undamped compass's ellipse;
* :func:`draw_manoeuvre`, :func:`manoeuvre` — the azimuth through a manoeuvre: the reference instrument, the Schuler
  compass without and with the damper;
* :func:`draw_integrating_gyro`, :func:`integrating_gyro` — the floated gyro's output after a step and a ramp of the
  input rate, the simulated motion beside the formulas, and the rate gyro for contrast;
* :func:`settling_animation`, :func:`manoeuvre_animation` — the players (:func:`gyrolab.present.animation.animate`).

Examples
--------
>>> fig = settling_spiral()
>>> [len(ax.lines) for ax in fig.axes]
[2]
"""

from __future__ import annotations

import math

from matplotlib.figure import Figure

from gyrolab.core.notation.numbers import reader_number, reader_text, significant
from gyrolab.core.notation.symbols import symbol
from gyrolab.course.confirmations import beyond as B
from gyrolab.present.animation import MotionAnimation, Scene, animate
from gyrolab.present.base import MarkdownView, markdown_table, text_table
from gyrolab.present.figures import math_symbol

__all__ = [
    "draw_settling_spiral",
    "settling_spiral",
    "draw_manoeuvre",
    "manoeuvre",
    "draw_integrating_gyro",
    "integrating_gyro",
    "settling_animation",
    "manoeuvre_animation",
    "BeyondComparison",
]

ARCMIN = 180 / math.pi * 60
#: Radians per second in degrees per hour.
DEG_PER_HOUR = 180 / math.pi * 3600


def _figure(height: float = 3.8, right: float = 0.97, panels: int = 1) -> tuple[Figure, list]:
    fig = Figure(figsize=(6.4, height))
    fig.subplots_adjust(left=0.13, right=right, bottom=0.15, top=0.88, wspace=0.35)
    return fig, [fig.add_subplot(1, panels, k + 1) for k in range(panels)]


def draw_settling_spiral(ax, data) -> None:
    """The main axis's tilt β against its azimuth α (arcminutes): the damped and the undamped compass."""
    for k, (label, alpha, beta) in enumerate(data["curves"]):
        ax.plot(alpha, beta, color=f"C{k}", ls=("-", "--")[k], lw=(1.6, 1.0)[k], label=label)
    x, y = data["equilibrium"]
    ax.scatter([x], [y], color="k", marker="x", s=30, zorder=3, label="рівновага з демпфером")
    ax.set_xlabel(f"азимут {math_symbol('alpha')}, кутові хвилини (на схід)")
    ax.set_ylabel(f"нахил {math_symbol('beta')}, кутові хвилини")
    ax.legend(loc="upper left", fontsize=10)
    ax.grid(alpha=0.3)


def settling_spiral() -> Figure:
    """The page's figure: the Schuler compass started 2° east of its equilibrium, with and without the damper."""
    fig, (ax,) = _figure(4.2)
    draw_settling_spiral(ax, B.settling_spiral_data())
    return fig


def draw_manoeuvre(ax, data) -> None:
    """The azimuth's change through a manoeuvre (arcminutes against minutes), each compass's new equilibrium a thin
    line in its curve's colour and dash (apart from the other compasses' in grayscale too)."""
    styles = ("-", "--", "-.")
    for k, (label, t, alpha, new) in enumerate(data["curves"]):
        ax.plot(t, alpha, color=f"C{k}", ls=styles[k], label=label)
        ax.axhline(new, color=f"C{k}", ls=styles[k], lw=0.8)
    ax.set_xlabel("час, хв")
    ax.set_ylabel(f"зміна азимута {math_symbol('alpha')}, кутові хвилини")
    # the legend above the axes, in two columns: in three it was wider than the axes, past the figure's left edge and
    # over the y axis's labels (tests/test_figure_texts.py, layout_problems)
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), fontsize=10, ncols=2, frameon=False)
    ax.grid(alpha=0.3)


def manoeuvre() -> Figure:
    """The page's figure: the north velocity rises by ΔV in a minute; three compasses."""
    fig, (ax,) = _figure(4.4)
    fig.subplots_adjust(top=0.83)  # the legend's two rows above the axes
    draw_manoeuvre(ax, B.manoeuvre_data())
    return fig


def draw_integrating_gyro(ax, data) -> None:
    """One panel: the output angle (degrees) against time (in time constants), simulated and by the formula."""
    ax.plot(data["t"], data["theta"], color="C0", label="рівняння руху")
    ax.plot(data["t"][::20], data["formula"][::20], color="C1", ls="none", marker="o", ms=4, label="формула")
    if data.get("rate_gyro") is not None:
        ax.plot(data["t"], data["rate_gyro"], color="C2", ls="--", label="гіротахометр")
    ax.set_xlabel(f"час, {math_symbol('tau')}")
    ax.set_ylabel(f"кут виходу {math_symbol('theta')}, градуси")
    ax.set_title(data["title"], loc="left")
    ax.legend(loc="upper left", fontsize=10)
    ax.grid(alpha=0.3)


def integrating_gyro() -> Figure:
    """The page's figure: a step and a ramp of the input rate, two panels."""
    fig, axes = _figure(3.8, panels=2)
    for ax, data in zip(axes, B.integrating_gyro_data()):
        draw_integrating_gyro(ax, data)
    return fig


def _compass_scene(title: str, subtitle: str, marker) -> Scene:
    return Scene(
        "compass",
        title,
        "азимут α (на схід)",
        "нахил β (північ угору)",
        subtitle=subtitle,
        marker=marker,
        marker_label="рівновага",
        equal_aspect=False,
    )


def _number(x: float) -> str:
    return reader_text(x, ".3g")


def settling_animation(*, frames: int = 481, playback_s: float = 20.0, autoplay: bool = True) -> MotionAnimation:
    """The Schuler compass with the damper, started 2° east of its equilibrium: the spiral into the equilibrium."""
    c = B.compass()
    run = B.settling_run(c["H_Sh"], B.EPSILON, math.radians(2.0), 3.0, frames)
    eq = B.equilibrium(B.compass_model(c["H_Sh"], B.EPSILON))
    scene = _compass_scene(
        "Гірокомпас з демпфером: головна вісь сходиться до рівноваги",
        f"H = {_number(c['H_Sh'])} Н·м·с (період Шулера), {symbol('epsilon_d').text} = {_number(B.EPSILON)}, "
        f"широта {_number(math.degrees(c['varphi']))}°; старт за 2° на схід від рівноваги",
        (float(eq[0]), float(eq[1])),
    )
    return animate(run, scene, run["alpha"], run["beta"], playback_s=playback_s, autoplay=autoplay)


def manoeuvre_animation(*, playback_s: float = 20.0, autoplay: bool = True) -> MotionAnimation:
    """The reference instrument through the manoeuvre: its axis overshoots the new equilibrium and swings."""
    c = B.compass()
    run = B.manoeuvre_run(c["H"], 0.0, step=30.0)
    new = B.equilibrium(B.compass_model(c["H"], 0.0), B.MANOEUVRE["Delta_V"])
    scene = _compass_scene(
        "Маневр: вісь еталонного приладу проскакує нову рівновагу",
        f"H = {_number(c['H'])} Н·м·с, широта {_number(math.degrees(c['varphi']))}°; "
        f"{symbol('V_N').text} зростає на {_number(B.MANOEUVRE['Delta_V'])}\u00a0м/с за "
        f"{_number(B.MANOEUVRE['t_a'])}\u00a0с; без загасання",
        (float(new[0]), float(new[1])),
    )
    return animate(run, scene, run["alpha"], run["beta"], playback_s=playback_s, autoplay=autoplay)


def _cell(x: float) -> str:
    """A value of the table to four digits; a formula's zero computed as a difference of rounded numbers is 0."""
    return reader_number(significant(x, 4)) if abs(x) > 1e-9 else "0"


class BeyondComparison(MarkdownView):
    """The page's table: what the nonlinear model measures beside what the formula gives.

    ``kind``: ``"settling"`` (the reference instrument and the Schuler compass, both with the damper), ``"manoeuvre"``
    (the three compasses of :func:`manoeuvre`), ``"integrating"`` (the floated gyro at 10 τ), ``"coning"`` (the
    strapdown algorithms on :data:`~gyrolab.course.confirmations.beyond.CONING`; the model is the exact attitude).

    >>> print(BeyondComparison("integrating").title())
    Інтегрувальний гіроскоп: рівняння руху і формули
    """

    TITLES = {
        "settling": "Гірокомпас з демпфером: моделювання і формули",
        "manoeuvre": "Маневр: моделювання і формули",
        "integrating": "Інтегрувальний гіроскоп: рівняння руху і формули",
        "coning": "Конічний рух: алгоритм орієнтації і формули",
    }

    def __init__(self, kind: str):
        if kind not in self.TITLES:
            raise ValueError(f"kind = {kind!r}: expected one of {', '.join(self.TITLES)}")
        self.kind = kind

    def title(self) -> str:
        return self.TITLES[self.kind]

    def rows(self) -> list:
        """(what, the model's value, the formula's value) as the reader reads them."""
        c = B.compass()
        if self.kind == "settling":
            out = []
            for name, H in (("еталонний прилад", c["H"]), ("період Шулера", c["H_Sh"])):
                r = B.settling(H)
                f = r["formulas"]
                out += [
                    (f"{name}: фактор загасання", _cell(r["factor"]), _cell(f["factor"])),
                    (f"{name}: період коливань, хв", _cell(r["period"] / 60), _cell(2 * math.pi / f["omega_d"] / 60)),
                    (f"{name}: час заспокоєння, год", _cell(r["settling"] / 3600), _cell(f["settling"] / 3600)),
                    (
                        f"{name}: похибка від загасання, кут. хв",
                        _cell(r["alpha_eq"] * ARCMIN),
                        _cell(f["damping_error"] * ARCMIN),
                    ),
                ]
            return out
        if self.kind == "manoeuvre":
            out = []
            for name, H, eps, key in (
                ("еталонний прилад", c["H"], 0.0, "first_kind"),
                ("період Шулера", c["H_Sh"], 0.0, "first_kind"),
                ("період Шулера, демпфер", c["H_Sh"], B.EPSILON, "second_kind"),
            ):
                r = B.manoeuvre(H, eps)
                out.append(
                    (
                        f"{name}: найбільше відхилення від нової рівноваги, кут. хв",
                        _cell(abs(r["largest"]) * ARCMIN),
                        _cell(abs(r["formulas"][key]) * ARCMIN),
                    )
                )
            r = B.manoeuvre(c["H"], 0.0)
            out.append(
                (
                    "нова рівновага відносно старої, кут. хв",
                    _cell((r["alpha_new"] - r["alpha_start"]) * ARCMIN),
                    _cell(-B.MANOEUVRE["Delta_V"] / (c["R"] * c["omega"] * math.cos(c["varphi"])) * ARCMIN),
                )
            )
            return out
        if self.kind == "coning":
            r = B.coning(**B.CONING)
            f = r["formulas"]
            return [
                (f"{name}, °/год", _cell(r[key] * DEG_PER_HOUR), _cell(f[key] * DEG_PER_HOUR))
                for name, key in (
                    ("стала швидкість, яку показує гіроскоп осі конуса", "reading"),
                    ("дрейф, один приріст на крок", "drift_one"),
                    ("дрейф, два прирости на крок", "drift_two"),
                )
            ]
        out = []
        for kind, rate, name in (("step", 0.01, "стрибок"), ("ramp", 1.0, "лінійне зростання")):
            r = B.integrating_response(kind, rate)
            out.append(
                (
                    f"{name}: кут виходу через 10τ, градуси",
                    _cell(math.degrees(r["theta"][-1])),
                    _cell(math.degrees(r["formula"][-1])),
                )
            )
        return out

    def _markdown(self) -> str:
        return self.heading() + "\n\n" + markdown_table(["величина", "модель", "формула"], self.rows())

    def _text(self) -> str:
        return self.title() + "\n" + text_table([["величина", "модель", "формула"], *self.rows()])
