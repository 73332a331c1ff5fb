"""Main dynamic quantities of a rigid body, numerically: momentum, angular momentum, inertia, kinetic energy.

Momentum (1.1)–(1.2), angular momentum about two poles (1.3)–(1.4), the
inertia matrix (1.6)–(1.9) with ``K = I·Ω`` and the kinetic energy (1.10).
Functions take numpy arrays in SI units; a rigid body is modelled as a set of
point masses, which is enough to check every formula of the section against
its definition (a sum over the points).

Examples
--------
>>> import numpy as np
>>> body = PointMasses(masses=[1.0, 1.0], positions=[[1, 0, 0], [-1, 0, 0]])
>>> body.inertia_matrix()
array([[0., 0., 0.],
       [0., 2., 0.],
       [0., 0., 2.]])
>>> omega = np.array([0.0, 0.0, 3.0])
>>> rotational_angular_momentum(body.inertia_matrix(), omega)
array([0., 0., 6.])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "PointMasses",
    "center_of_mass_velocity",
    "momentum",
    "angular_momentum_about",
    "angular_momentum_about_pole",
    "rotational_angular_momentum",
    "kinetic_energy",
    "compare_with_definitions",
]


def _vec(x, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.shape != (3,):
        raise ValueError(f"{name} must be a 3-vector, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a}")
    return a


def _positive(x, name: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float, np.floating, np.integer)):
        raise TypeError(f"{name} must be a number, got {type(x).__name__} {x!r}")
    if not x > 0:
        raise ValueError(f"{name} must be positive, got {x!r}")
    return float(x)


@dataclass(frozen=True)
class PointMasses:
    """A rigid body as point masses fixed in the body frame (positions relative to the pole O)."""

    masses: np.ndarray
    positions: np.ndarray

    def __post_init__(self):
        m = np.asarray(self.masses, dtype=float)
        r = np.asarray(self.positions, dtype=float)
        if m.ndim != 1 or m.size == 0:
            raise ValueError(f"masses must be a non-empty 1-D array, got shape {m.shape}")
        if np.any(~(m > 0)):
            raise ValueError(f"every mass must be positive, got {m.tolist()}")
        if r.shape != (m.size, 3):
            raise ValueError(f"positions must have shape ({m.size}, 3), got {r.shape}")
        object.__setattr__(self, "masses", m)
        object.__setattr__(self, "positions", r)

    @property
    def mass(self) -> float:
        return float(self.masses.sum())

    @property
    def center_of_mass(self) -> np.ndarray:
        """ρ_C, the centre of mass relative to the pole."""
        return self.masses @ self.positions / self.mass

    def inertia_matrix(self) -> np.ndarray:
        """I_OP of (1.9): axial moments (1.6) on the diagonal, products of inertia (1.7) off it.

        The book's products of inertia carry the minus sign: J_xy = −∫xy dm.
        """
        r, m = self.positions, self.masses
        r2 = np.einsum("ij,ij->i", r, r)
        return np.einsum("i,ijk->jk", m, r2[:, None, None] * np.eye(3) - r[:, :, None] * r[:, None, :])

    def point_velocities(self, v_pole, omega) -> np.ndarray:
        """v = v_O + ω × ρ of every point (1.2)."""
        return _vec(v_pole, "v_pole") + np.cross(_vec(omega, "omega"), self.positions)


def center_of_mass_velocity(v_pole, omega, rho_c) -> np.ndarray:
    """v_C = v_O + ω × ρ_C, eq. (1.2)."""
    return _vec(v_pole, "v_pole") + np.cross(_vec(omega, "omega"), _vec(rho_c, "rho_c"))


def momentum(mass: float, v_pole, omega, rho_c) -> np.ndarray:
    """Q = m v_C = m (v_O + ω × ρ_C), eq. (1.1)–(1.2)."""
    return _positive(mass, "mass") * center_of_mass_velocity(v_pole, omega, rho_c)


def rotational_angular_momentum(inertia, omega) -> np.ndarray:
    """K_O^ω = I_OP Ω_P, eq. (1.8)."""
    inertia = np.asarray(inertia, dtype=float)
    if inertia.shape != (3, 3) or not np.allclose(inertia, inertia.T):
        raise ValueError(f"inertia must be a symmetric 3×3 matrix, got {inertia.tolist()}")
    return inertia @ _vec(omega, "omega")


def angular_momentum_about_pole(mass: float, rho_c, v_pole, inertia, omega) -> np.ndarray:
    """K_O = m ρ_C × v_O + K_O^ω, eq. (1.4): translational plus rotational part."""
    return _positive(mass, "mass") * np.cross(
        _vec(rho_c, "rho_c"), _vec(v_pole, "v_pole")
    ) + rotational_angular_momentum(inertia, omega)


def angular_momentum_about(r_pole, Q, K_pole) -> np.ndarray:
    """K_S = r_O × Q + K_O, eq. (1.3): the angular momentum about another point S."""
    return np.cross(_vec(r_pole, "r_pole"), _vec(Q, "Q")) + _vec(K_pole, "K_pole")


def kinetic_energy(v_pole, Q, omega, K_pole) -> float:
    """T = ½ (v_O·Q + ω·K_O), eq. (1.10)."""
    return 0.5 * (_vec(v_pole, "v_pole") @ _vec(Q, "Q") + _vec(omega, "omega") @ _vec(K_pole, "K_pole"))


# --- symbolic derivations of section 1.1 ------------------------------------------------------


def compare_with_definitions(body: PointMasses, v_pole, omega, r_pole) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Each formula of section 1.1 beside the sum over the body's points that defines the quantity.

    Returns ``(name, by formula, by definition)`` triples for Q (1.1), K_O (1.4), K_S (1.3) and T (1.10).

    Examples
    --------
    >>> body = PointMasses([1.0, 2.0], [[0, 0, 1], [1, 0, 0]])
    >>> rows = compare_with_definitions(body, [1, 0, 0], [0, 0, 2], [0, 3, 0])
    >>> all(np.allclose(a, b) for _, a, b in rows)
    True
    """
    v_pole, omega, r_pole = _vec(v_pole, "v_pole"), _vec(omega, "omega"), _vec(r_pole, "r_pole")
    v = body.point_velocities(v_pole, omega)
    m, rho = body.masses, body.positions
    Q = momentum(body.mass, v_pole, omega, body.center_of_mass)
    K_O = angular_momentum_about_pole(body.mass, body.center_of_mass, v_pole, body.inertia_matrix(), omega)
    K_S = angular_momentum_about(r_pole, Q, K_O)
    T = kinetic_energy(v_pole, Q, omega, K_O)
    return [
        ("Q (1.1)", Q, m @ v),
        ("K_O (1.4)", K_O, np.sum(m[:, None] * np.cross(rho, v), axis=0)),
        ("K_S (1.3)", K_S, np.sum(m[:, None] * np.cross(r_pole + rho, v), axis=0)),
        ("T (1.10)", np.array([T]), np.array([0.5 * np.sum(m * np.einsum("ij,ij->i", v, v))])),
    ]
