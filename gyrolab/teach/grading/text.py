"""Text from a submission made safe to show: control characters replaced, lengths bounded.

(Names are compared as :func:`gyrolab.teach.typed.key.norm` and :func:`~gyrolab.teach.typed.key.name_key` do.)
"""

from __future__ import annotations

__all__ = ["shown"]


def shown(text, limit: int = 80) -> str:
    """Text from a submission made safe to print and to write: control, format and unpaired surrogate characters
    as «�», at most ``limit`` characters.

    >>> shown("a\\x1b[31mb\\u202ec\\ud800"), shown("я" * 100, 5)
    ('a�[31mb�c�', 'яяяя…')
    """
    text = "".join(ch if ch.isprintable() else "�" for ch in str(text))
    return text if len(text) <= limit else text[: limit - 1] + "…"
