"""The teacher's and the student's tools, by subsystem: typed answers, handing out, notebook passes, grading.

* :mod:`.typed` — what a student types, read with bounded cost and judged against our answers;
* :mod:`.formats` — the practical's shared formats: the assignment record, the group list, the documents' frame;
* :mod:`.passes` — passes over the chapter notebooks: the student edition and the leak check;
* :mod:`.handout` — handing out: variants for a group, sheets, the key, personal notebooks, the assignment folder;
* :mod:`.grading` — the submitted notebooks and answer forms read as data and judged; the gradebook written out;
* :mod:`.selfcheck` — the self-check widget a student's notebook calls (``from gyrolab.teach.selfcheck import
  self_check``: the line every handed-out notebook holds, so the module keeps its name); beside it
  :mod:`.kernel_notebook` (which notebook the kernel runs for, asked of the Jupyter server) and :mod:`.saving` (the
  server's pre-save hook: a saved self-check keeps its record and a note, not a widget without a kernel).

Inside teach, imports point down: grading and the self-check → handing out → notebook passes and the shared formats
→ typed answers (import-linter's contracts in ``pyproject.toml``).  The command line is :mod:`gyrolab.cli`, above.

May import: gyrolab.present, gyrolab.course, gyrolab.mechanics and gyrolab.core.
"""
