"""The formulas of the practicum's section 4.1: natural frequencies and motion parameters of
gyroscopic sensing elements.

Each relation (4.1)–(4.22) is one :class:`~gyrolab.core.formula.Formula`: its unit is
checked when it is evaluated, its ``domain`` rejects values it cannot take (a
latitude beyond a pole, a zero angular momentum it divides by, a negative mass,
length, stiffness or moment of inertia, a negative value under a root), and its
``condition_uk`` says when the approximation holds.  :data:`FORMULAS` lists them
all in the book's order; ``tests/test_sensing.py`` checks the dimension of every
one and their limit cases.

Where the printed formula is wrong, the printed form is kept beside the correct
one (``*_printed``) and the text erratum is proved by :mod:`gyrolab.course.chapter4.errata`.

Examples
--------
>>> from gyrolab.core.units import Q_
>>> gyropendulum_slow_frequency.evaluate(
...     m=Q_(0.5, "kg"), g_pl=Q_(9.8062, "m/s^2"), l=Q_(2, "cm"), H=Q_(1.5708, "N*m*s")
... )
<Quantity(0.06242806..., 'radian / second')>
>>> compass_velocity_error.evaluate(
...     V_N=Q_(60, "km/h"), R_pl=Q_(6378, "km"), omega_pl=Q_(7.292e-5, "rad/s"), varphi_g=Q_(95, "deg")
... )
Traceback (most recent call last):
...
ValueError: formula beta^* (4.16): varphi_g = 95 deg is not allowed; it needs a latitude strictly between −90° and 90°
(the formula divides by cos φ, which is 0 at a pole)
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.formula import Formula
from gyrolab.course.chapter2.formulas import nutation_frequency, spin_momentum, spin_rate

__all__ = ["FORMULAS", "MOTION_PARAMETERS"]

H, J, J_e, m, g_pl, l, c, u, M, K, h, omega = sp.symbols("H J J_e m g_pl l c u M K h omega")
J_ep, beta_s, A, J_1, J_2, J_3 = sp.symbols("{J'_e} beta^* A J_1 J_2 J_3")  # braces: J'_e² must typeset
J_2X, J_1X, J_1Y, J_1Z = sp.symbols("J_2X J_1X J_1Y J_1Z")
eps, omega_pl, varphi, varphi_g, R_pl, rho_pl, gamma = sp.symbols(
    "varepsilon omega_pl varphi varphi_g R_pl rho_pl gamma"
)
a, Omega, c_X, c_Z, x_m, z_m, n_Xm, n_Zm, g, w_Xm = sp.symbols("a Omega c_X c_Z x_m z_m n_Xm n_Zm g w_Xm")
u_m, omega_g, Phi_0, k, V_N, V_E, varphi_Em, varphi_Nm, n_m, varphi_m = sp.symbols(
    "u_m omega_g Phi_0 k V_N V_E varphi_Em varphi_Nm n_m varphi_m"
)
#: (4.14)/(4.15) use ε for the correction's rate k/H, (4.5) and (4.10) for an angle: two symbols here.
eps_k = sp.Symbol("varepsilon_k")

_H_POSITIVE = (("H", "positive"),)
_AT_LATITUDE = (("varphi_g", "off_pole"),)


def _positive(*names) -> tuple:
    return tuple((name, "positive") for name in names)


def _nonnegative(*names) -> tuple:
    return tuple((name, "nonnegative") for name in names)


# --- 4.1.1 natural frequencies ---------------------------------------------------------------------
suspension_inertia = Formula(
    J_ep.name,
    J_e + m * l**2,
    "kg*m^2",
    "4.3",
    "екваторіальний момент інерції відносно точки підвісу (теорема Штейнера)",
    _positive("J_e", "m"),
    section="4.1.1",
)
gyropendulum_slow_frequency = Formula(
    "omega_1",
    m * g_pl * l / H,
    "rad/s",
    "4.2",
    "менша (прецесійна) частота гіромаятника",
    (*_H_POSITIVE, *_positive("m", "g_pl", "l")),
    r"наближення для швидкого гіроскопа, $H^2 \gg 4J'_e m g l$",
    section="4.1.1",
)
gyropendulum_fast_frequency = Formula(
    "omega_2",
    H / J_ep,
    "rad/s",
    "4.3",
    "більша (нутаційна) частота гіромаятника",
    ((J_ep.name, "positive"), *_H_POSITIVE),
    r"наближення для швидкого гіроскопа, $H^2 \gg 4J'_e m g l$",
    section="4.1.1",
)
# the frames' own moments of inertia may be zero (massless frames, the erratum T-4.4-J2), the rotor's may not
gimbal_J1 = Formula(
    "J_1",
    J_2X + J_1Z,
    "kg*m^2",
    "4.4",
    r"стала частина моменту інерції навколо зовнішньої осі",
    _nonnegative("J_2X", "J_1Z"),
    section="4.1.1",
)
gimbal_J2 = Formula(
    "J_2",
    J_1X + J_e - J_1Z,
    "kg*m^2",
    "4.4",
    r"частина, що множиться на $\cos^2\beta$ (з кінетичної енергії; надруковано інакше — див. сторінку помилок)",
    (*_nonnegative("J_1X", "J_1Z"), *_positive("J_e")),
    section="4.1.1",
    note="виправлено",
)
gimbal_J2_printed = Formula(
    "J_2",
    J_1X + J_1Y - J_e,
    "kg*m^2",
    "4.4",
    "як надруковано в (4.4)",
    (*_nonnegative("J_1X", "J_1Y"), *_positive("J_e")),
    section="4.1.1",
    note="як надруковано",
)
gimbal_J3 = Formula(
    "J_3",
    J_1Y + J_e,
    "kg*m^2",
    "4.4",
    "момент інерції навколо внутрішньої осі",
    (*_nonnegative("J_1Y"), *_positive("J_e")),
    section="4.1.1",
)
gimbal_A = Formula(
    "A",
    J_1 + J_2 * sp.cos(beta_s) ** 2,
    "kg*m^2",
    "4.4",
    "момент інерції навколо зовнішньої осі за кута β*",
    _nonnegative("J_1"),
    section="4.1.1",
)
gimbal_nutation_frequency = Formula(
    "lambda",
    H * sp.cos(beta_s) / sp.sqrt(A * J_3),
    "rad/s",
    "4.4",
    "частота нутації гіроскопа в кардановому підвісі",
    (("A", "positive"), ("J_3", "positive"), ("beta^*", "acute"), *_H_POSITIVE),
    r"малі нутаційні коливання біля середнього кута $\beta^*$",
    section="4.1.1",
)
two_degree_frequency = Formula(
    "omega_0",
    sp.sqrt(H * u * sp.cos(eps) / J_1),
    "rad/s",
    "4.5",
    "частота власних коливань двоступеневого гіроскопа",
    (("J_1", "positive"), ("varepsilon", "acute"), *_H_POSITIVE, ("u", "nonnegative")),
    "рухома частина повертається на малий кут навколо вимірювальної осі",
    section="4.1.1",
)
rate_gyro_frequency = Formula(
    "omega_0",
    sp.sqrt(c / J_1),
    "rad/s",
    "4.6",
    "частота власних коливань гіротахометра",
    (("J_1", "positive"), ("c", "positive")),
    "пружна в’язь лінійна, демпфірування не враховано",
    section="4.1.1",
)
two_degree_compass_frequency = Formula(
    "omega_0",
    sp.sqrt(H * omega_pl * sp.cos(varphi) / J_1),
    "rad/s",
    "4.7",
    "частота власних коливань двоступеневого гірокомпаса",
    (("J_1", "positive"), ("varphi", "off_pole"), *_H_POSITIVE, ("omega_pl", "nonnegative")),
    "малі відхилення від меридіана",
    section="4.1.1",
)
pendulous_compass_frequency = Formula(
    "omega_0",
    sp.sqrt(m * g_pl * l * omega_pl * sp.cos(varphi) / H),
    "rad/s",
    "4.8",
    "частота власних коливань маятникового гірокомпаса",
    (("H", "positive"), ("varphi", "off_pole"), *_positive("m", "g_pl", "l"), ("omega_pl", "nonnegative")),
    r"прецесійна теорія ($mgl \ll H^2/J'_e$), маятниковий момент переважає гіроскопічний від обертання "
    r"планети ($mgl/H \gg \omega_{pl}\cos\varphi$), малі відхилення",
    section="4.1.1",
)

# --- 4.1.2 motion parameters ----------------------------------------------------------------------
magnus_drift = Formula(
    "alpha_dot",
    -J_1 * sp.tan(beta_s) * a**2 / (2 * H * sp.cos(beta_s)),
    "rad/s",
    "4.9",
    "дрейф Магнуса (середня швидкість навколо зовнішньої осі)",
    (*_H_POSITIVE, ("beta^*", "acute"), ("J_1", "nonnegative")),
    r"мала нутація з амплітудою кутової швидкості $a$ біля кута $\beta^*$",
    section="4.1.2",
)
unbalance_drift = Formula(
    "alpha_dot",
    -Omega
    * eps**2
    * J_1
    * (J - J_e) ** 2
    * (J_3 + J) ** 2
    * sp.sin(beta_s)
    / (2 * J * (A * J_3 - J**2 * sp.cos(beta_s) ** 2) ** 2),
    "rad/s",
    "4.10",
    "дрейф через динамічний дисбаланс ротора",
    (
        ("J", "positive"),
        *_positive("J_e", "A", "J_3"),
        ("J_1", "nonnegative"),
        (A * J_3 - J**2 * sp.cos(beta_s) ** 2, "nonzero"),
    ),
    r"малий кут $\varepsilon$ між віссю фігури ротора і віссю обертання",
    section="4.1.2",
)
elastic_displacement = Formula(
    "x_m",
    m * g * n_Xm / c_X,
    "m",
    "4.12",
    "амплітуда пружного переміщення від перевантаження",
    (("c_X", "positive"), *_positive("m", "g")),
    "частота вібрації набагато менша за власну частоту пружних коливань підвісу",
    section="4.1.2",
)
elastic_drift = Formula(
    "alpha_dot",
    -(c_X - c_Z) * x_m * z_m / (2 * H),
    "rad/s",
    "4.11",
    "дрейф від моменту пружного дисбалансу",
    (*_H_POSITIVE, *_positive("c_X", "c_Z")),
    "вібрація основи одночасно уздовж X і Z, переміщення синфазні",
    section="4.1.2",
)
elastic_drift_overload = Formula(
    "alpha_dot",
    -((m * g) ** 2) / (2 * H) * (c_X - c_Z) / (c_X * c_Z) * n_Xm * n_Zm,
    "rad/s",
    "4.12",
    "той самий дрейф через амплітуди перевантажень",
    (("H", "positive"), ("c_X", "positive"), ("c_Z", "positive"), *_positive("m", "g")),
    "частота вібрації набагато менша за власну частоту пружних коливань підвісу",
    section="4.1.2",
)
rate_gyro_vibration_error = Formula(
    "Delta_u",
    H * u_m**2 / (4 * c),
    "rad/s",
    "4.13",
    r"похибка гіротахометра від кутової вібрації основи ($u_m$ — амплітуда навколо осі під 45°; надруковано "
    r"з $2c$ — див. сторінку помилок)",
    (("c", "positive"), *_H_POSITIVE),
    "вісь вібрації під 45° до головної осі, частота вібрації мала порівняно з власною",
    section="4.1.2",
    note="виправлено",
)
rate_gyro_vibration_error_printed = Formula(
    "Delta_u",
    H * u_m**2 / (2 * c),
    "rad/s",
    "4.13",
    "як надруковано в (4.13)",
    _positive("c", "H"),
    section="4.1.2",
    note="як надруковано",
)
correction_rate = Formula(
    "varepsilon_k",
    k / H,
    "rad/s",
    "4.15",
    "питома швидкість міжрамкової корекції",
    (*_H_POSITIVE, ("k", "nonnegative")),
    section="4.1.2",
)
turn_drift = Formula(
    "alpha_dot^o",
    -omega_g * eps_k**2 / (2 * (omega_g**2 + eps_k**2)) * Phi_0**2,
    "rad/s",
    "4.14",
    "азимутальний дрейф гіроскопа напряму на віражі",
    ((omega_g**2 + eps_k**2, "positive"),),
    r"малий кут крену $\Phi_0$",
    section="4.1.2",
)
compass_velocity_error = Formula(
    "beta^*",
    -V_N / (R_pl * omega_pl * sp.cos(varphi_g)),
    "deg",
    "4.16",
    "швидкісна похибка гірокомпаса",
    (*_AT_LATITUDE, *_positive("R_pl", "omega_pl")),
    r"усталений режим, $V_N \ll R\omega\cos\varphi$",
    section="4.1.2",
)
compass_moment_error = Formula(
    "beta^*",
    M / (H * omega_pl * sp.cos(varphi_g)),
    "deg",
    "4.17",
    "похибка гірокомпаса від вертикального моменту сил",
    (*_H_POSITIVE, *_AT_LATITUDE, *_positive("omega_pl")),
    "усталений режим, малий кут",
    section="4.1.2",
)
compass_rolling_error = Formula(
    "beta_mean",
    H * varphi_Em * varphi_Nm / (2 * J_1 * omega_pl * sp.cos(varphi_g)),
    "deg",
    "4.18",
    "похибка двоступеневого гірокомпаса від хитавиці основи",
    (("J_1", "positive"), *_AT_LATITUDE, *_positive("omega_pl", "H")),
    "малі амплітуди хитавиці",
    section="4.1.2",
)
gyropendulum_east_error = Formula(
    "alpha^*",
    -H * V_N / (m * g_pl * l * R_pl),
    "deg",
    "4.19",
    "швидкісна похибка гіромаятника на схід",
    (("m", "positive"), ("l", "positive"), *_positive("g_pl", "R_pl", "H")),
    "усталений режим, стала швидкість основи, малі кути",
    section="4.1.2",
)
gyropendulum_south_error = Formula(
    "beta^*",
    -H * (V_E + R_pl * omega_pl * sp.cos(varphi_g)) / (m * g_pl * l * R_pl),
    "deg",
    "4.20",
    "швидкісна похибка гіромаятника на південь",
    (
        ("m", "positive"),
        ("l", "positive"),
        ("varphi_g", "latitude"),
        *_positive("g_pl", "R_pl", "H"),
        ("omega_pl", "nonnegative"),
    ),
    "усталений режим, стала швидкість основи, малі кути",
    section="4.1.2",
)
schuler_frequency = Formula(
    "omega_Sh",
    sp.sqrt(g_pl / R_pl),
    "rad/s",
    "4.21",
    "частота Шулера",
    (("R_pl", "positive"), ("g_pl", "positive")),
    section="4.1.2",
)
schuler_frequency_from_density = Formula(
    "omega_Sh",
    2 * sp.sqrt(sp.pi * gamma * rho_pl / 3),
    "rad/s",
    "4.21",
    r"через густину, $g/R = 4\pi\gamma\rho/3$ (надруковано без $\pi$ — див. сторінку помилок)",
    (("rho_pl", "positive"), ("gamma", "positive")),
    "куляста планета, сила тяжіння без відцентрової складової",
    section="4.1.2",
    note="виправлено",
)
schuler_frequency_from_density_printed = Formula(
    "omega_Sh",
    2 * sp.sqrt(gamma * rho_pl / 3),
    "rad/s",
    "4.21",
    "як надруковано в (4.21)",
    _positive("rho_pl", "gamma"),
    section="4.1.2",
    note="як надруковано",
)
overload_amplitude = Formula(
    "n_m",
    h * varphi_m * omega**2 / g,
    "dimensionless",
    "4.22",
    "амплітуда перевантаження точки підвісу в разі бортової хитавиці",
    _positive("g"),
    section="4.1.2",
)
intercardinal_error = Formula(
    "alpha_mean",
    -m * g_pl * l / (4 * H * omega_pl * sp.cos(varphi_g)) * n_m**2 * sp.sin(2 * K),
    "deg",
    "4.22",
    "інтеркардинальна похибка маятникового гірокомпаса",
    (*_H_POSITIVE, *_AT_LATITUDE, *_positive("m", "g_pl", "l", "omega_pl")),
    "малі амплітуди хитавиці",
    section="4.1.2",
)

#: Every formula of section 4.1 in the book's order (with the spin-rate and angular-momentum helpers and (4.1) from
#: chapter 2).
FORMULAS = (
    spin_rate,
    spin_momentum,
    nutation_frequency,
    suspension_inertia,
    gyropendulum_slow_frequency,
    gyropendulum_fast_frequency,
    gimbal_J1,
    gimbal_J2,
    gimbal_J3,
    gimbal_A,
    gimbal_nutation_frequency,
    two_degree_frequency,
    rate_gyro_frequency,
    two_degree_compass_frequency,
    pendulous_compass_frequency,
    magnus_drift,
    unbalance_drift,
    elastic_drift,
    elastic_displacement,
    elastic_drift_overload,
    rate_gyro_vibration_error,
    turn_drift,
    correction_rate,
    compass_velocity_error,
    compass_moment_error,
    compass_rolling_error,
    gyropendulum_east_error,
    gyropendulum_south_error,
    schuler_frequency,
    schuler_frequency_from_density,
    overload_amplitude,
    intercardinal_error,
)

#: §4.2's list «Параметри руху чутливих елементів»: the constant errors and mean drift rates (4.9)–(4.22), with the
#: Schuler frequency and the overload amplitude they use — the formulas of FORMULAS from the Magnus drift on.
MOTION_PARAMETERS = FORMULAS[FORMULAS.index(magnus_drift) :]

#: The unit of every symbol the formulas use (the text's definitions), for dimension checks.
SYMBOL_UNITS = {
    "H": "N*m*s",
    "J": "kg*m^2",
    "J_e": "kg*m^2",
    J_ep.name: "kg*m^2",
    "J_1": "kg*m^2",
    "J_2": "kg*m^2",
    "J_3": "kg*m^2",
    "A": "kg*m^2",
    "J_2X": "kg*m^2",
    "J_1X": "kg*m^2",
    "J_1Y": "kg*m^2",
    "J_1Z": "kg*m^2",
    "m": "kg",
    "g_pl": "m/s^2",
    "g": "m/s^2",
    "l": "m",
    "h": "m",
    "R_pl": "m",
    "c": "N*m/rad",
    "c_X": "N/m",
    "c_Z": "N/m",
    "x_m": "m",
    "z_m": "m",
    "n_Xm": "dimensionless",
    "n_Zm": "dimensionless",
    "n_m": "dimensionless",
    "u": "rad/s",
    "u_m": "rad/s",
    "omega_pl": "rad/s",
    "omega_g": "rad/s",
    "omega": "rad/s",
    "Omega": "rad/s",
    "a": "rad/s",
    "k": "N*m/rad",
    "varepsilon": "rad",
    "beta^*": "rad",
    "varphi": "rad",
    "varphi_g": "rad",
    "varphi_Em": "rad",
    "varphi_Nm": "rad",
    "varphi_m": "rad",
    "Phi_0": "rad",
    "K": "rad",
    "varepsilon_k": "rad/s",
    "M": "N*m",
    "V_N": "m/s",
    "V_E": "m/s",
    "rho_pl": "kg/m^3",
    "gamma": "m^3/(kg*s^2)",
    "n": "rpm",
}
