"""A strapdown attitude algorithm: the body's attitude composed from its gyros' angle increments (scipy's rotations).

A strapdown gyro gives, every step h, the increment Δθ = ∫ω dt of the body's angular velocity over the step. The
attitude is updated by the rotation vector φ of the step, R ← R·exp(φ): with one increment a step, φ = Δθ (exact
only while ω keeps its direction); with two, φ = Δθ₁ + Δθ₂ + (2/3)·Δθ₁ × Δθ₂, the classic two-sample coning
correction (Bortz's rotation vector equation to second order, the increments' cross product standing for the
non-commuting part of the rotation).

Examples
--------
>>> import numpy as np
>>> quarter = np.array([[0.0, 0.0, np.pi / 4]] * 2)  # two increments of 45° about z
>>> np.round(compose(quarter)[-1].as_rotvec(), 9).tolist()
[0.0, 0.0, 1.570796327]
>>> two_sample(np.array([[0.1, 0.0, 0.0]]), np.array([[0.0, 0.1, 0.0]])).round(6).tolist()
[[0.1, 0.1, 0.006667]]
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

__all__ = ["compose", "two_sample", "drift_rate"]


def _vectors(name: str, value) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if array.ndim != 2 or array.shape[1] != 3 or not np.all(np.isfinite(array)):
        raise ValueError(f"{name}: expected finite rotation vectors of shape (N, 3), got shape {array.shape}")
    return array


def compose(steps, start: Rotation | None = None) -> Rotation:
    """The attitudes after each step: R_k = start·exp(φ₁)·…·exp(φ_k) for the rotation vectors ``steps`` (N × 3)."""
    vectors = _vectors("steps", steps)
    attitude = Rotation.identity() if start is None else start
    out = []
    for step in Rotation.from_rotvec(vectors):
        attitude = attitude * step
        out.append(attitude)
    return Rotation.concatenate(out)


def two_sample(first, second) -> np.ndarray:
    """The rotation vectors of steps of two increments each: Δθ₁ + Δθ₂ + (2/3)·Δθ₁ × Δθ₂ (N × 3 each)."""
    a, b = _vectors("first", first), _vectors("second", second)
    if a.shape != b.shape:
        raise ValueError(f"first and second: {a.shape[0]} and {b.shape[0]} increments, expected as many")
    return a + b + 2.0 / 3.0 * np.cross(a, b)


def drift_rate(times, computed: Rotation, true: Rotation) -> np.ndarray:
    """The mean rate (per unit of ``times``) at which the computed attitude turns away from the true one, in body
    axes: the least-squares slope of the rotation vector of true⁻¹·computed over ``times``."""
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or len(t) != len(computed) or len(t) != len(true) or len(t) < 2:
        raise ValueError(f"times: expected one time per attitude (at least two), got {t.shape} for {len(computed)}")
    error = (true.inv() * computed).as_rotvec()
    return np.polyfit(t, error, 1)[0]
