"""Which of a student's notebooks of one chapter is graded: never merged — the one with more answers of the
assigned variants; on a tie, the one modified later; on a tie again, the first by its path.  The others are
reported, with the reason of the choice.
"""

from __future__ import annotations

from gyrolab.teach.grading.model import Problems
from gyrolab.teach.grading.notebooks import Submission
from gyrolab.teach.typed.key import AnswerKey

__all__ = ["choose"]


def choose(subs: list[Submission], key: AnswerKey, record: dict, problems: Problems) -> Submission:
    """The notebook graded among a student's notebooks of one chapter (see the module docstring)."""
    for sub in subs:
        variants = record["students"][sub.number - 1]["variants"]
        sub.counted = sum(1 for (task, name) in sub.answers if key.find(task, variants[task], name) is not None)
    ranked = sorted(subs, key=lambda s: (-s.counted, -s.mtime, s.source))
    best = ranked[0]
    for other in ranked[1:]:
        if other.counted < best.counted:
            why = f"у ньому більше відповідей: {best.counted} проти {other.counted}"
        elif other.mtime < best.mtime:
            why = f"відповідей стільки ж ({best.counted}), але його змінено пізніше"
        else:
            why = f"відповідей стільки ж ({best.counted}) і час зміни той самий; обрано перший за назвою"
        problems.add(
            other.source,
            f"дублікат: ще один блокнот розділу {best.chapter} того самого студента; оцінено "
            f"«{best.source}» ({why}), цей — ні",
        )
    return best
