"""Assignment of variants (gyrolab.teach.handout.assign), the group list (.group), the sheets (.sheets),
the answer key (.key) and the two folders assign writes (.assignment_folder)."""

import csv
import html.parser
import io
import json
import pathlib
import re
import unicodedata
from collections import Counter

import pytest
from hypothesis import event, example, given, settings
from hypothesis import strategies as st

from gyrolab import all_tasks, get_task
from gyrolab.core.check import compare_solution
from gyrolab.core.folders import MANIFEST
from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.numbers import split_scale, spreadsheet_number
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.units import magnitude_in
from gyrolab.present.captions import variant_label, variant_value
from gyrolab.teach.formats.documents import student_fields
from gyrolab.teach.formats.group import EmptyGroupError, GroupFileError, Student, parse_group, read_group
from gyrolab.teach.formats.spreadsheet import spreadsheet_value
from gyrolab.teach.handout import folder as folder_module
from gyrolab.teach.handout.assign import assign_variants, variant_column
from gyrolab.teach.handout.folder import STUDENTS_FOLDER, TEACHER_FOLDER, write_assignment
from gyrolab.teach.handout.key import KEY_COLUMNS, key_rows
from gyrolab.teach.handout.sheets import given_text, sheet_markdown
from gyrolab.teach.typed.answers import plain_symbols


def group(n: int) -> tuple[Student, ...]:
    return parse_group("id,name\n" + "".join(f"S{i:02d},Студент {i}\n" for i in range(n)))


# --------------------------------------------------------------------- the group list


@pytest.mark.parametrize(
    "text",
    [
        "name,id\nКоваль Анна,1\nМельник Петро,2\n",
        "\ufeffПІБ;Номер;Група\nКоваль Анна;1;ЛА-31\nМельник Петро;2;ЛА-31\n",
        "ID\tІм'я\n1\tКоваль Анна\n2\tМельник Петро\n",
        "Група ЛА-31\nname,id\n\nКоваль Анна,1\n\n,\nМельник Петро,2\n",  # a title above the header, blank rows
        'name,id\n"Коваль, Анна",1\nМельник Петро,2,\n',
    ],
)
def test_accepted_group_formats(text):
    students = parse_group(text)
    assert len(students) == 2
    assert students[1].name == "Мельник Петро" and students[1].id == "2"
    assert students[0].name in ("Коваль Анна", "Коваль, Анна")


def test_name_only_and_id_only_lists():
    assert [s.label for s in parse_group("студент\nА\nБ\n")] == ["А", "Б"]
    assert [s.label for s in parse_group("ID\n7\n8\n")] == ["7", "8"]
    assert parse_group("name,id\nА,1\n")[0].label == "А (1)"


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "файл порожній"),
        ("\n\n;;\n", "файл порожній"),
        ("\n\n# only a comment\n", "рядок 3: .*немає ні стовпця імен"),
        ("№\n7\n", "рядок 1: .*немає ні стовпця імен"),  # a row number is never an ID
        ("name,id\n", "у списку немає студентів"),
        ("група,курс\nА,1\n", "рядок 1: .*немає ні стовпця імен"),
        ("name,ПІБ\nА,Б\n", r"рядок 1: у заголовку кілька стовпців імен \(2: «name», «ПІБ»\)"),
        ("name,id\nА,1\nБ\n", "рядок 3: комірок у рядку — 1, а стовпців у заголовку — 2"),
        ("name,id\nА,1\nБ,2,x\n", "рядок 3: комірок у рядку — 3, а стовпців у заголовку — 2"),
        ("name,id\nА,1\n,2\n", "рядок 3: не заповнено стовпець «name»"),
        ("name,id\nА,1\nБ,\n", "рядок 3: не заповнено стовпець «id»"),
        ("name,id\nА,1\nБ,2\nВ,1\n", "рядок 4: ID «1» уже є в рядку 2"),
        ("name\nА\nБ\nА\n", "рядок 4: ім’я «А» уже є в рядку 2"),
        ('name,id\n"А,1\n', "рядок 2: рядок не розбирається на комірки CSV \\(лапки не закрито"),
    ],
)
def test_malformed_group_lists_name_the_line(text, message):
    with pytest.raises(GroupFileError, match=message):
        parse_group(text, "group.csv")


def test_empty_group_is_its_own_error():
    with pytest.raises(EmptyGroupError):
        parse_group("name,id\n\n")
    with pytest.raises(EmptyGroupError):
        assign_variants((), ["1.1"], 1)


def test_read_group_file(tmp_path):
    path = tmp_path / "g.csv"
    path.write_text("ПІБ;ID\nКоваль Анна;1\n", encoding="utf-8-sig")
    assert read_group(path)[0].name == "Коваль Анна"
    path.write_bytes("ПІБ;ID\nКоваль Анна;1\n".encode("cp1251"))  # refused before issue 26: now read, and said
    assert read_group(path)[0].name == "Коваль Анна"
    path.write_bytes(b"name\n\x00\x01\x02\xff\xfe\x00")
    with pytest.raises(GroupFileError, match="не текст"):
        read_group(path)
    with pytest.raises(FileNotFoundError):
        read_group(tmp_path / "missing.csv")


# --------------------------------------------------------------------- the assignment

TASKS = all_tasks()


@settings(max_examples=150, deadline=None)
@given(
    n=st.integers(min_value=1, max_value=60),
    seed=st.integers(min_value=-(2**63), max_value=2**63),
    tasks=st.lists(st.sampled_from(TASKS), min_size=1, max_size=5, unique_by=lambda t: t.id),
)
def test_balanced_neighbours_differ_and_deterministic(n, seed, tasks):
    students = group(n)
    a = assign_variants(students, tasks, seed)
    assert a.table == assign_variants(students, [t.id for t in tasks], seed).table  # same inputs, same result
    for j, task in enumerate(tasks):
        column = [row[j] for row in a.table]
        assert set(column) <= set(task.variants)
        counts = [Counter(column).get(v, 0) for v in task.variants]  # unused variants count 0
        assert max(counts) - min(counts) <= 1
        if len(task.variants) >= 2:
            assert all(x != y for x, y in zip(column, column[1:])), column


@given(n=st.integers(min_value=1, max_value=60), k=st.integers(min_value=1, max_value=30), seed=st.integers())
def test_variant_column_on_any_table(n, k, seed):
    import random

    variants = [f"v{i}" for i in range(k)]
    column = variant_column(variants, n, random.Random(seed))
    counts = Counter(column)
    full = [counts.get(v, 0) for v in variants]
    assert len(column) == n and max(full) - min(full) <= 1
    if k >= 2:
        assert all(x != y for x, y in zip(column, column[1:]))


def test_the_seed_matters_and_tasks_are_independent():
    students = group(30)
    a = assign_variants(students, ["1.1", "2.12"], 7)
    assert a.table != assign_variants(students, ["1.1", "2.12"], 8).table
    b = assign_variants(students, ["2.8", "1.1", "2.12"], 7)  # adding a task leaves the others alone
    assert [a.variant(i, "2.12") for i in range(30)] == [b.variant(i, "2.12") for i in range(30)]
    assert [a.variant(i, "1.1") for i in range(30)] == [b.variant(i, "1.1") for i in range(30)]


def test_known_assignment_is_pinned():
    """Pinned results: a change of the algorithm (which would change every teacher's sheets for a
    seed) must be deliberate."""
    assert [row[0] for row in assign_variants(group(5), ["2.12"], 7).table] == ["1", "3", "5", "4", "8"]
    assert assign_variants(group(5), ["1.1", "2.1"], 2024).table == (
        ("jupiter", "12"),
        ("uranus", "5"),
        ("saturn", "1"),
        ("mercury", "6"),
        ("neptune", "11"),
    )


def test_unknown_or_repeated_task():
    with pytest.raises(ValueError, match="невідома задача «9.9»"):
        assign_variants(group(2), ["1.1", "9.9"], 1)
    with pytest.raises(ValueError, match="задачу 1.1 названо двічі"):
        assign_variants(group(2), ["1.1", "1.1"], 1)
    with pytest.raises(ValueError, match="не названо жодної задачі"):
        assign_variants(group(2), [], 1)


# --------------------------------------------------------------------- the output


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("assign") / "out"
    a = assign_variants(group(12), ["1.1", "2.12", "2.1", "2.10", "2.13", "2.7"], 3)
    write_assignment(a, out)
    return a, out


def read_csv(path):
    """A CSV file of ours as a spreadsheet-free program reads it: the guarding apostrophes taken off."""
    with open(path, encoding="utf-8-sig", newline="") as f:
        return [{k: spreadsheet_value(v) for k, v in row.items()} for row in csv.DictReader(f, delimiter=";")]


#: The key's Ukrainian columns by what the checks below call them.
KEY_FIELDS = dict(
    zip(KEY_COLUMNS, ("no", "name", "id", "task", "variant", "quantity", "ours", "unit", "printed", "erratum"))
)


def read_key(out):
    """The key's rows, each cell by what the checks call it (the file's own headers are Ukrainian:
    :data:`KEY_COLUMNS`)."""
    rows = [{KEY_FIELDS[k]: v for k, v in row.items()} for row in read_csv(out / TEACHER_FOLDER / "key.csv")]
    for row in rows:  # «задача 2.12», never a bare «2.12» a spreadsheet turns into a date
        assert row["task"].startswith("задача "), row["task"]
        row["task"] = row["task"].removeprefix("задача ")
    return rows


def test_files_written(written):
    a, out = written
    sheets = sorted(p.name for p in (out / STUDENTS_FOLDER).iterdir() if p.is_file())
    assert len(sheets) == 2 * 12 + 1 and "sheets.html" in sheets
    notebooks = sorted(
        p.name for p in (out / STUDENTS_FOLDER).iterdir() if p.is_dir()
    )  # tests/test_personal.py: inside
    # the name and the ID (before issue 26 the ID alone, «01_S00»: the teacher looked the names up in variants.csv)
    assert notebooks == [f"{i + 1:02d}_{s.name.replace(' ', '_')}_{s.id}" for i, s in enumerate(a.students)]
    assert sheets[0] == "01_Студент_0_S00.html" and sheets[1] == "01_Студент_0_S00.md"
    assert sorted(p.name for p in (out / TEACHER_FOLDER).iterdir()) == [
        "assignment.json",
        "key.csv",
        "key.html",
        "variants.csv",
        "variants.xlsx",
    ]
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, TEACHER_FOLDER, STUDENTS_FOLDER]
    for path in out.rglob("*"):
        assert path.is_dir() or path.stat().st_size > 0
    assert (out / STUDENTS_FOLDER / "sheets.html").read_text(encoding="utf-8").count('<section class="sheet">') == 12


#: What only the key says: its column headers and its legend.  Not the bare «практикум»: every sheet names the
#: course («Практикум «Основи…»») and says where the statement is («умова … в практикумі»).
KEY_MARKS = ("<th>у практикумі</th>", "<th>наше значення</th>", "помилка практикуму", "її причина", "наше")


def key_marks_in(text: str) -> list[str]:
    """The marks of the key (:data:`KEY_MARKS`) found in ``text``."""
    return [mark for mark in KEY_MARKS if mark in text]


def test_the_leak_guard_finds_the_key_in_a_sheet(written):
    """The guard can fail: the key itself is full of its marks, and a sheet with the key's table pasted in is caught."""
    _, out = written
    key = (out / TEACHER_FOLDER / "key.html").read_text(encoding="utf-8")
    assert set(key_marks_in(key)) == set(KEY_MARKS)
    sheet = (out / STUDENTS_FOLDER / "sheets.html").read_text(encoding="utf-8")
    assert key_marks_in(sheet) == []
    header = re.search(r"<thead>.*?</thead>", key).group(0)
    assert "<th>у практикумі</th>" in key_marks_in(sheet.replace("</section>", header + "</section>", 1))
    assert "помилка практикуму" in key_marks_in(sheet + "<p>† — помилка практикуму</p>")


def test_the_key_never_travels_with_the_sheets(written):
    """Issue: `--out sheets/` wrote sheets/key.csv beside sheets/sheets/,
    so the folder sent to the group held the key."""
    a, out = written
    students = out / STUDENTS_FOLDER
    assert {p.suffix for p in students.iterdir() if p.is_file()} == {".html", ".md"}
    assert {p.suffix for p in students.rglob("*") if p.parent != students} == {".ipynb"}  # the personal notebooks
    assert not [p for p in students.rglob("*") if p.name.startswith(("key", "variants", "assignment"))]
    text = (students / "sheets.html").read_text(encoding="utf-8")
    assert "Ключ" not in text and key_marks_in(text) == [] and "†" not in text
    given = "".join(
        given_text(g) for i in range(len(a.students)) for task, variant in a.pairs(i) for g in task.solve(variant).given
    )
    for r in key_rows(a):
        ours = r.answer.ours_text
        if r.answer.kind == "number" and PrintedNumber.parse(ours).significant >= 3:
            for written in (ours, ours.replace(".", ",")):  # the sheets write the decimal comma
                assert written not in text or written in given, (r.task.id, r.answer.name)


def test_key_agrees_with_solve(written):
    a, out = written
    rows = read_key(out)
    keyed = key_rows(a)
    assert len(rows) == len(keyed)
    by = {}
    for r, k in zip(rows, keyed):  # the file names each answer by its caption, in the order of key_rows
        shown = variant_value(k.variant, variant_label(k.task, k.variant))  # the variant by its number or name
        assert (r["id"], r["task"], r["variant"], r["quantity"]) == (k.student.id, k.task.id, shown, k.answer.caption)
        by.setdefault((r["id"], r["task"]), []).append((r, k.answer.name))
    for i, s in enumerate(a.students):
        for task, variant in a.pairs(i):
            mine = by[(s.id, task.id)]
            assert {r["variant"] for r, _ in mine} == {variant_value(variant, variant_label(task, variant))}
            solution = task.solve(variant)
            printed = task.printed_answers().get(variant, {})
            compared = {c.quantity: c for c in compare_solution(task, solution)}
            for r, name in mine:
                if task.id == "2.1":
                    m = re.fullmatch(r"dcm\[(\d),(\d)\]", name)
                    if m:
                        expected = solution.symbolic["dcm"][int(m.group(1)) - 1, int(m.group(2)) - 1]
                        assert r["ours"] == expression_text(plain_symbols(expected))  # Unicode mathematics, not sympy's
                        continue
                if task.id == "2.7" and name.startswith("velocity["):
                    k = int(name[len("velocity[") : -1]) - 1
                    assert r["ours"] == expression_text(plain_symbols(solution.symbolic["velocity"][k]))
                    continue
                if name not in {q.name for q in task.quantities}:
                    continue
                result = solution.result(name)
                if isinstance(result, str):
                    assert r["ours"] == result
                elif name in printed:
                    p, unit = printed[name]
                    scale, _ = split_scale(
                        unit
                    )  # the column's scale is folded into the number, as a spreadsheet reads it
                    assert r["printed"] == spreadsheet_number(p.text, scale)
                    as_read = PrintedNumber.parse(r["ours"].replace(",", ".").replace("E", "e"))
                    assert as_read.agrees(magnitude_in(result, unit) * 10.0**scale)
                    c = compared[name]
                    assert r["erratum"] == (c.erratum.cause if c.status == "erratum" else "")  # the cause, not the id
                else:
                    value = magnitude_in(result, task.quantity(name).unit)
                    assert float(r["ours"].replace(",", ".")) == pytest.approx(value, rel=1e-3)
                    assert r["printed"] == "" and r["erratum"] == ""


def test_key_marks_errata(written):
    a, out = written
    rows = read_key(out)
    marked = [r for r in rows if r["erratum"]]
    assert marked, "the chosen tasks have errata (2.12 θ_m of every variant)"
    assert all(r["printed"] and r["printed"] != r["ours"] for r in marked)
    assert any(r["task"] == "2.12" and r["quantity"] == "амплітуда нутації (ϑₘ, ″)" for r in marked)
    # no internal name anywhere: the erratum by its cause, not its id (A-2.12-1-theta_m)
    assert not any("theta_m" in cell or re.search(r"\bA-\d", cell) for r in rows for cell in r.values())
    html = (out / TEACHER_FOLDER / "key.html").read_text(encoding="utf-8")
    assert marked[0]["erratum"] in html and "†" in html


def test_every_answer_of_every_student_is_in_the_key(written):
    a, out = written
    rows = read_key(out)
    assert len(rows) == len(key_rows(a))
    for i, s in enumerate(a.students):
        assert {r["task"] for r in rows if r["id"] == s.id} == {t.id for t in a.tasks}


def test_sheets_have_given_data_and_no_answers(written):
    a, out = written
    for i, s in enumerate(a.students):
        md = (out / STUDENTS_FOLDER / f"{i + 1:02d}_{s.slug()}.md").read_text(encoding="utf-8")
        html = (out / STUDENTS_FOLDER / f"{i + 1:02d}_{s.slug()}.html").read_text(encoding="utf-8")
        assert all(value in md and value in html for _, value in student_fields(s.name, s.id))
        for task, variant in a.pairs(i):
            assert f"Задача {task.id}. {task.title_uk}" in md
            assert variant_value(variant, task.variant_labels[variant]) in md
            for g in task.solve(variant).given:
                assert g.description_uk in md
        data = "".join(g.latex() for task, variant in a.pairs(i) for g in task.solve(variant).given)
        for r in key_rows(a):
            a_text = r.answer.ours_text
            if r.no == i + 1 and r.answer.kind == "number" and PrintedNumber.parse(a_text).significant >= 3:
                assert a_text not in md or a_text in data, (r.task.id, r.answer.name)  # 1.1: L_c = R
        assert key_marks_in(md) == [] and key_marks_in(html) == []


def test_sheet_of_a_symbolic_task_names_the_variant():
    a = assign_variants(group(1), ["2.3"], 0)
    md = sheet_markdown(a, 0)
    v = a.variant(0, "2.3")
    assert f"**Варіант:** {variant_value(v, get_task('2.3').variant_labels[v])}" in md
    assert "cos" not in md  # no answer leaks


def test_variants_csv(written):
    a, out = written
    rows = list(
        csv.reader(io.StringIO((out / TEACHER_FOLDER / "variants.csv").read_text(encoding="utf-8-sig")), delimiter=";")
    )
    assert rows[0] == ["№", "ПІБ", "ID", *(f"задача {t.id}" for t in a.tasks)]
    assert [tuple(r[3:]) for r in rows[1:]] == [
        tuple(variant_value(v, variant_label(t, v)) for t, v in zip(a.tasks, row)) for row in a.table
    ]


def test_existing_folder_is_refused_then_overwritten(tmp_path):
    out = tmp_path / "out"
    write_assignment(assign_variants(group(5), ["1.3"], 1), out)
    (out / "notes.txt").write_text("mine")
    with pytest.raises(FileExistsError, match="вже існує"):
        write_assignment(assign_variants(group(3), ["1.3"], 1), out)
    write_assignment(assign_variants(group(3), ["1.3"], 1), out, overwrite=True)
    assert (
        len(list((out / STUDENTS_FOLDER).iterdir())) == 3 * 3 + 1
    )  # no stale sheets or notebooks of the 5-student run
    assert sorted(p.name for p in (out / STUDENTS_FOLDER).iterdir() if p.is_dir()) == [
        "01_Студент_0_S00",
        "02_Студент_1_S01",
        "03_Студент_2_S02",
    ]
    assert (out / "notes.txt").read_text() == "mine"  # not ours: left alone
    (tmp_path / "file").write_text("x")
    with pytest.raises(NotADirectoryError):
        write_assignment(assign_variants(group(1), ["1.3"], 1), tmp_path / "file", overwrite=True)


# --------------------------------------------------------------------- every file valid, any group list


class _StrictHTML(html.parser.HTMLParser):
    """html.parser with the checks it leaves out: every element closed in order, no stray control character."""

    VOID = {"meta", "br", "hr", "img", "input", "link"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.text, self.problems, self.doctype = [], [], [], False

    def handle_decl(self, decl):
        self.doctype = decl.lower() == "doctype html"

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack.pop() != tag:
            self.problems.append(f"</{tag}> closes nothing open")

    def handle_data(self, data):
        self.text.append(data)
        bad = [c for c in data if unicodedata.category(c) == "Cc" and c not in "\t\n\r"]
        if bad:
            self.problems.append(f"control characters {bad!r}")


def check_html(path) -> str:
    """The text of a valid HTML page (or the test fails); the page's text content is returned."""
    parser = _StrictHTML()
    parser.feed(path.read_text(encoding="utf-8"))
    parser.close()
    assert parser.doctype and not parser.stack and not parser.problems, (path.name, parser.stack, parser.problems[:3])
    return "".join(parser.text)


def check_folder(a, out):
    """Every file assign wrote is valid: the CSV files parse back to the students, the HTML pages are well formed and
    name their student, the Markdown sheets name them (escaped), the manifest lists exactly the files."""
    n = len(a.students)
    students, teacher = out / STUDENTS_FOLDER, out / TEACHER_FOLDER
    assert len([p for p in students.iterdir() if p.is_file()]) == 2 * n + 1
    assert len([p for p in students.iterdir() if p.is_dir()]) == n  # each student's notebooks
    variants = read_csv(teacher / "variants.csv")
    assert [(r["ПІБ"], r["ID"]) for r in variants] == [(s.name, s.id) for s in a.students]
    key = read_csv(teacher / "key.csv")
    assert [(r["№"], r["ПІБ"], r["ID"]) for r in key] == [
        (str(r.no), r.student.name, r.student.id) for r in key_rows(a)
    ]
    for i, s in enumerate(a.students):
        stem = students / f"{i + 1:0{max(2, len(str(n)))}d}_{s.slug()}"
        page = check_html(stem.with_suffix(".html"))
        md = stem.with_suffix(".md").read_text(encoding="utf-8")
        for field, value in student_fields(s.name, s.id):  # «ПІБ:», «ID:» — never «Студент:» for a woman
            assert value in page
            line = next(x for x in md.splitlines() if x.startswith(f"**{field}:**"))
            assert re.sub(r"\\(.)", r"\1", line.removeprefix(f"**{field}:** ").removesuffix("  ")) == value
    all_sheets = check_html(students / "sheets.html")
    assert all(value in all_sheets for s in a.students for _, value in student_fields(s.name, s.id))
    check_html(teacher / "key.html")
    manifest = json.loads((out / MANIFEST).read_text(encoding="utf-8"))
    assert set(manifest["files"]) == {
        str(p.relative_to(out).as_posix()) for p in out.rglob("*") if p.is_file() and p.name != MANIFEST
    }


def _norm(cell: str) -> str:
    return " ".join(unicodedata.normalize("NFC", cell.strip()).split())


def _acceptable(cell: str) -> bool:
    return bool(cell) and not any(
        unicodedata.category(c) in ("Cc", "Cs") or 0xFDD0 <= ord(c) <= 0xFDEF or (ord(c) & 0xFFFE) == 0xFFFE
        for c in cell
    )


HEADERS = {
    "name": ["name", "ПІБ", "Ім'я", "ім’я", "СТУДЕНТ", "П.І.Б.", "ПІБ студента", "Студент(ка)", "Імʼя", "ПІП"],
    "id": ["id", "ID", "Номер", "Номер залікової книжки", "Залікова книжка", "ID number"],
    "group": ["група", "group"],
}


SPECIAL_CELLS = [
    "Коваль Анна",
    '=HYPERLINK("x")',
    "+1",
    "-2",
    "@A1",
    " #3",
    "'4",
    "Σωκράτης",
    "李小龙",
    "عمر",
    "Мельник  Петро",
    "Й",
    "Й",
    "x\ny",
    "tab\there",
    "Ann, B",
    'say "hi"',
    "  ",
    "",
]


def _encodes(text: str, encoding: str) -> bool:
    try:
        text.encode(encoding)
    except UnicodeEncodeError:
        return False
    return True


@st.composite
def group_lists(draw):
    """A group list as a teacher's spreadsheet might save it, and what each data row holds."""
    encoding = draw(st.sampled_from(["utf-8", "utf-8-sig", "cp1251", "utf-16"]))
    codec = "cp1251" if encoding == "cp1251" else "utf-8"
    any_char = st.characters(codec=codec)
    letters = st.characters(codec=codec, categories=("L", "M", "N", "P", "S", "Zs"))  # names in any script
    columns = draw(st.sampled_from([("name",), ("id",), ("name", "id"), ("id", "name"), ("name", "group", "id")]))
    # One column has no separator to detect (the header has none): the file is then read as comma-separated.
    delimiter = "," if len(columns) == 1 else draw(st.sampled_from([",", ";", "\t"]))
    quoting = draw(st.sampled_from([csv.QUOTE_MINIMAL, csv.QUOTE_ALL]))
    nice = st.text(letters, min_size=1, max_size=12)
    special = st.sampled_from([c for c in SPECIAL_CELLS if _encodes(c, encoding)])
    cell = nice if draw(st.booleans()) else st.one_of(nice, nice, st.text(any_char, max_size=12), special)
    rows = draw(st.lists(st.fixed_dictionaries({c: cell for c in columns}), min_size=1, max_size=8))
    if draw(st.integers(0, 3)) == 0:
        rows.append(dict(draw(st.sampled_from(rows))))  # a duplicate
    end = draw(st.sampled_from(["\n", "\r\n"]))

    def line(cells) -> str:
        buffer = io.StringIO()
        csv.writer(buffer, delimiter=delimiter, quoting=quoting, lineterminator="\r\n").writerow(
            cells
        )  # quotes CR and LF
        return buffer.getvalue().removesuffix("\r\n")

    lines = [line([draw(st.sampled_from([h for h in HEADERS[c] if _encodes(h, encoding)])) for c in columns])]
    data = []
    for row in rows:
        if draw(st.integers(0, 5)) == 0:
            lines.append(draw(st.sampled_from(["", "   ", delimiter * len(columns)])))  # Excel's «;;;» too
        text = line([row[c] for c in columns])
        lines.append(text)
        data.append((text, row))
    return encoding, end.join(lines) + end, data


@settings(max_examples=150, deadline=None)
@given(group_lists())
# found by hypothesis: a row starting with "#" whose quoted cell holds a line break is a student like any other
@example(
    (
        "utf-8",
        'name,id\n\n0,0\n0,1\n#,"\n"\n',
        [("0,0", {"name": "0", "id": "0"}), ("0,1", {"name": "0", "id": "1"}), ('#,"\n"', {"name": "#", "id": "\n"})],
    )
)
def test_any_group_list_gives_a_correct_assignment_or_one_error_line(tmp_path_factory, sample):
    """Any header spelling, encoding (UTF-8 with or without BOM, cp1251, UTF-16), separator and quoting: the
    students read are exactly the rows that are not empty, or one error line names the file."""
    import tempfile

    encoding, text, data = sample
    raw = text.encode(encoding)
    with tempfile.TemporaryDirectory(dir=tmp_path_factory.getbasetemp()) as tmp:
        path = pathlib.Path(tmp) / "group.csv"
        path.write_bytes(raw)
        try:
            students = read_group(path)
        except GroupFileError as exc:
            message = str(exc)
            assert len(message.splitlines()) == 1 and message.startswith(str(path)), message
            students = None
        if encoding == "cp1251":
            try:
                raw.decode("utf-8")
                return  # cp1251 bytes that are also valid UTF-8 (rare: no letters above U+007F): read as UTF-8
            except UnicodeDecodeError:
                pass
        kept = [row for _, row in data if any(v.strip() for v in row.values())]
        expected = [{c: _norm(v) for c, v in row.items()} for row in kept]
        key = "id" if "id" in data[0][1] else "name"
        valid = (
            bool(expected)
            and all(_acceptable(row[c]) for row in expected for c in row if c != "group")
            and len({row[key].casefold() for row in expected}) == len(expected)
        )
        assert (students is not None) == valid, (students, expected)
        event("read" if valid else "refused")
        if students is None:
            return
        assert [(s.name, s.id) for s in students] == [(row.get("name", ""), row.get("id", "")) for row in expected]
        a = assign_variants(students, ["1.3", "2.12"], 5)
        column = [row[1] for row in a.table]
        counts = Counter(column)
        assert all(x != y for x, y in zip(column, column[1:]))
        assert max(counts.values()) - min(counts.get(v, 0) for v in get_task("2.12").variants) <= 1
        out = pathlib.Path(tmp) / "out"
        write_assignment(a, out)
        check_folder(a, out)


def test_check_folder_sees_a_broken_page(written, tmp_path):
    """The validity check is not vacuous: an unclosed element and a control character are caught."""
    bad = tmp_path / "bad.html"
    bad.write_text("<!DOCTYPE html><html><body><p>x\x07</body></html>", encoding="utf-8")
    with pytest.raises(AssertionError):
        check_html(bad)
    a, out = written
    check_folder(a, out)


def test_names_in_any_script_and_spreadsheet_formulas(tmp_path):
    names = [
        '=HYPERLINK("http://x")',
        "+1",
        "@SUM(A1)",
        "-2+3",
        "'quoted",
        "<script>alert(1)</script>",
        "李小龙",
        "عمر الخيام",
        "Ольга *Шевчук* [КВ]",
        "Σωκράτης & Co",
        "$x$ \\ `y`",
    ]
    text = io.StringIO()
    csv.writer(text, delimiter=";", lineterminator="\n").writerows([["ПІБ"], *([n] for n in names)])
    a = assign_variants(parse_group(text.getvalue()), ["1.3", "2.12"], 3)
    assert [s.name for s in a.students] == names
    write_assignment(a, tmp_path / "out")
    check_folder(a, tmp_path / "out")
    raw = (tmp_path / "out" / TEACHER_FOLDER / "variants.csv").read_text(encoding="utf-8-sig")
    assert "\n1;\"'=HYPERLINK" in raw and "\n3;'@SUM(A1);" in raw and "\n4;'-2+3;" in raw and "\n5;''quoted;" in raw
    assert "\n2;+1;" in raw  # a plain number is no formula
    assert "<script>" not in (tmp_path / "out" / STUDENTS_FOLDER / "sheets.html").read_text(encoding="utf-8")


@pytest.mark.parametrize(
    "text, message",
    [
        ("name\nА\x07Б\n", r"рядок 2: ім’я містить керівний символ U\+0007"),
        ("name,id\nА,\x00\n", r"рядок 2: ID містить керівний символ U\+0000"),
        ("name\nКоваль Анна\nковаль  анна\n", "рядок 3: ім’я «коваль анна» уже є в рядку 2"),
        ("id\nKV-01\nkv-01\n", "рядок 3: ID «kv-01» уже є"),
        ("name\n\u0419\nИ\u0306\n", "рядок 3: ім’я «Й» уже є"),  # Й composed and decomposed: one name
    ],
)
def test_what_a_group_list_may_not_hold(text, message):
    with pytest.raises(GroupFileError, match=message):
        parse_group(text, "group.csv")


def test_a_name_with_a_line_break_of_another_kind_stays_one_name():
    """Only LF, CR LF and CR end a line: U+2028 or NEL inside a cell is white space in the name, not a new student."""
    assert [s.name for s in parse_group("name\nКоваль\u2028Анна\nМельник\x85Петро\n")] == [
        "Коваль Анна",
        "Мельник Петро",
    ]


# --------------------------------------------------------------------- scale


def test_each_variant_is_solved_and_rendered_once_whatever_the_group(tmp_path, monkeypatch):
    """No step grows with the group beyond writing its own lines: 20 and 400 students cost the same solving and
    rendering (before the fix every sheet rendered its tasks' data afresh, twice)."""
    from gyrolab.core.task import Given
    from gyrolab.teach.typed import key as key_module

    calls = Counter()
    latex, answers = Given.latex, key_module.solution_answers
    monkeypatch.setattr(Given, "latex", lambda self: calls.update(["latex"]) or latex(self))
    monkeypatch.setattr(key_module, "solution_answers", lambda *args: calls.update(["answers"]) or answers(*args))
    seen = {}
    for n in (20, 400):
        calls.clear()
        write_assignment(assign_variants(group(n), ["1.1", "2.12"], 1), tmp_path / str(n))
        seen[n] = dict(calls)
    assert seen[20] == seen[400] and seen[20]["answers"] == 9 + 9


def test_progress_is_reported_per_sheet(tmp_path):
    reports = []
    write_assignment(
        assign_variants(group(4), ["1.3"], 1),
        tmp_path / "out",
        progress=lambda done, total: reports.append((done, total)),
    )
    assert reports == [(1, 4), (2, 4), (3, 4), (4, 4)]


@pytest.mark.parametrize(
    "module", ["gyrolab.teach.handout.assign", "gyrolab.teach.handout.folder", "gyrolab.teach.grading.grade"]
)
def test_handing_out_and_grading_import_no_widget_library(module):
    """A teacher's script or a CI job assigns and grades without ipywidgets: importing the module in a fresh
    interpreter leaves ``ipywidgets`` out of ``sys.modules`` (the self-check, which needs it, is not imported)."""
    import subprocess
    import sys

    code = (
        f"import sys, {module}\nprint(sorted(m for m in ('ipywidgets', 'gyrolab.teach.selfcheck') if m in "
        "sys.modules))\n"
    )
    root = pathlib.Path(__file__).resolve().parent.parent
    proc = subprocess.run(
        [sys.executable, "-c", code], cwd=root, capture_output=True, text=True, timeout=120, check=False
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == "[]"


def test_writing_a_group_pauses_the_cycle_collector_and_gives_it_back(tmp_path, monkeypatch):
    """write_assignment turns Python's cycle collector off while it writes (each full collection walked the whole
    heap: ~1 s of 10 for 10 000 students) and gives back the state it found, after a refused target too."""
    import gc

    seen = []
    real = folder_module.PersonalNotebooks.text

    def text(self, *args):
        seen.append(gc.isenabled())
        return real(self, *args)

    monkeypatch.setattr(folder_module.PersonalNotebooks, "text", text)
    a = assign_variants(parse_group("ПІБ\nКоваль Анна\nМельник Петро\n"), ["1.1"], seed=3)
    assert gc.isenabled()
    write_assignment(a, tmp_path / "out")
    assert seen == [False, False] and gc.isenabled()
    with pytest.raises(FileExistsError):
        write_assignment(a, tmp_path / "out")
    assert gc.isenabled()
    gc.disable()
    try:
        write_assignment(a, tmp_path / "other")
        assert not gc.isenabled()  # off before: still off
    finally:
        gc.enable()
