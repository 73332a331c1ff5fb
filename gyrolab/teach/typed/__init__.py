"""Typed answers: what a student types, read with bounded cost, and judged against our answers.

* :mod:`.limits` — the limits of what is read, the errors, tokens and literals every reader shares;
* :mod:`.numbers` — a number with its unit (``"7,29·10^-5 Н·м"``);
* :mod:`.expressions` — a symbolic expression (``"a·cos(b) + c²"``), every size and cost limited before sympy;
* :mod:`.answers` — the answers of a solved variant, as a student would write them;
* :mod:`.judge` — a typed answer judged against ours (right, imprecise, wrong unit, the book's erratum …).

May import: gyrolab.present and below; nothing else of gyrolab.teach.
"""
