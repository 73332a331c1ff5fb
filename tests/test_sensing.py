"""The formulas of section 4.1: dimensions, domains, limit cases and exact-vs-approximate frequencies."""

import math
import re

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrolab import get_planet, get_task
from gyrolab.core.formula import Formula, FormulaDimensionError
from gyrolab.core.units import Q_
from gyrolab.course.chapter4 import derivations as D
from gyrolab.course.chapter4 import formulas as S


def _sample(formula: Formula) -> dict:
    """One value of every parameter in the unit the text defines it in (angles 0.3 rad, off the poles)."""
    return {
        s.name: Q_(0.3 if S.SYMBOL_UNITS[s.name] == "rad" else 2.0, S.SYMBOL_UNITS[s.name]) for s in formula.parameters
    }


@pytest.mark.parametrize("formula", S.FORMULAS, ids=lambda f: f"{f.ref}-{f.symbol}")
def test_every_formula_has_the_dimension_it_claims(formula):
    result = formula.evaluate(**_sample(formula))
    assert math.isfinite(float(result.magnitude))


def test_the_dimension_check_catches_a_wrong_formula():
    wrong = Formula("omega_1", S.m * S.g_pl * S.l / S.J_ep, "rad/s", "4.2", "mgl/J′ₑ is s⁻², not s⁻¹")
    with pytest.raises(FormulaDimensionError, match="omega_1"):
        wrong.evaluate(**_sample(wrong))


def test_every_symbol_has_a_unit():
    used = {s.name for f in S.FORMULAS for s in f.parameters}
    assert used <= set(S.SYMBOL_UNITS), used - set(S.SYMBOL_UNITS)


@pytest.mark.parametrize("latitude", [-91, 90, 95])
def test_a_latitude_at_or_beyond_a_pole_is_rejected(latitude):
    values = _sample(S.compass_velocity_error) | {"varphi_g": Q_(latitude, "deg")}
    with pytest.raises(ValueError, match=rf"varphi_g = {latitude} deg is not allowed.*latitude strictly between"):
        S.compass_velocity_error.evaluate(**values)


def test_a_latitude_beyond_a_pole_is_rejected_even_where_the_pole_itself_is_fine():
    values = _sample(S.gyropendulum_south_error) | {"varphi_g": Q_(90, "deg")}
    S.gyropendulum_south_error.evaluate(**values)
    with pytest.raises(ValueError, match=r"latitude in \[−90°, 90°\]"):
        S.gyropendulum_south_error.evaluate(**(values | {"varphi_g": Q_(100, "deg")}))


def test_zero_spin_is_rejected_where_the_formula_divides_by_H():
    values = _sample(S.gyropendulum_slow_frequency) | {"H": Q_(0, "N*m*s")}
    with pytest.raises(ValueError, match="H = 0 .* needs a positive value"):
        S.gyropendulum_slow_frequency.evaluate(**values)


def test_unknown_planet_is_a_clear_error():
    from gyrolab.course.chapter4.tasks import Change, change_ratio

    with pytest.raises(ValueError, match="pluto"):
        change_ratio(Change("T", "період", S.schuler_frequency, period=True), planets=("earth", "pluto"))


# --- exact gyropendulum frequencies -------------------------------------------------------------------
_exact = {below: tuple(f.evaluate for f in D.exact_gyropendulum_frequencies(below)) for below in (True, False)}


@settings(max_examples=40, deadline=None)
@given(H=st.floats(0.05, 50), J=st.floats(1e-4, 1e-2), mgl=st.floats(1e-4, 1.0))
def test_exact_frequencies_product_and_difference(H, J, mgl):
    """ω₁ω₂ = mgl/J′ₑ exactly (as for the approximations), and ω₂ − ω₁ = H/J′ₑ for the gyropendulum."""
    values = {
        "H": Q_(H, "N*m*s"),
        S.J_ep.name: Q_(J, "kg*m^2"),
        "m": Q_(1, "kg"),
        "g_pl": Q_(mgl, "m/s^2"),
        "l": Q_(1, "m"),
    }
    w1, w2 = (f(**values).to("rad/s").m for f in _exact[True])
    assert w1 * w2 == pytest.approx(mgl / J, rel=1e-9)
    assert w2 - w1 == pytest.approx(H / J, rel=1e-9)
    approx = (S.gyropendulum_slow_frequency.evaluate(**values).m, S.gyropendulum_fast_frequency.evaluate(**values).m)
    assert approx[0] * approx[1] == pytest.approx(mgl / J, rel=1e-9)


@pytest.mark.parametrize("below", [True, False])
def test_approximations_improve_as_the_spin_grows(below):
    """The relative error of (4.2)/(4.3) falls like 1/H² (≈ J′ₑmgl/H²)."""
    errors = []
    for H in (1.0, 10.0, 100.0):
        values = {
            "H": Q_(H, "N*m*s"),
            S.J_ep.name: Q_(1e-3, "kg*m^2"),
            "m": Q_(0.5, "kg"),
            "g_pl": Q_(9.8, "m/s^2"),
            "l": Q_(0.02, "m"),
        }
        exact = [f(**values).m for f in _exact[below]]
        approx = [
            S.gyropendulum_slow_frequency.evaluate(**values).m,
            S.gyropendulum_fast_frequency.evaluate(**values).m,
        ]
        errors.append(max(abs(a / e - 1) for a, e in zip(approx, exact)))
    assert errors[0] > 50 * errors[1] > 2500 * errors[2] > 0
    assert errors[2] < 1e-6


def test_top_is_unstable_below_the_critical_spin():
    """For the top the roots are real only while H² > 4J′ₑmgl: below it the formula refuses (it gave NaN)."""
    w1, _ = D.exact_gyropendulum_frequencies(False)
    values = {
        "H": Q_(0.01, "N*m*s"),
        S.J_ep.name: Q_(1e-3, "kg*m^2"),
        "m": Q_(0.5, "kg"),
        "g_pl": Q_(9.8, "m/s^2"),
        "l": Q_(0.02, "m"),
    }
    assert 0.01**2 < 4 * 1e-3 * 0.5 * 9.8 * 0.02
    with pytest.raises(
        ValueError,
        match=re.escape("formula omega_1 (4.2*): H**2 - 4*g_pl*l*m*{J'_e} = ")
        + r".* is not allowed; it needs a positive value",
    ):
        w1.evaluate(**values)


def test_derivation_steps_are_checked():
    d, _ = D.derive_gyropendulum_frequencies()
    assert sum(1 for _, _, checked in d.steps if checked) >= 4


# --- formulas against each other and against chapter 1 ---------------------------------------------
def test_schuler_period_is_the_low_satellite_period_of_task_1_1():
    earth = get_planet("earth")
    w = S.schuler_frequency.evaluate(g_pl=earth.gravity, R_pl=earth.radius)
    t_c = get_task("1.1").solve("earth").results["T_c"]
    assert (2 * math.pi / w).to("s").m == pytest.approx(t_c.to("s").m, rel=1e-12)


def test_elastic_drift_two_forms_agree():
    """(4.11) with the displacements x_m = mg·n_X/c_X, z_m = mg·n_Z/c_Z is (4.12)."""
    values = {
        "m": Q_(0.4, "kg"),
        "g": Q_(9.8, "m/s^2"),
        "c_X": Q_(2e8, "N/m"),
        "c_Z": Q_(2e7, "N/m"),
        "n_Xm": Q_(0.6, ""),
        "n_Zm": Q_(0.8, ""),
        "H": Q_(1.57, "N*m*s"),
    }
    x_m = S.elastic_displacement.evaluate(**values)
    z_m = S.elastic_displacement.evaluate(**(values | {"c_X": values["c_Z"], "n_Xm": values["n_Zm"]}))
    first = S.elastic_drift.evaluate(H=values["H"], c_X=values["c_X"], c_Z=values["c_Z"], x_m=x_m, z_m=z_m)
    second = S.elastic_drift_overload.evaluate(**values)
    assert first.m == pytest.approx(second.m, rel=1e-12)


def test_intercardinal_overload_amplitude():
    """n_m = hφ_mω²/g: a point at 10 m from the roll axis, 10° at 0.5 rad/s."""
    n = S.overload_amplitude.evaluate(
        h=Q_(10, "m"), varphi_m=Q_(10, "deg"), omega=Q_(0.5, "rad/s"), g=Q_(9.81, "m/s^2")
    )
    assert n.m == pytest.approx(10 * math.radians(10) * 0.25 / 9.81)


def test_turn_drift_without_correction_and_with_a_strong_one():
    """ε = 0: no drift; ε = ω_g: half of the limit −ω_gΦ₀²/2 reached for ε ≫ ω_g."""
    base = {"omega_g": Q_(0.05, "rad/s"), "Phi_0": Q_(0.3, "rad")}
    limit = -0.05 * 0.3**2 / 2
    assert S.turn_drift.evaluate(**base, varepsilon_k=Q_(0, "rad/s")).m == 0
    assert S.turn_drift.evaluate(**base, varepsilon_k=Q_(0.05, "rad/s")).m == pytest.approx(limit / 2)
    assert S.turn_drift.evaluate(**base, varepsilon_k=Q_(500, "rad/s")).m == pytest.approx(limit, rel=1e-7)


def test_two_degree_compass_is_the_two_degree_gyroscope_on_a_rotating_planet():
    """(4.7) is (4.5) with u = ω_pl and ε = φ (the planet's axis makes the angle φ with the horizontal plane)."""
    five = S.two_degree_frequency.expr.subs({S.u: S.omega_pl, S.eps: S.varphi})
    assert sp.simplify(five - S.two_degree_compass_frequency.expr) == 0


@pytest.mark.parametrize(
    "formula, name",
    [(S.gimbal_nutation_frequency, "beta^*"), (S.magnus_drift, "beta^*"), (S.two_degree_frequency, "varepsilon")],
)
def test_an_angle_at_or_beyond_a_right_angle_is_rejected(formula, name):
    values = _sample(formula) | {name: Q_(90, "deg")}
    with pytest.raises(ValueError, match=rf"{re.escape(name)} = 90 deg is not allowed.*strictly between −90° and 90°"):
        formula.evaluate(**values)


def test_rate_gyro_vibration_error_derived_is_half_the_printed():
    from gyrolab.course.chapter4.derivations import derive_rate_gyro_vibration_error

    _, mean = derive_rate_gyro_vibration_error()
    values = {"H": Q_(1.0, "N*m*s"), "u_m": Q_(0.1, "rad/s"), "c": Q_(2.0, "N*m/rad")}
    ours, printed = (
        S.rate_gyro_vibration_error.evaluate(**values),
        S.rate_gyro_vibration_error_printed.evaluate(**values),
    )
    assert (
        ours.m
        == pytest.approx(printed.m / 2)
        == pytest.approx(abs(float(mean.subs({sp.Symbol(k, positive=True): v.m for k, v in values.items()}))))
    )
