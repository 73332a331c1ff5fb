"""The locale of everything a reader sees: Ukrainian (CLDR through Babel), and its symbols for writing numbers.

The decimal comma and the group separator (a no-break space) are the locale's, read from Babel, not a table of our
own.  The minus sign is the typographic one, U+2212, as Ukrainian print (and the book's prose) sets it: CLDR gives
the keyboard's hyphen-minus for ``uk``, which a reader takes for a hyphen («-2,02» is a dash before a number).
Thousands are grouped from five digits on (ДСТУ: 25 776, but 2618).

>>> DECIMAL, MINUS, GROUP, grouped("25776"), grouped("2618"), grouped("123456.25", " ")
(',', '−', '\\xa0', '25\\xa0776', '2618', '123 456.25')
"""

from __future__ import annotations

from babel.numbers import get_decimal_symbol, get_group_symbol

__all__ = ["LOCALE", "DECIMAL", "MINUS", "GROUP", "grouped"]

#: The locale whose symbols and plural rules every reader-facing text uses (Babel, CLDR).
LOCALE = "uk"
DECIMAL = get_decimal_symbol(LOCALE)
MINUS = "\u2212"  # not CLDR's "-" (see above)
GROUP = get_group_symbol(LOCALE)  # a no-break space
#: The fewest digits of a whole part that are grouped in threes.
GROUPED_FROM = 5


def grouped(mantissa: str, separator: str = GROUP) -> str:
    """The whole part of ``mantissa`` (digits, an optional point and fraction) in groups of three digits when it has
    :data:`GROUPED_FROM` digits or more."""
    whole, point, fraction = mantissa.partition(".")
    if len(whole) >= GROUPED_FROM:
        head = len(whole) % 3 or 3
        whole = separator.join([whole[:head]] + [whole[i : i + 3] for i in range(head, len(whole), 3)])
    return whole + point + fraction
