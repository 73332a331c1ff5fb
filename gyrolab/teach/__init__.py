"""The teacher's and the student's tools: answers, variants for a group, sheets and keys, self-checks, the CLI.

* :mod:`.answers` — the answers of a solved variant, as a student would write them;
* :mod:`.group` — the group list (a teacher's CSV file) parsed and checked;
* :mod:`.assign` — a balanced, reproducible assignment of variants;
* :mod:`.sheets` — the students' sheets, one template rendered to Markdown and HTML;
* :mod:`.key` — the teacher's answer key and the variant table (CSV safe for spreadsheets, HTML);
* :mod:`.assignment_folder` — what ``assign`` writes: ``для_студентів/`` and ``для_викладача/``;
* :mod:`.output` — safe output folders: project folders refused, a manifest, written aside and swapped in;
* :mod:`.typed_numbers`, :mod:`.typed_expressions` — what a student types read with bounded cost: a number with its
  unit, a symbolic expression (every size and cost limited before sympy or pint evaluates anything);
* :mod:`.answer_check` — a typed answer judged against ours (right, imprecise, wrong unit, the book's erratum …);
* :mod:`.selfcheck` — the self-check widget;
* :mod:`.student_edition` — the chapter notebooks without solutions, with self-checks, and the leak guard;
* :mod:`.cli` — ``python -m gyrolab``.

May import: gyrolab.present, gyrolab.course, gyrolab.mechanics and gyrolab.core.
"""
