"""The formula index (gyrolab.course.formulas): the fields of a Formula, the equation table, reused numbers, the CLI."""

import importlib
import pkgutil
import re

import pytest
import sympy as sp

from gyrolab import get_task
from gyrolab.cli.commands import main
from gyrolab.core.formula import DOMAIN_RULES, Formula
from gyrolab.core.tables import read_table
from gyrolab.course import formula_sheet
from gyrolab.course import formulas as index
from gyrolab.course.chapter1 import formulas as F1
from gyrolab.course.chapter2 import formulas as G
from gyrolab.course.chapter4 import derivations as D
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.registry import CHAPTERS

x, y = sp.symbols("x y")
ROWS = read_table(index.EQUATIONS_TABLE).rows


# --- the fields of a Formula --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "fields, message",
    [
        ({"number": "4,9"}, r"number '4,9' is not an equation number; the allowed form is N\.M"),
        ({"number": "x"}, r"number 'x' is not an equation number"),
        ({"number": "4.9*"}, r"number '4\.9\*' .* note='точно'"),
        ({"number": "1.3.4"}, r"number '1\.3\.4' .* looks like a section: pass section='1\.3\.4'"),
        ({"section": "1.3.x"}, r"section '1\.3\.x' is not a section number; the allowed form is two or three numbers"),
        ({"section": "4"}, r"section '4' is not a section number"),
        ({"task": "2.15**"}, r"task '2\.15\*\*' is not a task reference"),
        ({"note": "приблизно"}, r"note 'приблизно' is not one of 'виправлено', 'як надруковано', 'точно'"),
    ],
)
def test_a_malformed_field_is_refused_with_its_allowed_form(fields, message):
    with pytest.raises(ValueError, match=message):
        Formula("w", x / y, "1/s", **fields)


def test_the_fields_compose_the_citation_the_views_have_always_printed():
    exact_slow, _ = D.exact_gyropendulum_frequencies()
    expected = {
        F1.pendulum_period: "1.3.1",
        F1.low_orbit_period_from_density: "1.3.4, виправлено",
        F1.BOOK_low_orbit_period_from_density: "1.3.4 (як надруковано)",
        F1.BOOK_orbital_kinetic_energy: "1.3.5 (як надруковано)",
        F1.equivalent_pendulum_length: "1.1 е)",
        F1.rolling_angular_momentum: "1.4",
        G.spin_rate: "",
        G.bearing_force: "2.3.3",
        G.node_regression_period: "2.15*",
        G.impulse_nutation_amplitude: "2.19",
        S.gimbal_J2: "4.4",
        S.gimbal_J2_printed: "4.4",
        exact_slow: "4.2*",
    }
    assert [f.ref for f in expected] == list(expected.values())
    assert (exact_slow.number, exact_slow.section, exact_slow.note) == ("4.2", "4.1.1", "точно")
    assert (S.gimbal_J2_printed.number, S.gimbal_J2_printed.note) == ("4.4", "як надруковано")
    assert (F1.equivalent_pendulum_length.section, F1.equivalent_pendulum_length.task) == ("1.2", "1.1 е)")


def test_a_ratio_built_from_a_formula_cites_the_same_place():
    steps = get_task("4.2").solve("1").steps  # the ratios new/old of (4.2) and (4.3)
    assert [(s.formula.number, s.formula.section, s.formula.ref) for s in steps] == [
        ("4.2", "4.1.1", "4.2"),
        ("4.3", "4.1.1", "4.3"),
    ]


# --- the equation table -------------------------------------------------------------------------------------
def test_the_table_holds_every_number_of_every_chapter_without_gaps():
    numbers = [r["number"] for r in ROWS]
    assert len(ROWS) == 74 and len(set(numbers)) == 71
    for chapter, last in ((1, 10), (2, 21), (3, 18), (4, 22)):
        printed = sorted({int(n.split(".")[1]) for n in numbers if n.startswith(f"{chapter}.")})
        assert printed == list(range(1, last + 1)), chapter
    reused = {n: [r["section"] for r in ROWS if r["number"] == n] for n in numbers if numbers.count(n) > 1}
    assert reused == {"1.4": ["1.1.2", "1.3.7"], "2.19": ["2.1.6", "2.3.1"], "2.20": ["2.1.6", "2.3.1"]}
    assert all(r["description"] for r in ROWS) and "seed 000" in read_table(index.EQUATIONS_TABLE).source


def _row(number, section, description="рівняння"):
    return {"number": number, "section": section, "description": description}


def test_a_duplicate_number_and_section_fails():
    with pytest.raises(ValueError, match=r"\(4\.9\) in §4\.1\.2 is listed twice"):
        index.build_index([*ROWS, _row("4.9", "4.1.2")], [])


@pytest.mark.parametrize(
    "number, section, message",
    [
        ("4,9", "4.1.2", r"number '4,9' \(section 4\.1\.2\) is not an equation number of the form N\.M"),
        ("4.09", "4.1.2", r"number '4\.09'"),
        ("4.9", "4.1.x", r"section '4\.1\.x' of \(4\.9\) is not a section of chapter 4"),
        ("4.9", "3.1.2", r"section '3\.1\.2' of \(4\.9\) is not a section of chapter 4"),
    ],
)
def test_a_malformed_row_fails(number, section, message):
    with pytest.raises(ValueError, match=message):
        index.build_index([*ROWS[:3], _row(number, section)], [])


def test_a_formula_citing_a_number_the_table_lacks_fails():
    stray = Formula("w", x / y, "1/s", "4.23", "вигадана", section="4.1.2")
    with pytest.raises(
        ValueError, match=r"formula w \(вигадана\) cites \(4\.23\), which equations_practicum\.csv does not list"
    ):
        index.build_index(ROWS, [stray])


def test_a_formula_citing_a_reused_number_must_say_its_section():
    vague = Formula("theta_m", x / y, "arcsec", "2.19", "амплітуда")
    with pytest.raises(
        ValueError, match=r"cites \(2\.19\), which the book prints in §2\.1\.6, §2\.3\.1; its section '' says neither"
    ):
        index.build_index(ROWS, [vague])
    built = index.build_index(ROWS, [Formula("theta_m", x / y, "arcsec", "2.19", "амплітуда", section="2.3.1")])
    by_place = {(e.number, e.section): e for e in built.entries}
    assert [f.symbol for f in by_place[("2.19", "2.3.1")].formulas] == ["theta_m"] and by_place[
        ("2.19", "2.1.6")
    ].formulas == ()


def test_an_implementation_of_an_equation_the_table_lacks_fails():
    with pytest.raises(ValueError, match=r"an implementation is given for \(5\.1\) in §5\.1\.1"):
        index.build_index(ROWS, [], implementations={("5.1", "5.1.1"): ((), "")})


def test_every_row_is_an_entry_and_no_entry_claims_a_number_the_table_lacks():
    practicum = [(e.number, e.section) for e in index.all_entries() if not e.key]
    assert practicum == [(r["number"], r["section"]) for r in ROWS]
    cited = {f.number for e in index.all_entries() for f in e.formulas}
    assert cited <= {r["number"] for r in ROWS}
    assert {f.number for f in index.unnumbered_formulas()} == {""}


# --- reused numbers -----------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "number, formula, printed_matrix",
    [
        ("2.19", G.impulse_nutation_amplitude, G.book_euler_matrix),
        ("2.20", G.precession_rate, G.book_krylov_matrix),
    ],
)
def test_a_reused_number_is_disambiguated_by_section(number, formula, printed_matrix):
    with pytest.raises(
        index.AmbiguousNumberError,
        match=rf"prints \({re.escape(number)}\) twice: §2\.1\.6 .*, §2\.3\.1 .*give the section",
    ):
        index.formula(number)
    nutation, matrix = index.entries(number)
    assert (nutation.section, matrix.section) == ("2.1.6", "2.3.1")
    assert nutation.reused_in == ("2.3.1",) and matrix.reused_in == ("2.1.6",)
    assert index.formula(number, section="2.1.6").formulas == (formula,)
    matrix_entry = index.formula(number, section="2.3.1")
    assert (
        matrix_entry.formulas == ()
        and f"{printed_matrix.__module__}.{printed_matrix.__qualname__}" in matrix_entry.implemented_by
    )
    assert "номер надруковано також у §2.1.6" in matrix_entry.where_uk
    with pytest.raises(
        ValueError, match=rf"\({re.escape(number)}\) is not printed in §2\.2; it is in §2\.1\.6, §2\.3\.1"
    ):
        index.formula(number, section="2.2")


def test_the_reused_1_4_of_the_rolling_bodies():
    assert index.formula("1.4", section="1.3.7").formulas == (F1.rolling_angular_momentum,)
    assert index.formula("1.4", section="1.1.2").formulas == ()
    assert index.tasks_using(index.formula("1.4", section="1.3.7")) == ("1.3", "1.4", "1.5")
    assert index.tasks_using(index.formula("1.4", section="1.1.2")) == ()


# --- reachability ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("formula", [f for f in S.FORMULAS if f.number], ids=lambda f: f"{f.ref}-{f.symbol}")
def test_every_chapter_4_formula_is_reachable_by_its_number(formula):
    entry = index.formula(formula.number, section=formula.section if formula.number in ("2.19", "2.20") else None)
    assert any(f is formula for f in entry.formulas)


def test_only_the_spin_rate_of_chapter_4_has_no_number():
    assert [f for f in S.FORMULAS if not f.number] == [G.spin_rate]
    assert index.formula("4.1").formulas == (G.nutation_frequency,)  # (4.1) is (2.18) again


def _chapter_modules():
    for chapter in CHAPTERS:
        yield chapter
        for info in pkgutil.iter_modules(chapter.__path__):
            yield importlib.import_module(f"{chapter.__name__}.{info.name}")


def test_the_list_assembled_from_the_chapters_holds_every_formula_of_their_modules():
    listed = index.course_formulas()
    modules = list(_chapter_modules())
    assert {m.__name__.rsplit(".", 1)[-1] for m in modules} >= {"formulas", "tasks", "derivations", "errata"}
    for module in modules:
        for name, value in vars(module).items():
            if isinstance(value, Formula) and not name.startswith("_"):
                assert any(f is value for f in listed), (
                    f"{module.__name__}.{name} is missing from its chapter's FORMULAS"
                )
    assert len(listed) == len({id(f) for f in listed})


def test_every_chapter_is_one_template():
    """Every chapter is a package with the same manifest; a part it lacks is an empty manifest entry, never an empty
    module."""
    for chapter in CHAPTERS:
        assert chapter.__all__ == ["TASKS", "FORMULAS", "DERIVED_FORMULAS", "PROOFS"], chapter.__name__
        parts = {info.name for info in pkgutil.iter_modules(chapter.__path__)}
        assert {"tasks"} <= parts <= {"formulas", "tasks", "derivations", "errata"}, (chapter.__name__, parts)
        assert ("formulas" in parts) == bool(chapter.FORMULAS) and ("errata" in parts) == bool(chapter.PROOFS), (
            chapter.__name__
        )
        assert all(t.id.startswith(chapter.__name__[-1] + ".") for t in chapter.TASKS)


def test_every_numbered_step_of_every_solution_cites_an_entry():
    places = {(e.number, e.section) for e in index.all_entries() if not e.key}
    numbers = {n for n, _ in places}
    for _, f in index._steps():
        if f.number:
            assert f.number in numbers, f
            assert f.number not in ("1.4", "2.19", "2.20") or (f.number, f.section) in places, f
    assert len(index._steps()) > 100


def test_sheet_entries_are_reached_by_the_keys_of_the_formula_sheet():
    keys = [e.key for e in index.all_entries() if e.key]
    assert keys == list(formula_sheet._ENTRIES)
    e = index.formula("ГКП")
    assert (e.number, e.section, e.implemented_by) == ("", "", ("gyrolab.course.formula_sheet.comparison('ГКП')",))


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "9.9",
            r"the practicum prints no equation \(9\.9\); it numbers \(1\.1\)–\(1\.10\), \(2\.1\)–\(2\.21\), "
            r"\(3\.1\)–\(3\.18\), \(4\.1\)–\(4\.22\)",
        ),
        (
            "4,9",
            r"'4,9' is not an equation number of the form N\.M .* nor a formula-sheet key; keys: «диференціювання»",
        ),
    ],
)
def test_an_unknown_number_is_a_clear_error(text, message):
    with pytest.raises(ValueError, match=message):
        index.formula(text)


def test_a_number_may_be_asked_for_in_parentheses():
    assert index.formula("(4.9)") is index.formula("4.9")


# --- which tasks use it -----------------------------------------------------------------------------------------
def test_the_tasks_that_use_a_formula_come_from_the_solutions():
    assert index.tasks_using(index.formula("4.2")) == ("4.1", "4.2", "4.3", "4.5")  # 4.2–4.5 by the ratio they cite
    assert index.tasks_using(S.gyropendulum_slow_frequency) == ("4.1",)
    assert index.tasks_using(index.formula("2.19", section="2.1.6")) == ("2.12",)
    assert index.tasks_using(index.formula("2.19", section="2.3.1")) == ()
    assert index.tasks_using(index.formula("4.1")) == ("2.12", "2.13")  # through (2.18)'s nutation frequency
    assert index.tasks_using(index.formula("4.9")) == ()
    with pytest.raises(TypeError, match="an Entry or a Formula"):
        index.tasks_using("4.9")


def test_every_domain_rule_reads_in_ukrainian():
    assert set(index.DOMAIN_UK) == set(DOMAIN_RULES)
    assert (
        index.domain_uk(S.compass_velocity_error)
        == "|varphi_g| < 90° (не на полюсі: формула ділить на cos φ); R_pl > 0; omega_pl > 0"
    )


# --- the command line --------------------------------------------------------------------------------------------
def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_formula_prints_the_relation_unit_domain_condition_place_and_tasks(capsys):
    code, out, err = run(capsys, "formula", "4.9")
    assert code == 0 and err == ""
    assert out.splitlines() == [  # Unicode mathematics, the book's symbols, the tasks said once (U18)
        "(4.9) — дрейф Магнуса",
        "  джерело: практикум, (4.9), §4.1.2",
        "  задачі: жодна (у покрокових розв’язках не застосовано)",
        "  α̇ = −J₁a² tg β*/(2H cos β*)",
        "    що це: дрейф Магнуса (середня швидкість навколо зовнішньої осі)",
        "    одиниця: рад/с",
        "    допустимі значення: H > 0; |β*| < 90°; J₁ ≥ 0",
        "    умова: мала нутація з амплітудою кутової швидкості a біля кута β*",
    ]


def test_cli_formula_of_a_used_and_a_reused_number(capsys):
    code, out, _ = run(capsys, "formula", "4.16")
    assert code == 0 and "  задачі: 4.10, 4.14, 4.15" in out and "    умова: усталений режим, VN ≪ Rω cos φ" in out
    code, out, _ = run(capsys, "formula", "2.20")
    assert code == 0 and out.startswith(
        "Номер (2.20) у практикумі надруковано двічі: §2.1.6, §2.3.1.\n(2.20) — кутова швидкість"
    )
    assert "\n(2.20) — матриця напрямних косинусів для кутів Крилова" in out and "помилка T-2.20" in out
    code, out, _ = run(capsys, "formula", "2.20", "--section", "2.3.1")
    assert code == 0 and out.startswith("(2.20) — матриця") and "кутова швидкість" not in out


def test_cli_formula_list_has_a_line_per_entry(capsys):
    code, out, err = run(capsys, "formula", "--list")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0] == "Практикум: пронумеровані рівняння (74 записи, 71 номер)"
    for row in ROWS:
        assert sum(line.startswith(f"({row['number']}) §{row['section']} — ") for line in lines) == 1, row
    assert any(line.startswith("(4.9) §4.1.2 — дрейф Магнуса; формули: α̇; задачі: —") for line in lines)
    assert any(line.startswith("«СЗГ» — Рівняння руху СЗГ") for line in lines)
    assert any(
        line.startswith("Tₘ = 2π√(L/g), одиниця: с — період математичного маятника (§1.3.1); задачі: 1.1")
        for line in lines
    )
    assert not any("gyrolab." in line for line in lines)  # no module path unless --code asks for them


@pytest.mark.parametrize(
    "argv, message",
    [
        (("formula", "9.9"), "у практикумі немає рівняння «9.9»; рівняння мають номери (1.1)–(1.10)"),
        (("formula", "4,9"), "у практикумі немає ні рівняння, ні запису конспекту «4,9»"),
        (
            ("formula", "2.19", "--section", "2.2"),
            "(2.19) не надруковано в розділі «2.2»; його надруковано у §2.1.6, §2.3.1",
        ),
    ],
)
def test_cli_an_unknown_number_is_a_data_error(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 1 and out == "" and err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith(f"python -m gyrolab: помилка: {message}")


@pytest.mark.parametrize(
    "argv, message",
    [
        (("formula",), "потрібен один з аргументів: НОМЕР --list"),
        (("formula", "4.9", "--list"), "не можна вживати разом з аргументом"),
    ],
)
def test_cli_formula_usage_errors(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2 and "використання: python -m gyrolab formula" in err and message in err
