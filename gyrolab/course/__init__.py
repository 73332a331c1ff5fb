"""The practicum: each chapter's tasks, numbered formulas and errata proofs; the formula sheet; the planet data.

* :mod:`.planets` — the planet tables of both seeds, their differences and self-consistency;
* :mod:`.chapter1` … :mod:`.chapter4` — one package per chapter, all of one template: ``formulas``, ``tasks``,
  ``derivations``, ``errata`` modules (a part a chapter lacks is absent), and the chapter's manifest in its
  ``__init__``: ``TASKS``, ``FORMULAS``, ``DERIVED_FORMULAS``, ``PROOFS``;
* :mod:`.formula_sheet` — the lecture formula sheet transcribed and compared with our derivations;
* :mod:`.experiments` — the full motion simulated beside the approximate formulas of chapters 2 and 4;
* :mod:`.confirmations` — each qualitative answer (tasks 2.14–2.16, 4.3–4.20) set beside the full model's
  motion, or why no model of gyrolab applies;
* :mod:`.registry` — the chapters (``CHAPTERS``) and every task in the book's order (an explicit list, never an
  import side effect);
* :mod:`.formulas` — the formula index: every numbered equation, and every formula of the chapters' manifests;
* :mod:`.errata` — every text erratum's proof (an explicit list).

May import: gyrolab.mechanics and gyrolab.core.
"""
