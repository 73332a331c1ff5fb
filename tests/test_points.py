import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from gyrolab.course.chapter1.derivations import derive_inertia_matrix, derive_kinetic_energy, derive_momentum
from gyrolab.mechanics.points import (
    PointMasses,
    angular_momentum_about,
    angular_momentum_about_pole,
    compare_with_definitions,
    momentum,
)

finite = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
vec = arrays(float, 3, elements=finite)


@st.composite
def bodies(draw):
    n = draw(st.integers(1, 6))
    masses = draw(arrays(float, n, elements=st.floats(0.01, 10)))
    positions = draw(arrays(float, (n, 3), elements=finite))
    return PointMasses(masses, positions)


@settings(max_examples=60, deadline=None)
@given(bodies(), vec, vec, vec)
def test_every_formula_of_section_1_1_equals_its_definition(body, v_o, w, r_o):
    for name, by_formula, by_definition in compare_with_definitions(body, v_o, w, r_o):
        scale = 1 + np.abs(by_definition).max()
        assert np.allclose(by_formula, by_definition, atol=1e-9 * scale), name


@settings(max_examples=60, deadline=None)
@given(bodies())
def test_inertia_matrix_symmetric_positive_semidefinite_triangle_inequality(body):
    inertia = body.inertia_matrix()
    assert np.allclose(inertia, inertia.T)
    eig = np.linalg.eigvalsh(inertia)
    scale = 1 + eig.max()
    assert eig.min() >= -1e-9 * scale
    jx, jy, jz = np.diag(inertia)
    assert jx + jy >= jz - 1e-9 * scale and jy + jz >= jx - 1e-9 * scale and jx + jz >= jy - 1e-9 * scale


@settings(max_examples=40, deadline=None)
@given(bodies(), vec, vec, vec)
def test_angular_momentum_about_two_points_differs_by_the_moment_of_momentum(body, v_o, w, shift):
    Q = momentum(body.mass, v_o, w, body.center_of_mass)
    K_o = angular_momentum_about_pole(body.mass, body.center_of_mass, v_o, body.inertia_matrix(), w)
    K_s = angular_momentum_about(shift, Q, K_o)
    assert np.allclose(K_s - K_o, np.cross(shift, Q), atol=1e-9 * (1 + np.abs(K_s).max()))


def test_symbolic_derivations_verify():
    for d in (derive_momentum(2), derive_inertia_matrix(), derive_kinetic_energy(2)):
        assert any(checked for _, _, checked in d.steps)


@pytest.mark.parametrize(
    "masses, positions, message",
    [
        ([], np.zeros((0, 3)), "non-empty"),
        ([1.0, -2.0], np.zeros((2, 3)), "every mass must be positive"),
        ([1.0], np.zeros((2, 3)), r"shape \(1, 3\)"),
    ],
)
def test_point_masses_bad_input(masses, positions, message):
    with pytest.raises(ValueError, match=message):
        PointMasses(masses, positions)


def test_vector_and_mass_validation():
    with pytest.raises(ValueError, match="omega must be a 3-vector"):
        momentum(1.0, [0, 0, 0], [1, 2], [0, 0, 0])
    with pytest.raises(ValueError, match="mass must be positive, got -1"):
        momentum(-1, [0, 0, 0], [0, 0, 0], [0, 0, 0])
    with pytest.raises(TypeError, match="mass must be a number"):
        momentum("1", [0, 0, 0], [0, 0, 0], [0, 0, 0])
