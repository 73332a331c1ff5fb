"""The students' sheets: one template, rendered to Markdown and to HTML.

A sheet says, for one student: who it is for, and for each task its number and title,
the student's variant, the given data and what to find — never an answer.  What it says
is written once, as blocks (a heading, a paragraph, a list) of spans (:func:`_header` and
:func:`_section` below); :func:`render_markdown` and :func:`render_html` render any blocks, so the two
formats cannot drift apart.  In Markdown the formulas are LaTeX (``$R = 0{,}05\\ \\text{м}$``,
:meth:`gyrolab.core.task.Given.latex`), in HTML Unicode text with the book's symbols and the same numbers
(``R = 0,05 м``): both are written by :mod:`gyrolab.core.notation` — the decimal comma, ·10ⁿ by one rule,
thousands grouped (``n = 40 000 об/хв``), Ukrainian units.  What to find is a list of the quantities' names
under «Шукані величини» (a name is in the nominative: «кінетична енергія …», which «Знайти:» would need in the
accusative).  A student's name and ID are text from the teacher's list: they are escaped in both formats.

A task's section is the same for every student with that variant, so :class:`Sheets`
renders it once per (task, variant): a group of 10,000 costs a few dozen sections and
one header per student.

Examples
--------
>>> from gyrolab.teach.handout.assign import assign_variants
>>> from gyrolab.teach.formats.group import parse_group
>>> a = assign_variants(parse_group("id\\nKV-01\\n"), ["1.3"], seed=1)
>>> print(Sheets(a).markdown(0))  # doctest: +ELLIPSIS
# Індивідуальне завдання
<BLANKLINE>
**ID:** KV-01
Практикум «Основи теорії чутливих елементів систем орієнтації»
<BLANKLINE>
## Задача 1.3. Суцільна куля котиться площиною
<BLANKLINE>
**Варіант:** суцільна куля
<BLANKLINE>
**Дано:**
<BLANKLINE>
- радіус кулі (колеса): $R = ...
...
**Шукані величини:**
<BLANKLINE>
- повний кінетичний момент ...
- кінетична енергія (T, Дж)
>>> print(Sheets(a).html_section(0).splitlines()[2])
<p><b>ID:</b> KV-01<br>Практикум «Основи теорії чутливих елементів систем орієнтації»</p>
"""

from __future__ import annotations

import html as _html
from dataclasses import dataclass

from gyrolab.core.notation.symbols import symbol
from gyrolab.core.notation.tex import plain_text
from gyrolab.core.task import Given, Task
from gyrolab.present.captions import variant_label, variant_value
from gyrolab.teach.formats.documents import COURSE_UK, html_page, markdown_escape, student_fields
from gyrolab.teach.handout.assign import Assignment
from gyrolab.teach.typed.answers import Answer
from gyrolab.teach.typed.key import AnswerKey

__all__ = ["Sheets", "given_quantity", "to_find"]

# --------------------------------------------------------------------- spans and blocks


@dataclass(frozen=True)
class Text:
    """Our own words: as written in Markdown (they may hold inline ``$…$`` LaTeX), ``plain`` escaped in HTML."""

    md: str
    plain: str | None = None

    def markdown(self) -> str:
        return self.md

    def html(self) -> str:
        return _html.escape(self.md if self.plain is None else self.plain)


@dataclass(frozen=True)
class Html:
    """Our own words as Markdown and, apart, as HTML already made safe (a symbol's ``<sub>``)."""

    md: str
    html_text: str

    def markdown(self) -> str:
        return self.md

    def html(self) -> str:
        return self.html_text


@dataclass(frozen=True)
class Name:
    """Text from the teacher's list (a student's name or ID): escaped in both formats."""

    text: str

    def markdown(self) -> str:
        return markdown_escape(self.text)

    def html(self) -> str:
        return _html.escape(self.text)


@dataclass(frozen=True)
class Bold:
    text: str

    def markdown(self) -> str:
        return f"**{self.text}**"

    def html(self) -> str:
        return f"<b>{_html.escape(self.text)}</b>"


@dataclass(frozen=True)
class Break:
    """A line break inside a paragraph."""

    def markdown(self) -> str:
        return "  \n"

    def html(self) -> str:
        return "<br>"


# A block: ("h1" | "h2" | "p", spans) or ("ul", [spans, ...]).


def render_markdown(blocks) -> str:
    """Blocks as Markdown: each block a paragraph, a list item per line."""
    out = []
    for kind, content in blocks:
        if kind == "ul":
            out.append("\n".join("- " + "".join(s.markdown() for s in item) for item in content))
        else:
            prefix = {"h1": "# ", "h2": "## ", "p": ""}[kind]
            out.append(prefix + "".join(s.markdown() for s in content))
    return "\n\n".join(out)


def render_html(blocks) -> str:
    """Blocks as HTML elements, one per line."""
    out = []
    for kind, content in blocks:
        if kind == "ul":
            out.append(
                "<ul>" + "".join("<li>" + "".join(s.html() for s in item) + "</li>" for item in content) + "</ul>"
            )
        else:
            out.append(f"<{kind}>" + "".join(s.html() for s in content) + f"</{kind}>")
    return "\n".join(out)


# --------------------------------------------------------------------- the sheet's words


def given_quantity(g: Given) -> str:
    """A given datum's value with its unit, as the worked solution writes it
    (:meth:`~gyrolab.core.task.Given.value_text`: the digits its table prints, never four forced ones), the decimal
    comma, ·10ⁿ, thousands grouped, a no-break space before the Ukrainian unit (none before an angle's sign):
    ``6,6738·10⁻¹¹\xa0м³·кг⁻¹·с⁻²``.

    >>> from gyrolab.core.units import Q_
    >>> (
    ...     given_quantity(Given("n", "частота обертання", Q_(40000, "rpm"))),
    ...     given_quantity(Given("phi", "широта", Q_(90, "deg"))),
    ... )
    ('40\xa0000\xa0об/хв', '90°')
    """
    return g.value_text()


def given_text(g: Given) -> str:
    """A given datum as plain text: the book's symbol (:func:`gyrolab.core.notation.symbols.symbol`) and
    :func:`given_quantity`: ``γ = 6,674·10⁻¹¹ м³·кг⁻¹·с⁻²``.

    >>> from gyrolab.core.units import Q_
    >>> given_text(
    ...     Given("gamma", "гравітаційна стала", Q_(6.6738e-11, "m^3/(kg*s^2)"), digits=5)
    ... )  # as its table prints it
    'γ = 6,6738·10⁻¹¹\xa0м³·кг⁻¹·с⁻²'
    """
    return f"{symbol(g.symbol).text} = {given_quantity(g)}"


def given_html(g: Given) -> str:
    """:func:`given_text` as HTML: the symbol's subscripts as ``<sub>``, the rest escaped.

    >>> from gyrolab.core.units import Q_
    >>> given_html(Given("J_e", "екваторіальний момент інерції", Q_(3e-4, "kg*m^2")))
    'J<sub>e</sub> = 3·10⁻⁴\xa0кг·м²'
    """
    return f"{symbol(g.symbol).html} = {_html.escape(given_quantity(g))}"


def to_find(task: Task, answers: list[Answer]) -> list[str]:
    """What a sheet lists under «Шукані величини»: the numbers, and the words the book prints, by their captions
    with the task's own unit (``Дж``, not the printed column's ``10²⁹ кг·м²/с²``)."""
    return [a.caption for a in answers if a.kind == "number" or (a.kind == "text" and a.printed is not None)]


# --------------------------------------------------------------------- the template


def _header(name: str, sid: str) -> list:
    spans: list = []
    for field, value in student_fields(name, sid):
        spans += [Bold(f"{field}:"), Text(" "), Name(value), Break()]
    return [
        ("h1", [Text("Індивідуальне завдання")]),
        ("p", spans + [Text(f"Практикум «{COURSE_UK}»")]),
    ]


def _section(task: Task, variant: str, key: AnswerKey) -> list:
    solution, answers = key.solution(task, variant), key.answers(task, variant)
    blocks = [
        ("h2", [Text(f"Задача {task.id}. {task.title_uk}")]),
        ("p", [Bold("Варіант:"), Text(" " + variant_value(variant, variant_label(task, variant)))]),
    ]
    if solution.given:
        blocks.append(("p", [Bold("Дано:")]))
        blocks.append(
            (
                "ul",
                [
                    [
                        Text(g.description_uk, plain_text(g.description_uk)),
                        Text(": "),
                        Html(f"${g.latex()}$", given_html(g)),
                    ]
                    for g in solution.given
                ],
            )
        )
    else:
        blocks.append(("p", [Bold("Дано:"), Text(" умова й таблиця варіантів задачі в практикумі.")]))
    find = to_find(task, answers)
    if find:
        blocks.append(("p", [Bold("Шукані величини:")]))
        blocks.append(("ul", [[Name(caption)] for caption in find]))
    return blocks


class Sheets:
    """The sheets of an assignment; each task's section is rendered once per variant and format.

    Parameters
    ----------
    assignment : Assignment
    key : AnswerKey, optional
        Shared with the answer key, so that each variant is solved once for both.
    """

    def __init__(self, assignment: Assignment, key: AnswerKey | None = None):
        self.assignment = assignment
        self.key = key or AnswerKey(tasks=assignment.tasks)
        self._sections: dict[tuple[str, str], tuple[str, str]] = {}

    def _rendered(self, task: Task, variant: str) -> tuple[str, str]:
        key = (task.id, variant)
        if key not in self._sections:
            blocks = _section(task, variant, self.key)
            self._sections[key] = (render_markdown(blocks), render_html(blocks))
        return self._sections[key]

    def markdown(self, student: int) -> str:
        """The sheet of student number ``student`` (0-based) in Markdown, formulas in LaTeX."""
        s = self.assignment.students[student]
        parts = [render_markdown(_header(s.name, s.id))]
        parts += [self._rendered(task, variant)[0] for task, variant in self.assignment.pairs(student)]
        return "\n\n".join(parts) + "\n"

    def html_section(self, student: int) -> str:
        """The sheet as an HTML ``<section>`` (a printed page of :meth:`all_html`)."""
        s = self.assignment.students[student]
        parts = ['<section class="sheet">', render_html(_header(s.name, s.id))]
        parts += [self._rendered(task, variant)[1] for task, variant in self.assignment.pairs(student)]
        parts.append("</section>")
        return "\n".join(parts)

    def html(self, student: int, section: str | None = None) -> str:
        """The sheet as a standalone HTML page (around ``section``, if :meth:`html_section` is at hand)."""
        section = self.html_section(student) if section is None else section
        return html_page(f"Завдання: {self.assignment.students[student].label}", section)


def sheet_markdown(assignment: Assignment, student: int, key: AnswerKey | None = None) -> str:
    """The sheet of student number ``student`` (0-based) in Markdown (see :class:`Sheets`)."""
    return Sheets(assignment, key).markdown(student)


def sheet_html(assignment: Assignment, student: int, key: AnswerKey | None = None) -> str:
    """The sheet of student number ``student`` (0-based) as a standalone HTML page (plain-text formulas)."""
    return Sheets(assignment, key).html(student)
