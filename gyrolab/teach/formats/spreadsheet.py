"""The one writer of gyrolab's CSV files (``key.csv``, ``variants.csv``, ``gradebook.csv``) and what makes them safe in
a spreadsheet of the Ukrainian locale.

The conventions, one for every file
-----------------------------------
* **The separator** is a semicolon (:data:`DELIMITER`): the list separator of the uk-UA locale, so that Excel and
  LibreOffice open the file in columns by a double click (a comma is the decimal sign there), and what Moodle's
  grade import is told («semicolon»).
* **Lines end with CR LF** (:data:`LINE_END`), as RFC 4180 says and as Excel writes; Python's :mod:`csv`, LibreOffice
  and Moodle read either ending.  One convention for every file: before issue 26 ``key.csv`` ended lines with LF and
  ``gradebook.csv`` with CR LF.
* **UTF-8 with a byte-order mark** (:data:`ENCODING`): without the mark Excel reads the letters as cp1251.
* **No formula runs**: a text cell starting with ``= + - @``, a tab or a line break gets a leading apostrophe
  (:func:`spreadsheet_safe`, OWASP's advice); a program reading the file takes it off (:func:`spreadsheet_value`).

Cells a spreadsheet would reinterpret
-------------------------------------
Opened by a double click, Excel in uk-UA turns ``1.1`` and ``2.12`` into dates (1 and 2 December), ``0123`` into
123, ``1-2`` into a date and a 16-digit number into a rounded one — whether or not the cell is quoted: a CSV cell
carries no type.  What Excel offers for text in a CSV are tricks with side effects: a cell ``="0123"`` is a formula
(LibreOffice shows it literally unless «Evaluate formulas» is ticked on import, and it is what
:func:`spreadsheet_safe` exists to defuse), and a leading apostrophe is shown, not swallowed, when a CSV is opened
(it marks text only when typed).  LibreOffice converts fewer cells (its import dialog detects dates only with
«Detect special numbers»), Excel more.  So:

* **Our own words never look like a number or a date**: a task is always written with its word, «задача 2.12»
  (:func:`task_cell`) — in the headers of ``variants.csv`` and ``gradebook.csv`` and in the task column of
  ``key.csv``, so no spreadsheet in any locale makes it a date.
* **The teacher's data stay exact**: an ID (``0123``, ``#02``) and a name are written as the group list has them,
  never decorated, because Moodle matches the ID number character by character and a program reads the files back.
  For reading IDs in a spreadsheet, ``variants.xlsx`` (:func:`xlsx_bytes`) sits beside ``variants.csv``: the same
  table in a workbook whose text cells are typed as text (and formatted ``@``), so ``0123`` stays ``0123`` and
  ``=1+1`` stays text in every spreadsheet, without an apostrophe.  A spreadsheet can open a CSV without conversions
  too: Excel's «Data → From Text/CSV» with the column typed «Text», LibreOffice's import dialog with the column
  typed «Text» (the README says so).

Examples
--------
>>> csv_text([["№", "задача 2.12"], ["1", "=1+1"]]).splitlines()
['№;задача 2.12', "1;'=1+1"]
>>> csv_text([["a"]])
'a\\r\\n'
"""

from __future__ import annotations

import csv
import datetime
import io
import re

__all__ = [
    "DELIMITER",
    "LINE_END",
    "ENCODING",
    "spreadsheet_safe",
    "spreadsheet_value",
    "task_cell",
    "csv_text",
    "xlsx_bytes",
]

#: The separator of every CSV file gyrolab writes: the list separator of the Ukrainian locale.
DELIMITER = ";"
#: The line ending of every CSV file gyrolab writes (RFC 4180).
LINE_END = "\r\n"
#: The encoding of every CSV file gyrolab writes: UTF-8 with a byte-order mark, for Excel.
ENCODING = "utf-8-sig"

_FORMULA_START = ("=", "+", "-", "@", "\t", "\r", "\n", "\uff1d", "\uff0b", "\uff0d", "\uff20")
_NUMBER = re.compile(r"[+-]?(?:\d+[.,]?\d*|[.,]\d+)(?:[eE][+-]?\d+)?")  # «-0.5», «-6,24E-02»: numbers, no formulas


def spreadsheet_safe(cell: str) -> str:
    """A CSV cell no spreadsheet runs as a formula: text starting with ``= + - @``, a tab or a line break
    (or their full-width forms) gets a leading apostrophe (OWASP's advice); a plain number is left alone.
    So does text that starts with an apostrophe, so that :func:`spreadsheet_value` can undo it.

    >>> [
    ...     spreadsheet_safe(c)
    ...     for c in ("=HYPERLINK(\\"x\\")", "@SUM(A1)", "-sin(beta)", "-0.5", "+1e-3", "-6,24E-02", "Коваль", "'a")
    ... ]
    ['\\'=HYPERLINK("x")', "'@SUM(A1)", "'-sin(beta)", '-0.5', '+1e-3', '-6,24E-02', 'Коваль', "''a"]
    """
    if cell.startswith("'") or (cell.startswith(_FORMULA_START) and not _NUMBER.fullmatch(cell)):
        return "'" + cell
    return cell


def spreadsheet_value(cell: str) -> str:
    """A cell of our CSV files as it was before :func:`spreadsheet_safe` (for a program reading them).

    >>> spreadsheet_value("'=1+1"), spreadsheet_value("''a"), spreadsheet_value("-0.5")
    ('=1+1', "'a", '-0.5')
    """
    return cell[1:] if cell.startswith("'") else cell


def task_cell(task_id: str, word: str = "задача") -> str:
    """A task number as a cell no spreadsheet reads as a date or a number: with its word.

    >>> task_cell("2.12"), task_cell("1.1", "Задача")
    ('задача 2.12', 'Задача 1.1')
    """
    return f"{word} {task_id}"


def csv_text(rows, guard: bool = True) -> str:
    """CSV lines of ``rows`` in the conventions above; with ``guard``, every cell made :func:`spreadsheet_safe`
    (without it the caller has guarded the cells that need it)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, delimiter=DELIMITER, lineterminator=LINE_END)
    writer.writerows([spreadsheet_safe(c) for c in row] if guard else row for row in rows)
    return buffer.getvalue()


def xlsx_bytes(rows, title: str) -> bytes:
    """A workbook of one sheet ``title`` holding ``rows``: a ``str`` cell as a text cell (formatted ``@``, never a
    formula, a number, a link or an error code, whatever it starts with), an ``int`` or ``float`` as a number.

    The first row is the header, frozen and bold.  Written by XlsxWriter (pandas' writer of workbooks, 2–3 times
    faster than openpyxl's write-only mode: 10 000 rows in ~0,5 s against ~1,4 s), with every time stamp at
    1 January 1980, so the same rows give the same bytes (``assign`` is reproducible to the byte).

    >>> import io, openpyxl
    >>> data = xlsx_bytes([["ID", "задача 1.1"], ["0123", "=1+1"], [7, 2.5]], "варіанти")
    >>> [[c.value for c in row] for row in openpyxl.load_workbook(io.BytesIO(data)).active.iter_rows()]
    [['ID', 'задача 1.1'], ['0123', '=1+1'], [7, 2.5]]
    """
    import xlsxwriter  # deferred: only assign's workbook needs it

    buffer = io.BytesIO()
    options = {"in_memory": True, "strings_to_numbers": False, "strings_to_formulas": False, "strings_to_urls": False}
    book = xlsxwriter.Workbook(buffer, options)
    book.set_properties({"created": _EPOCH})
    sheet = book.add_worksheet(title[:31])
    sheet.freeze_panes(1, 0)
    text, header = book.add_format({"num_format": "@"}), book.add_format({"num_format": "@", "bold": True})
    bold_number = book.add_format({"bold": True})
    for r, row in enumerate(rows):
        text_format, number_format = (header, bold_number) if r == 0 else (text, None)
        for c, value in enumerate(row):
            if isinstance(value, str):
                sheet.write_string(r, c, value, text_format)
            else:
                sheet.write_number(r, c, value, number_format)
    book.close()
    return buffer.getvalue()


#: The time stamp of every workbook gyrolab writes: Excel's own zero of a zip's clock (no clock in the file).
_EPOCH = datetime.datetime(1980, 1, 1)
