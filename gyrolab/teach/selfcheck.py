"""A self-check for students: is the answer I typed right?

:func:`check_answer` reads what a student typed for one answer of one variant
(the names are those of :func:`gyrolab.teach.answers.solution_answers`) and judges it:

* **a number with its unit** — ``"0,196 1/с"``, ``"833 Гц"``, ``"4.2 кН"``,
  ``"7,29·10^-5 Н·м"``: a decimal comma or point, spaces between thousands,
  e-notation or ``·10^k``; Ukrainian unit names (``с, хв, год, діб, м, км, кг, Н,
  Дж, Гц, Вт, рад, об, °, ″``, with the prefixes ``мк, м, с, к, М, Г``) or SI ones
  (``s, Hz, kN``…).  The value is converted to the unit of the book's answer, so a
  right value in another unit is right; a unit of another dimension is wrong.
  Where the book prints the answer, the value must round to ours at the book's
  printed precision (to the last printed digit); otherwise it must agree with ours
  to ``significant`` significant digits (3 by default).  A value given with fewer
  digits than that is "almost": right as far as it goes, but too coarse.
  Where the book's printed answer is an erratum, ours is the standard, and a
  student who reproduces the book's number is told so.
* **a word** (a direction printed as «Гориз.») — compared with the printed word,
  abbreviations allowed.
* **a symbolic expression** (an element of a DCM, a component of an angular
  velocity, tasks 2.1–2.7) — parsed with sympy from a fixed dictionary of the
  task's symbols and a few functions (no other name is accepted, nothing else is
  evaluated) and compared with ours by proving the difference identically zero
  (:func:`gyrolab.mechanics.rotations.trig_zero`), never by comparing strings.  Greek letters
  may be typed as such (``α``, ``ψ``) or spelled (``alpha``); a time derivative is
  ``alpha_dot`` (or ``α̇``).

:class:`SelfCheck` is the ipywidgets front end (Ukrainian messages); an exception
while checking is shown in the widget and re-raised, never swallowed.

Examples
--------
>>> check_answer("2.12", "1", "f", "833 Гц").ok
True
>>> print(check_answer("2.12", "1", "f", "0,833 кГц").message)
Правильно (з точністю відповіді книги: до 1 Гц).
>>> r = check_answer("2.12", "1", "f", "833 м")
>>> r.status, r.ok
('wrong_unit', False)
>>> check_answer("2.1", "1", "dcm[1,2]", "-sin(β)").ok
True
>>> check_answer("2.1", "1", "dcm[1,2]", "sin(beta)").status
'wrong'
"""
from __future__ import annotations

import html
import io
import math
import re
import tokenize
from dataclasses import dataclass

import ipywidgets as widgets
import pint
import sympy as sp
from IPython.display import HTML
from sympy.parsing.sympy_parser import (
    convert_xor,
    implicit_multiplication,
    parse_expr,
    standard_transformations,
)

from gyrolab.core.printed import PrintedNumber, PrintedText
from gyrolab.core.task import Task
from gyrolab.core.units import UK_UNIT_NAMES, magnitude_in, unit_text, ureg
from gyrolab.course.registry import get_task
from gyrolab.mechanics.rotations import trig_zero
from gyrolab.present.widgets import show_error
from gyrolab.teach.answers import Answer, format_significant, solution_answers

__all__ = [
    "CheckResult",
    "AnswerFormatError",
    "check_answer",
    "checkable_answers",
    "find_answer",
    "parse_student_number",
    "parse_student_unit",
    "parse_student_expression",
    "SelfCheck",
    "self_check",
]

#: Significant digits a value must have where the book prints no answer.
DEFAULT_SIGNIFICANT = 3


class AnswerFormatError(ValueError):
    """What the student typed cannot be read; the message (Ukrainian) says why."""


@dataclass(frozen=True)
class CheckResult:
    """The verdict on one typed answer.

    Attributes
    ----------
    ok : bool
        True only when the answer is right.
    status : str
        ``right``, ``imprecise`` (right as far as it goes, too few digits), ``wrong``,
        ``book_erratum`` (the book's wrong printed value), ``wrong_unit``, ``no_unit``
        or ``unreadable``.
    message : str
        A Ukrainian sentence for the student.
    """

    ok: bool
    status: str
    message: str


# --------------------------------------------------------------------- which answers


def _task(task_or_id) -> Task:
    return task_or_id if isinstance(task_or_id, Task) else get_task(task_or_id)


def _checkable(answer: Answer) -> bool:
    """Numbers and expressions always; a word only where the book prints it (free text cannot be judged)."""
    return answer.kind != "text" or isinstance(answer.printed, PrintedText)


def checkable_answers(task, variant) -> list[Answer]:
    """The answers of one variant that the self-check can judge.

    >>> [a.name for a in checkable_answers("2.10", "1")]
    ['direction', 'M']
    """
    task = _task(task)
    return [a for a in solution_answers(task, task.solve(variant)) if _checkable(a)]


def find_answer(task, variant, quantity: str) -> Answer:
    """The checkable answer ``quantity`` of one variant.

    Raises
    ------
    ValueError
        If there is no such answer, or it is a free-text answer the self-check cannot judge.

    >>> find_answer("2.1", "1", "dcm[4,1]")
    Traceback (most recent call last):
    ...
    ValueError: task 2.1 has no answer 'dcm[4,1]'; answers: dcm[1,1], dcm[1,2], dcm[1,3], dcm[2,1], dcm[2,2], dcm[2,3], dcm[3,1], dcm[3,2], dcm[3,3]
    """
    task = _task(task)
    answers = solution_answers(task, task.solve(variant))
    key = re.sub(r"\s+", "", str(quantity))  # «dcm[1, 2]» is dcm[1,2]
    for a in answers:
        if a.name == quantity or re.sub(r"\s+", "", a.name) == key:
            if not _checkable(a):
                raise ValueError(
                    f"answer {a.name!r} of task {task.id} is free text; the self-check cannot judge it (compare with the worked solution)"
                )
            return a
    names = ", ".join(a.name for a in answers if _checkable(a))
    raise ValueError(f"task {task.id} has no answer {quantity!r}; answers: {names}")


# --------------------------------------------------------------------- numbers and units

_SUPERSCRIPT = str.maketrans("⁻⁺⁰¹²³⁴⁵⁶⁷⁸⁹", "-+0123456789")
_MANTISSA = r"[-+]?(?:\d{1,3}(?:[ ]\d{3})+(?!\d)|\d+)(?:[.,]\d*)?|[-+]?[.,]\d+"
_POWER = (
    r"[eEеЕ](?P<e>[-+]?\d+)"
    r"|\s*[·*×xх]\s*10\s*(?:\^|\*\*)\s*\(?(?P<caret>[-+]?\d+)\)?"
    r"|\s*[·*×xх]\s*10(?P<sup>[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)"
)
_NUMBER = re.compile(rf"^\s*(?P<mantissa>{_MANTISSA})(?:{_POWER})?(?P<rest>.*)$", re.S)

#: Ukrainian unit names (the book's, from :mod:`gyrolab.core.units`) and a few more a student may type.
_UK_UNITS = {uk.rstrip("."): name for name, uk in UK_UNIT_NAMES.items() if uk.isalpha() or uk.endswith(".")}
_UK_UNITS.update(
    {"доба": "day", "доби": "day", "діб": "day", "д": "day", "рік": "year", "роки": "year", "років": "year",
     "р": "year", "об": "revolution", "град": "degree", "хв": "minute", "год": "hour", "т": "metric_ton",
     "раз": "dimensionless", "рази": "dimensionless", "разів": "dimensionless",
     "c": "second"}  # a Latin c typed for the Cyrillic с: the speed of light is never meant
)
#: Units that take SI prefixes, and the prefixes, in Ukrainian.
_PREFIXABLE = {"м": "meter", "с": "second", "г": "gram", "Н": "newton", "Дж": "joule", "Гц": "hertz", "Вт": "watt", "рад": "radian"}
_PREFIXES = {"мк": "micro", "н": "nano", "м": "milli", "с": "centi", "к": "kilo", "М": "mega", "Г": "giga"}
_SIGNS = {"°": " degree ", "″": " arcsecond ", '"': " arcsecond ", "′": " arcminute ", "'": " arcminute "}
_ANGLES = {"radian", "degree", "arcminute", "arcsecond", "turn", "revolution", "revolutions_per_minute", "milliradian", "microradian"}


def _unit_word(word: str) -> str:
    bare = word.rstrip(".")
    if bare in _UK_UNITS:
        return _UK_UNITS[bare]
    for prefix, si in _PREFIXES.items():
        if bare.startswith(prefix) and bare[len(prefix):] in _PREFIXABLE:
            return si + _PREFIXABLE[bare[len(prefix):]]
    if bare.isascii():
        return bare
    raise AnswerFormatError(f"невідома одиниця «{word}»")


def parse_student_unit(text: str) -> pint.Quantity:
    """A unit as a student types it, as a pint quantity of magnitude 1 (or the unit's scale).

    >>> parse_student_unit("Н·м·с"), parse_student_unit("1/с"), parse_student_unit("°/год")
    (<Quantity(1, 'newton * meter * second')>, <Quantity(1.0, '1 / second')>, <Quantity(1.0, 'degree / hour')>)
    >>> parse_student_unit("кг·м²"), parse_student_unit("кН"), parse_student_unit("")
    (<Quantity(1, 'kilogram * meter ** 2')>, <Quantity(1, 'kilonewton')>, <Quantity(1, 'dimensionless')>)
    >>> parse_student_unit("фут")
    Traceback (most recent call last):
    ...
    gyrolab.teach.selfcheck.AnswerFormatError: невідома одиниця «фут»
    """
    text = text.strip()
    if not text:
        return ureg.Quantity(1, "dimensionless")
    for sign, name in _SIGNS.items():
        text = text.replace(sign, name)
    text = re.sub(r"[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+", lambda m: "**" + m.group().translate(_SUPERSCRIPT), text)
    text = re.sub(r"[^\W\d_]+\.?", lambda m: " " + _unit_word(m.group()) + " ", text)
    text = re.sub(r"[·⋅×]", "*", text).replace("^", "**").replace("−", "-")
    try:
        return _unit_quantity(text)
    except pint.errors.UndefinedUnitError as exc:
        raise AnswerFormatError(f"невідома одиниця «{', '.join(exc.unit_names)}»") from None
    except Exception:  # pint's expression parser raises assorted errors on malformed input
        raise AnswerFormatError(f"не вдалося прочитати одиницю «{text.strip()}»") from None


@dataclass(frozen=True)
class StudentNumber:
    """A typed number: its digits (which carry its precision) and its unit."""

    number: PrintedNumber
    unit: pint.Quantity
    unit_typed: str

    @property
    def quantity(self) -> pint.Quantity:
        return self.number.value * self.unit


def parse_student_number(text: str) -> StudentNumber:
    """Read ``"0,196 1/с"``, ``"4 334,6 Н"``, ``"7,29·10^-5 Н·м"`` or ``"1.31e-4″"``.

    >>> s = parse_student_number("7,29·10^-5 Н·м")
    >>> s.number.text, s.number.ulp, s.quantity
    ('7.29e-5', 1e-07, <Quantity(7.29e-05, 'newton * meter')>)
    >>> parse_student_number("0,196 1/с").quantity
    <Quantity(0.196, '1 / second')>
    >>> parse_student_number("Гц")
    Traceback (most recent call last):
    ...
    gyrolab.teach.selfcheck.AnswerFormatError: не бачу числа на початку: «Гц»
    """
    norm = str(text).replace("\u00a0", " ").replace("\u202f", " ").replace("−", "-").strip()
    m = _NUMBER.match(norm)
    if not m:
        raise AnswerFormatError(f"не бачу числа на початку: «{text}»")
    power = m.group("e") or m.group("caret") or (m.group("sup") or "").translate(_SUPERSCRIPT)
    digits = m.group("mantissa").replace(" ", "")
    number = PrintedNumber.parse(digits + (f"e{power}" if power else ""))
    rest = m.group("rest").strip()
    return StudentNumber(number, parse_student_unit(rest), rest)


def _angle_kind(q: pint.Quantity) -> str | None:
    names = {str(n) for n in q.units._units}
    if "hertz" in names:
        return "frequency"
    if names & _ANGLES:
        return "angular"
    return None


def _reference(answer: Answer, ours: float, significant: int) -> PrintedNumber:
    """Our value written at the precision it must be matched to."""
    if isinstance(answer.printed, PrintedNumber):
        return PrintedNumber.parse(answer.printed.format_like(ours))
    return PrintedNumber.parse(format_significant(ours, significant))


def _precision_text(answer: Answer, reference: PrintedNumber, significant: int) -> str:
    if not isinstance(answer.printed, PrintedNumber):
        return f"з точністю до {_digits(significant, genitive=True)}"
    step = reference.ulp * _unit_quantity(answer.unit)
    unit = unit_text(step.units)
    return f"з точністю відповіді книги: до {format_significant(float(step.magnitude), 1).replace('.', ',')} {unit}".rstrip()


def _unit_quantity(unit: str) -> pint.Quantity:
    """A unit string that may carry a scale (``"1e-5 N*m"``) as a quantity; empty = dimensionless."""
    q = ureg.parse_expression(unit) if unit else 1
    return q if isinstance(q, pint.Quantity) else ureg.Quantity(q, "dimensionless")


def _digits(n: int, genitive: bool = False) -> str:
    """«3 значущі цифри», «5 значущих цифр»; after «до» (``genitive``): «1 значущої цифри», «3 значущих цифр».

    >>> _digits(1), _digits(3), _digits(5), _digits(12), _digits(1, genitive=True), _digits(3, genitive=True)
    ('1 значущу цифру', '3 значущі цифри', '5 значущих цифр', '12 значущих цифр', '1 значущої цифри', '3 значущих цифр')
    """
    one, few = n % 10 == 1 and n % 100 != 11, n % 10 in (2, 3, 4) and n % 100 not in (12, 13, 14)
    if genitive:
        return f"{n} значущої цифри" if one else f"{n} значущих цифр"
    return f"{n} значущу цифру" if one else f"{n} значущі цифри" if few else f"{n} значущих цифр"


def _hint(ratio: float) -> str:
    """A hint from the ratio of the student's value to ours: a power of ten, 2π, a factor 2, the sign."""
    if ratio == 0 or not math.isfinite(ratio):
        return ""
    if ratio < 0:
        return " Перевірте знак."
    log = math.log10(ratio)
    if abs(log - round(log)) < 0.004 and round(log) != 0:
        return f" Схоже на помилку в порядку величини (множник 10^{round(log)}): перевірте переведення одиниць."
    for factor, what in ((2 * math.pi, "2π"), (2.0, "2")):
        if abs(ratio / factor - 1) < 0.01 or abs(ratio * factor - 1) < 0.01:
            return f" Схоже, загублено або зайвий множник {what}."
    return ""


def _judge_number(answer: Answer, text: str, significant: int) -> CheckResult:
    try:
        student = parse_student_number(text)
    except AnswerFormatError as exc:
        return CheckResult(False, "unreadable", f"Не вдалося прочитати відповідь: {exc}. Приклади: «0,196 1/с», «833 Гц», «4.2 кН».")
    expected = _unit_quantity(answer.unit)
    want = answer.unit_text or "безрозмірна"
    if not student.unit.is_compatible_with(expected):
        if student.unit.dimensionless and not student.unit_typed:
            return CheckResult(False, "no_unit", f"Вкажіть одиницю вимірювання, наприклад: {want}.")
        return CheckResult(
            False, "wrong_unit", f"Неправильна одиниця: «{student.unit_typed}» не є одиницею цієї величини (потрібна, наприклад, {want})."
        )
    if {_angle_kind(student.unit), _angle_kind(expected)} == {"frequency", "angular"}:
        return CheckResult(
            False, "wrong_unit", f"Частота (Гц) і кутова швидкість (рад/с, об/хв) — різні величини: ω = 2πf. Потрібна одиниця, наприклад, {want}."
        )
    ours = magnitude_in(answer.ours, answer.unit)
    value = magnitude_in(student.quantity, answer.unit)
    student_ulp = student.number.ulp * abs(magnitude_in(student.unit, answer.unit))
    reference = _reference(answer, ours, significant)
    precise = student_ulp <= reference.ulp * (1 + 1e-9)
    precision = _precision_text(answer, reference, significant)
    if math.isclose(value, ours, rel_tol=1e-12) or reference.agrees(value):
        if precise or math.isclose(value, ours, rel_tol=1e-12):  # an exact value needs no more digits: «0,5»
            return CheckResult(True, "right", f"Правильно ({precision}).")
        return _imprecise(reference)
    if not precise and abs(value - ours) <= 0.5 * student_ulp * (1 + 1e-9):
        return _imprecise(reference)
    if answer.erratum is not None and isinstance(answer.printed, PrintedNumber) and answer.printed.agrees(value):
        return CheckResult(
            False, "book_erratum",
            f"Так надруковано в книзі, але там похибка ({answer.erratum.id}: {answer.erratum.cause}). Перерахуйте уважно.",
        )
    return CheckResult(False, "wrong", "Неправильно." + _hint(value / ours if ours else math.nan))


def _imprecise(reference: PrintedNumber) -> CheckResult:
    return CheckResult(
        False, "imprecise",
        f"Майже: значення правильне, але округлене надто грубо — потрібно щонайменше {_digits(reference.significant)}.",
    )


# --------------------------------------------------------------------- words


def _norm_word(text: str) -> str:
    return " ".join(str(text).casefold().split())


def _judge_text(answer: Answer, text: str) -> CheckResult:
    typed = _norm_word(text)
    if not typed:
        return CheckResult(False, "unreadable", "Введіть відповідь.")
    for expected in {_norm_word(answer.printed.text), _norm_word(answer.ours)}:
        bare, typed_bare = expected.rstrip("."), typed.rstrip(".")
        if typed_bare == bare:
            return CheckResult(True, "right", "Правильно.")
        if expected.endswith(".") and typed.startswith(bare):  # the book abbreviates: «Гориз.»
            return CheckResult(True, "right", "Правильно.")
        if typed.endswith(".") and len(typed_bare) >= 3 and bare.startswith(typed_bare):  # the student abbreviates
            return CheckResult(True, "right", "Правильно.")
    return CheckResult(False, "wrong", "Неправильно.")


# --------------------------------------------------------------------- expressions

_FUNCTIONS = {
    "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "tg": sp.tan, "cot": sp.cot, "ctg": sp.cot,
    "sqrt": sp.sqrt, "exp": sp.exp, "ln": sp.log, "pi": sp.pi,
}
_GREEK = {
    "α": "alpha", "β": "beta", "γ": "gamma", "δ": "delta", "ε": "epsilon", "ζ": "zeta", "η": "eta",
    "θ": "theta", "ϑ": "vartheta", "κ": "kappa", "λ": "lambda", "μ": "mu", "ν": "nu", "ξ": "xi",
    "π": "pi", "ρ": "rho", "σ": "sigma", "τ": "tau", "φ": "phi", "ϕ": "phi", "χ": "chi", "ψ": "psi",
    "ω": "omega", "Ω": "Omega",
}
#: Spellings that stand for each other when the task has only one of them (φ is varphi in the book's tasks).
_VARIANTS = {"phi": "varphi", "varphi": "phi", "theta": "vartheta", "vartheta": "theta", "lambda": "lam"}
_DOTS = {"\u0307": "_dot", "\u0308": "_ddot"}
_OPERATORS = {"+", "-", "*", "/", "**", "^", "(", ")"}
_TRANSFORMS = standard_transformations + (implicit_multiplication, convert_xor)


def _vocabulary(symbols) -> dict[str, object]:
    """The only names a typed expression may use: the task's symbols, their spellings, and a few functions."""
    names = dict(_FUNCTIONS)
    by_name = {s.name: s for s in symbols}
    for name, symbol in by_name.items():
        base, dot, suffix = name.partition("_")
        names[name] = symbol
        alias = _VARIANTS.get(base)
        if alias and (alias + dot + suffix) not in by_name:
            names[alias + dot + suffix] = symbol
    for name in list(names):  # `lambda` is a Python keyword: it is typed as lambda, read as lambda_
        if name.split("_")[0] == "lambda":
            names[name.replace("lambda", "lambda_", 1)] = names.pop(name)
    return names


def _spell_out(text: str) -> str:
    """Greek letters (with a dot above for a time derivative) become names; `lambda` becomes `lambda_`."""
    def greek(m):
        return f" {_GREEK[m.group(1)]}{_DOTS.get(m.group(2) or '', '')} "

    text = re.sub(r"([" + "".join(_GREEK) + r"])([\u0307\u0308])?", greek, text)
    text = re.sub(r"\blambda(?=\b|_)", "lambda_", text)
    return text.replace("−", "-").replace("·", "*").replace("×", "*").translate(str.maketrans("", "", "\u200b"))


def _check_tokens(text: str, vocabulary) -> None:
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(text).readline))
    except (tokenize.TokenError, IndentationError, SyntaxError):
        raise AnswerFormatError("незбалансовані дужки або незавершений вираз") from None
    for tok in tokens:
        if tok.type in (tokenize.NEWLINE, tokenize.NL, tokenize.ENDMARKER, tokenize.INDENT, tokenize.DEDENT):
            continue
        if tok.type == tokenize.NAME:
            if tok.string not in vocabulary:
                allowed = ", ".join(sorted(n.replace("lambda_", "lambda") for n in vocabulary if n not in _FUNCTIONS))
                raise AnswerFormatError(f"невідоме ім'я «{tok.string.replace('lambda_', 'lambda')}»; у цій задачі є: {allowed}")
        elif tok.type == tokenize.NUMBER:
            if not re.fullmatch(r"(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", tok.string):
                raise AnswerFormatError(f"незрозуміле число «{tok.string}»")
        elif tok.type == tokenize.OP and tok.string in _OPERATORS:
            continue
        elif tok.string == ",":
            raise AnswerFormatError("у виразі дробову частину відділяйте крапкою, не комою")
        else:
            raise AnswerFormatError(f"недозволений символ «{tok.string}»")


def parse_student_expression(text: str, symbols) -> sp.Expr:
    """Parse a typed expression using only ``symbols`` (sympy symbols) and sin, cos, tan, sqrt, exp, ln, pi.

    >>> a, b = sp.symbols("alpha beta")
    >>> parse_student_expression("sin(α) · cos(β)^2", [a, b])
    sin(alpha)*cos(beta)**2
    >>> parse_student_expression("__import__('os')", [a, b])
    Traceback (most recent call last):
    ...
    gyrolab.teach.selfcheck.AnswerFormatError: невідоме ім'я «__import__»; у цій задачі є: alpha, beta
    """
    vocabulary = _vocabulary(symbols)
    source = _spell_out(str(text)).strip()
    if not source:
        raise AnswerFormatError("введіть вираз")
    _check_tokens(source, vocabulary)
    glob = {"__builtins__": {}, "Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, "Symbol": sp.Symbol}
    try:
        expr = parse_expr(source, local_dict=dict(vocabulary), global_dict=glob, transformations=_TRANSFORMS)
    except Exception:  # sympy raises SyntaxError, TypeError, TokenError… on malformed input
        raise AnswerFormatError(f"не вдалося прочитати вираз «{text}»") from None
    if not isinstance(expr, sp.Expr):
        raise AnswerFormatError(f"«{text}» — не вираз")
    return sp.nsimplify(expr, rational=True)


def _task_symbols(task: Task, variant) -> set:
    symbols = set()
    for a in solution_answers(task, task.solve(variant)):
        if a.kind == "expression":
            symbols |= a.ours.free_symbols
    return symbols


def _judge_expression(answer: Answer, text: str, symbols) -> CheckResult:
    try:
        typed = parse_student_expression(text, symbols)
    except AnswerFormatError as exc:
        return CheckResult(
            False, "unreadable",
            f"Не вдалося прочитати вираз: {exc}. Аргументи функцій — у дужках; приклади: «-sin(beta)*cos(gamma)», «α̇·cos(β)».",
        )
    if trig_zero(answer.ours - typed):
        return CheckResult(True, "right", "Правильно: ваш вираз тотожно дорівнює нашому.")
    if answer.ours != 0 and trig_zero(answer.ours + typed):
        return CheckResult(False, "wrong", "Неправильно: знак протилежний.")
    return CheckResult(False, "wrong", "Неправильно: вираз не дорівнює правильному.")


# --------------------------------------------------------------------- the check


def check_answer(task_id, variant, quantity: str, text: str, *, significant: int = DEFAULT_SIGNIFICANT) -> CheckResult:
    """Judge what a student typed for one answer of one variant.

    Parameters
    ----------
    task_id : str or Task
        The book's task number (``"2.12"``).
    variant : str or int
        The variant (id or label, as :meth:`Task.check_variant` accepts).
    quantity : str
        The answer's name: a quantity (``"f"``) or a symbolic element (``"dcm[1,2]"``);
        :func:`checkable_answers` lists them.
    text : str
        What the student typed.
    significant : int
        Significant digits required where the book prints no answer.

    Returns
    -------
    CheckResult

    Raises
    ------
    ValueError
        For an unknown task, variant or answer (what the student typed never raises).

    Examples
    --------
    >>> check_answer("2.13", "1", "omega_pr", "263 °/год").ok
    True
    >>> check_answer("2.13", "1", "omega_pr", "262 °/год").status
    'book_erratum'
    >>> print(check_answer("2.16", "1", "T_nut", "159 діб").message)
    Правильно (з точністю до 3 значущих цифр).
    >>> check_answer("2.16", "1", "T_nut", "160 діб").status, check_answer("2.16", "1", "T_nut", "0,4 р.").status
    ('wrong', 'imprecise')
    """
    task = _task(task_id)
    answer = find_answer(task, variant, quantity)
    if not isinstance(text, str):
        raise TypeError(f"the typed answer must be a string, got {type(text).__name__} {text!r}")
    if answer.kind == "number":
        return _judge_number(answer, text, significant)
    if answer.kind == "text":
        return _judge_text(answer, text)
    return _judge_expression(answer, text, _task_symbols(task, answer.variant))


# --------------------------------------------------------------------- the widget

_COLOURS = {True: "#176b1c", False: "#b00"}


class SelfCheck:
    """A self-check box: variant, answer, a text field, a button (or Enter) and the verdict.

    Parameters
    ----------
    task : Task or str
    variant : str, optional
        The variant shown first (the task's first by default).
    quantity : str, optional
        The answer shown first (the first checkable one by default).
    significant : int
        Passed to :func:`check_answer`.

    Examples
    --------
    >>> box = SelfCheck("2.12", variant="1", quantity="f")
    >>> box.text.value = "833 Гц"
    >>> box.check().ok, "Правильно" in box.output.outputs[0]["data"]["text/html"]
    (True, True)
    """

    def __init__(self, task, variant=None, quantity: str | None = None, *, significant: int = DEFAULT_SIGNIFICANT):
        self.task = _task(task)
        self.significant = significant
        self.result: CheckResult | None = None
        self.error: BaseException | None = None
        first = self.task.check_variant(variant if variant is not None else self.task.variants[0])
        self.variant_box = widgets.Dropdown(
            options=[(self.task.variant_labels.get(v, v), v) for v in self.task.variants], value=first, description="Варіант:"
        )
        self.quantity_box = widgets.Dropdown(description="Величина:")
        self.text = widgets.Text(description="Відповідь:", continuous_update=False)
        self.button = widgets.Button(description="Перевірити", button_style="primary")
        self.output = widgets.Output()
        self._fill_quantities(quantity)
        self.widget = widgets.VBox([self.variant_box, self.quantity_box, widgets.HBox([self.text, self.button]), self.output])
        self.variant_box.observe(self._on_variant, names="value")
        self.quantity_box.observe(self._on_quantity, names="value")
        self.button.on_click(lambda _button: self.check())
        self.text.observe(self._on_submit, names="value")  # continuous_update=False: fires on Enter

    def _fill_quantities(self, keep: str | None = None) -> None:
        answers = checkable_answers(self.task, self.variant_box.value)
        options = [(_caption(a), a.name) for a in answers]
        names = [name for _, name in options]
        value = keep if keep in names else (names[0] if names else None)
        if keep is not None and keep not in names:
            find_answer(self.task, self.variant_box.value, keep)  # raises the clear error
        self.quantity_box.options = options
        self.quantity_box.value = value
        self._placeholder()

    def _placeholder(self) -> None:
        answers = {a.name: a for a in checkable_answers(self.task, self.variant_box.value)}
        a = answers.get(self.quantity_box.value)
        if a is None:
            self.text.placeholder = ""
        elif a.kind == "number":
            self.text.placeholder = f"число й одиниця, напр. 1,25 {a.unit_text}".rstrip()
        elif a.kind == "expression":
            self.text.placeholder = "вираз, напр. sin(alpha)*cos(beta)"
        else:
            self.text.placeholder = "слово, напр. як у відповіді книги"

    def _on_variant(self, change) -> None:
        self._fill_quantities(self.quantity_box.value)
        self._clear()

    def _on_quantity(self, change) -> None:
        self._placeholder()
        self._clear()

    def _on_submit(self, change) -> None:
        if change["new"].strip():
            self.check()

    def _clear(self) -> None:
        self.result = None
        self.output.outputs = ()

    def check(self) -> CheckResult:
        """Check the typed answer and show the verdict; an exception is shown and re-raised."""
        try:
            result = check_answer(self.task, self.variant_box.value, self.quantity_box.value, self.text.value, significant=self.significant)
        except Exception as exc:
            self.error = exc
            show_error(self.output, exc)
            raise
        self.error = None
        self.result = result
        self.output.outputs = ()
        mark = "✔" if result.ok else "✘"
        self.output.append_display_data(
            HTML(f'<div class="gl-selfcheck" style="color:{_COLOURS[result.ok]}">{mark} {html.escape(result.message)}</div>')
        )
        return result

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live widget for Jupyter, plus a static note for the built book (which has no kernel)."""
        bundle = dict(self.widget._repr_mimebundle_(include=include, exclude=exclude) or {})
        bundle["text/markdown"] = (
            f"*Самоперевірка відповіді до задачі {self.task.id}: виконайте ноутбук у JupyterLab, "
            "введіть число з одиницею або вираз і натисніть «Перевірити».*"
        )
        return bundle


def _caption(answer: Answer) -> str:
    if answer.kind == "expression":
        return answer.name
    unit = f", {answer.unit_text}" if answer.unit_text else ""
    return f"{answer.label_uk} ({answer.name}{unit})"


def self_check(task_or_id, **kwargs) -> SelfCheck:
    """A :class:`SelfCheck` for a task object or a task number (``self_check("2.12")``)."""
    return SelfCheck(task_or_id, **kwargs)
