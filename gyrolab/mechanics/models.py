"""Ready-made systems of the practicum's instruments (as pydy's ``models.py``), symbolic and compiled.

* Bodies on frame chains (:mod:`gyrolab.mechanics.bodies`): :func:`symmetric_top` — a symmetric body on the last
  frame of any rotation sequence, balanced or with its centre of mass at ``l`` along the figure axis;
  :func:`gimbal_gyroscope` — the gimbal gyroscope (outer gimbal, inner gimbal, rotor), with the moments
  :func:`gimbal_loads` acting on it.
* Compiled models (:mod:`gyrolab.mechanics.seam`), each derived once (kept by :mod:`gyrolab.core.cache`) and
  compiled once per process: :func:`balanced_gyroscope`, :func:`gyropendulum`, :func:`gimbal_model`,
  :func:`pendulous_gyrocompass`.

Examples
--------
>>> model = balanced_gyroscope().bind(J=5e-4, J_e=3e-4)
>>> model.state_names
('alpha', 'beta', 'gamma', 'alpha_dot', 'beta_dot', 'gamma_dot')
>>> model.parameter_names
('J', 'J_e', 'M_y')
>>> from gyrolab.mechanics.seam import simulate
>>> run = simulate(model, model.initial_state(alpha_dot=0.1, gamma_dot=100.0), (0.0, 0.5))
>>> bool(run.max_relative_drift() < 1e-9)
True
>>> balanced_gyroscope().bind(J=5e-4, J_e=-3e-4)
Traceback (most recent call last):
...
gyrolab.mechanics.seam.ParameterValueError: balanced gyroscope: J_e = -0.0003 must be positive (a moment of inertia, a
mass, a length …)
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.invariants import InvariantError
from gyrolab.mechanics.bodies import BodySystem, RigidBody, cross, symmetric_body, tidy
from gyrolab.mechanics.lagrange import LagrangeModel, Load, generalized_forces, lagrange_equations
from gyrolab.mechanics.rotations import EULER, GIMBAL, RotationSequence
from gyrolab.mechanics.seam import CompiledSystem, compile_equations

__all__ = [
    "J_E",
    "J_AXIAL",
    "MASS",
    "OFFSET",
    "GIMBAL_INERTIAS",
    "GIMBAL_MOMENTS",
    "symmetric_top",
    "gimbal_gyroscope",
    "gimbal_loads",
    "balanced_gyroscope",
    "gyropendulum",
    "gimbal_model",
    "pendulous_gyrocompass",
]

#: The symmetric body's equatorial and axial moments of inertia, its mass and the offset of its centre of mass.
J_E, J_AXIAL = sp.symbols("J_e J", positive=True)
MASS, OFFSET = sp.Symbol("m", positive=True), sp.Symbol("l", positive=True)

#: Table 2.2, variant 6 (η, ζ₁, ξ₂) with the book's names of the oscillation angles: δ₁, δ₂, then the spin φ.
OSCILLATION_ANGLES = RotationSequence((2, 3, 1), sp.symbols("delta_1 delta_2 varphi"))


#: Principal moments of the gimbals as in (4.4): outer J_2X, J_2Y, J_2Z; inner J_1X, J_1Y, J_1Z.
GIMBAL_INERTIAS = sp.symbols("J_2X J_2Y J_2Z J_1X J_1Y J_1Z", positive=True)


def symmetric_top(chain: RotationSequence, *, offset=0, vertical=None, up=True, pole_acceleration=None) -> BodySystem:
    """A symmetric body on the last frame, figure axis = the last rotation's axis (tasks 3.1, 3.2, 3.4, 3.5)."""
    mass = MASS if offset != 0 else 0
    body = symmetric_body("тіло", 3, chain.axes[2], J_E, J_AXIAL, mass, offset)
    return BodySystem(chain, [body], vertical=vertical, up=up, pole_acceleration=pole_acceleration)


def gimbal_gyroscope(chain: RotationSequence = GIMBAL) -> BodySystem:
    """Task 3.3: outer gimbal (frame 1), inner gimbal (frame 2), symmetric rotor (frame 3), balanced, base fixed.

    The gimbals' frames are their principal axes: J_2X … about x₂y₂z₂, J_1X … about x₁y₁z₁; the rotor's figure
    axis is the main axis z (the axis of the third rotation).
    """
    J2X, J2Y, J2Z, J1X, J1Y, J1Z = GIMBAL_INERTIAS
    return BodySystem(
        chain,
        [
            RigidBody("зовнішня рамка", 1, (J2X, J2Y, J2Z)),
            RigidBody("внутрішня рамка", 2, (J1X, J1Y, J1Z)),
            symmetric_body("ротор", 3, chain.axes[2], J_E, J_AXIAL),
        ],
    )


GIMBAL_MOMENTS = sp.symbols("N L R M_st")


def gimbal_loads() -> list:
    """The moments on the gimbal gyroscope as the formula sheet names them.

    N about the outer axis on the outer gimbal (from the base); L about the inner axis, a torque between the
    outer and the inner gimbal; R about the main axis, the motor's torque of the inner gimbal on the rotor (its
    reaction −R acts on the inner gimbal); M_st an external moment on the rotor about the main axis.
    """
    N, L, R, M_st = GIMBAL_MOMENTS
    return [
        Load("зовнішня рамка", (N, 0, 0), 1),
        Load("зовнішня рамка", (0, -L, 0), 1),
        Load("внутрішня рамка", (0, L, 0), 2),
        Load("внутрішня рамка", (0, 0, -R), 2),
        Load("ротор", (0, 0, R + M_st), 2),
    ]


# --- compiled models -----------------------------------------------------------------------------
def _momenta(system: BodySystem, kinetic) -> dict:
    """∂T/∂q̇ for every coordinate (the generalized momenta)."""
    return {q: kinetic.diff(q.diff(system.t)) for q in system.coordinates}


def _main_axis(system: BodySystem, axis: int) -> dict:
    """Projections on the fixed axes of the unit vector of the last frame's axis ``axis`` (the main axis)."""
    e = system.chain_t.dcm[:, axis - 1]
    return {f"e_{k}": e[i] for i, k in enumerate(("xi", "eta", "zeta"))}


def _rotor_check():
    return (
        "a symmetric rotor needs J ≤ 2·J_e (J = J_e1 + J_e2 − …: the triangle inequality of the principal moments)",
        lambda p: p["J"] <= 2 * p["J_e"] * (1 + 1e-12),
    )


@lru_cache(maxsize=None)
def balanced_gyroscope() -> CompiledSystem:
    """The balanced symmetric gyroscope (task 3.4), rotations α about ξ, β about η₁, spin γ about ζ₂ (the main axis).

    A constant moment ``M_y`` (default 0) acts about the inner Résal axis y₂ (the axis of β): its generalized
    forces are Q = (0, M_y, 0), i.e. it has the potential −M_y·β.  Invariants: ``energy`` = T − M_y·β, the
    proper angular momentum ``H`` = J(γ̇ + α̇ sin β) = ∂T/∂γ̇, and ``K_xi``, the angular momentum about the
    fixed axis ξ = ∂T/∂α̇ (M_y is perpendicular to ξ).  With M_y = 0, ``K_eta`` and ``K_zeta`` are conserved
    too (outputs, not listed as invariants).
    """
    eom, outputs = _balanced_gyroscope_equations()
    return compile_equations(
        eom,
        outputs=outputs,
        invariants=("energy", "H", "K_xi"),
        defaults={"M_y": 0.0},
        checks=(_rotor_check(),),
        name="balanced gyroscope",
    )


@disk_cached
def _balanced_gyroscope_equations():
    """The derivation behind :func:`balanced_gyroscope`: its equations of motion and outputs (kept on disk)."""
    system = symmetric_top(GIMBAL)
    M_y = sp.Symbol("M_y")
    loads = [Load("тіло", (0, M_y, 0), 2)]
    forces = generalized_forces(system, loads)
    alpha, beta, gamma = system.coordinates
    if [forces[q] for q in system.coordinates] != [0, M_y, 0]:
        raise InvariantError(f"the moment about y₂ should give Q = (0, M_y, 0), got {forces}")
    eom = lagrange_equations(LagrangeModel.from_system(system, forces))
    T = system.kinetic_energy()
    p = _momenta(system, T)
    K = system.angular_momentum(frame=0)
    return eom, {
        "energy": T - M_y * beta,
        "H": p[gamma],
        "K_xi": K[0],
        "K_eta": K[1],
        "K_zeta": K[2],
        **_main_axis(system, 3),
    }


@lru_cache(maxsize=None)
def gyropendulum(centre_below: bool = True, angles: str = "oscillation") -> CompiledSystem:
    """The heavy symmetric gyroscope on a fixed base (task 3.5): centre of mass at ``l`` along the figure axis.

    Parameters
    ----------
    centre_below : bool
        A gyropendulum (centre of mass below the support) or a top (above).
    angles : {"oscillation", "euler"}
        δ₁ about η, δ₂ about ζ₁, spin φ about ξ₂ (:data:`OSCILLATION_ANGLES`; the figure axis is the vertical ξ at
        δ = 0, no singularity there) — or Euler's ψ about the vertical ξ, ϑ about η₁, φ about ξ₂ (singular at ϑ = 0).

    Parameters of the equations: J, J_e (central), m, l, g.  Invariants: ``energy`` = T + Π, ``H`` = ∂T/∂φ̇
    (the momentum about the figure axis), ``K_vertical`` (about the fixed vertical ξ).
    """
    if angles not in ("oscillation", "euler"):
        raise ValueError(f"angles must be 'oscillation' or 'euler', got {angles!r}")
    eom, outputs = _gyropendulum_equations(bool(centre_below), angles)
    kind = "gyropendulum" if centre_below else "heavy top"
    return compile_equations(
        eom,
        outputs=outputs,
        invariants=("energy", "H", "K_vertical"),
        checks=(_rotor_check(),),
        name=f"{kind} ({angles} angles)",
    )


@disk_cached
def _gyropendulum_equations(centre_below: bool, angles: str):
    """The derivation behind :func:`gyropendulum`: its equations of motion and outputs (kept on disk)."""
    chain = OSCILLATION_ANGLES if angles == "oscillation" else EULER
    system = symmetric_top(chain, offset=OFFSET, vertical=1, up=not centre_below)
    eom = lagrange_equations(LagrangeModel.from_system(system, {q: 0 for q in system.coordinates}))
    T, Pi = system.kinetic_energy(), system.potential_energy()
    p = _momenta(system, T)
    K = system.angular_momentum(frame=0)
    return eom, {"energy": T + Pi, "H": p[system.coordinates[2]], "K_vertical": K[0], **_main_axis(system, 1)}


@lru_cache(maxsize=None)
def gimbal_model() -> CompiledSystem:
    """The gimbal gyroscope on a fixed base (task 3.6): α outer gimbal, β inner gimbal, γ rotor.

    Parameters: the gimbals' J_2X, J_1X, J_1Y, J_1Z, the rotor's J, J_e, and the moments N, L, R, M_st of
    :func:`~gyrolab.mechanics.lagrange.gimbal_loads` (default 0).  Invariants (all moments zero): ``energy`` = T,
    ``H`` = ∂T/∂γ̇ = J(γ̇ + α̇ sin β), ``K_outer`` = ∂T/∂α̇ (the angular momentum about the outer axis).
    """
    eom, outputs = _gimbal_equations()
    defaults = {"N": 0.0, "L": 0.0, "R": 0.0, "M_st": 0.0}
    return compile_equations(
        eom,
        outputs=outputs,
        invariants=("energy", "H", "K_outer"),
        defaults=defaults,
        checks=(_rotor_check(),),
        name="gimbal gyroscope",
    )


@disk_cached
def _gimbal_equations():
    """The derivation behind :func:`gimbal_model`: its equations of motion and outputs (kept on disk)."""
    system = gimbal_gyroscope()
    eom = lagrange_equations(LagrangeModel.from_system(system, loads=gimbal_loads()))
    T = system.kinetic_energy()
    p = _momenta(system, T)
    alpha, beta, gamma = system.coordinates
    return eom, {"energy": T, "H": p[gamma], "K_outer": p[alpha], **_main_axis(system, 3)}


@lru_cache(maxsize=None)
def pendulous_gyrocompass() -> CompiledSystem:
    """The pendulous gyrocompass by the precession law, nonlinear: H·(ė + Ω×e) = M (no nutation, no damping).

    Local axes E, N, Up; the main axis e = (cos β sin α, cos β cos α, sin β): α its azimuth from North (positive
    to the East), β the elevation of its north end.  The axes turn with
    Ω = (−V_N/R, ω cos φ + V_E/R, ω sin φ + V_E tg φ/R) — the planet's rotation and the base's motion over a sphere
    of radius R at a latitude φ held fixed.  The pendulum: the centre of mass is ``l`` below the support along
    the housing's axis perpendicular to e in the vertical plane of e, so gravity gives M = m l d × g.  The
    equations are the projections of H(ė + Ω×e) − M on ∂e/∂α (divided by cos β) and on ∂e/∂β.

    Parameters: H, m, g_pl, l, omega_pl, R_pl (positive), varphi, V_N, V_E (V default 0).
    """
    equations, coordinates, outputs = _gyrocompass_equations()
    return compile_equations(
        equations,
        coordinates,
        outputs=outputs,
        defaults={"V_N": 0.0, "V_E": 0.0},
        name="pendulous gyrocompass (precession equations)",
    )


@disk_cached
def _gyrocompass_equations():
    """The derivation behind :func:`pendulous_gyrocompass`: the two precession equations (kept on disk)."""
    t = sp.Symbol("t")
    alpha, beta = sp.Function("alpha")(t), sp.Function("beta")(t)
    H, m, g, l, w, R = sp.symbols("H m g_pl l omega_pl R_pl", positive=True)
    phi, V_N, V_E = sp.symbols("varphi V_N V_E", real=True)
    e = sp.Matrix([sp.cos(beta) * sp.sin(alpha), sp.cos(beta) * sp.cos(alpha), sp.sin(beta)])
    up = sp.Matrix([0, 0, 1])
    down_axis = -(up - sp.sin(beta) * e) / sp.cos(beta)  # the housing's "down", ⟂ e, in the vertical plane of e
    moment = cross(l * down_axis, -m * g * up)
    omega = sp.Matrix([-V_N / R, w * sp.cos(phi) + V_E / R, w * sp.sin(phi) + V_E * sp.tan(phi) / R])
    e_alpha, e_beta = e.diff(alpha), e.diff(beta)
    residual = H * (e_alpha * alpha.diff(t) + e_beta * beta.diff(t) + cross(omega, e)) - moment
    equations = sp.Matrix(
        [tidy(sp.expand((e_alpha.T * residual)[0] / sp.cos(beta))), tidy(sp.expand((e_beta.T * residual)[0]))]
    )
    return equations, (alpha, beta), {"e_east": e[0], "e_north": e[1], "e_up": e[2]}
