import pytest

from gyrolab import get_planet
from gyrolab.course.planets import PLANET_IDS, all_planets, compare_sources, gravitational_constant


def test_nine_bodies_in_both_tables_in_the_same_order():
    assert len(PLANET_IDS) == 9
    assert [p.id for p in all_planets("formula_sheet")] == list(PLANET_IDS)


def test_values_carry_units_and_scales():
    earth = get_planet("earth")
    assert earth.mass.to("kg").magnitude == pytest.approx(5.9742e24)
    assert earth.orbit_radius.to("m").magnitude == pytest.approx(1.4946e11)
    assert earth.rotation_period.to("s").magnitude == pytest.approx(86164)
    assert get_planet("jupiter").radius.to("km").magnitude == pytest.approx(71492)


def test_lookup_by_ukrainian_name_and_case():
    assert get_planet("  МАРС ").id == "mars"


def test_unknown_planet_lists_known_ones():
    with pytest.raises(ValueError) as e:
        get_planet("Pluto")
    assert "'Pluto'" in str(e.value) and "mercury (Меркурій)" in str(e.value) and "neptune" in str(e.value)


def test_bad_types_and_sources():
    with pytest.raises(TypeError, match="must be a string"):
        get_planet(3)
    with pytest.raises(ValueError, match="unknown planet table 'wiki'"):
        get_planet("earth", source="wiki")
    with pytest.raises(ValueError, match="unknown source 'codata'"):
        gravitational_constant("codata")


def test_the_two_tables_differ_exactly_where_the_seeds_do():
    diffs = {(d.planet, d.field) for d in compare_sources()}
    assert diffs == {
        ("moon", "mass"),
        ("jupiter", "mean_density"),
        ("saturn", "mean_density"),
        ("uranus", "mean_density"),
        ("neptune", "mean_density"),
    }


def test_printed_gravity_is_consistent_with_mass_and_radius_to_three_percent():
    """γM/R² from the practicum's own table stays within 3 % of the printed g for every body."""
    from gyrolab.course.planets import surface_gravity_from_mass

    for p in all_planets():
        assert float(surface_gravity_from_mass(p) / p.gravity) == pytest.approx(1, abs=0.03), p.id
