import itertools

import pytest
import sympy as sp
from sympy.physics.mechanics import ReferenceFrame

from gyrolab.course.chapter2.derivations import SEQUENCES_TABLE_2_2
from gyrolab.mechanics.rotations import (
    EULER,
    RotationSequence,
    SphericalPicture,
    elementary_dcm,
    is_orthogonal,
    matrix_trig_zero,
    parse_axis,
    trig_zero,
)

ALL = [RotationSequence.from_names(*names) for names in SEQUENCES_TABLE_2_2.values()]


def _zero(matrix) -> bool:
    return matrix_trig_zero(matrix)


def test_table_2_2_holds_all_twelve_valid_sequences():
    valid = {(a, b, c) for a, b, c in itertools.product((1, 2, 3), repeat=3) if a != b and b != c}
    assert {s.axes for s in ALL} == valid


@pytest.mark.parametrize("seq", ALL, ids=lambda s: s.label)
def test_two_methods_agree_symbolically(seq):
    assert (seq.dcm - seq.dcm_spherical).applyfunc(sp.expand).is_zero_matrix


@pytest.mark.parametrize("seq", ALL, ids=lambda s: s.label)
def test_dcm_orthogonal_det_one(seq):
    assert is_orthogonal(seq.dcm)
    assert is_orthogonal(seq.dcm_spherical)


@pytest.mark.parametrize("seq", ALL, ids=lambda s: s.label)
def test_dcm_matches_sympy_mechanics(seq):
    """The book's A^{SP} is the transpose of sympy's P.dcm(S) for body-fixed rotations."""
    S, P = ReferenceFrame("S"), ReferenceFrame("P")
    P.orient_body_fixed(S, seq.angles, "".join(map(str, seq.axes)))
    assert _zero(seq.dcm - P.dcm(S).T)


@pytest.mark.parametrize("seq", ALL, ids=lambda s: s.label)
def test_angular_velocity_matches_sympy_mechanics_and_poisson(seq):
    t = sp.Symbol("t")
    q = [sp.Function(str(a))(t) for a in seq.angles]
    S, P = ReferenceFrame("S"), ReferenceFrame("P")
    P.orient_body_fixed(S, q, "".join(map(str, seq.axes)))
    w = P.ang_vel_in(S)
    omega_P = seq.angular_velocity(3, t)
    omega_S = seq.angular_velocity(0, t)
    ref_P = sp.Matrix([w.dot(P.x), w.dot(P.y), w.dot(P.z)])
    ref_S = sp.Matrix([w.dot(S.x), w.dot(S.y), w.dot(S.z)])
    assert _zero(omega_P - ref_P)
    assert _zero(omega_S - ref_S)
    # Poisson's kinematic equation: dA^{SP}/dt = A^{SP} [ω_P ×]
    A = RotationSequence(seq.axes, tuple(q)).dcm
    wx, wy, wz = omega_P
    skew = sp.Matrix([[0, -wz, wy], [wz, 0, -wx], [-wy, wx, 0]])
    assert _zero(A.diff(t) - A * skew)
    # the same vector in two frames: ω_S = A^{SP} ω_P, and in K
    assert _zero(omega_S - A * omega_P)
    omega_K = seq.angular_velocity(2, t)
    assert _zero(omega_K - RotationSequence(seq.axes, tuple(q)).dcm_between(2, 3) * omega_P)


def test_euler_reproduces_the_printed_matrix_2_19():
    psi, th, ph = EULER.angles
    s, c = sp.sin, sp.cos
    printed = sp.Matrix(
        [
            [c(th), s(th) * s(ph), s(th) * c(ph)],
            [s(psi) * s(th), c(psi) * c(ph) - s(psi) * s(ph) * c(th), -c(psi) * s(ph) - s(psi) * c(ph) * c(th)],
            [-c(psi) * s(th), s(psi) * c(ph) + c(psi) * s(ph) * c(th), -s(psi) * s(ph) + c(psi) * c(ph) * c(th)],
        ]
    )
    assert (EULER.dcm - printed).applyfunc(sp.expand).is_zero_matrix


def test_book_example_triangle_for_3s_3p():
    e = SphericalPicture(EULER).explain((0, 3), (3, 3))
    psi, th, ph = EULER.angles
    assert e["kind"] == "triangle"
    assert {f"{f}{a}" for f, a in e["x"]} >= {"12", "22"}  # η₁ ≡ η₂ (the second rotation's axis)
    assert sp.simplify(sp.cos(e["b"]) - sp.sin(psi)) == 0 and sp.simplify(sp.cos(e["c"]) + sp.sin(ph)) == 0
    assert e["cos_A"] == sp.cos(th)


@pytest.mark.parametrize(
    "axes, message",
    [
        ((1, 1, 2), "rotations 1 and 2 are both about axis 1"),
        ((2, 3, 3), "rotations 2 and 3 are both about axis 3"),
        ((1, 2), "exactly three rotation axes"),
        ((1, 4, 2), "axis number must be 1, 2 or 3, got 4"),
        (("ξ", "ω", "ζ"), "unknown axis 'ω'; allowed: 1, 2, 3 or ξ, η, ζ"),
    ],
)
def test_bad_sequences(axes, message):
    with pytest.raises(ValueError, match=message):
        RotationSequence(axes)


def test_rotation_about_an_axis_of_the_wrong_frame():
    with pytest.raises(ValueError, match=r"rotation 2 is about an axis of frame T \(subscript 1\), got 'ζ2'"):
        RotationSequence.from_names("ξ", "ζ2", "η2")


def test_axis_type_errors():
    with pytest.raises(TypeError):
        parse_axis(1.0)
    with pytest.raises(TypeError):
        parse_axis(True)


def test_elementary_rotation_turns_counterclockwise():
    a = sp.Symbol("a")
    # the new axis 2 of a rotation about 1 has a positive component along old axis 3
    assert elementary_dcm(1, a)[2, 1] == sp.sin(a)
    assert elementary_dcm(3, a)[1, 0] == sp.sin(a)


def test_trig_zero_is_exact():
    a, b = sp.symbols("a b")
    assert trig_zero(sp.cos(a + b) - sp.cos(a) * sp.cos(b) + sp.sin(a) * sp.sin(b))
    assert not trig_zero(sp.cos(a + b) - sp.cos(a) * sp.cos(b))
    assert not trig_zero(sp.sin(a) ** 2 + sp.cos(a) ** 2)


def test_gimbal_frames_angular_velocities_match_sympy_mechanics():
    """Task 2.6: outer gimbal (about x_c), inner gimbal (about y_2), rotor (about z_1), against sympy's frames."""
    from gyrolab.mechanics.rotations import GIMBAL

    t = sp.Symbol("t")
    a, b, c = (sp.Function(n)(t) for n in ("alpha", "beta", "gamma"))
    base, outer, inner, rotor = (ReferenceFrame(n) for n in ("C", "O", "I", "R"))
    outer.orient_axis(base, base.x, a)
    inner.orient_axis(outer, outer.y, b)
    rotor.orient_axis(inner, inner.z, c)
    comps = lambda w, F: sp.Matrix([w.dot(F.x), w.dot(F.y), w.dot(F.z)])  # noqa: E731
    assert _zero(GIMBAL.angular_velocity(1, t, of=1) - comps(outer.ang_vel_in(base), outer))
    assert _zero(GIMBAL.angular_velocity(2, t, of=2) - comps(inner.ang_vel_in(base), inner))
    assert _zero(GIMBAL.angular_velocity(2, t, of=3) - comps(rotor.ang_vel_in(base), inner))
    assert _zero(RotationSequence(GIMBAL.axes, (a, b, c)).dcm - rotor.dcm(base).T)
