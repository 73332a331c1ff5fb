"""What the book's views write, read as a reader reads it, for every variant of every task (issue 23, items 1, 2, 6, 7).

Every surface gyrolab's views, reports, errata cards, confirmations, derivations and the formula sheet write is
rendered afresh (``GYROLAB_CACHE=off``) in each of its forms — Markdown with TeX for the book, HTML for its tables
and cards, plain text for nbval and the command line — and read by the detectors of ``tests/reader_defects.py``:
no kind of defect may appear anywhere.  Each kind has a planted defect below that shows its detector fails.

What a seed prints and the errata page quotes as printed («надруковано: подвійна кінетична енергія …») is the book's
wording, not ours: it is taken out before the page is read.
"""

from __future__ import annotations

import html
import re

import pytest
from reader_defects import KINDS, defects

from gyrolab import all_tasks, get_task
from gyrolab.core.errata import text_errata
from gyrolab.core.notation.tex import html_text, plain_text
from gyrolab.core.task import Given
from gyrolab.core.units import Q_
from gyrolab.course.chapter1 import derivations as chapter1_derivations
from gyrolab.course.chapter2 import derivations as chapter2_derivations
from gyrolab.course.chapter2 import formulas as chapter2_formulas
from gyrolab.course.chapter4 import derivations
from gyrolab.course.confirmations import chapter2 as confirmations2
from gyrolab.course.confirmations import chapter4 as confirmations4
from gyrolab.course.errata import PROOFS
from gyrolab.course.formulas import course_formulas
from gyrolab.mechanics import points
from gyrolab.mechanics.rotations import EULER, KRYLOV, SphericalPicture
from gyrolab.present.confirmation_views import ConfirmationView
from gyrolab.present.equations_views import BodyQuantitiesView, EquationsView
from gyrolab.present.kinematics_views import (
    AngularVelocityView,
    DcmView,
    GimbalRatesView,
    MatrixComparison,
    PointKinematicsTable,
    PointKinematicsView,
    dcm_checks_table,
    spherical_cosine,
)
from gyrolab.present.reports import (
    ErrataReport,
    FormulaSheetReport,
    PlanetConsistencyTable,
    PlanetPeriodsTable,
    PlanetSourcesTable,
    gravitational_constants,
    source_differences,
)
from gyrolab.present.simulation_views import SimulationComparisonView
from gyrolab.present.views import ComparisonTable, DefinitionComparison, FormulaList, ResultsTable, SolutionView

#: The views of the symbolic tasks, by task (the others are shown by SolutionView).
RENDERERS = {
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


def _both(where: str, shown) -> list[tuple[str, str, str]]:
    """A view's rich form (Markdown or HTML) and its plain text."""
    rich = (
        ("text/markdown", shown._repr_markdown_())
        if hasattr(shown, "_repr_markdown_")
        else ("text/html", shown._repr_html_())
    )
    return [(where, *rich), (where, "text/plain", repr(shown))]


def _quoted(text: str) -> str:
    """The errata page without what it quotes from the seeds as printed."""
    for t in text_errata():
        text = text.replace(html.escape(t.printed), " ").replace(t.printed, " ")
    return text


@pytest.fixture(scope="module")
def surfaces() -> list[tuple[str, str, str]]:
    """``(where, mime, text)`` of everything the views write, every variant of every task."""
    out = []
    for task in all_tasks():
        for variant in task.variants:
            solution = task.solve(variant)
            where = f"{task.id} {variant}"
            out += _both(
                f"{where} {RENDERERS.get(task.id, SolutionView).__name__}",
                RENDERERS.get(task.id, SolutionView)(task, solution),
            )
            if task.id in RENDERERS:  # the command line's «solve» shows every task by its worked solution
                out += _both(f"{where} SolutionView", SolutionView(task, solution))
            if task.id in ("2.12", "2.13", "4.1"):
                out += _both(f"{where} SimulationComparisonView", SimulationComparisonView(task, solution))
        if task.printed_answers():
            out += _both(f"{task.id} ComparisonTable", ComparisonTable(task))
    out += _both("formulas", FormulaList(course_formulas()))
    out += _both("4.9 ResultsTable", ResultsTable(get_task("4.9")))
    out.append(("2.7 table", "text/markdown", PointKinematicsTable(get_task("2.7"))._repr_markdown_()))
    body = points.PointMasses(masses=[0.5, 1.0, 1.5], positions=[[0.1, 0, 0], [0, 0.2, 0], [0, 0, 0.3]])
    out += _both(
        "1.1 by the points",
        DefinitionComparison(points.compare_with_definitions(body, [1.0, 0, 0], [0, 2.0, 5.0], [0, 0, 1.0])),
    )
    for title, sequence, printed, label in (
        ("Кути Ейлера", EULER, chapter2_formulas.book_euler_matrix(), "(2.19)"),
        ("Кути Крилова", KRYLOV, chapter2_formulas.book_krylov_matrix(), "(2.20)"),
    ):
        out += _both(f"matrix {label}", MatrixComparison(title, sequence.dcm, printed, label))
    cosine = spherical_cosine(SphericalPicture(EULER), (0, 3), (3, 3)).bundle
    out += [("spherical", "text/markdown", cosine["text/markdown"]), ("spherical", "text/plain", cosine["text/plain"])]
    out += [("dcm checks", "text/plain", dcm_checks_table("2.1") + "\n" + dcm_checks_table("2.3"))]
    for task_id in (*confirmations2.CONFIRMATIONS, *confirmations4.TASK_IDS):
        out += _both(f"{task_id} ConfirmationView", ConfirmationView(task_id))
    errata = ErrataReport()
    out += [("errata", "text/html", _quoted(errata._repr_html_())), ("errata", "text/plain", _quoted(repr(errata)))]
    # a proof's line is a label: its formulas may be inline TeX, which the errata page sets as HTML (html_text)
    out += [(f"proof {name}", "text/plain", plain_text(prove())) for name, prove in PROOFS.items()]
    out += [(f"proof {name}", "text/html", html_text(prove())) for name, prove in PROOFS.items()]
    for name, report in (
        ("planets", PlanetSourcesTable()),
        ("consistency", PlanetConsistencyTable("practicum")),
        ("consistency К", PlanetConsistencyTable("formula_sheet")),
        ("periods", PlanetPeriodsTable()),
    ):
        out += [(name, "text/html", report._repr_html_()), (name, "text/plain", repr(report))]
    out += [("γ", "text/plain", gravitational_constants()), ("differences", "text/plain", source_differences())]
    out += _both("formula sheet", FormulaSheetReport())
    for name, derivation in (
        ("1 momentum", chapter1_derivations.derive_momentum()),
        ("1 inertia", chapter1_derivations.derive_inertia_matrix()),
        ("1 energy", chapter1_derivations.derive_kinetic_energy()),
        ("1 orbit", chapter1_derivations.derive_low_orbit_period()),
        ("2.15", chapter2_derivations.derive_node_regression()),
        ("4 gyropendulum", derivations.derive_gyropendulum_frequencies()[0]),
        ("4.13", derivations.derive_rate_gyro_vibration_error()[0]),
        ("4.19", derivations.derive_thin_rim_impact()[0]),
        ("4.20", derivations.derive_gimbal_impacts()[0]),
    ):
        out += _both(f"derivation {name}", derivation)
    return out


def test_every_surface_is_read(surfaces):
    """The surfaces above are what the test reads: every task's variants, both forms of each view."""
    tasks = {where.split()[0] for where, _, _ in surfaces}
    assert {t.id for t in all_tasks()} <= tasks
    assert len(surfaces) > 800 and {mime for _, mime, _ in surfaces} == {"text/markdown", "text/html", "text/plain"}


@pytest.mark.parametrize("kind", KINDS)
def test_no_view_writes_a_defect_of_this_kind(surfaces, kind):
    found = [
        f"{where} ({mime}): {excerpt}"
        for where, mime, text in surfaces
        for k, excerpt in defects(text, mime)
        if k == kind
    ]
    assert found == []


# --------------------------------------------------------------------- each detector fails on its defect

#: A planted defect of every kind: (kind, the text, its form).
PLANTED = [
    ("truth-value", "проєкції на осі S $$ \\text{False} $$", "text/markdown"),
    ("truth-value", "локальна похідна: None", "text/plain"),
    ("raw-tex", "**Закон моментів в осях K (\\xi_2 \\eta_2 \\zeta_2)**", "text/markdown"),
    ("raw-tex", "проєкції повної похідної A^{SP}ᵀ·d(A^{SP}a_P)/dt", "text/plain"),
    ("code-syntax", "|⟨Δu⟩| = H*u_m**2/(4*c)", "text/plain"),
    ("code-syntax", "аркуш − наше = 2*H(t)*cos(delta_2(t))*Derivative(delta_1(t), t)", "text/plain"),
    ("code-syntax", "λ = -I*H/J_e; r_in/R = sqrt(10)/5", "text/plain"),
    ("identifier", "<p><b>A-2.12-1-theta_m</b> — задача 2.12</p>", "text/html"),
    ("identifier", "(див. j2_evidence)", "text/plain"),
    ("identifier", "Періоди (data/reference_instrument.csv)", "text/plain"),
    ("english", "formula T_o: the result has dimension [mass] / [time] ** 2", "text/plain"),
    ("english", "диференціювання: reproduced", "text/plain"),
    ("decimal-point", "√(2/5)·R ≈ 0.632 R", "text/plain"),
    ("decimal-point", "γ = 6.673·10⁻¹¹", "text/plain"),
    ("decimal-point", "$M = 6.420 \\cdot 10^{23}$", "text/markdown"),
    ("hyphen-minus", "різниця -90,0 %", "text/plain"),
    ("degree-space", "θ_m = 6 °", "text/plain"),
    ("degree-space", "$\\varphi = 51\\ \\text{°}$", "text/markdown"),
    ("times-sign", "надруковане = наше × 10⁴", "text/plain"),
    ("times-sign", "5: l ÷ 1,5", "text/plain"),
    ("unit-brackets", "- (4.21) частота Шулера: $\\omega = 1$, $[\\text{рад}/\\text{с}]$.", "text/markdown"),
    ("numeral-agreement", "Задача 1.1: 54 надрукованих відповідей", "text/plain"),
    ("numeral-agreement", "Зменшиться у 1,5 рази; 433 діб; 25 772 років", "text/plain"),
    ("numeral-agreement", "3 студент(ів)", "text/plain"),
    ("proper-name-case", "***Рівняння лагранжа другого роду***", "text/markdown"),
    ("tautology", "- Варіант: варіант 7", "text/markdown"),
    ("tautology", "точно: точні корені (4.2*), (4.3*)", "text/plain"),
    ("colon-chain", "помилка практикуму: одиниці: множник 10⁴", "text/plain"),
    ("double-parentheses", "$\\sin{\\left(\\left(0{,}8901\\ \\text{рад}\\right) \\right)}$", "text/markdown"),
    ("double-parentheses", "g (прискорення сили тяжіння (Місяць))", "text/plain"),
    ("double-parentheses", "ω₂′/ω₂ = 2/((s² + 1))", "text/plain"),
    ("capital-after-colon", "менша частота ω₁: Зменшиться у 1,5 раза", "text/plain"),
    ("straight-apostrophe", "розв'язок з l = 8 м", "text/plain"),
    ("spaced-slash", "відношення «після / до»", "text/plain"),
    ("editor-word", "| величина | наше | практикум | стан |", "text/markdown"),
    ("editor-word", "*Ситуація:* Земля обертається", "text/markdown"),
    ("editor-word", "з відносною похибкою менше за 1·10⁻¹²", "text/plain"),
    ("editor-word", "18 надрукованих відповідей, 0 збігаються з нашими", "text/plain"),
    ("editor-word", "закон моментів в супутніх осях", "text/plain"),
    ("echo", "$$ \\Omega = n = \\left(3142\\ \\text{рад}\\right) = 3142\\ \\text{рад} $$", "text/markdown"),
    ("table-cells", "| величина | примітка |\n|---|---|\n| ϑ | дає ϑ_m·|sin x| |", "text/markdown"),
    ("empty-heading", "**Задача 4.3**\n\n*Дано:*\n\n*Розв’язання:*\n", "text/markdown"),
]


def test_every_kind_has_a_planted_defect():
    assert {kind for kind, _, _ in PLANTED} == set(KINDS)


@pytest.mark.parametrize("kind, text, mime", PLANTED, ids=[f"{k}-{i}" for i, (k, _, _) in enumerate(PLANTED)])
def test_the_detector_finds_its_planted_defect(kind, text, mime):
    assert kind in {k for k, _ in defects(text, mime)}


def test_what_a_reader_writes_passes_every_detector():
    """The corrections of the planted defects, as the views now write them, pass."""
    written = (
        "Задача 1.1: 54 надруковані відповіді, жодна не збігається з нашими; зменшиться в 1,5 раза; 433 доби; 25 772 "
        "роки; 18,613 року; 2 варіанти; 1 варіант; рівняння Лагранжа; −90,0 %; 6°; 7,29·10⁻⁵ Н·м; надруковане = 10⁴ "
        "· наше; розв’язок з l = 8 м; відношення «після/до»; H uₘ²/(4c); √10/5; задача 2.12, (4.2*), (1.3.4, "
        "виправлено), п. 2.3.2; Explanatory Supplement to the Astronomical Almanac; arctg(V/(Rω cos φ)); ρ×(ω×ρ); "
        "√((a + b)c); близько 433 діб; помилка практикуму: хибні одиниці (множник 10⁴)"
    )
    assert defects(written) == []
    assert defects("$$ \\Omega = n = 30\\,000\\ \\text{об/хв} = 3142\\ \\text{рад} $$", "text/markdown") == []


# --------------------------------------------------------------------- the given data keep their printed digits


def _shown_digits(g: Given) -> range:
    """The significant digits a given datum is written with in its worked solution's text: those of «0,05000» (4), or
    any from the last nonzero digit of a whole number to its end («62 060»: 4 or 5)."""
    number = re.match(r"[−-]?([\d\u00a0 ]+(?:,\d+)?)", g.value_text()).group(1)
    digits = re.sub(r"\D", "", number).lstrip("0")
    return range(len(digits), len(digits) + 1) if "," in number else range(len(digits.rstrip("0")), len(digits) + 1)


def test_every_given_datum_is_written_with_the_digits_its_table_prints():
    """«R = 0,05000 м» once: a datum of a table is written with the table's digits, not the views' four."""
    checked = 0
    for task in all_tasks():
        for variant in task.variants:
            for g in task.solve(variant).given:
                if g.digits is not None and not g.exact:
                    assert g.digits in _shown_digits(g), (task.id, variant, g.symbol, g.value_text())
                    checked += 1
    assert checked > 300


def test_a_given_datum_read_from_a_table_cell_carries_its_digits(tmp_path):
    from gyrolab.core.tables import read_table
    from gyrolab.core.task import Calculation

    path = tmp_path / "tasks_9_9.csv"
    path.write_text('variant,l [cm],dt [1e-3 s]\n1,5,"1,000"\n', encoding="utf-8")
    table = read_table(path)
    calc = Calculation()
    calc.give_cell(table, table.row("variant", "1"), "l", "l", "плече", "m")
    calc.give_cell(table, table.row("variant", "1"), "dt", "Delta_t", "тривалість", "s", domain="positive")
    l, dt = calc.solution("9.9", "1").given
    assert (l.value_text(), dt.value_text()) == ("0,05\u00a0м", "1,000·10⁻³\u00a0с")  # as printed: 5 cm, 1,000 ms
    planted = Given("l", "плече", Q_(5, "cm"), "m")  # the digits lost: the views' four
    assert (
        planted.value_text() == "0,05\u00a0м"
        and Given("l", "плече", Q_(5, "cm"), "m", digits=4).value_text() == "0,05000\u00a0м"
    )
    assert 1 not in _shown_digits(Given("l", "плече", Q_(5, "cm"), "m", digits=4))


def test_a_conversion_is_shown_as_a_conversion():
    """«Ω = n = (3142 рад/с) = 3142 рад/с» read as a false equality (T28): a conversion by a multiple of π is the
    equation of numerical values the textbooks write, «Ω = πn/30 = π·30 000/30 = 3142 рад/с»."""
    shown = SolutionView(get_task("4.1"), get_task("4.1").solve("1"))._repr_markdown_()
    assert r"\Omega = \frac{\pi n}{30} = \frac{\pi \cdot 30\,000}{30} = 3142\ \text{рад}/\text{с}" in shown
    assert r"\Omega = n" not in shown and "Ω = πn/30 = 3142" in repr(
        SolutionView(get_task("4.1"), get_task("4.1").solve("1"))
    )
    ratio = SolutionView(get_task("4.2"), get_task("4.2").solve("1"))._repr_markdown_()
    assert r"{\omega_{1}}'/{\omega_{1}} = s = 0{,}5 $$" in ratio
