"""How a notebook shows a view or a figure of a task's variant: its MIME bundle, kept on disk for the book's tasks.

Examples
--------
>>> from gyrolab.present.views import SolutionView
>>> print(repr(view(SolutionView, "1.3", "solid_ball")).splitlines()[0])
Задача 1.3 — суцільна куля
"""

from __future__ import annotations

from IPython.core.formatters import format_display_data
from matplotlib.figure import Figure

from gyrolab.core.cache import disk_cached, is_simple_key
from gyrolab.core.task import Task
from gyrolab.course.registry import get_task, is_book_task
from gyrolab.present.base import View
from gyrolab.present.figures import bundle_metadata, figure_style, image_of_png, name_of, png_of, resolve

__all__ = ["Rendering", "view"]


class Rendering(View):
    """What one view shows, as IPython shows it: its MIME bundle (Markdown and plain text, HTML, or a PNG)."""

    def __init__(self, bundle: dict):
        self.bundle = dict(bundle)

    def _repr_mimebundle_(self, include=None, exclude=None):
        metadata = bundle_metadata(self.bundle)  # a figure's PNG is shown at its displayed width, not its pixels'
        return (dict(self.bundle), metadata) if metadata else dict(self.bundle)

    def _text(self) -> str:
        return self.bundle.get("text/plain", "")


def bundle_of(shown) -> dict:
    """The MIME bundle IPython would show for ``shown``; a matplotlib Figure becomes a PNG image."""
    return format_display_data(image_of_png(png_of(shown)) if isinstance(shown, Figure) else shown)[0]


def view(render, task: str | Task, variant=None, **options) -> Rendering:
    """What ``render(task, solution, **options)`` shows for one variant of a task — ``render(task, **options)``
    with ``variant`` None, a view of the whole task.

    ``render`` is a view class (:class:`~gyrolab.present.views.SolutionView`,
    :class:`~gyrolab.present.kinematics_views.DcmView` …) or a figure function (:mod:`gyrolab.present.plots` …);
    ``task``, a task's number or a task object, is looked up once.
    A view of one of the book's own tasks (by its number or as the registered object: the same task either way) by
    a gyrolab renderer and simple options is kept on disk like a derivation: it depends on nothing but gyrolab's code
    and data (:mod:`gyrolab.core.cache`).  Any other task — a modified copy, a task of your own — is rendered every
    time.

    >>> from gyrolab.present.views import ComparisonTable, SolutionView
    >>> print(repr(view(SolutionView, "1.3", "solid_ball")).splitlines()[0])
    Задача 1.3 — суцільна куля
    >>> sorted(view(ComparisonTable, get_task("1.3")).bundle)
    ['text/html', 'text/plain']
    """
    task = task if isinstance(task, Task) else get_task(task)
    name = name_of(render)
    if _is_book_task(task) and name is not None and all(is_simple_key(v) for v in options.values()):
        key = None if variant is None else task.check_variant(variant)
        return Rendering(_kept_bundle(name, task.id, key, tuple(sorted(options.items()))))
    return Rendering(_bundle(render, task, variant, options))


def _is_book_task(task: Task) -> bool:
    """Whether ``task`` is one of the book's own tasks as registered (not a copy, not a task of the reader's)."""
    return is_book_task(task.id) and get_task(task.id) is task


def _bundle(render, task: Task, variant, options: dict) -> dict:
    with figure_style():  # a figure looks the same whatever the reader's matplotlib settings
        shown = render(task, **options) if variant is None else render(task, task.solve(variant), **options)
        return bundle_of(shown)


@disk_cached
def _kept_bundle(render: str, task_id: str, variant: str | None, options: tuple) -> dict:
    """The bundle of the gyrolab renderer named ``render`` for the book's task's variant (None: the whole task)."""
    return _bundle(resolve(render), get_task(task_id), variant, dict(options))
