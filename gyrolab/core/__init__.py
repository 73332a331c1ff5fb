"""The spine of the workbook: what every task, answer and erratum is made of — no physics, no practicum.

* :mod:`.units` — the one pint registry;
* :mod:`.notation` — how everything a reader sees is written, for every layer: numbers (decimal comma, ·10ⁿ by one
  rule, the minus sign), units by their Ukrainian names, symbols (TeX, text, HTML, Python name; the table of the
  book's symbols), formulas in TeX and in Unicode, nouns agreeing with numerals (Babel's plural rules);
* :mod:`.printed` — numbers as the book prints them, with their printed precision;
* :mod:`.tables` — the book's tables (``gyrolab/data/*.csv``, units in the headers);
* :mod:`.formula` — :class:`~.formula.Formula`: a relation typeset, substituted and evaluated on quantities;
* :mod:`.derivation` — step-by-step symbolic derivations whose identities are checked;
* :mod:`.task` — :class:`~.task.Task`, :class:`~.task.Solution`, :class:`~.task.Calculation`;
* :mod:`.check` — every printed answer against ours; :mod:`.errata` — errata as data;
* :mod:`.cache` — the derivation cache on disk; :mod:`.invariants` — what gyrolab raises when its own invariant fails;
* :mod:`.folders` — safe output folders: project folders refused, a manifest, written aside and swapped in.
* :mod:`.jsontext` — JSON text in the indented layout of notebooks and manifests, as ``json.dumps`` writes it.

May import: nothing else of gyrolab (numpy, sympy, pint, Babel only).
"""
