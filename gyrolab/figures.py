"""Figures as PNG images, and the book's own figures kept on disk as PNGs.

Drawing one of the book's figures and rasterising it takes 0.1–0.5 s (a three-panel 3D picture of rotations
the most); a chapter shows a dozen.  A gyrolab function that draws a figure from nothing but its arguments is
marked with :func:`figure_function`.  When such a function is drawn through :func:`figure_image` with simple
arguments, or through :func:`task_figure_image` for a registered task's own solution, its PNG is kept by
:mod:`gyrolab.cache` — keyed by the function, its arguments and matplotlib's current rc settings (a style
change draws afresh), under the namespace of gyrolab's code and of matplotlib's version.  Anything else (a
function defined elsewhere, an argument that is an object, a modified copy of a task) is drawn every time.
With ``GYROLAB_CACHE=off`` — the test suite — every figure is drawn.

Examples
--------
>>> from gyrolab import get_task, plots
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

from .cache import disk_cached, is_simple_key

__all__ = ["DPI", "figure_function", "is_figure_function", "figure_image", "task_figure_image", "png_of", "FIGURE_FUNCTIONS"]

#: Resolution of every figure's PNG (pickers, sliders and figures shown by a cell alike).
DPI = 90
#: The functions marked with :func:`figure_function`, by dotted name.
FIGURE_FUNCTIONS: dict = {}


def figure_function(func: Callable) -> Callable:
    """Decorator: ``func`` returns a matplotlib Figure drawn from its arguments alone, so its PNG may be kept.

    The function itself is returned unchanged (tests and callers still get the Figure).
    """
    FIGURE_FUNCTIONS[_name(func)] = func
    return func


def is_figure_function(func) -> bool:
    """Whether ``func`` is a gyrolab function marked with :func:`figure_function`."""
    return FIGURE_FUNCTIONS.get(_name(func)) is func and func.__module__.startswith("gyrolab.")


def png_of(fig) -> bytes:
    """The PNG of a matplotlib Figure at :data:`DPI`."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI)
    return buffer.getvalue()


def figure_image(draw: Callable, *args, **kwargs) -> Image:
    """``draw(*args, **kwargs)`` as a PNG image; kept on disk if ``draw`` is a figure function and the
    arguments are simple values (str, int, float, bool, None, tuples of them)."""
    if is_figure_function(draw) and all(is_simple_key(v) for v in (*args, *kwargs.values())):
        return _image(_figure_png(_name(draw), args, tuple(sorted(kwargs.items())), _style()))
    return _image(png_of(draw(*args, **kwargs)))


def task_figure_image(render: Callable, task, solution) -> Image:
    """``render(task, solution)`` as a PNG image; kept on disk if ``render`` is a figure function and the
    solution is the registered task's own (see :func:`gyrolab.tasks.is_registered_solution`)."""
    from .tasks import is_registered_solution

    if is_figure_function(render) and is_registered_solution(task, solution):
        return _image(_task_figure_png(_name(render), task.id, solution.variant, _style()))
    return _image(png_of(render(task, solution)))


def _name(func) -> str:
    return f"{func.__module__}.{func.__qualname__}"


def _style() -> str:
    """A digest of matplotlib's rc settings: the same function and arguments look different in another style."""
    import matplotlib

    return hashlib.sha256(repr(sorted(dict.items(matplotlib.rcParams))).encode()).hexdigest()[:16]


def _image(png: bytes) -> Image:
    return Image(data=png, format="png")


@disk_cached
def _figure_png(name: str, args: tuple, kwargs: tuple, style: str) -> bytes:
    return png_of(FIGURE_FUNCTIONS[name](*args, **dict(kwargs)))


@disk_cached
def _task_figure_png(name: str, task_id: str, variant: str, style: str) -> bytes:
    from .tasks import get_task

    task = get_task(task_id)
    return png_of(FIGURE_FUNCTIONS[name](task, task.solve(variant)))
