import pytest
import sympy as sp

from gyrolab import get_task
from gyrolab.course.chapter2.derivations import methods_agree
from gyrolab.mechanics.kinematics import by_differentiation_rule, by_fixed_frame, omega, t
from gyrolab.mechanics.rotations import matrix_trig_zero


@pytest.mark.parametrize("variant", [str(v) for v in range(1, 25)])
def test_both_methods_agree_for_every_variant(variant):
    assert methods_agree(variant)
    assert get_task("2.7").solve(variant).labels == {"parts_add_up": "так"}


def test_book_formulas_of_2_3_2_for_a_general_motion():
    """ω about y: V_x = ẋ + ωz, V_z = ż − ωx, w_x = ẍ + 2ωż − ω²x, w_z = z̈ − 2ωẋ − ω²z."""
    x, y, z = (sp.Function(n)(t) for n in "xyz")
    r = sp.Matrix([x, y, z])
    rule, brute = by_differentiation_rule(r, "y"), by_fixed_frame(r, "y")
    d = lambda f, k=1: f.diff(t, k)  # noqa: E731
    book_v = sp.Matrix([d(x) + omega * z, d(y), d(z) - omega * x])
    book_w = sp.Matrix([d(x, 2) + 2 * omega * d(z) - omega**2 * x, d(y, 2), d(z, 2) - 2 * omega * d(x) - omega**2 * z])
    for method in (rule, brute):
        assert matrix_trig_zero(method["velocity"] - book_v)
        assert matrix_trig_zero(method["acceleration"] - book_w)


def test_coriolis_vanishes_for_a_point_at_rest_in_the_body():
    r = sp.Matrix(sp.symbols("x0 y0 z0"))
    parts = by_differentiation_rule(r, "z")
    assert parts["w_cor"].is_zero_matrix and parts["v_rel"].is_zero_matrix


def test_bad_axis():
    with pytest.raises(ValueError, match="unknown axis 'w'"):
        by_differentiation_rule(sp.Matrix([t, 0, 0]), "w")
