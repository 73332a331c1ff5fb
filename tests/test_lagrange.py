"""Equations of motion of gyrolab.mechanics.lagrange against sympy.physics.mechanics.LagrangesMethod,
and their checks."""

import pytest
import sympy as sp
from sympy.physics.mechanics import LagrangesMethod, Lagrangian, Point
from test_bodies import _fixed_pole, chain_frames, mechanics_body

from gyrolab.core.derivation import DerivationError
from gyrolab.course.chapter2.derivations import SEQUENCES_TABLE_2_2, table_sequence
from gyrolab.course.chapter3.derivations import MOMENTS_K, task_3_4, task_3_5, task_3_6
from gyrolab.course.chapter4.errata import j2_erratum_text, j2_evidence
from gyrolab.mechanics.bodies import BodySystem, dotted, symmetric_body
from gyrolab.mechanics.dimensions import MissingUnitError, TermDimensionError
from gyrolab.mechanics.lagrange import (
    EnergyDimensionError,
    LagrangeModel,
    Load,
    UnknownCoordinateError,
    check_dimensions,
    checked_step,
    gilbert_equations,
    lagrange_equations,
)
from gyrolab.mechanics.models import J_E, MASS, OFFSET, gimbal_gyroscope, gimbal_loads, symmetric_top
from gyrolab.mechanics.rotations import matrix_trig_zero

VARIANTS = list(SEQUENCES_TABLE_2_2)


def mechanics_eom(system, frames, loads, pole=None):
    """LagrangesMethod on the same bodies, gravity and moments (loads given on frames of the chain)."""
    S = frames[0]
    O = pole or _fixed_pole(S)
    bodies, forcelist = [], []
    g_vec = 0 * S.x
    if system.vertical is not None:
        g_vec = (-1 if system.up else 1) * system.g * [S.x, S.y, S.z][system.vertical - 1]
    for b in system.bodies:
        mb, _ = mechanics_body(system, b, frames, pole=O)
        if b.mass != 0:
            mb.potential_energy = -b.mass * g_vec.dot(mb.masscenter.pos_from(O))
        bodies.append(mb)
    for load in loads:
        F = frames[load.frame]
        vec = sum((m * e for m, e in zip(load.vector, (F.x, F.y, F.z))), 0 * F.x)
        forcelist.append((frames[system.body(load.body).frame], vec))
    lm = LagrangesMethod(Lagrangian(S, *bodies), list(system.coordinates), forcelist=forcelist, frame=S)
    return lm.form_lagranges_equations()


@pytest.mark.parametrize("variant", VARIANTS)
def test_lagrange_equals_lagranges_method_balanced_top(variant):
    system = symmetric_top(table_sequence(variant))
    loads = [Load("тіло", MOMENTS_K, 2)]
    ours = lagrange_equations(LagrangeModel.from_system(system, loads=loads))
    assert matrix_trig_zero(ours.residuals - mechanics_eom(system, chain_frames(system), loads))


@pytest.mark.parametrize("variant", [2, 3, 6, 9, 12])
@pytest.mark.parametrize("vertical", [1, 2, 3])
def test_lagrange_equals_lagranges_method_offset_top_in_gravity(variant, vertical):
    system = symmetric_top(table_sequence(variant), offset=OFFSET, vertical=vertical, up=vertical != 2)
    loads = [Load("тіло", MOMENTS_K, 2)]
    ours = lagrange_equations(LagrangeModel.from_system(system, loads=loads))
    assert matrix_trig_zero(ours.residuals - mechanics_eom(system, chain_frames(system), loads))


def test_lagrange_equals_lagranges_method_gimbal():
    system = gimbal_gyroscope()
    ours = lagrange_equations(LagrangeModel.from_system(system, loads=gimbal_loads()))
    assert matrix_trig_zero(ours.residuals - mechanics_eom(system, chain_frames(system), gimbal_loads()))


def test_gilbert_with_accelerated_pole_equals_lagrange_with_the_moving_pole():
    """Gilbert's theorem (3.17)–(3.18): T* and Π* with w_O give the Lagrange equations of the rheonomic system."""
    t = sp.Symbol("t")
    x = [sp.Function(n)(t) for n in ("x_O", "y_O", "z_O")]
    chain = table_sequence(3)
    body = symmetric_body("тіло", 3, chain.axes[2], J_E, sp.Symbol("J", positive=True), MASS, OFFSET)
    system = BodySystem(chain, [body], vertical=1, pole_acceleration=[xi.diff(t, 2) for xi in x])
    frames = chain_frames(system)
    S = frames[0]
    O = Point("O")
    O.set_pos(Point("origin"), x[0] * S.x + x[1] * S.y + x[2] * S.z)
    O.set_vel(S, x[0].diff(t) * S.x + x[1].diff(t) * S.y + x[2].diff(t) * S.z)
    loads = [Load("тіло", MOMENTS_K, 2)]
    ours = gilbert_equations(system, loads=loads)
    assert ours.units[x[0]] == "m*s^0"  # x_O'' was given as an acceleration: x_O is a length
    assert matrix_trig_zero(ours.residuals - mechanics_eom(system, frames, loads, pole=O))


@pytest.mark.parametrize("variant", VARIANTS)
def test_task_3_4_three_moment_law_forms_and_lagrange_agree(variant):
    r = task_3_4(variant)
    assert all(r["agree"].values()), r["agree"]
    assert r["axes_determinant"] != 0


def test_task_3_4_detects_a_wrong_form():
    """The equivalence test can fail: a companion-frame system with the transport term dropped is not equivalent."""
    from gyrolab.mechanics.lagrange import equations_equivalent

    r = task_3_4(2)
    A = r["system"].chain_t.dcm_between(0, 2)
    wrong = r["companion"].residuals.copy()
    wrong[0] += J_E * r["system"].coordinates[1].diff(sp.Symbol("t"), 2)
    assert not equations_equivalent(r["fixed"].residuals, wrong, A)


@pytest.mark.parametrize("variant, angles", [(6, "delta_1 delta_2 varphi"), (3, "psi vartheta varphi"), (10, None)])
def test_task_3_5_gilbert_and_moment_law_agree_and_match_mechanics(variant, angles):
    r = task_3_5(variant, vertical=1, angles=sp.symbols(angles) if angles else None)
    assert r["agree"]
    system = r["system"]
    loads = [Load("тіло", MOMENTS_K, 2)]
    assert matrix_trig_zero(r["gilbert"].residuals - mechanics_eom(system, chain_frames(system), loads))


def test_task_3_5_moving_pole_agrees():
    assert task_3_5(3, moving_pole=True)["agree"]


def test_task_3_6_three_methods_agree_and_reproduce_the_sheet_form():
    r = task_3_6()
    assert all(r["agree"].values())
    alpha, beta, _ = r["system"].coordinates
    t = sp.Symbol("t")
    J1, J2, J3 = sp.symbols("J_1 J_2 J_3", positive=True)
    Hf = sp.Function("H")(t)
    N, L, R, M_st = sp.symbols("N L R M_st")
    a, b = alpha.diff(t), beta.diff(t)
    sheet = sp.Matrix(
        [
            (J1 + J2 * sp.cos(beta) ** 2) * alpha.diff(t, 2)
            - 2 * J2 * a * b * sp.sin(beta) * sp.cos(beta)
            + Hf * b * sp.cos(beta)
            - (N - R * sp.sin(beta)),
            J3 * beta.diff(t, 2) + J2 * a**2 * sp.sin(beta) * sp.cos(beta) - Hf * a * sp.cos(beta) - L,
            Hf.diff(t) - (R + M_st),
        ]
    )
    assert matrix_trig_zero(r["reduced"].residuals - sheet)


def test_every_step_is_verified_and_dimensioned():
    r = task_3_6()
    for eom in (r["lagrange"], r["euler_ishlinsky"], r["moment_law"], r["reduced"]):
        terms = eom.check_dimensions()
        assert sum(len(x) for x in terms) > 10
    assert all(check for _, _, check in r["lagrange"].derivation.steps[2:])


def test_dimension_check_catches_a_planted_wrong_term():
    eom = lagrange_equations(LagrangeModel.from_system(gimbal_gyroscope(), loads=gimbal_loads()))
    alpha = eom.labels[0]
    planted = sp.Eq(eom.lhs[0] + J_E * alpha.diff(sp.Symbol("t")), eom.rhs[0])
    with pytest.raises(
        TermDimensionError,
        match=r"the term J_e\*Derivative\(alpha\(t\), t\) has dimension kg·m²·rad/s, i\.e\. N·m·s, expected N\*m",
    ):
        check_dimensions(planted, eom.units, "N*m", name="рівняння для α")
    eom.lhs = (eom.lhs[0] + J_E * alpha.diff(sp.Symbol("t")),) + eom.lhs[1:]
    with pytest.raises(TermDimensionError, match="рівняння для alpha: the term"):
        eom.check_dimensions()


def test_unknown_coordinate_names_it_and_lists_the_models():
    model = LagrangeModel.from_system(gimbal_gyroscope())
    with pytest.raises(
        UnknownCoordinateError,
        match=r"'psi' is not a generalized coordinate of this model; its coordinates are: alpha, beta, gamma",
    ):
        lagrange_equations(model, coordinates=["alpha", "psi"])
    eom = lagrange_equations(model, coordinates=["beta"])
    assert len(eom.equations) == 1


def test_potential_with_the_wrong_dimension():
    system = symmetric_top(table_sequence(3), offset=OFFSET, vertical=1)
    model = LagrangeModel.from_system(system)
    with pytest.raises(
        EnergyDimensionError, match=r"the potential energy Π = g\*m\*cos\(beta\(t\)\) has dimension .*, expected J"
    ):
        LagrangeModel(
            model.kinetic, MASS * system.g * sp.cos(system.coordinates[1]), model.coordinates, model.t, {}, model.units
        )


def test_missing_unit_is_named():
    system = symmetric_top(table_sequence(3))
    model = LagrangeModel.from_system(system)
    with pytest.raises(MissingUnitError, match="no unit given for k"):
        LagrangeModel(
            model.kinetic + sp.Symbol("k") * system.coordinates[0] ** 2, 0, model.coordinates, model.t, {}, model.units
        )


def test_a_wrong_compact_form_is_refused():
    from gyrolab.core.derivation import Derivation

    b = sp.Symbol("b")
    with pytest.raises(DerivationError, match="compact form differs"):
        checked_step(Derivation("x"), "крок", b, sp.sin(b) ** 2, 1 - sp.cos(b))


def test_j2_evidence():
    e = j2_evidence()
    J2X, J2Y, J2Z, J1X, J1Y, J1Z = sp.symbols("J_2X J_2Y J_2Z J_1X J_1Y J_1Z", positive=True)
    assert e["J2"] == J1X + J_E - J1Z
    assert e["printed_minus_ours"] == J1Y + J1Z - 2 * J_E
    assert e["J1"] == J2X + J1Z and e["J3"] == J1Y + J_E
    assert e["A_at_beta_0"] == J2X + J1X + J_E
    assert "J₂" in j2_erratum_text()


def test_display_form_has_dots():
    eom = task_3_6()["reduced"]
    assert r"\ddot{\alpha}" in sp.latex(dotted(eom.lhs[0]))
    assert "✓" in repr(task_3_6()["lagrange"].derivation)  # a checked step
