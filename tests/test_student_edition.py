"""The student edition: solutions removed, self-checks in their place, and a leak guard that can fail."""
import pathlib

import nbformat
import pytest

from gyrolab.teach.cli import main
from gyrolab.teach.student_edition import SOLUTION_TAG, leaks, student_notebook, tasks_in, write_student_edition

BOOK = pathlib.Path(__file__).resolve().parent.parent / "book"
CHAPTERS = sorted(BOOK.glob("chapter*.ipynb"))


def _chapter(path):
    nb = nbformat.read(path, as_version=4)
    return nb, list(dict.fromkeys(t for c in nb.cells for t in tasks_in(c.source)))


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_no_answer_survives_in_the_student_edition(path):
    nb, task_ids = _chapter(path)
    student = student_notebook(nb)
    assert leaks(student, task_ids) == []
    assert not any(c.get("outputs") for c in student.cells if c.cell_type == "code")
    assert not any(SOLUTION_TAG in c.metadata.get("tags", []) for c in student.cells)


@pytest.mark.parametrize("path", [p for p in CHAPTERS if p.stem != "chapter3"], ids=lambda p: p.stem)
def test_the_guard_sees_the_answers_of_the_full_notebook(path):
    """Not a vacuous guard: the source notebook (with its worked solutions) does show answers.

    Chapter 3's answers are equations only: there the guarantee is that every output is cleared and
    every solution cell removed (the test above).
    """
    nb, task_ids = _chapter(path)
    assert len(leaks(nb, task_ids)) > 5


def test_a_planted_answer_is_caught():
    nb, task_ids = _chapter(BOOK / "chapter4.ipynb")
    student = student_notebook(nb)
    student.cells.append(nbformat.v4.new_markdown_cell("Відповідь: ω₂ = 2618 с⁻¹."))
    found = leaks(student, task_ids)
    assert found and found[0][0] == len(student.cells) - 1 and "2618" in found[0][1]


def test_a_planted_printed_answer_in_an_output_is_caught():
    nb, task_ids = _chapter(BOOK / "chapter2.ipynb")
    student = student_notebook(nb)
    cell = nbformat.v4.new_code_cell("1 + 1")
    cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="F = 15503 N\n")]
    student.cells.append(cell)
    assert any(s == "15503" for _, s in leaks(student, task_ids))


def test_every_task_with_a_checkable_answer_gets_a_self_check():
    nb, task_ids = _chapter(BOOK / "chapter4.ipynb")
    student = student_notebook(nb)
    checks = [c.source for c in student.cells if c.source.startswith("self_check(")]
    assert checks == [f'self_check("{t}")' for t in task_ids]
    assert student.cells[[c.source for c in student.cells].index(checks[0]) - 1].source.startswith("from gyrolab.teach.selfcheck")


def _small_book(folder, chapters=3, note=""):
    """A book of copies of chapter 1 (cheap to guard: numeric answers only), for the writer's own tests."""
    folder.mkdir()
    for k in range(1, chapters + 1):
        nb = nbformat.read(BOOK / "chapter1.ipynb", as_version=4)
        if note:
            nb.cells.insert(0, nbformat.v4.new_markdown_cell(note))
        nbformat.write(nb, folder / f"chapter{k}.ipynb")
    return folder


def test_write_refuses_an_existing_folder_and_overwrites_when_told(tmp_path):
    book = _small_book(tmp_path / "book")
    out = tmp_path / "students"
    written = write_student_edition(out, book_dir=book)
    assert sorted(p.name for p in written) == ["chapter1.ipynb", "chapter2.ipynb", "chapter3.ipynb"]
    with pytest.raises(FileExistsError, match="exists"):
        write_student_edition(out, book_dir=book)
    assert len(write_student_edition(out, book_dir=book, overwrite=True)) == 3


def test_cli_student_edition(tmp_path, capsys):
    assert main(["student-edition", "--out", str(tmp_path / "s")]) == 0
    assert "student notebooks" in capsys.readouterr().out
    assert main(["student-edition", "--out", str(tmp_path / "s")]) == 1
    assert "exists" in capsys.readouterr().err


def _state(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


@pytest.mark.parametrize("out", ["book", "book/students", ".", str(BOOK)])
def test_the_teachers_notebooks_cannot_be_replaced(tmp_path, capsys, monkeypatch, out):
    """Issue: `student-edition --out book --overwrite` replaced the solution notebooks with the stripped ones."""
    monkeypatch.chdir(BOOK.parent)
    before = _state(BOOK)
    assert main(["student-edition", "--out", out, "--overwrite"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "the project" in err
    assert _state(BOOK) == before and not (BOOK / "students").exists()


def test_a_failing_chapter_leaves_the_previous_edition(tmp_path, monkeypatch):
    """The leak guard refusing the third chapter: nothing written, the earlier edition (and a teacher's file) intact."""
    from gyrolab.teach import student_edition

    earlier = _small_book(tmp_path / "book-last-year", note="Видання минулого року.")  # the edition to keep differs from the new one
    book = _small_book(tmp_path / "book")
    out = tmp_path / "students"
    write_student_edition(out, book_dir=earlier)
    (out / "README-для-групи.md").write_text("моє", encoding="utf-8")
    before = {p.name: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    calls = []
    real = student_edition.leaks

    def leaking(nb, task_ids):
        calls.append(1)
        return [(0, "planted")] if len(calls) == 3 else real(nb, task_ids)

    monkeypatch.setattr(student_edition, "leaks", leaking)
    with pytest.raises(ValueError, match="would still show answers"):
        write_student_edition(out, book_dir=book, overwrite=True)
    assert {p.name: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["book", "book-last-year", "students"]
    monkeypatch.undo()
    write_student_edition(out, book_dir=book, overwrite=True)
    assert (out / "README-для-групи.md").read_text(encoding="utf-8") == "моє"  # not ours: kept
    for k in (1, 2, 3):
        nbformat.validate(nbformat.read(out / f"chapter{k}.ipynb", as_version=4))
    assert "Видання минулого року." not in (out / "chapter1.ipynb").read_text(encoding="utf-8")


@pytest.mark.parametrize("name", [p.stem for p in CHAPTERS])
def test_a_student_notebook_runs_top_to_bottom(tmp_path, name):
    """The student edition is not only clean but usable: every cell, self-checks included, executes."""
    from nbclient import NotebookClient

    nb, _ = _chapter(BOOK / f"{name}.ipynb")
    student = student_notebook(nb)
    NotebookClient(student, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in student.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert errors == []
    assert any("self_check(" in c.source and c.outputs for c in student.cells)
