"""Who wrote a task's answers is said right: our own tasks (chapter 5, beyond the practicum) are never compared with
«the practicum's answers», and the practicum's tasks still are.

Every surface that shows a stored answer beside ours is read as a reader, a student or a teacher reads it: the
comparison table (text, HTML), a worked solution (text, Markdown), the self-check's verdict on a right answer, and the
teacher's key (CSV and HTML).
"""

from __future__ import annotations

import pytest

from gyrolab.core.task import AnswerTable
from gyrolab.course.registry import all_tasks, get_task
from gyrolab.present.views import ComparisonTable, SolutionView
from gyrolab.teach.formats.group import parse_group
from gyrolab.teach.handout.assign import assign_variants
from gyrolab.teach.handout.key import KEY_COLUMNS, key_csv, key_html
from gyrolab.teach.typed.key import AnswerKey

OURS = [t.id for t in all_tasks() if t.answers is not None and t.answers.source == "gyrolab"]
PRACTICUM = "1.1"


def test_our_own_tasks_are_the_ones_beyond_the_practicum():
    assert OURS == ["5.1", "5.2", "5.3", "5.4"]
    assert all(t.answers.source == "practicum" for t in all_tasks() if t.answers is not None and t.chapter < 5)


def _surfaces(task_id: str) -> dict[str, str]:
    task = get_task(task_id)
    table = ComparisonTable(task)
    view = SolutionView(task, task.solve(task.variants[0]))
    return {
        "table text": repr(table),
        "table html": table._repr_html_(),
        "solution text": repr(view),
        "solution markdown": view._repr_markdown_(),
    }


@pytest.mark.parametrize("task_id", OURS)
def test_our_own_answers_are_never_called_the_practicums(task_id):
    for surface, text in _surfaces(task_id).items():
        assert "практикум" not in text, f"{task_id}, {surface}: {text[:300]}"
    table = ComparisonTable(get_task(task_id))
    assert "таблиця" in repr(table).splitlines()[1]  # the column beside ours
    assert "записан" in table._repr_html_()  # «N записаних відповідей, …» in the caption


def test_the_practicums_answers_are_still_the_practicums():
    for surface, text in _surfaces(PRACTICUM).items():
        assert "практикум" in text, f"{PRACTICUM}, {surface}"


def test_the_self_check_names_whose_precision_it_took():
    key = AnswerKey()
    ours = key.checkable("5.4", "1")[0]
    verdict = key.judge("5.4", "1", ours, ours.ours_text.replace(".", ",") + " °/год")
    assert verdict.ok, verdict.message
    assert "практикум" not in verdict.message and "записаній відповіді" in verdict.message, verdict.message
    book = key.find("2.12", "1", "f")
    assert "відповіді практикуму" in key.judge("2.12", "1", book, "833 Гц").message


def test_the_key_leaves_the_practicums_column_empty_for_our_own_tasks():
    a = assign_variants(parse_group("id\nKV-01\n"), [PRACTICUM, "5.4"], seed=3)
    lines = "".join(key_csv(a)).splitlines()
    column = KEY_COLUMNS.index("у практикумі")
    cells = [line.split(";") for line in lines[1:]]
    printed = {c[3]: [] for c in cells}
    for c in cells:
        printed[c[3]].append(c[column])
    assert all(printed["задача 1.1"]) and not any(printed["задача 5.4"]), printed
    page = "".join(key_html(a))
    section = page[page.index("<h2>Задача 5.4") :]
    assert section.count("<td>—</td>") == len(printed["задача 5.4"])


def test_an_answer_table_names_who_wrote_it():
    with pytest.raises(ValueError, match="source must be one of 'practicum', 'gyrolab', got 'ours'"):
        AnswerTable("tasks_5_1.csv", "variant", source="ours")
