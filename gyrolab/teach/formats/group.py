"""The group list: the students of a group, read from the CSV file a teacher keeps.

The format
----------
A CSV file (UTF-8, with or without a byte-order mark) whose first line is a header.
The separator is a comma, a semicolon (what a spreadsheet in the Ukrainian locale
saves) or a tab, whichever the header uses.  Two columns are recognised, in any order
and any letter case; other columns are ignored:

* the student's name: ``name``, ``ПІБ``, ``ім'я`` or ``студент``;
* the student's ID (record-book number, e-mail…): ``id``, ``номер`` or ``№``.

At least one of them must be present, and every row must fill each recognised
column.  A cell's runs of white space count as one space, and its letters are
compared in Unicode's composed form (NFC), so a name typed twice in two ways is one
name.  IDs must be unique; without an ID column, names must be (either compared
regardless of letter case).  A name or an ID may hold any letters of any script, but
no control character.  Blank lines and lines starting with ``#`` are skipped (a name
that starts with ``#`` must be quoted).  Lines end with LF, CR LF or CR only.  The order
of the rows is the order of the list: neighbours in it get different variants.

Examples
--------
>>> [s.label for s in parse_group("ПІБ;Група\\nКоваль Анна;ЛА-31\\n\\nМельник  Петро;ЛА-31\\n")]
['Коваль Анна', 'Мельник Петро']
>>> parse_group("name\\n")
Traceback (most recent call last):
...
gyrolab.teach.formats.group.EmptyGroupError: список групи: у списку немає студентів (лише заголовок)

The messages are Ukrainian (the teacher reads them on the command line) and name the file and the line.
"""

from __future__ import annotations

import csv
import re
import unicodedata
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "Student",
    "student_label",
    "GroupFileError",
    "EmptyGroupError",
    "NAME_HEADERS",
    "ID_HEADERS",
    "parse_group",
    "read_group",
]

#: Header names of the name column and of the ID column (compared in lower case).
NAME_HEADERS = ("name", "піб", "ім'я", "ім’я", "студент")
ID_HEADERS = ("id", "номер", "№")
#: What a column or a cell is, in the messages.
_WHAT_UK = {"name": "ім’я", "ID": "ID"}
_COLUMNS_UK = {"name": "імен", "ID": "ідентифікаторів"}

#: The longest file-name part (UTF-8 bytes) a student gives a sheet: with the number and the extension the
#: name stays well under the 255 bytes every common file system allows.
SLUG_BYTES = 120


class GroupFileError(ValueError):
    """The group list is malformed; the one-line message names the line and what is wrong."""


class EmptyGroupError(GroupFileError):
    """The group list has no students."""


def student_label(name: str, sid: str) -> str:
    """How a student is named to a reader: ``"Іваненко Іван (KV-01)"``, or whichever of the two is known.

    >>> student_label("Іваненко Іван", "KV-01"), student_label("", "KV-01")
    ('Іваненко Іван (KV-01)', 'KV-01')
    """
    return f"{name} ({sid})" if name and sid else name or sid


@dataclass(frozen=True)
class Student:
    """One student of the group list: the line it came from, the name and the ID (either may be empty)."""

    line: int
    name: str = ""
    id: str = ""

    @property
    def label(self) -> str:
        """``"Іваненко Іван (KV-01)"``, or whichever of the two is known (:func:`student_label`)."""
        return student_label(self.name, self.id)

    def slug(self) -> str:
        """A file-name part: letters, digits and ``-`` of the ID (or the name), other runs as ``_``.

        At most :data:`SLUG_BYTES` bytes of UTF-8, cut at a letter's boundary.

        >>> Student(2, "Іваненко Іван", "").slug(), Student(3, "", "KV/01").slug()
        ('Іваненко_Іван', 'KV_01')
        >>> len(Student(4, "Я" * 200).slug().encode())
        120
        """
        text = unicodedata.normalize("NFC", self.id or self.name)
        slug = re.sub(r"[^\w-]+", "_", text).strip("_")
        slug = slug.encode()[:SLUG_BYTES].decode(errors="ignore").rstrip("_")
        return slug or "student"


# --------------------------------------------------------------------- parsing

_LINE_BREAK = re.compile(r"\r\n|\r|\n")


def _delimiter(header_line: str) -> str:
    counts = {d: header_line.count(d) for d in (",", ";", "\t")}
    best = max(counts, key=counts.get)
    return best if counts[best] else ","


def _find_column(header: list[str], names: tuple[str, ...], what: str, source: str, line: int) -> int | None:
    found = [i for i, cell in enumerate(header) if cell.strip().lower() in names]
    if len(found) > 1:
        raise GroupFileError(
            f"{source}, рядок {line}: у заголовку кілька стовпців {_COLUMNS_UK[what]} ({len(found)}); залиште один"
        )
    return found[0] if found else None


def _data_lines(text: str):
    """(line number, line) of the lines that are neither blank nor comments."""
    for number, line in enumerate(_LINE_BREAK.split(text), start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            yield number, line


def _record(line: str, delimiter: str, source: str, number: int) -> list[str]:
    try:
        rows = list(csv.reader([line], delimiter=delimiter, strict=True))
    except csv.Error:
        raise GroupFileError(
            f"{source}, рядок {number}: рядок не розбирається на комірки CSV (перевірте лапки)"
        ) from None
    return [cell.strip() for cell in rows[0]] if rows else []


def _clean(cell: str, what: str, source: str, number: int) -> str:
    """The cell in NFC with single spaces; a control character (or a lone surrogate) is an error."""
    text = " ".join(unicodedata.normalize("NFC", cell).split())
    for ch in text:
        if unicodedata.category(ch) in ("Cc", "Cs") or (0xFDD0 <= ord(ch) <= 0xFDEF) or (ord(ch) & 0xFFFE) == 0xFFFE:
            raise GroupFileError(f"{source}, рядок {number}: {_WHAT_UK[what]} містить керівний символ U+{ord(ch):04X}")
    return text


def parse_group(text: str, source: str = "список групи") -> tuple[Student, ...]:
    """The students of a group list given as text (the format is in the module docstring).

    Parameters
    ----------
    text : str
        The CSV text.
    source : str
        Named in error messages (the file name).

    Raises
    ------
    GroupFileError
        If there is no header, no recognised column, a row of the wrong length, an empty
        name or ID, a control character, or a duplicate; the message names the line.
    EmptyGroupError
        If there are no students.

    Examples
    --------
    >>> parse_group("name,id\\nКоваль Анна,1\\nМельник Петро\\n", "group.csv")
    Traceback (most recent call last):
    ...
    gyrolab.teach.formats.group.GroupFileError: group.csv, рядок 3: комірок у рядку — 1, а стовпців у заголовку — 2
    (name, id)
    """
    text = text.removeprefix("\ufeff")
    lines = list(_data_lines(text))
    if not lines:
        raise EmptyGroupError(f"{source}: файл порожній (перший рядок має бути заголовком, наприклад «ПІБ;ID»)")
    (header_number, header_line), *rows = lines
    delimiter = _delimiter(header_line)
    header = _record(header_line, delimiter, source, header_number)
    name_col = _find_column(header, NAME_HEADERS, "name", source, header_number)
    id_col = _find_column(header, ID_HEADERS, "ID", source, header_number)
    if name_col is None and id_col is None:
        raise GroupFileError(
            f"{source}, рядок {header_number}: у заголовку «{header_line.strip()[:80]}» немає ні стовпця імен "
            f"({', '.join(NAME_HEADERS)}), ні стовпця ідентифікаторів ({', '.join(ID_HEADERS)})"
        )
    students = [_student(number, line, delimiter, header, name_col, id_col, source) for number, line in rows]
    if not students:
        raise EmptyGroupError(f"{source}: у списку немає студентів (лише заголовок)")
    _check_unique(students, "id" if id_col is not None else "name", source)
    return tuple(students)


def _student(number, line, delimiter, header, name_col, id_col, source) -> Student:
    cells = _record(line, delimiter, source, number)
    if len(cells) != len(header) and not (len(cells) > len(header) and not any(cells[len(header) :])):
        raise GroupFileError(
            f"{source}, рядок {number}: комірок у рядку — {len(cells)}, а стовпців у заголовку — "
            f"{len(header)} ({', '.join(header)})"
        )
    found = {}
    for col, what in ((name_col, "name"), (id_col, "ID")):
        if col is not None:
            found[what] = _clean(cells[col], what, source, number)
            if not found[what]:
                raise GroupFileError(f"{source}, рядок {number}: не заповнено стовпець «{header[col]}»")
    return Student(number, found.get("name", ""), found.get("ID", ""))


def _check_unique(students, field: str, source: str) -> None:
    """One pass with a dictionary: linear in the group's size."""
    seen: dict[str, int] = {}
    for s in students:
        value = getattr(s, field)
        key = value.casefold()
        if key in seen:
            what, advice = ("ID", "") if field == "id" else ("ім’я", " (додайте стовпець ID, щоб розрізнити студентів)")
            raise GroupFileError(f"{source}, рядок {s.line}: {what} «{value}» уже є в рядку {seen[key]}{advice}")
        seen[key] = s.line


def read_group(path) -> tuple[Student, ...]:
    """The students of the group list in the CSV file ``path`` (see :func:`parse_group`).

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    GroupFileError
        If the file is not UTF-8 text or is malformed.
    """
    path = Path(path)
    data = path.read_bytes()
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise GroupFileError(
            f"{path}, рядок {line}: не текст у кодуванні UTF-8 (збережіть список як «CSV UTF-8»)"
        ) from None
    return parse_group(text, str(path))
