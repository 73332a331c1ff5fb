import math

import pytest

from gyrolab import all_tasks, get_planet, get_task
from gyrolab.core.units import Q_
from gyrolab.course.chapter1.formulas import ROLLING_BODIES, low_orbit_period_from_density
from gyrolab.course.chapter1.tasks import solve_rolling
from gyrolab.course.planets import PLANET_IDS, gravitational_constant


@pytest.mark.parametrize("planet", PLANET_IDS)
def test_task_1_1_against_plain_arithmetic(planet):
    """Every result of 1.1 recomputed with floats in SI, independent of the Formula machinery."""
    p = get_planet(planet)
    M, R, g = p.mass.to("kg").m, p.radius.to("m").m, p.gravity.to("m/s^2").m
    T_rot = p.rotation_period.to("s").m
    r = get_task("1.1").solve(planet).results
    J = M * (4 / 7 * R) ** 2
    w = 2 * math.pi / T_rot
    assert r["T_m"].to("s").m == pytest.approx(2 * math.pi * math.sqrt(1 / g), rel=1e-12)
    assert r["J"].to("kg*m^2").m == pytest.approx(J, rel=1e-12)
    assert r["H"].to("kg*m^2/s").m == pytest.approx(J * w, rel=1e-12)
    assert r["T"].to("J").m == pytest.approx(J * w**2 / 2, rel=1e-12)
    assert r["T_c"].to("s").m == pytest.approx(2 * math.pi * math.sqrt(R / g), rel=1e-12)
    # identity: the pendulum with the satellite's period is exactly as long as the radius
    assert r["L_c"].to("m").m == pytest.approx(R, rel=1e-12)


@pytest.mark.parametrize("planet", PLANET_IDS)
def test_task_1_2_against_plain_arithmetic(planet):
    p = get_planet(planet)
    M, Ro, To = p.mass.to("kg").m, p.orbit_radius.to("m").m, p.orbital_period.to("s").m
    r = get_task("1.2").solve(planet).results
    w = 2 * math.pi / To
    assert r["J_o"].to("kg*m^2").m == pytest.approx(M * Ro**2, rel=1e-12)
    assert r["H_o"].to("kg*m^2/s").m == pytest.approx(M * Ro**2 * w, rel=1e-12)
    # identity: T_o = H_o·ω_o/2 (energy and angular momentum of a point on a circle)
    assert r["T_o"].to("J").m == pytest.approx(r["H_o"].to("kg*m^2/s").m * w / 2, rel=1e-12)


@pytest.mark.parametrize("planet", PLANET_IDS)
def test_low_orbit_period_two_methods_are_the_same_law(planet):
    """With g = γM/R² and ρ = M/(4/3πR³) from one planet's M and R, both formulas give the same period."""
    from gyrolab.course.chapter1.formulas import low_orbit_period
    from gyrolab.course.planets import density_from_mass, surface_gravity_from_mass

    p = get_planet(planet)
    by_rg = low_orbit_period.evaluate(R=p.radius, g=surface_gravity_from_mass(p))
    by_rho = low_orbit_period_from_density.evaluate(rho=density_from_mass(p), gamma=gravitational_constant())
    assert float(by_rho / by_rg) == pytest.approx(1, rel=1e-12)


@pytest.mark.parametrize("body", ROLLING_BODIES)
def test_rolling_energy_split_depends_only_on_kappa(body):
    kappa = float(ROLLING_BODIES[body]["kappa"])
    for d, m, v in [(Q_(10, "cm"), Q_(100, "g"), Q_(1, "m/s")), (Q_(3, "m"), Q_(7, "kg"), Q_(12, "m/s"))]:
        s = solve_rolling("x", body, d, m, v)
        if body != "bicycle":
            share = float(s.results["T_2"] / s.results["T"])
            assert share == pytest.approx(kappa / (1 + kappa), rel=1e-12)
        assert s.results["T"].to("J").m == pytest.approx((s.results["T_1"] + s.results["T_2"]).to("J").m)


def test_bicycle_by_hand():
    s = get_task("1.5").solve("bicycle").results
    # two wheels J = m R² = 0.25 kg·m², ω = 2 rad/s; K = 2·0.25·2; T = ½·4·1 + 2·½·0.25·4
    assert s["K_C"].to("kg*m^2/s").m == pytest.approx(1.0)
    assert s["T"].to("J").m == pytest.approx(3.0)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(diameter=Q_(-1, "m")), "diameter must be positive"),
        (dict(mass=Q_(0, "kg")), "mass must be positive"),
        (dict(speed=Q_(-2, "m/s")), "speed must be positive"),
        (dict(mass=Q_(1, "s")), "mass=1 s has the wrong dimension"),
    ],
)
def test_rolling_bad_input(kwargs, message):
    args = dict(diameter=Q_(1, "m"), mass=Q_(1, "kg"), speed=Q_(1, "m/s"))
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        solve_rolling("x", "solid_ball", **args)


def test_variant_errors_name_the_allowed_values():
    with pytest.raises(ValueError, match="task 1.1 has no variant 'pluto'; choose one of: mercury, venus"):
        get_task("1.1").solve("pluto")
    with pytest.raises(ValueError, match="task 1.3 has no variant 7; choose one of: solid_ball"):
        get_task("1.3").solve(7)
    with pytest.raises(TypeError, match="must be a string or an integer, got list"):
        get_task("1.2").solve(["earth"])
    with pytest.raises(ValueError, match="unknown task '8.1'; known: 1.1"):
        get_task("8.1")


def test_variant_by_ukrainian_label():
    assert get_task("1.1").solve("Юпітер").variant == "jupiter"


def test_override_must_name_a_given_datum():
    with pytest.raises(ValueError, match="overrides for unknown given data: q"):
        get_task("1.1").solve("earth", overrides={"q": Q_(1, "m")})


def test_every_task_solves_every_variant_and_renders():
    from gyrolab.present.views import SolutionView

    for task in all_tasks():
        for v in task.variants:
            view = SolutionView(task, task.solve(v))
            assert view._repr_markdown_().count("$$") >= 2 * len(view.solution.steps)
            assert task.id in repr(view)
