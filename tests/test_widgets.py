import pytest

from gyrolab import get_task
from gyrolab.present.plots import low_orbit_periods
from gyrolab.present.widgets import VariantPicker, picker


def _data(picker):
    return picker.output.outputs[0]["data"]


def test_switching_variant_rerenders():
    p = picker("1.1")
    assert p.variant == "mercury" and "Меркурій" in _data(p)["text/plain"]
    p.dropdown.value = "neptune"
    assert "Нептун" in _data(p)["text/plain"] and "Меркурій" not in _data(p)["text/plain"]
    assert "text/markdown" in _data(p)
    assert p.error is None and p.last_latency is not None


def test_options_are_every_variant_with_ukrainian_labels():
    p = picker(get_task("1.2"))
    assert [v for _, v in p.dropdown.options] == list(get_task("1.2").variants)
    assert ("Місяць", "moon") in p.dropdown.options


def test_exception_in_callback_surfaces_and_is_shown():
    def broken(task, solution):
        if solution.variant == "mars":
            raise RuntimeError("renderer broke on mars")
        return "ok"

    p = VariantPicker(get_task("1.1"), render=broken)
    with pytest.raises(RuntimeError, match="renderer broke on mars"):
        p.dropdown.value = "mars"
    assert isinstance(p.error, RuntimeError)
    assert "renderer broke on mars" in _data(p)["text/html"]
    p.dropdown.value = "earth"  # recovers
    assert p.error is None and _data(p)["text/plain"] == "'ok'"


def test_bad_initial_variant():
    with pytest.raises(ValueError, match="task 1.1 has no variant 'ceres'"):
        picker("1.1", initial="ceres")


def test_plot_picker_redraws_an_image():
    p = picker("1.1", render=low_orbit_periods, initial="earth")
    first = _data(p)["image/png"]
    p.dropdown.value = "saturn"
    assert _data(p)["image/png"] != first


def test_mimebundle_has_the_live_widget_and_a_static_rendering():
    p = picker("1.1", initial="moon")
    bundle = p._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert "Місяць" in bundle["text/markdown"] and "$$" in bundle["text/markdown"]
    p.dropdown.value = "mars"
    assert "Марс" in p._repr_mimebundle_()["text/markdown"]
    plot = picker("1.1", render=low_orbit_periods)
    shown, metadata = plot._repr_mimebundle_()  # a figure: shown at its displayed width, half its pixels
    assert "image/png" in shown and metadata == {"image/png": {"width": 576}}


RENDERERS = {
    "2.1": ["DcmView", "rotation_frames"],
    "2.2": ["AngularVelocityView"],
    "2.3": ["DcmView", "rotation_frames"],
    "2.4": ["AngularVelocityView"],
    "2.5": ["DcmView", "gimbal_frames"],
    "2.6": ["GimbalRatesView"],
    "2.7": ["PointKinematicsView"],
    "2.12": ["impulse_nutation", "nutation_comparison", "SimulationComparisonView"],
    "2.13": ["step_nutation", "nutation_comparison", "SimulationComparisonView"],
    "3.1": ["BodyQuantitiesView", "rotation_frames"],
    "3.2": ["BodyQuantitiesView"],
    "4.1": ["SolutionView", "gyropendulum_frequencies", "SimulationComparisonView"],
    "4.2": ["SolutionView"],
    "4.9": ["SolutionView"],
}


@pytest.mark.parametrize("task_id, renderer", [(t, r) for t, rs in RENDERERS.items() for r in rs])
def test_every_option_of_every_notebook_picker_executes(task_id, renderer):
    """Each picker of the chapter notebooks, switched through all its variants, renders without error."""
    from gyrolab.present import (
        equations_views,
        kinematics_views,
        plots,
        sensing_plots,
        simulation_plots,
        simulation_views,
        views,
    )

    modules = (kinematics_views, equations_views, plots, sensing_plots, simulation_plots, simulation_views, views)
    render = next(getattr(m, renderer) for m in modules if hasattr(m, renderer))
    p = picker(task_id, render=render)
    for v in p.task.variants:
        p.dropdown.value = v
        assert p.error is None
        data = _data(p)
        assert "image/png" in data or "text/markdown" in data


def test_slider_figure_redraws_and_surfaces_errors():
    from gyrolab.present import simulation_plots
    from gyrolab.present.widgets import SliderFigure

    s = SliderFigure(
        simulation_plots.apex_traces,
        {
            "spin_rpm": ("n", 200, 30000, 100, 3000),
            "impulse": ("S", 0.001, 0.1, 0.001, 0.01),
            "moment": ("M", 0.05, 5.0, 0.05, 0.5),
        },
    )
    first = s.output.outputs[0]["data"]["image/png"]
    s.sliders["spin_rpm"].value = 12000
    assert s.error is None and s.output.outputs[0]["data"]["image/png"] != first
    shown, metadata = s._repr_mimebundle_()
    assert "image/png" in shown and metadata["image/png"]["width"] == 594  # 6,6 in at 90 CSS px per inch

    def broken(a):
        raise ValueError(f"bad a={a}")

    with pytest.raises(ValueError, match="bad a=1"):
        SliderFigure(broken, {"a": ("a", 0.0, 2.0, 0.5, 1.0)})
    with pytest.raises(ValueError, match="outside"):
        SliderFigure(broken, {"a": ("a", 0.0, 2.0, 0.5, 3.0)})


def _apex_slider(**kwargs):
    from gyrolab.present import simulation_plots
    from gyrolab.present.widgets import SliderFigure

    return SliderFigure(
        simulation_plots.apex_traces,
        {
            "spin_rpm": ("n, об/хв", 200, 30000, 100, 3000),
            "impulse": ("імпульс S, Н·м·с", 0.001, 0.1, 0.001, 0.01),
            "moment": ("момент M, Н·м", 0.05, 5.0, 0.05, 0.5),
        },
        **kwargs,
    )


def test_in_the_book_build_a_slider_figure_is_a_switch_over_its_positions(monkeypatch):
    """No kernel in the built book: the figure is pre-drawn for a few positions, one select chooses among them, the
    values named in the reader's notation; the live sliders stay for JupyterLab (the widget view)."""
    import base64
    import re

    from gyrolab.present.switch import STATIC_VARIANTS_ENV

    monkeypatch.setenv(STATIC_VARIANTS_ENV, "all")
    s = _apex_slider(positions=[{"spin_rpm": 600}, {"spin_rpm": 600, "moment": 2.0}])
    bundle = s._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle and "image/png" not in bundle
    markdown = bundle["text/markdown"]
    assert markdown.count("{container} gl-variant") == 3 and markdown.count("gl-variant-shown") == 1
    images = re.findall(r"data:image/png;base64,([A-Za-z0-9+/=]+)\n", markdown)
    assert len(set(images)) == 3 and all(base64.b64decode(i).startswith(b"\x89PNG") for i in images)
    options = [o.replace("\N{NO-BREAK SPACE}", " ") for o in re.findall(r"<option[^>]*>([^<]*)</option>", markdown)]
    assert options == [
        "n = 3000 об/хв; імпульс S = 0,01 Н·м·с; момент M = 0,5 Н·м",
        "n = 600 об/хв; імпульс S = 0,01 Н·м·с; момент M = 0,5 Н·м",
        "n = 600 об/хв; імпульс S = 0,01 Н·м·с; момент M = 2 Н·м",
    ]
    assert "Значення: <select" in markdown and 'aria-label="Значення параметрів рисунка"' in markdown
    assert 'data-task="figure:apex_traces"' in markdown

    monkeypatch.delenv(STATIC_VARIANTS_ENV)
    alone, metadata = s._repr_mimebundle_()  # a PNG comes with its displayed width (figures.DISPLAY_DPI)
    assert "image/png" in alone and "text/markdown" not in alone and metadata["image/png"]["width"] > 0


def test_slider_positions_are_checked_and_default_to_the_ends():
    from gyrolab.present.widgets import SliderFigure

    def draw(a, b):
        from matplotlib.figure import Figure

        fig = Figure()
        fig.add_subplot().plot([0, 1], [a, b])
        return fig

    sliders = {"a": ("a", 0.0, 2.0, 0.5, 1.0), "b": ("b", 0.0, 1.0, 0.5, 0.0)}
    assert SliderFigure(draw, sliders).positions == [
        {"a": 1.0, "b": 0.0},
        {"a": 0.0, "b": 0.0},
        {"a": 2.0, "b": 0.0},
        {"a": 1.0, "b": 1.0},
    ]
    with pytest.raises(ValueError, match="no slider 'c'"):
        SliderFigure(draw, sliders, positions=[{"c": 1.0}])
    with pytest.raises(ValueError, match=r"a = 3.0 is outside \[0.0, 2.0\]"):
        SliderFigure(draw, sliders, positions=[{"a": 3.0}])
    with pytest.raises(ValueError, match="a = True"):
        SliderFigure(draw, sliders, positions=[{"a": True}])
    with pytest.raises(TypeError, match="non-empty dict"):
        SliderFigure(draw, sliders, positions=[{}])
