"""gyrolab.mechanics.strapdown and the coning run built on it (gyrolab.course.confirmations.beyond, issue 27 item 5)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gyrolab.course.confirmations import beyond as B
from gyrolab.mechanics.strapdown import compose, drift_rate, two_sample


def test_increments_about_one_axis_compose_exactly():
    """While ω keeps its direction the increments are the rotation: no algorithm error at all."""
    steps = np.tile([0.01, -0.02, 0.03], (500, 1))
    computed = compose(steps)
    true = Rotation.from_rotvec(np.arange(1, 501)[:, None] * steps[0])
    assert np.max((true.inv() * computed).magnitude()) < 1e-12


def test_the_two_sample_correction_is_the_cross_product_of_the_halves():
    a, b = np.array([[0.1, 0.0, 0.0]]), np.array([[0.0, 0.2, 0.0]])
    np.testing.assert_allclose(two_sample(a, b), [[0.1, 0.2, 2 / 3 * 0.02]])
    np.testing.assert_allclose(two_sample(b, a), [[0.1, 0.2, -2 / 3 * 0.02]])  # the order matters


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: compose(np.zeros((3, 2))), "shape (N, 3), got shape (3, 2)"),
        (lambda: compose([[0.0, math.nan, 0.0]]), "finite rotation vectors"),
        (lambda: two_sample(np.zeros((2, 3)), np.zeros((3, 3))), "2 and 3 increments"),
        (lambda: drift_rate([0.0], compose(np.zeros((1, 3))), compose(np.zeros((1, 3)))), "at least two"),
    ],
)
def test_bad_input_is_refused_by_name(call, words):
    with pytest.raises(ValueError) as error:
        call()
    assert words in str(error.value)


def test_the_coning_increments_are_those_of_the_true_attitude():
    """Cut each step into 64: the two-sample algorithm then follows the true attitude, its drift far below the
    one-sample drift of the full step -- the increments and the attitude belong to one motion."""
    alpha, f_con, f_samp = B.CONING["alpha_arcmin"], B.CONING["f_con"], B.CONING["f_samp"]
    fine = B.coning(f_con, alpha, 64 * f_samp, periods=5.0)
    coarse = B.coning(f_con, alpha, f_samp, periods=5.0)
    assert abs(fine["drift_two"]) < 1e-6 * coarse["drift_one"]
    assert fine["returns"] < 1e-12


def test_the_coning_drift_follows_the_formula_over_steps_and_angles():
    for f_samp, alpha in ((100.0, 6.0), (400.0, 6.0), (200.0, 60.0)):
        run = B.coning(20.0, alpha, f_samp, periods=20.0)
        for key in ("reading", "drift_one", "drift_two"):
            share = run[key] / run["formulas"][key] - 1
            # the formulas keep the increments to second order: the angle's square is the measure of what they drop
            assert abs(share) < 10 * math.radians(alpha / 60) ** 2 + 1e-9, (f_samp, alpha, key, share)


@pytest.mark.parametrize("name, value", [("f_con", 0.0), ("alpha_arcmin", -1.0), ("f_samp", math.inf)])
def test_a_coning_run_refuses_a_value_that_is_not_positive(name, value):
    arguments = {**B.CONING, name: value}
    with pytest.raises(ValueError, match=f"{name} = {value!r}: expected a positive number"):
        B.coning(**arguments)
