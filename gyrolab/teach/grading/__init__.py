"""Grading: the submitted personal notebooks (and answer forms) read as data and judged; the gradebook written out.

* :mod:`.model` — the gradebook: verdicts, task and student grades, the problems met;
* :mod:`.text` — text from a submission made safe to show;
* :mod:`.files` — the submissions folder walked: hidden files skipped, links not followed, sizes bounded;
* :mod:`.notebooks` — a submitted notebook validated: whose it is, which chapter, the answers of its variants;
* :mod:`.forms` — the teacher's answer forms (CSV) parsed;
* :mod:`.duplicates` — which of a student's notebooks of one chapter is graded;
* :mod:`.grade` — the grading loop: :func:`~.grade.grade_submissions`;
* :mod:`.gradebook` — the gradebook written out: CSV for a spreadsheet and Moodle, HTML for the teacher, feedback
  per student.

May import: gyrolab.teach.handout and below (never the self-check).
"""
