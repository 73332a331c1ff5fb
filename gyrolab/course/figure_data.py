"""What the book's figures plot, computed from the course's formulas and tables: arrays, no drawing.

Each ``<what>_data`` function here gives the numbers of one figure; :mod:`gyrolab.present` draws them with
``draw_<what>(ax, data)`` (the rule is CONTRIBUTING's «Figures»).  Values are plain floats (NumPy arrays) in the
units the figure shows, named in each docstring.

Examples
--------
>>> alpha, beta = nutation_apex_data(0.0, 50.0, theta_impulse=1e-4, periods=1.0)
>>> len(alpha), round(float(beta.max()), 3)  # the circle's diameter: 2ϑₘ = 2·10⁻⁴ rad, in arcseconds
(600, 41.253)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from gyrolab.core.units import Q_
from gyrolab.course.chapter1.formulas import low_orbit_period, low_orbit_period_from_density
from gyrolab.course.chapter1.tasks import rolling_data, solve_rolling
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4.derivations import derive_gimbal_impacts, exact_gyropendulum_frequencies
from gyrolab.course.chapter4.tasks import planet_angular_rate
from gyrolab.course.planets import Planet, all_planets, get_planet, gravitational_constant
from gyrolab.mechanics.rotations import RotationSequence

__all__ = [
    "DensityData",
    "low_orbit_period_data",
    "schuler_period_data",
    "rolling_energy_data",
    "nutation_apex_data",
    "rotation_frames_data",
    "GyropendulumData",
    "gyropendulum_frequencies_data",
    "compass_velocity_error_data",
    "gimbal_impact_data",
]

#: Arcseconds in a radian.
ARCSEC = 180 / np.pi * 3600


@dataclass(frozen=True)
class DensityData:
    """A period of every planet against its mean density: the planets' points and the laws' curves over ``grid``.

    ``rho``, ``grid`` in kg/m³, ``period`` and each curve of ``laws`` in minutes.
    """

    planets: tuple[Planet, ...]
    rho: np.ndarray
    period: np.ndarray
    grid: np.ndarray
    laws: tuple[np.ndarray, ...]


def low_orbit_period_data(source: str = "practicum") -> DensityData:
    """Task 1.1's low-orbit period 2π√(R/g) of every planet of table ``source``, and the law √(3π/(γρ)).

    >>> data = low_orbit_period_data()
    >>> len(data.planets) == len(data.rho) == len(data.period), len(data.grid), len(data.laws)
    (True, 100, 1)
    """
    planets = tuple(all_planets(source))
    gamma = gravitational_constant()
    rho = np.array([p.mean_density.to("kg/m^3").magnitude for p in planets])
    period = np.array([low_orbit_period.evaluate(R=p.radius, g=p.gravity).to("min").magnitude for p in planets])
    grid = np.geomspace(rho.min() * 0.8, rho.max() * 1.2, 100)
    law = low_orbit_period_from_density.evaluate(rho=Q_(grid, "kg/m^3"), gamma=gamma).to("min").magnitude
    return DensityData(planets, rho, period, grid, (law,))


def schuler_period_data() -> DensityData:
    """The Schuler period 2π/ω_Sh of every planet from its g and R (4.21), and from its density: corrected, then as
    printed in (4.21).

    >>> [len(law) for law in schuler_period_data().laws]
    [60, 60]
    """
    planets = tuple(all_planets())
    gamma = gravitational_constant()
    rho = np.array([p.mean_density.to("kg/m^3").magnitude for p in planets])
    period = np.array(
        [
            (2 * math.pi / S.schuler_frequency.evaluate(g_pl=p.gravity, R_pl=p.radius)).to("min").magnitude
            for p in planets
        ]
    )
    grid = np.geomspace(rho.min() * 0.8, rho.max() * 1.2, 60)
    laws = []
    for formula in (S.schuler_frequency_from_density, S.schuler_frequency_from_density_printed):
        w = formula.evaluate(gamma=gamma, rho_pl=Q_(grid, "kg/m^3")).to("rad/s").magnitude
        laws.append(2 * math.pi / w / 60)
    return DensityData(planets, rho, period, grid, tuple(laws))


def rolling_energy_data(speed=Q_(1, "m/s")) -> tuple[list[str], list[float], list[float]]:
    """Tasks 1.3–1.5: each body's task number, and the shares of translation and rotation in its kinetic energy.

    >>> tasks, translation, rotation = rolling_energy_data()
    >>> tasks, [round(t + r, 12) for t, r in zip(translation, rotation)]
    (['1.3', '1.4', '1.5'], [1.0, 1.0, 1.0])
    """
    tasks, translation, rotation = [], [], []
    for task_id in ("1.3", "1.4", "1.5"):
        data = rolling_data(task_id)
        data["speed"] = speed
        s = solve_rolling(task_id, **data)
        total = s.results["T"].to("J").magnitude
        tasks.append(f"{task_id}")
        translation.append(s.results["T_1"].to("J").magnitude / total)
        rotation.append(s.results["T_2"].to("J").magnitude / total)
    return tasks, translation, rotation


def nutation_apex_data(
    omega_pr: float, lam: float, theta_impulse: float = 0.0, periods: float = 3.0
) -> tuple[np.ndarray, np.ndarray]:
    """The apex of the main axis by the approximate theory (2.18)–(2.21): its angles α, β in arcseconds.

    A step moment gives the cycloid α = ω_pr(t − sin λt/λ), β = ω_pr(1 − cos λt)/λ; an impulse (``theta_impulse`` =
    ϑ_m of (2.19)) gives a circle of that radius about the new angular momentum.  One or the other: each is drawn in
    the axes of its own figure of the book, and those two pairs of axes are mirror images, so a sum of the two would
    circle the wrong way for one of them.  ``omega_pr``, ``lam`` in rad/s, ``theta_impulse`` in rad.
    """
    if lam <= 0:
        raise ValueError(f"nutation frequency must be positive, got {lam!r}")
    if omega_pr != 0 and theta_impulse != 0:
        raise ValueError(
            f"the apex is a step moment's (omega_pr={omega_pr!r}) or an impulse's "
            f"(theta_impulse={theta_impulse!r}), not both: their axes are mirror images"
        )
    t = np.linspace(0, periods * 2 * np.pi / lam, 600)
    alpha = omega_pr * (t - np.sin(lam * t) / lam) + theta_impulse * np.sin(lam * t)  # one term is zero
    beta = omega_pr * (1 - np.cos(lam * t)) / lam + theta_impulse * (1 - np.cos(lam * t))
    return alpha * ARCSEC, beta * ARCSEC


def rotation_frames_data(sequence: RotationSequence, angles_deg) -> list[np.ndarray]:
    """The four frames S, T, K, P of a rotation sequence turned by ``angles_deg``: each frame's axes as the columns of
    its matrix on the axes of S.

    >>> from gyrolab.mechanics.rotations import EULER
    >>> [frame.shape for frame in rotation_frames_data(EULER, (35.0, 25.0, 30.0))]
    [(3, 3), (3, 3), (3, 3), (3, 3)]
    """
    numeric = RotationSequence(sequence.axes, tuple(sp.Float(v) for v in np.radians(angles_deg)))
    return [np.eye(3)] + [np.array(numeric.dcm_between(0, k), dtype=float) for k in (1, 2, 3)]


@dataclass(frozen=True)
class GyropendulumData:
    """Both frequencies of a gyropendulum against the spin rate ``n`` (rev/min): ``exact`` and by (4.2)/(4.3)
    (``approx``), rad/s; ``n_cross``, the rate where H² = J′ₑ·mgl."""

    n: np.ndarray
    exact: list
    approx: list
    n_cross: float


def gyropendulum_frequencies_data(J, J_e, m, l, g_pl) -> GyropendulumData:
    """Task 4.1's gyropendulum across spin rates from 1/30 to 3000 times the crossing rate (quantities in any units).

    The approximations cross where H² = J′ₑ·mgl; near and below it they fail, while the exact frequencies stay apart
    (their product is always mgl/J′ₑ).
    """
    J_ep = S.suspension_inertia.evaluate(J_e=J_e, m=m, l=l)
    mgl = (m * g_pl * l).to("N*m")
    H_cross = np.sqrt((J_ep * mgl).to("(N*m*s)^2").magnitude)
    n_cross = Q_(H_cross, "N*m*s") / J
    n_grid = np.geomspace(n_cross.to("rpm").magnitude / 30, n_cross.to("rpm").magnitude * 3000, 120) * Q_(1, "rpm")
    H = (J * n_grid).to("N*m*s")
    values = {"H": H, S.J_ep.name: J_ep, "m": m, "g_pl": g_pl, "l": l}
    exact = [
        f.evaluate(**{s.name: values[s.name] for s in f.parameters}).to("rad/s").magnitude
        for f in exact_gyropendulum_frequencies()
    ]
    approx = [
        S.gyropendulum_slow_frequency.evaluate(m=m, g_pl=g_pl, l=l, H=H).to("rad/s").magnitude,
        S.gyropendulum_fast_frequency.evaluate(H=H, **{S.J_ep.name: J_ep}).to("rad/s").magnitude,
    ]
    return GyropendulumData(n_grid.to("rpm").magnitude, exact, approx, n_cross.to("rpm").magnitude)


def compass_velocity_error_data(planet_id: str = "earth", speeds_kmh=(10, 20, 40, 60)) -> tuple[np.ndarray, dict]:
    """The gyrocompass's velocity error (4.16), |β*| in degrees, against latitude (0–85°) for northward speeds
    (km/h): the latitudes, and each speed's errors.

    >>> latitude, errors = compass_velocity_error_data()
    >>> len(latitude), list(errors), bool(errors[60][0] > errors[10][0] > 0)
    (171, [10, 20, 40, 60], True)
    """
    planet = get_planet(planet_id)
    latitude = np.linspace(0, 85, 171)
    errors = {}
    for v in speeds_kmh:
        beta = (
            S.compass_velocity_error.evaluate(
                V_N=Q_(v, "km/h"),
                R_pl=planet.radius,
                omega_pl=planet_angular_rate(planet),
                varphi_g=Q_(latitude, "deg"),
            )
            .to("deg")
            .magnitude
        )
        errors[v] = -beta
    return latitude, errors


def gimbal_impact_data(A: float = 3.0, J3: float = 1.0) -> dict:
    """Task 4.20*: the apex (α, β) in units of S/H over one nutation period after the same impulse about the outer and
    about the inner axis (:func:`~gyrolab.course.chapter4.derivations.derive_gimbal_impacts`); ``A`` and ``J3``, the
    moments of inertia about the outer and the inner axis (any unit: only their ratio matters).

    >>> traces = gimbal_impact_data()
    >>> list(traces), [len(a) for a, _ in traces.values()]
    (['outer', 'inner'], [200, 200])
    """
    _, motions = derive_gimbal_impacts()
    t = sp.Symbol("t", nonnegative=True)
    As, J3s, Hs, Ss = sp.symbols("A J_3 H S", positive=True)
    values = {As: A, J3s: J3, Hs: 1.0, Ss: 1.0}
    period = 2 * math.pi * math.sqrt(A * J3)
    times = np.linspace(0, period, 200)
    traces = {}
    for axis in ("outer", "inner"):
        alpha, beta = (sp.lambdify(t, q.subs(values), "numpy")(times) for q in motions[axis])
        traces[axis] = (alpha * np.ones_like(times), beta * np.ones_like(times))
    return traces
