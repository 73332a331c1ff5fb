"""Where people read gyrolab's text, harvested for the catalogue (tests/audit/catalogue.py).

Each surface is a function that reads what a reader, a student or a teacher sees and returns the catalogue's
findings, each placed: ``where`` is the stable place (a page of the book, a file of an assignment, a command) that
a failure names, ``at`` the finer place for a person looking (a heading, a figure, a PDF
sheet, a variant).  :data:`SURFACES` lists them:

``notebooks``
    the stored outputs of ``book/*.ipynb`` (text/markdown, text/html, text/latex, text/plain, printed streams) and
    their Markdown cells, as JupyterLab shows them — no build needed;
``cli``
    every command of ``python -m gyrolab``: ``--help``, a normal run, errors for bad arguments (stdout and stderr);
``teacher-files``
    what ``assign`` and ``grade`` write for a small group: sheets (Markdown and HTML), the key, the variant table,
    the personal notebooks (Markdown cells, the self-check boxes), the gradebook (CSV, HTML) and the feedback;
``self-check``
    the self-check's verdicts on a corpus of typed answers (:func:`gyrolab.teach.typed.judge.check_answer`);
``pages``
    every page of ``_toc.yml`` in the built book, the search page, all variants of every switch (the hidden ones
    too), tooltips, alt texts, the animations' captions and the theme's interface strings (``--built-book``);
``search``
    the search index's titles and terms (``--built-book``);
``figures``
    every PNG a built page shows, by the texts :func:`gyrolab.present.figures.png_texts` reads from it
    (``--built-book``);
``pdf``
    ``pdftotext -layout`` of the printed book, sheet by sheet (``--built-pdf``).

A text is split before it is judged: math (MathJax's ``\\(…\\)``, ``\\[…\\]``, ``$$…$$``, the ``math`` elements,
Markdown's ``$…$``, matplotlib's mathtext) from what is around it, inline code from prose, a CSV cell from the next.
"""

from __future__ import annotations

import base64
import contextlib
import csv
import html
import io
import json
import os
import pathlib
import re
import sys
import tempfile
from dataclasses import dataclass
from html.parser import HTMLParser
from typing import Callable, Iterable
from unittest import mock

from catalogue import Finding, audit, excerpt

__all__ = [
    "Segment",
    "SURFACES",
    "BUILT",
    "html_segments",
    "markdown_segments",
    "csv_segments",
    "figure_segments",
    "judge",
    "notebook_surface",
    "cli_surface",
    "teacher_files_surface",
    "self_check_surface",
    "pages_surface",
    "search_surface",
    "figures_surface",
    "pdf_surface",
]

ROOT = pathlib.Path(__file__).resolve().parents[2]
#: What stands in the prose for a formula, and for inline code, split out of it (no letter: no word runs into it).
FORMULA, CODE = "⟨ф⟩", "⟨к⟩"


@dataclass(frozen=True)
class Segment:
    """A piece of text as a person reads it: ``context`` as the catalogue takes it, ``where`` the stable place,
    ``at`` the finer one, ``source`` for text shown as its source (raw_tex's ``source``)."""

    where: str
    text: str
    context: str = "prose"
    at: str = ""
    source: bool = False


#: An example of what to type, in «…» after a word that introduces one: «a*cos(b) + c^2», «cos(β)^2».
_TYPING_EXAMPLES = re.compile(
    r"(?:[Пп]риклад\w* запису|[Нн]априклад|напр\.|як-от|e\.g\.)[:,]?[ \u00a0]*"
    r"(?:(?:«[^«»]*»(?:,[ \u00a0]*|[ \u00a0]+(?:або|чи|і)[ \u00a0]+)?)+"
    r"|[^\s«][^;«»\n]*$)"
)  # or, unquoted, the rest of a placeholder: «вираз, напр. sin(a)*b»


def typing_examples(text: str) -> str:
    """``text`` with the operators a student types, ``*`` and ``^``, read as the ``·`` and the power they stand for
    inside the examples of what to type: the examples are the self-check's input syntax, not mathematics written as
    code.  Everything else in them (``alpha`` for α) is judged as it is.

    >>> typing_examples("приклади запису: «a*cos(b) + c^2», «-sin(x)/(1 + y)»; ось H*u")
    'приклади запису: «a·cos(b) + cˆ2», «-sin(x)/(1 + y)»; ось H*u'
    """
    return _TYPING_EXAMPLES.sub(lambda m: m.group(0).replace("*", "·").replace("^", "ˆ"), text)


def judge(segments: Iterable[Segment]) -> list[Finding]:
    """The catalogue's findings in every segment, placed (typing examples read by :func:`typing_examples`)."""
    found = []
    for s in segments:
        for f in audit(
            typing_examples(s.text), s.context, source=s.source
        ):  # same length: the excerpt is the text's own
            found.append(
                Finding(
                    f.kind,
                    f.match.replace(_SCRIPT_MARK, ""),
                    excerpt(s.text, f.start, f.end).replace(_SCRIPT_MARK, ""),
                    s.where,
                    s.at,
                    f.start,
                    f.end,
                )
            )
    return found


# --------------------------------------------------------------------- HTML

_SKIP = {"script", "style", "template", "noscript", "svg"}
_BLOCK = {
    "p",
    "div",
    "li",
    "ul",
    "ol",
    "td",
    "th",
    "tr",
    "table",
    "thead",
    "tbody",
    "caption",
    "h1",
    "h2",
    "h3",
    "h4",
    "h5",
    "h6",
    "section",
    "article",
    "header",
    "footer",
    "nav",
    "aside",
    "main",
    "figure",
    "figcaption",
    "blockquote",
    "dt",
    "dd",
    "dl",
    "label",
    "option",
    "select",
    "button",
    "br",
    "hr",
    "pre",
    "details",
    "summary",
    "form",
    "body",
    "html",
    "title",
    "img",
    "input",
    "textarea",
}
_VOID = {"br", "hr", "img", "input", "meta", "link", "source", "wbr", "col", "area", "base", "embed", "param", "track"}
#: Attributes whose text a reader sees (a tooltip, a screen reader's label, an image's alternative, a placeholder).
_SHOWN_ATTRIBUTES = ("alt", "title", "aria-label", "placeholder", "data-bs-title", "data-tooltip", "label")
#: Formulas MathJax typesets in the text of a page: $$…$$, \(…\), \[…\].
#: What separates a sub- or superscript from its base (T<sub>o</sub> is the symbol Tₒ, not the word «To»).
_SCRIPT_MARK = "\u200b"
_MATHJAX = re.compile(r"\$\$(.+?)\$\$|\\\((.+?)\\\)|\\\[(.+?)\\\]", re.S)


class _PageReader(HTMLParser):
    """Text, math, code and attributes of an HTML page, in reading order (see :func:`html_segments`)."""

    def __init__(self, where: str, *, cell_inputs: bool = False):
        super().__init__(convert_charrefs=True)
        self.where, self.cell_inputs = where, cell_inputs
        self.segments: list[Segment] = []
        self.stack: list[tuple[str, str]] = []  # (tag, role): role in skip, math, code, output, pre, heading, ""
        self.text: list[str] = []
        self.math: list[str] = []
        self.code: list[str] = []
        self.heading = ""
        self.heading_text: list[str] | None = None
        self.anchor = ""

    # -- where the reader is
    def _roles(self) -> set:
        return {role for _, role in self.stack}

    def _at(self) -> str:
        return self.heading

    def _emit(self, text: str, context: str) -> None:
        if text.strip():
            self.segments.append(
                Segment(
                    self.where,
                    " ".join(text.split()) if context != "pre" else text.strip("\n"),
                    "prose" if context == "pre" else context,
                    self._at(),
                )
            )

    def _flush(self) -> None:
        text = "".join(self.text)
        self.text = []
        if not text.strip():
            return
        if "pre" in self._roles():
            self._emit(text, "pre")
            return
        pieces, last = [], 0
        for m in _MATHJAX.finditer(text):
            pieces.append(text[last : m.start()])
            self._emit(next(g for g in m.groups() if g is not None), "math")
            pieces.append(FORMULA)
            last = m.end()
        pieces.append(text[last:])
        self._emit("".join(pieces), "prose")

    # -- the parser's events
    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        roles = self._roles()
        if "skip" in roles:
            if tag not in _VOID:
                self.stack.append((tag, "skip"))
            return
        classes = (attrs.get("class") or "").split()
        if tag in _SKIP or (not self.cell_inputs and "cell_input" in classes):
            if tag not in _VOID:
                self.stack.append((tag, "skip"))
            return
        for name in _SHOWN_ATTRIBUTES:
            value = attrs.get(name)
            if value and value.strip():
                self.segments.append(
                    Segment(self.where, " ".join(value.split()), "prose", f"{self._at()} [{name}]".strip())
                )
        if "math" in roles or "code" in roles:
            if tag not in _VOID:
                self.stack.append((tag, ""))
            return
        role = ""
        if "math" in classes and tag in ("span", "div"):
            role = "math"
        elif tag == "code" and "pre" not in roles:
            role = "code"
        elif tag == "pre":
            role = "pre" if "output" in roles else "skip"  # a cell's printed output is read; a code block is code
        elif "cell_output" in classes or "output" in classes:
            role = "output"
        elif tag in ("h1", "h2", "h3", "h4", "h5", "h6"):
            role = "heading"
        elif tag == "a" and "headerlink" in classes:
            role = "skip"  # the «#» of a heading's permalink (its tooltip, above, is read)
        if tag in _BLOCK or role in ("pre", "skip"):  # an inline formula (span.math) stays inside its sentence
            self._flush()
        if role == "math":
            self.math = []
        elif role == "code":
            self.code = []
        elif role == "heading":
            self.heading_text = []
        if role == "skip":
            self.stack.append((tag, "skip"))
            return
        if tag == "img":
            return
        if tag in ("sub", "sup"):
            self.text.append(_SCRIPT_MARK)
        if tag not in _VOID:
            self.stack.append((tag, role))
        elif tag == "br":
            self.text.append("\n")

    def handle_endtag(self, tag):
        if not any(t == tag for t, _ in self.stack):
            return
        while self.stack:
            open_tag, role = self.stack.pop()
            self._close(open_tag, role)
            if open_tag == tag:
                break

    def _close(self, tag: str, role: str) -> None:
        if role == "skip":
            return
        if role == "math":
            tex = "".join(self.math).strip()
            tex = re.sub(r"^\\[(\[]|\\[)\]]$", "", tex).strip()
            tex = re.sub(r"\\[)\]]$", "", tex).strip()
            self._emit(tex, "math")
            if tag == "span":
                self.text.append(FORMULA)
            return
        if role == "code":
            code = "".join(self.code)
            if code.strip():
                self._emit(code, "code")
                self.text.append(CODE)
            return
        if role == "heading":
            self._flush()
            self.heading = " ".join("".join(self.heading_text or []).split())
            self.heading_text = None
            return
        if tag in ("sub", "sup"):
            self.text.append(_SCRIPT_MARK)
        if tag in _BLOCK or role == "pre":
            self._flush()

    def handle_data(self, data):
        roles = self._roles()
        if "skip" in roles:
            return
        if "math" in roles:
            self.math.append(data)
            return
        if "code" in roles:
            self.code.append(data)
            return
        self.text.append(data)
        if self.heading_text is not None:
            self.heading_text.append(data)

    def close(self):
        super().close()
        while self.stack:
            self._close(*self.stack.pop())
        self._flush()


def html_segments(page: str, where: str, *, cell_inputs: bool = False) -> list[Segment]:
    """The segments of an HTML page or fragment: the text of each block (a paragraph, a cell, a heading…) outside
    ``<script>``/``<style>`` and, unless ``cell_inputs``, outside code cells' inputs; every formula MathJax sets as
    math; inline code as code; a cell's printed output (``<pre>``) as prose, line breaks kept; the shown attributes
    (``alt``, ``title``, ``aria-label``, ``placeholder``…) each as prose.  ``at`` is the heading above.

    >>> page = (
    ...     '<h2>Задача</h2><p>Див. <code>x_1</code> і \\\\(T_c\\\\) '
    ...     '<span class="math">\\\\(a\\\\)</span></p><img alt="рис. 2">'
    ... )
    >>> [(s.context, s.text) for s in html_segments(page, "p")]
    [('prose', 'Задача'), ('code', 'x_1'), ('math', 'a'), ('math', 'T_c'), ('prose', 'Див. ⟨к⟩ і ⟨ф⟩ ⟨ф⟩'), ('prose',
    'рис. 2')]
    """
    reader = _PageReader(where, cell_inputs=cell_inputs)
    reader.feed(page)
    reader.close()
    return reader.segments


# --------------------------------------------------------------------- Markdown, CSV, figures


def _markdown_renderer():
    from markdown_it import MarkdownIt  # deferred: only the surfaces that read Markdown need it
    from mdit_py_plugins.dollarmath import dollarmath_plugin  # deferred: as above

    return MarkdownIt("commonmark").enable("table").use(dollarmath_plugin, double_inline=True)


_MARKDOWN = None


def markdown_segments(markdown: str, where: str, at: str = "") -> list[Segment]:
    """The segments of Markdown as it is shown rendered (MyST's dollar math: ``$…$`` and ``$$…$$`` are math).

    >>> [(s.context, s.text) for s in markdown_segments("**Дано:** $M = 6.420$ кг", "sheet")]
    [('math', 'M = 6.420'), ('prose', 'Дано: ⟨ф⟩ кг')]
    """
    global _MARKDOWN
    if _MARKDOWN is None:
        _MARKDOWN = _markdown_renderer()
    rendered = _MARKDOWN.render(markdown)
    rendered = re.sub(r'<(span|div) class="math (?:inline|block)[^"]*">', r'<\1 class="math">', rendered)
    rendered = re.sub(r"<eqn>(.*?)</eqn>", r'<div class="math">\1</div>', rendered, flags=re.S)
    rendered = re.sub(r"<eq>(.*?)</eq>", r'<span class="math">\1</span>', rendered, flags=re.S)
    segments = html_segments(rendered, where)
    return [Segment(s.where, s.text, s.context, at or s.at, s.source) for s in segments]


def csv_segments(text: str, where: str, delimiter: str | None = None) -> list[Segment]:
    """Every cell of a CSV file as a spreadsheet shows it (``cell``), ``at`` its row and column.

    >>> [(s.text, s.at) for s in csv_segments("\\ufeffno;ours\\n1;-0,5\\n", "key.csv")]
    [('no', 'рядок 1, стовпець 1'), ('ours', 'рядок 1, стовпець 2'), ('1', 'рядок 2, стовпець 1'), ('-0,5', 'рядок 2,
    стовпець 2')]
    """
    text = text.lstrip("\ufeff")
    if delimiter is None:
        delimiter = ";" if text.split("\n", 1)[0].count(";") >= text.split("\n", 1)[0].count(",") else ","
    return [
        Segment(where, cell, "cell", f"рядок {r}, стовпець {c}")
        for r, row in enumerate(csv.reader(io.StringIO(text), delimiter=delimiter), start=1)
        for c, cell in enumerate(row, start=1)
        if cell.strip()
    ]


_MATHTEXT = re.compile(r"(?<!\\)\$(.+?)(?<!\\)\$", re.S)


def figure_segments(texts: Iterable[str], where: str, at: str) -> list[Segment]:
    """A figure's texts (titles, labels, ticks, legends) with matplotlib's mathtext (``$…$``) as math.

    >>> [(s.context, s.text) for s in figure_segments(["закон $T_c=\\\\sqrt{3\\\\pi}$", "0.5"], "p", "fig")]
    [('math', 'T_c=\\\\sqrt{3\\\\pi}'), ('figure', 'закон ⟨ф⟩'), ('figure', '0.5')]
    """
    segments = []
    for text in texts:
        if text.count("$") - text.count("\\$") >= 2:
            for m in _MATHTEXT.finditer(text):
                segments.append(Segment(where, m.group(1), "math", at))
            text = _MATHTEXT.sub(FORMULA, text)
        if text.strip():
            segments.append(Segment(where, " ".join(text.split()), "figure", at))
    return segments


# --------------------------------------------------------------------- stored notebook outputs


def notebook_surface(book: pathlib.Path = ROOT / "book") -> list[Finding]:
    """The Markdown cells and stored outputs of every notebook of the book: of each output the representation
    JupyterLab renders (text/html before text/markdown before text/latex before a PNG before text/plain, its order; a
    PNG by the texts its figure wrote into it), printed streams, and the plain view behind a rich output (what a
    terminal, nbval and the CLI print; not a widget's, which nothing shows as text); ``where`` is the notebook and
    what was read."""
    import nbformat  # deferred: only this surface reads notebooks

    from gyrolab.present.figures import png_texts  # deferred: as above

    segments = []
    for path in sorted(book.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        for k, cell in enumerate(nb.cells):
            at = f"клітинка {k}"
            if cell.cell_type == "markdown":
                segments += markdown_segments(cell.source, f"{path.name} markdown", at)
                continue
            for out in cell.get("outputs", []):
                if out.get("output_type") == "stream":
                    segments += _plain(out.get("text", ""), f"{path.name} stream", at)
                    continue
                data = out.get("data", {})
                if "text/html" in data:
                    segments += _placed(html_segments(data["text/html"], f"{path.name} text/html"), at)
                elif "text/markdown" in data:
                    segments += markdown_segments(data["text/markdown"], f"{path.name} text/markdown", at)
                elif "text/latex" in data:
                    segments.append(
                        Segment(f"{path.name} text/latex", data["text/latex"].strip().strip("$"), "math", at)
                    )
                elif "image/png" in data:
                    texts = png_texts(base64.b64decode(data["image/png"]))
                    segments += figure_segments(texts or [], f"{path.name} image/png", at)
                elif "text/plain" in data:
                    segments += _plain(data["text/plain"], f"{path.name} text/plain", at)
                    continue
                if "text/plain" in data and _WIDGET not in data and "image/png" not in data:
                    # the plain view of a rich output: what a terminal, nbval and `python -m gyrolab solve` print
                    segments += _plain(data["text/plain"], f"{path.name} text/plain behind {_shown(data)}", at)
    return judge(segments)


_WIDGET = "application/vnd.jupyter.widget-view+json"


def _shown(data: dict) -> str:
    return next(m for m in ("text/html", "text/markdown", "text/latex", "image/png", "text/plain") if m in data)


def _plain(text: str, where: str, at: str = "") -> list[Segment]:
    """Plain text as a terminal or an output area shows it: one segment per paragraph, lines kept."""
    return [Segment(where, part.strip("\n"), "prose", at) for part in re.split(r"\n\s*\n", text) if part.strip()]


# --------------------------------------------------------------------- the command line


def _run(argv: list[str]) -> tuple[int, str, str]:
    from gyrolab.cli.commands import main  # deferred: the built surfaces need none of gyrolab's teaching code

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), mock.patch.dict(os.environ, COLUMNS="100"):
        code = main(argv)  # argparse wraps its help to the terminal's width: one width, whatever the terminal
    return code, out.getvalue(), err.getvalue()


#: The command line's own words, which a teacher types: the program and its commands (code, as in a prose's code span).
_PROGRAM = re.compile(r"python(?:3)? -m gyrolab(?: (?:list|solve|formula|assign|student-edition|grade|cache)\b)?")
_COMMAND_NAMES = r"list|solve|formula|assign|student-edition|grade|cache"
_COMMANDS_SHOWN = re.compile(
    r"\{(?:" + _COMMAND_NAMES + r")(?:,(?:" + _COMMAND_NAMES + r"))*\}"  # usage: {list,solve,…}
    r"|(?m:^[ \t]+(?:" + _COMMAND_NAMES + r")(?=[ \t]{2,}|$))"  # the list of commands
    r"|(?<=')(?:" + _COMMAND_NAMES + r")(?=')"
)  # a command quoted: 'list'


def _command_segments(label: str, argv: list[str], hide: dict[str, str]) -> list[Segment]:
    _, out, err = _run(argv)
    segments = []
    for stream, text in (("stdout", out), ("stderr", err)):
        for path, shown in hide.items():
            text = text.replace(path, shown)
        for typed in argv:  # what the teacher typed, quoted back, is theirs
            text = text.replace(f"'{typed}'", "'…'").replace(f"«{typed}»", "«…»")
        text = _COMMANDS_SHOWN.sub(CODE, _PROGRAM.sub(CODE, text))
        segments += _plain(text, f"{label} ({stream})")
    return segments


#: A group of three, as a teacher's list has them (names and IDs).
GROUP = "id,name\nKV-01,Коваль Анна\nKV-02,Мельник Петро\nKV-03,Шевчук Ірина\n"
#: The tasks handed out: numbers, an erratum, a word answer, symbolic expressions, a simulation.
TASKS = "1.1,2.1,2.12,4.1,4.2"


def cli_surface(tmp: pathlib.Path | None = None) -> list[Finding]:
    """Every command's ``--help``, a normal run and its errors for bad arguments, stdout and stderr; the temporary
    folders in what it prints are shown as ``ТЕКА``."""
    with _folder(tmp) as tmp:
        group = tmp / "group.csv"
        group.write_text(GROUP, encoding="utf-8")
        hide = {str(tmp): "ТЕКА"}
        runs = [("--help", ["--help"]), ("(no command)", []), ("bogus", ["bogus"])]
        for command in ("list", "solve", "formula", "assign", "student-edition", "grade", "cache"):
            runs.append((f"{command} --help", [command, "--help"]))
        runs += [
            ("list", ["list"]),
            ("solve 4.1 --variant 2", ["solve", "4.1", "--variant", "2"]),
            ("solve 1.1 --variant earth", ["solve", "1.1", "--variant", "earth"]),
            ("solve 2.1 --variant 1", ["solve", "2.1", "--variant", "1"]),
            ("solve 2.12 --variant 1", ["solve", "2.12", "--variant", "1"]),
            ("solve 4.2 --variant 1", ["solve", "4.2", "--variant", "1"]),
            ("solve 9.9", ["solve", "9.9"]),
            ("solve 4.1", ["solve", "4.1"]),
            ("solve 4.1 --variant 99", ["solve", "4.1", "--variant", "99"]),
            ("solve", ["solve"]),
            ("formula 4.9", ["formula", "4.9"]),
            ("formula 1.4", ["formula", "1.4"]),
            ("formula СЗГ", ["formula", "СЗГ"]),
            ("formula --list", ["formula", "--list"]),
            ("formula 9.99", ["formula", "9.99"]),
            ("formula", ["formula"]),
            ("assign", ["assign", str(group), "--tasks", TASKS, "--seed", "1", "--out", str(tmp / "a")]),
            (
                "assign (folder exists)",
                ["assign", str(group), "--tasks", TASKS, "--seed", "1", "--out", str(tmp / "a")],
            ),
            (
                "assign (no group)",
                ["assign", str(tmp / "nowhere.csv"), "--tasks", "1.1", "--seed", "1", "--out", str(tmp / "b")],
            ),
            ("assign (unknown task)", ["assign", str(group), "--tasks", "9.9", "--seed", "1", "--out", str(tmp / "c")]),
            ("assign (bad seed)", ["assign", str(group), "--tasks", "1.1", "--seed", "x", "--out", str(tmp / "d")]),
            (
                "assign (empty task list)",
                ["assign", str(group), "--tasks", "1.1,", "--seed", "1", "--out", str(tmp / "e")],
            ),
            (
                "grade",
                lambda: ["grade", str(_submissions(tmp)), "--assignment", str(tmp / "a"), "--out", str(tmp / "g")],
            ),
            ("grade (no record)", ["grade", str(tmp / "subs"), "--assignment", str(tmp), "--out", str(tmp / "h")]),
            ("grade (no --assignment)", ["grade", str(tmp / "subs"), "--out", str(tmp / "i")]),
            ("student-edition", ["student-edition", "--out", str(tmp / "se")]),
            ("student-edition (folder exists)", ["student-edition", "--out", str(tmp / "se")]),
            ("student-edition (no --out)", ["student-edition"]),
            ("cache", ["cache"]),
        ]
        segments = []
        with mock.patch.dict(
            os.environ, GYROLAB_CACHE="off"
        ):  # what `cache` prints does not hang on the caller's cache
            for label, argv in runs:  # an argv that needs what an earlier run wrote is a function
                segments += _command_segments(label, argv() if callable(argv) else argv, hide)
        with mock.patch.dict(
            os.environ, GYROLAB_CACHE="on", GYROLAB_CACHE_DIR=str(tmp / "кеш")
        ):  # a folder a teacher names
            segments += _command_segments("cache (on, empty)", ["cache"], hide)
            segments += _command_segments("cache --clear", ["cache", "--clear"], hide)
        return judge(segments)


def _submissions(tmp: pathlib.Path) -> pathlib.Path:
    """The students' notebooks of the assignment in ``tmp/a`` with answers recorded (what :func:`fill_answers`
    writes), in ``tmp/subs``."""
    subs = tmp / "subs"
    if not subs.exists():
        fill_answers(tmp / "a", subs)
    return subs


@contextlib.contextmanager
def _folder(tmp):
    if tmp is not None:
        yield pathlib.Path(tmp)
        return
    with tempfile.TemporaryDirectory(prefix="gyrolab-audit-") as made:
        yield pathlib.Path(made)


# --------------------------------------------------------------------- the teacher's and the students' files


def fill_answers(assignment: pathlib.Path, subs: pathlib.Path) -> set[str]:
    """Copy the personal notebooks of ``assignment`` into ``subs`` with answers recorded as the self-check records
    them: the first student's right, the second's wrong or in another unit, the third's left out; and a file that is
    not a notebook.  Returns what was typed."""
    from gyrolab.teach.formats.practical import ANSWERS_MIME  # deferred: as above
    from gyrolab.teach.typed.key import checkable_answers  # deferred: as above

    students = assignment / "для_студентів"
    everything = set()
    for k, folder in enumerate(sorted(p for p in students.iterdir() if p.is_dir())):
        for path in sorted(folder.glob("*.ipynb")):
            nb = json.loads(path.read_text(encoding="utf-8"))
            meta = nb["metadata"]["gyrolab"]
            for task, variant in meta["tasks"].items():
                if k == 2:
                    continue
                answers = checkable_answers(task, variant)
                typed = {}
                for j, a in enumerate(answers[:-1] if k == 1 else answers):
                    typed[a.name] = {"typed": _typed(a, right=(k == 0 or j % 2)), "status": "right"}
                    everything.add(typed[a.name]["typed"])
                nb["cells"].append(
                    {
                        "cell_type": "code",
                        "metadata": {},
                        "execution_count": 1,
                        "source": f'self_check("{task}")',
                        "outputs": [
                            {
                                "output_type": "display_data",
                                "metadata": {},
                                "data": {
                                    ANSWERS_MIME: {"format": 1, "task": task, "variant": variant, "answers": typed},
                                    "text/plain": "Самоперевірка",
                                },
                            }
                        ],
                    }
                )
            target = subs / folder.name / path.name
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(json.dumps(nb, ensure_ascii=False), encoding="utf-8")
    (subs / "нотатки.ipynb").write_text("{не JSON", encoding="utf-8")
    return everything


def _typed(answer, right: bool) -> str:
    if answer.kind == "expression":
        return answer.ours_text if right else f"{answer.ours_text} + 1"
    if answer.kind == "text":
        return answer.ours_text if right else "Верт."
    if right:
        return f"{answer.ours_text} {answer.unit_text}".strip()
    return f"{answer.ours_text} кг"  # a unit of another dimension


def teacher_files_surface(tmp: pathlib.Path | None = None) -> list[Finding]:
    """What ``assign`` and ``grade`` write for :data:`GROUP` and :data:`TASKS`; ``where`` is the file's role
    (``sheet .md``, ``key.csv``, ``personal notebook chapter2.ipynb``, ``feedback .md`` …), the student in ``at``."""
    with _folder(tmp) as tmp:
        (tmp / "group.csv").write_text(GROUP, encoding="utf-8")
        code, _, err = _run(
            ["assign", str(tmp / "group.csv"), "--tasks", TASKS, "--seed", "1", "--out", str(tmp / "a")]
        )
        if code != 0:
            raise RuntimeError(f"assign failed ({code}): {err}")
        typed = fill_answers(tmp / "a", tmp / "subs")
        code, _, err = _run(["grade", str(tmp / "subs"), "--assignment", str(tmp / "a"), "--out", str(tmp / "g")])
        if code != 0:
            raise RuntimeError(f"grade failed ({code}): {err}")
        return judge(_without_answers(_teacher_segments(tmp / "a", tmp / "g"), typed))


def _without_answers(segments: list[Segment], typed: set[str]) -> list[Segment]:
    """The segments with what the students typed, where it is quoted («…»), left out: it is theirs."""
    quoted = (
        re.compile("|".join(f"«{re.escape(t)}»" for t in sorted(typed, key=len, reverse=True) if t)) if typed else None
    )
    return [
        Segment(s.where, quoted.sub("«…»", s.text) if quoted else s.text, s.context, s.at, s.source) for s in segments
    ]


def _teacher_segments(assignment: pathlib.Path, graded: pathlib.Path) -> list[Segment]:
    segments = []
    students, teacher = assignment / "для_студентів", assignment / "для_викладача"
    for path in sorted(students.glob("*.md")):
        segments += markdown_segments(path.read_text(encoding="utf-8"), "sheet .md", path.stem)
    for path in sorted(students.glob("*.html")):
        role = "sheets.html" if path.name == "sheets.html" else "sheet .html"
        segments += _placed(html_segments(path.read_text(encoding="utf-8"), role), path.stem)
    for path in sorted(students.glob("*/*.ipynb")):
        segments += personal_notebook_segments(path)
    for name in ("key.csv", "variants.csv"):
        segments += csv_segments((teacher / name).read_text(encoding="utf-8-sig"), name)
    segments += html_segments((teacher / "key.html").read_text(encoding="utf-8"), "key.html")
    segments += csv_segments((graded / "gradebook.csv").read_text(encoding="utf-8-sig"), "gradebook.csv")
    segments += html_segments((graded / "gradebook.html").read_text(encoding="utf-8"), "gradebook.html")
    from gyrolab.teach.grading.gradebook import FEEDBACK_FOLDER  # deferred: as above

    for path in sorted((graded / FEEDBACK_FOLDER).iterdir()):
        text = path.read_text(encoding="utf-8")
        if path.suffix == ".html":
            segments += _placed(html_segments(text, "feedback .html"), path.stem)
        elif path.suffix == ".md":
            segments += markdown_segments(text, "feedback .md", path.stem)
        else:
            segments += _plain(text, f"feedback {path.suffix}", path.stem)
    return segments


def _placed(segments: list[Segment], at: str) -> list[Segment]:
    return [Segment(s.where, s.text, s.context, f"{at}: {s.at}" if s.at else at, s.source) for s in segments]


def personal_notebook_segments(path: pathlib.Path) -> list[Segment]:
    """A personal notebook as its student sees it: its Markdown cells, and each self-check box (the words of its
    widgets, and the summary it records after an answer is checked)."""
    from gyrolab.teach.selfcheck import self_check  # deferred: as above

    nb = json.loads(path.read_text(encoding="utf-8"))
    where = f"personal notebook {path.name}"
    segments = []
    for k, cell in enumerate(nb["cells"]):
        source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        if cell["cell_type"] == "markdown":
            segments += markdown_segments(source, f"{where} markdown", f"{path.parent.name}, клітинка {k}")
        else:
            segments += [
                Segment(f"{where} code comments", line.split("#", 1)[1], "prose", f"{path.parent.name}, клітинка {k}")
                for line in source.splitlines()
                if "#" in line and line.split("#", 1)[1].strip()
            ]
    for task, variant in nb["metadata"]["gyrolab"]["tasks"].items():
        box = self_check(task, variant=variant, fixed=True, notebook=str(path))
        segments += _placed(widget_segments(box, f"{where} self-check"), f"{path.parent.name}, {task}")
        box.text.value = "1"
        segments += _placed(widget_segments(box, f"{where} self-check"), f"{path.parent.name}, {task}, відповідь «1»")
        segments += _plain(box.record_bundle["text/plain"], f"{where} self-check record", f"{path.parent.name}, {task}")
    return segments


def widget_segments(widget, where: str) -> list[Segment]:
    """The words an ipywidgets box shows: descriptions, placeholders, tooltips, labels of options and buttons, the
    HTML of its HTML widgets and what its Output widgets display (a self-check's verdict), walking its children; for
    an object that holds widgets as attributes (:class:`gyrolab.teach.selfcheck.SelfCheck`), every one of them."""
    import ipywidgets  # deferred: as above

    segments, seen = [], set()

    def walk(w):
        if id(w) in seen:
            return
        seen.add(id(w))
        for name in ("description", "placeholder", "tooltip"):
            value = getattr(w, name, None)
            if isinstance(value, str) and value.strip():
                segments.append(Segment(where, value, "prose", name))
        if isinstance(w, (ipywidgets.HTML, ipywidgets.HTMLMath)):
            segments.extend(html_segments(w.value, where))
        elif isinstance(w, (ipywidgets.Label,)) and w.value.strip():
            segments.append(Segment(where, w.value, "prose", "label"))
        elif isinstance(w, ipywidgets.Output):  # the verdict a box shows
            for out in w.outputs:
                data = out.get("data", {})
                if "text/html" in data:
                    segments.extend(_placed(html_segments(data["text/html"], where), "output"))
                elif "text/plain" in data or "text" in out:
                    segments.extend(_plain(data.get("text/plain", out.get("text", "")), where, "output"))
        if isinstance(getattr(w, "options", None), (tuple, list)):
            for option in w.options:
                label = option[0] if isinstance(option, tuple) else option
                if isinstance(label, str) and label.strip():
                    segments.append(Segment(where, label, "prose", "option"))
        for child in getattr(w, "children", ()):
            walk(child)

    walk(widget)
    if not isinstance(widget, ipywidgets.Widget):  # a box that holds its widgets (SelfCheck): each of them
        for value in vars(widget).values():
            if isinstance(value, ipywidgets.Widget):
                walk(value)
    return segments


# --------------------------------------------------------------------- self-check messages for typed answers


#: What a student types, by the answer's kind: right, rounded, wrong unit, garbage, empty, e-notation, a huge exponent…
def _corpus(answer) -> dict[str, str]:
    if answer.kind == "expression":
        right = answer.ours_text
        return {
            "right": right,
            "wrong": f"{right} + 1",
            "negated": f"-({right})",
            "a comma": right.replace(".", ",") + ", 1",
            "garbage": "абв(",
            "empty": "",
            "unknown symbol": "q*r",
            "power tower": "10^10^10",
            "python power": f"({right})**2",
            "too long": "x+" * 400 + "x",
        }
    if answer.kind == "text":
        return {"right": answer.ours_text, "wrong": "Верт.", "empty": "", "garbage": "???"}
    value, unit = answer.ours_text, answer.unit_text
    number = float(answer.ours_text)
    corpus = {
        "right": f"{value} {unit}",
        "rounded": f"{float(f'{number:.1g}'):g} {unit}".replace(".", ","),
        "wrong": f"{number * 2:.4g} {unit}".replace(".", ","),
        "no unit": value,
        "wrong unit": f"{value} кг",
        "unit only": unit or "м",
        "garbage": "абв",
        "empty": "",
        "comma and point": f"{value.replace(',', '.')} {unit}",
        "e-notation": f"{number:.3e} {unit}",
        "huge exponent": f"1e999 {unit}",
        "power of ten": f"{number:.3e}".replace("e", "·10^") + f" {unit}",
        "negative": f"-{value} {unit}",
        "pint unit": f"{value} newton * meter",
        "two numbers": f"{value} {value} {unit}",
    }
    corpus["10⁴ times"] = f"{number * 1e4:.4g} {unit}".replace(".", ",")
    if answer.erratum is not None:
        corpus["the book's erratum"] = f"{answer.printed_text} {unit}"
    if unit in ("с⁻¹", "рад/с", "рад/с"):
        corpus["hertz for rad/s"] = f"{value} Гц"
    if unit == "Гц":
        corpus["rad/s for hertz"] = f"{value} рад/с"
    return corpus


#: The answers the corpus is typed into: one of each kind and of each unit family.
SELF_CHECK_ANSWERS = (
    ("1.1", "earth"),
    ("2.1", "1"),
    ("2.8", "1"),
    ("2.12", "1"),
    ("2.13", "1"),
    ("4.1", "2"),
    ("4.2", "1"),
    ("4.9", None),
)


def self_check_surface() -> list[Finding]:
    """The verdict on every entry of the corpus typed into the answers of :data:`SELF_CHECK_ANSWERS`; what the
    student typed, where a message repeats it in «…», is theirs and is not judged."""
    from gyrolab import get_task  # deferred: as above
    from gyrolab.teach.typed.key import check_answer, checkable_answers  # deferred: as above

    segments = []
    for task_id, variant in SELF_CHECK_ANSWERS:
        variant = variant or get_task(task_id).variants[0]
        for answer in checkable_answers(task_id, variant):
            for case, typed in _corpus(answer).items():
                message = check_answer(task_id, variant, answer.name, typed).message
                message = _without_typed(message, typed)
                segments.append(
                    Segment(
                        f"self-check {task_id} ({answer.kind})",
                        message,
                        "prose",
                        f"{answer.name}: {case} «{typed[:40]}»",
                    )
                )
    return judge(segments)


def _without_typed(message: str, typed: str) -> str:
    """``message`` with every «…» that quotes (a part of) what was typed replaced by «…»."""

    def replace(m):
        quoted = m.group(1)
        return (
            "«…»" if quoted and (quoted in typed or quoted.replace(" ", "") in typed.replace(" ", "")) else m.group(0)
        )

    return re.sub(r"«([^«»]*)»", replace, message)


# --------------------------------------------------------------------- the built book


def _toc_pages(built: pathlib.Path) -> list[str]:
    from gyrolab.present.booktoc import toc_pages  # deferred: as above

    pages = [f"{p}.html" for p in toc_pages(ROOT)]
    missing = [p for p in pages if not (built / p).is_file()]
    if missing:
        raise FileNotFoundError(f"{built} lacks the pages {missing}: build the book first")
    return pages


def pages_surface(built: pathlib.Path) -> list[Finding]:
    """Every page of ``_toc.yml`` and the search page: text, math, tooltips and alt texts, all variants of every
    switch, the animations' captions; and the interface strings the theme's scripts show."""
    segments = []
    for page in [*_toc_pages(built), "search.html"]:
        text = (built / page).read_text(encoding="utf-8")
        segments += html_segments(text, page)
        segments += animation_segments(text, page)
    found = judge(segments)
    found += animation_settings(built)
    found += judge(interface_segments(built))
    return found


_ANIMATION = re.compile(r'<script type="application/json" class="gl-anim-data">(.*?)</script>', re.S)
#: Keys of an animation's data that hold no reader text (the motion itself, settings).
_ANIMATION_DATA_KEYS = {"b64", "kind", "decimal", "minus", "dtype", "fps", "id"}


def animation_segments(page: str, where: str) -> list[Segment]:
    """The words an animation draws on its canvas: title, subtitle, notes, axis labels and names (its JSON data)."""
    segments = []
    for k, m in enumerate(_ANIMATION.finditer(page), start=1):

        def walk(value, key=""):
            if isinstance(value, dict):
                for name, item in value.items():
                    if name not in _ANIMATION_DATA_KEYS:
                        walk(item, name)
            elif isinstance(value, list):
                for item in value:
                    walk(item, key)
            elif isinstance(value, str) and value.strip():
                segments.append(Segment(where, value, "prose", f"анімація {k}: {key}"))

        walk(json.loads(m.group(1)))
    return segments


def animation_settings(built: pathlib.Path) -> list[Finding]:
    """An animation's own number format: the decimal mark and the minus its ticks are drawn with."""
    found = []
    for page in _toc_pages(built):
        for k, m in enumerate(_ANIMATION.finditer((built / page).read_text(encoding="utf-8")), start=1):
            data = json.loads(m.group(1))
            if data.get("minus") == "-":
                found.append(
                    Finding(
                        "hyphen-minus", 'minus: "-"', "поділки анімації пишуть мінус дефісом", page, f"анімація {k}"
                    )
                )
            if data.get("decimal") == ".":
                found.append(
                    Finding(
                        "decimal-point",
                        'decimal: "."',
                        "поділки анімації пишуть десяткову крапку",
                        page,
                        f"анімація {k}",
                    )
                )
    return found


_TRANSLATED = re.compile(r"""_\(\s*(["'`])((?:(?!\1).)+)\1\s*\)""")
_INLINE_HINT = re.compile(r"""\b(toggleHint\w*|\w*[Tt]ext)\s*=\s*(["'])((?:(?!\2).)+)\2""")


def interface_segments(built: pathlib.Path) -> list[Segment]:
    """The theme's and Sphinx's interface strings a reader meets that live in scripts: searchtools' and
    sphinx_highlight's messages (``_("…")``) unless the build's ``translations.js`` translates them, sphinx-copybutton's
    messages for the page's language (English when it has none) unless ``gyrolab.js`` gives them the catalogue's words
    (``localiseCopyButton``: each message the catalogue translates), and the toggle button's hints set inline."""
    static = built / "_static"
    translated = set()
    catalogue = static / "translations.js"
    if catalogue.is_file():
        m = re.search(r'"messages"\s*:\s*(\{.*?\})\s*,\s*"plural_expr"', catalogue.read_text(encoding="utf-8"), re.S)
        translated = {k for k, v in json.loads(m.group(1)).items() if v} if m else set()
    segments = []
    for name in ("searchtools.js", "sphinx_highlight.js", "doctools.js"):
        path = static / name
        if path.is_file():
            for m in _TRANSLATED.finditer(path.read_text(encoding="utf-8")):
                if m.group(2) not in translated:
                    segments.append(
                        Segment(f"_static/{name}", re.sub(r"\$\{[^}]*\}", "5", m.group(2)), "prose", "повідомлення")
                    )
    copy = static / "copybutton.js"
    if copy.is_file():
        script = copy.read_text(encoding="utf-8")
        lang = re.search(r'<html[^>]*\blang="([^"]+)"', (built / "book" / "index.html").read_text(encoding="utf-8"))
        lang = lang.group(1) if lang else "en"
        block = re.search(r"const messages = \{(.*?)\n\}", script, re.S)
        if block:
            languages = dict(re.findall(r"'([\w-]+)'\s*:\s*\{(.*?)\}", block.group(1), re.S))
            shown = languages.get(lang, languages.get("en", ""))
            localised = "localiseCopyButton" in (
                (static / "gyrolab.js").read_text(encoding="utf-8") if (static / "gyrolab.js").is_file() else ""
            )
            for key, value in re.findall(r"'(\w+)'\s*:\s*'([^']*)'", shown):
                if not (localised and value in translated):
                    segments.append(Segment("_static/copybutton.js", value, "prose", f"повідомлення {key}"))
    page = (built / "book" / "index.html").read_text(encoding="utf-8")
    for m in re.finditer(r"<script>(.*?)</script>", page, re.S):
        for hint in _INLINE_HINT.finditer(m.group(1)):
            segments.append(Segment("inline scripts", hint.group(3), "prose", hint.group(1)))
    return segments


def search_surface(built: pathlib.Path) -> list[Finding]:
    """The search index: the titles a search lists (as their source, so TeX in a heading shows as written) and the
    terms it indexes that are TeX's commands (what makes a search for «frac» find every page)."""
    text = (built / "searchindex.js").read_text(encoding="utf-8")
    index = json.loads(text[text.index("(") + 1 : text.rindex(")")])
    titles = list(index["titles"]) + list(index.get("alltitles", {}))
    found = judge(Segment("searchindex.js titles", t, "prose", source=True) for t in titles)
    commands = _tex_commands(built)
    for term in sorted(index["terms"]):
        if term in commands:
            found.append(
                Finding("raw-tex", term, f"пошук знаходить команду TeX «\\{commands[term]}»", "searchindex.js terms")
            )
    return found


def _tex_commands(built: pathlib.Path) -> dict[str, str]:
    """The TeX commands the built pages' formulas use, by the forms the search index stems them to, where nothing but
    a formula has that word (a term «alpha» that a code cell also holds is the code's)."""
    import snowballstemmer  # deferred: Sphinx's own stemmer (its search of a language it has no stemmer for)

    stem = snowballstemmer.stemmer("porter")
    commands, words = set(), set()
    for page in _toc_pages(built):
        text = (built / page).read_text(encoding="utf-8")
        for segment in html_segments(text, page):
            if segment.context == "math":
                commands.update(re.findall(r"\\([A-Za-z]{2,})", segment.text))
        outside = _MATH_ELEMENT.sub(" ", re.sub(r"<(script|style)\b.*?</\1>", " ", text, flags=re.S))
        outside = _MATHJAX.sub(" ", html.unescape(re.sub(r"<[^>]+>", " ", outside)))
        words.update(w.lower() for w in re.findall(r"(?<!\\)\b[A-Za-z]{2,}\b", outside))
    words |= {stem.stemWord(w) for w in words}
    forms = {}
    for name in sorted(commands - words - {w.title() for w in words}):
        for form in (name.lower(), stem.stemWord(name.lower())):
            if form not in words:
                forms.setdefault(form, name)
    return forms


_MATH_ELEMENT = re.compile(r'<(span|div) class="math[^"]*">.*?</\1>', re.S)


def figures_surface(built: pathlib.Path) -> list[Finding]:
    """Every PNG a page of the book shows (the hidden variants' too), by the texts its figure wrote into it."""
    from gyrolab.present.figures import png_texts  # deferred: as above

    segments, unreadable = [], []
    for page in _toc_pages(built):
        text = (built / page).read_text(encoding="utf-8")
        for src in re.findall(r'<img\b[^>]*\bsrc="([^"]+\.png)"', text):
            path = (built / page).parent / html.unescape(src)
            texts = png_texts(path.read_bytes())
            if texts is None:
                unreadable.append(f"{page}: {src}")
                continue
            segments += figure_segments(texts, page, path.name[:12])
    if unreadable:
        raise ValueError(
            f"PNGs without their figure's texts (gyrolab.present.figures.png_of writes them): {unreadable}"
        )
    return judge(segments)


def pdf_surface(pdf: pathlib.Path) -> list[Finding]:
    """The printed book's text (``pdftotext -layout``), sheet by sheet; ``where`` is the part of the book (its
    bookmark), ``at`` the sheet.

    Printed text does not say what was a formula or code: MathJax's ``T_{day}`` prints as «T day», a code span
    ``make pdf`` as «make pdf».  So a Latin word the book's sources show only inside math or code
    (:func:`math_and_code_words`) is not judged an English word here; everything else is judged as on the pages."""
    sys.path.insert(0, str(ROOT / "tests" / "pdf"))
    from pdfcheck import page_texts  # deferred: the PDF tests' own reader
    from pypdf import PdfReader  # deferred: as above

    reader = PdfReader(pdf)
    parts = [
        (reader.get_destination_page_number(item), item.title) for item in reader.outline if not isinstance(item, list)
    ]
    return printed_findings(page_texts(pdf), parts, math_and_code_words())


def printed_findings(
    texts: list[str], parts: list[tuple[int, str]], shown_as_code: Iterable[str] = ()
) -> list[Finding]:
    """The findings of a printed book's sheets (``texts``, one string a sheet), each placed in the part that the
    outline (``parts``: the 0-based sheet a part starts on, its title) says it belongs to; an English word in
    ``shown_as_code`` is not judged (see :func:`pdf_surface`).

    >>> sheets = ["Зміст", "Розділ 1\\n  2 варіантів, make cache"]
    >>> [(f.where, f.at, f.match) for f in printed_findings(sheets, [(1, "Розділ 1")], {"make"})]
    [('PDF: Розділ 1', 'аркуш 2', 'cache'), ('PDF: Розділ 1', 'аркуш 2', '2 варіантів')]
    """
    starts, shown_as_code = sorted(parts), set(shown_as_code)
    segments = []
    for number, text in enumerate(texts):
        part = next((title for start, title in reversed(starts) if start <= number), "титул")
        segments += layout_segments(text, f"PDF: {part}", f"аркуш {number + 1}")
    return [f for f in judge(segments) if not (f.kind == "english" and f.match in shown_as_code)]


def layout_segments(text: str, where: str, at: str = "") -> list[Segment]:
    """A page of ``pdftotext -layout``: the lines of a paragraph kept together (a line with no wide gap continues the
    one above; the lines stay lines, so that a numeral at a line's end is not read with the next line's first word —
    a formula printed by MathJax breaks into lines of its own), a table's row split at its gaps (three spaces or
    more) into cells.

    >>> [s.text for s in layout_segments("  у 1,5 рази\\n  далі\\n\\n  задача     2 варіанти\\n", "PDF")]
    ['у 1,5 рази\\nдалі', 'задача', '2 варіанти']
    """
    segments, paragraph = [], []

    def flush():
        if paragraph:
            segments.append(Segment(where, "\n".join(paragraph), "prose", at))
            paragraph.clear()

    for line in text.split("\n"):
        cells = [c for c in re.split(r" {3,}", line.strip()) if c]
        if not cells:
            flush()
        elif len(cells) == 1:
            paragraph.append(cells[0])
        else:
            flush()
            segments += [Segment(where, c, "prose", at) for c in cells]
    flush()
    return segments


_MATH_WORDS = None


def math_and_code_words(book: pathlib.Path = ROOT / "book") -> frozenset:
    """Latin words the book's sources (its notebooks and index.md) show inside math or code, or glued to a sub- or
    superscript (``T_{day}`` → «T», «day», «Tday»): in printed text they are not words."""
    global _MATH_WORDS
    if _MATH_WORDS is not None:
        return _MATH_WORDS
    import nbformat  # deferred: as above

    segments = markdown_segments((book / "index.md").read_text(encoding="utf-8"), "index.md")
    for path in sorted(book.glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "markdown":
                segments += markdown_segments(cell.source, path.name)
                continue
            for out in cell.get("outputs", []):
                data = out.get("data", {})
                if "text/html" in data:
                    segments += html_segments(data["text/html"], path.name)
                elif "text/markdown" in data:
                    segments += markdown_segments(data["text/markdown"], path.name)
    words = set()
    for s in segments:
        if s.context in ("math", "code"):
            tex = re.sub(r"\\[A-Za-z]+", " ", s.text)
            words.update(re.findall(r"[A-Za-z]+", tex))
            words.update(re.sub(r"[_^{}]", "", w) for w in re.findall(r"[A-Za-z]+(?:[_^]\{?[A-Za-z]+\}?)+", tex))
            words.update(
                re.sub(r"\s", "", w) for w in re.findall(r"(?<![A-Za-z])[A-Za-z](?:\s+[A-Za-z](?![A-Za-z]))+", tex)
            )  # a t → at
        elif _SCRIPT_MARK in s.text:
            words.update(
                w.replace(_SCRIPT_MARK, "") for w in re.findall(f"[A-Za-z]+(?:{_SCRIPT_MARK}[A-Za-z]+)+", s.text)
            )
    _MATH_WORDS = frozenset(words)
    return _MATH_WORDS


# --------------------------------------------------------------------- the list

#: Every surface: its name → (what it needs: None, "book" or "pdf"; the function).
SURFACES: dict[str, tuple[str | None, Callable]] = {
    "notebooks": (None, notebook_surface),
    "cli": (None, cli_surface),
    "teacher-files": (None, teacher_files_surface),
    "self-check": (None, self_check_surface),
    "pages": ("book", pages_surface),
    "search": ("book", search_surface),
    "figures": ("book", figures_surface),
    "pdf": ("pdf", pdf_surface),
}
#: The surfaces that read the built book or the printed PDF.
BUILT = tuple(name for name, (needs, _) in SURFACES.items() if needs)


def run_surface(
    name: str, built_book: pathlib.Path | None = None, built_pdf: pathlib.Path | None = None
) -> list[Finding]:
    """The findings of one surface; a built surface needs its ``built_book`` or ``built_pdf``."""
    if name not in SURFACES:
        raise ValueError(f"unknown surface {name!r}: the surfaces are {', '.join(SURFACES)}")
    needs, function = SURFACES[name]
    if needs == "book":
        if built_book is None:
            raise ValueError(f"surface {name!r} reads the built book: give --built-book _build/html")
        return function(pathlib.Path(built_book))
    if needs == "pdf":
        if built_pdf is None:
            raise ValueError(f"surface {name!r} reads the printed book: give --built-pdf _build/pdf/gyrolab.pdf")
        return function(pathlib.Path(built_pdf))
    return function()
