"""Hostile submissions: whatever a file holds, `grade` reports it with a reason or reads it safely — it never runs it,
never crashes, never blocks on it, and nothing from it reaches the teacher's page or the feedback unescaped."""

import csv
import json
import os
import pathlib
import re

import pytest
from test_grade import answer_output, make_record, notebook, put, right_answers

from gyrolab.teach.formats.practical import MAX_TYPED
from gyrolab.teach.grading.grade import grade_submissions
from gyrolab.teach.grading.gradebook import gradebook_html, write_gradebook
from gyrolab.teach.grading.model import MAX_PROBLEMS_PER_FILE

SCRIPT = "<script>alert('x')</script>"


@pytest.fixture
def setup(tmp_path):
    record = make_record(
        ["2.12", "2.1"], [{"2.12": "1", "2.1": "1"}, {"2.12": "2", "2.1": "2"}], names=["Коваль Анна", "Мельник Петро"]
    )
    subs = tmp_path / "subs"
    subs.mkdir()
    return record, subs, tmp_path


def graded(record, subs, tmp_path, out="out", answers=()):
    """Grade and write; the book and the texts written (page, csv, each feedback)."""
    book = grade_submissions(subs, record, answers)
    written = write_gradebook(book, tmp_path / out, subs)
    texts = {
        p.name if p.parent.name != "відгуки" else f"відгуки/{p.name}": p.read_text(encoding="utf-8-sig")
        for p in written
        if p.suffix != ".pdf"  # the group's PDF: its texts are checked by tests/test_grade_group.py
    }
    return book, texts


def reason(book, source):
    found = [p.reason for p in book.problems if p.source == source]
    assert found, (source, [p.line() for p in book.problems])
    return " | ".join(found)


def _meta(record, **changes):
    nb = notebook(record, 1, 2, [answer_output("2.12", "1", right_answers("2.12", "1"))])
    nb["metadata"]["gyrolab"].update(changes)
    return nb


@pytest.mark.parametrize(
    "changes,field",
    [
        ({"student": {"number": "1", "id": "KV-01", "name": "Коваль Анна"}}, "студент"),
        ({"student": {"number": True, "id": "KV-01", "name": "Коваль Анна"}}, "студент"),
        ({"student": {"number": 1, "id": ["KV-01"], "name": "Коваль Анна"}}, "студент"),
        ({"student": {"number": 1, "id": "KV-01", "name": "Я" * 1_000_000}}, "студент"),
        ({"student": {"number": 1, "id": "KV-01", "name": "Коваль\nАнна"}}, "студент"),
        ({"student": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}, "студент"),
        ({"chapter": "2"}, "розділ"),
        ({"chapter": True}, "розділ"),
        ({"chapter": 2.0}, "розділ"),
        ({"tasks": ["2.12"]}, "задачі"),
        ({"tasks": {"2.12": 1}}, "задачі"),
        ({"tasks": {"<b>": "1"}}, "задачі"),
        ({"assignment": 12345}, "ідентифікатор завдання"),
        ({"assignment": "x" * 10_000}, "ідентифікатор завдання"),
        ({"format": 2}, "вид або формат"),
        ({"kind": "student-edition"}, "вид або формат"),
    ],
)
def test_crafted_metadata_are_refused_with_the_field_named(setup, changes, field):
    record, subs, tmp_path = setup
    put(subs, "crafted.ipynb", _meta(record, **changes))
    book, _ = graded(record, subs, tmp_path)
    assert f"метадані gyrolab пошкоджені — {field}" in reason(book, "crafted.ipynb")
    assert book.students[0].total == 0


@pytest.mark.parametrize("metadata", [[], "gyrolab", {"gyrolab": []}, {"gyrolab": "personal"}])
def test_metadata_of_the_wrong_kind_are_no_identity(setup, metadata):
    record, subs, tmp_path = setup
    nb = _meta(record)
    nb["metadata"] = metadata
    put(subs, "odd.ipynb", nb)
    book, _ = graded(record, subs, tmp_path)
    assert "блокнот без метаданих" in reason(book, "odd.ipynb") or "пошкоджені" in reason(book, "odd.ipynb")


def test_json_that_is_too_deep_or_holds_a_huge_integer_is_refused(setup):
    record, subs, tmp_path = setup
    (subs / "deep.ipynb").write_text('{"a":' * 100_000 + "1" + "}" * 100_000, encoding="utf-8")
    (subs / "bigint.ipynb").write_text('{"metadata": ' + "9" * 5000 + "}", encoding="utf-8")
    (subs / "empty.ipynb").write_bytes(b"")
    (subs / "nul.ipynb").write_bytes(b"\x00" * 100)
    book, _ = graded(record, subs, tmp_path)
    assert "забагато вкладених структур" in reason(book, "deep.ipynb")
    assert "число з понад 4300 цифр" in reason(book, "bigint.ipynb")
    assert "не JSON" in reason(book, "empty.ipynb") and "не JSON" in reason(book, "nul.ipynb")


def test_a_record_that_claims_right_for_a_wrong_answer_and_junk_beside_it(setup):
    record, subs, tmp_path = setup
    lies = answer_output("2.12", "1", {"f": "9999 Гц", "theta_m": "2 ″"}, status="right")
    lies["data"]["application/vnd.gyrolab.answers+json"]["points"] = 100
    lies["data"]["application/vnd.gyrolab.answers+json"]["answers"]["f"]["ok"] = True
    put(subs, "a.ipynb", notebook(record, 1, 2, [lies]))
    book, texts = graded(record, subs, tmp_path)
    assert [v.status for v in book.students[0].tasks[0].verdicts] == ["wrong", "wrong"]
    assert book.students[0].total == 0 and "KV-01;Коваль Анна;0;0;0\n" in texts["gradebook.csv"]


def test_script_in_answers_names_and_file_names_is_escaped_everywhere(setup):
    record = make_record(["2.12"], [{"2.12": "1"}], names=[f'{SCRIPT}=1+1;"x"'], ids=['=HYPERLINK("http://e")'])
    _, subs, tmp_path = setup
    outs = [answer_output("2.12", "1", {"f": SCRIPT, "theta_m": f"1 {SCRIPT}", "<img src=x onerror=alert(1)>": "1"})]
    put(subs, "<img src=x onerror=alert(2)>.ipynb", notebook(record, 1, 2, outs))
    nb = notebook(record, 1, 2, [])
    nb["metadata"]["gyrolab"]["student"]["name"] = "<b>Чужий</b>"
    put(subs, "stranger.ipynb", nb)
    book, texts = graded(record, subs, tmp_path)
    page, md = texts["gradebook.html"], texts["відгуки/01_script_alert_x_script_1_1_x_HYPERLINK_http_e.md"]
    assert "<script" not in page and "<img" not in page and "<b>Чужий" not in page
    assert (
        "&lt;script&gt;" in page
        and "&lt;img src=x onerror=alert(2)&gt;.ipynb" in page
        and "&lt;b&gt;Чужий&lt;/b&gt;" in page
    )
    assert not re.search(r"(?<!\\)[<>]", md) and "\\<script\\>" in md  # every angle bracket escaped for Markdown
    assert [v.status for v in book.students[0].tasks[0].verdicts] == ["unreadable", "unreadable"]
    rows = list(csv.reader(texts["gradebook.csv"].splitlines(), delimiter=";"))
    assert rows[1][:2] == ['\'=HYPERLINK("http://e")', f'{SCRIPT}=1+1;"x"']  # quoted cell; no formula runs


def test_control_characters_surrogates_and_undecodable_file_names_are_shown_safely(setup):
    record, subs, tmp_path = setup
    nb = notebook(record, 1, 2, [answer_output("2.12", "1", {"f": "833\ud800 Гц", "theta_m": "\x1b[31m1 ″\u202e"})])
    (subs / "s.ipynb").write_text(json.dumps(nb), encoding="utf-8")  # json.dumps escapes the lone surrogate as \\ud800
    stranger = notebook(record, 1, 2, [], student={"number": 1, "id": "KV-01", "name": "Коваль\ud800 Анна\x1b[2J"})
    (subs / "t.ipynb").write_text(json.dumps(stranger), encoding="utf-8")
    fd = os.open(os.fsencode(subs) + b"/bad\xff\x1b[2J.ipynb", os.O_WRONLY | os.O_CREAT)
    os.write(fd, b"not json")
    os.close(fd)
    book, texts = graded(record, subs, tmp_path)
    assert "невідомий студент №1 «Коваль� Анна�[2J (KV-01)»" in reason(book, "t.ipynb")
    assert "файл не JSON" in reason(book, "bad��[2J.ipynb")
    for text in texts.values():
        assert "\x1b" not in text and "\u202e" not in text
    assert [v.status for v in book.students[0].tasks[0].verdicts] == ["unreadable", "unreadable"]


def test_files_that_are_not_regular_are_never_opened(setup):
    record, subs, tmp_path = setup
    os.mkfifo(subs / "fifo.ipynb")  # opening it would block for ever
    os.symlink("/dev/zero", subs / "zero.ipynb")  # reading it would never end
    os.symlink(subs, subs / "loop")  # a folder that holds itself
    os.symlink(subs / "nowhere.ipynb", subs / "dangling.ipynb")
    secret = tmp_path / "secret.ipynb"  # found in review: a link to a file elsewhere was opened and read
    secret.write_text('{"cells": []}', encoding="utf-8")
    os.symlink(secret, subs / "link.ipynb")
    book, _ = graded(record, subs, tmp_path)
    assert "не звичайний файл" in reason(book, "fifo.ipynb") and "символьне посилання" in reason(book, "zero.ipynb")
    assert "посилання на теку" in reason(book, "loop") and "символьне посилання" in reason(book, "dangling.ipynb")
    assert "символьне посилання" in reason(book, "link.ipynb")


def test_malformed_structures_inside_a_notebook_are_skipped_and_counted(setup):
    record, subs, tmp_path = setup
    nb = notebook(record, 1, 2, [answer_output("2.12", "1", right_answers("2.12", "1"))])
    mime = "application/vnd.gyrolab.answers+json"
    nb["cells"] += [
        "a cell that is a string",
        {"cell_type": "code", "outputs": {"not": "a list"}},
        {"cell_type": "code", "outputs": ["x", 1, None]},
        {
            "cell_type": "code",
            "outputs": [
                {"data": [mime]},
                {"data": {mime: "text"}},
                {"data": {mime: {"format": 1, "task": "2.12"}}},
                {"data": {mime: {"format": 1, "task": "2.12", "variant": "1", "answers": {"f": {"typed": 833}}}}},
                {
                    "data": {
                        mime: {
                            "format": 1,
                            "task": "2.12",
                            "variant": "1",
                            "answers": {"f": {"typed": "1" * (MAX_TYPED + 1)}},
                        }
                    }
                },
            ],
        },
    ]
    put(subs, "a.ipynb", nb)
    book, _ = graded(record, subs, tmp_path)
    assert "пошкоджених записів відповідей — 4" in reason(book, "a.ipynb")
    assert book.students[0].tasks[0].points == 2  # the valid record before the junk still counts


def test_a_flood_of_records_and_unknown_names_is_judged_once_per_answer_and_reported_briefly(setup):
    record, subs, tmp_path = setup
    junk = {f"<x{k}>": "1" for k in range(99)}
    outs = [answer_output("2.12", "1", {**junk, "f": f"{800 + k % 50} Гц"}) for k in range(2000)]
    outs.append(
        answer_output("2.1", "1", {"dcm[1,1]": "(" * 3000, "dcm[1,2]": "-sin(beta)", "dcm[1,3]": "x" * MAX_TYPED})
    )
    put(subs, "flood.ipynb", nb := notebook(record, 1, 2, outs))
    assert len(json.dumps(nb)) > 3_000_000
    book, texts = graded(record, subs, tmp_path)
    t212, t21 = book.students[0].tasks
    assert [v.status for v in t212.verdicts] == ["wrong", "missing"]  # the last record wins: 849 Гц
    assert [v.status for v in t21.verdicts[:3]] == ["unreadable", "right", "unreadable"]
    lines = [p for p in book.problems if p.source == "flood.ipynb"]
    assert len(lines) == 1 and "невідомих величин задачі 2.12 («<x0>», «<x10>», «<x11>» …)" in lines[0].reason
    assert len(texts["gradebook.html"]) < 200_000


def test_answer_forms_that_are_hostile_are_refused_or_capped(setup):
    record, subs, tmp_path = setup
    forms = tmp_path / "forms"  # the teacher's forms: given with --answers, never found among the notebooks
    forms.mkdir()
    (forms / "wide.csv").write_text("id,task,quantity,answer\nKV-01,2.12,f," + "8" * 200_000 + "\n", encoding="utf-8")
    (forms / "cp1251.csv").write_bytes("id,task,quantity,answer\nKV-01,2.12,f,833 Гц\n".encode("cp1251"))
    (forms / "many.csv").write_text(
        "id;task;quantity;answer\n" + "KV-99;2.12;f;1\n" * 10_000 + "KV-02;2.12;f;1333 Гц\n", encoding="utf-8"
    )
    (forms / "long.csv").write_text(
        f"id,task,quantity,answer\nKV-01,2.12,f,{'1' * (MAX_TYPED + 1)}\n", encoding="utf-8"
    )
    (forms / "empty.csv").write_text("\n\n", encoding="utf-8")
    (forms / "nul.csv").write_bytes(b"id,task,quantity,answer\nKV-01,2.12,f,8\x0033\n")
    book, _ = graded(record, subs, tmp_path, answers=sorted(forms.iterdir()))
    assert "не CSV" in reason(book, str(forms / "wide.csv")) and "не в кодуванні UTF-8" in reason(
        book, str(forms / "cp1251.csv")
    )
    many = [p.reason for p in book.problems if p.source == str(forms / "many.csv")]
    assert (
        len(many) == MAX_PROBLEMS_PER_FILE + 1
        and many[-1] == f"і ще {10_000 - MAX_PROBLEMS_PER_FILE} проблем у цьому файлі"
    )
    assert "довша за" in reason(book, str(forms / "long.csv")) and "порожній CSV" in reason(
        book, str(forms / "empty.csv")
    )
    assert book.students[1].tasks[0].points == 1 and book.students[0].tasks[0].points == 0


def test_a_notebook_near_the_size_limit_with_a_huge_cell_is_read(setup):
    record, subs, tmp_path = setup
    nb = notebook(record, 1, 2, [answer_output("2.12", "1", right_answers("2.12", "1"))])
    nb["cells"].insert(0, {"cell_type": "markdown", "metadata": {}, "source": "ж" * 9_000_000})  # 18 MB of UTF-8
    put(subs, "big.ipynb", nb)
    book, _ = graded(record, subs, tmp_path)
    assert book.students[0].tasks[0].points == 2 and not book.problems


def test_nothing_is_executed(setup):
    """A notebook's code cells, its outputs' scripts and a pickle are data: no code of theirs runs."""
    record, subs, tmp_path = setup
    marker = tmp_path / "ran"
    nb = notebook(record, 1, 2, [answer_output("2.12", "1", right_answers("2.12", "1"))])
    nb["cells"].append(
        {"cell_type": "code", "metadata": {}, "outputs": [], "source": f"open({str(marker)!r}, 'w').write('x')"}
    )
    put(subs, "a.ipynb", nb)
    (subs / "b.ipynb").write_bytes(b"\x80\x04\x95cos\nsystem\n(S'touch " + os.fsencode(marker) + b"'\ntR.")
    book, _ = graded(record, subs, tmp_path)
    assert (
        not marker.exists()
        and book.students[0].tasks[0].points == 2
        and "не текст у кодуванні UTF-8" in reason(book, "b.ipynb")
    )


def test_the_output_never_lands_in_the_submissions_and_keeps_the_teachers_files(setup):
    record, subs, tmp_path = setup
    put(subs, "a.ipynb", notebook(record, 1, 2, [answer_output("2.12", "1", right_answers("2.12", "1"))]))
    book, _ = graded(record, subs, tmp_path)
    (tmp_path / "out" / "мої_нотатки.txt").write_text("не чіпати", encoding="utf-8")
    write_gradebook(book, tmp_path / "out", subs, overwrite=True)
    assert (tmp_path / "out" / "мої_нотатки.txt").read_text(encoding="utf-8") == "не чіпати"
    assert sorted(p.name for p in subs.iterdir()) == ["a.ipynb"]
    assert pathlib.Path(tmp_path / "out" / "gradebook.csv").read_bytes().startswith(b"\xef\xbb\xbf")


# --------------------------------------------------------------------- one command's output is never another's


def _tree(folder: pathlib.Path) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_grade_never_writes_over_an_assign_folder_nor_assign_over_a_gradebook(tmp_path, capsys):
    """Found in review: `grade --overwrite --out ЛА-31` removed the key, the record and every personal notebook."""
    from gyrolab.cli.commands import main

    group = tmp_path / "group.csv"
    group.write_text("name,id\nКоваль Анна,KV-01\nПетренко Ольга,KV-02\n", encoding="utf-8")
    assigned = tmp_path / "ЛА-31"
    assert main(["assign", str(group), "--tasks", "2.12", "--seed", "3", "--out", str(assigned)]) == 0
    (assigned / "нотатки.txt").write_text("мої нотатки", encoding="utf-8")
    before = _tree(assigned)
    subs = tmp_path / "здані"
    subs.mkdir()
    for out in (assigned, assigned / "для_викладача", tmp_path):  # the assign folder, its part, a folder holding it
        code = main(["grade", str(subs), "--assignment", str(assigned), "--out", str(out), "--overwrite"])
        assert code == 1, out
    assert _tree(assigned) == before
    capsys.readouterr()
    grades = tmp_path / "оцінки"
    assert main(["grade", str(subs), "--assignment", str(assigned), "--out", str(grades)]) == 0
    graded = _tree(grades)
    assert main(["assign", str(group), "--tasks", "2.12", "--seed", "3", "--out", str(grades), "--overwrite"]) == 1
    assert "записала команда grade, а не assign" in capsys.readouterr().err
    assert _tree(grades) == graded
    assert main(["grade", str(subs), "--assignment", str(assigned), "--out", str(grades), "--overwrite"]) == 0


# --------------------------------------------------------------------- whose a notebook is: the path checks it


def _wrong_everywhere(record, number):
    """Student ``number``'s chapter-2 notebook with every answer of both tasks recorded wrong."""
    from gyrolab.teach.typed.key import checkable_answers

    s = record["students"][number - 1]
    outs = [
        answer_output(t, s["variants"][t], {a.name: "12345 кг" for a in checkable_answers(t, s["variants"][t])})
        for t in ("2.12", "2.1")
    ]
    return notebook(record, number, 2, outs)


def _put_right(subs, name, record, number):
    """Student ``number``'s chapter-2 notebook with the right answers of task 2.12, at ``name``."""
    variant = record["students"][number - 1]["variants"]["2.12"]
    put(subs, name, notebook(record, number, 2, [answer_output("2.12", variant, right_answers("2.12", variant))]))


@pytest.mark.parametrize("folder", ["Коваль Анна_KV-01", "Коваль Анна_4242_assignsubmission_file_", "01_KV-01"])
def test_a_classmates_copy_with_more_wrong_answers_never_displaces_their_own_notebook(setup, folder):
    """The review's defect 1: KV-02's notebook, copied with every answer wrong into KV-01's folder, made KV-02 score 0
    (the copy had more answers, so `choose` graded it); the copy is now a conflict, graded for nobody."""
    record, subs, tmp_path = setup
    own = notebook(record, 2, 2, [answer_output("2.12", "2", {"f": right_answers("2.12", "2")["f"]})])
    put(subs, "02_KV-02/chapter2.ipynb", own)
    put(subs, f"{folder}/extra.ipynb", _wrong_everywhere(record, 2))
    book = grade_submissions(subs, record)
    assert [s.total for s in book.students] == [0, 1]
    assert book.students[1].sources == ("02_KV-02/chapter2.ipynb",) and not book.students[0].sources
    conflict = reason(book, f"{folder}/extra.ipynb")
    assert conflict.startswith("конфлікт: за метаданими це блокнот Мельник Петро (KV-02), а ") and (
        "належить Коваль Анна (KV-01) — не оцінено ні для кого" in conflict
    )
    # the copy is read but held: it is not among the notebooks with an answer that were graded
    assert (book.notebooks, book.answered, book.held) == (2, 1, 1)
    assert [s.submitted for s in book.students] == [False, True]
    page = "".join(gradebook_html(book))
    assert (
        "з них із хоча б однією відповіддю — 1; не оцінено ні для кого (конфлікт власника чи Ваше рішення --owner) — 1"
        in page
    )


def test_a_copy_in_a_flat_folder_beside_the_students_own_folder_is_not_graded(setup):
    record, subs, tmp_path = setup
    _put_right(subs, "02_KV-02/chapter2.ipynb", record, 2)
    put(subs, "extra.ipynb", _wrong_everywhere(record, 2))
    book = grade_submissions(subs, record)
    assert book.students[1].total == 2 and book.students[1].sources == ("02_KV-02/chapter2.ipynb",)
    assert "шлях до нього не називає цього студента; оцінено «02_KV-02/chapter2.ipynb» (тека «02_KV-02»)" in reason(
        book, "extra.ipynb"
    )


def test_a_moodle_folder_naming_nobody_of_the_list_grades_nobody_and_says_so(setup):
    record, subs, tmp_path = setup
    _put_right(subs, "Хтось Чужий_77_assignsubmission_file_/chapter2.ipynb", record, 1)
    book = grade_submissions(subs, record)
    assert book.students[0].total == 0
    assert "не називає жодного студента зі списку групи" in reason(book, "Хтось Чужий_77_assignsubmission_file_")
    assert "а тека Moodle «Хтось Чужий_77_assignsubmission_file_» належить когось поза списком групи" in reason(
        book, "Хтось Чужий_77_assignsubmission_file_/chapter2.ipynb"
    )


TEAM_1, TEAM_2 = "Бригада 1_301_assignsubmission_file_", "Бригада 2_302_assignsubmission_file_"


def test_moodles_team_folders_grade_nobody_and_say_how_unless_told_they_are_teams(setup):
    """Moodle's team submissions: a folder per team (mod/assign/classes/downloader.php: the group's name and id), its
    members' notebooks inside. Read as participants' folders they name nobody; with teams=True each notebook is
    graded for the student its metadata name, and no feedback is written for Moodle."""
    record, subs, tmp_path = setup
    _put_right(subs, f"{TEAM_1}/chapter2.ipynb", record, 1)
    _put_right(subs, f"{TEAM_1}/Мельник/chapter2.ipynb", record, 2)
    alone = grade_submissions(subs, record)
    assert [s.total for s in alone.students] == [0, 0]
    assert "якщо подання в Moodle командні (теки названо за командами), додайте --teams" in reason(alone, TEAM_1)
    book = grade_submissions(subs, record, teams=True)
    assert [s.total for s in book.students] == [2, 2] and book.teams and not book.participants
    assert not [p for p in book.problems if TEAM_1 in p.source]
    page = "".join(gradebook_html(book))
    assert "Подання командні (--teams)" in page and "Відгуків для Moodle не записано" in page
    written = write_gradebook(book, tmp_path / "out", subs)
    assert not (tmp_path / "out" / "відгуки-Moodle.zip").exists(), written


def test_a_copy_in_another_teams_folder_is_not_preferred_to_the_students_own(setup):
    """A team can hand in anyone's notebook: a copy of KV-02's with every answer wrong, in another team's folder, and
    KV-02's own in theirs — neither path names the student, so neither is graded until the teacher decides."""
    record, subs, tmp_path = setup
    _put_right(subs, f"{TEAM_1}/chapter2.ipynb", record, 2)
    put(subs, f"{TEAM_2}/chapter2.ipynb", _wrong_everywhere(record, 2))
    book = grade_submissions(subs, record, teams=True)
    assert book.students[1].total == 0 and not book.students[1].sources
    assert any(p.source.startswith((TEAM_1, TEAM_2)) for p in book.problems)
    decided = grade_submissions(subs, record, owners=[f"{TEAM_2}/chapter2.ipynb=-"], teams=True)
    assert decided.students[1].total == 2 and decided.students[1].sources == (f"{TEAM_1}/chapter2.ipynb",)
