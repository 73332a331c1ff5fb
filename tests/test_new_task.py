"""Adding a task is a documented path (CONTRIBUTING.md): a toy task from a variant table, a formula and a solver,
registered without editing any gyrolab file, is seen by the CLI, the checker, the assignment, the self-check
and the student edition."""
import csv
import io
import pathlib

import nbformat
import pytest
import sympy as sp

from gyrolab.core.check import AnswerMismatch, verify_task
from gyrolab.core.formula import Formula
from gyrolab.core.task import AnswerTable, Calculation, Quantity, Task
from gyrolab.course.registry import all_tasks, get_task, register
from gyrolab.cli.commands import main
from gyrolab.teach.typed.key import check_answer
from gyrolab.teach.passes.student_edition import student_notebook, write_student_edition

# --- the worked example of CONTRIBUTING.md: task 5.1, a flywheel -----------------------------------------------
VARIANTS = """# Toy task 5.1 (not in the practicum): a flywheel's moment of inertia and speed.
variant,J [kg*m^2],n [rpm]
1,0.5,3000
2,1.2,1500
3,0.08,12000
"""
ANSWERS = """# The printed answers of toy task 5.1 (kinetic energy, in kJ, printed to 3 significant digits).
variant,T [1e3 J]
1,24.7
2,14.8
3,63.2
"""

J, omega, n = sp.symbols("J omega n", positive=True)
#: pint knows that a revolution per minute is an angular velocity: ω = n, and the conversion to rad/s is its own
spin_rate = Formula("omega", n, "rad/s", description_uk="кутова швидкість маховика", task="5.1")
kinetic_energy = Formula("T", J * omega**2 / 2, "J", description_uk="кінетична енергія обертання", section="1.3.3")


def _toy_task(folder: pathlib.Path) -> Task:
    from gyrolab.core.tables import read_table

    table_path = folder / "tasks_5_1.csv"
    table = read_table(table_path)

    def solve(variant, overrides=None):
        row = table.row("variant", variant)
        calc = Calculation(overrides)
        calc.give("J", "момент інерції маховика", table.quantity(row, "J"), "kg*m^2")
        calc.give("n", "частота обертання", table.quantity(row, "n"), "rpm")
        calc.apply(spin_rate, "rad/s")
        calc.apply(kinetic_energy, "J")
        return calc.solution("5.1", variant)

    return Task(
        id="5.1", title_uk="Кінетична енергія маховика", variants=table.variants(),
        variant_labels=table.variant_labels(lambda r: f"варіант {r['variant']}"), solver=solve,
        quantities=(Quantity("T", "кінетична енергія маховика", "J"),),
        answers=AnswerTable(folder / "answers_5_1.csv", key_column="variant"),
    )


@pytest.fixture
def toy(tmp_path):
    (tmp_path / "tasks_5_1.csv").write_text(VARIANTS, encoding="utf-8")
    (tmp_path / "answers_5_1.csv").write_text(ANSWERS, encoding="utf-8")
    task = _toy_task(tmp_path)
    unregister = register(task)
    yield task, tmp_path
    unregister()


def test_the_toy_task_is_listed_and_solved_by_the_cli(toy, capsys):
    assert get_task("5.1") is toy[0] and all_tasks()[-1] is toy[0]
    assert main(["list"]) == 0
    assert "5.1   Кінетична енергія маховика (3 варіанти)" in capsys.readouterr().out
    assert main(["solve", "5.1", "--variant", "2"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("Задача 5.1 — варіант 2") and "T = Jω²/2 = 14\u00a0804\u00a0Дж" in out  # mathematics, not Python
    assert "T: наше 1,48·10⁴\u00a0Дж, практикум 1,48·10⁴\u00a0Дж — збігається" in out  # printed 14.8 in a column of kJ


def test_the_checker_compares_the_toy_task_with_its_printed_answers(toy):
    task, folder = toy
    rows = verify_task(task)
    assert [(r.variant, r.printed.text, r.ours_text, r.status) for r in rows] == [
        ("1", "24.7", "24.7", "agrees"), ("2", "14.8", "14.8", "agrees"), ("3", "63.2", "63.2", "agrees")]
    (folder / "answers_5_1.csv").write_text(ANSWERS.replace("14.8", "14.9"), encoding="utf-8")  # a misprint, no erratum
    with pytest.raises(AnswerMismatch, match="task 5.1 2 T: printed 14.9, ours 14.8"):
        verify_task(task)


def test_the_toy_task_is_assigned_with_a_key(toy, tmp_path):
    group = tmp_path / "group.csv"
    group.write_text("name,id\nІваненко Іван,KV-01\nПетренко Ольга,KV-02\nСидоренко Марко,KV-03\n", encoding="utf-8")
    out = tmp_path / "out"
    assert main(["assign", str(group), "--tasks", "5.1", "--seed", "7", "--out", str(out)]) == 0
    (key,) = out.rglob("key.csv")
    rows = list(csv.DictReader(io.StringIO(key.read_text(encoding="utf-8-sig")), delimiter=_delimiter(key)))
    assert {r["задача"] for r in rows} == {"5.1"} and sorted(r["варіант"] for r in rows) == ["1", "2", "3"]
    sheets = [p for p in out.rglob("*.html") if p.name != "key.html" and "sheets" not in p.name]
    assert any("Кінетична енергія маховика" in p.read_text(encoding="utf-8") for p in sheets)


def _delimiter(path) -> str:
    head = path.read_text(encoding="utf-8-sig").splitlines()[0]
    return ";" if head.count(";") > head.count(",") else ","


def test_the_self_check_judges_an_answer_to_the_toy_task(toy):
    assert check_answer("5.1", "2", "T", "14,8 кДж").ok
    assert check_answer("5.1", "2", "T", "14804 Дж").ok
    assert check_answer("5.1", "2", "T", "14,8 кН").status == "wrong_unit"


def test_the_student_edition_puts_a_self_check_in_place_of_the_toy_tasks_solution(toy, tmp_path):
    book = tmp_path / "book"
    book.mkdir()
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("# Розділ 5\n\nМаховик запасає енергію обертання."),
        nbformat.v4.new_code_cell('picker("5.1")', metadata={"tags": ["solution"]}),
        nbformat.v4.new_code_cell('ComparisonTable(get_task("5.1"))', metadata={"tags": ["solution"]}),
    ])
    nbformat.write(nb, book / "chapter5.ipynb")
    student = student_notebook(nb)
    assert [c.source for c in student.cells][1:] == ["from gyrolab.teach.selfcheck import self_check", 'self_check("5.1")']
    (written,) = write_student_edition(tmp_path / "students", book_dir=book)
    assert [c.source for c in nbformat.read(written, as_version=4).cells][-1] == 'self_check("5.1")'
