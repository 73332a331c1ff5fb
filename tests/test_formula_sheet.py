"""The formula sheet (seed 001) against our derivations: verdicts, the differences and their evidence."""

import pytest
import sympy as sp

from gyrolab.course import formula_sheet as fs
from gyrolab.course.chapter3.derivations import task_3_6
from gyrolab.course.chapter4.errata import j2_evidence
from gyrolab.mechanics.dimensions import TermDimensionError
from gyrolab.mechanics.lagrange import H, check_dimensions
from gyrolab.mechanics.rotations import trig_zero

t = sp.Symbol("t")

EXPECTED = {
    "диференціювання": "reproduced",
    "прецесія": "reproduced",
    "СЗГ": "reproduced",
    "Булгаков": "reproduced",
    "РПР, РНР, РВР": "not derivable",
    "ГМ, кути осциляції": "differs",
    "ГМ, кути Ейлера": "reproduced",
    "ГКП": "reproduced",
    "ГКП, прецесійні (опорні)": "not derivable",
    "ГКП, прецесійні (відносні)": "not derivable",
    "ГМ, прецесійні (рухома основа)": "not derivable",
    "МГК": "not derivable",
    "ДГ": "not derivable",
}


def test_verdicts():
    assert {c.key: c.verdict for c in fs.compare_all()} == EXPECTED


def test_every_entry_dimensioned_and_limits_hold():
    for c in fs.compare_all():
        if c.key not in ("диференціювання",):
            assert c.checks["terms_dimensioned"] > 0, c.key
        if "limit_ok" in c.checks:
            assert c.checks["limit_ok"], c.key
    assert all(fs.comparison("РПР, РНР, РВР").checks["limits"].values())


def test_gyropendulum_oscillation_angles_sign_of_the_gyroscopic_term():
    c = fs.comparison("ГМ, кути осциляції")
    d1, d2 = sp.Function("delta_1")(t), sp.Function("delta_2")(t)
    assert c.checks["differ"] == [2]
    assert trig_zero(c.checks["difference"][0] - 2 * H(t) * sp.cos(d2) * d1.diff(t))
    assert c.checks["power_ours"] == 0 and c.checks["power_sheet"] != 0
    assert c.checks["sign_conventions_matching"] == []
    # corrected as we propose (− H δ̇₁ cos δ₂), the sheet's system is ours term by term
    sheet = fs._residuals(c.sheet)
    corrected = sheet.copy()
    corrected[1] -= 2 * H(t) * sp.cos(d2) * d1.diff(t)
    _, _, _, ours = fs._gyropendulum("delta_1 delta_2 varphi", 6, "M_eta M_Z M_X")
    assert fs._termwise(corrected, ours.residuals) == []


def test_sign_convention_search_finds_an_identical_system():
    _, (d1, d2, _), moments, ours = fs._gyropendulum("delta_1 delta_2 varphi", 6, "M_eta M_Z M_X")
    assert (1, 1, 1) in fs._sign_conventions_matching(ours.residuals, ours.residuals, (d1, d2), moments)


def test_gimbal_sheet_needs_our_J2_not_the_printed_one():
    r = task_3_6()
    alpha, beta, _ = r["system"].coordinates
    sheet = fs._residuals(fs._gimbal_sheet(alpha, beta))
    assert fs._termwise(sheet, r["reduced"].residuals) == []
    ours_J2, printed_J2 = j2_evidence()["J2"], j2_evidence()["printed_J2"]
    with_printed = sheet.subs(fs.J2, printed_J2)
    with_ours = sheet.subs(fs.J2, ours_J2)
    reduced = r["reduced"].residuals.subs(fs.J2, ours_J2)
    assert fs._termwise(with_ours, reduced) == []
    assert fs._termwise(with_printed, reduced) == [1, 2]


def test_a_planted_sign_change_is_reported():
    c = fs.comparison("СЗГ")
    r = fs.task_3_4(2)
    _, _, _, rules = fs.spin_substitution(r["system"], "тіло")
    ours = r["companion"].residuals.applyfunc(lambda e: fs.with_spin(e, rules))
    sheet = fs._residuals(c.sheet)
    assert fs._termwise(sheet, ours) == []
    sheet[1] = sheet[1].subs(H(t), -H(t))
    assert fs._termwise(sheet, ours) == [2]


def test_sheet_dimension_check_can_fail():
    c = fs.comparison("ГМ, прецесійні (рухома основа)")
    eq = c.sheet[0]
    units = {
        t: "s",
        "alpha": "rad",
        "beta": "rad",
        "omega_0'": "rad/s",
        "omega_0": "rad/s",
        "R_3": "m",
        "g": "m/s^2",
        "V_aE": "m/s",
        "V_aN": "m/s",
        "M_Y1": "N*m",
        "M_xi": "N*m",
        "H": "N*m*s",
    }
    assert check_dimensions(eq, units, "rad/s")
    with pytest.raises(TermDimensionError, match="the term"):
        check_dimensions(sp.Eq(eq.lhs + sp.Symbol("V_aE"), eq.rhs), units, "rad/s")


def test_unknown_entry():
    with pytest.raises(KeyError, match="no formula-sheet entry 'XYZ'"):
        fs.comparison("XYZ")
