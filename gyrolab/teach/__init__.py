"""The teacher's and the student's tools: answers, variants for a group, sheets and keys, self-checks, the CLI.

* :mod:`.answers` — the answers of a solved variant, as a student would write them;
* :mod:`.group` — the group list (a teacher's CSV file) parsed and checked;
* :mod:`.assign` — a balanced, reproducible assignment of variants;
* :mod:`.sheets` — the students' sheets, one template rendered to Markdown and HTML;
* :mod:`.key` — the teacher's answer key and the variant table (CSV safe for spreadsheets, HTML);
* :mod:`.assignment_folder` — what ``assign`` writes: ``для_студентів/`` and ``для_викладача/``;
* :mod:`.personal` — the students' personal notebooks: one per chapter with their tasks, the variant's data as
  quantities, work cells and self-checks fixed to the variant;
* :mod:`.practical` — the practical's shared formats (the assignment record, a personal notebook's identity, the
  recorded answers) and their readers, which read submissions as data only;
* :mod:`.output` — safe output folders: project folders refused, a manifest, written aside and swapped in;
* :mod:`.typed_numbers`, :mod:`.typed_expressions` — what a student types read with bounded cost: a number with its
  unit, a symbolic expression (every size and cost limited before sympy or pint evaluates anything);
* :mod:`.answer_check` — a typed answer judged against ours (right, imprecise, wrong unit, the book's erratum …);
* :mod:`.selfcheck` — the self-check widget;
* :mod:`.student_edition` — the chapter notebooks without solutions, with self-checks, and the leak guard;
* :mod:`.grade` — the submitted personal notebooks (and answer forms) read as data and judged: a gradebook and the problems;
* :mod:`.gradebook` — the gradebook written out: CSV for a spreadsheet and Moodle, HTML for the teacher, feedback per student;
* :mod:`.cli` — ``python -m gyrolab``, in Ukrainian: its help and argparse's own words from a gettext catalogue
  (:mod:`.argparse_uk`, ``locale/uk/LC_MESSAGES/argparse.po``).

May import: gyrolab.present, gyrolab.course, gyrolab.mechanics and gyrolab.core.
"""
