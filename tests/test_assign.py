"""Assignment of variants, the group list, the sheets and the answer key (gyrolab.teach.assign)."""
import csv
import io
import re
from collections import Counter

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrolab import all_tasks, get_task
from gyrolab.core.check import compare_solution
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.units import magnitude_in
from gyrolab.teach.assign import (
    EmptyGroupError,
    GroupFileError,
    Student,
    assign_variants,
    key_rows,
    parse_group,
    read_group,
    sheet_markdown,
    variant_column,
    write_assignment,
)


def group(n: int) -> tuple[Student, ...]:
    return parse_group("id,name\n" + "".join(f"S{i:02d},Студент {i}\n" for i in range(n)))


# --------------------------------------------------------------------- the group list


@pytest.mark.parametrize(
    "text",
    [
        "name,id\nКоваль Анна,1\nМельник Петро,2\n",
        "\ufeffПІБ;Номер;Група\nКоваль Анна;1;ЛА-31\nМельник Петро;2;ЛА-31\n",
        "ID\tІм'я\n1\tКоваль Анна\n2\tМельник Петро\n",
        "# група ЛА-31\nname,id\n\nКоваль Анна,1\n\n# відрахований: Шевчук\nМельник Петро,2\n",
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
    assert [s.label for s in parse_group("№\n7\n8\n")] == ["7", "8"]
    assert parse_group("name,id\nА,1\n")[0].label == "А (1)"


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "empty file"),
        ("\n\n# only a comment\n", "empty file"),
        ("name,id\n", "no students"),
        ("surname,group\nА,1\n", "line 1: .*no name column"),
        ("name,ПІБ\nА,Б\n", "line 1: the header has 2 name columns"),
        ("name,id\nА,1\nБ\n", "line 3: 1 cell, the header has 2"),
        ("name,id\nА,1\nБ,2,x\n", "line 3: 3 cells, the header has 2"),
        ("name,id\nА,1\n,2\n", "line 3: empty name"),
        ("name,id\nА,1\nБ,\n", "line 3: empty ID"),
        ("name,id\nА,1\nБ,2\nВ,1\n", "line 4: duplicate ID '1', first on line 2"),
        ("name\nА\nБ\nА\n", "line 4: duplicate name 'А'"),
        ('name,id\n"А,1\n', "line 2: not a CSV row"),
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
    path.write_text("ПІБ;№\nКоваль Анна;1\n", encoding="utf-8-sig")
    assert read_group(path)[0].name == "Коваль Анна"
    path.write_bytes("name\nА\n".encode() + "Б\n".encode("cp1251"))
    with pytest.raises(GroupFileError, match="line 3: not UTF-8"):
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
    """Pinned results: a change of the algorithm (which would change every teacher's sheets for a seed) must be deliberate."""
    assert [row[0] for row in assign_variants(group(5), ["2.12"], 7).table] == ["1", "3", "5", "4", "8"]
    assert assign_variants(group(5), ["1.1", "2.1"], 2024).table == (
        ("jupiter", "12"), ("uranus", "5"), ("saturn", "1"), ("mercury", "6"), ("neptune", "11"),
    )


def test_unknown_or_repeated_task():
    with pytest.raises(ValueError, match="unknown task '9.9'"):
        assign_variants(group(2), ["1.1", "9.9"], 1)
    with pytest.raises(ValueError, match="task 1.1 is listed twice"):
        assign_variants(group(2), ["1.1", "1.1"], 1)
    with pytest.raises(ValueError, match="no tasks"):
        assign_variants(group(2), [], 1)


# --------------------------------------------------------------------- the output


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("assign") / "out"
    a = assign_variants(group(12), ["1.1", "2.12", "2.1", "2.10", "2.13", "2.7"], 3)
    write_assignment(a, out)
    return a, out


def read_key(out):
    with open(out / "key.csv", encoding="utf-8-sig", newline="") as f:
        return list(csv.DictReader(f))


def test_files_written(written):
    a, out = written
    sheets = sorted(p.name for p in (out / "sheets").iterdir())
    assert len(sheets) == 2 * 12
    assert sheets[0] == "01_S00.html" and sheets[1] == "01_S00.md"
    for name in ("sheets.html", "key.csv", "key.html", "variants.csv"):
        assert (out / name).stat().st_size > 0
    assert (out / "sheets.html").read_text(encoding="utf-8").count('<section class="sheet">') == 12


def test_key_agrees_with_solve(written):
    a, out = written
    rows = read_key(out)
    by = {}
    for r in rows:
        by.setdefault((r["id"], r["task"]), []).append(r)
    for i, s in enumerate(a.students):
        for task, variant in a.pairs(i):
            mine = by[(s.id, task.id)]
            assert {r["variant"] for r in mine} == {variant}
            solution = task.solve(variant)
            printed = task.printed_answers().get(variant, {})
            compared = {c.quantity: c for c in compare_solution(task, solution)}
            for r in mine:
                name = r["answer"]
                if task.id == "2.1":
                    m = re.fullmatch(r"dcm\[(\d),(\d)\]", name)
                    if m:
                        expected = solution.symbolic["dcm"][int(m.group(1)) - 1, int(m.group(2)) - 1]
                        names = {s.name: s for s in solution.symbolic["dcm"].free_symbols}  # beta is not the beta function
                        assert sp.simplify(sp.sympify(r["ours"], locals=names) - expected) == 0
                        continue
                if task.id == "2.7" and name.startswith("velocity["):
                    k = int(name[len("velocity["):-1]) - 1
                    names = {s.name.replace("lambda", "lam"): s for s in solution.symbolic["velocity"].free_symbols}
                    ours = sp.sympify(r["ours"].replace("lambda", "lam"), locals=names)  # lambda is a Python keyword
                    assert sp.expand(ours - solution.symbolic["velocity"][k]) == 0
                    continue
                if name not in {q.name for q in task.quantities}:
                    continue
                result = solution.result(name)
                if isinstance(result, str):
                    assert r["ours"] == result
                elif name in printed:
                    p, unit = printed[name]
                    assert r["printed"] == p.text
                    assert PrintedNumber.parse(r["ours"]).agrees(magnitude_in(result, unit))
                    c = compared[name]
                    assert r["erratum"] == (c.erratum.id if c.status == "erratum" else "")
                else:
                    value = magnitude_in(result, task.quantity(name).unit)
                    assert float(r["ours"]) == pytest.approx(value, rel=1e-3)
                    assert r["printed"] == "" and r["erratum"] == ""


def test_key_marks_errata(written):
    a, out = written
    rows = read_key(out)
    marked = [r for r in rows if r["erratum"]]
    assert marked, "the chosen tasks have errata (2.12 θ_m of every variant)"
    assert all(r["printed"] and r["printed"] != r["ours"] for r in marked)
    assert any(r["task"] == "2.12" and r["answer"] == "theta_m" for r in marked)
    html = (out / "key.html").read_text(encoding="utf-8")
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
        md = (out / "sheets" / f"{i + 1:02d}_{s.id}.md").read_text(encoding="utf-8")
        html = (out / "sheets" / f"{i + 1:02d}_{s.id}.html").read_text(encoding="utf-8")
        assert s.label in md and s.label in html
        for task, variant in a.pairs(i):
            assert f"Задача {task.id}. {task.title_uk}" in md
            assert task.variant_labels[variant] in md
            for g in task.solve(variant).given:
                assert g.description_uk in md
        data = "".join(g.latex() for task, variant in a.pairs(i) for g in task.solve(variant).given)
        for r in key_rows(a):
            a_text = r.answer.ours_text
            if r.no == i + 1 and r.answer.kind == "number" and PrintedNumber.parse(a_text).significant >= 3:
                assert a_text not in md or a_text in data, (r.task.id, r.answer.name)  # 1.1: L_c = R
        for word in ("книга", "наше", "похибка"):
            assert word not in md and word not in html


def test_sheet_of_a_symbolic_task_names_the_variant():
    a = assign_variants(group(1), ["2.3"], 0)
    md = sheet_markdown(a, 0)
    assert get_task("2.3").variant_labels[a.variant(0, "2.3")] in md
    assert "cos" not in md  # no answer leaks


def test_variants_csv(written):
    a, out = written
    rows = list(csv.reader(io.StringIO((out / "variants.csv").read_text(encoding="utf-8-sig"))))
    assert rows[0] == ["no", "name", "id", *(t.id for t in a.tasks)]
    assert [tuple(r[3:]) for r in rows[1:]] == list(a.table)


def test_existing_folder_is_refused_then_overwritten(tmp_path):
    out = tmp_path / "out"
    write_assignment(assign_variants(group(5), ["1.3"], 1), out)
    (out / "notes.txt").write_text("mine")
    with pytest.raises(FileExistsError, match="already exists"):
        write_assignment(assign_variants(group(3), ["1.3"], 1), out)
    write_assignment(assign_variants(group(3), ["1.3"], 1), out, overwrite=True)
    assert len(list((out / "sheets").iterdir())) == 2 * 3  # no stale sheets of the 5-student run
    assert (out / "notes.txt").read_text() == "mine"  # not ours: left alone
    (tmp_path / "file").write_text("x")
    with pytest.raises(NotADirectoryError):
        write_assignment(assign_variants(group(1), ["1.3"], 1), tmp_path / "file", overwrite=True)
