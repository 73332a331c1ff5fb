"""The formulas of chapter 2 (practicum, sections 2.1.5–2.3.4) and its printed matrices (2.19), (2.20) of section 2.3.

(2.14) the angular momentum, (2.17) the gyroscopic moment, (2.16) the moment that holds the main axis fixed relative
to a rotating planet, (2.18) the nutation frequency, (2.19) and (2.21) the nutation amplitudes after an impact and
under a suddenly applied moment, (2.20) the forced precession, and the formulas of the starred tasks 2.14*–2.16*:
each a :class:`~gyrolab.core.formula.Formula`, listed in :data:`FORMULAS`.  The practicum's matrices (2.19) and
(2.20) for the Euler and Krylov angles are kept as printed: :func:`book_euler_matrix`, :func:`book_krylov_matrix`.

Examples
--------
>>> from gyrolab.core.units import Q_
>>> nutation_frequency.evaluate(H=Q_(2, "N*m*s"), J_e=Q_(0.01, "kg*m^2"))
<Quantity(200.0, 'radian / second')>
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.formula import Formula
from gyrolab.mechanics.rotations import EULER, KRYLOV

__all__ = [
    "FORMULAS",
    "spin_rate",
    "spin_momentum",
    "planet_rate",
    "nutation_frequency",
    "impulse_nutation_amplitude",
    "step_nutation_amplitude",
    "precession_rate",
    "book_euler_matrix",
    "book_krylov_matrix",
]

m, r, n, J, J_e, H, Omega, omega, theta_m, T, M, l, F, dt, U, phi, lam = sp.symbols(
    "m r n J J_e H Omega omega theta_m T M l F Delta_t U varphi lambda"
)

# --- 2.1.5–2.1.6 and 2.3.3–2.3.4 --------------------------------------------------------------------
# Domains: masses, lengths, moments of inertia, periods and the rotor's H are positive (the formulas give magnitudes,
# and divide by l, T, J_e, H); amplitudes, the gyroscopic moment and the impact are magnitudes (≥ 0); a spin rate
# and a moment M of (2.20) may have either sign.
_POS = "positive"
_NONNEG = "nonnegative"
rotor_inertia = Formula(
    "J",
    m * r**2,
    "kg*m^2",
    description_uk="момент інерції ротора через радіус інерції",
    section="1.3.2",
    domain=(("m", _POS), ("r", _POS)),
)
spin_rate = Formula("Omega", n, "rad/s", description_uk="кутова швидкість власного обертання ротора")
spin_momentum = Formula("H", J * Omega, "N*m*s", "2.14", "власний кінетичний момент", (("J", _POS),), section="2.1.5")
harmonic_rate_max = Formula(
    "omega",
    2 * sp.pi * theta_m / T,
    "rad/s",
    description_uk=r"найбільша кутова швидкість хитавиці $\vartheta = \vartheta_m\sin(2\pi t/T)$",
    domain=(("theta_m", _NONNEG), ("T", _POS)),
)
turning_rate = Formula(
    "omega", 2 * sp.pi / T, "rad/s", description_uk="кутова швидкість циркуляції", domain=(("T", _POS),)
)
gyroscopic_moment = Formula(
    "M_gyr",
    H * omega,
    "N*m",
    "2.17",
    r"гіроскопічний момент $|\mathbf{H}\times\boldsymbol{\omega}|$, $\mathbf{H}\perp\boldsymbol{\omega}$",
    (("H", _POS), ("omega", _NONNEG)),
    section="2.1.5",
)
M_gyr = sp.Symbol("M_gyr")
bearing_force = Formula(
    "F",
    M_gyr / l,
    "N",
    description_uk="додаткова сила в кожному підшипнику — пара сил на плечі l",
    section="2.3.3",
    domain=(("M_gyr", _NONNEG), ("l", _POS)),
)
T_rot = sp.Symbol("T_rot")  # a planet's rotation period, its sidereal day, as in task 1.1
planet_rate = Formula(
    "U",
    2 * sp.pi / T_rot,
    "rad/s",
    description_uk="кутова швидкість власного обертання планети",
    domain=(("T_rot", _POS),),
)
horizontal_holding_moment = Formula(
    "M",
    H * U * sp.sin(phi),
    "N*m",
    "2.16",
    r"момент, що утримує горизонтальний $\mathbf{H}$ уздовж меридіана, $|\mathbf{U}\times\mathbf{H}|$",
    (("H", _POS), ("U", _POS), ("varphi", "latitude")),
    section="2.1.5",
)
vertical_holding_moment = Formula(
    "M",
    H * U * sp.cos(phi),
    "N*m",
    "2.16",
    r"момент, що утримує вертикальний $\mathbf{H}$, $|\mathbf{U}\times\mathbf{H}|$",
    (("H", _POS), ("U", _POS), ("varphi", "latitude")),
    section="2.1.5",
)
nutation_frequency = Formula(
    "lambda", H / J_e, "rad/s", "2.18", "кутова частота нутації", (("H", _POS), ("J_e", _POS)), section="2.1.6"
)
nutation_frequency_hz = Formula(
    "f",
    lam / (2 * sp.pi),
    "Hz",
    "2.18",
    r"частота нутації в герцах, $f = \lambda/2\pi$",
    (("lambda", _NONNEG),),
    section="2.1.6",
)
impulse_moment = Formula(
    "M_e_dt",
    F * l * dt,
    "N*m*s",
    description_uk="ударний імпульс моменту сил",
    section="2.3.4",
    domain=(("F", _NONNEG), ("l", _POS), ("Delta_t", _POS)),
)
M_e_dt = sp.Symbol("M_e_dt")
impulse_nutation_amplitude = Formula(
    "theta_m",
    M_e_dt / H,
    "arcsec",
    "2.19",
    "амплітуда нутації після удару",
    (("M_e_dt", _NONNEG), ("H", _POS)),
    section="2.1.6",
)
precession_rate = Formula(
    "omega_pr", M / H, "deg/h", "2.20", "кутова швидкість вимушеної прецесії", (("H", _POS),), section="2.1.6"
)
step_nutation_amplitude = Formula(
    "theta_m",
    M * J_e / H**2,
    "arcsec",
    "2.21",
    "амплітуда нутації після раптово прикладеного моменту",
    (("M", _NONNEG), ("J_e", _POS), ("H", _POS)),
    section="2.1.6",
)

# --- the starred tasks 2.14*–2.16* ------------------------------------------------------------------
T_pr, eps, J_ax, J_eq, T_day, T_sun, T_moon, inc = sp.symbols("T_pr epsilon J_ax J_eq T_day T_sun T_moon i")
precession_rate_from_period = Formula(
    "omega_pr", 2 * sp.pi / T_pr, "rad/s", "2.16", "кутова швидкість прецесії", (("T_pr", _POS),), section="2.1.5"
)
earth_spin_momentum = Formula(
    "H",
    J_ax * 2 * sp.pi / T_day,
    "N*m*s",
    "2.14",
    "власний кінетичний момент Землі",
    (("J_ax", _POS), ("T_day", _POS)),
    section="2.1.5",
)
omega_pr_sym = sp.Symbol("omega_pr")
precession_moment = Formula(
    "M",
    omega_pr_sym * H * sp.sin(eps),
    "N*m",
    "2.16",
    r"момент сил, що спричиняє прецесію, $|\boldsymbol\omega_{\text{pr}}\times\mathbf H|$",
    (("omega_pr", _NONNEG), ("H", _POS), ("epsilon", "axis_angle")),
    section="2.1.5",
)
node_regression_period = Formula(
    "T_node",
    sp.Rational(4, 3) * T_sun**2 / (T_moon * sp.cos(inc)),
    "year",
    description_uk="період регресії вузлів місячної орбіти",
    section="2.2.4",
    task="2.15*",
    domain=(("T_sun", _POS), ("T_moon", _POS), ("i", "acute")),
)
free_nutation_period = Formula(
    "T_nut",
    T_day * J_eq / (J_ax - J_eq),
    "day",
    description_uk="період вільної нутації відносно тіла Землі",
    section="2.2.4",
    task="2.16*",
    domain=(("T_day", _POS), ("J_ax", _POS), ("J_eq", _POS), (J_ax - J_eq, _POS)),  # an oblate body
)


H_dyn = sp.Symbol("H_dyn")
euler_period_from_flattening = Formula(
    "T_Euler",
    T_day * (1 - H_dyn) / H_dyn,
    "day",
    description_uk=r"той самий період за спостережуваним динамічним стисненням $e = (J - J_e)/J$",
    section="2.2.4",
    task="2.16*",
    domain=(("T_day", _POS), ("H_dyn", _POS), (1 - H_dyn, _POS)),  # 0 < (J − J_e)/J < 1
)


def book_krylov_matrix() -> sp.Matrix:
    """The practicum's matrix (2.20) for the Krylov angles, transcribed as printed."""
    psi, th, ph = KRYLOV.angles
    s, c = sp.sin, sp.cos
    return sp.Matrix(
        [
            [c(th) * c(ph), c(th) * s(ph), s(th)],
            [-c(psi) * s(ph) + s(psi) * c(ph) * s(th), c(psi) * c(ph) + s(psi) * s(ph) * s(th), -s(psi) * c(th)],
            [-s(psi) * s(ph) - c(psi) * c(ph) * s(th), s(psi) * c(ph) - c(psi) * s(ph) * s(th), c(psi) * c(th)],
        ]
    )


def book_euler_matrix() -> sp.Matrix:
    """The practicum's matrix (2.19) for the Euler angles, transcribed as printed."""
    psi, th, ph = EULER.angles
    s, c = sp.sin, sp.cos
    return sp.Matrix(
        [
            [c(th), s(th) * s(ph), s(th) * c(ph)],
            [s(psi) * s(th), c(psi) * c(ph) - s(psi) * s(ph) * c(th), -c(psi) * s(ph) - s(psi) * c(ph) * c(th)],
            [-c(psi) * s(th), s(psi) * c(ph) + c(psi) * s(ph) * c(th), -s(psi) * s(ph) + c(psi) * c(ph) * c(th)],
        ]
    )


#: Every formula of the chapter, in the book's order.
FORMULAS = (
    rotor_inertia,
    spin_rate,
    spin_momentum,
    harmonic_rate_max,
    turning_rate,
    gyroscopic_moment,
    bearing_force,
    planet_rate,
    horizontal_holding_moment,
    vertical_holding_moment,
    nutation_frequency,
    nutation_frequency_hz,
    impulse_moment,
    impulse_nutation_amplitude,
    precession_rate,
    step_nutation_amplitude,
    precession_rate_from_period,
    earth_spin_momentum,
    precession_moment,
    node_regression_period,
    free_nutation_period,
    euler_period_from_flattening,
)
