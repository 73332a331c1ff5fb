"""The leak check: is any answer of a chapter's tasks still to be seen in a notebook?

:func:`leaks` searches a notebook's sources and outputs for any answer of the chapter's tasks (our values at the
printed precision and to three and four significant digits, with a decimal point or comma, the book's printed
strings, and the worded answers): the last step of the student edition, and the guard of the personal notebooks.

Examples
--------
>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("Частота нутації 833 Гц.")])
>>> leaks(nb, ["2.12"])
[(0, '833')]
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

from gyrolab.core.notation.numbers import reader_number, significant
from gyrolab.core.units import magnitude_in
from gyrolab.course.registry import get_task
from gyrolab.teach.typed.answers import solution_answers

__all__ = ["leaks", "leaks_of", "leaks_text", "answer_strings", "answer_string_sets", "answers_strings"]


def _number_forms(x: float) -> set[str]:
    """How a number may appear in a notebook: 3 and 4 significant digits, fixed or scientific, point or comma."""
    if x == 0 or not math.isfinite(x):
        return set()
    forms = set()
    for digits in (3, 4):
        forms.add(f"{x:.{digits}g}")
        exp = int(math.floor(math.log10(abs(x))))
        if -4 <= exp < 6:
            forms.add(f"{x:.{max(digits - 1 - exp, 0)}f}")
        forms.add(f"{x / 10**exp:.{digits - 1}f}e{exp}")
    forms |= {f.replace(".", ",") for f in forms}
    forms |= {
        reader_number(significant(x, digits, trim=trim)) for digits in (3, 4) for trim in (False, True)
    }  # «25 776»
    return forms


def _is_distinctive(text: str) -> bool:
    """A string worth searching for: at least three significant digits (so "2", "0,5" or "100" — common in
    any prose and in the tasks' own data — are not), or a worded answer of some length."""
    digits = re.sub(r"[^0-9]", "", text.split("e")[0]).strip("0")
    return len(digits) >= 3 or (not any(ch.isdigit() for ch in text) and len(text) >= 12)


def answers_strings(answers, *, words: bool = True) -> set[str]:
    """Every way these answers (:class:`~gyrolab.teach.typed.answers.Answer`) could be written (see
    :func:`answer_strings`)."""
    found: set[str] = set()
    for a in answers:
        if a.kind == "number":
            value = magnitude_in(a.ours, a.unit) if a.unit else float(a.ours.magnitude)
            found |= {a.ours_text, a.ours_text.replace(".", ",")} | _number_forms(value)
        elif a.kind == "text" and words:
            found.add(a.ours)
        if a.printed is not None and (words or a.kind == "number"):
            found |= {a.printed.text, a.printed.text.replace(".", ",")}
    return {s for s in found if s and _is_distinctive(s)}


def answer_strings(task_ids, *, words: bool = True) -> set[str]:
    """Every way an answer of these tasks could be written (see the module docstring); without ``words``, the
    numbers only (a word answer — «горизонтальний» — is also a word of the statements the edition keeps)."""
    return answer_string_sets(task_ids)[1 if words else 0]


def answer_string_sets(task_ids) -> tuple[set[str], set[str]]:
    """``(answer_strings(task_ids, words=False), answer_strings(task_ids))``, each variant solved once for both."""
    numbers: set[str] = set()
    everything: set[str] = set()
    for task_id in task_ids:
        task = get_task(task_id)
        if not task.quantities:  # symbolic results only (DCMs, equations): protected by clearing every output
            continue
        for variant in task.variants:
            answers = solution_answers(task, task.solve(variant))
            numbers |= answers_strings(answers, words=False)
            everything |= answers_strings(answers)
    return numbers, everything


def _cell_texts(cell) -> list[str]:
    texts = [cell.source]
    for output in cell.get("outputs", []):
        texts.append(output.get("text", ""))
        for data in output.get("data", {}).values():
            texts.append(data if isinstance(data, str) else str(data))
    return texts


def leaks_text(found: list[tuple[int, str]]) -> str:
    """The first leaks found, for a message: «клітинка 12: «833»; клітинка 14: «0,48»».

    >>> leaks_text([(12, "833"), (14, "0,48")])
    'клітинка 12: «833»; клітинка 14: «0,48»'
    """
    shown = "; ".join(f"клітинка {k}: «{s}»" for k, s in found[:5])
    return shown + (" …" if len(found) > 5 else "")


def leaks(nb, task_ids, answers=()) -> list[tuple[int, str]]:
    """``(cell index, answer text)`` for every answer of ``task_ids`` (and every one of ``answers``, a fresh
    variant's, :mod:`gyrolab.teach.typed.fresh`) found in ``nb``'s sources or outputs — a word answer in the outputs
    only: the prose the edition keeps may use the same word (task 2.10's statement is about a «горизонтальний
    гіроскоп»; its answer, the moment's direction, is «горизонтальний» too).

    A number counts only as a whole token (``2618`` is not found inside ``26180``).
    """
    book_numbers, book_everything = answer_string_sets(task_ids)
    numbers = sorted(book_numbers | answers_strings(answers, words=False), key=len, reverse=True)
    everything = sorted(book_everything | answers_strings(answers), key=len, reverse=True)
    found = []
    for k, cell in enumerate(nb.cells):
        texts = _cell_texts(cell)
        for strings, text in ((numbers, texts[0]), (everything, "\n".join(texts[1:]))):  # the source, the outputs
            for s in strings:
                if re.search(rf"(?<![\d.,]){re.escape(s)}(?![\d])", text) and (k, s) not in found:
                    found.append((k, s))
    return found


def leaks_of(nb, numbers, everything) -> list[tuple[int, str]]:
    """Whether any of ``numbers`` shows in ``nb``'s sources or any of ``everything`` in its outputs, as :func:`leaks`
    finds them (whole tokens), with one search of each text for all the strings at once: ``(cell index, answer text)``
    for the first answer found at each place — every cell that shows one is named, not every answer it shows."""
    numbers, everything = _pattern(frozenset(numbers)), _pattern(frozenset(everything))
    found = []
    for k, cell in enumerate(nb.cells):
        texts = _cell_texts(cell)
        for pattern, text in ((numbers, texts[0]), (everything, "\n".join(texts[1:]))):
            if pattern is None:
                continue
            for match in pattern.finditer(text):
                if (k, match.group(1)) not in found:
                    found.append((k, match.group(1)))
    return found


@lru_cache(maxsize=64)
def _pattern(strings: frozenset) -> re.Pattern | None:
    """One pattern for every string, the longest first, each a whole token."""
    if not strings:
        return None
    alternatives = "|".join(re.escape(s) for s in sorted(strings, key=lambda s: (-len(s), s)))
    return re.compile(rf"(?<![\d.,])({alternatives})(?![\d])")
