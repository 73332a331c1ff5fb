"""The book's figures as PNGs: what the cache gives back is what drawing gives, and only what is safe is kept."""
import dataclasses
import functools
import inspect

import matplotlib
import pytest
from matplotlib.figure import Figure

from gyrolab import get_task
from gyrolab.present import figures, plots, sensing_plots, simulation_plots
from gyrolab.present.widgets import SliderFigure, picker


def _entries(root):
    return sorted(p for p in root.rglob("*.pickle") if "gyrolab.present.figures." in str(p))


@pytest.mark.parametrize("module", [plots, simulation_plots, sensing_plots])
def test_every_public_figure_function_is_marked(module):
    """A figure function added without the mark would be drawn every time: not wrong, but the notebooks slow."""
    for name in module.__all__:
        func = getattr(module, name)
        if inspect.isfunction(func) and inspect.signature(func).return_annotation in (Figure, "Figure"):
            assert figures.is_figure_function(func), f"{module.__name__}.{name} returns a Figure but is not marked"


def test_a_kept_figure_is_the_figure_drawn_afresh(cache_on):
    fresh = figures.png_of(simulation_plots.formula_error_plot("step"))
    stored = figures.figure_image(simulation_plots.formula_error_plot, "step").data
    assert len(_entries(cache_on)) == 1
    again = figures.figure_image(simulation_plots.formula_error_plot, "step").data
    assert fresh == stored == again and len(_entries(cache_on)) == 1


def test_a_task_figure_is_kept_per_variant_and_equals_the_drawing(cache_on):
    task = get_task("2.5")
    for variant in task.variants:
        fresh = figures.png_of(plots.gimbal_picture(task, task.solve(variant)))
        assert figures.task_figure_image(plots.gimbal_picture, task, task.solve(variant)).data == fresh
    assert len(_entries(cache_on)) == len(task.variants)
    images = {figures.task_figure_image(plots.gimbal_picture, task, task.solve(v)).data for v in task.variants}
    assert len(images) == len(task.variants)  # the vertical axis differs: no variant is shown another's picture


def test_another_style_is_drawn_afresh(cache_on):
    plain = figures.figure_image(plots.rolling_energy_split).data
    with matplotlib.rc_context({"axes.facecolor": "#e0e0e0"}):
        grey = figures.figure_image(plots.rolling_energy_split).data
    assert plain != grey and len(_entries(cache_on)) == 2
    assert figures.figure_image(plots.rolling_energy_split).data == plain


def test_what_the_key_cannot_name_is_drawn_every_time(cache_on):
    calls = []

    def local_figure(a):
        calls.append(a)
        return plots.nutation_trace(0.0, a)

    figures.figure_function(local_figure)  # marked, but not gyrolab's: its code is not in the cache's key
    figures.figure_image(local_figure, 2.0), figures.figure_image(local_figure, 2.0)
    assert calls == [2.0, 2.0]
    task = get_task("2.5")
    sequence = task.solve("3").symbolic["sequence"]
    figures.figure_image(plots.rotation_picture, sequence)  # an object argument
    figures.figure_image(functools.partial(plots.nutation_trace, 0.0), 2.0)  # not a function with a name
    copy = dataclasses.replace(task)  # equal data, but not the registered task
    figures.task_figure_image(plots.gimbal_picture, copy, copy.solve("3"))
    assert _entries(cache_on) == []


def test_with_the_cache_off_nothing_is_kept(tmp_path, monkeypatch):
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(tmp_path))
    image = figures.figure_image(plots.rolling_energy_split)
    assert image.data.startswith(b"\x89PNG") and not list(tmp_path.rglob("*.pickle"))


def test_pickers_and_sliders_show_kept_figures(cache_on):
    first = picker("2.12", render=plots.impulse_nutation_plot).output.outputs[0]["data"]["image/png"]
    again = picker("2.12", render=plots.impulse_nutation_plot).output.outputs[0]["data"]["image/png"]
    assert first == again and len(_entries(cache_on)) == 1
    sliders = {"spin_rpm": ("n", 200, 30000, 100, 3000), "impulse": ("S", 0.001, 0.1, 0.001, 0.01),
               "moment": ("M", 0.05, 5.0, 0.05, 0.5)}
    s = SliderFigure(simulation_plots.apex_trace_figure, sliders)
    s.sliders["spin_rpm"].value = 12000  # drawn, not kept: a slider has endless positions
    s.sliders["spin_rpm"].value = 3000  # back where the book shows it: read
    assert s.error is None and len(_entries(cache_on)) == 2


def test_a_failing_figure_is_not_kept(cache_on):
    with pytest.raises(ValueError, match="unknown"):
        figures.figure_image(simulation_plots.formula_error_plot, "no such family")
    assert _entries(cache_on) == []


def test_the_style_digest_is_the_same_in_every_process_whatever_the_backend():
    """Before a backend is chosen, rcParams['backend'] is a sentinel whose repr differs per process."""
    import os
    import subprocess
    import sys

    code = "from gyrolab.present.figures import style_digest; print(style_digest())"
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    unset = {subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout for _ in range(2)}
    agg = subprocess.run([sys.executable, "-c", code], env={**env, "MPLBACKEND": "agg"}, capture_output=True, text=True, check=True).stdout
    assert len(unset) == 1 and unset == {agg} and len(agg.strip()) == 16


def test_a_renderer_given_another_task_says_which_it_draws():
    task = get_task("2.8")
    with pytest.raises(ValueError, match="draws tasks 2.12 and 2.13, got '2.8'"):
        simulation_plots.nutation_comparison_plot(task, task.solve("1"))


def test_the_tables_a_kept_figure_reads_cannot_be_changed():
    with pytest.raises(TypeError):
        simulation_plots.ERROR_PLOTS["mine"] = simulation_plots.ERROR_PLOTS["step"]
    with pytest.raises(TypeError):
        simulation_plots.SWEEP_RTOL["step"] = 1e-3
    with pytest.raises(TypeError):
        plots.PLANET_LABEL_OFFSETS["earth"] = (0, 0)
