"""The statements the package ships (gyrolab/teach/handout/statements.json) are the ones marked in the book."""

from __future__ import annotations

import json
import pathlib

import nbformat
import pytest

from gyrolab.course.registry import all_tasks
from gyrolab.teach.handout import statements

BOOK = pathlib.Path(__file__).resolve().parents[1] / "book"


def test_the_shipped_statements_are_the_books():
    assert statements.shipped() == statements.read_book(BOOK), (
        "the book's statements changed: python -m gyrolab.teach.handout.statements book"
    )


def test_a_stale_shipped_file_is_noticed(tmp_path, monkeypatch):
    stale = statements.shipped()
    stale["statements"]["2.12"] += " Застаріле речення."
    (tmp_path / "statements.json").write_text(json.dumps(stale, ensure_ascii=False), encoding="utf-8")
    monkeypatch.setattr(statements, "SHIPPED", tmp_path / "statements.json")
    assert statements.shipped() != statements.read_book(BOOK)


def test_every_task_of_the_book_has_a_marked_statement():
    assert sorted(statements.shipped()["statements"]) == sorted(t.id for t in all_tasks())


@pytest.mark.parametrize(
    "marks, message",
    [
        ([{"task": "2.8", "from": "Статор", "to": "Ротор."}], "немає в тексті"),
        ([{"task": "2.8", "from": "Ротор", "to": "Статор."}], "кінця умови задачі 2.8"),
        ([{"task": "2.8", "from": "**2.8.**", "to": "Ротор."}] * 2, "двічі"),
        ([{"task": "2.8", "from": "**2.8.**"}], "task, from, to"),
        ({"task": "2.8"}, "списком"),
    ],
)
def test_a_bad_statement_mark_is_refused_with_a_clear_error(marks, message):
    cell = nbformat.v4.new_markdown_cell("**2.8.** Ротор.", metadata={"gyrolab": {"statements": marks}})
    with pytest.raises(ValueError, match=message):
        statements.statement_spans(cell, "chapter2.ipynb, клітинка 26")


def test_each_statement_asks_what_its_task_answers():
    """Found in use: 2.1's statement also asked for the angular velocity's projections, which are 2.2's answers (2.1
    neither checks nor grades them)."""
    shipped = statements.shipped()["statements"]
    assert "кутової" not in shipped["2.1"] and "матрицю напрямних" in shipped["2.1"]
    assert "проєкції" in shipped["2.2"] and "кутової швидкості" in shipped["2.2"]
