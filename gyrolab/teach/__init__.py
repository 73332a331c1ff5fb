"""The teacher's and the student's tools: answers, variants for a group, sheets and keys, self-checks, the CLI.

* :mod:`.answers` — the answers of a solved variant, as a student would write them;
* :mod:`.assign` — a balanced, reproducible assignment of variants, the sheets and the answer key;
* :mod:`.selfcheck` — a typed answer judged (number with unit, word, or expression) and its widget;
* :mod:`.student_edition` — the chapter notebooks without solutions, with self-checks, and the leak guard;
* :mod:`.cli` — ``python -m gyrolab``.

May import: gyrolab.present, gyrolab.course, gyrolab.mechanics and gyrolab.core.
"""
