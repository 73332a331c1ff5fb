import math

import pytest

from gyrolab import get_planet, get_task


def test_2_8_variant_1_by_hand():
    H = 2500 * 0.6**2 * 3000 * 2 * math.pi / 60
    omega = math.radians(6) * 2 * math.pi / 6
    assert get_task("2.8").solve("1").results["F"].to("N").m == pytest.approx(H * omega / 2, rel=1e-12)


@pytest.mark.parametrize("variant", [str(v) for v in range(1, 10)])
def test_2_13_amplitude_is_precession_rate_over_nutation_frequency(variant):
    """ϑ_m = M J_e / H² = (M/H) / (H/J_e): the step response's amplitude is ω_pr/λ (2.20), (2.21), (2.18)."""
    r = get_task("2.13").solve(variant).results
    ratio = (r["omega_pr"] / r["lambda"]).to("arcsec").m
    assert r["theta_m"].to("arcsec").m == pytest.approx(ratio, rel=1e-12)


@pytest.mark.parametrize("task_id", ["2.10", "2.11"])
def test_holding_moment_never_exceeds_H_times_planet_rate(task_id):
    task = get_task(task_id)
    for v in task.variants:
        s = task.solve(v)
        H, U = next(g.value for g in s.given if g.symbol == "H"), s.results["U"]
        assert s.labels["direction"] == "горизонтальний"  # the book prints «Гориз.»
        assert s.results["M"].to("N*m").m <= (H * U).to("N*m").m * (1 + 1e-12)


def test_2_10_uses_the_planets_rotation():
    s = get_task("2.10").solve("2")
    moon = get_planet("moon")
    assert s.results["U"].to("rad/s").m == pytest.approx(2 * math.pi / moon.rotation_period.to("s").m)


def test_nutation_frequency_in_hertz_divides_by_two_pi():
    r = get_task("2.12").solve("1").results
    assert r["f"].to("Hz").m == pytest.approx(r["lambda"].to("rad/s").m / (2 * math.pi))


@pytest.mark.parametrize("task_id, bad", [("2.8", "10"), ("2.12", "0"), ("2.13", 12)])
def test_variant_out_of_range(task_id, bad):
    with pytest.raises(ValueError, match=f"task {task_id} has no variant {bad!r}; choose one of: 1, 2, 3"):
        get_task(task_id).solve(bad)


def test_starred_tasks_with_stated_assumptions():
    from gyrolab.course.chapter2.derivations import derive_node_regression
    from gyrolab.course.chapter2.tasks import observed

    assert get_task("2.14").solve("1").results["M"].to("N*m").m == pytest.approx(1.797e22, rel=1e-3)
    node = get_task("2.15").solve("1").results["T_node"].to("year").m
    observed_node = observed("moon_node_period")[0].to("year").m
    assert node == pytest.approx(17.90, abs=0.01) and 0.9 < node / observed_node < 1.0
    s = get_task("2.16").solve("1").results
    # the given J − J_e is about twice the real flattening: the period is about half Euler's rigid-Earth value
    assert s["T_nut"].to("day").m == pytest.approx(158.96, abs=0.01)
    assert s["T_Euler"].to("day").m == pytest.approx(303.6, abs=0.1)
    assert any(checked for _, _, checked in derive_node_regression().steps)


@pytest.mark.parametrize(
    "task_id", ["2.1", "2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "3.1", "3.2", "3.3", "3.4", "3.5", "3.6"]
)
def test_symbolic_tasks_refuse_overrides_by_name(task_id):
    task = get_task(task_id)
    with pytest.raises(ValueError, match=rf"task {task_id} is symbolic: it has no given data to override \(got J\)"):
        task.solve(task.variants[0], {"J": 1})


@pytest.mark.parametrize(
    "view,task_id,variant",
    [
        ("DcmView", "2.1", "3"),
        ("AngularVelocityView", "2.2", "7"),
        ("GimbalRatesView", "2.6", "1"),
        ("PointKinematicsView", "2.7", "5"),
    ],
)
def test_view_markdown_of_the_tasks_solution_and_of_another(view, task_id, variant):
    import dataclasses

    from gyrolab.present import kinematics_views

    task = get_task(task_id)
    solution = task.solve(variant)
    cls = getattr(kinematics_views, view)
    assert cls(task, solution)._repr_markdown_() == cls(task, solution)._markdown()
    assert repr(cls(task, solution)) == cls(task, solution)._text()
    other = dataclasses.replace(solution, variant="1")  # not the task's own solution of variant 1: typeset afresh
    shown = cls(task, other)._repr_markdown_()
    assert shown == cls(task, other)._markdown()
    if view != "GimbalRatesView":  # 2.6's view does not name the variant
        assert "варіант 1" in shown


def test_the_listing_of_2_7_is_typeset_from_every_variant():
    import dataclasses

    from gyrolab.present.kinematics_views import PointKinematicsTable

    task = get_task("2.7")
    table = PointKinematicsTable(task)
    assert table._repr_markdown_() == table._markdown() and repr(table) == table._text()
    assert table._markdown().count("\n") == len(task.variants) + 1  # the header, its rule and a row per variant
    copy = dataclasses.replace(task, variants=task.variants[:2])  # a copy is typeset afresh, from its own variants
    assert PointKinematicsTable(copy)._repr_markdown_().count("\n") == 3


def test_a_nutation_trace_is_a_step_or_an_impulse_not_both():
    """The book draws the two in mirror-image axes: a sum would circle the wrong way for one of them."""
    from gyrolab.course.figure_data import nutation_apex_data

    assert len(nutation_apex_data(1e-3, 50.0)[0]) == len(nutation_apex_data(0.0, 50.0, theta_impulse=1e-4)[0]) == 600
    with pytest.raises(ValueError, match=r"omega_pr=0.001.*theta_impulse=0.0001.*not both"):
        nutation_apex_data(1e-3, 50.0, theta_impulse=1e-4)
    with pytest.raises(ValueError, match="nutation frequency must be positive, got -1"):
        nutation_apex_data(1e-3, -1.0)


@pytest.mark.parametrize("sequence_name", ["EULER", "KRYLOV"])
def test_the_spherical_methods_lines_are_its_formula_in_parts_that_wrap(sequence_name):
    """Task 2.1's nine lines of the spherical method (DcmView): three inline formulas each (the triangle; its sides
    and angle; the law of cosines), so that a line wraps between them on a phone and on paper, where one formula of
    the whole line was shrunk to 3-4 pt; the parts,
    joined as the display formula joins them, are that formula (spherical_cosine's), with nothing lost or added."""
    import re

    from gyrolab.mechanics import rotations
    from gyrolab.present.kinematics_views import spherical_explanation, spherical_line

    picture = rotations.SphericalPicture(getattr(rotations, sequence_name))
    kinds = set()
    for i in range(1, 4):
        for j in range(1, 4):
            line, display = spherical_line(picture, (0, i), (3, j)), spherical_explanation(picture, (0, i), (3, j))
            formulas = re.findall(r"\$([^$]+)\$", line)
            words = re.sub(r"\$[^$]+\$", "", line)
            if "\\triangle" in display:
                kinds.add("triangle")
                assert len(formulas) == 3 and words == ", ; ", line
                triangle, sides, law = formulas
                assert display == rf"{triangle},\ {sides};\ {law}"
            else:
                kinds.add("one equation")
                (formula,) = formulas
                remark = re.fullmatch(r" \((.+)\)", words).group(1)
                assert display == rf"{formula} \quad\text{{({remark})}}"
    assert kinds == {"triangle", "one equation"}
