"""Numbers in what the book's pages and the command line show, as a Ukrainian reader writes them.

Every view, report and command-line output is rendered afresh (``GYROLAB_CACHE=off``) for every variant of every
book task, and nothing in it may be programmer's notation: no e-notation (``1.31e-4``), no decimal point
(``2.006``), no unit spelt out in base units where SI names it (``кг·м²/с²`` for Дж or Н·м), no number followed by a
bare column scale (``0.064 10³⁷ кг·м²``).  Task numbers («задача 2.12»), equation and section numbers («(2.18)»,
«(1.3.4)») and erratum ids («A-1.1-earth-T») are not decimals.

Text that gyrolab's own layers below ``present`` write as words — the evidence of an erratum in ``gyrolab/data``,
a proof's computed line, a solution's qualitative conclusion — is not formatted here; the few that still hold a
decimal point are listed in ``ELSEWHERE`` with where they come from, and the test fails when one of them is fixed
(so the list stays true) or a new one appears.
"""

from __future__ import annotations

import html
import re

import pytest

from gyrolab import all_tasks, get_task
from gyrolab.cli.commands import main
from gyrolab.core.errata import answer_errata, text_errata
from gyrolab.core.notation import numbers
from gyrolab.core.printed import PrintedNumber
from gyrolab.course.chapter2 import formulas as chapter2_formulas
from gyrolab.course.errata import PROOFS
from gyrolab.course.formulas import course_formulas
from gyrolab.mechanics.rotations import EULER, KRYLOV
from gyrolab.present.equations_views import BodyQuantitiesView, EquationsView
from gyrolab.present.kinematics_views import (
    AngularVelocityView,
    DcmView,
    GimbalRatesView,
    MatrixComparison,
    PointKinematicsTable,
    PointKinematicsView,
)
from gyrolab.present.reports import (
    ErrataReport,
    PlanetConsistencyTable,
    PlanetPeriodsTable,
    PlanetSourcesTable,
    gravitational_constants,
    hypothesis_text,
    printed_cell,
    source_differences,
)
from gyrolab.present.simulation_views import SimulationComparisonView
from gyrolab.present.views import ComparisonTable, FormulaList, ResultsTable, SolutionView, answer_text, step_latex

# --------------------------------------------------------------------- what is programmer's notation

#: A number in e-notation: 1.31e-4, 7,35e21, 2e-3, 6.743E+04.
E_NOTATION = re.compile(r"(?<![\w.,])\d+(?:[.,]\d+)?[eE][-+]?\d+(?![\w])")
#: A decimal point between digits: 2.006 (a dotted reference is taken out first).
DECIMAL_POINT = re.compile(r"(?<![\w.])\d+\.\d+(?![\w.])")
#: Energy or moment in base units, in text or in LaTeX.
BASE_ENERGY = re.compile(
    r"кг·м²(?:/с²|·с⁻²)|\\text\{кг\}\\cdot\\text\{м\}\^\{2\}(?:/\\text\{с\}\^\{2\}|\\cdot\\text\{с\}\^\{-2\})"
)
#: A number followed by a bare power of ten: «0.064 10³⁷ кг·м²», «2,27 10⁻⁵».
BARE_SCALE = re.compile(r"\d[ \u00a0]+10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+")
#: What holds digits and dots but is not a decimal: equation, section and task references, erratum ids, epochs.
REFERENCES = [
    re.compile(
        r"\(\s*\d+(?:\.\d+)+\*?(?=\s*(?:\)|,|\*|\s[а-яєіїґ]\)))"
    ),  # (2.18), (1.3.4, виправлено), (4.2*), (1.1 е))
    re.compile(
        r"(?:[Зз]адач\w*|повторю\w*|розділ\w*|п\.|§|[Рр]ис\.|таблиц\w*|формул\w*|рівнян\w*)\s*\d+(?:\.\d+)+\*?"
        r"(?:\s*(?:,|і|та|–|—)\s*\d+(?:\.\d+)+\*?)*"
    ),  # задача 2.12, задачі 1.1, 2.12; п. 2.3.2
    re.compile(r"\b[A-Z]+-\d+(?:\.\d+)+(?:-[\w*^]+)*"),  # A-1.1-earth-T, T-4.4-J2, T-1.3.4-gamma
    re.compile(r"\bJ2000\.0\b"),  # the astronomical epoch
]


def _reader_text(shown: str, mime: str) -> str:
    """What a reader reads of an output: for HTML, the text between the tags and the tooltips (``title``)."""
    if mime != "text/html":
        return shown
    titles = " ".join(re.findall(r'title="([^"]*)"', shown))
    return html.unescape(re.sub(r"<[^>]+>", " ", shown) + " " + titles)


def problems(shown: str, mime: str = "text/plain") -> list[str]:
    """Every place in ``shown`` that a Ukrainian reader would not write so, with a little context."""
    text = _reader_text(shown, mime)
    found = [f"base units: «{text[max(0, m.start() - 30) : m.end() + 5]}»" for m in BASE_ENERGY.finditer(text)]
    found += [f"bare scale: «{text[max(0, m.start() - 20) : m.end() + 10]}»" for m in BARE_SCALE.finditer(text)]
    for pattern in REFERENCES:
        text = pattern.sub(" ", text)
    found += [f"e-notation: «{text[max(0, m.start() - 30) : m.end() + 10]}»" for m in E_NOTATION.finditer(text)]
    found += [f"decimal point: «{text[max(0, m.start() - 30) : m.end() + 10]}»" for m in DECIMAL_POINT.finditer(text)]
    return found


def test_the_check_finds_programmer_notation_and_spares_references():
    planted = (
        "маса $M = 3.300 \\cdot 10^{23}$; наше 1.31e-4; книга 7,35e21 кг; T = 2,110 10²⁹ кг·м²/с²; "
        "$\\left(31006\\ \\text{кг}\\cdot\\text{м}^{2}/\\text{с}^{2}\\right)$"
    )
    assert [p.split(":")[0] for p in problems(planted)] == [
        "base units",
        "base units",
        "bare scale",
        "e-notation",
        "e-notation",
        "decimal point",
    ]
    spared = (
        "Задача 2.12 — варіант 1; період (1.3.1), (1.3.4, виправлено), (4.2*), (1.1 е)): 2,006 с; задачі 1.1, 2.12 і "
        "2.16; п. 2.3.2; A-1.1-earth-T, T-4.4-J2; $2{,}006 \\cdot 10^{-4}\\ \\text{Дж}$; 7,955·10²⁹ кг·м²/с; J2000.0"
    )
    assert problems(spared) == []
    assert [p.split(":")[0] for p in problems('<td title="одиниці: 1.5e3">x</td>', "text/html")] == [
        "e-notation"
    ]  # a tooltip


# --------------------------------------------------------------------- the solutions, each solved once

#: Task 3.4's twelve variants derive equations of motion symbolically (seconds each) and show no number: one is enough.
SYMBOLIC_ONE_VARIANT = {"3.4"}


@pytest.fixture(scope="module")
def solutions():
    solved = {}
    for task in all_tasks():
        variants = task.variants[:1] if task.id in SYMBOLIC_ONE_VARIANT else task.variants
        solved[task.id] = {v: task.solve(v) for v in variants}
    return solved


#: Reader-facing text written by a layer below present, with a decimal point or e-notation still in it, by where it is
#: written: (task, the solution's label) → the module that writes it.  Fix it there; then remove it here.
# the labels the course writes use gyrolab.core.notation.numbers too (2.15's period, 4.1's exact roots)
ELSEWHERE: dict = {}


def _without_labels(shown: str, solution, known: set) -> str:
    for key, text in solution.labels.items():
        if (solution.task_id, key) in known:
            shown = shown.replace(text, " ")
    return shown


def test_worked_solutions_write_numbers_as_a_reader(solutions):
    found, elsewhere = [], set()
    for task_id, solved in solutions.items():
        task = get_task(task_id)
        for variant, solution in solved.items():
            shown = SolutionView(task, solution)
            for mime, text in (("text/markdown", shown._repr_markdown_()), ("text/plain", repr(shown))):
                for key, label in solution.labels.items():
                    if problems(label):
                        elsewhere.add((task_id, key))
                text = _without_labels(text, solution, set(ELSEWHERE))
                found += [f"{task_id} {variant} {mime}: {p}" for p in problems(text, mime)]
    assert found == []
    assert elsewhere == set(ELSEWHERE)


def test_a_substitution_names_the_unit_of_a_moment_and_a_force(solutions):
    """The book's M in Н·м, F in Н: no step of any solution writes an energy or a moment in base units."""
    steps = [step_latex(step) for solved in solutions.values() for s in solved.values() for step in s.steps]
    assert not [s for s in steps if BASE_ENERGY.search(s)]
    assert any(r"\left(2{,}000 \cdot 10^{-5}\ \text{Н}\right)" in s for s in steps)  # task 2.12, the force of the blow


def test_comparison_tables_fold_the_column_scale(solutions):
    found = []
    for task_id in solutions:
        task = get_task(task_id)
        if not task.printed_answers():
            continue
        table = ComparisonTable(task)
        found += [f"{task_id} text/html: {p}" for p in problems(table._repr_html_(), "text/html")]
        found += [f"{task_id} text/plain: {p}" for p in problems(repr(table))]
    assert found == []
    html_11 = ComparisonTable(get_task("1.1"))._repr_html_()
    assert (
        "<small>T, Дж</small>" in html_11 and "<td>4,220·10²⁹</td>" in html_11
    )  # the printed 4.220 in a column of 10²⁹ J


def test_an_answer_reads_as_one_quantity():
    rows = {(c.variant, c.quantity): c for c in ComparisonTable(get_task("1.1")).rows}
    assert (
        answer_text(rows[("mercury", "J")], "kg*m^2") == "6,4·10³⁵\u00a0кг·м²"
    )  # printed 0.064 in a column of 10³⁷ kg·m²
    assert answer_text(rows[("mercury", "H")], "kg*m^2/s", which="printed") == "7,955·10²⁹\u00a0кг·м²/с"
    assert answer_text(rows[("earth", "T")], "J", unit=False) == "2,110·10²⁹"
    change = ComparisonTable(get_task("4.2")).rows[0]
    assert answer_text(change, "") == change.ours_text  # «Зменшиться у 2 рази»: a word, as it is


def test_results_and_formula_lists(solutions):
    found = []
    for task_id in ("4.9",):
        table = ResultsTable(get_task(task_id))
        found += [f"{task_id}: {p}" for p in problems(table._repr_html_(), "text/html") + problems(repr(table))]
    found += problems(FormulaList(course_formulas())._repr_markdown_(), "text/markdown")
    assert found == []


def test_kinematics_and_equations_views(solutions):
    found = []
    renders = {
        "2.1": DcmView,
        "2.3": DcmView,
        "2.5": DcmView,
        "2.2": AngularVelocityView,
        "2.4": AngularVelocityView,
        "2.6": GimbalRatesView,
        "2.7": PointKinematicsView,
        "3.1": BodyQuantitiesView,
        "3.2": BodyQuantitiesView,
        "3.3": BodyQuantitiesView,
        "3.4": EquationsView,
        "3.5": EquationsView,
        "3.6": EquationsView,
    }
    for task_id, render in renders.items():
        for variant, solution in solutions[task_id].items():
            shown = render(get_task(task_id), solution)
            found += [f"{task_id} {variant}: {p}" for p in problems(shown._repr_markdown_(), "text/markdown")]
    found += problems(PointKinematicsTable(get_task("2.7"))._repr_markdown_(), "text/markdown")
    for title, sequence, printed, label in (
        ("Ейлер", EULER, chapter2_formulas.book_euler_matrix(), "(2.19)"),
        ("Крилов", KRYLOV, chapter2_formulas.book_krylov_matrix(), "(2.20)"),
    ):
        found += problems(MatrixComparison(title, sequence.dcm, printed, label)._repr_markdown_(), "text/markdown")
    assert found == []


def test_simulations_beside_the_formulas(solutions):
    found = []
    for task_id in ("2.12", "2.13", "4.1"):
        view = SimulationComparisonView(get_task(task_id), solutions[task_id]["1"])
        markdown = view._repr_markdown_()
        for (
            row
        ) in view.comparison.rows:  # a note is the course's words (gyrolab/course/experiments), not a number we format
            markdown = markdown.replace(row.note_uk, " ") if row.note_uk else markdown
        found += [f"{task_id}: {p}" for p in problems(markdown, "text/markdown") + problems(repr(view))]
    assert found == []
    assert (
        "| 833,333 | 833,333 | −2,02·10⁻¹¹ | 833 |"
        in SimulationComparisonView(get_task("2.12"), solutions["2.12"]["1"])._repr_markdown_()
    )


# --------------------------------------------------------------------- the appendix and the errata page


def test_planet_tables():
    found = []
    for report in (
        PlanetSourcesTable(),
        PlanetConsistencyTable("practicum"),
        PlanetConsistencyTable("formula_sheet"),
        PlanetPeriodsTable(),
    ):
        found += problems(report._repr_html_(), "text/html") + problems(repr(report))
    found += problems(gravitational_constants()) + problems(source_differences())
    assert found == []
    assert (
        printed_cell("71 492") == "71\u00a0492" and printed_cell("7,35e21") == "7,35·10²¹"
    )  # printed digits kept, grouped by one rule
    assert printed_cell("1 330") == "1330"  # four digits are not grouped


def _words_of_the_data(text: str) -> str:
    """The errata page without the words gyrolab/data and the course's proofs supply (their evidence, as written)."""
    supplied = [e.evidence for e in answer_errata()] + [e.cause for e in answer_errata()]
    supplied += [w for t in text_errata() for w in (t.evidence, t.printed, t.corrected, t.cause, t.where)]
    supplied += [PROOFS[t.id]() for t in text_errata()]
    for words in sorted(set(supplied), key=len, reverse=True):
        text = text.replace(html.escape(words), " ").replace(words, " ")
    return text


def test_the_errata_page():
    report = ErrataReport()
    found = problems(_words_of_the_data(report._repr_html_()), "text/html") + problems(_words_of_the_data(repr(report)))
    assert found == []
    page = report._repr_html_()
    assert (
        "<th>практикум, Дж</th>" in page and "<td>9,865·10²³</td>" in page
    )  # task 1.1's T: the column of 10²⁹ J folded in
    assert "надруковано 1,086·10⁻³ у стовпці «10⁴⁷ кг·м²»" in page  # what the cause «10⁻³ замість 10⁻⁷» speaks of
    by_hypothesis = {e.hypothesis: hypothesis_text(e) for e in answer_errata()}
    assert by_hypothesis["factor 1e4"] == "надруковане = 10⁴ · наше"
    assert by_hypothesis["override l=8 m"] == "розв’язок з l = 8\u00a0м дає надруковане число"


# --------------------------------------------------------------------- the command line


def test_the_command_line_writes_numbers_as_a_reader(capsys):
    found = []
    assert main(["list"]) == 0
    listed = "\n" + capsys.readouterr().out
    for task in all_tasks():  # each line of the list begins with the task's number
        listed = listed.replace(f"\n{task.id:<5} ", "\n")
    found += problems(listed)
    for task in map(get_task, ("1.1", "1.3", "2.10", "2.12", "3.3", "4.1", "4.2", "4.9")):  # every view's text: above
        assert main(["solve", task.id, "--variant", task.variants[0]]) == 0
        out = capsys.readouterr().out
        solution = task.solve(task.variants[0])
        found += [f"solve {task.id}: {p}" for p in problems(_without_labels(out, solution, set(ELSEWHERE)))]
    assert found == []


# --------------------------------------------------------------------- the formatting itself


@pytest.mark.parametrize(
    "x, latex, text",
    [
        (5.7867e33, r"5{,}787 \cdot 10^{33}", "5,787·10³³"),
        (84.449, "84{,}45", "84,45"),
        (-2.5e-7, r"-2{,}500 \cdot 10^{-7}", "−2,500·10⁻⁷"),
        (6378.0, "6378", "6378"),
    ],
)
def test_significant_digits_in_latex_and_text(x, latex, text):
    assert numbers.reader_latex(numbers.significant(x)) == latex
    assert numbers.reader_number(numbers.significant(x)) == text


def test_folding_a_scale_keeps_the_printed_digits():
    for printed, scale in (("0.064", 37), ("7.955e-4", 33), ("2440", 3), ("12.50", -2)):
        shown = numbers.reader_number(printed, scale)
        mantissa, _, power = shown.partition("·10")
        assert float(PrintedNumber.parse(printed).value) * 10.0**scale == pytest.approx(
            float(mantissa.replace(",", "."))
            * 10.0 ** int(power.translate(str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")) or 0)
        )
        assert mantissa.replace(",", "").lstrip("0") == printed.split("e")[0].replace(".", "").lstrip("0")
