"""A typed answer judged: is what the student typed right?

:func:`judge_answer` judges what a student typed for one answer of one variant (an answer of
:func:`gyrolab.teach.typed.answers.solution_answers`, found by its name in :mod:`gyrolab.teach.typed.key`):

* **a number with its unit** — ``"0,196 1/с"``, ``"833 Гц"``, ``"4.2 кН"``,
  ``"7,29·10^-5 Н·м"`` (read by :mod:`gyrolab.teach.typed.numbers`).  The value is converted
  to the unit of the book's answer, so a right value in another unit is right; a unit of
  another dimension is wrong.  Where the book prints the answer, the value must round to
  ours at the book's printed precision (to the last printed digit); otherwise it must agree
  with ours to ``significant`` significant digits (3 by default).  In another unit the digits are counted in
  that unit (``1,37·10⁷ с`` for 159 діб has its 3).  A value given with fewer
  digits than that is "almost": right as far as it goes, but too coarse.  A number without a unit where the
  answer has one (an angle too: ``-4,11``) is told to name its unit.  Where the book's
  printed answer is an erratum, ours is the standard, and a student who reproduces the
  book's number is told so.
* **a word** (a direction printed as «Гориз.») — one word, the answer's in any form or abbreviated
  («горизонтально», «гориз.»); a hedge («горизонтально або вертикально», «гориз/верт») is wrong, with a note
  that one answer is wanted.
* **a symbolic expression** (an element of a DCM, a component of an angular velocity, tasks
  2.1–2.7) — read from a fixed dictionary of the task's symbols and a few functions and
  compared with ours by proving the difference identically zero, never by comparing strings
  (:mod:`gyrolab.teach.typed.expressions`), half and double angles too (``-2sin(β/2)cos(β/2)`` is −sin β).

Whatever is typed, the verdict comes within a fraction of a second: the readers bound the
size and the cost of what they read (the limits are in their docstrings), and what is out of
proportion is ``unreadable``, with a Ukrainian message that names the value and the limit.

:func:`judge_answer` holds the rules; the self-check, ``python -m gyrolab grade`` and
:func:`gyrolab.teach.typed.key.check_answer` all judge through it, by an :class:`~gyrolab.teach.typed.key.AnswerKey`
(each variant solved once, each verdict remembered).

Examples
--------
>>> from gyrolab.teach.typed.key import check_answer
>>> check_answer("2.12", "1", "f", "833 Гц").ok
True
>>> print(check_answer("2.12", "1", "f", "0,833 кГц").message)
Правильно (точність — 1\xa0Гц, як у відповіді практикуму).
>>> r = check_answer("2.12", "1", "f", "833 м")
>>> r.status, r.ok
(<Verdict.WRONG_UNIT: 'wrong_unit'>, False)
>>> check_answer("2.1", "1", "dcm[1,2]", "-sin(β)").ok
True
>>> check_answer("2.1", "1", "dcm[1,2]", "sin(beta)").status == "wrong"
True
>>> print(check_answer("2.1", "1", "dcm[1,2]", "10^10^10").message)
Не вдалося прочитати вираз: степінь у показнику степеня не дозволено («10^10^10»; показник — число, наприклад
«cos(β)^2»).

Every message is a Ukrainian sentence for the student, written by the notation of the book: units by their
Ukrainian names (Дж, Н·м, Гц, never pint's «hertz»), the unit a student can use named as the task names it (Дж,
not the printed column's 10²⁹ кг·м²/с²), powers of ten as 10ⁿ, numbers with the decimal comma, a count with its
noun agreeing («3 значущі цифри»), no first person, one colon at most.  An angular velocity (с⁻¹, рад/с) given as
a frequency in Гц is a wrong unit, never «Правильно», though Гц and с⁻¹ are the same unit to pint: ω = 2πf.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import pint

from gyrolab.core.notation.numbers import reader_quantity, reader_unit, split_scale
from gyrolab.core.notation.numbers import significant as significant_text
from gyrolab.core.notation.words import counted
from gyrolab.core.printed import ABBREVIATIONS, PrintedNumber, PrintedText
from gyrolab.core.task import Task
from gyrolab.core.units import magnitude_in, ureg
from gyrolab.teach.typed.answers import Answer, solution_answers, task_of
from gyrolab.teach.typed.expressions import (
    compare_expressions,
    parse_student_expression,
)
from gyrolab.teach.typed.limits import DECIMAL_RANGE, MAX_ANSWER_LENGTH, AnswerFormatError, AnswerLimitError, too_long
from gyrolab.teach.typed.numbers import StudentNumber, parse_student_number, unit_quantity
from gyrolab.teach.typed.slips import Slip, erratum_slip, expression_slip, number_slip, rate_slip
from gyrolab.teach.typed.verdict import Verdict

__all__ = [
    "CheckResult",
    "is_checkable",
    "judge_answer",
    "answer_symbols",
    "reference",
    "example_unit",
    "check_significant",
    "DEFAULT_SIGNIFICANT",
]

#: Significant digits a value must have where the book prints no answer.
DEFAULT_SIGNIFICANT = 3
#: The most a slipped value may differ from the typed one beyond half the typed last digit, relative: half the
#: reference's last digit, but no more than this (a reference printed to 1 digit would make every factor fit).
SLIP_SLACK = 0.005
#: The most significant digits a check may require (a double carries 15–17).
MAX_SIGNIFICANT = 15


@dataclass(frozen=True)
class CheckResult:
    """The verdict on one typed answer.

    Attributes
    ----------
    ok : bool
        True only when the answer is right.
    status : Verdict
        ``right``, ``imprecise`` (right as far as it goes, too few digits), ``wrong``,
        ``book_erratum`` (the book's wrong printed value), ``wrong_unit``, ``no_unit``
        or ``unreadable`` (:class:`~gyrolab.teach.typed.verdict.Verdict`, a string too).
    message : str
        A Ukrainian sentence for the student.
    """

    ok: bool
    status: Verdict
    message: str
    #: The slip a wrong answer shows (:mod:`gyrolab.teach.typed.slips`), or None.
    slip: Slip | None = None
    #: The message without the slip's sentence (what a student reads where the teacher switched hints off).
    plain: str = ""

    def __post_init__(self):
        object.__setattr__(self, "status", Verdict(self.status))  # a verdict of the one list, or ValueError
        if not self.plain:
            object.__setattr__(self, "plain", self.message)

    def said(self, hints: bool = True) -> str:
        """The message as the student reads it: with the slip's sentence, or (``hints=False``) without it.

        >>> from gyrolab.teach.typed.key import check_answer
        >>> r = check_answer("2.12", "1", "f", "1666 Гц")
        >>> r.said(), r.said(hints=False)
        ('Неправильно. Схоже, загублено або додано зайвий множник 2.', 'Неправильно.')
        """
        return self.message if hints else self.plain


# --------------------------------------------------------------------- which answers


def is_checkable(answer: Answer) -> bool:
    """Whether an answer can be judged: numbers and expressions always; a word only where the book prints it (free
    text cannot be judged)."""
    return answer.kind != "text" or isinstance(answer.printed, PrintedText)


# --------------------------------------------------------------------- numbers

_ANGLES = {
    "radian",
    "degree",
    "arcminute",
    "arcsecond",
    "turn",
    "revolution",
    "revolutions_per_minute",
    "milliradian",
    "microradian",
}


def _rate_kind(unit: pint.Quantity, expected: bool = False) -> str | None:
    """``"frequency"`` for a unit in hertz, ``"angular"`` for one with an angle (rad/s, °/год, об/хв), else None.

    For the ``expected`` unit of an answer, a bare rate (с⁻¹) is angular too: the book gives a frequency in Гц and an
    angular velocity in с⁻¹ or рад/с (ω₁, ω₂ of 4.1), so that a frequency typed for it is a wrong unit, not right.
    """
    names = {str(n) for n in unit.units._units}
    if "hertz" in names:
        return "frequency"
    if names & _ANGLES:
        return "angular"
    if expected and unit.dimensionality == ureg.hertz.dimensionality:
        return "angular"
    return None


def reference(answer: Answer, significant: int = None) -> PrintedNumber:
    """Our value written at the precision it must be matched to: like the book's printed number where there is one,
    else to ``significant`` significant digits (:data:`DEFAULT_SIGNIFICANT`).

    >>> from gyrolab.teach.typed.key import find_answer
    >>> reference(find_answer("2.12", "1", "f")).text, reference(find_answer("2.16", "1", "T_nut")).text
    ('833', '1.59e+02')
    """
    significant = DEFAULT_SIGNIFICANT if significant is None else significant
    ours = magnitude_in(answer.ours, answer.unit)
    if isinstance(answer.printed, PrintedNumber):
        return PrintedNumber.parse(answer.printed.format_like(ours))
    return PrintedNumber.parse(f"{ours:.{significant - 1}e}")  # a precision to compare with, never shown


def example_unit(answer: Answer) -> str:
    """The unit a message names for an answer: the task quantity's own, as the sheet and the statement name it (Дж,
    not the printed column's ``10²⁹ кг·м²/с²``); ``""`` for a number without a unit.

    >>> from gyrolab.teach.typed.key import find_answer
    >>> example_unit(find_answer("1.1", "earth", "T")), example_unit(find_answer("4.1", "1", "omega_1"))
    ('Дж', 'с⁻¹')
    """
    return reader_unit(answer.quantity_unit) if answer.quantity_unit else reader_unit(split_scale(answer.unit)[1])


def _precision_text(answer: Answer, reference_: PrintedNumber, significant: int) -> str:
    """«точність — 3 значущі цифри», «точність — 1 Гц, як у відповіді практикуму» (our own task's: «…, як у записаній
    відповіді»)."""
    if not isinstance(answer.printed, PrintedNumber):
        return f"точність — {counted(significant, 'значуща цифра')}"
    step = reference_.ulp * unit_quantity(answer.unit)
    shown = reader_quantity(
        significant_text(float(step.magnitude), 1, trim=True), str(step.units), answer.quantity_unit
    )
    return f"точність — {shown}, як у {'відповіді практикуму' if answer.from_practicum else 'записаній відповіді'}"


def _judge_number(answer: Answer, text: str, significant: int, others) -> CheckResult:
    try:
        student = parse_student_number(text)
    except AnswerLimitError as exc:
        return CheckResult(False, "unreadable", f"Не вдалося прочитати відповідь: {exc}.")
    except AnswerFormatError as exc:
        return CheckResult(
            False, "unreadable", f"Не вдалося прочитати відповідь: {exc}. Приклади запису: {NUMBER_EXAMPLES}."
        )
    expected = unit_quantity(answer.unit)
    want = example_unit(answer)
    if not student.unit_typed and expected.units != ureg.dimensionless:  # «-4,11» for an angle in degrees too
        return CheckResult(False, "no_unit", f"Вкажіть одиницю вимірювання, наприклад {want}.")
    if not student.unit.is_compatible_with(expected):
        if student.unit.dimensionless and not student.unit_typed:
            return CheckResult(False, "no_unit", f"Вкажіть одиницю вимірювання, наприклад {want}.")
        if not want:
            return CheckResult(
                False, "wrong_unit", f"Неправильна одиниця: ця величина безрозмірна, а введено «{student.unit_typed}»."
            )
        return CheckResult(
            False,
            "wrong_unit",
            f"Неправильна одиниця: «{student.unit_typed}» не є одиницею цієї величини (потрібна, наприклад, {want}).",
        )
    if {_rate_kind(student.unit), _rate_kind(expected, expected=True)} == {"frequency", "angular"}:
        slip = rate_slip()
        return CheckResult(
            False,
            "wrong_unit",
            f"{slip.sentence} Потрібна одиниця, наприклад, {want}.",
            slip,
            f"Неправильна одиниця: потрібна, наприклад, {want}.",
        )
    ours = magnitude_in(answer.ours, answer.unit)
    try:  # a unit of the right dimension that pint cannot scale (an offset or logarithmic one, such as degC or dB)
        scale = float(magnitude_in(student.unit, answer.unit))  # one of the student's units in the answer's
        if not math.isfinite(scale) or scale == 0:
            raise ValueError(scale)
    except (pint.errors.PintError, ArithmeticError, TypeError, ValueError):
        return CheckResult(
            False,
            "wrong_unit",
            f"Одиницю «{student.unit_typed}» не вдалося перевести в {want or 'безрозмірне число'}; "
            f"вкажіть, наприклад, {want or 'число без одиниці'}.",
        )
    if not math.isfinite(student.number.value * scale):
        return CheckResult(
            False,
            "unreadable",
            "Не вдалося прочитати відповідь: значення поза межами (дозволено "
            f"{DECIMAL_RANGE}{f' {want}' if want else ''}).",
        )
    verdicts = [_judge_value(answer, reading, scale, ours, significant) for reading in student.readings()]
    verdict = next((v for v in verdicts if v.status != "wrong"), verdicts[0])
    if verdict.status != "wrong":
        return verdict
    reference_ = reference(answer, significant)
    slip = number_slip(
        answer,
        student.number.value * scale,
        ours,
        step=0.0 if student.exact else 0.5 * student.number.ulp * abs(scale),
        rel=min(0.5 * reference_.ulp / abs(ours), SLIP_SLACK) if ours else 0.0,
        typed_unit=student.unit,
        unit_typed=student.unit_typed,
        others=others() if callable(others) else others,
        right=lambda v: math.isclose(v, ours, rel_tol=1e-12) or reference_.agrees(v),
    )
    if slip is None:
        return verdict
    return CheckResult(False, "wrong", f"Неправильно. {slip.sentence}", slip, "Неправильно.")


def _judge_value(answer: Answer, student: StudentNumber, scale: float, ours: float, significant: int) -> CheckResult:
    """A number read in a unit of the right kind, ``scale`` of the answer's unit: right, imprecise, the book's
    erratum or wrong.

    In the answer's own unit the value must round to ours at the book's printed precision (or to ``significant``
    digits); in another unit, the digits are counted in that unit: as many significant digits as ours has in the
    answer's unit, ours written in the student's unit (``1,37·10⁷ с`` for 159 діб has its 3 digits).
    """
    value = student.number.value * scale
    reference_ = reference(answer, significant)
    precision = _precision_text(answer, reference_, significant)
    if math.isclose(value, ours, rel_tol=1e-12):  # an exact value needs no more digits: «0,5», «1/2»
        return CheckResult(True, "right", f"Правильно ({precision}).")
    typed, step = student.number.value, 0.0 if student.exact else student.number.ulp
    if math.isclose(abs(scale), 1, rel_tol=1e-12):
        wanted = reference_
    else:  # in the student's unit: ours to as many significant digits
        digits = max(reference_.significant, 1)
        wanted = PrintedNumber.parse(f"{ours / scale:.{digits - 1}e}")
    precise = step <= wanted.ulp * (1 + 1e-9)
    if wanted.agrees(typed):
        return CheckResult(True, "right", f"Правильно ({precision}).") if precise else _imprecise(wanted)
    if not precise and typed != 0 and abs(typed - ours / scale) <= 0.5 * step * (1 + 1e-9):  # «0 МГц» is no rounding
        return _imprecise(wanted)
    if answer.erratum is not None and isinstance(answer.printed, PrintedNumber) and answer.printed.agrees(value):
        slip = erratum_slip()  # the id and cause would give the value away
        return CheckResult(False, "book_erratum", slip.sentence, slip)
    return CheckResult(False, "wrong", "Неправильно.")


def _imprecise(reference: PrintedNumber) -> CheckResult:
    return CheckResult(
        False,
        "imprecise",
        f"Майже: значення правильне, але округлене надто грубо — у відповіді має бути щонайменше "
        f"{counted(reference.significant, 'значуща цифра')}.",
    )


# --------------------------------------------------------------------- words


def _norm_word(text: str) -> str:
    return " ".join(str(text).casefold().replace("’", "'").split())


#: Words that join alternatives: a hedge («горизонтально або вертикально») is never an answer.
_CONNECTIVES = {"або", "чи", "чи-то", "і", "й", "та", "або-або", "or", "and", "либо", "или", "и"}
#: Signs that join alternatives.
_ALTERNATIVE_SIGNS = re.compile(r"[/\\|,;+&]")
#: Endings of a Ukrainian adjective or adverb after its stem: «горизонтальн|ий», «…|а», «…|о», «…|ому».
_ENDINGS = {"", "ий", "ій", "а", "я", "е", "є", "і", "ї", "о", "ого", "ому", "им", "ої", "ою", "у", "ю", "их", "ими"}


def _stem(word: str) -> str:
    """A word without its ending (``горизонтальний`` → ``горизонтальн``)."""
    for n in (3, 2, 1):
        if len(word) > n + 3 and word[-n:] in _ENDINGS:
            return word[:-n]
    return word


def _matches_word(typed: str, full: str) -> bool:
    """One typed word (no spaces) is ``full``: the same word in any form, or an abbreviation of it (≥ 3 letters).

    >>> _matches_word("горизонтально", "горизонтальний"), _matches_word("гориз.", "горизонтальний")
    (True, True)
    >>> _matches_word("горизонтальновертикально", "горизонтальний"), _matches_word("го", "горизонтальний")
    (False, False)
    """
    bare = typed.rstrip(".")
    if not bare.isalpha():
        return False
    stem = _stem(full)
    if bare.startswith(stem) and bare[len(stem) :] in _ENDINGS:
        return True
    return len(bare) >= 3 and full.startswith(bare)


def _judge_text(answer: Answer, text: str) -> CheckResult:
    if len(text.strip()) > MAX_ANSWER_LENGTH:
        return CheckResult(
            False,
            "unreadable",
            f"Не вдалося прочитати відповідь: {too_long('запис', len(text.strip()), MAX_ANSWER_LENGTH)}.",
        )
    typed = _norm_word(text)
    if not typed:
        return CheckResult(False, "unreadable", "Введіть відповідь.")
    words = [w for w in re.split(r"[\s/\\|,;+&]+", typed) if w]
    full = {
        _norm_word(ABBREVIATIONS.get(answer.printed.text, answer.printed.text)).rstrip("."),
        _norm_word(answer.ours),
    }
    others = {_norm_word(w) for w in ABBREVIATIONS.values()} - full
    named = {f for f in full | others for w in words if _matches_word(w, f)}  # the answer words typed
    hedged = bool(_ALTERNATIVE_SIGNS.search(typed)) or any(w in _CONNECTIVES for w in words) or len(named) > 1
    if len(words) > 1 and hedged:
        return CheckResult(
            False, "wrong", "Неправильно: потрібна одна відповідь, а не кілька на вибір (без «або», «чи», «/»)."
        )
    if len(words) == 1 and any(_matches_word(words[0], f) for f in full):
        return CheckResult(True, "right", "Правильно.")
    if len(words) > 1:
        return CheckResult(False, "wrong", "Неправильно: відповідь — одне слово.")
    return CheckResult(False, "wrong", "Неправильно.")


#: How a number with its unit, and an expression, may be typed: shown when what was typed cannot be read.  None
#: of them is an answer of any task (tests/test_selfcheck.py checks it): an example must not give a value away.
NUMBER_EXAMPLES = "«12,5 Н·м», «3,2·10⁻⁴ кг·м²», «45 об/хв»"
EXPRESSION_EXAMPLES = "«a·cos(b) + c²», «−sin(x)/(1 + y²)»"


# --------------------------------------------------------------------- expressions


def answer_symbols(answers) -> set:
    """The symbols a student may type in the expressions of one variant: those of its symbolic answers.

    >>> from gyrolab.teach.typed.key import checkable_answers
    >>> sorted(str(s) for s in answer_symbols(checkable_answers("2.1", "1")))
    ['alpha', 'beta', 'gamma']
    """
    symbols = set()
    for a in answers:
        if a.kind == "expression":
            symbols |= a.ours.free_symbols
    return symbols


def _task_symbols(task: Task, variant) -> set:
    return answer_symbols(solution_answers(task, task.solve(variant)))


def _judge_expression(answer: Answer, text: str, symbols) -> CheckResult:
    try:
        verdict = compare_expressions(answer.ours, parse_student_expression(text, symbols))
    except AnswerLimitError as exc:
        return CheckResult(False, "unreadable", f"Не вдалося прочитати вираз: {exc}.")
    except AnswerFormatError as exc:
        return CheckResult(
            False,
            "unreadable",
            f"Не вдалося прочитати вираз: {exc}. Аргументи функцій — у дужках; приклади запису: {EXPRESSION_EXAMPLES}.",
        )
    if verdict == "right":
        return CheckResult(True, "right", "Правильно: вираз тотожно дорівнює правильному.")
    if verdict == "opposite":
        slip = expression_slip()
        return CheckResult(False, "wrong", f"Неправильно: {slip.sentence}", slip, "Неправильно.")
    return CheckResult(False, "wrong", "Неправильно: вираз не дорівнює правильному.")


# --------------------------------------------------------------------- the check


def check_significant(significant) -> None:
    """Refuse a ``significant`` that is no whole number from 1 to ``MAX_SIGNIFICANT`` (ValueError)."""
    if isinstance(significant, bool) or not isinstance(significant, int) or not 1 <= significant <= MAX_SIGNIFICANT:
        raise ValueError(f"significant must be a whole number from 1 to {MAX_SIGNIFICANT}, got {significant!r}")


def judge_answer(
    answer: Answer, text: str, *, symbols=None, significant: int = DEFAULT_SIGNIFICANT, others=None
) -> CheckResult:
    """Judge what a student typed against one answer already found.

    :class:`~gyrolab.teach.typed.key.AnswerKey` finds the answer (each variant solved once) and calls this,
    remembering the verdict; :func:`~gyrolab.teach.typed.key.check_answer` is the same for one question.

    Parameters
    ----------
    answer : Answer
        A checkable answer of a solved variant (:meth:`~gyrolab.teach.typed.key.AnswerKey.checkable`).
    text : str
        What the student typed.
    symbols : set, optional
        The symbols an expression may name (:func:`answer_symbols` of the variant's answers); found by solving
        the variant when omitted.
    significant : int
        Significant digits required where the book prints no answer.
    others : list of Answer, optional
        The variant's answers, for a slip that is another quantity's value (:mod:`gyrolab.teach.typed.slips`);
        found by solving the variant when omitted (and only for a wrong number).

    Raises
    ------
    ValueError
        For a free-text answer the self-check cannot judge, or a bad ``significant``.
    TypeError
        For an ``answer`` that is no :class:`Answer`, or a typed answer that is no string.

    Examples
    --------
    >>> from gyrolab.teach.typed.key import checkable_answers
    >>> answers = checkable_answers("2.12", "1")
    >>> [judge_answer(a, t).status for a, t in zip(answers, ["833 Гц", "1,31 ″"])]
    [<Verdict.RIGHT: 'right'>, <Verdict.BOOK_ERRATUM: 'book_erratum'>]
    """
    check_significant(significant)
    if not isinstance(answer, Answer):
        raise TypeError(f"answer must be an Answer (checkable_answers lists them), got {type(answer).__name__}")
    if not is_checkable(answer):
        raise ValueError(
            f"answer {answer.name!r} of task {answer.task} is free text; the self-check cannot judge it "
            "(compare with the worked solution)"
        )
    if not isinstance(text, str):
        raise TypeError(f"the typed answer must be a string, got {type(text).__name__} {text!r:.80}")
    if answer.kind == "number":
        if others is None:
            others = lambda: solution_answers(task_of(answer.task), task_of(answer.task).solve(answer.variant))  # noqa: E731
        return _judge_number(answer, text, significant, others)
    if answer.kind == "text":
        return _judge_text(answer, text)
    if symbols is None:
        symbols = _task_symbols(task_of(answer.task), answer.variant)
    return _judge_expression(answer, text, symbols)
