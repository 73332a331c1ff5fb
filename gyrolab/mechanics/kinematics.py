"""Velocity and acceleration of a point that moves in a rotating body, by two independent methods.

1. The rule of differentiating a vector given in a moving frame (practicum (2.11)/(2.12)):
   v = d̃r/dt + ω × r, w = d̃v/dt + ω × v, split into the relative, transport and Coriolis parts;
2. brute force: a fixed frame that coincides with the body frame at t = 0, the point's fixed-frame
   coordinates R_S = A(t)·R_P, differentiated twice and projected back on the body axes.

The body turns at the constant rate ``omega`` about one of its axes; positions are sympy columns in the
symbol ``t`` (time).

Examples
--------
>>> r = sp.Matrix([t**2, 0, 0])
>>> by_differentiation_rule(r, "y")["velocity"].T
Matrix([[2*t, 0, -omega*t**2]])
>>> by_fixed_frame(r, "y")["velocity"].applyfunc(sp.trigsimp).T
Matrix([[2*t, 0, -omega*t**2]])
"""

from __future__ import annotations

import sympy as sp

from gyrolab.mechanics.rotations import elementary_dcm, parse_axis

__all__ = ["t", "omega", "by_differentiation_rule", "by_fixed_frame"]

#: Time, and the body's constant angular rate about its axis.
t, omega = sp.symbols("t omega")


def _omega_vector(axis) -> sp.Matrix:
    w = sp.zeros(3, 1)
    w[parse_axis(axis) - 1] = omega
    return w


def by_differentiation_rule(r: sp.Matrix, axis) -> dict:
    """Method 1: (2.11) applied to r and then to v; returns every part separately."""
    w = _omega_vector(axis)
    r_dot, r_ddot = r.diff(t), r.diff(t, 2)
    parts = {
        "v_rel": r_dot,
        "v_tr": w.cross(r),
        "w_rel": r_ddot,
        "w_tr": w.cross(w.cross(r)),
        "w_cor": 2 * w.cross(r_dot),
    }
    velocity = parts["v_rel"] + parts["v_tr"]
    acceleration = velocity.diff(t) + w.cross(velocity)
    return {"velocity": velocity.applyfunc(sp.expand), "acceleration": acceleration.applyfunc(sp.expand), **parts}


def by_fixed_frame(r: sp.Matrix, axis) -> dict:
    """Method 2: R_S = A(t) R_P with A(t) the rotation by ωt about ``axis``; differentiate, project back."""
    A = elementary_dcm(parse_axis(axis), omega * t)
    R_S = A * r
    return {
        "velocity": (A.T * R_S.diff(t)).applyfunc(sp.expand),
        "acceleration": (A.T * R_S.diff(t, 2)).applyfunc(sp.expand),
    }
