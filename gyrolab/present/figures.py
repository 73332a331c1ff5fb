"""Figures as PNG images, and the book's own figures kept on disk as PNGs.

Drawing one of the book's figures and rasterising it takes 0.1–0.5 s (a three-panel 3D picture of rotations
the most); a chapter shows a dozen.  A gyrolab function that draws a figure from nothing but its arguments
(and gyrolab's own code and data) is marked with :func:`figure_function`.  Drawn through :func:`figure_image`
with simple arguments, or through :func:`task_figure_image` for a registered task's own solution, its PNG is
kept by :mod:`gyrolab.core.cache`: keyed by the function, its arguments and the matplotlib rc settings that shape
a PNG (:func:`style_digest`; another style draws afresh), under the cache's namespace (gyrolab's files, the
versions of matplotlib, Pillow and the rest).  Anything else — a function defined elsewhere, an argument
that is an object, a modified copy of a task — is drawn every time.  With ``GYROLAB_CACHE=off`` (the test
suite) every figure is drawn.

What the key does not see: fonts installed or registered after a figure was kept (matplotlib falls back to
DejaVu Sans, which it ships), and a TeX installation for ``text.usetex`` (the book's figures use neither).
``python -m gyrolab cache --clear`` draws everything afresh.

Examples
--------
>>> from gyrolab import get_task
>>> from gyrolab.present import plots
>>> task = get_task("2.5")
>>> image = task_figure_image(plots.gimbal_picture, task, task.solve("3"))
>>> image.data[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
True
>>> figure_image(plots.rolling_energy_split).format
'png'
"""
from __future__ import annotations

import hashlib
import io
from typing import Callable

from IPython.display import Image

from gyrolab.core.cache import disk_cached, dotted_name, is_gyrolab_code, is_simple_key
from gyrolab.course.registry import get_task, is_registered_solution

__all__ = ["DPI", "figure_function", "is_figure_function", "figure_image", "task_figure_image", "image_of", "png_of",
           "style_digest", "FIGURE_FUNCTIONS"]

#: Resolution of every figure's PNG (pickers, sliders and figures shown by a cell alike).
DPI = 90
#: The functions marked with :func:`figure_function`, by dotted name.
FIGURE_FUNCTIONS: dict = {}
#: rc settings that do not change a PNG drawn by ``Figure.savefig``: the backend and interactive behaviour,
#: key bindings, other output formats.  Left out of :func:`style_digest` (before a backend is chosen,
#: ``backend`` holds a sentinel object whose repr changes with every process).
_NOT_SHAPING_A_PNG = ("backend", "interactive", "keymap.", "toolbar", "webagg.", "tk.", "macosx.", "figure.raise_window",
                      "savefig.directory", "savefig.format", "pdf.", "ps.", "svg.", "pgf.", "animation.")


def figure_function(func: Callable) -> Callable:
    """Decorator: ``func`` returns a matplotlib Figure drawn from its arguments alone, so its PNG may be kept.

    The function itself is returned unchanged: tests and callers still get the Figure.
    """
    FIGURE_FUNCTIONS[dotted_name(func)] = func
    return func


def is_figure_function(func) -> bool:
    """Whether ``func`` is a gyrolab function marked with :func:`figure_function`."""
    return FIGURE_FUNCTIONS.get(dotted_name(func)) is func and is_gyrolab_code(func)


def png_of(fig) -> bytes:
    """The PNG of a matplotlib Figure at :data:`DPI`."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI)
    return buffer.getvalue()


def image_of(fig) -> Image:
    """A matplotlib Figure as an IPython PNG image (what a picker, a slider or a cell shows)."""
    return _image(png_of(fig))


def figure_image(draw: Callable, *args, **kwargs) -> Image:
    """A figure drawn by ``draw(*args, **kwargs)``, as a PNG image.

    Parameters
    ----------
    draw : callable
        Returns a matplotlib Figure.
    *args, **kwargs
        Its arguments.

    Returns
    -------
    IPython.display.Image
        Read from the cache when ``draw`` is a figure function, the arguments are simple values (str, int,
        float, bool, None, tuples of them) and it was drawn before in this style; drawn otherwise.
    """
    if is_figure_function(draw) and all(is_simple_key(v) for v in (*args, *kwargs.values())):
        return _image(_figure_png(dotted_name(draw), args, tuple(sorted(kwargs.items())), style_digest()))
    return image_of(draw(*args, **kwargs))


def task_figure_image(render: Callable, task, solution) -> Image:
    """A figure of a task's solution drawn by ``render(task, solution)``, as a PNG image.

    Parameters
    ----------
    render : callable
        ``render(task, solution) -> Figure``, e.g. a picker's renderer.
    task : Task
    solution : Solution

    Returns
    -------
    IPython.display.Image
        Read from the cache when ``render`` is a figure function and ``solution`` is the registered task's
        own (:func:`gyrolab.course.registry.is_registered_solution`); drawn otherwise.
    """
    if is_figure_function(render) and is_registered_solution(task, solution):
        return _image(_task_figure_png(dotted_name(render), task.id, solution.variant, style_digest()))
    return image_of(render(task, solution))


def style_digest() -> str:
    """A digest of the matplotlib rc settings that shape a PNG: the same figure looks different in another
    style, so it is kept apart.  Stable across processes; settings such as the backend are left out."""
    import matplotlib  # deferred: a picker of worked solutions alone draws nothing

    shaping = sorted((k, v) for k, v in dict.items(matplotlib.rcParams) if not k.startswith(_NOT_SHAPING_A_PNG))
    return hashlib.sha256(repr(shaping).encode()).hexdigest()[:16]


def _image(png: bytes) -> Image:
    return Image(data=png, format="png")


@disk_cached
def _figure_png(name: str, args: tuple, kwargs: tuple, style: str) -> bytes:
    """The figure function ``name`` drawn with ``args`` and ``kwargs``; ``style`` (:func:`style_digest`) is
    only a part of the key."""
    return png_of(FIGURE_FUNCTIONS[name](*args, **dict(kwargs)))


@disk_cached
def _task_figure_png(name: str, task_id: str, variant: str, style: str) -> bytes:
    """The figure function ``name`` drawn for the registered task's variant; ``style`` is only a part of the key."""
    task = get_task(task_id)
    return png_of(FIGURE_FUNCTIONS[name](task, task.solve(variant)))
