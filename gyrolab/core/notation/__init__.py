"""The notation of the workbook: how everything a reader, a student or a teacher sees is written — in one place.

One printer family for every surface (views, errata cards, reports, figures, the self-check, sheets, the key,
personal notebooks, feedback, the gradebook, the command line), as sympy's physics printing is one family for
every display of its notation:

* :mod:`.locale` — the locale (Ukrainian, CLDR through Babel) and its symbols: decimal comma, minus sign, grouping;
* :mod:`.tex` — simple TeX as Unicode text and HTML (Greek letters, scripts, accents, functions: tg, ctg);
* :mod:`.units` — units by their Ukrainian SI names (Дж, Н·м, Гц, кг·м²/с);
* :mod:`.words` — nouns that agree with a numeral (Babel's plural rules: «54 надруковані відповіді», «1,5 раза»),
  and a sentence's capital letter;
* :mod:`.numbers` — numbers as a reader writes them (the decimal comma, ·10ⁿ by one rule, thousands grouped,
  a column's scale folded in), inside formulas too, and as a spreadsheet reads them;
* :mod:`.symbols` — a quantity's symbol (base, subscript, accent) in TeX, text, HTML and as a Python name, and the
  table of the book's symbols;
* :mod:`.expressions` — formulas in TeX for MathJax and in Unicode mathematics for plain text.

Import what you write with from the module that writes it (``from gyrolab.core.notation.numbers import
reader_number``); nothing else in gyrolab formats a number, a symbol, a unit or a counted noun for a reader.

May import: gyrolab.core.units (the registry) and nothing else of gyrolab; Babel, sympy, pint.
"""
