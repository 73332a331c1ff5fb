"""Passes over the chapter notebooks: the student edition (no solutions, self-checks instead) and the leak check.

* :mod:`.student_edition` — the chapter notebooks without solutions, with self-checks, and the leak guard.

May import: gyrolab.teach.typed, gyrolab.present and below; nothing of handing out or grading.
"""
