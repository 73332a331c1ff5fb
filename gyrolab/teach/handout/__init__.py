"""Handing out: a balanced, reproducible assignment of variants and everything written for it.

* :mod:`.assign` — the assignment of variants to a group, a task or variant found by what a teacher types;
* :mod:`.sheets` — the students' sheets, one template rendered to Markdown and HTML;
* :mod:`.key` — the teacher's answer key and the variant table (CSV safe for spreadsheets, HTML);
* :mod:`.personal` — the students' personal notebooks: one per chapter with their tasks, the variant's data as
  quantities, work cells and self-checks fixed to the variant;
* :mod:`.folder` — what ``assign`` writes: ``для_студентів/`` and ``для_викладача/``;
* :mod:`.guide` — the student's first step (how to open one's folder; saving and renaming), one Markdown text for the
  README and the personal notebooks.

May import: gyrolab.teach.passes, gyrolab.teach.formats, gyrolab.teach.typed, gyrolab.present and below.
"""
