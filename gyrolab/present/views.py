"""Views for the notebooks and the CLI: worked solutions, answer-comparison tables, formula lists.

Objects here have a rich representation (Markdown with LaTeX, or HTML) for
Jupyter and the built book, and a plain-text one that nbval compares and the
command line prints.  :func:`view` shows one of them (or a figure) for a variant of a
task, and keeps what the book's own tasks show on disk.

Every number is written as a Ukrainian reader writes it (:mod:`gyrolab.core.notation.numbers`), in the rich
representation and in the plain text alike (``solve`` prints the latter to a teacher): the decimal comma
(``{,}`` inside a formula), powers of ten as ·10ⁿ, a printed column's scale folded into the number, and the
quantity's own named unit (``Дж``, not the printed column's ``кг·м²·с⁻²``).

Examples
--------
>>> from gyrolab import get_task
>>> view = SolutionView(get_task("1.3"), get_task("1.3").solve("solid_ball"))
>>> print(repr(view).splitlines()[0])
Задача 1.3 — суцільна куля
>>> table = ComparisonTable(get_task("1.3"))
>>> print(repr(table))
Задача 1.3: порівняння з відповідями практикуму
варіант        величина  практикум         наше              стан
суцільна куля  K_C       2·10⁻³ кг·м²·с⁻¹  2·10⁻³ кг·м²·с⁻¹  збігається
суцільна куля  T         7·10⁻² Дж         7·10⁻² Дж         збігається
"""
from __future__ import annotations

import html
import re

import sympy as sp
from IPython.core.formatters import format_display_data
from matplotlib.figure import Figure

from gyrolab.core.cache import disk_cached, is_simple_key
from gyrolab.core.check import Comparison, compare_solution, compare_task, verify_task
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.task import Given, Solution, Step, Task
from gyrolab.core.notation.units import unit_latex, unit_text
from gyrolab.course.registry import get_task, is_book_task
from gyrolab.core.notation.tex import html_text, plain_text
from gyrolab.present.captions import result_symbol
from gyrolab.present.figures import bundle_metadata, figure_style, image_of_png, name_of, png_of, resolve
from gyrolab.core.notation.numbers import (latex_decimals, reader_number, reader_quantity, reader_quantity_latex, reader_text, reader_unit,
                                     si_quantity, split_scale)

__all__ = ["SolutionView", "ComparisonTable", "FormulaList", "ResultsTable", "View", "Rendering", "view", "bundle_of",
           "printed_unit_text", "STATUS_UK", "erratum_anchor", "given_latex", "step_latex", "formula_latex", "answer_text", "column_unit"]

#: Ukrainian names of the checker's statuses.
STATUS_UK = {
    "agrees": "збігається",
    "erratum": "помилка практикуму",
    "MISMATCH": "НЕ ЗБІГАЄТЬСЯ",
    "STALE ERRATUM": "ЗАСТАРІЛИЙ ЗАПИС ПОМИЛКИ",
}

_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def printed_unit_text(unit: str) -> str:
    """A printed column unit in the book's style: ``"1e37 kg*m^2"`` → ``"10³⁷ кг·м²"``.

    >>> printed_unit_text("1e37 kg*m^2"), printed_unit_text("min")
    ('10³⁷ кг·м²', 'хв')
    """
    if not unit:
        return ""
    m = re.match(r"^\s*1e(?P<exp>[-+]?\d+)\s+(?P<unit>.+)$", unit)
    if m:
        return f"10{m.group('exp').lstrip('+').translate(_SUP)} {unit_text(m.group('unit'))}"
    return unit_text(unit)


def answer_text(c: Comparison, quantity_unit: str = "", *, unit: bool = True, which: str = "ours") -> str:
    """Our answer (``which="ours"``) or the printed one (``"printed"``) of a comparison as a reader writes it: a number
    with the column's scale folded in and, with ``unit``, the quantity's own unit (``4,932·10²³ Дж``); a word or a
    change («Зменшиться у 2 рази») as it is.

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
        return reader_quantity(text, c.unit, quantity_unit)
    return reader_number(text, split_scale(c.unit)[0])


def column_unit(c: Comparison, quantity_unit: str = "") -> str:
    """The unit of a column of printed answers with its scale folded into the numbers: ``Дж`` for ``1e29 kg*m^2/s^2``."""
    return reader_unit(split_scale(c.unit)[1], quantity_unit) if isinstance(c.printed, PrintedNumber) else printed_unit_text(c.unit)


def given_latex(g: Given) -> str:
    r"""A given datum in LaTeX as a reader writes it: ``M = 3{,}300 \cdot 10^{23}\ \text{кг}``."""
    return f"{sp.latex(sp.Symbol(g.symbol))} = {reader_quantity_latex(g.value, g.display_unit)}"


def formula_latex(f) -> str:
    """``symbol = expr`` of a formula in LaTeX, a decimal in it written with the decimal comma."""
    return latex_decimals(f.latex())


def step_latex(step: Step) -> str:
    r"""A step of a worked solution in LaTeX: formula = substitution = result, every number as a reader writes it.

    The substitution is in SI units, so that its arithmetic can be followed by hand, with the named units where
    they are the convention (:func:`~gyrolab.core.notation.numbers.si_quantity`: a moment in Н·м, an energy in Дж).

    >>> from gyrolab import get_task
    >>> print(step_latex(get_task("2.12").solve("1").steps[4]))  # doctest: +NORMALIZE_WHITESPACE
    M_{e dt} = \Delta_{t} F l = \left(1{,}000 \cdot 10^{-3}\ \text{с}\right) \left(2{,}000 \cdot 10^{-5}\ \text{Н}\right)
    \left(0{,}05000\ \text{м}\right) = 1{,}000 \cdot 10^{-9}\ \text{Н}\cdot\text{м}\cdot\text{с}
    """
    f = step.formula
    if not f.parameters:  # a number: nothing to substitute
        return formula_latex(f)
    slots = {s: f"\\gyrolabslot{{{i}}}" for i, s in enumerate(f.parameters)}
    substitution = latex_decimals(sp.latex(f.expr, symbol_names=slots))
    for i, s in enumerate(f.parameters):
        value = rf"\left({reader_quantity_latex(si_quantity(step.values[s.name]))}\right)"
        substitution = substitution.replace(f"\\gyrolabslot{{{i}}}", value)
    return f"{formula_latex(f)} = {substitution} = {reader_quantity_latex(step.result, step.display_unit)}"


def erratum_anchor(erratum_id: str) -> str:
    """HTML id of an erratum on the errata page."""
    return "erratum-" + re.sub(r"[^a-z0-9]+", "-", erratum_id.lower()).strip("-")


def _variant_label(task: Task, variant: str) -> str:
    return task.variant_labels.get(variant, variant)


class SolutionView:
    """A worked solution: given data, steps (formula = substitution = result), results vs the book."""

    def __init__(self, task: Task, solution: Solution):
        self.task = task
        self.solution = solution
        self.comparisons = {c.quantity: c for c in compare_solution(task, solution)}

    #: Captions of qualitative results that are not quantities of the task.
    LABEL_CAPTIONS = {"observed": "спостереження", "motion": "рух", "direction": "напрямок", "exact": "точно", "scenario": "що змінюється", "planet": "планета"}

    def _label_caption(self, key: str) -> str:
        for q in self.task.quantities:
            if q.name == key:
                return q.label_uk
        return self.LABEL_CAPTIONS.get(key, key)

    def _title(self) -> str:
        return f"Задача {self.task.id} — {_variant_label(self.task, self.solution.variant)}"

    def _repr_markdown_(self) -> str:
        s = self.solution
        lines = [f"**{self._title()}**", "", "*Дано:*", ""]
        for g in s.given:
            lines.append(f"- {g.description_uk}: ${given_latex(g)}$")
        lines += ["", "*Розв’язання:*", ""]
        for step in s.steps:
            desc = step.formula.description_uk
            ref = f" ({step.formula.ref})" if step.formula.ref else ""
            lines += [f"{desc}{ref}:", "", f"$$ {step_latex(step)} $$", ""]
        if s.labels:
            lines += ["*Висновки:*", ""]
            lines += [f"- {self._label_caption(k)}: {v}" for k, v in s.labels.items()]
            lines.append("")
        if self.comparisons:
            lines += ["*Порівняння з відповіддю практикуму:*", "", "| величина | наше | практикум | стан |", "|---|---|---|---|"]
            for q in self.task.quantities:
                c = self.comparisons.get(q.name)
                if c is None:
                    continue
                ours, printed = answer_text(c, q.unit), answer_text(c, q.unit, which="printed")
                lines.append(f"| {q.label_uk} | {ours} | {printed} | {_status_md(c)} |")
        return "\n".join(lines)

    def __repr__(self) -> str:
        s = self.solution
        lines = [self._title(), "Дано:"]
        for g in s.given:
            lines.append(f"  {plain_symbol(g.symbol)} = {_plain(g.value, g.display_unit)}  ({g.description_uk})")
        lines.append("Розв’язання:")
        for step in s.steps:
            lines.append(f"  {step.formula.symbol} = {sp.sstr(step.formula.expr)} = {_plain(step.result, step.display_unit)}")
        for k, v in s.labels.items():
            lines.append(f"  {self._label_caption(k)}: {v}")
        for q in self.task.quantities:
            c = self.comparisons.get(q.name)
            if c is not None:
                symbol = result_symbol(s, q.name)  # the answer by its symbol (θₘ), not its internal name (theta_m)
                name = plain_text(f"${symbol}$") if symbol else q.label_uk
                lines.append(f"  {name}: наше {answer_text(c, q.unit)}, практикум {answer_text(c, q.unit, which='printed')} — {STATUS_UK[c.status]}")
        return "\n".join(lines)


_GREEK = {"omega": "ω", "rho": "ρ", "varphi": "φ", "vartheta": "ϑ", "gamma": "γ", "lambda": "λ", "beta": "β", "alpha": "α", "Omega": "Ω",
          "xi": "ξ", "eta": "η", "zeta": "ζ", "psi": "ψ", "delta": "δ", "theta": "θ", "phi": "ϕ", "mu": "μ", "nu": "ν"}


def plain_symbol(name: str) -> str:
    r"""A symbol's name for plain text: ``\omega_{\text{Земля}}`` → ``ω_Земля``, ``J'_e`` and ``T_m`` unchanged.

    >>> plain_symbol(r"\omega_{\text{Земля}}"), plain_symbol("T_m")
    ('ω_Земля', 'T_m')
    """
    text = re.sub(r"\\text\{([^}]*)\}", r"\1", name)
    text = re.sub(r"\\([A-Za-z]+)", lambda m: _GREEK.get(m.group(1), m.group(1)), text)
    return text.replace("{", "").replace("}", "")


def _plain(q, unit=None) -> str:
    """A value in plain text with five significant digits, as a reader writes it: ``3,3·10²³ кг``."""
    if unit:
        q = q.to(unit)
    number, name = reader_text(q.magnitude, ".5g"), unit_text(q.units)
    return f"{number}\u00a0{name}" if name else number


def _status_md(c: Comparison) -> str:
    text = STATUS_UK[c.status]
    if c.erratum is not None:
        return f'<a href="errata.html#{erratum_anchor(c.erratum.id)}">{text}: {html.escape(c.erratum.cause)}</a>'
    return text


class ComparisonTable:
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

    def _columns(self):
        return ["варіант", "величина", "практикум", "наше", "стан"]

    def _quantity_unit(self, name: str) -> str:
        return next((q.unit for q in self.task.quantities if q.name == name), "")

    def _cells(self, c: Comparison):
        unit = self._quantity_unit(c.quantity)
        return [_variant_label(self.task, c.variant), c.quantity, answer_text(c, unit, which="printed"), answer_text(c, unit),
                STATUS_UK[c.status]]

    def __repr__(self) -> str:
        table = [self._columns()] + [self._cells(c) for c in self.rows]
        widths = [max(len(r[i]) for r in table) for i in range(len(table[0]))]
        lines = [f"Задача {self.task.id}: порівняння з відповідями практикуму"]
        for r in table:
            lines.append("  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip())
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        units = {c.quantity: column_unit(c, self._quantity_unit(c.quantity)) for c in self.rows}
        names = {q.name: q.label_uk for q in self.task.quantities}
        variants = list(dict.fromkeys(c.variant for c in self.rows))
        quantities = list(dict.fromkeys(c.quantity for c in self.rows))
        by = {(c.variant, c.quantity): c for c in self.rows}
        # the quantity by its words and its typeset symbol, never by its internal name (theta_m)
        first = self.task.solve(self.task.variants[0])
        symbols = {q: html_text(f"${result_symbol(first, q)}$") if result_symbol(first, q) else "" for q in quantities}
        head = "".join(
            f'<th colspan="2">{html.escape(names[q])}<br><small>'
            f'{", ".join(filter(None, (symbols[q], html.escape(units[q]))))}</small></th>'
            for q in quantities
        )
        sub = "".join("<th>практикум</th><th>наше</th>" for _ in quantities)
        body = []
        for v in variants:
            cells = []
            for q in quantities:
                c = by.get((v, q))
                if c is None:
                    cells.append("<td></td><td></td>")
                    continue
                unit = self._quantity_unit(q)
                ours = html.escape(answer_text(c, unit, unit=False))
                if c.status == "erratum":
                    ours = (
                        f'<a href="errata.html#{erratum_anchor(c.erratum.id)}" title="{html.escape(c.erratum.cause)}">'
                        f"<b>{ours}</b>&nbsp;†</a>"
                    )
                elif c.status != "agrees":
                    ours = f"<b>{ours} ({STATUS_UK[c.status]})</b>"
                cls = {"agrees": "gl-agree", "erratum": "gl-erratum"}.get(c.status, "gl-bad")
                cells.append(f"<td>{html.escape(answer_text(c, unit, unit=False, which='printed'))}</td><td class='{cls}'>{ours}</td>")
            body.append(f"<tr><th>{html.escape(_variant_label(self.task, v))}</th>{''.join(cells)}</tr>")
        n_err = sum(c.status == "erratum" for c in self.rows)
        caption = (
            f"Задача {self.task.id}: {len(self.rows)} надрукованих відповідей, "
            f"{len(self.rows) - n_err} збігаються з нашими, {n_err} — помилки практикуму (†, посилання на сторінку помилок)"
        )
        return (
            f'<table class="gl-compare"><caption>{html.escape(caption)}</caption>'
            f'<thead><tr><th rowspan="2">варіант</th>{head}</tr><tr>{sub}</tr></thead>'
            f"<tbody>{''.join(body)}</tbody></table>"
        )


class FormulaList:
    """Formulas of the book as a list: number, relation, what it gives, its unit and when it holds.

    >>> from gyrolab.course.chapter4 import formulas
    >>> print(repr(FormulaList([formulas.schuler_frequency])))
    (4.21) omega_Sh = sqrt(g_pl/R_pl)  [рад·с⁻¹]  частота Шулера
    """

    def __init__(self, formulas, title: str = ""):
        self.formulas = tuple(formulas)
        self.title = title

    def _repr_markdown_(self) -> str:
        lines = [f"**{self.title}**", ""] if self.title else []
        for f in self.formulas:
            unit = unit_latex(f.unit)
            cond = f" *Умова:* {f.condition_uk}." if f.condition_uk else ""
            lines.append(f"- ({f.ref}) {f.description_uk}: $\\displaystyle {formula_latex(f)}$" + (f", $[{unit}]$" if unit else "") + f".{cond}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return "\n".join(
            f"({f.ref}) {f.symbol} = {sp.sstr(f.expr)}  [{unit_text(f.unit)}]  {f.description_uk}".replace("  []", "") for f in self.formulas
        )


class ResultsTable:
    """Every variant of a task with our results (for tasks whose answers the book does not print).

    ``columns`` maps a result name to its display unit (default: every quantity of the task in its unit).
    """

    def __init__(self, task: Task, columns: dict | None = None, digits: int = 4):
        self.task = task
        self.columns = columns or {q.name: q.unit for q in task.quantities}
        self.digits = digits
        self.rows = [(v, task.solve(v)) for v in task.variants]

    def _cell(self, solution, name: str) -> str:
        value = solution.result(name)
        if isinstance(value, str):
            return value
        return reader_text(value.to(self.columns[name]).magnitude, f".{self.digits}g")

    def _header(self) -> list[str]:
        labels = {q.name: q.label_uk for q in self.task.quantities}
        return [f"{labels.get(n, n)}, {unit_text(u)}" if unit_text(u) else labels.get(n, n) for n, u in self.columns.items()]

    def __repr__(self) -> str:
        lines = [f"Задача {self.task.id}: " + " | ".join(["варіант", *self._header()])]
        for v, s in self.rows:
            lines.append(" | ".join([_variant_label(self.task, v), *(self._cell(s, n) for n in self.columns)]))
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        head = "".join(f"<th>{html.escape(h)}</th>" for h in ["варіант", *self._header()])
        body = "".join(
            f"<tr><th>{html.escape(_variant_label(self.task, v))}</th>" + "".join(f"<td>{html.escape(self._cell(s, n))}</td>" for n in self.columns) + "</tr>"
            for v, s in self.rows
        )
        return f'<table class="gl-compare"><caption>Задача {html.escape(self.task.id)}: усі варіанти</caption><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'


# --- views of one variant, and how a notebook shows them ---------------------------------------------------
class View:
    """A view of one variant of a task (or, with ``solution`` None, of the whole task): Markdown with LaTeX for
    Jupyter and the built book (``_markdown``), plain text for nbval and the command line (``_text``)."""

    def __init__(self, task: Task, solution: Solution | None):
        self.task, self.solution = task, solution

    def _markdown(self) -> str:
        raise NotImplementedError

    def _text(self) -> str:
        raise NotImplementedError

    def _repr_markdown_(self) -> str:
        return self._markdown()

    def __repr__(self) -> str:
        return self._text()


class Rendering:
    """What one view shows, as IPython shows it: its MIME bundle (Markdown and plain text, HTML, or a PNG)."""

    def __init__(self, bundle: dict):
        self.bundle = dict(bundle)

    def _repr_mimebundle_(self, include=None, exclude=None):
        metadata = bundle_metadata(self.bundle)  # a figure's PNG is shown at its displayed width, not its pixels'
        return (dict(self.bundle), metadata) if metadata else dict(self.bundle)

    def __repr__(self) -> str:
        return self.bundle.get("text/plain", "")


def bundle_of(shown) -> dict:
    """The MIME bundle IPython would show for ``shown``; a matplotlib Figure becomes a PNG image."""
    return format_display_data(image_of_png(png_of(shown)) if isinstance(shown, Figure) else shown)[0]


def view(render, task, variant=None, **options) -> Rendering:
    """What ``render(task, solution, **options)`` shows for one variant of a task — ``render(task, **options)``
    with ``variant`` None, a view of the whole task.

    ``render`` is a view class (:class:`SolutionView`, :class:`~gyrolab.present.kinematics_views.DcmView` …) or a
    figure function (:mod:`gyrolab.present.plots` …).  With ``task`` given by its number, a view of one of the
    book's tasks by a gyrolab renderer (and simple options) is kept on disk like a derivation: it depends on
    nothing but gyrolab's code and data (:mod:`gyrolab.core.cache`).  With a :class:`~gyrolab.core.task.Task`
    object — a modified copy, a task of your own — it is rendered every time.

    >>> print(repr(view(SolutionView, "1.3", "solid_ball")).splitlines()[0])
    Задача 1.3 — суцільна куля
    >>> sorted(view(ComparisonTable, "1.3").bundle)
    ['text/html', 'text/plain']
    """
    if isinstance(task, str) and is_book_task(task) and name_of(render) is not None and all(is_simple_key(v) for v in options.values()):
        book_task = get_task(task)
        key = None if variant is None else book_task.check_variant(variant)
        return Rendering(_kept_bundle(name_of(render), book_task.id, key, tuple(sorted(options.items()))))
    return Rendering(_bundle(render, task if isinstance(task, Task) else get_task(task), variant, options))


def _bundle(render, task: Task, variant, options: dict) -> dict:
    with figure_style():  # a figure looks the same whatever the reader's matplotlib settings
        shown = render(task, **options) if variant is None else render(task, task.solve(variant), **options)
        return bundle_of(shown)


@disk_cached
def _kept_bundle(render: str, task_id: str, variant: str | None, options: tuple) -> dict:
    """The bundle of the gyrolab renderer named ``render`` for the book's task's variant (None: the whole task)."""
    return _bundle(resolve(render), get_task(task_id), variant, dict(options))
