"""Fresh variants (issue 29, item 3; ``assign --fresh-variants``): each student's own data, drawn reproducibly within
the book's spans and every domain rule; the record keeps them, and the key, the sheets, the personal notebooks, the
self-check and ``grade`` work on them as on the book's variants."""

import json
import math
import pathlib
import re

import nbformat
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_grade import answer_output, notebook

from gyrolab.cli.commands import main
from gyrolab.course.registry import all_tasks, get_task
from gyrolab.teach.formats.group import parse_group
from gyrolab.teach.formats.practical import SubmissionError, check_assignment, read_assignment, seal
from gyrolab.teach.grading.grade import grade_submissions, record_tasks
from gyrolab.teach.grading.gradebook import write_gradebook
from gyrolab.teach.handout.assign import assign_variants
from gyrolab.teach.handout.folder import write_assignment
from gyrolab.teach.handout.fresh import MARGIN, capacity, fresh_variants, has_fresh, task_orders, task_spans
from gyrolab.teach.handout.personal import PersonalNotebooks
from gyrolab.teach.passes.leaks import answers_strings
from gyrolab.teach.typed.fresh import FreshVariant, extend_task, is_fresh
from gyrolab.teach.typed.judge import DEFAULT_SIGNIFICANT, reference
from gyrolab.teach.typed.key import AnswerKey
from gyrolab.teach.typed.verdict import Verdict

#: The tasks with data to draw: the numbered tables of chapters 2, 4 and 5.
FRESH = [t.id for t in all_tasks() if has_fresh(t)]
KEY = "gyrolab"
ROOT = pathlib.Path(__file__).resolve().parent.parent


def group(n: int):
    return parse_group("name,id\n" + "".join(f"Студент{k:05d} Тест,KV-{k:05d}\n" for k in range(1, n + 1)))


def test_which_tasks_have_fresh_variants():
    """Numbered tables with data that vary; a named finite set (planets, bodies), symbolic data and single-variant
    tasks keep the book's variants."""
    assert FRESH == ["2.8", "2.9", "2.10", "2.11", "2.12", "2.13", "4.1", "4.9", "5.1", "5.2", "5.3", "5.4"]
    for kept in ("1.1", "1.2", "1.3", "2.1", "2.7", "3.1", "4.2", "4.3", "2.14"):
        assert not has_fresh(get_task(kept)) and task_spans(get_task(kept)) == ()
    assert {s.symbol for s in task_spans(get_task("4.1"))} == {"J", "J_e", "m", "n", "l"}  # g_pl stays the planet's
    assert ("J_e", "J") in task_orders(get_task("2.12"))


@pytest.mark.parametrize("task_id", FRESH)
def test_the_spans_hold_the_books_values_within_the_stated_margin(task_id):
    task = get_task(task_id)
    for s in task_spans(task):
        low, high = s.book
        margin = MARGIN * (high - low)
        assert s.low <= low < high <= s.high
        assert math.isclose(s.high, high + margin, rel_tol=1e-9) or s.high == high / 2
        assert math.isclose(s.low, low - margin, rel_tol=1e-9) or (low > 0 and s.low == low / 2)
        assert s.count >= 2
    assert capacity(task) >= 60


def _data(solution) -> tuple:
    return tuple((g.symbol, str(g.value)) for g in solution.given)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.sampled_from(FRESH),
    st.integers(1, 60),
    st.one_of(st.integers(0, 10**9), st.text("абв0123xyz", min_size=1, max_size=8)),
)
def test_fresh_variants_are_distinct_reproducible_valid_and_within_range(task_id, n, seed):
    """For any seed and any group of 1–60: distinct (from each other and from the book's), reproducible, within each
    datum's stated range, on its step and in the book's order, every datum through its domain rule, the key's own
    answers right and one digit off never."""
    task = get_task(task_id)
    bases = [task.variants[k % len(task.variants)] for k in range(n)]
    variants = fresh_variants(task, bases, seed)
    assert variants == fresh_variants(task, bases, seed)  # reproducible from the seed
    assert [v.id for v in variants] == [f"ф{k}" for k in range(1, n + 1)] and all(
        map(is_fresh, (v.id for v in variants))
    )
    assert [v.base for v in variants] == bases
    spans = {s.symbol: s for s in task_spans(task)}
    orders = task_orders(task)
    extended = extend_task(task, variants)
    key = AnswerKey(tasks=[extended])
    book = {_data(task.solve(v)) for v in task.variants}
    seen = set()
    for v in variants:
        for d in v.data:  # within the stated range, on the step, with the book's digits at most
            s = spans[d.symbol]
            assert s.low <= d.value <= s.high, (v.id, d)
            assert abs(d.value / s.step - round(d.value / s.step)) < 1e-6, (v.id, d)
            assert d.digits <= s.digits
        values = {d.symbol: d.value for d in v.data}
        assert all(values[a] < values[b] for a, b in orders if a in values and b in values)
        solution = key.solution(task_id, v.id)  # every datum passed its domain rule where it entered
        assert solution.variant == v.id
        data = _data(solution)
        assert data not in book and data not in seen  # nobody else's, and not the book's
        seen.add(data)
        for a in key.checkable(task_id, v.id):  # the key's own answer is right; a fresh variant has no printed one
            assert a.printed is None
            typed = f"{a.ours_text} {a.unit_text}".strip() if a.kind == "number" else a.ours_text
            assert key.judge(task_id, v.id, a, typed).status is Verdict.RIGHT, (v.id, a.name, typed)
            if a.kind == "number" and a.ours.magnitude != 0:  # one digit off, at the precision the check requires
                for up in (True, False):
                    off = f"{_one_digit_off(reference(a, DEFAULT_SIGNIFICANT).text, up)} {a.unit_text}"
                    assert key.judge(task_id, v.id, a, off).status is not Verdict.RIGHT, (v.id, a.name, off)


def test_a_student_added_at_the_end_keeps_the_others_variants():
    task = get_task("2.12")
    five = fresh_variants(task, ["1", "2", "3", "4", "5"], 3)
    six = fresh_variants(task, ["1", "2", "3", "4", "5", "6"], 3)
    assert six[:5] == five


def test_too_large_a_group_is_refused_in_ukrainian():
    task = get_task("2.11")  # its spans hold a few hundred variants
    with pytest.raises(ValueError, match=r"^задача 2\.11: не вдалося скласти власний варіант студентові №\d+"):
        fresh_variants(task, [task.variants[k % 9] for k in range(capacity(task) * 9 + 1)], 1)


# --------------------------------------------------------------------- the record


@pytest.fixture(scope="module")
def fresh_assignment():
    return assign_variants(group(6), ["1.1", "2.12", "4.1"], 7, fresh=True)


def test_the_record_keeps_each_fresh_variant_and_its_data(fresh_assignment):
    a = fresh_assignment
    record = a.record()
    assert record["fresh"].keys() == {"2.12", "4.1"}
    for k, s in enumerate(record["students"], start=1):
        assert s["variants"]["2.12"] == s["variants"]["4.1"] == f"ф{k}" and not is_fresh(s["variants"]["1.1"])
    plain = assign_variants(group(6), ["1.1", "2.12", "4.1"], 7).record()
    assert plain["id"] != record["id"]  # another assignment than the book variants' with the same seed
    assert [s["variants"]["1.1"] for s in plain["students"]] == [s["variants"]["1.1"] for s in record["students"]]
    bases = [record["fresh"]["4.1"][f"ф{k}"]["base"] for k in range(1, 7)]
    assert bases == [s["variants"]["4.1"] for s in plain["students"]]  # the base: the balanced book assignment
    tasks = {t.id: t for t in record_tasks(json.loads(json.dumps(record)))}  # what grade rebuilds from the file
    for t in ("2.12", "4.1"):
        for k in range(1, 7):
            v = f"ф{k}"
            assert tasks[t].variant_labels[v] == a.tasks[a.task_index(t)].variant_labels[v]
            assert _data(tasks[t].solve(v)) == _data(a.tasks[a.task_index(t)].solve(v))


def _resealed(record, change):
    record = json.loads(json.dumps(record))
    change(record)
    return seal(record)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda r: r["fresh"].pop("2.12"), "студентові №1 дано власний варіант «ф1» задачі 2.12, а в записі"),
        (lambda r: r["fresh"]["2.12"]["ф1"].pop("base"), "має бути об’єкт з полями base"),
        (lambda r: r["fresh"]["2.12"]["ф1"]["data"]["J"].update(value="5"), "значення має бути скінченним числом"),
        (lambda r: r["fresh"]["2.12"]["ф1"]["data"]["J"].update(digits=0), "кількість цифр"),
        (lambda r: r["fresh"]["2.12"]["ф1"]["data"]["J"].update(unit="kg; rm"), "не назва одиниці"),
        (lambda r: r["fresh"].update({"9.9": {}}), "лише для задач завдання"),
        (lambda r: r["fresh"]["2.12"].update({"x1": r["fresh"]["2.12"]["ф1"]}), "«ф» і номер студента"),
    ],
)
def test_a_malformed_record_is_refused_in_ukrainian(fresh_assignment, change, message):
    with pytest.raises(SubmissionError, match=re.escape(message)):
        check_assignment(_resealed(fresh_assignment.record(), change))


@pytest.mark.parametrize(
    "datum, value",
    [("n", -30000.0), ("J", 0.0)],  # outside the datum's domain: a rate of rotation, a moment of inertia are positive
)
def test_recorded_data_out_of_their_domain_are_refused_by_grade(fresh_assignment, tmp_path, datum, value):
    record = _resealed(fresh_assignment.record(), lambda r: r["fresh"]["2.12"]["ф2"]["data"][datum].update(value=value))
    with pytest.raises(SubmissionError, match="власний варіант «ф2» задачі 2.12 має дані, яких задача не допускає"):
        grade_submissions(tmp_path, record)


# --------------------------------------------------------------------- assign writes it all


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    base = tmp_path_factory.mktemp("fresh")
    (base / "group.csv").write_text("ПІБ;ID\nКоваль Анна;KV-01\nМельник Петро;KV-02\nШевчук Ірина;KV-03\n", "utf-8")
    out = base / "ЛА-31"
    args = ["assign", str(base / "group.csv"), "--tasks", "1.1,2.12,4.1", "--seed", "7", "--fresh-variants"]
    assert main([*args, "--out", str(out)]) == 0
    return out


def test_assign_writes_the_record_key_sheets_and_notebooks(written):
    record = json.loads((written / "для_викладача" / "assignment.json").read_text("utf-8"))
    check_assignment(record)
    key = (written / "для_викладача" / "key.csv").read_text("utf-8-sig")
    students = sorted(p for p in (written / "для_студентів").iterdir() if p.is_dir())
    assert len(students) == 3
    for k, folder in enumerate(students, start=1):
        fresh = record["fresh"]["2.12"][f"ф{k}"]
        sheet = (folder.parent / f"{folder.name}.md").read_text("utf-8")
        assert f"**Варіант:** ф{k} (J = " in sheet  # the student reads the variant with its data
        assert f"задача 2.12;ф{k} (J = " in key
        nb = nbformat.read(folder / "chapter2.ipynb", as_version=4)
        assert nb.metadata[KEY]["tasks"] == {"2.12": f"ф{k}"}
        (check,) = [c for c in nb.cells if c.metadata.get(KEY, {}).get("role") == "check"]
        assert f'variant="ф{k}"' in check.source and "fresh=" + json.dumps(fresh, ensure_ascii=False) in check.source
        (given_cell,) = [c for c in nb.cells if c.metadata.get(KEY, {}).get("role") == "given"]
        names = {d["symbol"]: d for d in given_cell.metadata[KEY]["given"]}
        assert set(fresh["data"]) <= set(names)
    for row in key.splitlines()[1:]:  # a fresh variant has no printed answer beside ours
        if ";ф" in row:
            assert row.split(";")[8] == "", row


# --------------------------------------------------------------------- the self-check, in a kernel


def test_the_self_check_judges_a_fresh_variant_in_the_students_kernel(written, monkeypatch):
    """The personal notebook of a fresh variant runs in a kernel; its self-check judges from the data its cell carries:
    one digit off is wrong, the key's answer right."""
    nbclient = pytest.importorskip("nbclient")
    monkeypatch.setenv("PYTHONPATH", str(ROOT))  # the kernel imports this checkout's gyrolab, whatever .venv installs
    folder = sorted(p for p in (written / "для_студентів").iterdir() if p.is_dir())[1]  # ф2
    record = json.loads((written / "для_викладача" / "assignment.json").read_text("utf-8"))
    key = AnswerKey(tasks=record_tasks(record))
    answer = next(a for a in key.checkable("2.12", "ф2") if a.name == "f")
    right = f"{answer.ours_text.replace('.', ',')} {answer.unit_text}"
    off = f"{_one_digit_off(reference(answer, DEFAULT_SIGNIFICANT).text)} {answer.unit_text}"
    nb = nbformat.read(folder / "chapter2.ipynb", as_version=4)
    nb.cells.append(
        nbformat.v4.new_code_cell(
            "import gc\nfrom gyrolab.teach.selfcheck import SelfCheck\n"
            "box = next(o for o in gc.get_objects() if isinstance(o, SelfCheck) and o.task.id == '2.12')\n"
            f"box.quantity_box.value = 'f'\nbox.text.value = {off!r}\nfirst = box.result.status.value\n"
            f"box.text.value = {right!r}\nprint(first, box.result.status.value, box.variant_box.value)"
        )
    )
    nbclient.NotebookClient(
        nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(folder)}}
    ).execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert not errors, errors
    assert nb.cells[-1].outputs[-1]["text"].split() == ["wrong", "right", "ф2"]


# --------------------------------------------------------------------- grade


def _one_digit_off(text: str, up: bool = True) -> str:
    mantissa, e, exponent = text.partition("e")
    k = max(i for i, ch in enumerate(mantissa) if ch.isdigit())
    d = int(mantissa[k])
    d = d - 1 if d == 9 or (not up and d > 0) else d + 1
    return mantissa[:k] + str(d) + mantissa[k + 1 :] + e + exponent


def _notebook(record, number, chapter, answers):
    """Student ``number``'s personal notebook of ``chapter`` with ``answers`` ({task: {name: typed}}) recorded right,
    made by test_grade's own helpers."""
    variants = record["students"][number - 1]["variants"]
    return notebook(record, number, chapter, [answer_output(t, variants[t], typed) for t, typed in answers.items()])


def _typed(a) -> str:
    return f"{a.ours_text} {a.unit_text}".strip() if a.kind == "number" else a.ours_text


def test_grade_gives_the_keys_answers_full_marks_and_one_digit_off_none(fresh_assignment, tmp_path):
    record = fresh_assignment.record()
    key = AnswerKey(tasks=fresh_assignment.tasks)
    subs = tmp_path / "subs"
    subs.mkdir()
    for number in range(1, 7):
        for chapter, task in ((2, "2.12"), (4, "4.1")):
            variant = f"ф{number}"
            if number % 2:  # odd students: the key's own answers
                typed = {a.name: _typed(a) for a in key.checkable(task, variant)}
            else:  # even students: each number one digit off at the precision the check requires
                typed = {
                    a.name: f"{_one_digit_off(reference(a, DEFAULT_SIGNIFICANT).text, number % 4 == 0)} {a.unit_text}"
                    for a in key.checkable(task, variant)
                    if a.kind == "number"
                }
            path = subs / f"{number:02d}" / f"chapter{chapter}.ipynb"
            path.parent.mkdir(exist_ok=True)
            path.write_text(json.dumps(_notebook(record, number, chapter, {task: typed}), ensure_ascii=False), "utf-8")
    book = grade_submissions(subs, json.loads(json.dumps(record)))
    assert not book.problems, book.problems
    for s in book.students:
        for t in s.tasks:
            if t.task in ("2.12", "4.1"):
                assert t.variant == f"ф{s.number}"
                statuses = [v.status for v in t.verdicts]
                if s.number % 2:
                    assert statuses == [Verdict.RIGHT] * len(statuses), [(v.name, v.message) for v in t.verdicts]
                else:
                    assert Verdict.RIGHT not in statuses, [(v.name, v.typed, v.message) for v in t.verdicts]


def test_grade_takes_the_data_from_the_record_never_from_the_notebook(fresh_assignment, tmp_path):
    """A notebook whose self-check cell was given other data: its answers to those data are judged against the
    record's, and are wrong."""
    record = fresh_assignment.record()
    other = FreshVariant.from_record("ф1", record["fresh"]["2.12"]["ф2"])  # a classmate's data under one's own id
    forged = AnswerKey(tasks=[extend_task(get_task("2.12"), [other])])
    typed = {a.name: _typed(a) for a in forged.checkable("2.12", "ф1")}
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "x.ipynb").write_text(json.dumps(_notebook(record, 1, 2, {"2.12": typed}), ensure_ascii=False), "utf-8")
    (task,) = [t for t in grade_submissions(subs, record).students[0].tasks if t.task == "2.12"]
    assert Verdict.RIGHT not in [v.status for v in task.verdicts]


def test_no_feedback_shows_a_number_of_the_key(fresh_assignment, tmp_path):
    """Every feedback text of a graded fresh assignment (right, wrong, slips) is searched for every way the key's
    answers of that student's variants could be written."""
    record = fresh_assignment.record()
    key = AnswerKey(tasks=fresh_assignment.tasks)
    subs = tmp_path / "subs"
    subs.mkdir()
    for number in range(1, 7):
        variant = f"ф{number}"
        typed = {}
        for k, a in enumerate(key.checkable("2.12", variant)):
            if a.kind != "number":
                continue
            ours = reference(a, DEFAULT_SIGNIFICANT).text
            typed[a.name] = [
                _typed(a),
                f"-{ours} {a.unit_text}",
                f"{ours} об/хв",
                f"{_one_digit_off(ours)} {a.unit_text}",
            ][(number + k) % 4]
        path = subs / f"{number:02d}.ipynb"
        path.write_text(json.dumps(_notebook(record, number, 2, {"2.12": typed}), ensure_ascii=False), "utf-8")
    book = grade_submissions(subs, record)
    written = write_gradebook(book, tmp_path / "out", subs)
    feedback = {p.stem: p.read_text("utf-8") for p in written if p.parent.name == "відгуки"}
    assert len(feedback) == 6
    for number, (stem, text) in enumerate(sorted(feedback.items()), start=1):
        strings = set()
        for t in ("2.12", "4.1"):
            strings |= answers_strings(key.checkable(t, f"ф{number}"), words=False)
        found = [s for s in strings if re.search(rf"(?<![\d.,]){re.escape(s)}(?![\d])", text)]
        assert not found, (stem, found)


def test_personal_notebooks_refuse_a_fresh_block_that_shows_its_answer(fresh_assignment):
    """The leak guard searches a fresh variant's block for its own answers (not only the book's)."""
    books = PersonalNotebooks(fresh_assignment, fresh_assignment.record()["id"])
    books.check_leaks()
    task = fresh_assignment.tasks[fresh_assignment.task_index("2.12")]
    answer = books.key.checkable(task, "ф3")[0]
    block = books.block(task, "ф3")
    block[0] = {**block[0], "source": block[0]["source"] + f"\n\nНапр., {answer.ours_text.replace('.', ',')}."}
    with pytest.raises(ValueError, match="було б видно відповіді задачі 2.12"):
        books.check_leaks()


def test_personal_notebooks_refuse_a_fresh_block_that_shows_a_book_answer(fresh_assignment):
    """The guard's shortcut (a fresh block's texts searched once per task for the book's answers) still finds a book
    answer put into one fresh block, and names it as the search does."""
    books = PersonalNotebooks(fresh_assignment, fresh_assignment.record()["id"])
    task = fresh_assignment.tasks[fresh_assignment.task_index("2.12")]
    book_answer = AnswerKey().checkable("2.12", "1")[0].ours_text
    for variant in ("ф1", "ф2"):
        books.block(task, variant)  # the same texts in both blocks: the second is the shortcut's, if any
    block = books.block(task, "ф2")
    block[0] = {**block[0], "source": block[0]["source"] + f"\n\nНапр., {book_answer}."}
    with pytest.raises(ValueError, match=f"було б видно відповіді задачі 2.12 \\(клітинка 0: «{book_answer}»\\)"):
        books.check_leaks()


def test_the_leak_shortcut_clears_a_block_only_where_the_search_finds_nothing(fresh_assignment):
    """:meth:`PersonalNotebooks._fresh_clean` says «clean» only of a block the exact search finds clean; a block with
    its own answer or a book answer in a cell outside its data is sent to the search."""
    books = PersonalNotebooks(fresh_assignment, fresh_assignment.record()["id"])
    for task in fresh_assignment.tasks:
        if not has_fresh(task):
            continue
        book_strings = (answers_strings(AnswerKey().checkable(task.id, "1"), words=False), set())
        clean: set[str] = set()
        for variant in fresh_assignment.fresh[task.id]:
            assert books._fresh_clean(task, variant, book_strings, clean)
            search = books._fresh_search(book_strings, variant, task)
            cells = [nbformat.from_dict({**c, "id": f"c{k}"}) for k, c in enumerate(books.block(task, variant))]
            found = search(nbformat.v4.new_notebook(cells=cells), None)
            assert all(cells[k].metadata[KEY]["role"] in ("given", "check") for k, _ in found)
        for leak in (books.key.checkable(task, "ф1")[0].ours_text, sorted(book_strings[0])[0]):
            books = PersonalNotebooks(fresh_assignment, fresh_assignment.record()["id"])
            block = books.block(task, "ф1")
            block[2] = {**block[2], "source": block[2]["source"] + f" {leak}"}  # the work cell's hint
            assert not books._fresh_clean(task, "ф1", book_strings, set())


def test_the_answer_key_takes_the_fresh_variants_as_drawn(fresh_assignment, tmp_path, monkeypatch):
    """Drawing solves each fresh variant and judges its answers; the assignment hands those solutions to its answer
    key, so writing the key, the sheets and the notebooks solves no fresh variant again."""
    a = fresh_assignment
    solution, answers = a.solved["2.12", "ф3"]
    key = AnswerKey(tasks=a.tasks, solved=a.solved)
    assert key.solution("2.12", "ф3") is solution and key.answers("2.12", "ф3") is answers
    assert a.solved.keys() == {(t, v) for t, variants in a.fresh.items() for v in variants}
    solved = []
    own = extend_task.__globals__["Task"].solve

    def counted(task, variant, overrides=None):
        solved.append((task.id, variant))
        return own(task, variant, overrides)

    monkeypatch.setattr(extend_task.__globals__["Task"], "solve", counted)
    write_assignment(a, tmp_path / "out")
    assert solved and not [s for s in solved if is_fresh(s[1])]


def test_fresh_data_are_shown_as_the_book_shows_its_data():
    """A drawn datum is written with its own digits, in the unit the book's «Дано» uses."""
    task = get_task("4.1")
    (v,) = fresh_variants(task, ["5"], 11)
    solution = extend_task(task, [v]).solve(v.id)
    shown = {g.symbol: g for g in solution.given}
    for d in v.data:
        assert shown[d.symbol].digits == d.digits and shown[d.symbol].display_unit == d.shown
    assert shown["g_pl"].value == task.solve("5").given[-1].value  # the planet's gravity: the base's


def test_a_test_of_fresh_variants_is_graded_from_its_answer_cells(tmp_path):
    """``--mode test --fresh-variants``: the notebooks' answer cells, filled with the key's answers, get full marks."""
    out = tmp_path / "КР"
    write_assignment(assign_variants(group(3), ["2.12", "4.9"], 3, mode="test", fresh=True), out)
    record = read_assignment(out)
    key = AnswerKey(tasks=record_tasks(record))
    subs = tmp_path / "subs"
    for folder in sorted(p for p in (out / "для_студентів").iterdir() if p.is_dir()):
        for path in folder.glob("*.ipynb"):
            nb = nbformat.read(path, as_version=4)
            for cell in nb.cells:
                meta = cell.metadata.get(KEY, {})
                if meta.get("role") == "answer":
                    assert is_fresh(meta["variant"])
                    cell.source = (
                        f"{meta['prompt']} {_typed(key.answer(meta['task'], meta['variant'], meta['answer']))}"
                    )
            (subs / folder.name).mkdir(parents=True, exist_ok=True)
            nbformat.write(nb, subs / folder.name / path.name)
    book = grade_submissions(subs, record)
    assert not book.problems and all(s.total == s.maximum > 0 for s in book.students)


def test_an_answer_form_names_a_fresh_variant(fresh_assignment, tmp_path):
    """A teacher's form (``grade --answers``) naming the fresh variant «ф2» is graded against it; naming another
    student's «ф3» is reported and not graded."""
    record = fresh_assignment.record()
    key = AnswerKey(tasks=fresh_assignment.tasks)
    (f,) = [a for a in key.checkable("2.12", "ф2") if a.name == "f"]
    form = tmp_path / "форма.csv"
    form.write_text(
        f"id;task;quantity;answer;variant\nKV-00002;2.12;f;{_typed(f)};ф2\nKV-00002;4.1;omega_1;1 с⁻¹;ф3\n", "utf-8"
    )
    subs = tmp_path / "subs"
    subs.mkdir()
    book = grade_submissions(subs, record, answers=[form])
    (task,) = [t for t in book.students[1].tasks if t.task == "2.12"]
    assert [v.status for v in task.verdicts if v.name == "f"] == [Verdict.RIGHT]
    assert any("варіант «ф3» задачі 4.1" in p.reason for p in book.problems), book.problems
