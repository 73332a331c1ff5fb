"""Figures as PNG images, drawn in one fixed style; the book's own figures kept on disk.

Every figure of the book is a matplotlib ``Figure`` drawn by a function of gyrolab (:mod:`.plots`,
:mod:`.sensing_plots`, :mod:`.simulation_plots`).  :func:`png` draws one and rasterises it under matplotlib's
default style — never the reader's own matplotlib settings — so the same call gives the same PNG on every
machine: a figure is a pure function of its arguments and of gyrolab's code.  :func:`image` therefore keeps it
on disk like a derivation (:mod:`gyrolab.core.cache`, the one cache of gyrolab) when the drawing function is
gyrolab's own and its arguments are simple values (str, int, float, bool, None, tuples of them); anything
else is drawn every time.  :func:`task_image` does the same for a figure of one variant of one of the book's
tasks, named by its number (a task registered at run time is drawn every time).  With ``GYROLAB_CACHE=off``
(the test suite) every figure is drawn.

Every PNG carries what a reader reads in it: the figure's visible texts (titles, axis labels, tick labels, legend
entries, annotations) as a JSON list in an ``iTXt`` chunk named :data:`TEXTS_KEY` (:func:`png_texts` reads it back),
so that a test can read the words and numbers of every image of the built book, all variants included, without
drawing anything again.

The one thing the cache cannot see is a font installed after a figure was kept (matplotlib falls back to
DejaVu Sans, which it ships); ``python -m gyrolab cache --clear`` draws everything afresh.

Examples
--------
>>> from gyrolab.present import plots
>>> image(plots.rolling_energy_split).data[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
True
>>> task_image(plots.gimbal_picture, "2.5", "3").format
'png'
"""
from __future__ import annotations

import importlib
import io
import json
import struct
import zlib
from typing import Callable

import matplotlib.style
from matplotlib.text import Text
from IPython.display import Image

from gyrolab.core.cache import disk_cached, is_simple_key
from gyrolab.course.registry import get_task, is_book_task

__all__ = ["DPI", "TEXTS_KEY", "png", "png_of", "png_texts", "figure_texts", "image", "task_image", "image_of_png", "name_of",
           "resolve"]

#: Resolution of every figure's PNG (pickers, sliders and figures shown by a cell alike).
DPI = 90


#: The keyword of the PNG chunk that holds a figure's texts.
TEXTS_KEY = "gyrolab-texts"
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def figure_texts(fig) -> list[str]:
    """Every visible, non-empty text of a drawn figure, in drawing order: titles, labels, ticks, legends, annotations.

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); _ = ax.set_title("Рис."); _ = ax.plot([0, 1], label="крива"); _ = ax.legend()
    >>> _ = fig.canvas.draw(); texts = figure_texts(fig); plt.close(fig)
    >>> "Рис." in texts, "крива" in texts, "−0.2" in texts  # matplotlib's own tick labels (a point, U+2212)
    (True, True, True)
    """
    return [t.get_text() for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]


def png_of(fig) -> bytes:
    """The PNG of a matplotlib Figure at :data:`DPI`, its texts (:func:`figure_texts`) in a :data:`TEXTS_KEY` chunk."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI)  # draws the figure: the tick labels exist from here on
    data = buffer.getvalue()
    payload = TEXTS_KEY.encode("latin-1") + b"\0\0\0\0\0" + json.dumps(figure_texts(fig), ensure_ascii=False).encode("utf-8")
    chunk = struct.pack(">I", len(payload)) + b"iTXt" + payload + struct.pack(">I", zlib.crc32(b"iTXt" + payload))
    end = data.rindex(b"IEND") - 4  # the IEND chunk's length field
    return data[:end] + chunk + data[end:]


def png_texts(data: bytes) -> list[str] | None:
    """The texts :func:`png_of` wrote into a PNG, or None for a PNG without them.

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); _ = ax.set_xlabel("t, с")
    >>> "t, с" in png_texts(png_of(fig)); plt.close(fig)
    True
    """
    if not data.startswith(_PNG_SIGNATURE):
        raise ValueError(f"not a PNG: it starts with {data[:8]!r}")
    pos = len(_PNG_SIGNATURE)
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"iTXt" and body.startswith(TEXTS_KEY.encode("latin-1") + b"\0"):
            keyword_end = body.index(b"\0")
            rest = body[keyword_end + 3:]  # compression flag and method
            rest = rest[rest.index(b"\0") + 1:]  # language tag
            rest = rest[rest.index(b"\0") + 1:]  # translated keyword
            return json.loads(rest.decode("utf-8"))
        pos += 12 + length
    return None


def png(draw: Callable, *args, **kwargs) -> bytes:
    """``draw(*args, **kwargs)`` drawn and rasterised under matplotlib's default style, as PNG bytes."""
    with matplotlib.style.context("default"):
        return png_of(draw(*args, **kwargs))


def image_of_png(data: bytes) -> Image:
    """PNG bytes as an IPython image (what a picker, a slider or a cell shows)."""
    return Image(data=data, format="png")


def name_of(func) -> str | None:
    """``"module:qualname"`` of a function or class defined in gyrolab (whose code the cache's key covers), else None.

    >>> from gyrolab.present import plots
    >>> name_of(plots.rotation_picture), name_of(print)
    ('gyrolab.present.plots:rotation_picture', None)
    """
    module, qualname = getattr(func, "__module__", None), getattr(func, "__qualname__", None)
    if not (isinstance(module, str) and isinstance(qualname, str)) or not module.startswith("gyrolab.") or "<" in qualname:
        return None
    name = f"{module}:{qualname}"
    try:  # a function made elsewhere under a gyrolab module's name (a doctest's) is not reachable by it
        return name if resolve(name) is func else None
    except (ImportError, AttributeError):
        return None


def resolve(name: str):
    """The gyrolab function or class that :func:`name_of` named."""
    module, _, qualname = name.partition(":")
    obj = importlib.import_module(module)
    for part in qualname.split("."):
        obj = getattr(obj, part)
    return obj


def image(draw: Callable, *args, **kwargs) -> Image:
    """The figure ``draw(*args, **kwargs)`` as a PNG image: kept on disk when ``draw`` is gyrolab's and the arguments
    are simple values, drawn every time otherwise.

    Raises whatever ``draw`` raises for bad arguments (the cache keeps only results).
    """
    name = name_of(draw)
    if name is not None and all(is_simple_key(v) for v in (*args, *kwargs.values())):
        return image_of_png(_kept_png(name, args, tuple(sorted(kwargs.items()))))
    return image_of_png(png(draw, *args, **kwargs))


def task_image(render: Callable, task_id: str, variant: str) -> Image:
    """The figure ``render(task, solution)`` of one variant of the task numbered ``task_id``, as a PNG image.

    Kept on disk for the book's own tasks and a gyrolab renderer; drawn every time for a task registered at run
    time (its code is not gyrolab's, so the cache could not tell two of them apart).
    """
    task = get_task(task_id)
    variant = task.check_variant(variant)
    if is_book_task(task.id) and name_of(render) is not None:
        return image(_task_figure, name_of(render), task.id, variant)
    return image_of_png(png(render, task, task.solve(variant)))


def _task_figure(render: str, task_id: str, variant: str):
    """The renderer named ``render`` drawn for the variant of the task (a figure function of simple arguments)."""
    task = get_task(task_id)
    return resolve(render)(task, task.solve(variant))


@disk_cached
def _kept_png(name: str, args: tuple, kwargs: tuple) -> bytes:
    """The figure of the gyrolab function ``name`` for ``args`` and ``kwargs``, as PNG bytes."""
    return png(resolve(name), *args, **dict(kwargs))
