"""Every reader can read it (issue 30, item 4): the colours the book's figures and animations draw data with keep 3:1
against the background they are drawn on (WCAG 2.1, success criterion 1.4.11, non-text contrast), and the marks
drawn together stay apart in grayscale.

**What is measured.**  The contrast ratio of WCAG 2.1 between a mark's colour -- its alpha composed over the
background -- and the background, from their relative luminances (sRGB channels linearised,
L = 0,2126 R + 0,7152 G + 0,0722 B; ratio (L₁ + 0,05)/(L₂ + 0,05)).

* Figures: every figure of every chapter, all variants (:func:`test_figure_texts.book_figures`, which finds them from
  the notebooks).  A mark is whatever an axes draws data with: its lines (curves and reference lines alike), its
  collections (scatter points, line and area collections), its patches (bars) and its annotations' arrows; its
  background is the axes' face over the figure's.  What is not data is not measured: grid, spines and ticks (the
  tick labels carry the values).
* Figures' texts (1.4.3): every visible text -- titles, labels, tick labels, legends, annotations, labels written on
  bars -- at 4,5:1 (3:1 if large) against what it is read on: its own box over the bar beneath over the axes.
* Animations: every colour the player (gyrolab/present/animation_player.js) draws with is named in its ``INK`` table
  -- the test fails on a colour written anywhere else -- and :data:`PLAYER_INKS` here says how each is drawn: on the
  paper (the canvas's white), or also over the compass's horizon (a translucent green disc, composed over the paper).
  The fills of the rotor's body and the horizon are outlined by their rims, which are measured; the grid is a guide.
  The player's texts are held to 4,5:1 (1.4.3) on the same backgrounds.

**Apart in grayscale.**  Two marks drawn together (in one axes of a figure; among the trace's marks of a player:
the whole path, the travelled trace, the current point, the start and the equilibrium) with different colours must
differ in CIE lightness L* by :data:`MIN_LIGHTNESS_STEP` at least, or in form: the kind of mark (line, points, bar,
area, arrow), the line's dash, the marker, the hatch, or a line width twice the other's (a band under a line).  A
figure whose series differ by dash or marker as well as by colour passes, whatever their lightness.
"""

from __future__ import annotations

import itertools
import pathlib
import re
from dataclasses import dataclass

import numpy as np
import pytest
from matplotlib.collections import Collection, LineCollection, PathCollection
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle
from matplotlib.text import Annotation, Text
from test_figure_texts import book_figures

from gyrolab.present.figures import figure_style

PLAYER = pathlib.Path(__file__).resolve().parents[1] / "gyrolab" / "present" / "animation_player.js"
#: WCAG 2.1, 1.4.11: graphical objects against adjacent colours; 1.4.3: text (below 18 pt).
MIN_CONTRAST, MIN_TEXT_CONTRAST = 3.0, 4.5
#: CIE L* two marks of the same form must differ by to stay apart in grayscale (about a fifth of black to white).
MIN_LIGHTNESS_STEP = 20.0
#: A line this many times wider than another is a band, not the same line: a form of its own.
BAND = 2.0


# --- colour arithmetic ---------------------------------------------------------------------------------------------
def relative_luminance(rgb) -> float:
    """WCAG 2.1's relative luminance of an sRGB colour (channels 0..1).

    >>> relative_luminance((1, 1, 1)), relative_luminance((0, 0, 0))
    (1.0, 0.0)
    """
    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in rgb[:3]]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast_ratio(a, b) -> float:
    """WCAG 2.1's contrast ratio of two sRGB colours, 1 to 21.

    >>> round(contrast_ratio((1, 1, 1), (0, 0, 0)), 1), round(contrast_ratio(to_rgba("#767676"), (1, 1, 1)), 2)
    (21.0, 4.54)
    """
    la, lb = sorted((relative_luminance(a), relative_luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def lightness(rgb) -> float:
    """CIE L* (0 black to 100 white) of an sRGB colour: what a grayscale print or screen keeps of it."""
    y = relative_luminance(rgb)
    return 116 * y ** (1 / 3) - 16 if y > (6 / 29) ** 3 else y * (29 / 3) ** 3


def over(rgba, background) -> tuple:
    """``rgba`` composed over the opaque ``background``: the colour the reader sees."""
    alpha = rgba[3] if len(rgba) > 3 else 1.0
    return tuple(alpha * c + (1 - alpha) * b for c, b in zip(rgba[:3], background[:3]))


def css_colour(text: str) -> tuple:
    """A CSS colour of the player (``#fff``, ``#1a5fb4``, ``rgba(120,170,110,0.18)``) as RGBA, channels 0..1."""
    found = re.fullmatch(r"rgba\((\d+),(\d+),(\d+),([\d.]+)\)", text.replace(" ", ""))
    if found:
        r, g, b, a = found.groups()
        return (int(r) / 255, int(g) / 255, int(b) / 255, float(a))
    return to_rgba(text)


# --- marks ---------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Mark:
    """One colour drawn as one kind of mark: ``colour`` is RGBA as given, ``form`` what else tells it apart
    (kind, dash, marker, hatch), ``width`` its line width (0 for a filled mark)."""

    what: str
    colour: tuple
    form: tuple
    width: float = 0.0


def _dash(style) -> str:
    """A line style as one comparable word: solid, or the dash pattern."""
    if isinstance(style, tuple):  # a collection's (offset, dashes)
        return "solid" if not style[1] else "dash " + ",".join(f"{d:g}" for d in style[1])
    return {"-": "solid", "solid": "solid", "--": "dashed", ":": "dotted", "-.": "dashdot"}.get(str(style), str(style))


def _line_marks(line: Line2D) -> list[Mark]:
    colour = to_rgba(line.get_color(), line.get_alpha())
    marker = line.get_marker()
    marker = None if marker in (None, "", "None", " ", "none") else str(marker)
    drawn = line.get_linestyle() not in ("None", "none", "", " ")
    what = f"line {line.get_label()!r}"
    if drawn:
        return [Mark(what, colour, ("line", _dash(line.get_linestyle()), marker, ""), float(line.get_linewidth()))]
    return [
        Mark(
            what, to_rgba(line.get_markerfacecolor() or line.get_color(), line.get_alpha()), ("points", "", marker, "")
        )
    ]


def _collection_marks(collection: Collection) -> list[Mark]:
    what = f"{type(collection).__name__} {collection.get_label()!r}"
    faces, edges = collection.get_facecolors(), collection.get_edgecolors()
    if isinstance(collection, LineCollection):
        style = collection.get_linestyle()[0] if collection.get_linestyle() else "solid"
        return [Mark(what, tuple(c), ("line", _dash(style), None, ""), 1.0) for c in np.unique(edges, axis=0)]
    if isinstance(collection, PathCollection):
        path = collection.get_paths()[0] if collection.get_paths() else None
        # the marker's outline itself: an x and a + have as many vertices
        shape = repr(np.round(path.vertices, 3).tolist()) if path is not None else ""
        filled = [tuple(c) for c in np.unique(faces, axis=0) if c[3] > 0]
        kind = "points" if filled else "open points"
        colours = filled or [tuple(c) for c in np.unique(edges, axis=0) if c[3] > 0]
        return [Mark(what, c, (kind, "", shape, collection.get_hatch() or "")) for c in colours]
    colours = [tuple(c) for c in np.unique(faces, axis=0) if c[3] > 0] or [tuple(c) for c in np.unique(edges, axis=0)]
    return [Mark(what, c, ("area", "", None, collection.get_hatch() or "")) for c in colours]


def _patch_marks(patch: Patch) -> list[Mark]:
    face = patch.get_facecolor()
    colour = face if face[3] > 0 else patch.get_edgecolor()
    return [
        Mark(f"{type(patch).__name__} {patch.get_label()!r}", tuple(colour), ("bar", "", None, patch.get_hatch() or ""))
    ]


def axes_marks(ax) -> list[Mark]:
    """The marks an axes draws data with (:class:`Mark`), each distinct colour and form once."""
    marks = [m for line in ax.get_lines() if line.get_visible() for m in _line_marks(line)]
    marks += [m for c in ax.collections if c.get_visible() for m in _collection_marks(c)]
    marks += [m for p in ax.patches if p.get_visible() for m in _patch_marks(p)]
    for text in ax.texts:
        if isinstance(text, Annotation) and text.arrow_patch is not None:
            marks.append(
                Mark(f"arrow of {text.get_text()!r}", tuple(text.arrow_patch.get_edgecolor()), ("arrow", "", None, ""))
            )
    seen, out = set(), []
    for m in marks:
        key = (tuple(round(c, 4) for c in m.colour), m.form, m.width)
        if key not in seen:
            seen.add(key)
            out.append(m)
    return out


def contrast_problems(marks, background, minimum: float = MIN_CONTRAST) -> list[str]:
    """The marks whose colour, as drawn over ``background``, has less than ``minimum`` contrast against it."""
    out = []
    for m in marks:
        ratio = contrast_ratio(over(m.colour, background), background)
        if ratio < minimum:
            out.append(f"{m.what}: {_hex(m.colour)} has {ratio:.2f}:1 against {_hex(background)} (needs {minimum:g}:1)")
    return out


def _same_form(a: Mark, b: Mark) -> bool:
    banded = a.width and b.width and max(a.width, b.width) >= BAND * min(a.width, b.width)
    return a.form == b.form and not banded


def grayscale_problems(marks, background) -> list[str]:
    """Pairs of ``marks`` of different colours and the same form whose lightness, over ``background``, differs by
    less than :data:`MIN_LIGHTNESS_STEP`."""
    out = []
    for a, b in itertools.combinations(marks, 2):
        ca, cb = over(a.colour, background), over(b.colour, background)
        if np.allclose(ca, cb, atol=1e-3) or not _same_form(a, b):
            continue
        step = abs(lightness(ca) - lightness(cb))
        if step < MIN_LIGHTNESS_STEP:
            out.append(f"{a.what} ({_hex(ca)}) and {b.what} ({_hex(cb)}): the same {a.form[0]}, L* {step:.1f} apart")
    return out


def _hex(rgb) -> str:
    return "#" + "".join(f"{round(255 * c):02x}" for c in rgb[:3])


def figure_problems(fig) -> list[str]:
    """What :func:`contrast_problems` and :func:`grayscale_problems` find in each axes of ``fig``."""
    out = []
    with figure_style():  # a colour of the cycle ("C1") is the book's, whatever the reader's settings
        page = over(to_rgba(fig.get_facecolor()), (1.0, 1.0, 1.0))
        for k, ax in enumerate(fig.axes):
            background = over(to_rgba(ax.get_facecolor()), page)
            marks = axes_marks(ax)
            out += [
                f"axes {k}: {p}" for p in contrast_problems(marks, background) + grayscale_problems(marks, background)
            ]
    return out


# --- texts (WCAG 2.1, 1.4.3) --------------------------------------------------------------------------------------
#: Large text (18 pt, or 14 pt bold) needs 3:1 only (1.4.3).
LARGE_TEXT_PT, LARGE_BOLD_TEXT_PT = 18.0, 14.0


def _under_text(text: Text, background) -> tuple:
    """What a figure's text is read against: the axes (or the figure) beneath it, the topmost bar whose rectangle
    holds the text's anchor (a label written on a bar), and the text's own box over those."""
    ax = text.axes
    if ax is not None and text.get_transform() == ax.transData:
        x, y = (float(v) for v in text.get_unitless_position())
        bars = [
            patch
            for patch in ax.patches
            if isinstance(patch, Rectangle)
            and patch.get_visible()
            and patch.get_x() <= x <= patch.get_x() + patch.get_width()
            and patch.get_y() <= y <= patch.get_y() + patch.get_height()
        ]
        for patch in sorted(bars, key=lambda p: p.get_zorder()):
            background = over(patch.get_facecolor(), background)
    box = text.get_bbox_patch()
    if box is not None and box.get_visible():
        background = over(box.get_facecolor(), background)
    return background


def text_problems(fig) -> list[str]:
    """Every visible text of ``fig`` (titles, labels, tick labels, legends, annotations, labels on bars) whose colour
    has less than 4,5:1 (3:1 for large text) against what it is read on (:func:`_under_text`)."""
    out = []
    with figure_style():
        page = over(to_rgba(fig.get_facecolor()), (1.0, 1.0, 1.0))
        for text in fig.findobj(Text):
            if not text.get_visible() or not text.get_text().strip():
                continue
            ax = text.axes
            background = over(to_rgba(ax.get_facecolor()), page) if ax is not None else page
            background = _under_text(text, background)
            colour = over(to_rgba(text.get_color(), text.get_alpha()), background)
            ratio = contrast_ratio(colour, background)
            bold = text.get_fontweight() in ("bold", "heavy", "black") or (
                isinstance(text.get_fontweight(), (int, float)) and text.get_fontweight() >= 700
            )
            large = text.get_fontsize() >= LARGE_TEXT_PT or (bold and text.get_fontsize() >= LARGE_BOLD_TEXT_PT)
            minimum = MIN_CONTRAST if large else MIN_TEXT_CONTRAST
            if ratio < minimum:
                out.append(
                    f"text {text.get_text()[:30]!r}: {_hex(colour)} has {ratio:.2f}:1 against {_hex(background)}, "
                    f"below {minimum}:1"
                )
    return out


# --- the book's figures --------------------------------------------------------------------------------------------
def test_every_figure_draws_its_data_in_colours_of_3_to_1_apart_in_grayscale():
    found = {}
    for chapter, source, fig, _ in book_figures():
        for p in figure_problems(fig):
            found.setdefault(p, f"{chapter} {source[:50]!r}")
    assert [f"{where}: {p}" for p, where in found.items()] == []


def test_the_figures_are_measured():
    """The walk sees what the book draws: lines, points, bars, annotations' arrows, in every chapter."""
    kinds = {m.form[0] for _, _, fig, _ in book_figures() for ax in fig.axes for m in axes_marks(ax)}
    assert {"line", "points", "bar", "open points"} <= kinds, kinds
    assert len(book_figures()) > 100


def test_every_text_of_every_figure_keeps_4_5_to_1_against_what_it_is_written_on():
    """Noticed at stop 38 and left: chapter 1's shares «71 %», «29 %» are white on the bars, and on the orange bar
    (#e66100) white has 3,46:1 only; they are legible because each sits in a dark box, which this measures."""
    found, measured = {}, 0
    for chapter, source, fig, _ in book_figures():
        measured += sum(1 for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip())
        for p in text_problems(fig):
            found.setdefault(p, f"{chapter} {source[:50]!r}")
    assert [f"{where}: {p}" for p, where in found.items()] == []
    assert measured > 1000, measured  # the walk reads the book's texts


def test_a_planted_pale_text_fails_and_its_box_mends_it():
    fig = Figure()
    ax = fig.add_subplot()
    ax.barh([0], [0.5], color="#e66100")
    ax.text(0.25, 0, "29 %", color="white", ha="center")  # white on the book's orange: 3,46:1
    ax.set_title("назва", color="0.6")  # a grey title on white: 2,85:1 (large text would need 3:1)
    problems = text_problems(fig)
    assert any("'29 %': #ffffff has 3.46:1 against #e66100" in p for p in problems), problems
    assert any("'назва'" in p and "2.85:1" in p for p in problems), problems
    fig = Figure()
    ax = fig.add_subplot()
    ax.barh([0], [0.5], color="#e66100")
    ax.text(0.25, 0, "29 %", color="white", bbox={"facecolor": "0.2", "edgecolor": "none", "alpha": 0.55})
    assert text_problems(fig) == []


def _planted_figure(colour: str, second: str = "C0", **second_style) -> Figure:
    fig = Figure(figsize=(6.4, 3.0))
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], color=second, label="перша", **second_style)
    ax.plot([0, 1], [1, 0], color=colour, label="друга")
    return fig


def test_a_planted_pale_colour_fails():
    """matplotlib's own orange (tab:orange, 2,5:1 on white) and a light grey band, as the book drew them."""
    assert any("#ff7f0e has 2.53:1" in p for p in figure_problems(_planted_figure("tab:orange")))
    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1], color="0.6", lw=3.5, alpha=0.6)
    assert any("1.78:1" in p for p in figure_problems(fig))
    assert figure_problems(_planted_figure("#e66100", ls="--")) == []  # the book's orange, dashed apart from C0


def test_planted_series_alike_in_grayscale_fail_unless_their_form_differs():
    """The old blue and red of the cycle have the same lightness (L* 48,0 and 46,8): solid both, they fail; dashed, or
    with a marker, or a band under a line, they pass."""
    assert any("L* 1.1 apart" in p for p in figure_problems(_planted_figure("C3")))
    assert figure_problems(_planted_figure("C3", ls="--")) == []
    assert figure_problems(_planted_figure("C3", marker="o")) == []
    assert figure_problems(_planted_figure("C3", lw=3.5)) == []


# --- the animations' player ----------------------------------------------------------------------------------------
#: How the player draws with each ink of its INK table: the kind of mark (``text`` is held to 4,5:1, ``fill`` and
#: ``guide`` are not measured: a fill has a rim, the grid repeats the ticks), its style (a line's dash, a point's
#: shape) and width, whether it is drawn
#: over the compass's horizon too, and whether it is one of the trace's marks (read apart in grayscale: the note
#: under the player names them by colour).
PLAYER_INKS = {
    "paper": ("background", "", 0, False, False),
    "horizon": ("fill", "", 0, False, False),
    "body": ("fill", "", 0, False, False),
    "grid": ("guide", "", 0, False, False),
    "text": ("text", "", 0, True, False),
    "textDark": ("text", "", 0, True, False),
    "textAxis": ("text", "", 0, False, False),
    "textMeridian": ("text", "", 0, True, False),
    "textMoment": ("text", "", 0, False, False),
    "rod": ("line", "solid", 3, True, False),
    "support": ("bar", "", 0, False, False),
    "rim": ("line", "solid", 1.5, False, False),
    "reference": ("line", "dash 5,4", 1, False, False),
    "axes": ("arrow", "solid", 1, False, False),
    "moment": ("arrow", "solid", 2.5, False, False),
    "base": ("line", "solid", 4, False, False),
    "bearing": ("line", "solid", 3, False, False),
    "outerFrame": ("line", "solid", 4, False, False),
    "innerFrame": ("line", "solid", 3.5, False, False),
    "horizonRim": ("line", "solid", 1.2, True, False),
    "meridian": ("line", "dash 7,4", 1.5, True, False),
    "vertical": ("line", "dash 3,3", 1, True, False),
    "equilibrium": ("open points", "", 0, True, True),
    "south": ("line", "solid", 5, True, False),
    "ghost": ("line", "dash 4,3", 1.2, True, True),
    "trace": ("line", "solid", 2, True, True),
    "point": ("points", "", 0, True, True),
    "start": ("open points", "circle", 0, False, True),
    "target": ("points", "cross", 0, False, True),
    "zero": ("line", "solid", 1, False, False),
    "frame": ("line", "solid", 1, False, False),
}
_INK_TABLE = re.compile(r"var INK = \{(.*?)\};", re.DOTALL)
_COLOUR_LITERAL = re.compile(r"#[0-9a-fA-F]{3,8}\b|rgba?\([^)]*\)")


def player_inks(source: str) -> dict[str, str]:
    """The ``INK`` table of the player's script: name → CSS colour."""
    table = _INK_TABLE.search(source)
    if not table:
        raise AssertionError("animation_player.js has no `var INK = {…};` table of its colours")
    return dict(re.findall(r'(\w+):\s*"([^"]+)"', table.group(1)))


def player_problems(source: str, how_drawn=None) -> list[str]:
    """What is wrong with the player's colours: a colour outside its INK table, an ink this test does not know, one
    below its contrast on a background it is drawn on, two trace marks alike in grayscale.  ``how_drawn``: the
    table of :data:`PLAYER_INKS`' form, that by default."""
    how_drawn = PLAYER_INKS if how_drawn is None else how_drawn
    inks = player_inks(source)
    table = _INK_TABLE.search(source)
    outside = _COLOUR_LITERAL.findall(source[: table.start()] + source[table.end() :])
    out = [f"a colour outside INK: {c}" for c in outside]
    out += [f"INK.{name} is not in PLAYER_INKS" for name in inks if name not in how_drawn]
    out += [f"PLAYER_INKS.{name} is not in INK" for name in how_drawn if name not in inks]
    paper = css_colour(inks.get("paper", "#fff"))[:3]
    horizon = over(css_colour(inks.get("horizon", "#fff")), paper)
    trace_marks = []
    for name, colour in inks.items():
        if name not in how_drawn:
            continue
        kind, style, width, on_horizon, in_trace = how_drawn[name]
        if kind in ("background", "fill", "guide"):
            continue
        mark = Mark(f"INK.{name}", css_colour(colour), (kind, style), float(width))
        minimum = MIN_TEXT_CONTRAST if kind == "text" else MIN_CONTRAST
        for background in (paper, horizon) if on_horizon else (paper,):
            out += contrast_problems([mark], background, minimum)
        if in_trace:
            trace_marks.append(mark)
    out += grayscale_problems(trace_marks, paper)
    return out


def test_every_colour_the_player_draws_with_keeps_3_to_1():
    assert player_problems(PLAYER.read_text(encoding="utf-8")) == []


@pytest.mark.parametrize(
    "change, expected",
    [
        (('ghost: "#808080"', 'ghost: "#c4c4c4"'), "INK.ghost: #c4c4c4 has 1.74:1 against #ffffff"),  # as it was
        (('axes: "#888"', 'axes: "#9a9a9a"'), "INK.axes: #9a9a9a has 2.81:1"),
        (('vertical: "#777"', 'vertical: "#999"'), "INK.vertical: #999999 has 2.43:1 against #e7f0e5"),
        (('ghost: "#808080"', 'ghost: "#1a5fb4"'), None),  # the ghost as blue as the trace: not a problem by itself
        (("ctx.fillStyle = INK.point;", 'ctx.fillStyle = "#e00";'), "a colour outside INK: #e00"),
        (('frame: "#777"', 'frame: "#777", halo: "#ccc"'), "INK.halo is not in PLAYER_INKS"),
    ],
)
def test_a_planted_player_colour_fails(change, expected):
    source = PLAYER.read_text(encoding="utf-8")
    assert change[0] in source
    problems = player_problems(source.replace(change[0], change[1]))
    if expected is None:
        assert problems == []  # different dash: apart in grayscale whatever the colour
    else:
        assert any(expected in p for p in problems), problems


def test_a_trace_alike_in_grayscale_fails():
    """Were the whole path solid, it and the travelled trace would need L* 20 apart: #5f5f5f is 0,4 from the blue."""
    source = PLAYER.read_text(encoding="utf-8").replace('ghost: "#808080"', 'ghost: "#5f5f5f"')
    how_drawn = dict(PLAYER_INKS, ghost=("line", "solid", 1.2, True, True))
    problems = player_problems(source, how_drawn)
    assert any("INK.ghost" in p and "INK.trace" in p and "the same line" in p for p in problems), problems
