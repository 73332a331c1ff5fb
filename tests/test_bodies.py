"""Dynamic quantities of gyrolab.mechanics.bodies against sympy.physics.mechanics on the same models."""

import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from sympy.physics.mechanics import Point, ReferenceFrame, RigidBody, inertia

from gyrolab.course.chapter2.derivations import SEQUENCES_TABLE_2_2, table_sequence
from gyrolab.course.chapter3 import derivations as Q3
from gyrolab.course.chapter3.derivations import task_3_1, task_3_2, task_3_3
from gyrolab.mechanics import models as MODELS
from gyrolab.mechanics.bodies import BodySystem, FrameChainError, _by_monomial, symmetric_body, tidy
from gyrolab.mechanics.bodies import RigidBody as Body
from gyrolab.mechanics.bodies import collect_by_first_atom as _collect_by_first_atom
from gyrolab.mechanics.models import GIMBAL_INERTIAS, J_AXIAL, J_E, MASS, OFFSET, gimbal_gyroscope, symmetric_top
from gyrolab.mechanics.rotations import EULER, GIMBAL, matrix_trig_zero, trig_zero

VARIANTS = list(SEQUENCES_TABLE_2_2)


def chain_frames(system):
    """S, T, K, P of sympy.physics.mechanics oriented like the system's chain (the same angle functions)."""
    frames = [ReferenceFrame(n) for n in "STKP"]
    for k, (axis, q) in enumerate(zip(system.chain.axes, system.coordinates)):
        parent = frames[k]
        frames[k + 1].orient_axis(parent, [parent.x, parent.y, parent.z][axis - 1], q)
    return frames


def comps(vector, frame):
    return sp.Matrix([vector.dot(frame.x), vector.dot(frame.y), vector.dot(frame.z)])


def mechanics_body(system, body, frames, pole=None):
    """The body as a mechanics RigidBody: mass centre at ρ_C from the pole O, central inertia on its frame."""
    F = frames[body.frame]
    O = pole or _fixed_pole(frames[0])
    r = body.center_of_mass
    C = O.locatenew("C", r[0] * F.x + r[1] * F.y + r[2] * F.z)
    C.v2pt_theory(O, frames[0], F)
    mass = body.mass if body.mass != 0 else sp.Integer(1)  # a balanced body: the mass does not enter (ρ_C = 0)
    return RigidBody(body.name, C, F, mass, (inertia(F, *body.inertia), C)), O


def _fixed_pole(S):
    O = Point("O")
    O.set_vel(S, 0)
    return O


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("offset", [0, OFFSET], ids=["balanced", "offset"])
def test_energy_and_momenta_match_mechanics(variant, offset):
    system = symmetric_top(table_sequence(variant), offset=offset, vertical=1)
    frames = chain_frames(system)
    body, O = mechanics_body(system, system.bodies[0], frames)
    S = frames[0]
    assert trig_zero(system.kinetic_energy() - body.kinetic_energy(S))
    for f in (0, 2, 3):
        assert matrix_trig_zero(system.angular_momentum(frame=f) - comps(body.angular_momentum(O, S), frames[f]))
        if offset != 0:
            assert matrix_trig_zero(system.momentum(frame=f) - comps(body.linear_momentum(S), frames[f]))


@pytest.mark.parametrize("variant", [1, 3, 6, 11])
def test_kinetic_energy_is_half_omega_dot_K(variant):
    """T = ½ ω·K_O with ω and K formed by mechanics (an energy identity, not our own formula twice)."""
    system = symmetric_top(table_sequence(variant), offset=OFFSET)
    frames = chain_frames(system)
    body, O = mechanics_body(system, system.bodies[0], frames)
    S, P = frames[0], frames[3]
    half = P.ang_vel_in(S).dot(body.angular_momentum(O, S)) / 2
    assert trig_zero(system.kinetic_energy() - half)


@pytest.mark.parametrize("vertical", [1, 2, 3])
@pytest.mark.parametrize("up", [True, False])
def test_potential_energy_for_every_vertical(vertical, up):
    system = symmetric_top(table_sequence(8), offset=OFFSET, vertical=vertical, up=up)
    frames = chain_frames(system)
    S = frames[0]
    body, O = mechanics_body(system, system.bodies[0], frames)
    g_vec = (-1 if up else 1) * system.g * [S.x, S.y, S.z][vertical - 1]
    assert trig_zero(system.potential_energy() + MASS * g_vec.dot(body.masscenter.pos_from(O)))
    assert system.potential_energy() != 0


def test_moving_pole_energy_and_momenta_match_mechanics():
    """With a moving pole: T = ½(v_O·Q + ω·K_O) (1.10) and K_O = mρ_C×v_O + I_Oω (1.4) against mechanics."""
    t = sp.Symbol("t")
    x = [sp.Function(n)(t) for n in ("x_O", "y_O", "z_O")]
    chain = table_sequence(5)
    body = symmetric_body("тіло", 3, chain.axes[2], J_E, J_AXIAL, MASS, OFFSET)
    system = BodySystem(chain, [body], pole_velocity=[xi.diff(t) for xi in x])
    frames = chain_frames(system)
    S = frames[0]
    O = Point("O")
    O.set_vel(S, x[0].diff(t) * S.x + x[1].diff(t) * S.y + x[2].diff(t) * S.z)
    mb, _ = mechanics_body(system, body, frames, pole=O)
    assert trig_zero(system.kinetic_energy() - mb.kinetic_energy(S))
    assert matrix_trig_zero(system.momentum(frame=0) - comps(mb.linear_momentum(S), S))
    assert matrix_trig_zero(system.angular_momentum(frame=2) - comps(mb.angular_momentum(O, S), frames[2]))
    assert not trig_zero(system.kinetic_energy() - system.kinetic_energy_star())  # T* drops the pole's motion


def test_gimbal_energy_and_angular_momenta_match_mechanics():
    system = gimbal_gyroscope()
    frames = chain_frames(system)
    S = frames[0]
    O = _fixed_pole(S)
    total = 0
    for b in system.bodies:
        mb, _ = mechanics_body(system, b, frames, pole=O)
        total += mb.kinetic_energy(S)
        for f in (b.frame, 2):
            assert matrix_trig_zero(system.angular_momentum(b, f) - comps(mb.angular_momentum(O, S), frames[f]))
    assert trig_zero(system.kinetic_energy() - total)


def test_tidy_keeps_the_value_and_drops_the_spin_angle():
    system = symmetric_top(table_sequence(3))
    alpha, beta, gamma = system.coordinates
    raw = system.bodies[0].inertia_about_pole * system.omega(system.bodies[0], 3)
    K_S = system.to_frame(raw, 3, 2)
    compact = tidy(K_S)
    assert matrix_trig_zero(compact - K_S)
    assert not compact.has(sp.sin(gamma)) and not compact.has(sp.cos(gamma))  # companion axes: no spin angle
    assert K_S.has(sp.sin(gamma))


def test_task_3_1_results():
    r = task_3_1(2)
    assert all(v.is_zero_matrix for v in r["Q"].values())  # balanced: the centre of mass is the fixed point
    A = r["system"].chain_t
    assert matrix_trig_zero(r["K"][0] - A.dcm_between(0, 3) * r["K"][3])
    assert matrix_trig_zero(r["K"][2] - A.dcm_between(2, 3) * r["K"][3])
    K_P = r["K"][3]
    w = r["system"].omega("тіло")
    assert matrix_trig_zero(K_P - sp.diag(J_E, J_E, J_AXIAL) * w)  # figure axis = third rotation (ζ₂ in variant 2)


def test_task_3_2_inertia_about_suspension_point_and_momentum():
    r = task_3_2(3, vertical=1)
    assert r["inertia_about_pole"] == sp.diag(J_AXIAL, J_E + MASS * OFFSET**2, J_E + MASS * OFFSET**2)
    assert not r["Q"][0].is_zero_matrix and r["Pi"] != 0


def test_task_3_3_projections():
    r = task_3_3()
    J2X, _, _, J1X, J1Y, J1Z = GIMBAL_INERTIAS
    a, b, c = r["system"].coordinates
    d = sp.Symbol("t")
    assert r["K2"] == sp.Matrix([J2X * a.diff(d), 0, 0])
    assert matrix_trig_zero(
        r["K1"] - sp.Matrix([J1X * a.diff(d) * sp.cos(b), J1Y * b.diff(d), J1Z * a.diff(d) * sp.sin(b)])
    )
    assert matrix_trig_zero(
        r["K"]
        - sp.Matrix([J_E * a.diff(d) * sp.cos(b), J_E * b.diff(d), J_AXIAL * (c.diff(d) + a.diff(d) * sp.sin(b))])
    )


def test_body_on_a_frame_the_chain_does_not_have():
    with pytest.raises(
        FrameChainError,
        match=r"body 'рамка' is attached to frame 0, but the chain S→T→K→P \(1-2-3\) has moving frames 1 \(T\), 2 "
        r"\(K\), 3 \(P\)",
    ):
        BodySystem(GIMBAL, [Body("рамка", 0, (1, 1, 1))])
    with pytest.raises(FrameChainError, match="frame 5"):
        BodySystem(EULER, [Body("ротор", 5, (1, 1, 1))])


def test_other_bad_bodies():
    with pytest.raises(ValueError, match="body names must be distinct"):
        BodySystem(GIMBAL, [Body("a", 1, (1, 1, 1)), Body("a", 2, (1, 1, 1))])
    with pytest.raises(ValueError, match="an offset centre of mass needs a mass"):
        Body("a", 1, (1, 1, 1), offset=OFFSET)
    with pytest.raises(ValueError, match="three principal moments"):
        Body("a", 1, (1, 1))
    with pytest.raises(KeyError, match="no body 'stator'; the system has: зовнішня рамка, внутрішня рамка, ротор"):
        gimbal_gyroscope().body("stator")
    with pytest.raises(ValueError, match="table 2.2 has variants 1–12"):
        table_sequence(13)


# --- the fast helpers of tidy against the sympy functions they replace ---------------------------------------

_t = sp.Symbol("t")
_a, _b = sp.Function("alpha")(_t), sp.Function("beta")(_t)
_FACTORS = [
    sp.sin(_a),
    sp.cos(_a),
    sp.sin(_b),
    sp.cos(_b),
    sp.Symbol("J"),
    sp.Symbol("J_e"),
    _a.diff(_t),
    _b.diff(_t),
    _a.diff(_t, 2),
    sp.Symbol("m"),
]
_terms = st.lists(
    st.tuples(st.integers(-3, 3).filter(bool), st.lists(st.sampled_from(_FACTORS), max_size=4)), min_size=1, max_size=6
)


def _expanded(terms):
    return sp.expand(sp.Add(*[c * sp.Mul(*fs) for c, fs in terms]))


@settings(max_examples=60, deadline=None)
@given(_terms)
def test_collect_by_first_atom_is_sympy_collect(terms):
    expr = _expanded(terms)
    atoms = sorted(expr.atoms(sp.sin, sp.cos), key=sp.default_sort_key)
    assert _collect_by_first_atom(expr, atoms, sp.factor_terms) == sp.collect(expr, atoms, sp.factor_terms)


@settings(max_examples=60, deadline=None)
@given(_terms)
def test_by_monomial_is_poly_terms(terms):
    expr = _expanded(terms)
    gens = sorted(expr.atoms(sp.Derivative), key=sp.default_sort_key)
    assume(gens)
    ours = {m: sp.expand(c) for m, c in _by_monomial(expr, gens).items()}
    poly = {
        sp.Mul(*(g**k for g, k in zip(gens, monom))): sp.expand(c.as_expr() if hasattr(c, "as_expr") else c)
        for monom, c in sp.Poly(expr, *gens).terms()
    }
    assert ours == poly


def test_by_monomial_refuses_a_generator_inside_a_function():
    d = _a.diff(_t)
    with pytest.raises(ValueError, match="not a polynomial factor"):
        _by_monomial(sp.sin(d) + d, [d])


def test_factored_is_sympy_collect_for_every_variant(monkeypatch):
    """The fast _factored gives exactly sympy.collect's form for every projection of tasks 3.1–3.3."""
    import gyrolab.mechanics.bodies as B

    seen = []
    monkeypatch.setattr(Q3, "_factored", lambda v: seen.append(v) or v)
    for v in range(1, 13):
        Q3.task_3_1(v), Q3.task_3_2(v)
    Q3.task_3_3()
    assert len(seen) > 50
    for vector in seen:
        for e in vector:
            if e != 0:
                ours = B.collect_by_first_atom(e, [MODELS.J_E, MODELS.J_AXIAL, MODELS.MASS], lambda c: c)
                assert sp.srepr(ours) == sp.srepr(sp.collect(e, [MODELS.J_E, MODELS.J_AXIAL, MODELS.MASS]))
