"""The group list: the students of a group, read from the file a teacher has — as an office or Moodle gives it.

The format
----------
A table whose header row names the columns, saved as CSV (or tab-separated text) or as an Excel workbook (``.xlsx``).

* **Encodings** (CSV): UTF-8 with or without a byte-order mark, UTF-16 with one (Excel's «Unicode text»: UTF-16 LE,
  tabs) and, when the bytes are not UTF-8, cp1251 (what Excel saves as «CSV» on a Ukrainian Windows).  Which one was
  read is said (:attr:`GroupList.notes`).  A file with NUL bytes that is not UTF-16 is refused as not text.
* **Separators** (CSV): a comma, a semicolon (what a spreadsheet in the Ukrainian locale saves) or a tab: the one
  under which a header row is found.  The whole text is read by Python's :mod:`csv`, so a quoted cell may hold the
  separator, quotes and line breaks.
* **Workbooks**: the first worksheet, or the one named (or numbered from 1) by ``sheet``; read through openpyxl in
  read-only mode, at most :data:`MAX_ROWS` rows of :data:`MAX_COLUMNS` columns; formulas give their saved values.
* **The header** is the first row that names a column below; rows above it (a title such as «Список групи ЛА-31»)
  are skipped, each said with its line.  Header words are compared without letter case, dots, brackets and hyphens,
  with any apostrophe (' ’ ʼ ‘ `) as one:

  - the name: :data:`NAME_HEADERS` («ПІБ», «П.І.Б.», «ПІП», «ПІБ студента», «Прізвище та ім’я», «Студент(ка)»,
    «Ім’я» alone, «name»…); or its parts :data:`SURNAME_HEADERS`, :data:`GIVEN_HEADERS`,
    :data:`PATRONYMIC_HEADERS` («Прізвище», «Ім’я», «По батькові»; Moodle's «Last name», «First name»), joined in
    that order (surname, name, patronymic) into one name;
  - the ID: :data:`ID_HEADERS` («ID», «Номер залікової книжки», «Залікова книжка», Moodle's «ID number» and
    «Індивідуальний номер»…); without one, an e-mail column (:data:`EMAIL_HEADERS`, Moodle's «Email address»,
    «Електронна пошта») is the ID — also when the ID column is present but empty in every row (Moodle's «ID
    number» of a site that does not fill it);
  - a row number («№», «№ з/п», «N», «No»: :data:`ROW_NUMBER_HEADERS`) is never an ID: it is ignored, like every
    other column (a group, a phone…).

  So Moodle's participants export (Participants → select all → «Download table data as» CSV or Excel) is a group
  list as it is: «First name», «Last name» (or «Ім’я», «Прізвище»), «ID number», «Email address», «Groups».
* **Rows**: every row must fill the name (at least one of its parts) and the ID where the list has them.  A row
  whose cells are all empty (Excel's trailing ``;;;``) is skipped, and the skipped lines are said in one note.  There
  are no comment lines: a cell starting with ``#`` is data (``#02`` is an ID).  A cell's runs of white space (a line
  break too) count as one space; letters are compared in Unicode's composed form (NFC).  IDs must be unique;
  without an ID column, names must be (either compared regardless of letter case).  No control characters.  The
  order of the rows is the order of the list: neighbours in it get different variants.
* **Bounds**: a file of at most :data:`MAX_BYTES` (CSV) or :data:`MAX_XLSX_BYTES` (xlsx) bytes, a regular file
  (a folder, a device such as ``/dev/zero`` or a pipe is refused before anything is read), at most
  :data:`MAX_ROWS` students.

Examples
--------
>>> [s.label for s in parse_group("ПІБ;Група\\nКоваль Анна;ЛА-31\\n\\nМельник  Петро;ЛА-31\\n")]
['Коваль Анна', 'Мельник Петро']
>>> [s.label for s in parse_group("№;Прізвище;Ім’я;По батькові;Номер залікової книжки\\n1;Коваль;Анна;Петрівна;#02\\n")]
['Коваль Анна Петрівна (#02)']
>>> parse_group("name\\n")
Traceback (most recent call last):
...
gyrolab.teach.formats.group.EmptyGroupError: список групи: у списку немає студентів (лише заголовок)

The messages are Ukrainian (the teacher reads them on the command line) and name the file and the line.
"""

from __future__ import annotations

import codecs
import csv
import io
import os
import re
import stat
import unicodedata
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

__all__ = [
    "Student",
    "student_label",
    "GroupFileError",
    "EmptyGroupError",
    "GroupList",
    "NAME_HEADERS",
    "SURNAME_HEADERS",
    "GIVEN_HEADERS",
    "PATRONYMIC_HEADERS",
    "ID_HEADERS",
    "EMAIL_HEADERS",
    "ROW_NUMBER_HEADERS",
    "MAX_BYTES",
    "MAX_XLSX_BYTES",
    "MAX_ROWS",
    "MAX_COLUMNS",
    "header_key",
    "parse_group",
    "read_group",
    "read_group_list",
]

#: The header words of each column, as :func:`header_key` writes them (lower case, one apostrophe, no dots).
NAME_HEADERS = frozenset(
    {
        "name",
        "full name",
        "fullname",
        "student",
        "піб",
        "піп",
        "піб студента",
        "піб студентки",
        "піп студента",
        "прізвище ім'я по батькові",
        "прізвище ім'я та по батькові",
        "прізвище та ім'я",
        "прізвище і ім'я",
        "прізвище ім'я",
        "прізвище та ініціали",
        "ім'я та прізвище",
        "повне ім'я",
        "студент",
        "студентка",
        "студент ка",
        "студенти",
        "здобувач",
        "здобувач освіти",
        "ім'я",  # alone; beside a surname column it is the given name
    }
)
SURNAME_HEADERS = frozenset({"прізвище", "last name", "lastname", "surname", "family name"})
GIVEN_HEADERS = frozenset({"ім'я", "first name", "firstname", "given name"})
PATRONYMIC_HEADERS = frozenset({"по батькові", "middle name", "middlename", "patronymic"})
ID_HEADERS = frozenset(
    {
        "id",
        "номер",
        "id number",
        "idnumber",
        "ідентифікаційний номер",
        "індивідуальний номер",
        "ідентифікатор",
        "номер залікової книжки",
        "номер залікової",
        "№ залікової книжки",
        "№ залікової",
        "залікова книжка",
        "залікова",
        "залікова книжка №",
        "номер студентського квитка",
        "студентський квиток",
        "шифр",
    }
)
EMAIL_HEADERS = frozenset(
    {"email", "e mail", "email address", "електронна пошта", "адреса електронної пошти", "ел пошта", "пошта"}
)
ROW_NUMBER_HEADERS = frozenset({"№", "№ з п", "№ п п", "з п", "п п", "n", "no", "nr", "#", "порядковий номер"})

#: The largest CSV group list read (bytes): 10 000 students with long names are about 1 MB.
MAX_BYTES = 5 * 1024 * 1024
#: The largest workbook read (bytes), and the most its parts may hold unpacked.
MAX_XLSX_BYTES = 20 * 1024 * 1024
_MAX_XLSX_UNPACKED = 200 * 1024 * 1024
_MAX_XLSX_PARTS = 10_000
#: The most rows (students and skipped rows together) and columns read.
MAX_ROWS = 50_000
MAX_COLUMNS = 100
#: Where the header may be: within the first rows that are not empty.
_HEADER_WITHIN = 20

#: What a column or a cell is, in the messages.
_WHAT_UK = {"name": "ім’я", "ID": "ID"}
_COLUMNS_UK = {
    "name": "імен",
    "surname": "прізвищ",
    "given": "імен",
    "patronymic": "по батькові",
    "ID": "ідентифікаторів",
    "email": "електронних адрес",
}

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


def _slug_part(text: str) -> str:
    return re.sub(r"[^\w-]+", "_", unicodedata.normalize("NFC", text)).strip("_")


def _cut(slug: str, limit: int) -> str:
    return slug.encode()[: max(limit, 0)].decode(errors="ignore").rstrip("_")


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
        """A file-name part: the name, then the ID, as letters, digits and ``-`` (other runs as ``_``).

        At most :data:`SLUG_BYTES` bytes of UTF-8, cut at a letter's boundary; a long name is cut before the ID
        is, so the ID stays whole (up to the limit).

        >>> Student(2, "Іваненко Іван", "").slug(), Student(3, "", "KV/01").slug()
        ('Іваненко_Іван', 'KV_01')
        >>> Student(4, "Коваль Анна", "221041").slug()
        'Коваль_Анна_221041'
        >>> len(Student(5, "Я" * 200).slug().encode()), Student(6, "Я" * 200, "KV-01").slug()[-7:]
        (120, 'Я_KV-01')
        """
        name, sid = _slug_part(self.name), _cut(_slug_part(self.id), SLUG_BYTES)
        if name and sid:
            name = _cut(name, SLUG_BYTES - len(sid.encode()) - 1)
        slug = "_".join(part for part in (name, sid) if part)
        return _cut(slug, SLUG_BYTES) or "student"


@dataclass(frozen=True)
class GroupList:
    """A group list as read: the students, what the file was (``"CSV, UTF-8"``) and the notes to say.

    ``notes`` are Ukrainian lines for the teacher: the encoding and separator read, the rows skipped (each with its
    line), the column taken as the ID.
    """

    students: tuple[Student, ...]
    form: str = "CSV"
    notes: tuple[str, ...] = field(default=())


# --------------------------------------------------------------------- header words

_APOSTROPHES = str.maketrans({c: "'" for c in "’ʼ‘`´ʹ′"})


def header_key(cell) -> str:
    """A header cell as the header tables hold it: NFC, lower case, one apostrophe, dots, brackets, slashes,
    hyphens, commas and underscores as spaces (a dot between letters as nothing), single spaces.

    >>> [header_key(h) for h in ("П.І.Б.", "Студент(ка)", "Прізвище та ім’я", "№ з/п", " Ім\u02bcя ", "E-mail")]
    ['піб', 'студентка', "прізвище та ім'я", '№ з п', "ім'я", 'e mail']
    """
    text = unicodedata.normalize("NFC", str(cell)).casefold().translate(_APOSTROPHES)
    text = re.sub(r"\((\w{1,3})\)", r"\1", text)  # «Студент(ка)» → «студентка»
    text = re.sub(r"(?<=\w)\.(?=\w)", "", text)  # «П.І.Б.» → «піб»
    text = re.sub(r"[.()\[\]/\\,_:;\-–—]+", " ", text)
    return " ".join(text.split())


@dataclass(frozen=True)
class _Columns:
    name: int | None = None
    surname: int | None = None
    given: int | None = None
    patronymic: int | None = None
    id: int | None = None
    email: int | None = None

    @property
    def names(self) -> tuple[int, ...]:
        if self.name is not None:
            return (self.name,)
        return tuple(c for c in (self.surname, self.given, self.patronymic) if c is not None)

    @property
    def any(self) -> bool:
        return bool(self.names) or self.id is not None or self.email is not None


def _columns(header: list[str], source: str, line: int) -> _Columns:
    keys = [header_key(cell) for cell in header]
    has_surname = any(k in SURNAME_HEADERS for k in keys)

    def kind(k: str) -> str | None:
        if k in SURNAME_HEADERS:
            return "surname"
        if k in GIVEN_HEADERS and has_surname:
            return "given"
        if k in PATRONYMIC_HEADERS:
            return "patronymic"
        if k in NAME_HEADERS:
            return "name"
        if k in ID_HEADERS:
            return "ID"
        if k in EMAIL_HEADERS:
            return "email"
        return None

    found: dict[str, list[int]] = {}
    for i, k in enumerate(keys):
        what = kind(k)
        if what is not None:
            found.setdefault(what, []).append(i)
    for what, where in found.items():
        if len(where) > 1:
            raise GroupFileError(
                f"{source}, рядок {line}: у заголовку кілька стовпців {_COLUMNS_UK[what]} ({len(where)}: "
                f"{', '.join('«' + header[i] + '»' for i in where)}); залиште один"
            )
    one = {what: where[0] for what, where in found.items()}
    return _Columns(
        one.get("name"), one.get("surname"), one.get("given"), one.get("patronymic"), one.get("ID"), one.get("email")
    )


# --------------------------------------------------------------------- reading rows


def _clean(cell: str, what: str, source: str, number: int) -> str:
    """The cell in NFC with single spaces; a control character (or a lone surrogate) is an error."""
    text = " ".join(unicodedata.normalize("NFC", cell).split())
    for ch in text:
        if unicodedata.category(ch) in ("Cc", "Cs") or (0xFDD0 <= ord(ch) <= 0xFDEF) or (ord(ch) & 0xFFFE) == 0xFFFE:
            raise GroupFileError(f"{source}, рядок {number}: {_WHAT_UK[what]} містить керівний символ U+{ord(ch):04X}")
    return text


def _csv_records(text: str, delimiter: str, source: str):
    """(first line, cells) of each record of ``text``: the whole text through :mod:`csv`, so that a quoted cell
    may hold line breaks; at most :data:`MAX_ROWS` records that are not empty."""
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter, strict=True)
    start, count = 1, 0
    while True:
        try:
            cells = next(reader)
        except StopIteration:
            return
        except csv.Error as exc:
            where = "лапки не закрито до кінця файлу" if "unexpected end" in str(exc) else "перевірте лапки"
            raise GroupFileError(f"{source}, рядок {start}: рядок не розбирається на комірки CSV ({where})") from None
        if any(c.strip() for c in cells):
            count += 1
            if count > MAX_ROWS:
                raise GroupFileError(f"{source}: у списку понад {MAX_ROWS} рядків — це не список групи")
        yield start, [c.strip() for c in cells]
        start = reader.line_num + 1


def _find_header(records, source: str):
    """The header's line, cells and columns, the rows above it, and an iterator over the rest."""
    above = []
    for line, cells in records:
        if not any(cells):
            continue
        columns = _columns(cells, source, line)
        if columns.any:
            return line, cells, columns, above
        above.append((line, cells))
        if len(above) >= _HEADER_WITHIN:
            break
    return None, None, None, above


def _no_header_error(source: str, above) -> GroupFileError:
    if not above:
        return EmptyGroupError(f"{source}: файл порожній (перший рядок має бути заголовком, наприклад «ПІБ;ID»)")
    line, cells = above[0]
    shown = "; ".join(c for c in cells if c)[:80]
    return GroupFileError(
        f"{source}, рядок {line}: у заголовку «{shown}» немає ні стовпця імен (ПІБ, Прізвище та ім’я, Студент…), "
        "ні стовпця ідентифікаторів (ID, Номер залікової книжки, електронна пошта…)"
    )


def _ranges(lines: list[int]) -> str:
    """``[3, 4, 5, 9]`` → ``"3–5, 9"``."""
    parts, start, prev = [], None, None
    for n in lines + [None]:
        if start is not None and n == prev + 1:
            prev = n
            continue
        if start is not None:
            parts.append(f"{start}–{prev}" if prev > start else str(start))
        start = prev = n
    return ", ".join(parts)


def _students_of(records, source: str) -> tuple[tuple[Student, ...], list[str]]:
    records = iter(records)
    header_line, header, cols, above = _find_header(records, source)
    if header is None:
        raise _no_header_error(source, above)
    notes = [
        f"рядок {line} («{'; '.join(c for c in cells if c)[:60]}») — над заголовком, пропущено" for line, cells in above
    ]
    blank: list[int] = []
    rows = []
    for line, cells in records:
        if not any(cells):
            blank.append(line)
            continue
        width = len(cells) if len(cells) <= len(header) else len(header) + (1 if any(cells[len(header) :]) else 0)
        if width != len(header) and not (width < len(header) and not any(header[width:])):
            raise GroupFileError(
                f"{source}, рядок {line}: комірок у рядку — {len(cells)}, а стовпців у заголовку — "
                f"{len(header)} ({', '.join(header)})"
            )
        rows.append((line, cells))
    if blank:
        notes.append(f"порожні рядки пропущено: {_ranges(blank)}")
    id_col = cols.id
    if id_col is not None and cols.email is not None and rows and not any(_cell(c, id_col) for _, c in rows):
        notes.append(f"стовпець «{header[id_col]}» порожній: ідентифікатором узято «{header[cols.email]}»")
        id_col = cols.email
    elif id_col is None and cols.email is not None:
        id_col = cols.email
        notes.append(f"ідентифікатором узято стовпець «{header[id_col]}»")
    students = [_student(line, cells, header, cols.names, id_col, source) for line, cells in rows]
    if not students:
        raise EmptyGroupError(f"{source}: у списку немає студентів (лише заголовок)")
    _check_unique(students, "id" if id_col is not None else "name", source)
    return tuple(students), notes


def _cell(cells: list[str], col: int) -> str:
    return cells[col] if col < len(cells) else ""


def _student(number, cells, header, name_cols, id_col, source) -> Student:
    name = ""
    if name_cols:
        name = " ".join(p for p in (_clean(_cell(cells, c), "name", source, number) for c in name_cols) if p)
        if not name:
            columns = ", ".join(f"«{header[c]}»" for c in name_cols)
            raise GroupFileError(f"{source}, рядок {number}: не заповнено стовпець {columns}")
    sid = ""
    if id_col is not None:
        sid = _clean(_cell(cells, id_col), "ID", source, number)
        if not sid:
            raise GroupFileError(f"{source}, рядок {number}: не заповнено стовпець «{header[id_col]}»")
    return Student(number, name, sid)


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


def _delimiter(text: str, source: str) -> str:
    """The separator under which a header row is found in the first rows (the most columns wins; a tie goes to the
    comma), else the one those rows use most."""
    head = "\n".join(text.splitlines()[: _HEADER_WITHIN * 2])
    best, width = ",", 0
    for d in (",", ";", "\t"):  # a tie (one column) goes to the comma
        try:
            records = list(csv.reader(io.StringIO(head, newline=""), delimiter=d))
        except csv.Error:
            continue
        for cells in records:
            if not any(c.strip() for c in cells):
                continue
            try:
                found = _columns(cells, source, 0).any
            except GroupFileError:
                found = True  # a header with a repeated column: an error the full parse will name
            if found:
                if len(cells) > width:
                    best, width = d, len(cells)
                break
    if not width:  # no header under any: the separator the first rows use most (a message will name the row)
        counts = {d: head.count(d) for d in (",", ";", "\t")}
        best = max(counts, key=counts.get) if any(counts.values()) else ","
    return best


_DELIMITER_UK = {";": "крапка з комою", ",": "кома", "\t": "табуляція"}


def _parse(text: str, source: str) -> tuple[tuple[Student, ...], list[str], str]:
    text = text.removeprefix("\ufeff")
    delimiter = _delimiter(text, source)
    students, notes = _students_of(_csv_records(text, delimiter, source), source)
    return students, notes, delimiter


def parse_group(text: str, source: str = "список групи") -> tuple[Student, ...]:
    """The students of a group list given as CSV text (the format is in the module docstring).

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
    return _parse(text, source)[0]


# --------------------------------------------------------------------- files


def _read_bounded(path: Path, limit: int) -> bytes:
    """The bytes of ``path``, refused before reading unless it is a regular file of at most ``limit`` bytes.

    The file is opened without blocking (a pipe would wait for a writer) and checked through its descriptor, so a
    path swapped after the check is no way round it.
    """
    info = os.stat(path)  # a missing file: FileNotFoundError, named in Ukrainian by the command line
    if stat.S_ISDIR(info.st_mode):
        raise GroupFileError(f"{path}: це тека, а не файл")  # as the system's message says it
    if not stat.S_ISREG(info.st_mode):
        raise GroupFileError(f"{path}: це не звичайний файл (пристрій, канал чи сокет) — вкажіть файл списку групи")
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    with os.fdopen(fd, "rb") as f:
        info = os.fstat(f.fileno())
        if not stat.S_ISREG(info.st_mode):
            raise GroupFileError(f"{path}: це не звичайний файл — вкажіть файл списку групи")
        if info.st_size > limit:
            raise GroupFileError(
                f"{path}: файл завеликий для списку групи ({info.st_size} байтів; щонайбільше {limit})"
            )
        data = f.read(limit + 1)
    if len(data) > limit:
        raise GroupFileError(f"{path}: файл завеликий для списку групи (понад {limit} байтів)")
    return data


def _plausible_utf16(text: str) -> bool:
    """UTF-16 without a byte-order mark, told from binary data: no control characters but tab and line breaks, and
    nine characters in ten Latin or Cyrillic (a group list's letters; Excel writes the mark anyway)."""
    if not text or any(c < " " and c not in "\t\r\n" for c in text):
        return False
    return sum(c < "\u0530" for c in text) >= 0.9 * len(text)


def _decode(data: bytes, source: str) -> tuple[str, str]:
    """The text and the name of its encoding: a byte-order mark first, then UTF-16 by its NUL bytes, UTF-8, cp1251."""
    for bom, codec, name in (
        (codecs.BOM_UTF32_LE, "utf-32", "UTF-32"),
        (codecs.BOM_UTF32_BE, "utf-32", "UTF-32"),
        (codecs.BOM_UTF8, "utf-8-sig", "UTF-8"),
        (codecs.BOM_UTF16_LE, "utf-16", "UTF-16"),
        (codecs.BOM_UTF16_BE, "utf-16", "UTF-16"),
    ):
        if data.startswith(bom):
            try:
                return data.decode(codec), name
            except UnicodeDecodeError as exc:
                raise GroupFileError(
                    f"{source}: файл позначено як {name}, але байт {exc.start} не з цього кодування"
                ) from None
    if b"\x00" in data[:4096]:  # no text has NULs, UTF-16 has one in every other byte (Cyrillic's too: 04 1F)
        even, odd = data[0:4096:2].count(0), data[1:4096:2].count(0)
        codec = "utf-16-le" if odd > even else "utf-16-be"
        try:
            text = data.decode(codec)
        except UnicodeDecodeError:
            text = ""
        if _plausible_utf16(text):
            return text, "UTF-16"
        raise GroupFileError(f"{source}: не текст (двійкові дані) — збережіть список як CSV або .xlsx")
    try:
        return data.decode("utf-8"), "UTF-8"
    except UnicodeDecodeError as exc:
        _refuse_damaged_utf8(data, exc, source)
    try:
        return data.decode("cp1251"), "cp1251"
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise GroupFileError(
            f"{source}, рядок {line}: не текст ні в UTF-8, ні в cp1251 (збережіть список як «CSV UTF-8» або .xlsx)"
        ) from None


_ZERO_PADDED = re.compile(r"0+")


def _refuse_damaged_utf8(data: bytes, exc: UnicodeDecodeError, source: str) -> None:
    """A UTF-8 file with a few bytes that are not UTF-8 is refused, naming the line, rather than read as cp1251.

    Read as cp1251 every Cyrillic letter of such a file turns into two wrong ones.  A real cp1251 list has almost
    no valid UTF-8 sequence (its letters are bytes C0–FF, each followed by another letter, never by a UTF-8
    continuation byte 80–BF), so ten valid non-ASCII characters for every bad byte say the file is UTF-8.
    """
    text = data.decode("utf-8", errors="replace")
    bad = text.count("\ufffd") - data.count("\ufffd".encode())
    good = sum(1 for c in text if c >= "\x80" and c != "\ufffd")
    if bad and good >= 10 * bad:
        line = data[: exc.start].count(b"\n") + 1
        raise GroupFileError(
            f"{source}, рядок {line}: файл у кодуванні UTF-8, але байт 0x{data[exc.start]:02X} — ні (пошкоджений "
            f"символ; таких байтів: {bad}). Виправте цей рядок або збережіть список ще раз як «CSV UTF-8»"
        )


def _xlsx_cell(cell) -> str:
    """A workbook cell that is not text, as text (:func:`_xlsx_value`, with the cell's number format)."""
    return _xlsx_value(cell.value, getattr(cell, "number_format", "General")).strip()


def _xlsx_value(value, number_format: str = "General") -> str:
    """A workbook cell as text: a whole number without ``.0`` (an ID saved as a number) and with the leading zeros
    its format shows («000000» shows 21041 as 021041), a date as written.

    >>> _xlsx_value(21041.0), _xlsx_value(21041, "000000"), _xlsx_value(1234567, "000")
    ('21041', '021041', '1234567')
    """
    if value is None:
        return ""
    if isinstance(value, (int, float)) and not isinstance(value, bool) and float(value).is_integer():
        digits = str(int(value))
        if _ZERO_PADDED.fullmatch(number_format or "") and int(value) >= 0:
            return digits.rjust(len(number_format), "0")
        return digits
    if hasattr(value, "strftime"):
        return (
            value.strftime("%d.%m.%Y") if not hasattr(value, "hour") or not (value.hour or value.minute) else str(value)
        )
    return str(value)


def _check_zip(data: bytes, source: str) -> None:
    """A workbook is a zip: bounded in its parts' count and unpacked size before openpyxl opens it."""
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            infos = z.infolist()
    except zipfile.BadZipFile:
        raise GroupFileError(f"{source}: пошкоджений файл .xlsx (не розпаковується)") from None
    if len(infos) > _MAX_XLSX_PARTS or sum(i.file_size for i in infos) > _MAX_XLSX_UNPACKED:
        raise GroupFileError(f"{source}: файл .xlsx завеликий, коли його розпакувати — це не список групи")


def _xlsx_records(data: bytes, source: str, sheet) -> tuple[list, str]:
    import openpyxl  # deferred: only a workbook needs it (~0,2 s to import)

    _check_zip(data, source)
    try:
        book = openpyxl.load_workbook(io.BytesIO(data), read_only=True, data_only=True)
    except Exception as exc:  # openpyxl raises many kinds for a damaged workbook; each is this one line
        raise GroupFileError(f"{source}: не вдалося прочитати файл .xlsx ({type(exc).__name__})") from None
    try:
        sheets = book.worksheets
        names = ", ".join(f"«{ws.title}»" for ws in sheets)
        if not sheets:
            raise GroupFileError(f"{source}: у книзі немає аркушів із таблицею")
        if sheet is None:
            ws = sheets[0]
        else:
            chosen = [ws for ws in sheets if ws.title == str(sheet)]
            if not chosen and str(sheet).isdigit() and 1 <= int(sheet) <= len(sheets):
                chosen = [sheets[int(sheet) - 1]]
            if not chosen:
                raise GroupFileError(f"{source}: немає аркуша «{sheet}» (є {names}; або номер від 1 до {len(sheets)})")
            ws = chosen[0]
        records = []
        for number, row in enumerate(ws.iter_rows(max_row=MAX_ROWS + 1, max_col=MAX_COLUMNS), 1):
            if number > MAX_ROWS:
                raise GroupFileError(f"{source}: на аркуші понад {MAX_ROWS} рядків — це не список групи")
            cells = [c.value.strip() if type(c.value) is str else _xlsx_cell(c) for c in row]
            records.append((number, cells))
        title = ws.title
    finally:
        book.close()
    while records and not any(records[-1][1]):  # a sheet's formatted but empty rows at the end
        records.pop()
    return records, title


def read_group_list(path, sheet=None) -> GroupList:
    """The group list in the file ``path``: CSV (any of the encodings and separators of the module docstring) or an
    Excel workbook (``.xlsx``, told by its content, not its name), with what was read said in ``notes``.

    Parameters
    ----------
    path : str or Path
    sheet : str or int, optional
        A workbook's sheet: its name or its number from 1 (the first by default).  Refused for a CSV file.

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    GroupFileError
        If the file is a folder, a device or a pipe, too large, not text or not a workbook, or malformed.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "група.csv"
    >>> _ = p.write_bytes("Прізвище;Ім’я\\nКоваль;Анна\\n".encode("cp1251"))
    >>> g = read_group_list(p)
    >>> g.students[0].name, g.form
    ('Коваль Анна', 'CSV, cp1251, розділювач — крапка з комою')
    """
    path = Path(path)
    head = _read_bounded(path, MAX_XLSX_BYTES)
    source = str(path)
    if head.startswith(b"PK\x03\x04"):
        records, title = _xlsx_records(head, source, sheet)
        students, notes = _students_of(iter(records), source)
        return GroupList(students, f"xlsx, аркуш «{title}»", tuple(notes))
    if head.startswith(b"\xd0\xcf\x11\xe0"):
        raise GroupFileError(f"{source}: це книга Excel 97–2003 (.xls): збережіть її як .xlsx або CSV")
    if len(head) > MAX_BYTES:
        raise GroupFileError(
            f"{source}: файл завеликий для списку групи CSV ({len(head)} байтів; щонайбільше {MAX_BYTES})"
        )
    if sheet is not None:
        raise GroupFileError(f"{source}: аркуш (--sheet) вибирають лише в книзі .xlsx, а це текст CSV")
    text, encoding = _decode(head, source)
    students, notes, delimiter = _parse(text, source)
    return GroupList(students, f"CSV, {encoding}, розділювач — {_DELIMITER_UK[delimiter]}", tuple(notes))


def read_group(path, sheet=None) -> tuple[Student, ...]:
    """The students of the group list in the file ``path`` (see :func:`read_group_list`)."""
    return read_group_list(path, sheet).students
