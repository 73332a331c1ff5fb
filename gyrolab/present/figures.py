"""Figures as PNG images, drawn in one fixed style and in the reader's notation; the book's own figures kept on disk.

Every figure of the book is a matplotlib ``Figure`` drawn by a function of gyrolab (:mod:`.plots`,
:mod:`.sensing_plots`, :mod:`.simulation_plots`).  :func:`png` draws one and rasterises it under the book's figure
style (:func:`figure_style`: matplotlib's default style with the sizes of :data:`STYLE`) — never the reader's own
matplotlib settings — so the same call gives the same PNG on every machine: a figure is a pure function of its
arguments and of gyrolab's code.  :func:`image` therefore keeps it on disk like a derivation
(:mod:`gyrolab.core.cache`, the one cache of gyrolab) when the drawing function is gyrolab's own and its arguments
are simple values (str, int, float, bool, None, tuples of them); anything else is drawn every time.
:func:`gyrolab.present.rendering.view` does the same for a figure of one variant of one of the book's tasks (a task
registered at run time is drawn every time).  With ``GYROLAB_CACHE=off`` (the test suite) every figure is drawn.

**The reader's notation.**  :func:`png_of` gives every number axis of a figure the :class:`ReaderFormatter`, which
writes tick labels with the one number writer (:mod:`gyrolab.core.notation.numbers`): the decimal comma, the minus
sign U+2212, and one rule for powers of ten (:func:`tick_labels`) — the ticks of an axis share one form: plain where
the largest of them lies in ``PLAIN_RANGE`` (0,01 ≤ |x| < 10⁵), else every one as m·10ⁿ with the same n; on a
logarithmic axis of decades 1, 10, 10², 10⁻³.  No offset text, no «1e-4» in a corner.  Titles, labels and legends
write numbers with the same writer, and symbols as the book's TeX (:func:`math_symbol`, from
:mod:`gyrolab.core.notation.symbols`) in matplotlib's mathtext, ``$…$``.

**Sharp and legible.**  A PNG has :data:`DPI` pixels per inch, twice the :data:`DISPLAY_DPI` CSS pixels per inch at
which the page shows it (:func:`display_width`; :func:`image_of_png` gives an image that width): sharp on a
high-density screen and in print.  It is quantised to a palette of 256 colours (Pillow), which makes it smaller than
the full-colour PNG at half the resolution was.  The text sizes of :data:`STYLE` keep every text at least
:data:`MIN_TEXT_PT` points (``tests/test_figure_texts.py`` checks what that gives on a phone's and a laptop's
column).

Every PNG carries what a reader reads in it: the texts drawn in it (titles, axis labels, tick labels, legend
entries, annotations — :func:`figure_texts`) as a JSON list in an ``iTXt`` chunk named :data:`TEXTS_KEY`
(:func:`png_texts` reads it back), so that a test can read the words and numbers of every image of the built book,
all variants included, without drawing anything again.

The one thing the cache cannot see is a font installed after a figure was kept (matplotlib falls back to
DejaVu Sans, which it ships); ``python -m gyrolab cache --clear`` draws everything afresh.

Examples
--------
>>> from gyrolab.present import plots
>>> image(plots.rolling_energy).data[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
True
>>> tick_labels([0.0, 0.0002, 0.0004]), tick_labels([-0.5, 0.0, 0.5]), tick_labels([0.01, 1.0, 100.0], log=True)
(['0', '2·10⁻⁴', '4·10⁻⁴'], ['−0,5', '0,0', '0,5'], ['10⁻²', '1', '10²'])
"""

from __future__ import annotations

import base64
import importlib
import io
import json
import math
from types import MappingProxyType
from typing import Callable

import matplotlib.style
import numpy as np
from IPython.display import Image
from matplotlib import cycler
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
from matplotlib.text import Text
from matplotlib.ticker import Formatter, LogFormatter, ScalarFormatter
from PIL import Image as PillowImage
from PIL.PngImagePlugin import PngInfo

from gyrolab.core.cache import disk_cached, is_simple_key
from gyrolab.core.notation.numbers import PLAIN_RANGE, reader_number, significant
from gyrolab.core.notation.symbols import symbol
from gyrolab.core.notation.tex import superscript

__all__ = [
    "DPI",
    "MIN_TEXT_PT",
    "PALETTE",
    "figure_style",
    "math_symbol",
    "signed",
    "png",
    "png_of",
    "bundle_metadata",
    "image",
    "image_of_png",
    "name_of",
    "resolve",
]

#: CSS pixels per inch of a figure as the page shows it: a figure 6,4 in wide is 576 px wide on the page.
DISPLAY_DPI = 90
#: Pixels per inch of every figure's PNG (pickers, sliders and figures shown by a cell alike): twice
#: :data:`DISPLAY_DPI`, sharp on a high-density screen (and in print) at the same displayed size.
DPI = 2 * DISPLAY_DPI
#: The smallest text of a figure, in points: 12,5 CSS px on a laptop, about 7,8 px in a phone's 358-px column for
#: a figure 6,4 in wide (``tests/test_figure_texts.py`` measures every text of every figure).
MIN_TEXT_PT = 10.0
#: The colours C0…C9 of the book's figures: matplotlib's tab10 with the four too pale for WCAG 2.1's non-text contrast
#: (1.4.11: 3:1 on white) darkened in their own hue -- orange #ff7f0e (2,5:1), pink #e377c2 (2,7:1), olive #bcbd22
#: (2,0:1), cyan #17becf (2,3:1).  The orange is the animations' moment arrows' (tests/test_contrast.py).
PALETTE = (
    "#1f77b4",
    "#e66100",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#c2539f",
    "#7f7f7f",
    "#8f8f10",
    "#10899a",
)
#: The book's figure style on top of matplotlib's default one: text sizes legible at the page's width (nothing
#: below :data:`MIN_TEXT_PT`), and :data:`PALETTE`.  Read-only: a kept figure depends on it through gyrolab's code.
STYLE = MappingProxyType(
    {
        "font.size": 11.0,
        "axes.titlesize": 11.0,
        "axes.labelsize": 11.0,
        "figure.titlesize": 11.0,
        "xtick.labelsize": 10.5,
        "ytick.labelsize": 10.5,
        "legend.fontsize": MIN_TEXT_PT,
        "legend.title_fontsize": MIN_TEXT_PT,
        "axes.unicode_minus": True,
        "axes.prop_cycle": cycler(color=PALETTE),
    }
)
#: The keyword of the PNG chunk that holds a figure's texts.
TEXTS_KEY = "gyrolab-texts"
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
#: Colours of a figure's palette (a PNG of 8-bit indices: antialiased lines and text need no more).
_PALETTE_COLOURS = 256


def figure_style():
    """The context every figure of the book is drawn in: matplotlib's default style with :data:`STYLE`."""
    return matplotlib.style.context(["default", dict(STYLE)])


# --- numbers on the axes ------------------------------------------------------------------------------------------
def _decimals(values, tolerance: float) -> int:
    """The fewest decimals that write every value exactly (within ``tolerance``), at most 12."""
    return next((d for d in range(13) if all(abs(round(v, d) - v) <= tolerance for v in values)), 12)


def _decade(k: int) -> str:
    """The tick 10**k of a logarithmic axis: ``1``, ``10``, ``10³``, ``10⁻²``."""
    return {0: "1", 1: "10"}.get(k, "10" + superscript(k))


def tick_labels(values, *, log: bool = False, shown=None) -> list[str]:
    """The labels of one axis's ticks ``values``, written by the one number writer in one form for the axis.

    A linear axis: plain numbers with the decimals the ticks need when the largest |tick| (of those in ``shown``,
    the view's ``(low, high)``, if given) lies in ``PLAIN_RANGE`` (0,01 ≤ |x| < 10⁵); otherwise every nonzero tick
    as m·10ⁿ with the largest tick's n, zero as 0.  A logarithmic axis: decades as 1, 10, 10ⁿ; when its ticks are
    not all decades (1, 2, 5 × 10ⁿ), each as the book writes a number.

    >>> tick_labels([-0.0004, -0.0002, 0.0, 0.0002, 0.0004])
    ['−4·10⁻⁴', '−2·10⁻⁴', '0', '2·10⁻⁴', '4·10⁻⁴']
    >>> tick_labels([0.0, 0.005, 0.01, 0.015]), tick_labels([0, 20000, 40000]), tick_labels([2e5, 4e5])
    (['0,000', '0,005', '0,010', '0,015'], ['0', '20\\xa0000', '40\\xa0000'], ['2·10⁵', '4·10⁵'])
    >>> tick_labels([0.2, 0.5, 1.0, 2.0, 5.0], log=True), tick_labels([1e-3, 1.0, 10.0, 1e3], log=True)
    (['0,2', '0,5', '1', '2', '5'], ['10⁻³', '1', '10', '10³'])
    >>> tick_labels([-0.2, 0.0, 0.2, 1.2], shown=(-0.1, 0.3))  # the decimals of the ticks in view
    ['−0,2', '0,0', '0,2', '1,2']
    """
    values = [float(v) for v in values]
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return ["" for _ in values]
    if log:
        positive = [v for v in finite if v > 0]
        if all(abs(math.log10(v) - round(math.log10(v))) < 1e-9 for v in positive):
            return [_decade(round(math.log10(v))) if v > 0 else "" for v in values]
        return [reader_number(significant(v, 3, trim=True)) if v > 0 else "" for v in values]
    in_view = [v for v in finite if shown is None or min(shown) - 1e-12 <= v <= max(shown) + 1e-12] or finite
    scale = max(abs(v) for v in in_view)
    if scale == 0:
        return ["0" if math.isfinite(v) else "" for v in values]
    power = 0 if PLAIN_RANGE[0] <= scale < PLAIN_RANGE[1] else math.floor(math.log10(scale))
    mantissas = [v / 10.0**power for v in values]
    tolerance = 1e-9 * scale / 10.0**power
    decimals = _decimals([m for m in mantissas if math.isfinite(m)], tolerance)
    labels = []
    for m in mantissas:
        if not math.isfinite(m):
            labels.append("")
        elif abs(m) <= tolerance:
            labels.append(reader_number(f"{0.0:.{decimals}f}") if not power else "0")
        else:
            labels.append(reader_number(f"{m:.{decimals}f}" + (f"e{power}" if power else "")))
    return labels


class ReaderFormatter(Formatter):
    """matplotlib's tick formatter for a reader: :func:`tick_labels` for the ticks of its axis (linear or log).

    ``labelled_by``, a formatter the axis had, keeps its choice of which ticks carry a label (matplotlib's log
    formatter labels only some minor ticks, by how many decades are in view); the labels themselves are ours.

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); _ = ax.plot([0, 1], [0, 3e-4]); ax.yaxis.set_major_formatter(ReaderFormatter())
    >>> _ = fig.canvas.draw(); [t.get_text() for t in ax.get_yticklabels()][1:4]; plt.close(fig)
    ['0', '0,5·10⁻⁴', '1,0·10⁻⁴']
    """

    def __init__(self, labelled_by: Formatter | None = None):
        self.labelled_by = labelled_by

    def set_axis(self, axis):
        super().set_axis(axis)
        if self.labelled_by is not None:
            self.labelled_by.set_axis(axis)

    def format_ticks(self, values):
        axis = self.axis
        log = axis is not None and axis.get_scale() == "log"
        shown = tuple(axis.get_view_interval()) if axis is not None else None
        labels = tick_labels(values, log=log, shown=shown)
        if self.labelled_by is not None:
            labels = [ours if theirs else "" for ours, theirs in zip(labels, self.labelled_by.format_ticks(values))]
        return labels

    def __call__(self, x, pos=None):
        return self.format_ticks([x])[0]


def reader_ticks(fig) -> None:
    """Give every number axis of ``fig`` (x, y and a 3D plot's z, major and minor ticks) the :class:`ReaderFormatter`.

    An axis whose labels a figure function wrote itself (names of categories, a FixedFormatter) keeps them; only
    matplotlib's own number formatters (scalar, logarithmic) are replaced, and the minor ticks of a log axis keep
    matplotlib's choice of which of them are labelled.
    """
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis, getattr(ax, "zaxis", None)):
            if axis is None:
                continue
            if isinstance(axis.get_major_formatter(), (ScalarFormatter, LogFormatter)):
                axis.set_major_formatter(ReaderFormatter())
            minor = axis.get_minor_formatter()
            if isinstance(minor, (ScalarFormatter, LogFormatter)):
                axis.set_minor_formatter(
                    ReaderFormatter(labelled_by=minor if isinstance(minor, LogFormatter) else None)
                )


def math_symbol(name: str) -> str:
    r"""The book's symbol of the quantity named ``name`` in code, as mathtext: ``$\vartheta_{m}$``.

    >>> math_symbol("theta_m"), math_symbol("omega_1")
    ('$\\vartheta_{m}$', '$\\omega_{1}$')
    """
    return f"${symbol(name).latex}$"


def signed(text: str) -> str:
    """A number as the reader writes it (:func:`~gyrolab.core.notation.numbers.reader_number`'s result) with its sign
    shown when it is positive too — a relative difference: ``+2,0·10⁻³``, ``−1,3·10⁻³``.

    >>> signed("2,0·10⁻³"), signed("−1,3·10⁻³"), signed("0")
    ('+2,0·10⁻³', '−1,3·10⁻³', '0')
    """
    return text if text.startswith("−") or text.strip("0,") == "" else "+" + text


# --- drawing ------------------------------------------------------------------------------------------------------
class _RecordingRenderer(RendererAgg):
    """The Agg renderer, noting every text it draws (the Text artist, in drawing order)."""

    def __init__(self, width, height, dpi):
        super().__init__(width, height, dpi)
        self.texts: list = []

    def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
        self.texts.append(mtext if mtext is not None else s)
        return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)


class _RecordingCanvas(FigureCanvasAgg):
    """An Agg canvas whose renderer notes the texts it draws: what a reader sees, not every Text a figure holds
    (the ticks of an axis switched off, or outside the view, are not drawn)."""

    def get_renderer(self):
        w, h = self.get_width_height(physical=True)
        key = (w, h, self.figure.dpi)
        if getattr(self, "_recording_key", None) != key:
            self.renderer = _RecordingRenderer(w, h, self.figure.dpi)
            self._recording_key = key
        return self.renderer


def _drawn(fig, dpi: float) -> tuple[np.ndarray, list[str]]:
    """``fig`` drawn at ``dpi`` in the book's style, with the reader's ticks: its RGBA pixels and the texts drawn."""
    reader_ticks(fig)
    original_dpi, original_canvas = fig.dpi, fig.canvas
    with figure_style():
        fig.set_dpi(dpi)
        canvas = _RecordingCanvas(fig)
        try:
            canvas.draw()
            pixels = np.asarray(canvas.buffer_rgba()).copy()
            recorded = canvas.renderer.texts
        finally:
            fig.set_dpi(original_dpi)
            fig.set_canvas(original_canvas)
    texts, seen = [], set()
    for item in recorded:  # a text of several lines is drawn line by line: one entry
        if id(item) in seen:
            continue
        seen.add(id(item))
        text = item.get_text() if isinstance(item, Text) else str(item)
        if text.strip():
            texts.append(text)
    return pixels, texts


def figure_texts(fig) -> list[str]:
    """Every text drawn in a figure, in drawing order: titles, labels, ticks (as :func:`png_of` writes them), legends,
    annotations.

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); _ = ax.set_title("Рис."); _ = ax.plot([0, 1], label="крива"); _ = ax.legend()
    >>> texts = figure_texts(fig); plt.close(fig)
    >>> "Рис." in texts, "крива" in texts, "0,2" in texts, "0.2" in texts  # the reader's tick labels
    (True, True, True, False)
    """
    return _drawn(fig, fig.dpi)[1]


def png_of(fig) -> bytes:
    """The PNG of a matplotlib Figure at :data:`DPI` in a palette of 256 colours, its texts (:func:`figure_texts`) in a
    :data:`TEXTS_KEY` chunk."""
    pixels, texts = _drawn(fig, DPI)
    picture = PillowImage.fromarray(pixels, "RGBA").convert("RGB")
    picture = picture.quantize(
        colors=_PALETTE_COLOURS, method=PillowImage.Quantize.FASTOCTREE, dither=PillowImage.Dither.NONE
    )
    info = PngInfo()
    info.add_itxt(TEXTS_KEY, json.dumps(texts, ensure_ascii=False))
    buffer = io.BytesIO()
    picture.save(buffer, format="PNG", pnginfo=info, dpi=(DPI, DPI))
    return buffer.getvalue()


def _opened(data: bytes):
    if not isinstance(data, (bytes, bytearray)) or not bytes(data[:8]) == _PNG_SIGNATURE:
        raise ValueError(f"not a PNG: it starts with {bytes(data[:8])!r}")
    return PillowImage.open(io.BytesIO(data))


def png_texts(data: bytes) -> list[str] | None:
    """The texts :func:`png_of` wrote into a PNG, or None for a PNG without them.

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); _ = ax.set_xlabel("t, с")
    >>> "t, с" in png_texts(png_of(fig)); plt.close(fig)
    True
    """
    with _opened(data) as picture:
        text = picture.text.get(TEXTS_KEY)
    return None if text is None else json.loads(text)


def display_width(data: bytes) -> int:
    """The width in CSS pixels at which the page shows a PNG of :func:`png_of`: its pixels at :data:`DISPLAY_DPI`.

    >>> from gyrolab.present import plots
    >>> display_width(png(plots.rolling_energy))  # 6,4 in: 1152 pixels, shown 576 px wide
    576
    """
    with _opened(data) as picture:
        return round(picture.size[0] * DISPLAY_DPI / DPI)


def png(draw: Callable, *args, **kwargs) -> bytes:
    """``draw(*args, **kwargs)`` drawn and rasterised in the book's style (:func:`figure_style`), as PNG bytes."""
    with figure_style():
        return png_of(draw(*args, **kwargs))


def bundle_metadata(bundle: dict) -> dict:
    """The display metadata of a MIME bundle as IPython gives it: a PNG's :func:`display_width`, else nothing.

    A bundle keeps the PNG base64-encoded, as IPython does; Jupyter and the book show the PNG at that width.

    >>> import base64
    >>> from gyrolab.present import plots
    >>> (
    ...     bundle_metadata({"image/png": base64.b64encode(png(plots.rolling_energy)).decode()}),
    ...     bundle_metadata({"text/plain": "x"}),
    ... )
    ({'image/png': {'width': 576}}, {})
    """
    data = bundle.get("image/png")
    if data is None:
        return {}
    return {"image/png": {"width": display_width(data if isinstance(data, bytes) else base64.b64decode(data))}}


def image_of_png(data: bytes) -> Image:
    """PNG bytes as an IPython image (what a picker, a slider or a cell shows), :func:`display_width` wide."""
    return Image(data=data, format="png", width=display_width(data))


def name_of(func) -> str | None:
    """``"module:qualname"`` of a function or class defined in gyrolab (whose code the cache's key covers), else None.

    >>> from gyrolab.present import plots
    >>> name_of(plots.rotation_frames), name_of(print)
    ('gyrolab.present.plots:rotation_frames', None)
    """
    module, qualname = getattr(func, "__module__", None), getattr(func, "__qualname__", None)
    if (
        not (isinstance(module, str) and isinstance(qualname, str))
        or not module.startswith("gyrolab.")
        or "<" in qualname
    ):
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


@disk_cached
def _kept_png(name: str, args: tuple, kwargs: tuple) -> bytes:
    """The figure of the gyrolab function ``name`` for ``args`` and ``kwargs``, as PNG bytes."""
    return png(resolve(name), *args, **dict(kwargs))
