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

__all__ = ["PrintedNumber", "PrintedText", "parse_answer", "parse_printed"]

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


@dataclass(frozen=True)
class PrintedText:
    """A printed answer that is a word, not a number (e.g. a direction, «Гориз.»): agreement is equality.

    >>> PrintedText("Гориз.").agrees("Гориз."), PrintedText("Гориз.").agrees("Верт.")
    (True, False)
    """

    text: str

    def agrees(self, x) -> bool:
        return isinstance(x, str) and x.strip() == self.text.strip()

    def format_like(self, x) -> str:
        return str(x)


def parse_answer(text: str):
    """A printed answer: a :class:`PrintedNumber` if it reads as one, else a :class:`PrintedText`.

    >>> parse_answer("7,29"), parse_answer("Гориз.")
    (PrintedNumber(text='7.29', value=7.29, decimals=2, exponent=0), PrintedText(text='Гориз.'))
    """
    try:
        return PrintedNumber.parse(text)
    except ValueError:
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
