"""Every figure the book shows, all variants, read as a reader reads it (issue 23, item 5): the texts drawn in it —
titles, axis labels, tick labels, legends, annotations — are in the reader's notation, and every text is legible at
the page's width.

The figures are found from the book: every code cell of a chapter whose stored output is a PNG is run as the book
build runs it (``GYROLAB_STATIC_VARIANTS=all``: a picker renders every variant), after the notebook's first cell
(its imports).  Every PNG those cells show is made by :func:`gyrolab.present.figures.png_of`; a spy on it keeps the
figure objects, and the PNGs the cells show are checked to be exactly the ones the spy saw, with the texts it read —
so no figure is left out.  A cell that calls a figure function but stores no image would be missed: that is a
failure too.
"""

from __future__ import annotations

import ast
import base64
import functools
import pathlib
import re

import nbformat
import pytest
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.text import Text

from gyrolab import get_task
from gyrolab.course.confirmations import beyond as B
from gyrolab.present import figures, plots, rendering, sensing_plots, simulation_plots
from gyrolab.present.switch import STATIC_VARIANTS_ENV

BOOK = pathlib.Path(__file__).resolve().parent.parent / "book"
CHAPTERS = sorted(BOOK.glob("chapter*.ipynb"))
#: The modules whose functions draw the book's figures.
FIGURE_MODULES = {"plots": plots, "sensing_plots": sensing_plots, "simulation_plots": simulation_plots}
DATA_URI = re.compile(r"data:image/png;base64,([A-Za-z0-9+/=]+)")

# --- what a figure's text must not hold --------------------------------------------------------------------------
#: TeX inside matplotlib's mathtext, ``$…$``: symbols and formulas are written so (figures.math_symbol).
MATH = re.compile(r"\$[^$]*\$")
#: References that take a point between numbers: an equation «(2.18)», a task «задача 1.3», a figure, a table.
REFERENCE = re.compile(r"\(\d+\.\d+\*?\)|(?:задач[аіиуею]|рис\.|табл\.|таблиц[яіює])\s*\d+\.\d+", re.IGNORECASE)
CHECKS = {
    "decimal point": lambda text, prose: re.search(r"\d\.\d", REFERENCE.sub(" ", text)),
    "e-notation": lambda text, prose: re.search(r"\d[eE][-+]?\d|\\times\s*10\^|\\mathdefault", text),
    "hyphen-minus before a number": lambda text, prose: re.search(r"(?:^|[\s(=\[{;:,/])-\s?\d", prose),
    "underscore outside $…$": lambda text, prose: re.search(r"_", prose),
    "raw TeX outside $…$": lambda text, prose: re.search(r"\\[A-Za-z]+|[{}^]|\$", prose),
    "internal id": lambda text, prose: re.search(r"\b[A-Z]-\d+(?:\.\d+)?\b|\b[A-Z]-[a-z]|gyrolab|\.py\b", text),
    "percent without a space": lambda text, prose: re.search(r"\d%", text),
}


def text_problems(text: str) -> list[str]:
    """The kinds of :data:`CHECKS` that ``text`` (one text of a figure) fails, each with the text."""
    if text.count("$") % 2:
        return [f"raw TeX outside $…$ (an unpaired $): {text!r}"]
    prose = MATH.sub(" ", text)
    return [f"{kind}: {text!r}" for kind, found in CHECKS.items() if found(text, prose)]


# --- legible at the page's width ---------------------------------------------------------------------------------
#: The width of the book's column in CSS px on a phone and on a laptop (shared/reviews/reader-2026-12.md).
PHONE_COLUMN, LAPTOP_COLUMN = 358, 720
#: The smallest text, in CSS px, a figure may show in each column (a figure wider than the column is scaled down).
PHONE_MIN_PX, LAPTOP_MIN_PX = 7.5, 12.0


def shown_px(points: float, width_in: float, column: int) -> float:
    """A text of ``points`` in a figure ``width_in`` inches wide, in CSS px, as a column of ``column`` px shows it."""
    natural = width_in * figures.DISPLAY_DPI
    return points / 72 * figures.DISPLAY_DPI * min(1.0, column / natural)


def legibility_problems(fig) -> list[str]:
    """Texts of ``fig`` smaller than :data:`PHONE_MIN_PX` on a phone or :data:`LAPTOP_MIN_PX` on a laptop."""
    width = fig.get_size_inches()[0]
    found = []
    for t in fig.findobj(Text):
        if not (t.get_visible() and t.get_text().strip()):
            continue
        size = t.get_fontsize()
        phone, laptop = shown_px(size, width, PHONE_COLUMN), shown_px(size, width, LAPTOP_COLUMN)
        if phone < PHONE_MIN_PX or laptop < LAPTOP_MIN_PX:
            found.append(
                f"{t.get_text()!r}: {size:g} pt in a {width:g}-in figure is {phone:.1f} px on a phone, "
                f"{laptop:.1f} px on a laptop"
            )
    return found


# --- nothing cut off or covered ----------------------------------------------------------------------------------
def _in_3d(t) -> bool:
    return t.axes is not None and getattr(t.axes, "name", "") == "3d"


def layout_problems(fig) -> list[str]:
    """Texts of ``fig`` cut by its edge, and a legend over an axis label or a tick label: drawn in the book's style
    (as :func:`gyrolab.present.figures.png_of` draws it)."""
    original = fig.canvas
    with figures.figure_style():
        canvas = figures._RecordingCanvas(fig)  # notes each text it draws (not a tick outside the view)
        try:
            canvas.draw()
            renderer = canvas.renderer
            drawn = [t for t in renderer.texts if isinstance(t, Text)]
            # (mplot3d places its texts in 3D: their 2D boxes are not where they are drawn)
            texts = [t for t in dict.fromkeys(drawn) if t.get_text().strip() and not _in_3d(t)]
            boxes = {t: t.get_window_extent(renderer) for t in texts}
            legends = [a for a in fig.findobj(Legend) if a.get_visible()]
            legend_boxes = [(lg, lg.get_window_extent(renderer)) for lg in legends]
        finally:
            fig.set_canvas(original)
    edge, found = fig.bbox, []
    for t, box in [*boxes.items(), *legend_boxes]:
        if box.x0 < edge.x0 - 1 or box.y0 < edge.y0 - 1 or box.x1 > edge.x1 + 1 or box.y1 > edge.y1 + 1:
            found.append(f"{'the legend' if isinstance(t, Legend) else repr(t.get_text())} is cut by the figure's edge")
    axis_texts = {
        t for ax in fig.axes for t in (ax.xaxis.label, ax.yaxis.label, *ax.get_xticklabels(), *ax.get_yticklabels())
    }
    for legend, box in legend_boxes:
        for t, text_box in boxes.items():
            if t in axis_texts and box.overlaps(text_box):
                found.append(f"the legend covers {t.get_text()!r}")
    return found


# --- the book's figures -------------------------------------------------------------------------------------------
def _figure_cells(path: pathlib.Path):
    nb = nbformat.read(path, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    shown = [c for c in code if any("image/png" in o.get("data", {}) for o in c.get("outputs", []))]
    return code[0].source, code, shown


def _calls_a_figure_function(source: str) -> bool:
    """Whether a cell names a function of the figure modules (``plots.rolling_energy``, ``render=plots.…``)."""
    return any(
        isinstance(node, ast.Attribute)
        and isinstance(node.value, ast.Name)
        and node.value.id in FIGURE_MODULES
        and callable(getattr(FIGURE_MODULES[node.value.id], node.attr, None))
        for node in ast.walk(ast.parse(source))
    )


def _shown_pngs(result) -> list[bytes]:
    """The PNGs a cell's result shows: an image, or a switch's images (data URIs in its Markdown)."""
    if hasattr(result, "data") and isinstance(result.data, bytes):
        return [result.data]
    bundle = result._repr_mimebundle_()
    bundle = bundle[0] if isinstance(bundle, tuple) else bundle
    if "text/markdown" in bundle and DATA_URI.search(bundle["text/markdown"]):
        return [base64.b64decode(d) for d in DATA_URI.findall(bundle["text/markdown"])]
    return [base64.b64decode(bundle["image/png"])]


@functools.cache
def book_figures() -> tuple:
    """``(chapter, cell source, figure, png)`` of every figure the book's chapters show,
    every variant of every picker."""
    drawn, out = [], []
    real_png_of = figures.png_of

    def spy(fig):
        data = real_png_of(fig)
        drawn.append((fig, data))
        return data

    with pytest.MonkeyPatch.context() as patch:
        patch.setenv(STATIC_VARIANTS_ENV, "all")
        patch.setattr(figures, "png_of", spy)
        patch.setattr(rendering, "png_of", spy)
        for path in CHAPTERS:
            imports, _, shown = _figure_cells(path)
            namespace: dict = {}
            exec(imports, namespace)  # noqa: S102 - the notebook's own import cell
            for cell in shown:
                drawn.clear()
                pngs = _shown_pngs(eval(cell.source, namespace))  # noqa: S307 - the notebook's own cell
                seen = {data: fig for fig, data in drawn}
                missing = [k for k, data in enumerate(pngs) if data not in seen]
                if missing:
                    raise AssertionError(f"{path.stem}: {cell.source[:60]!r} shows PNGs {missing} not drawn by png_of")
                out += [(path.stem, cell.source, seen[data], data) for data in pngs]
    return tuple(out)


def test_every_cell_that_draws_a_figure_shows_one():
    """The figure cells are found by their stored image: a cell naming a figure function without one is an error."""
    found = [
        f"{path.stem}: {cell.source[:60]!r}"
        for path in CHAPTERS
        for cell in _figure_cells(path)[1]
        if _calls_a_figure_function(cell.source) and cell not in _figure_cells(path)[2]
    ]
    assert found == []
    assert _calls_a_figure_function('picker("2.12", render=plots.impulse_nutation)')
    assert not _calls_a_figure_function('picker("2.12", render=SimulationComparisonView)')


def _picked_task(source: str) -> str | None:
    """The task number of a cell ``picker("2.12", render=…)``, else None."""
    call = ast.parse(source, mode="eval").body
    if isinstance(call, ast.Call) and isinstance(call.func, ast.Name) and call.func.id == "picker":
        return call.args[0].value
    return None


def test_the_book_shows_every_variant_of_every_figure():
    """A picker's figure is drawn for every variant of its task, every other figure cell shows at least one."""
    shown = book_figures()
    cells = {(chapter, source) for chapter, source, _, _ in shown}
    assert {chapter for chapter, _ in cells} == {p.stem for p in CHAPTERS}
    for chapter, source in cells:
        count = sum(1 for c, s, _, _ in shown if (c, s) == (chapter, source))
        task = _picked_task(source)
        assert count == (len(get_task(task).variants) if task else max(count, 1)), (chapter, source, count)
    assert sum(1 for _, s, _, _ in shown if _picked_task(s)) >= 9 + 12 + 6 + 3 + 4 * 9 + 12 + 9  # as on 2026-12


def test_every_text_of_every_figure_is_in_the_readers_notation():
    found = []
    for chapter, source, _, data in book_figures():
        found += [f"{chapter} {source[:40]!r}: {p}" for text in figures.png_texts(data) for p in text_problems(text)]
    assert found == []


def test_every_text_of_every_figure_is_legible_on_a_phone_and_a_laptop():
    found = [
        f"{chapter} {source[:40]!r}: {p}"
        for chapter, source, fig, _ in book_figures()
        for p in legibility_problems(fig)
    ]
    assert found == []


def test_no_text_of_any_figure_is_cut_off_or_covered_by_a_legend():
    found = [
        f"{chapter} {source[:40]!r}: {p}" for chapter, source, fig, _ in book_figures() for p in layout_problems(fig)
    ]
    assert found == []


def test_a_legend_over_the_labels_and_past_the_edge_is_found():
    """Chapter 5's manoeuvre as it was drawn: a legend of three columns, wider than the axes, in the axes' lower right
    corner, past the figure's left edge and over the tick «−300» (and the y label, at the book's size); then a legend
    over the y axis's label and ticks."""
    fig = Figure(figsize=(6.4, 4.4))
    fig.subplots_adjust(left=0.13, right=0.97, bottom=0.15, top=0.88)
    ax = fig.add_subplot()
    data = B.manoeuvre_data()
    for k, (label, t, alpha, new) in enumerate(data["curves"]):
        ax.plot(t, alpha, color=f"C{k}", label=label)
    ax.set_ylabel("зміна азимута α, кутові хвилини")
    low = min(min(alpha) for _, _, alpha, _ in data["curves"])
    ax.set_ylim(1.45 * low, 0.2 * abs(low))
    ax.legend(loc="lower right", fontsize=10, ncols=3)
    figures.reader_ticks(fig)
    as_it_was = layout_problems(fig)
    assert "the legend is cut by the figure's edge" in as_it_was and "the legend covers '−300'" in as_it_was, as_it_was
    ax.legend(loc="center right", bbox_to_anchor=(0.05, 0.5), fontsize=10)  # planted: over the y axis's labels
    covered = layout_problems(fig)
    assert "the legend covers 'зміна азимута α, кутові хвилини'" in covered, covered
    assert any(p.startswith("the legend covers '−") for p in covered), covered  # a tick label


def test_every_figure_is_sharp_at_twice_its_displayed_size():
    for chapter, source, fig, data in book_figures():
        width_px = figures.display_width(data)
        assert width_px == round(fig.get_size_inches()[0] * figures.DISPLAY_DPI), (chapter, source)
        assert figures.DPI == 2 * figures.DISPLAY_DPI


# --- the checks can fail ------------------------------------------------------------------------------------------
#: Texts of the figures as they were (shared/reviews/reader-2026-12.md, editor-2026-12.md), by the check that fails
#: them.
PLANTED = {
    "decimal point": ["0.0002", "J = 0.0005", "Δt = 0.001 с", "$J = 0.5$"],
    "e-notation": ["λ +2.0e-03", "ω +2,2e-12", "1e-4", r"$\mathdefault{2\times10^{1}}$"],
    "hyphen-minus before a number": ["ϑ -1,3·10⁻³", "= -2", "(-5)"],
    "underscore outside $…$": ["ϑ_m = 2", "T_rot", "n_S"],
    "raw TeX outside $…$": [r"рівняння для \psi", "H^2", "$T_c"],
    "internal id": ["помилка T-4.21", "A-2.12-1", "D-saturn-density", "gyrolab.present"],
    "percent without a space": ["67%"],
}


@pytest.mark.parametrize("kind", sorted(PLANTED))
def test_each_check_finds_its_planted_defect(kind):
    for text in PLANTED[kind]:
        assert any(p.startswith(kind) for p in text_problems(text)), (text, text_problems(text))


def test_what_the_book_writes_passes():
    good = [
        "−2·10⁻⁴",
        "0,5",
        "задача 2.12, варіант 1",
        "наближена теорія\n(2.18), (2.19)",
        "послідовність 1-3-2;",
        r"$\vartheta_{m}$ = 1,31·10⁻⁴″",
        "67\u00a0%",
        r"$H^2/(M J_{e}) = 1/\vartheta_{m}$ = 10",
        "суцільна куля\n(задача 1.3)",
        "вертикаль — $x_c$",
        "10²",
        "Рис. 2.3",
    ]
    assert [p for text in good for p in text_problems(text)] == []


def test_a_figure_drawn_with_matplotlibs_own_labels_fails():
    """matplotlib's defaults — ticks «0.0002», the offset «1e−4», a 7-pt legend — are what the checks catch; the same
    figure through png_of has the reader's ticks."""
    fig = Figure(figsize=(6.4, 3.0))
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 3e-4], label="крива")
    ax.legend(fontsize=7)
    fig.canvas.draw()  # matplotlib's own labels
    own = [t.get_text() for t in ax.get_yticklabels() + [ax.yaxis.get_offset_text()] if t.get_text()]
    assert any(p.startswith("decimal point") for text in own for p in text_problems(text))
    assert legibility_problems(fig) and "7 pt" in legibility_problems(fig)[0]
    ours = figures.png_texts(figures.png_of(fig))
    assert [p for text in ours for p in text_problems(text)] == [] and "1,0·10⁻⁴" in ours
    wide = Figure(figsize=(9.0, 3.0))
    wide.text(0.5, 0.5, "підпис", fontsize=figures.MIN_TEXT_PT)
    assert legibility_problems(wide)  # 10 pt in a 9-in figure: 6,1 px in a phone's column
