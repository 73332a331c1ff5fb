"""Chapter 4 tasks: numbers by hand, ratios independent of what does not change, the starred derivations."""

import math

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrolab import get_planet, get_task
from gyrolab.core.units import Q_
from gyrolab.course.chapter4 import derivations
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4 import tasks as chapter4
from gyrolab.course.chapter4.tasks import CHANGE_TASKS, Change, change_ratio


def test_4_1_variant_1_by_hand():
    H = 5e-4 * 30000 * math.pi / 30
    r = get_task("4.1").solve("1").results
    assert r["omega_1"].to("rad/s").m == pytest.approx(0.5 * 9.8062 * 0.02 / H, rel=1e-12)
    assert r["omega_2"].to("rad/s").m == pytest.approx(H / (4e-4 + 0.5 * 0.02**2), rel=1e-12)


@pytest.mark.parametrize("variant", [str(v) for v in range(1, 10)])
def test_4_1_printed_numbers_are_ours_with_pi_dropped(variant):
    """The cause of the 4.1 errata, checked on every row: Ω = n/30 instead of πn/30 gives both printed columns."""
    from gyrolab.core.printed import PrintedNumber
    from gyrolab.core.tables import read_table

    printed = read_table("answers_4_1.csv").row("variant", variant)
    r = get_task("4.1").solve(variant).results
    assert PrintedNumber.parse(printed["omega_1"]).agrees(r["omega_1"].to("rad/s").m * math.pi)
    assert PrintedNumber.parse(printed["omega_2"]).agrees(r["omega_2"].to("rad/s").m / math.pi)


def test_4_2_ratio_of_the_fast_frequency():
    s = sp.Symbol("s", positive=True)
    assert sp.simplify(chapter4._top_ratio(S.gyropendulum_fast_frequency) - 2 / (1 + s**2)) == 0
    assert chapter4._top_ratio(S.gyropendulum_slow_frequency) == s


@pytest.mark.parametrize("task", CHANGE_TASKS, ids=lambda t: t.id)
def test_every_ratio_depends_only_on_what_changes(task):
    # a move between planets leaves the planets' data, g_pl_earth and g_pl_moon (g_pl and g′_pl); nothing else
    planet_data = (
        {sp.Symbol(f"{n}_{p}") for n in chapter4.PLANET_SYMBOLS for p in task.planets} if task.planets else set()
    )
    for ch in task.changes:
        ratio = change_ratio(ch, task.scale, task.planets)
        assert not ((ratio.free_symbols - planet_data) & {sp.Symbol(n) for n in S.SYMBOL_UNITS})
        assert ratio.free_symbols <= planet_data


def _instrument(m, l, H, J1, c, phi):
    return {
        "m": Q_(m, "kg"),
        "l": Q_(l, "m"),
        "H": Q_(H, "N*m*s"),
        "J_1": Q_(J1, "kg*m^2"),
        "c": Q_(c, "N*m/rad"),
        "varphi": Q_(phi, "deg"),
    }


@settings(max_examples=25, deadline=None)
@given(
    m=st.floats(0.05, 5), l=st.floats(1e-3, 0.1), H=st.floats(0.1, 10), J1=st.floats(1e-5, 1e-2), phi=st.floats(-80, 80)
)
def test_moon_ratios_equal_direct_evaluation_for_any_instrument(m, l, H, J1, phi):
    """Two methods agree: the symbolic ratio vs evaluating the formula on both planets, for a random instrument."""
    inst = _instrument(m, l, H, J1, 1.0, phi)
    earth, moon = get_planet("earth"), get_planet("moon")
    for formula in (S.pendulous_compass_frequency, S.two_degree_compass_frequency):

        def period(p):
            values = {"g_pl": p.gravity, "omega_pl": chapter4.planet_angular_rate(p)} | inst
            return 1 / formula.evaluate(**{s.name: values[s.name] for s in formula.parameters}).m

        ratio = change_ratio(Change("T", "період", formula, period=True), planets=("earth", "moon"))
        values = {
            s: q
            for s, (_, q, _, _) in (chapter4.planet_symbol_values(earth) | chapter4.planet_symbol_values(moon)).items()
        }
        symbolic = float(ratio.subs({s: values[s].to_base_units().m for s in ratio.free_symbols}))
        assert symbolic == pytest.approx(period(moon) / period(earth), rel=1e-9)


def test_a_ratio_that_depends_on_an_unchanged_parameter_is_refused():
    with pytest.raises(ValueError, match=r"still depends on H, g_pl, l, m, \{J'_e\}"):
        change_ratio(Change("w", "частота", Formula_sum()), scale={"H": sp.Rational(1, 2)})


def Formula_sum():
    from gyrolab.core.formula import Formula

    return Formula("w", S.H / S.J_ep + S.m * S.g_pl * S.l / S.H, "rad/s")


def test_answers_of_the_qualitative_tasks():
    answers = {t.id: t.solve().labels for t in CHANGE_TASKS}
    assert answers["4.3"]["omega_1"] == "Збільшиться в 2 рази" and answers["4.3"]["omega_2"] == "Зменшиться в 2 рази"
    assert answers["4.4"]["T_0"] == "Не зміниться"
    assert answers["4.13"]["alpha_dot"] == "Збільшиться в 2 рази"
    assert answers["4.17"]["delta_coulomb"] == "Не зміниться"
    earth, moon = get_planet("earth"), get_planet("moon")
    g_ratio = (earth.gravity / moon.gravity).m
    assert get_task("4.5").solve("1").results["omega_1"].m == pytest.approx(1 / g_ratio)
    w_ratio = (moon.rotation_period / earth.rotation_period).to("").m
    assert get_task("4.16").solve("1").results["beta_mean"].m == pytest.approx(w_ratio)
    assert get_task("4.8").solve("1").results["T_0"].m == pytest.approx(math.sqrt(w_ratio))


def test_4_9_maximum_is_at_45_degrees_and_independent_of_the_planet():
    r = get_task("4.9").solve("1").results
    H = 5e-4 * 30000 * math.pi / 30
    mg = 0.4 * get_planet("earth").gravity.m
    expected = mg**2 / (2 * H) * (2e8 - 2e7) / (2e8 * 2e7) * 0.5
    assert r["omega_dr"].to("rad/s").m == pytest.approx(expected, rel=1e-12)
    products = [math.cos(a) * math.sin(a) for a in (math.radians(d) for d in range(0, 91))]
    assert max(products) == pytest.approx(0.5) and products.index(max(products)) == 45
    # the planet column does not enter: variants 1 (Earth) and 2 (Moon) differ only through c_X
    r2 = get_task("4.9").solve("2").results
    k = lambda cx, cz: (cx - cz) / (cx * cz)  # noqa: E731
    assert r2["omega_dr"].m / r["omega_dr"].m == pytest.approx(k(1e8, 2e7) / k(2e8, 2e7), rel=1e-12)


def test_4_10_by_hand_and_4_14_is_the_same_task():
    earth = get_planet("earth")
    omega = 2 * math.pi / earth.rotation_period.to("s").m
    expected = -math.degrees((60 / 3.6) / (earth.radius.to("m").m * omega * 0.5))
    assert get_task("4.10").solve("1").results["beta^*"].to("deg").m == pytest.approx(expected, rel=1e-12)
    assert get_task("4.14").solve("1").results["beta^*"] == get_task("4.10").solve("1").results["beta^*"]


def test_4_19_thin_rim():
    _, lam_ratio, theta_ratio = derivations.derive_thin_rim_impact()
    assert theta_ratio == 2
    b, r = sp.symbols("b r", positive=True)
    assert float(lam_ratio.subs({b: 0.01, r: 1})) == pytest.approx(1, abs=1e-4)


def test_4_20_motions_satisfy_the_equations_and_the_initial_rates():
    _, motions = derivations.derive_gimbal_impacts()
    t = sp.Symbol("t", nonnegative=True)
    A, J3, H, impulse = sp.symbols("A J_3 H S", positive=True)
    for axis, (a, b) in motions.items():
        assert sp.simplify(A * a.diff(t, 2) + H * b.diff(t)) == 0
        assert sp.simplify(J3 * b.diff(t, 2) - H * a.diff(t)) == 0
        rates = (a.diff(t).subs(t, 0), b.diff(t).subs(t, 0))
        assert rates == ((impulse / A, 0) if axis == "outer" else (0, impulse / J3))


def test_gimbal_massless_limit_distinguishes_the_printed_J2():
    assert sp.simplify(derivations.gimbal_massless_limit(S.gimbal_J2) - S.H / S.J_e) == 0
    assert derivations.gimbal_massless_limit(S.gimbal_J2_printed).has(sp.I)


def test_planet_periods_table():
    earth = chapter4.planet_periods("earth")
    assert earth["schuler"].to("min").m == pytest.approx(84.4, abs=0.1)
    moon = chapter4.planet_periods("moon")
    # the pendulous gyrocompass's period grows as 1/√(g·ω_pl), the two-degree one as 1/√ω_pl
    e, m = get_planet("earth"), get_planet("moon")
    ratio_w = (m.rotation_period / e.rotation_period).to("").m
    assert (moon["two_degree_compass"] / earth["two_degree_compass"]).to("").m == pytest.approx(math.sqrt(ratio_w))
    assert (moon["pendulous_compass"] / earth["pendulous_compass"]).to("").m == pytest.approx(
        math.sqrt(ratio_w * (e.gravity / m.gravity).m)
    )
