"""Numbers as the book prints them: the printed string decides the precision.

A printed answer such as ``"7.955e-4"`` carries its own precision: the last
printed digit.  Our value *agrees* with it when it lies within half a unit of
that last digit, i.e. when rounding our value the way the book rounds gives the
printed string.

Examples
--------
>>> p = PrintedNumber.parse("7.955e-4")
>>> p.value, p.ulp
(0.0007955, 1e-07)
>>> p.agrees(7.9546e-4), p.agrees(7.9566e-4)
(True, False)
>>> p.format_like(4.93249e-4)
'4.932e-4'
>>> PrintedNumber.parse("4 334,6").value
4334.6
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass

from gyrolab.core.notation.numbers import reader_number
from gyrolab.core.notation.words import counted

__all__ = [
    "ABBREVIATIONS",
    "PrintedNumber",
    "PrintedText",
    "PrintedChange",
    "change_text",
    "parse_answer",
    "parse_printed",
]

_NUMBER = re.compile(r"^(?P<sign>[-+]?)(?P<int>\d+)(?:\.(?P<frac>\d*))?(?:[eE](?P<exp>[-+]?\d+))?$")
#: Relative slack for binary floating point when a value sits exactly on a rounding edge.
_EDGE = 1e-9


@dataclass(frozen=True)
class PrintedNumber:
    """A number as printed, with the precision its last digit implies.

    Attributes
    ----------
    text : str
        The printed string, normalised (decimal point, no spaces).
    value : float
        Its value.
    decimals : int
        Digits after the decimal point of the mantissa.
    exponent : int
        The printed power of ten (0 when none is printed).
    """

    text: str
    value: float
    decimals: int
    exponent: int

    @classmethod
    def parse(cls, text: str) -> "PrintedNumber":
        """Parse a printed number: decimal comma or point, spaces as thousands separators, e-notation.

        Raises
        ------
        ValueError
            If ``text`` is not a number.
        """
        if not isinstance(text, str):
            raise TypeError(f"printed number must be a string, got {type(text).__name__} {text!r}")
        norm = text.strip().replace("\u00a0", "").replace(" ", "").replace(",", ".")
        m = _NUMBER.match(norm)
        if not m:
            raise ValueError(f"not a printed number: {text!r}")
        decimals = len(m.group("frac") or "")
        exponent = int(m.group("exp") or 0)
        return cls(text=norm, value=float(norm), decimals=decimals, exponent=exponent)

    @property
    def ulp(self) -> float:
        """One unit in the last printed place."""
        return float(f"1e{self.exponent - self.decimals}")

    def agrees(self, x: float) -> bool:
        """True when ``x`` rounds to this printed number (within half a unit of the last digit)."""
        if not math.isfinite(x):
            return False
        slack = 0.5 * self.ulp * (1 + _EDGE) + 4 * sys.float_info.epsilon * max(abs(x), abs(self.value))
        return abs(x - self.value) <= slack

    @property
    def significant(self) -> int:
        """Number of significant digits printed (leading zeros excluded)."""
        return _significant(self.text)

    def format_like(self, x: float) -> str:
        """Format ``x`` with the same exponent and decimals as this printed number.

        When that would keep fewer significant digits than the book printed
        (our value is much smaller), scientific notation with the printed number
        of significant digits is used instead, so that no digit is lost.

        >>> PrintedNumber.parse("1.086e-3").format_like(1.086e-7)
        '1.086e-7'
        """
        mantissa = x / 10.0**self.exponent
        body = f"{mantissa:.{self.decimals}f}" + (f"e{self.exponent}" if "e" in self.text.lower() else "")
        if _significant(body) < self.significant and x != 0:
            exp = int(math.floor(math.log10(abs(x))))
            return f"{x / 10.0**exp:.{self.significant - 1}f}e{exp}"
        return body


#: The words the book abbreviates in its answers, as our answers write them in full.
ABBREVIATIONS = {"Гориз.": "горизонтальний", "Верт.": "вертикальний"}


@dataclass(frozen=True)
class PrintedText:
    """A printed answer that is a word, not a number (e.g. a direction, «Гориз.»): agreement is equality of the words,
    the book's abbreviations (:data:`ABBREVIATIONS`) read in full.

    >>> (
    ...     PrintedText("Гориз.").agrees("горизонтальний"),
    ...     PrintedText("Гориз.").agrees("Гориз."),
    ...     PrintedText("Гориз.").agrees("Верт."),
    ... )
    (True, True, False)
    """

    text: str

    def agrees(self, x) -> bool:
        full = lambda word: ABBREVIATIONS.get(word.strip(), word.strip())  # noqa: E731
        return isinstance(x, str) and full(x) == full(self.text)

    def format_like(self, x) -> str:
        return str(x)


_CHANGE = re.compile(
    r"^(?P<word>збільшиться|зменшиться)\s+[ув]\s+(?P<factor>\d[\d\s,.]*?)\s+раз(?:и|ів|а)?$", re.IGNORECASE
)


def change_text(ratio: float, decimals: int | None = None, significant: int = 3) -> str:
    """A ratio new/old in words: «Збільшиться в 5,88 раза», «Зменшиться в 2 рази», «Не зміниться» — «раз» agreeing
    with the factor (:func:`~gyrolab.core.notation.words.agreeing`: «в 1,5 раза», «у 5 разів»), «в» between the
    verb's vowel and the number.

    The factor is written with ``decimals`` digits after the comma, or else with
    ``significant`` significant digits (trailing zeros dropped).

    >>> change_text(0.5), change_text(5.8826), change_text(1.6, decimals=1), change_text(1.0), change_text(1 / 21)
    ('Зменшиться в 2 рази', 'Збільшиться в 5,88 раза', 'Збільшиться в 1,6 раза', 'Не зміниться', 'Зменшиться в 21 раз')
    """
    if not (math.isfinite(ratio) and ratio > 0):
        raise ValueError(f"a ratio new/old must be a positive number, got {ratio!r}")
    if abs(ratio - 1) <= 1e-12:
        return "Не зміниться"
    word = "Збільшиться" if ratio > 1 else "Зменшиться"
    factor = ratio if ratio > 1 else 1 / ratio
    if not math.isfinite(factor):
        raise ValueError(f"a ratio new/old must be a positive number whose reciprocal is finite, got {ratio!r}")
    if decimals is None:
        digits = max(significant - 1 - int(math.floor(math.log10(factor))), 0)
        text = f"{factor:.{digits}f}"
        text = text.rstrip("0").rstrip(".") if "." in text else text
    else:
        text = f"{factor:.{decimals}f}"
    return f"{word} в {counted(reader_number(text), 'раз')}"


@dataclass(frozen=True)
class PrintedChange:
    """A printed answer «Збільшиться у 1,6 рази»: a ratio new/old, its direction and its factor as printed.

    Our ratio agrees when it goes the same way and its factor (≥ 1) rounds to the printed one; ours is written as a
    reader writes it (:func:`change_text`), whatever the book's own wording.

    >>> p = PrintedChange.parse("Збільшиться у 1,3846 рази")
    >>> p.agrees(18 / 13), p.agrees(13 / 18), p.format_like(1.384615)
    (True, False, 'Збільшиться в 1,3846 раза')
    """

    text: str
    increases: bool
    factor: PrintedNumber

    @classmethod
    def parse(cls, text: str) -> "PrintedChange":
        m = _CHANGE.match(text.strip()) if isinstance(text, str) else None
        if not m:
            raise ValueError(f"not a printed change («Збільшиться у N разів»): {text!r}")
        return cls(text.strip(), m.group("word").lower() == "збільшиться", PrintedNumber.parse(m.group("factor")))

    def agrees(self, ratio) -> bool:
        if not isinstance(ratio, (int, float)) or not math.isfinite(ratio) or ratio <= 0 or ratio == 1:
            return False
        factor = ratio if ratio > 1 else 1 / ratio
        return (ratio > 1) == self.increases and self.factor.agrees(factor)

    def format_like(self, ratio) -> str:
        return change_text(ratio, decimals=self.factor.decimals)


def parse_answer(text: str):
    """A printed answer: a :class:`PrintedNumber` if it reads as one, a :class:`PrintedChange`
    («Зменшиться у 2 рази»), else a :class:`PrintedText`.

    >>> parse_answer("7,29"), parse_answer("Гориз.")
    (PrintedNumber(text='7.29', value=7.29, decimals=2, exponent=0), PrintedText(text='Гориз.'))
    >>> parse_answer("Зменшиться у 5 разів").factor.value
    5.0
    """
    for kind in (PrintedNumber, PrintedChange):
        try:
            return kind.parse(text)
        except ValueError:
            pass
    return PrintedText(text)


def _significant(text: str) -> int:
    digits = text.lower().split("e")[0].lstrip("+-").replace(".", "")
    return len(digits.lstrip("0"))


def parse_printed(text: str) -> float:
    """Value of a printed number (``"0,33"`` → 0.33, ``"71 492"`` → 71492.0).

    Examples
    --------
    >>> parse_printed("0,33"), parse_printed("71 492")
    (0.33, 71492.0)
    """
    return PrintedNumber.parse(text).value
