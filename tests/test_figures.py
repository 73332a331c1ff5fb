"""The book's figures as PNGs: drawn in one fixed style, so what the cache gives back is what drawing gives —
and only what its key can name is kept."""

import base64
import dataclasses
import functools

import matplotlib
import pytest

from gyrolab import get_task
from gyrolab.core.units import Q_
from gyrolab.present import figures, plots, sensing_plots, simulation_plots
from gyrolab.present.rendering import view
from gyrolab.present.widgets import SliderFigure, picker


def _entries(root):
    """The kept figures and views (not the derivations and simulations they are drawn from)."""
    return sorted(
        p
        for p in root.rglob("*.pickle")
        if p.parent.name in ("gyrolab.present.figures._kept_png", "gyrolab.present.rendering._kept_bundle")
    )


def _png(bundle) -> bytes:
    return base64.b64decode(bundle["image/png"])


def test_a_kept_figure_is_the_figure_drawn_afresh(cache_on):
    fresh = figures.png(simulation_plots.formula_error, "step")
    stored = figures.image(simulation_plots.formula_error, "step").data
    assert len(_entries(cache_on)) == 1
    again = figures.image(simulation_plots.formula_error, "step").data
    assert fresh == stored == again and len(_entries(cache_on)) == 1


def test_the_readers_matplotlib_settings_do_not_change_a_figure(cache_on):
    """Figures are drawn under matplotlib's default style: a changed rc gives the same PNG, so one entry serves both."""
    plain = figures.png(plots.rolling_energy)
    with matplotlib.rc_context({"axes.facecolor": "#e0e0e0", "font.size": 20}):
        assert figures.png(plots.rolling_energy) == plain
        assert figures.image(plots.rolling_energy).data == plain
    assert figures.image(plots.rolling_energy).data == plain and len(_entries(cache_on)) == 1


def test_a_task_figure_is_kept_per_variant_and_equals_the_drawing(cache_on):
    task = get_task("2.5")
    for variant in task.variants:
        fresh = figures.png(plots.gimbal_frames, task, task.solve(variant))
        assert _png(view(plots.gimbal_frames, "2.5", variant).bundle) == fresh
    assert len(_entries(cache_on)) == len(task.variants)
    images = {view(plots.gimbal_frames, "2.5", v).bundle["image/png"] for v in task.variants}
    assert len(images) == len(task.variants)  # the vertical axis differs: no variant is shown another's picture


def test_a_book_task_is_kept_whether_named_by_its_number_or_given_as_the_object(cache_on):
    """One path: whether a view is kept depends on the task, not on the type of the argument that names it."""
    by_object = view(plots.gimbal_frames, get_task("2.5"), "3").bundle
    assert len(_entries(cache_on)) == 1
    assert view(plots.gimbal_frames, "2.5", "3").bundle == by_object and len(_entries(cache_on)) == 1
    view(plots.gimbal_frames, dataclasses.replace(get_task("2.5"), title_uk="моя копія"), "3")  # a copy: drawn
    assert len(_entries(cache_on)) == 1


def test_what_the_key_cannot_name_is_drawn_every_time(cache_on):
    calls = []

    def local_figure(a):
        calls.append(a)
        return plots.rolling_energy(Q_(a, "m/s"))

    figures.image(local_figure, 2.0), figures.image(local_figure, 2.0)  # not gyrolab's: its code is not in the key
    assert calls == [2.0, 2.0]
    task = get_task("2.5")
    figures.image(plots.rolling_energy, Q_(2.0, "m/s"))  # an object argument
    figures.image(functools.partial(plots.rolling_energy), Q_(2.0, "m/s"))  # not a function with a name
    copy = dataclasses.replace(task, title_uk="моя копія")  # a task object, not the book's task by its number
    view(plots.gimbal_frames, copy, "3")
    assert _entries(cache_on) == []


def test_a_function_that_only_claims_a_gyrolab_module_is_not_named():
    def draw():
        return plots.rolling_energy()

    draw.__module__ = "gyrolab.present.plots"  # as a doctest's function would: not reachable by that name
    assert figures.name_of(draw) is None
    assert figures.name_of(plots.rolling_energy) == "gyrolab.present.plots:rolling_energy"


def test_with_the_cache_off_nothing_is_kept(tmp_path, monkeypatch):
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(tmp_path))
    assert figures.image(plots.rolling_energy).data.startswith(b"\x89PNG") and not list(tmp_path.rglob("*.pickle"))


def test_pickers_show_kept_figures_whether_given_a_number_or_the_task(cache_on):
    first = picker("2.12", render=plots.impulse_nutation).output.outputs[0]["data"]["image/png"]
    again = picker("2.12", render=plots.impulse_nutation).output.outputs[0]["data"]["image/png"]
    assert first == again and len(_entries(cache_on)) == 1
    drawn = picker(get_task("2.12"), render=plots.impulse_nutation).output.outputs[0]["data"]["image/png"]
    assert drawn == first and len(_entries(cache_on)) == 1
    sliders = {
        "spin_rpm": ("n", 200, 30000, 100, 3000),
        "impulse": ("S", 0.001, 0.1, 0.001, 0.01),
        "moment": ("M", 0.05, 5.0, 0.05, 0.5),
    }
    s = SliderFigure(simulation_plots.apex_traces, sliders)
    s.sliders["spin_rpm"].value = 12000  # drawn, not kept: a slider has endless positions
    s.sliders["spin_rpm"].value = 3000  # back where the book shows it: read
    assert s.error is None and len(_entries(cache_on)) == 2


def test_a_failing_figure_is_not_kept(cache_on):
    with pytest.raises(ValueError, match="unknown"):
        figures.image(simulation_plots.formula_error, "no such family")
    assert _entries(cache_on) == []


@pytest.mark.parametrize(
    "show",
    [
        lambda: figures.image(plots.rolling_energy),
        lambda: view(plots.gimbal_chain, "3.3", "1"),
        lambda: figures.image(sensing_plots.compass_velocity_error),
        lambda: figures.image(sensing_plots.schuler_periods),
        lambda: figures.image(sensing_plots.gimbal_impact, A=3.0, J3=1.0),
    ],
)
def test_every_figure_a_chapter_shows_is_a_png(show):
    shown = show()
    data = shown.data if hasattr(shown, "data") else _png(shown.bundle)
    assert data.startswith(b"\x89PNG\r\n\x1a\n")


def test_a_renderer_given_another_task_says_which_it_draws():
    task = get_task("2.8")
    with pytest.raises(ValueError, match="draws tasks 2.12 and 2.13, got '2.8'"):
        simulation_plots.nutation_comparison(task, task.solve("1"))


def test_the_tables_a_kept_figure_reads_cannot_be_changed():
    with pytest.raises(TypeError):
        simulation_plots.SWEEPS["mine"] = simulation_plots.SWEEPS["step"]
    with pytest.raises(TypeError):
        simulation_plots.SWEEP_RTOL["step"] = 1e-3
