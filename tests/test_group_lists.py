"""Group lists as offices and Moodle give them (issue 26, the review's defects 3 and 6), and the files assign writes
read back as a spreadsheet of the Ukrainian locale would (issue 26, item 4).

Every reproducer of ``shared/reviews/hostile-2026-12.md`` is a test here that failed before the fix: the reader
silently lost names, IDs or students, refused cp1251 and UTF-16, hung on a pipe and grew without bound on
``/dev/zero``.
"""

import csv
import io
import os
import pathlib
import re
import threading
import zipfile

import openpyxl
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrolab.cli.commands import main
from gyrolab.teach.formats import group as group_module
from gyrolab.teach.formats.group import GroupFileError, parse_group, read_group, read_group_list
from gyrolab.teach.formats.spreadsheet import LINE_END, csv_text, spreadsheet_value, xlsx_bytes
from gyrolab.teach.handout.assign import assign_variants
from gyrolab.teach.handout.folder import STUDENTS_FOLDER, TEACHER_FOLDER, write_assignment

# --------------------------------------------------------------------- the review's reproducers


@pytest.mark.parametrize(
    "header", ["ПІБ студента", "П.І.Б.", "ПІП", "Прізвище та ім'я", "Прізвище та ім’я", "Студент(ка)", "Імʼя", "Ім’я"]
)
def test_the_name_headers_people_use_keep_the_names(header):
    """Review: beside an `id` column these headers left every name empty (sheets `01_1`, blank ПІБ)."""
    students = parse_group(f"{header};id\nКоваль Анна;1\nМельник Петро;2\n")
    assert [(s.name, s.id) for s in students] == [("Коваль Анна", "1"), ("Мельник Петро", "2")]


@pytest.mark.parametrize("header", ["Номер залікової книжки", "Залікова книжка", "№ залікової книжки", "ID number"])
def test_the_id_headers_people_use_give_the_ids(header):
    """Review: «Номер залікової книжки» was refused."""
    assert [s.id for s in parse_group(f"ПІБ;{header}\nКоваль Анна;КВ-221041\n")] == ["КВ-221041"]


@pytest.mark.parametrize("apostrophe", ["'", "’", "ʼ"])
def test_surname_name_and_patronymic_are_joined_in_that_order(apostrophe):
    """Review: «Прізвище;Ім'я;По батькові;id» kept only the first names (two «Анна»)."""
    text = f"Прізвище;Ім{apostrophe}я;По батькові;id\nКоваль;Анна;Петрівна;1\nМельник;Анна;;2\n"
    assert [s.name for s in parse_group(text)] == ["Коваль Анна Петрівна", "Мельник Анна"]
    # the columns in another order (Moodle puts the first name first): still surname, name, patronymic
    text = "Ім'я,По батькові,Прізвище\nАнна,Петрівна,Коваль\n"
    assert parse_group(text)[0].name == "Коваль Анна Петрівна"


@pytest.mark.parametrize("header", ["№", "№ з/п", "N", "No", "#"])
def test_a_row_number_is_never_the_id(header):
    """Review: «№;ПІБ» made the row number the student ID — the column Moodle maps users by."""
    students = parse_group(f"{header};ПІБ\n1;Коваль Анна\n2;Мельник Петро\n")
    assert [(s.name, s.id) for s in students] == [("Коваль Анна", ""), ("Мельник Петро", "")]
    with pytest.raises(GroupFileError, match="рядок 1: у заголовку .* немає ні стовпця імен"):
        parse_group(f"{header}\n1\n2\n")


def test_an_id_starting_with_a_hash_is_a_student():
    """Review: `#02` made its row a comment, without a word (2 students lost).  There are no comment lines."""
    students = parse_group("ID;ПІБ\n#01;Коваль Анна\n#02;Мельник Петро\n#03;Шевчук Ірина\n")
    assert [s.id for s in students] == ["#01", "#02", "#03"]


def test_excels_empty_trailing_rows_are_skipped_and_said(tmp_path):
    """Review: a trailing `;;;` row from Excel was an error."""
    path = tmp_path / "g.csv"
    path.write_text("ПІБ;ID;Група;\nКоваль Анна;1;ЛА-31;\n;;;\nМельник Петро;2;ЛА-31;\n;;;\n;;;\n", encoding="utf-8")
    g = read_group_list(path)
    assert [s.name for s in g.students] == ["Коваль Анна", "Мельник Петро"]
    assert g.notes == ("порожні рядки пропущено: 3, 5–6",)


def test_a_title_above_the_header_is_skipped_and_said(tmp_path):
    path = tmp_path / "g.csv"
    path.write_text("Список студентів групи ЛА-31;;\n;;\n№;ПІБ;Залікова книжка\n1;Коваль Анна;0221\n", encoding="utf-8")
    g = read_group_list(path)
    assert [(s.line, s.name, s.id) for s in g.students] == [(4, "Коваль Анна", "0221")]
    assert g.notes == ("рядок 1 («Список студентів групи ЛА-31») — над заголовком, пропущено",)


def test_a_quoted_line_break_inside_a_cell():
    """Review: a quoted line break gave «unexpected end of data»; the whole text is read by csv now."""
    students = parse_group('ПІБ;ID\n"Коваль\nАнна";1\nМельник Петро;2\n')
    assert [(s.line, s.name) for s in students] == [(2, "Коваль Анна"), (4, "Мельник Петро")]
    with pytest.raises(GroupFileError, match="рядок 3: рядок не розбирається на комірки CSV \\(лапки не закрито"):
        parse_group('ПІБ;ID\nКоваль Анна;1\n"Мельник;2\n')


TEXT = "ПІБ;ID\nКоваль Анна;1\nДем’яненко Ольга;2\n"


@pytest.mark.parametrize(
    "data, form",
    [
        (TEXT.encode("utf-8"), "CSV, UTF-8, розділювач — крапка з комою"),
        (TEXT.encode("utf-8-sig"), "CSV, UTF-8, розділювач — крапка з комою"),
        (TEXT.replace("’", "'").encode("cp1251"), "CSV, cp1251, розділювач — крапка з комою"),
        (TEXT.replace(";", "\t").encode("utf-16"), "CSV, UTF-16, розділювач — табуляція"),  # Excel's «Unicode text»
        (b"\xff\xfe" + TEXT.replace(";", "\t").encode("utf-16-le"), "CSV, UTF-16, розділювач — табуляція"),
        (b"\xfe\xff" + TEXT.encode("utf-16-be"), "CSV, UTF-16, розділювач — крапка з комою"),
        (TEXT.replace(";", ",").encode("utf-16-le"), "CSV, UTF-16, розділювач — кома"),  # no mark: told by the NULs
    ],
)
def test_the_encodings_an_office_saves_are_read_and_said(tmp_path, data, form):
    """Review: cp1251 and UTF-16 (Excel's usual exports on a Ukrainian Windows) were refused."""
    path = tmp_path / "g.csv"
    path.write_bytes(data)
    g = read_group_list(path)
    assert [s.name.replace("'", "’") for s in g.students] == ["Коваль Анна", "Дем’яненко Ольга"]
    assert g.form == form


def test_binary_data_is_refused_as_not_text(tmp_path):
    path = tmp_path / "g.csv"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xd8")
    with pytest.raises(GroupFileError, match="не текст"):
        read_group(path)


# --------------------------------------------------------------------- bounds: before anything is read


def test_a_pipe_is_refused_at_once(tmp_path):
    """Review: a FIFO as the group file hung."""
    fifo = tmp_path / "group.csv"
    os.mkfifo(fifo)
    result = {}

    def read():
        try:
            read_group(fifo)
        except GroupFileError as exc:
            result["error"] = str(exc)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    reader.join(5)
    if reader.is_alive():  # free the thread: a writer opens the pipe, so the reader's open returns
        with open(fifo, "wb"):
            pass
        reader.join(5)
        pytest.fail("read_group waited on a pipe")
    assert "це не звичайний файл" in result["error"]


@pytest.mark.parametrize("path", ["/dev/zero", "/dev/null"])
def test_a_device_is_refused_before_reading(path):
    """Review: `assign /dev/zero` grew to 22 GB."""
    with pytest.raises(GroupFileError, match="це не звичайний файл"):
        read_group(path)


def test_a_folder_is_refused(tmp_path):
    with pytest.raises(GroupFileError, match="це тека, а не файл$"):
        read_group(tmp_path)


def test_the_size_is_bounded(tmp_path, monkeypatch):
    path = tmp_path / "g.csv"
    path.write_text("ПІБ\n" + "Коваль Анна\n" * 100, encoding="utf-8")
    monkeypatch.setattr(group_module, "MAX_BYTES", 500)
    with pytest.raises(GroupFileError, match="файл завеликий для списку групи CSV"):
        read_group(path)
    monkeypatch.setattr(group_module, "MAX_XLSX_BYTES", 500)
    with pytest.raises(GroupFileError, match="файл завеликий для списку групи"):
        read_group(path)


def test_the_rows_are_bounded(monkeypatch):
    monkeypatch.setattr(group_module, "MAX_ROWS", 3)
    assert len(parse_group("ID\n1\n2\n")) == 2
    with pytest.raises(GroupFileError, match="понад 3 рядків"):
        parse_group("ID\n1\n2\n3\n")


# --------------------------------------------------------------------- workbooks


def workbook(path, sheets: dict[str, list[list]]) -> pathlib.Path:
    book = openpyxl.Workbook()
    book.remove(book.active)
    for title, rows in sheets.items():
        ws = book.create_sheet(title)
        for row in rows:
            ws.append(row)
    book.save(path)
    return path


def test_a_workbook_is_read_from_its_first_sheet_or_the_one_named(tmp_path):
    path = workbook(
        tmp_path / "група.xlsx",
        {
            "Лист1": [["Список групи ЛА-31"], ["№", "ПІБ", "Номер залікової книжки"], [1, "Коваль Анна", 221041]],
            "ЛА-32": [["ПІБ", "ID"], ["Мельник Петро", "0212"], [None, None], [None, None]],
        },
    )
    g = read_group_list(path)
    assert [(s.line, s.name, s.id) for s in g.students] == [(3, "Коваль Анна", "221041")]  # a number: no «.0»
    assert g.form == "xlsx, аркуш «Лист1»" and g.notes == (
        "рядок 1 («Список групи ЛА-31») — над заголовком, пропущено",
    )
    for sheet in ("ЛА-32", "2"):
        assert [(s.name, s.id) for s in read_group(path, sheet)] == [("Мельник Петро", "0212")]
    with pytest.raises(GroupFileError, match="немає аркуша «ЛА-33» \\(є «Лист1», «ЛА-32»; або номер від 1 до 2\\)"):
        read_group(path, "ЛА-33")
    csv_path = tmp_path / "g.csv"
    csv_path.write_text("ПІБ\nА\n", encoding="utf-8")
    with pytest.raises(GroupFileError, match="аркуш \\(--sheet\\) вибирають лише в книзі .xlsx"):
        read_group(csv_path, "1")


def test_a_workbook_is_bounded_and_a_damaged_one_is_one_line(tmp_path, monkeypatch):
    rows = [["ПІБ"], *([f"Студент {i}"] for i in range(10))]
    path = workbook(tmp_path / "g.xlsx", {"A": rows})
    monkeypatch.setattr(group_module, "MAX_ROWS", 5)
    with pytest.raises(GroupFileError, match="на аркуші понад 5 рядків"):
        read_group(path)
    monkeypatch.undo()
    monkeypatch.setattr(group_module, "_MAX_XLSX_UNPACKED", 1000)  # a zip bomb: small packed, huge unpacked
    with pytest.raises(GroupFileError, match="завеликий, коли його розпакувати"):
        read_group(path)
    broken = tmp_path / "broken.xlsx"
    broken.write_bytes(b"PK\x03\x04" + b"\x00" * 200)
    with pytest.raises(GroupFileError, match="пошкоджений файл .xlsx|не вдалося прочитати файл .xlsx"):
        read_group(broken)
    old = tmp_path / "old.xls"
    old.write_bytes(b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1" + b"\x00" * 100)
    with pytest.raises(GroupFileError, match="Excel 97–2003 \\(.xls\\): збережіть її як .xlsx або CSV"):
        read_group(old)


# --------------------------------------------------------------------- Moodle's participants export

#: The columns of Moodle's «Download table data» of the participants page (user/action_redir.php: first name, last
#: name, the site's identity fields, the groups), in English and in the Ukrainian language pack (moodle.php:
#: firstname «Ім'я», lastname «Прізвище», idnumber «Індивідуальний номер», groups «Групи»).
MOODLE_EN = ["First name", "Last name", "ID number", "Email address", "Groups"]
MOODLE_UK = ["Ім'я", "Прізвище", "Індивідуальний номер", "Електронна пошта", "Групи"]
MOODLE_ROWS = [["Анна", "Коваль", "221041", "anna@kpi.ua", "ЛА-31"], ["Петро", "Мельник", "221042", "petro@kpi.ua", ""]]


@pytest.mark.parametrize("header", [MOODLE_EN, MOODLE_UK, [*MOODLE_UK[:2], "Ідентифікаційний номер", *MOODLE_UK[3:]]])
@pytest.mark.parametrize("form", ["csv", "xlsx"])
def test_moodles_participants_export_is_a_group_list(tmp_path, header, form):
    if form == "csv":  # Moodle's CSV: comma-separated UTF-8 with a byte-order mark
        path = tmp_path / "courseid_7_participants.csv"
        buffer = io.StringIO()
        csv.writer(buffer).writerows([header, *MOODLE_ROWS])
        path.write_text(buffer.getvalue(), encoding="utf-8-sig")
    else:
        path = workbook(tmp_path / "courseid_7_participants.xlsx", {"participants": [header, *MOODLE_ROWS]})
    g = read_group_list(path)
    assert [(s.name, s.id) for s in g.students] == [("Коваль Анна", "221041"), ("Мельник Петро", "221042")]


def test_moodles_empty_id_number_falls_back_to_the_email():
    rows = "\n".join(",".join([*r[:2], "", *r[3:]]) for r in MOODLE_ROWS)
    g = parse_group(",".join(MOODLE_EN) + "\n" + rows + "\n")
    assert [s.id for s in g] == ["anna@kpi.ua", "petro@kpi.ua"]


# --------------------------------------------------------------------- property tests

#: Spellings of each kind of header, as offices write them; the property test varies the case, the apostrophe and
#: the spaces around them.
SPELLINGS = {
    "name": ["ПІБ", "П.І.Б.", "ПІП", "ПІБ студента", "Прізвище та ім'я", "Студент(ка)", "Ім'я", "Студент", "name"],
    "id": ["ID", "Номер залікової книжки", "Залікова книжка", "ID number", "Індивідуальний номер", "Номер"],
}


@st.composite
def spelled(draw, kind: str) -> str:
    word = draw(st.sampled_from(SPELLINGS[kind]))
    word = draw(st.sampled_from([word, word.upper(), word.lower(), word.title()]))
    word = word.replace("'", draw(st.sampled_from(["'", "’", "ʼ", "`"])))
    return draw(st.sampled_from(["", " ", "  "])) + word + draw(st.sampled_from(["", " "]))


@settings(max_examples=200, deadline=None)
@given(
    name=spelled("name"),
    sid=spelled("id"),
    extra=st.sampled_from([[], ["№"], ["Група"], ["№ з/п", "Група"]]),
    delimiter=st.sampled_from([",", ";", "\t"]),
    encoding=st.sampled_from(["utf-8", "utf-8-sig", "cp1251", "utf-16"]),
    order=st.permutations([0, 1, 2, 3]),
)
def test_any_spelling_separator_and_encoding_gives_the_names_and_ids(
    tmp_path_factory, name, sid, extra, delimiter, encoding, order
):
    header = [name, sid, *extra]
    rows = [
        ["Коваль Анна", "КВ-01", "1", "ЛА-31"][: len(header)],
        ["Шевчук Ірина", "0212", "2", "ЛА-31"][: len(header)],
    ]
    perm = [i for i in order if i < len(header)]
    buffer = io.StringIO()
    csv.writer(buffer, delimiter=delimiter, lineterminator="\r\n").writerows(
        [[r[i] for i in perm] for r in [header, *rows]]
    )
    text = buffer.getvalue()
    try:
        data = text.encode(encoding)
    except UnicodeEncodeError:  # ʼ has no place in cp1251
        data = text.replace("ʼ", "'").encode(encoding)
    path = tmp_path_factory.mktemp("g") / "g.csv"
    path.write_bytes(data)
    g = read_group_list(path)
    assert [(s.name, s.id) for s in g.students] == [("Коваль Анна", "КВ-01"), ("Шевчук Ірина", "0212")]


# --------------------------------------------------------------------- names of files, the exports read back


@pytest.fixture(scope="module")
def assigned(tmp_path_factory):
    out = tmp_path_factory.mktemp("lists") / "out"
    group = parse_group("ПІБ;Номер залікової книжки\nКоваль Анна;0221041\n=1+1;1-2\nДем’яненко Олег;2.12\n")
    a = assign_variants(group, ["1.1", "2.12"], 3)
    write_assignment(a, out)
    return a, out


def test_the_folders_carry_the_name_and_the_id(assigned):
    """Review: with an ID column the folders were `01_221041`: the teacher looked the names up in variants.csv."""
    a, out = assigned
    folders = sorted(p.name for p in (out / STUDENTS_FOLDER).iterdir() if p.is_dir())
    assert folders == ["01_Коваль_Анна_0221041", "02_1_1_1-2", "03_Дем_яненко_Олег_2_12"]


def test_every_csv_gyrolab_writes_ends_lines_with_crlf(assigned, tmp_path):
    """Review: key.csv ended lines with LF, gradebook.csv with CR LF."""
    from gyrolab.teach.grading.gradebook import _csv_line

    a, out = assigned
    for name in ("key.csv", "variants.csv"):
        raw = (out / TEACHER_FOLDER / name).read_bytes()
        assert raw.startswith(b"\xef\xbb\xbf") and raw.count(b"\n") == raw.count(b"\r\n") > 1, name
    assert _csv_line(["1", "Коваль"]) == csv_text([["1", "Коваль"]]) == "1;Коваль" + LINE_END


#: What a uk-UA spreadsheet reads as a date or a number (Excel: «1.1» → 1 січня, «2.12» → 2 грудня, «1-2» → 1 лютого,
#: «0221041» → 221041): day.month, day-month, day/month, digits.
_REREAD = re.compile(r"\d{1,2}[./-]\d{1,2}([./-]\d{2,4})?|\d+")


def test_no_task_number_is_a_bare_date_in_the_csv_files(assigned):
    """Review: key.csv and variants.csv carried bare task numbers a uk-UA spreadsheet turns into dates."""
    a, out = assigned
    for name in ("key.csv", "variants.csv"):
        with open(out / TEACHER_FOLDER / name, encoding="utf-8-sig", newline="") as f:
            rows = list(csv.reader(f, delimiter=";"))
        header, body = rows[0], rows[1:]
        assert not [h for h in header if _REREAD.fullmatch(h)], name
        task_cells = [r[header.index("задача")] for r in body] if "задача" in header else []
        assert all(c in ("задача 1.1", "задача 2.12") for c in task_cells), name
        # the teacher's IDs stay exact in the CSV (Moodle matches them character by character)
        assert {spreadsheet_value(r[2]) for r in body} == {"0221041", "1-2", "2.12"}, name


def test_variants_xlsx_keeps_every_id_and_name_as_text(assigned):
    a, out = assigned
    rows = list(openpyxl.load_workbook(out / TEACHER_FOLDER / "variants.xlsx").active.iter_rows())
    assert [c.value for c in rows[0]] == ["№", "ПІБ", "ID", "задача 1.1", "задача 2.12"]
    body = [[c for c in row] for row in rows[1:]]
    assert [(r[1].value, r[2].value) for r in body] == [
        ("Коваль Анна", "0221041"),
        ("=1+1", "1-2"),  # text, not a formula: no apostrophe needed in a typed cell
        ("Дем’яненко Олег", "2.12"),
    ]
    assert all(r[1].data_type == "s" and r[2].data_type == "s" and r[2].number_format == "@" for r in body)
    assert [r[0].value for r in body] == [1, 2, 3]
    with open(out / TEACHER_FOLDER / "variants.csv", encoding="utf-8-sig", newline="") as f:
        table = [[spreadsheet_value(c) for c in r] for r in csv.reader(f, delimiter=";")]
    assert [[str(c.value) for c in row] for row in rows] == table  # the same table as the CSV


def test_an_xlsx_workbook_has_its_header_bold_and_frozen_and_no_clock():
    """What a teacher sees on opening variants.xlsx, kept across the change of writer (openpyxl → XlsxWriter): the
    header bold and frozen above the rows, the body plain; and no time of writing anywhere in the file, so one
    assignment gives the same bytes whenever it is written."""
    data = xlsx_bytes([["ID", "задача 1.1"], ["0123", "ok"], [7, 2.5]], "варіанти")
    sheet = openpyxl.load_workbook(io.BytesIO(data)).active
    assert sheet.title == "варіанти" and sheet.freeze_panes == "A2"
    assert [c.font.b for c in sheet[1]] == [True, True] and not any(c.font.b for c in sheet[2])
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}
        stamps = re.findall(r"<dcterms:\w+[^>]*>([^<]*)<", z.read("docProps/core.xml").decode())
    assert stamps and set(stamps) == {"1980-01-01T00:00:00Z"}


def test_xlsx_text_cells_never_become_formulas_or_errors():
    data = xlsx_bytes([["a"], ["=SUM(A1)"], ["#N/A"], ["0123"]], "x")
    cells = [row[0] for row in openpyxl.load_workbook(io.BytesIO(data)).active.iter_rows()]
    assert [(c.value, c.data_type) for c in cells[1:]] == [("=SUM(A1)", "s"), ("#N/A", "s"), ("0123", "s")]


# --------------------------------------------------------------------- the command line


def test_assign_says_how_the_list_was_read_and_takes_a_sheet(tmp_path, capsys):
    path = tmp_path / "g.csv"
    path.write_bytes("Прізвище;Ім'я;Залікова книжка\nКоваль;Анна;1\n;;\n".encode("cp1251"))
    assert main(["assign", str(path), "-t", "1.1", "-s", "1", "-o", str(tmp_path / "a")]) == 0
    out = capsys.readouterr().out
    assert "Список групи прочитано як CSV, cp1251, розділювач — крапка з комою." in out
    assert "Список групи: порожні рядки пропущено: 3." in out
    book = workbook(tmp_path / "g.xlsx", {"A": [["x"]], "Група": [["ПІБ"], ["Коваль Анна"]]})
    assert main(["assign", str(book), "--sheet", "Група", "-t", "1.1", "-s", "1", "-o", str(tmp_path / "b")]) == 0
    assert "Список групи прочитано як xlsx, аркуш «Група»." in capsys.readouterr().out
    assert (tmp_path / "b" / STUDENTS_FOLDER / "01_Коваль_Анна.md").exists()
    assert main(["assign", str(book), "-t", "1.1", "-s", "1", "-o", str(tmp_path / "c")]) == 1
    assert "рядок 1: у заголовку «x» немає ні стовпця імен" in capsys.readouterr().err


def test_a_zero_padded_id_saved_as_a_number_keeps_its_zeros(tmp_path):
    """Noticed in issue 26: an ID typed as 021041 in a cell formatted «000000» is the number 21041 in the file;
    the list read it as «21041», and the student's Moodle ID number no longer matched."""
    book = openpyxl.Workbook()
    ws = book.active
    ws.append(["ПІБ", "ID"])
    ws.append(["Коваль Анна", 21041])
    ws.append(["Мельник Петро", 1234567])
    ws.append(["Ярош Іван", 21042])
    ws["B2"].number_format = ws["B3"].number_format = "000000"  # B3 is wider than its format: shown whole
    path = tmp_path / "група.xlsx"
    book.save(path)
    assert [s.id for s in read_group(path)] == ["021041", "1234567", "21042"]


def test_a_utf8_list_with_one_stray_byte_is_refused_naming_the_line(tmp_path):
    """Noticed in issue 26: one cp1251 byte in a UTF-8 list made the whole file cp1251 — every name garbled and the
    summary saying cp1251."""
    good = "ПІБ;ID\nКоваль Анна;1\nМельник Петро;2\n".encode()
    path = tmp_path / "група.csv"
    path.write_bytes(good + "Ярош І".encode() + "ван".encode("cp1251") + b";3\n")
    with pytest.raises(GroupFileError, match="рядок 4: файл у кодуванні UTF-8, але байт 0xE2 — ні") as caught:
        read_group(path)
    assert "«CSV UTF-8»" in str(caught.value)
    # a real cp1251 list is still read as cp1251
    path.write_bytes("ПІБ;ID\nКоваль Анна;1\nМельник Петро;2\nЯрош Іван;3\n".encode("cp1251"))
    g = read_group_list(path)
    assert g.students[2].name == "Ярош Іван" and g.form.startswith("CSV, cp1251")
