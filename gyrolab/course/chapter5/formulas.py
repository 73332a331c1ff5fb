"""The formulas of «Поза практикумом» (not from the practicum): the settling gyrocompass, the manoeuvre, the
rate-integrating gyro, coning and the drift it gives a strapdown attitude algorithm.

Each is derived in :mod:`gyrolab.course.chapter5.derivations` from the linearised equations of the full models of
:mod:`gyrolab.mechanics.instruments` (the test suite checks that the derivation gives exactly these expressions, and
sets each beside the nonlinear simulation).  They carry no equation number (the practicum has none of them): their
place is the page's section, ``5.1`` … ``5.3``.

Notation: ω_pl cos φ the horizontal component of the planet's rate; K = mgl/H the pendulum's specific moment;
ε = s/d the damper's offset ratio; τ = J/D the float's time constant; coning: the body's x axis fixed in the mean,
the body turned by α_кон about an axis that turns in the body's y–z plane at Ω_кон = 2π f_кон; the attitude algorithm
takes the gyros' angle increments every h = 1/f_дискр.

Examples
--------
>>> from gyrolab.core.units import Q_
>>> t = settling_time.evaluate(H=Q_(3.29, "N*m*s"), m=Q_(0.5, "kg"), g_pl=Q_(9.81, "m/s^2"), l=Q_(2, "cm"),
...                            epsilon_d=Q_(0.03, "")).to("h")
>>> round(float(t.magnitude), 2)
1.86
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.formula import Formula

__all__ = [
    "FORMULAS",
    "damped_compass_frequency",
    "compass_damping_ratio",
    "compass_damping_factor",
    "settling_time",
    "damping_error",
    "schuler_momentum",
    "first_kind_deviation",
    "second_kind_deviation",
    "float_time_constant",
    "integrating_gain",
    "step_response",
    "ramp_response",
    "coning_angular_frequency",
    "algorithm_step",
    "coning_step_angle",
    "coning_rectified_rate",
    "coning_drift_one_sample",
    "coning_drift_two_sample",
]

H, m, g_pl, l, R_pl, omega_pl, varphi, epsilon_d, zeta = sp.symbols("H m g_pl l R_pl omega_pl varphi epsilon_d zeta")
Delta_V, J, D, omega_in, k_in, t, p = sp.symbols("Delta_V J D omega_in k_in t p")
f_con, alpha_con, f_samp, Omega_con, h_step = sp.symbols("f_con alpha_con f_samp Omega_con h_step")
gamma_step = sp.Symbol("gamma_step")

_W = omega_pl * sp.cos(varphi)  # the planet's rate about the local north
_K = m * g_pl * l / H  # the pendulum's specific moment
_POSITIVE = tuple((name, "positive") for name in ("H", "m", "g_pl", "l"))
_PLANET = (("omega_pl", "positive"), ("varphi", "off_pole"))

damped_compass_frequency = Formula(
    "omega_0",
    sp.sqrt(_K * _W + _W**2),
    "rad/s",
    description_uk="частота незгасаючих власних коливань маятникового гірокомпаса (точна лінійна)",
    domain=(*_POSITIVE, *_PLANET),
    condition_uk="прецесійна теорія, малі відхилення від рівноваги",
    section="5.1",
)
compass_damping_ratio = Formula(
    "zeta",
    epsilon_d * _K / (2 * sp.sqrt(_K * _W + _W**2)),
    "",
    description_uk="відносне загасання гірокомпаса з ексцентричним демпфером",
    domain=(*_POSITIVE, *_PLANET, ("epsilon_d", "nonnegative")),
    condition_uk=r"прецесійна теорія, малі відхилення, $\zeta < 1$",
    section="5.1",
)
compass_damping_factor = Formula(
    "f",
    sp.exp(sp.pi * zeta / sp.sqrt(1 - zeta**2)),
    "",
    description_uk="фактор загасання (відношення двох послідовних найбільших відхилень азимута в протилежні боки)",
    domain=(("zeta", "nonnegative"), (1 - zeta, "positive")),
    condition_uk=r"лінійні коливання, $\zeta < 1$",
    section="5.1",
)
settling_time = Formula(
    "t_s",
    2 * H * sp.log(20) / (epsilon_d * m * g_pl * l),
    "h",
    description_uk="час заспокоєння (обвідна коливань спадає до 5\u00a0% початкового відхилення)",
    domain=(*_POSITIVE, ("epsilon_d", "positive")),
    condition_uk=(
        r"лінійні коливання, $\zeta < 1$; обвідна $e^{-\zeta\omega_0 t}$, "
        r"$\zeta\omega_0 = \varepsilon_{\text{д}} mgl/(2H)$"
    ),
    section="5.1",
)
damping_error = Formula(
    "alpha_d",
    epsilon_d * m * g_pl * l * sp.tan(varphi) / (m * g_pl * l + H * _W),
    "arcmin",
    description_uk="широтна похибка від загасання (відхилення рівноваги на схід)",
    domain=(*_POSITIVE, *_PLANET, ("epsilon_d", "nonnegative")),
    condition_uk="нерухома основа, малі кути",
    section="5.1",
)
schuler_momentum = Formula(
    "H_Sh",
    m * l * R_pl * _W,
    "N*m*s",
    description_uk="кінетичний момент, за якого період гірокомпаса дорівнює періоду Шулера",
    domain=(("m", "positive"), ("l", "positive"), ("R_pl", "positive"), *_PLANET),
    condition_uk="прецесійна теорія; маятниковий момент від сили інерції основи",
    section="5.2",
)
first_kind_deviation = Formula(
    "alpha_I",
    Delta_V * (m * l / H - 1 / (R_pl * _W)),
    "arcmin",
    description_uk="балістична девіація першого роду (нова рівновага мінус положення осі одразу після маневру)",
    domain=(("H", "positive"), ("m", "positive"), ("l", "positive"), ("R_pl", "positive"), *_PLANET),
    condition_uk="маневр значно коротший за період компаса, без загасання",
    section="5.2",
)
second_kind_deviation = Formula(
    "alpha_II",
    epsilon_d
    * m
    * l
    * sp.Abs(Delta_V)
    / H
    * sp.sqrt(1 + _K / _W)
    * sp.exp(-zeta * sp.atan(sp.sqrt(1 - zeta**2) / zeta) / sp.sqrt(1 - zeta**2)),
    "arcmin",
    description_uk="балістична девіація другого роду (найбільше відхилення азимута від нової рівноваги через демпфер)",
    domain=(*_POSITIVE, *_PLANET, ("epsilon_d", "positive"), ("zeta", "positive"), (1 - zeta, "positive")),
    condition_uk="гірокомпас налаштовано на період Шулера, маневр значно коротший за період",
    section="5.2",
)
float_time_constant = Formula(
    "tau",
    J / D,
    "ms",
    description_uk="стала часу інтегрувального гіроскопа",
    domain=(("J", "positive"), ("D", "positive")),
    section="5.3",
)
integrating_gain = Formula(
    "k_int",
    H / D,
    "",
    description_uk="передавальний коефіцієнт інтегрувального гіроскопа (кут виходу на кут повороту основи)",
    domain=(("H", "positive"), ("D", "positive")),
    condition_uk="після перехідного процесу (час, більший за кілька сталих часу)",
    section="5.3",
)
step_response = Formula(
    "theta",
    H * omega_in / D * (t - J / D * (1 - sp.exp(-D * t / J))),
    "deg",
    description_uk="кут виходу після стрибка вхідної кутової швидкості",
    domain=(("H", "positive"), ("D", "positive"), ("J", "positive"), ("t", "positive")),
    condition_uk=r"малий кут виходу ($\cos\theta \approx 1$)",
    section="5.3",
)
ramp_response = Formula(
    "theta",
    H * k_in / D * (t**2 / 2 - J / D * t + (J / D) ** 2 * (1 - sp.exp(-D * t / J))),
    "deg",
    description_uk="кут виходу, коли вхідна кутова швидкість зростає рівномірно",
    domain=(("H", "positive"), ("D", "positive"), ("J", "positive"), ("t", "positive")),
    condition_uk=r"малий кут виходу ($\cos\theta \approx 1$), малий член $(A - C)\omega^2$",
    section="5.3",
)

coning_angular_frequency = Formula(
    "Omega_con",
    2 * sp.pi * f_con,
    "rad/s",
    description_uk="кутова частота конічного руху",
    domain=(("f_con", "positive"),),
    section="5.4",
)
algorithm_step = Formula(
    "h_step",
    1 / f_samp,
    "ms",
    description_uk="крок алгоритму орієнтації — період опитування гіроскопів",
    domain=(("f_samp", "positive"),),
    section="5.4",
)
coning_step_angle = Formula(
    "gamma_step",
    Omega_con * h_step,
    "rad",
    description_uk="кут, на який вісь повороту корпусу обертається за крок алгоритму",
    domain=(("Omega_con", "positive"), ("h_step", "positive")),
    section="5.4",
)
coning_rectified_rate = Formula(
    "omega_rect",
    Omega_con * (1 - sp.cos(alpha_con)),
    "deg/h",
    description_uk="стала кутова швидкість, яку за конічного руху показує гіроскоп осі конуса",
    domain=(("Omega_con", "positive"),),
    condition_uk="точна для конічного руху з будь-яким кутом",
    section="5.4",
)
coning_drift_one_sample = Formula(
    "epsilon_1",
    sp.sin(alpha_con) ** 2 * (gamma_step - sp.sin(gamma_step)) / (2 * h_step),
    "deg/h",
    description_uk="дрейф орієнтації, обчисленої за одним приростом кута на крок",
    domain=(("gamma_step", "positive"), ("h_step", "positive")),
    condition_uk="малий поворот за крок (з точністю до другого порядку за приростами кута)",
    section="5.4",
)
coning_drift_two_sample = Formula(
    "epsilon_2",
    sp.sin(alpha_con) ** 2 * (3 * gamma_step - 8 * sp.sin(gamma_step / 2) + sp.sin(gamma_step)) / (6 * h_step),
    "deg/h",
    description_uk=(
        r"дрейф орієнтації за двома приростами на крок з поправкою "
        r"$\tfrac{2}{3}\,\Delta\boldsymbol\theta_1\times\Delta\boldsymbol\theta_2$"
    ),
    domain=(("gamma_step", "positive"), ("h_step", "positive")),
    condition_uk="малий поворот за крок (з точністю до другого порядку за приростами кута)",
    section="5.4",
)

#: The page's formulas in its order.
FORMULAS = (
    damped_compass_frequency,
    compass_damping_ratio,
    compass_damping_factor,
    settling_time,
    damping_error,
    schuler_momentum,
    first_kind_deviation,
    second_kind_deviation,
    float_time_constant,
    integrating_gain,
    step_response,
    ramp_response,
    coning_angular_frequency,
    algorithm_step,
    coning_step_angle,
    coning_rectified_rate,
    coning_drift_one_sample,
    coning_drift_two_sample,
)
