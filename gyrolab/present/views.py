"""Views for the notebooks and the CLI: worked solutions, answer-comparison tables, formula lists.

Objects here have a rich representation (Markdown with LaTeX, or HTML) for
Jupyter and the built book, and a plain-text one that nbval compares and the
command line prints (:mod:`gyrolab.present.base`).  :func:`gyrolab.present.rendering.view` shows one of them (or a
figure) for a variant of a task, and keeps what the book's own tasks show on disk.

Everything is written by the notation of :mod:`gyrolab.core.notation`, in the rich representation and in the plain
text alike (``solve`` prints the latter to a teacher): the book's symbols (the table of symbols), formulas as
mathematics (never Python's ``*`` and ``**``), the decimal comma (``{,}`` inside a formula), powers of ten as ·10ⁿ,
a printed column's scale folded into the number, the quantity's own named unit (``Дж``, not the printed column's
``кг·м²/с²``), the given data with the digits the task gives them, nouns agreeing with their numerals.

Examples
--------
>>> from gyrolab import get_task
>>> view = SolutionView(get_task("1.3"), get_task("1.3").solve("solid_ball"))
>>> print(repr(view).splitlines()[0])
Задача 1.3 — суцільна куля
>>> table = ComparisonTable(get_task("1.3"))
>>> print(repr(table))
Задача 1.3: порівняння з відповідями практикуму
варіант        величина  практикум         наше              висновок
суцільна куля  KC        2·10⁻³ кг·м²/с  2·10⁻³ кг·м²/с  збігається
суцільна куля  T         7·10⁻² Дж         7·10⁻² Дж         збігається
"""

from __future__ import annotations

import re

from gyrolab.core.check import Comparison, compare_solution, compare_task, verify_task
from gyrolab.core.formula import Formula
from gyrolab.core.notation.expressions import expression_text, single_brackets
from gyrolab.core.notation.numbers import (
    quantity_text,
    reader_number,
    reader_quantity,
    reader_text,
    reader_unit,
    significant,
    split_scale,
)
from gyrolab.core.notation.symbols import symbol, symbol_latex
from gyrolab.core.notation.tex import html_text, plain_text, superscript
from gyrolab.core.notation.units import unit_text
from gyrolab.core.notation.words import agreeing, capitalized, counted
from gyrolab.core.printed import PrintedChange, PrintedNumber, parse_answer
from gyrolab.core.task import Given, Solution, Step, Task
from gyrolab.present.base import HtmlView, MarkdownView, markdown_table, text_table
from gyrolab.present.captions import result_symbol, variant_label, variant_title, variant_value
from gyrolab.present.html import Markup, cell, escape, row, table

__all__ = [
    "SolutionView",
    "ComparisonTable",
    "FormulaList",
    "ResultsTable",
    "DefinitionComparison",
    "printed_unit_text",
    "STATUS_UK",
    "ANSWERS_WORDS",
    "answers_words",
    "erratum_anchor",
    "answer_text",
    "column_unit",
]

#: Ukrainian names of the checker's statuses.
STATUS_UK = {
    "agrees": "збігається",
    "erratum": "помилка практикуму",
    "MISMATCH": "НЕ ЗБІГАЄТЬСЯ",
    "STALE ERRATUM": "ЗАСТАРІЛИЙ ЗАПИС ПОМИЛКИ",
}


#: How a page names a task's answer table, by who wrote it (:attr:`~gyrolab.core.task.AnswerTable.source`): its
#: column beside ours, a comparison's title, one answer's, and the noun counted in a table's caption.  Our own tasks
#: (chapter 5) are compared with the table of answers we keep, never called the practicum's.
ANSWERS_WORDS = {
    "practicum": {
        "column": "практикум",
        "title": "порівняння з відповідями практикуму",
        "one": "Порівняння з відповіддю практикуму",
        "counted": "надрукована відповідь",
    },
    "gyrolab": {
        "column": "таблиця",
        "title": "порівняння з таблицею відповідей розділу",
        "one": "Порівняння з відповіддю з таблиці розділу",
        "counted": "записана відповідь",
    },
}


def answers_words(task: Task) -> dict:
    """:data:`ANSWERS_WORDS` for the task's answer table (the practicum's when it has none).

    >>> from gyrolab.course.registry import get_task
    >>> answers_words(get_task("1.1"))["column"], answers_words(get_task("5.4"))["column"]
    ('практикум', 'таблиця')
    """
    return ANSWERS_WORDS[task.answers.source if task.answers is not None else "practicum"]


def printed_unit_text(unit: str) -> str:
    """A printed column unit in the book's style: ``"1e37 kg*m^2"`` → ``"10³⁷ кг·м²"``.

    >>> printed_unit_text("1e37 kg*m^2"), printed_unit_text("min"), printed_unit_text("1e-4 N")
    ('10³⁷ кг·м²', 'хв', '10⁻⁴ Н')
    """
    if not unit:
        return ""
    scale, base = split_scale(unit)
    return f"10{superscript(scale)} {unit_text(base)}" if scale else unit_text(base)


def answer_text(c: Comparison, quantity_unit: str = "", *, unit: bool = True, which: str = "ours") -> str:
    """Our answer (``which="ours"``) or the printed one (``"printed"``) of a comparison as a reader writes it: a number
    with the column's scale folded in and, with ``unit``, the quantity's own unit (``4,932·10²³ Дж``); a word or a
    change («Зменшиться в 2 рази») as it is.

    >>> from gyrolab import get_task
    >>> from gyrolab.core.check import compare_solution
    >>> c = {c.quantity: c for c in compare_solution(get_task("1.1"), get_task("1.1").solve("mercury"))}["T"]
    >>> answer_text(c, "J"), answer_text(c, "J", which="printed", unit=False)
    ('4,932·10²³\xa0Дж', '9,865·10²³')
    """
    if which not in ("ours", "printed"):
        raise ValueError(f"which must be 'ours' or 'printed', got {which!r}")
    text = c.ours_text if which == "ours" else c.printed.text
    if not isinstance(c.printed, PrintedNumber):
        return text
    if unit:
        written = reader_quantity(text, c.unit, quantity_unit)
        return re.sub("\u00a0(?=[°′″])", "", written)  # an angle's sign follows its number: 1,31″
    return reader_number(text, split_scale(c.unit)[0])


def column_unit(c: Comparison, quantity_unit: str = "") -> str:
    """The unit of a column of printed answers with its scale folded into the numbers:
    ``Дж`` for ``1e29 kg*m^2/s^2``."""
    return (
        reader_unit(split_scale(c.unit)[1], quantity_unit)
        if isinstance(c.printed, PrintedNumber)
        else printed_unit_text(c.unit)
    )


def given_latex(g: Given) -> str:
    r"""A given datum in LaTeX as a reader writes it, with the digits its task gives:
    ``M = 3{,}300 \cdot 10^{23}\ \text{кг}``."""
    return g.latex()


def formula_latex(f: Formula) -> str:
    """``symbol = expr`` of a formula in LaTeX, as the book writes it (its symbols, tg, decimal commas)."""
    return f.latex()


def formula_text(f: Formula) -> str:
    """``symbol = expr`` of a formula as Unicode mathematics: ``ωSh = √(gₚₗ/Rₚₗ)``, never Python's syntax.

    >>> from gyrolab.course.chapter4 import formulas
    >>> formula_text(formulas.magnus_drift)
    'α̇ = −J₁a² tg β*/(2H cos β*)'
    """
    lhs = plain_text(f"${f.lhs_latex}$") if f.lhs_latex else symbol(f.symbol).text
    return f"{lhs} = {single_brackets(expression_text(f.expr))}"


#: How a formula's note reads after the place the book has it.
_NOTES = {"виправлено": ", виправлено", "як надруковано": ", як надруковано", "точно": "*"}


def reference_text(f: Formula) -> str:
    """Where the book has a formula, as a reader reads it in parentheses: an equation by its number, ``(4.2*)``; a
    section, ``(п. 1.3.4, виправлено)``; a task, ``(задача 1.1, пункт е)``; ``""`` for none.

    >>> from gyrolab.core.formula import Formula
    >>> [
    ...     reference_text(Formula("x", 1, "", **where))
    ...     for where in (
    ...         {"number": "4.2", "note": "точно"},
    ...         {"section": "1.3.4", "note": "виправлено"},
    ...         {"task": "1.1 е)"},
    ...         {"task": "2.15*"},
    ...         {},
    ...     )
    ... ]
    ['(4.2*)', '(п. 1.3.4, виправлено)', '(задача 1.1, пункт е)', '(задача 2.15*)', '']
    """
    if f.number:
        return f"({f.number}{'*' if f.note == 'точно' else ''})"
    note = _NOTES.get(f.note, "")
    if f.task:
        number, _, part = f.task.partition(" ")
        return f"(задача {number}{', пункт ' + part.rstrip(')') if part else ''}{note})"
    if f.section:
        return f"(п. {f.section}{note})"
    return ""


def step_latex(step: Step, written: dict | None = None) -> str:
    r"""A step of a worked solution in LaTeX: formula = substitution = result, every number as a reader writes it.

    The substitution shows each value in the unit the solution writes it in where that is coherent SI (N·m·s, rad/s),
    else in SI, so that its arithmetic can be followed by hand (:meth:`~gyrolab.core.task.Step.latex`); ``written``
    is :meth:`~gyrolab.core.task.Solution.written`.

    >>> from gyrolab import get_task
    >>> solution = get_task("2.12").solve("1")
    >>> print(step_latex(solution.steps[4], solution.written()))  # doctest: +NORMALIZE_WHITESPACE
    M_{e}\Delta{}t = \Delta{}t F l = \left(1 \cdot 10^{-3}\ \text{с}\right) \left(2 \cdot 10^{-5}\ \text{Н}\right)
    \left(0{,}05\ \text{м}\right)
    = 1{,}000 \cdot 10^{-9}\ \text{Н}\cdot\text{м}\cdot\text{с}
    """
    return step.latex(written)


def erratum_anchor(erratum_id: str) -> str:
    """HTML id of an erratum on the errata page."""
    return "erratum-" + re.sub(r"[^a-z0-9]+", "-", erratum_id.lower()).strip("-")


def _variant_label(task: Task, variant: str) -> str:
    """A variant in a table's «варіант» column: «7», «2 (Місяць, n = 30 000 об/хв)», «суцільна куля»."""
    return variant_value(variant, variant_label(task, variant))


def _is_change(text: str) -> bool:
    """Whether a qualitative result is a change in words («Зменшиться в 2 рази», «Не зміниться»)."""
    return text == "Не зміниться" or isinstance(parse_answer(text), PrintedChange)


class SolutionView(MarkdownView):
    """A worked solution: given data, steps (formula = substitution = result), conclusions, results vs the book."""

    def __init__(self, task: Task, solution: Solution):
        self.task = task
        self.solution = solution
        self.comparisons = {c.quantity: c for c in compare_solution(task, solution)}

    #: Captions of qualitative results that are not quantities of the task; ``""``: the result is a sentence of its own.
    LABEL_CAPTIONS = {
        "observed": "",
        "motion": "вид руху корабля",
        "direction": "напрям моменту",
        "exact": "",
        "planet": "",
        "vertical": "вертикальна вісь",
    }
    #: A check a symbolic task reports as «так»/«ні», as the sentence it says either way.
    CHECKS = {
        "methods_agree": ("обидва способи дають ту саму матрицю", "СПОСОБИ ДАЮТЬ РІЗНІ МАТРИЦІ"),
        "orthogonal": ("матриця ортогональна", "МАТРИЦЯ НЕ ОРТОГОНАЛЬНА"),
        "parts_add_up": (
            "три частини прискорення в сумі дають повне",
            "ТРИ ЧАСТИНИ ПРИСКОРЕННЯ НЕ ДАЮТЬ У СУМІ ПОВНОГО",
        ),
        "agree": ("усі способи дають ті самі рівняння", "СПОСОБИ ДАЮТЬ РІЗНІ РІВНЯННЯ"),
    }
    #: The situation a qualitative task asks about: shown before the solution, not among the conclusions.
    SCENARIO = "scenario"

    def _label_caption(self, key: str) -> str:
        for q in self.task.quantities:
            if q.name == key:
                return q.label_uk
        return self.LABEL_CAPTIONS.get(key, key)

    def _conclusions(self) -> list[str]:
        """The qualitative results as sentences: «Вид руху корабля: хитавиця», «Менша частота ω₁ зменшиться в 2 рази —
        ω₁ = mgl/H обернено пропорційна H.»"""
        labels = {k: v for k, v in self.solution.labels.items() if k != self.SCENARIO}
        out = []
        for key, text in labels.items():
            if key.endswith("_reason") and key[: -len("_reason")] in labels:
                continue  # said with its result
            caption = self._label_caption(key)
            reason = labels.get(f"{key}_reason", "")
            if key in self.CHECKS and text in ("так", "ні"):
                out.append(capitalized(self.CHECKS[key][text == "ні"]) + ".")
                continue
            if _is_change(text):
                line = f"{capitalized(caption)} {text[:1].lower()}{text[1:]}"
                line += f" — {reason}" if reason else "."
            else:
                value = plain_text(f"${text}$") if key == "vertical" else text  # an axis by its TeX name (x_c)
                line = f"{capitalized(caption)}: {value}" if caption else capitalized(text)
            out.append(line)
        return out

    def title(self) -> str:
        return f"Задача {self.task.id} — {variant_title(self.task, self.solution.variant)}"

    def _step_caption(self, step: Step) -> str:
        reference = reference_text(step.formula)
        return f"{step.formula.description_uk} {reference}".strip() if reference else step.formula.description_uk

    def _markdown(self) -> str:
        s = self.solution
        lines = [self.heading(), ""]
        if self.SCENARIO in s.labels:
            lines += [f"*Що змінюється:* {s.labels[self.SCENARIO]}.", ""]
        if s.given:
            lines += ["*Дано:*", ""]
            lines += [f"- {g.description_uk}: ${g.latex()}$" for g in s.given]
            lines.append("")
        written = s.written()
        if s.steps:
            lines += ["*Розв’язання:*", ""]
        for step in s.steps:
            lines += [f"{capitalized(self._step_caption(step))}:", "", f"$$ {step_latex(step, written)} $$", ""]
        conclusions = self._conclusions()
        if conclusions:
            lines += ["*Висновки:*", ""]
            lines += [f"- {c}" for c in conclusions]
            lines.append("")
        if self.comparisons:
            rows = [
                [q.label_uk, answer_text(c, q.unit), answer_text(c, q.unit, which="printed"), _status_md(c)]
                for q in self.task.quantities
                if (c := self.comparisons.get(q.name)) is not None
            ]
            words = answers_words(self.task)
            lines += [
                f"*{words['one']}:*",
                "",
                markdown_table(["величина", "наше", words["column"], "висновок"], rows),
            ]
        return "\n".join(lines)

    def _text(self) -> str:
        s = self.solution
        lines = [self.title()]
        if self.SCENARIO in s.labels:
            lines.append(f"Що змінюється: {plain_text(s.labels[self.SCENARIO])}.")
        if s.given:
            lines.append("Дано:")
            lines += [f"  {plain_text(g.description_uk)}: {g.text()}" for g in s.given]
        if s.steps:
            lines.append("Розв’язання:")
        for step in s.steps:
            result = quantity_text(step.result, step.display_unit)
            caption = capitalized(plain_text(self._step_caption(step)))
            numerical = step.numerical_value_formula()  # Ω = πn/30, not «Ω = n»
            formula = (
                f"{symbol(step.formula.symbol).text} = {expression_text(numerical)}"
                if numerical is not None
                else formula_text(step.formula)
            )
            shown = formula if not step.formula.parameters else f"{formula} = {result}"  # a number once
            lines.append(f"  {caption}{' —' if ':' in caption else ':'} {shown}")  # one colon a line
        conclusions = self._conclusions()
        if conclusions:
            lines.append("Висновки:")
            lines += [f"  {plain_text(c)}" for c in conclusions]
        for q in self.task.quantities:
            c = self.comparisons.get(q.name)
            if c is not None:
                symbol_tex = result_symbol(s, q.name)  # the answer by its symbol (ϑₘ), not its internal name (theta_m)
                name = plain_text(f"${symbol_tex}$") if symbol_tex else plain_text(q.label_uk)
                lines.append(
                    f"  {name}: наше {answer_text(c, q.unit)}, {answers_words(self.task)['column']} "
                    f"{answer_text(c, q.unit, which='printed')} — {_status_text(c)}"
                )
        return "\n".join(lines)


def _status_md(c: Comparison) -> str:
    text = STATUS_UK[c.status]
    if c.erratum is not None:
        return f'<a href="errata.html#{erratum_anchor(c.erratum.id)}">{text}: {escape(c.erratum.cause)}</a>'
    return text


def _status_text(c: Comparison) -> str:
    return f"{STATUS_UK[c.status]}: {c.erratum.cause}" if c.erratum is not None else STATUS_UK[c.status]


def comparison_summary(rows, counted_as: str = "надрукована відповідь") -> str:
    """How many printed answers there are and how many agree with ours, in words that agree with the numbers:
    «54 надруковані відповіді, 42 збігаються з нашими, 12 помилок практикуму», «… жодна не збігається …» — a list of
    counts, each agreeing with its number (never «12 — помилок практикуму»).  ``counted_as`` is the noun counted
    (:data:`ANSWERS_WORDS`: «записана відповідь» for our own tasks' table).

    >>> comparison_summary(["agrees"] * 21 + ["erratum"]), comparison_summary(["erratum"] * 2)
    ('22 надруковані відповіді, 21 збігається з нашими, 1 помилка практикуму', '2 надруковані відповіді, жодна не
    збігається з нашими, 2 помилки практикуму')
    >>> comparison_summary(["agrees"] * 42 + ["erratum"] * 12)
    '54 надруковані відповіді, 42 збігаються з нашими, 12 помилок практикуму'
    >>> comparison_summary(["agrees"] * 18, "записана відповідь")
    '18 записаних відповідей, 18 збігаються з нашими'
    """
    statuses = [getattr(r, "status", r) for r in rows]
    errata = sum(status == "erratum" for status in statuses)
    agree = sum(status == "agrees" for status in statuses)
    agreeing_part = f"{agree} {agreeing(agree, 'збігається')}" if agree else "жодна не збігається"
    out = f"{counted(len(statuses), counted_as)}, {agreeing_part} з нашими"
    return out + (f", {counted(errata, 'помилка практикуму')}" if errata else "")


class ComparisonTable(HtmlView):
    """Every variant of a task beside the book's printed answers; raises if a mismatch is unexplained.

    Parameters
    ----------
    task : Task
    strict : bool
        When true (the default), construction runs the checker and raises
        :class:`~gyrolab.core.check.AnswerMismatch` on an unexplained mismatch or a stale erratum.
    """

    def __init__(self, task: Task, strict: bool = True):
        self.task = task
        self.rows = verify_task(task) if strict else compare_task(task)

    def title(self) -> str:
        return f"Задача {self.task.id}: {answers_words(self.task)['title']}"

    def _columns(self):
        return ["варіант", "величина", answers_words(self.task)["column"], "наше", "висновок"]

    def _quantity_unit(self, name: str) -> str:
        return next((q.unit for q in self.task.quantities if q.name == name), "")

    def _symbols(self) -> dict:
        """Each compared quantity's symbol in TeX (the left-hand side of the formula that gives it), or ``""``."""
        first = self.task.solve(self.task.variants[0])
        return {q: result_symbol(first, q) for q in dict.fromkeys(c.quantity for c in self.rows)}

    def _cells(self, c: Comparison, symbols: dict):
        unit = self._quantity_unit(c.quantity)
        label = next((q.label_uk for q in self.task.quantities if q.name == c.quantity), c.quantity)
        name = plain_text(f"${symbols[c.quantity]}$") if symbols.get(c.quantity) else plain_text(label)
        return [
            _variant_label(self.task, c.variant),
            name,
            answer_text(c, unit, which="printed"),
            answer_text(c, unit),
            STATUS_UK[c.status],
        ]

    def _text(self) -> str:
        symbols = self._symbols()
        return f"{self.title()}\n" + text_table([self._columns()] + [self._cells(c, symbols) for c in self.rows])

    def _ours_cell(self, c: Comparison, unit: str):
        """Our answer's cell: agreeing, an erratum (bold, †, a link to it on the errata page), or not agreeing."""
        ours = escape(answer_text(c, unit, unit=False))
        if c.status == "erratum":
            ours = (
                f'<a href="errata.html#{erratum_anchor(c.erratum.id)}" title="{escape(c.erratum.cause)}">'
                f"<b>{ours}</b>&nbsp;†</a>"
            )
        elif c.status != "agrees":
            ours = f"<b>{ours} ({STATUS_UK[c.status]})</b>"
        return cell(
            Markup(ours), class_={"agrees": "gl-agree", "erratum": "gl-erratum"}.get(c.status, "gl-bad"), quote="'"
        )

    def _html(self) -> str:
        units = {c.quantity: column_unit(c, self._quantity_unit(c.quantity)) for c in self.rows}
        names = {q.name: q.label_uk for q in self.task.quantities}
        variants = list(dict.fromkeys(c.variant for c in self.rows))
        quantities = list(dict.fromkeys(c.quantity for c in self.rows))
        by = {(c.variant, c.quantity): c for c in self.rows}
        # the quantity by its words and its typeset symbol, never by its internal name (theta_m)
        symbols = {q: html_text(f"${tex}$") if tex else "" for q, tex in self._symbols().items()}
        head = [cell("варіант", header=True, rowspan=2)] + [
            cell(
                Markup(
                    f"{html_text(names[q])}<br><small>{', '.join(filter(None, (symbols[q], escape(units[q]))))}</small>"
                ),
                header=True,
                colspan=2,
            )
            for q in quantities
        ]
        sub = [answers_words(self.task)["column"], "наше"] * len(quantities)
        body = []
        for v in variants:
            cells = [cell(_variant_label(self.task, v), header=True)]
            for q in quantities:
                c = by.get((v, q))
                if c is None:
                    cells += ["", ""]
                    continue
                unit = self._quantity_unit(q)
                cells += [answer_text(c, unit, unit=False, which="printed"), self._ours_cell(c, unit)]
            body.append(row(cells))
        n_err = sum(c.status == "erratum" for c in self.rows)
        caption = f"Задача {self.task.id}: {comparison_summary(self.rows, answers_words(self.task)['counted'])}" + (
            " (†, посилання на сторінку помилок)" if n_err else ""
        )
        return table([], body, caption=caption, class_="gl-compare", quote='"', header_rows=[head, sub])


class FormulaList(MarkdownView):
    """Formulas of the book as a list: number, what it gives, the relation, its unit and when it holds.

    >>> from gyrolab.course.chapter4 import formulas
    >>> print(repr(FormulaList([formulas.schuler_frequency])))
    (4.21) частота Шулера: ωSh = √(gₚₗ/Rₚₗ), рад/с
    """

    def __init__(self, formulas, title: str = ""):
        self.formulas = tuple(formulas)
        self._title = title

    def title(self) -> str:
        return self._title

    def _markdown(self) -> str:
        lines = [self.heading(), ""] if self.title() else []
        for f in self.formulas:
            unit = unit_text(f.unit)
            cond = f" *Умова:* {f.condition_uk}." if f.condition_uk else ""
            where = f"{reference_text(f)} " if reference_text(f) else ""
            lines.append(
                f"- {where}{f.description_uk}: $\\displaystyle {formula_latex(f)}$"
                + (f", {unit}" if unit else "")
                + f".{cond}"
            )
        return "\n".join(lines)

    def _text(self) -> str:
        lines = []
        for f in self.formulas:
            unit = unit_text(f.unit)
            where = f"{reference_text(f)} " if reference_text(f) else ""
            lines.append(f"{where}{plain_text(f.description_uk)}: {formula_text(f)}" + (f", {unit}" if unit else ""))
        return "\n".join(lines)


class DefinitionComparison(MarkdownView):
    """Formulas of section 1.1 beside the sums over a body's points that define the quantities
    (:func:`gyrolab.mechanics.points.compare_with_definitions`): a table in the reader's notation.

    >>> import numpy as np
    >>> view = DefinitionComparison([("Q (1.1)", np.array([2.9, 0.25, -0.1]), np.array([2.9, 0.25, -0.1]))])
    >>> print(repr(view))
    Q (1.1): за формулою (2,9; 0,25; −0,1), сумою за точками (2,9; 0,25; −0,1)
    """

    def __init__(self, rows):
        self.rows = [(name, [float(x) for x in a], [float(x) for x in b]) for name, a, b in rows]

    @staticmethod
    def _symbol(name: str) -> tuple[str, str]:
        """«K_O (1.4)» as its symbol (TeX, text) and the equation's reference."""
        quantity, _, reference = name.partition(" ")
        return symbol_latex(quantity), f"{symbol(quantity).text} {reference}".strip()

    @staticmethod
    def _vector(values) -> str:
        """A vector's components (or one number), as a reader writes them: «(2,9; 0,25; −0,1)», «2,2425»."""
        numbers = [reader_number(significant(x, 6, trim=True)) for x in values]
        return numbers[0] if len(numbers) == 1 else f"({'; '.join(numbers)})"

    def _markdown(self) -> str:
        rows = [
            [f"${self._symbol(name)[0]}$ {name.partition(' ')[2]}", self._vector(a), self._vector(b)]
            for name, a, b in self.rows
        ]
        return markdown_table(["величина", "за формулою", "сумою за точками"], rows)

    def _text(self) -> str:
        return "\n".join(
            f"{self._symbol(name)[1]}: за формулою {self._vector(a)}, сумою за точками {self._vector(b)}"
            for name, a, b in self.rows
        )


class ResultsTable(HtmlView):
    """Every variant of a task with our results (for tasks whose answers the book does not print).

    ``columns`` maps a result name to its display unit (default: every quantity of the task in its unit).
    """

    def __init__(self, task: Task, columns: dict | None = None, digits: int = 4):
        self.task = task
        self.columns = columns or {q.name: q.unit for q in task.quantities}
        self.digits = digits
        self.rows = [(v, task.solve(v)) for v in task.variants]

    def title(self) -> str:
        return f"Задача {self.task.id}: усі варіанти"

    def _cell(self, solution, name: str) -> str:
        value = solution.result(name)
        if isinstance(value, str):
            return value
        return reader_text(value.to(self.columns[name]).magnitude, f".{self.digits}g")

    def _header(self) -> list[str]:
        labels = {q.name: plain_text(q.label_uk) for q in self.task.quantities}
        return [
            f"{labels.get(n, n)}, {unit_text(u)}" if unit_text(u) else labels.get(n, n) for n, u in self.columns.items()
        ]

    def _text(self) -> str:
        lines = [f"Задача {self.task.id}: " + " | ".join(["варіант", *self._header()])]
        for v, s in self.rows:
            lines.append(" | ".join([_variant_label(self.task, v), *(self._cell(s, n) for n in self.columns)]))
        return "\n".join(lines)

    def _html(self) -> str:
        body = [
            [cell(_variant_label(self.task, v), header=True), *(self._cell(s, n) for n in self.columns)]
            for v, s in self.rows
        ]
        return table(["варіант", *self._header()], body, caption=self.title(), class_="gl-compare", quote='"')
