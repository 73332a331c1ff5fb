"""Ukrainian words that agree with a number, and a sentence's capital letter — the one place of both.

A noun after a numeral takes one of four forms, chosen by the plural rules of the Ukrainian locale (CLDR, through
Babel — not a rule of our own): *one* (1, 21, 101: «відповідь»), *few* (2–4, 22–24: «відповіді»), *many* (0, 5–20,
25–30: «відповідей») and, for a number with a fractional part, *other* — the genitive singular («1,5 раза»,
«18,613 року», «27,32 доби»).  Which rule applies is decided by the number *as it is written*: «2,0» has a
fractional part (v = 1 in CLDR's terms) and takes «доби», «2» takes «доби» too but as *few*; «25 772» is *few*.

:data:`PHRASES` holds the four forms of every noun or adjective–noun phrase that gyrolab writes after a number;
:func:`counted` writes the number (as :func:`~gyrolab.core.notation.numbers.reader_number` writes it) with its phrase,
:func:`agreeing` writes the phrase alone.  A phrase not in the table is refused, never guessed.

:func:`capitalized` gives a text its capital letter without lowercasing the rest (``str.capitalize`` turns
«рівняння Лагранжа» into «Рівняння лагранжа»).

Examples
--------
>>> counted(54, "надрукована відповідь"), counted(2, "варіант"), counted(25772, "рік"), counted(433, "доба")
('54 надруковані відповіді', '2 варіанти', '25\\xa0772 роки', '433 доби')
>>> counted("1,5", "раз"), counted("18,613", "рік"), counted(3, "студент"), counted(11, "проблема")
('1,5 раза', '18,613 року', '3 студенти', '11 проблем')
>>> capitalized("рівняння Лагранжа другого роду")
'Рівняння Лагранжа другого роду'
"""

from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation

from babel import Locale

from gyrolab.core.notation.locale import LOCALE, grouped

__all__ = ["PHRASES", "agreeing", "counted", "capitalized"]

#: The plural categories of Ukrainian (CLDR), in the order :data:`PHRASES` gives the forms.
CATEGORIES = ("one", "few", "many", "other")
_RULE = Locale.parse(LOCALE).plural_form

#: Every noun (or adjective and noun) gyrolab writes after a number: its forms for one, few, many and a fraction.
PHRASES: dict[str, tuple[str, str, str, str]] = {
    "відповідь": ("відповідь", "відповіді", "відповідей", "відповіді"),
    "надрукована відповідь": (
        "надрукована відповідь",
        "надруковані відповіді",
        "надрукованих відповідей",
        "надрукованої відповіді",
    ),
    "записана відповідь": (
        "записана відповідь",
        "записані відповіді",
        "записаних відповідей",
        "записаної відповіді",
    ),
    "варіант": ("варіант", "варіанти", "варіантів", "варіанта"),
    "студент": ("студент", "студенти", "студентів", "студента"),
    "проблема": ("проблема", "проблеми", "проблем", "проблеми"),
    "рік": ("рік", "роки", "років", "року"),
    "доба": ("доба", "доби", "діб", "доби"),
    "раз": ("раз", "рази", "разів", "раза"),
    "аркуш": ("аркуш", "аркуші", "аркушів", "аркуша"),
    "задача": ("задача", "задачі", "задач", "задачі"),
    "величина": ("величина", "величини", "величин", "величини"),
    "файл": ("файл", "файли", "файлів", "файлу"),
    "блокнот": ("блокнот", "блокноти", "блокнотів", "блокнота"),
    "помилка": ("помилка", "помилки", "помилок", "помилки"),
    "помилка практикуму": ("помилка практикуму", "помилки практикуму", "помилок практикуму", "помилки практикуму"),
    "кадр": ("кадр", "кадри", "кадрів", "кадру"),
    "значуща цифра": ("значуща цифра", "значущі цифри", "значущих цифр", "значущої цифри"),
    "знак": ("знак", "знаки", "знаків", "знака"),
    "бал": ("бал", "бали", "балів", "бала"),
    "сторінка": ("сторінка", "сторінки", "сторінок", "сторінки"),
    "рисунок": ("рисунок", "рисунки", "рисунків", "рисунка"),
    "крок": ("крок", "кроки", "кроків", "кроку"),
    "період": ("період", "періоди", "періодів", "періоду"),
    "оберт": ("оберт", "оберти", "обертів", "оберту"),
    "секунда": ("секунда", "секунди", "секунд", "секунди"),
    "хвилина": ("хвилина", "хвилини", "хвилин", "хвилини"),
    "година": ("година", "години", "годин", "години"),
    "рядок": ("рядок", "рядки", "рядків", "рядка"),
    "символ": ("символ", "символи", "символів", "символу"),
    "запис": ("запис", "записи", "записів", "запису"),
    "номер": ("номер", "номери", "номерів", "номера"),
    "функція": ("функція", "функції", "функцій", "функції"),
    "формула": ("формула", "формули", "формул", "формули"),
    # a verb agrees with its numeral subject in number only: «1 збігається», «2 (5) збігаються»
    "збігається": ("збігається", "збігаються", "збігаються", "збігається"),
}

#: A number as gyrolab writes one for a reader: digits grouped by (no-break) spaces, a decimal comma or point, and
#: an optional power of ten (·10ⁿ).
_WRITTEN = re.compile(r"(?P<mantissa>[−-]?\d[\d\u00a0\u202f ]*(?:[,.]\d+)?)(?P<power>·10[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?")


def plural_category(number) -> str:
    """The CLDR plural category of ``number`` in Ukrainian: ``"one"``, ``"few"``, ``"many"`` or ``"other"``.

    ``number`` is an int, a :class:`~decimal.Decimal` or the number as written (``"2,0"``, ``"25 772"``); a float is
    refused, since whether it has a fractional part depends on how it is written.  A number with a power of ten
    agrees as its mantissa does when that has a fractional part («1,5·10³ доби»), else as a number ending in 0 does
    («2·10³ діб»).

    >>> [plural_category(n) for n in (1, 2, 5, 11, 21, 112, "1,5", "2,0", "25\\xa0772", "1,5·10³", "2·10⁴")]
    ['one', 'few', 'many', 'many', 'one', 'many', 'other', 'other', 'few', 'other', 'many']
    >>> plural_category(2.5)
    Traceback (most recent call last):
    ...
    TypeError: plural_category needs the number as written (a str), an int or a Decimal, not the float 2.5: whether it
    has a fractional part depends on how it is written
    """
    if isinstance(number, bool) or isinstance(number, float):
        raise TypeError(
            f"plural_category needs the number as written (a str), an int or a Decimal, not the "
            f"{type(number).__name__} {number!r}: whether it has a fractional part depends on how it is written"
        )
    if isinstance(number, str):
        found = _WRITTEN.fullmatch(number.strip())
        if found is None:
            raise ValueError(
                f"not a number as written for a reader: {number[:40]!r} (digits, grouped by spaces, "
                "with a decimal comma or point, and an optional power of ten ·10ⁿ)"
            )
        text = re.sub(r"[\u00a0\u202f ]", "", found["mantissa"]).replace("−", "-").replace(",", ".")
        if found["power"] and "." not in text:
            return "many"
        try:
            number = Decimal(text)
        except InvalidOperation as exc:  # unreachable for a text _WRITTEN accepts; kept for a clear message
            raise ValueError(f"not a number: {number!r}") from exc
    elif not isinstance(number, (int, Decimal)):
        raise TypeError(
            f"plural_category needs an int, a Decimal or the number as written, got {type(number).__name__}"
        )
    return _RULE(abs(number))


def agreeing(number, phrase: str) -> str:
    """The form of ``phrase`` (a key of :data:`PHRASES`) that agrees with ``number``.

    >>> agreeing(1, "варіант"), agreeing(3, "варіант"), agreeing(12, "варіант"), agreeing("0,5", "варіант")
    ('варіант', 'варіанти', 'варіантів', 'варіанта')
    >>> agreeing(2, "студентів")
    Traceback (most recent call last):
    ...
    ValueError: no forms of 'студентів' are known; a phrase is given by its form for one (a key of PHRASES: 'студент',
    …)
    """
    forms = PHRASES.get(phrase)
    if forms is None:
        near = [p for p in PHRASES if p[:4] == phrase[:4]] or list(PHRASES)[:2]
        raise ValueError(
            f"no forms of {phrase!r} are known; a phrase is given by its form for one (a key of PHRASES: "
            f"{', '.join(repr(p) for p in near[:2])}, …)"
        )
    return forms[CATEGORIES.index(plural_category(number))]


def counted(number, phrase: str) -> str:
    """``number`` and ``phrase`` agreeing with it, the number written as a reader writes it.

    An int is written with its thousands grouped from five digits on (:func:`~gyrolab.core.notation.locale.grouped`);
    a str is taken as already written for a reader («1,5», by :func:`~gyrolab.core.notation.numbers.reader_number`).

    >>> counted(1, "студент"), counted(21, "рік"), counted(14, "аркуш"), counted(0, "проблема")
    ('1 студент', '21 рік', '14 аркушів', '0 проблем')
    """
    if isinstance(number, int) and not isinstance(number, bool):
        written = ("−" if number < 0 else "") + grouped(str(abs(number)))
    elif isinstance(number, str):
        written = number.strip()
    else:
        raise TypeError(f"counted needs an int or a number as written (a str), got {type(number).__name__} {number!r}")
    return f"{written} {agreeing(written, phrase)}"


def capitalized(text: str) -> str:
    """``text`` with its first letter capital and the rest as written.

    >>> capitalized("метод Ейлера–Ішлинського"), capitalized(""), capitalized("«так»")
    ('Метод Ейлера–Ішлинського', '', '«Так»')
    """
    for i, character in enumerate(text):
        if character.isalpha():
            return text[:i] + character.upper() + text[i + 1 :]
    return text
