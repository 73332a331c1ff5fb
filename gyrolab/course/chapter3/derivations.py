"""The derivations of chapter 3: the quantities (3.1–3.3) and the equations of motion (3.4–3.6)
of the practicum's bodies.

3.1 — a balanced symmetric body on the last frame of a sequence of table 2.2; 3.2 — the same body with its
centre of mass at ``l`` along the figure axis from the fixed suspension point (and the potential energy for
each vertical axis of table 2.1); 3.3 — the gimbal gyroscope: momentum, angular momentum, kinetic and potential
energy, from :class:`~gyrolab.mechanics.bodies.BodySystem`.

3.4 — the balanced symmetric gyroscope by the moment law on the fixed, companion and rotor axes and by Lagrange;
3.5 — the gyropendulum by Gilbert's form and by the moment law in the companion axes; 3.6 — the gimbal
gyroscope by Euler–Ishlinsky (the bearing reactions written out and eliminated), by the moment law and by
Lagrange, and through H and J₁, J₂, J₃ of (4.4).  Every method comes from
:mod:`gyrolab.mechanics.lagrange`; that the methods give the same equations is proved here, and every term of
every equation is checked to be a moment (N·m).  :func:`solve_bodies` and :func:`solve_equations` return each
variant's :class:`~gyrolab.core.task.Solution` with these symbolic results.

Examples
--------
>>> from gyrolab.mechanics.bodies import dotted
>>> r = task_3_1(3)
>>> r["Q"][0].T, dotted(r["K"][3]).T
(Matrix([[0, 0, 0]]), Matrix([[J*(\\dot{\\alpha}*cos(beta) + \\dot{\\gamma}), J_e*(\\dot{\\alpha}*sin(beta)*sin(gamma) +
\\dot{\\beta}*cos(gamma)), J_e*(\\dot{\\alpha}*sin(beta)*cos(gamma) - \\dot{\\beta}*sin(gamma))]]))
>>> task_3_4(2)["agree"]
{'S = A^{SK} K': True, 'S = A^{SP} P': True, 'Lagrange = n_q · S': True}
>>> task_3_5(3, angles=sp.symbols("psi vartheta varphi"))["agree"]
True
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation, DerivationError
from gyrolab.core.task import Solution
from gyrolab.course.chapter2.derivations import table_sequence
from gyrolab.mechanics.bodies import BodySystem, collect_by_first_atom, cross, dotted, tidy
from gyrolab.mechanics.lagrange import (
    EquationsOfMotion,
    LagrangeModel,
    Load,
    axis_matrix,
    checked_step,
    equations_equivalent,
    gilbert_equations,
    lagrange_equations,
    moment_law,
    projected_moment_law,
    spin_form,
)
from gyrolab.mechanics.models import (
    GIMBAL_INERTIAS,
    GIMBAL_MOMENTS,
    J_AXIAL,
    J_E,
    MASS,
    OFFSET,
    gimbal_gyroscope,
    gimbal_loads,
    symmetric_top,
)
from gyrolab.mechanics.rotations import AXIS_NAMES, FRAME_NAMES, GIMBAL_AXIS_NAMES, RotationSequence, trig_zero

__all__ = [
    "J1",
    "J2",
    "J3",
    "task_3_4",
    "task_3_5",
    "task_3_6",
    "gimbal_euler_ishlinsky",
    "gimbal_inertia_coefficients",
]


# --- tasks 3.1–3.3: the bodies' quantities ------------------------------------------------------------
def task_3_1(variant) -> dict:
    """Task 3.1: balanced symmetric body on the final frame of sequence ``variant`` of table 2.2.

    Returns the momentum (zero: the centre of mass is the fixed point), the angular momentum projected on
    the final axes xyz (P), the companion axes ξ₂η₂ζ₂ (K) and the fixed axes ξηζ (S), and T through the
    generalized coordinates and velocities.
    """
    system = symmetric_top(table_sequence(variant))
    frames = (3, 2, 0)
    return {
        "system": system,
        "Q": {f: system.momentum(frame=f) for f in frames},
        "K": {f: _factored(system.angular_momentum(frame=f)) for f in frames},
        "T": system.kinetic_energy(),
    }


def _factored(vector: sp.Matrix) -> sp.Matrix:
    """Each projection with its inertia factored out where that shortens it (J_e(…) instead of J_e… + J_e…).

    ``sympy.collect(e, [J_e, J, m])`` on the terms of a tidied projection, without its pattern matching (tests
    compare the two for every variant of tasks 3.1–3.3): sums inside a term are left as they are, as collect
    leaves them here — tidy has already taken their common factors out."""
    return vector.applyfunc(lambda e: collect_by_first_atom(e, [J_E, J_AXIAL, MASS], lambda c: c) if e != 0 else e)


def task_3_2(variant, vertical=1, up=True) -> dict:
    """Task 3.2: the same body with its centre of mass at ``l`` along the figure axis from the fixed suspension point.

    Q and K (about the suspension point) on the fixed (S) and companion (K) axes, T and Π; ``vertical`` is the
    variant of table 2.1 (1 = ξ, 2 = η, 3 = ζ).  The moments about the suspension point are J'_e = J_e + m l²
    (the axial one is unchanged).
    """
    system = symmetric_top(table_sequence(variant), offset=OFFSET, vertical=vertical, up=up)
    frames = (0, 2)
    return {
        "system": system,
        "Q": {f: system.momentum(frame=f) for f in frames},
        "K": {f: _factored(system.angular_momentum(frame=f)) for f in frames},
        "T": system.kinetic_energy(),
        "Pi": system.potential_energy(),
        "inertia_about_pole": system.bodies[0].inertia_about_pole,
    }


def task_3_3() -> dict:
    """Task 3.3: K₂ of the outer gimbal on its axes, K₁ of the inner gimbal on its axes, K of the rotor on the
    inner gimbal's axes, and the kinetic energy of the gimbal gyroscope."""
    system = gimbal_gyroscope()
    outer, inner, rotor = system.bodies
    return {
        "system": system,
        "K2": system.angular_momentum(outer, 1),
        "K1": system.angular_momentum(inner, 2),
        "K": _factored(system.angular_momentum(rotor, 2)),
        "T": system.kinetic_energy(),
    }


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_bodies(task_id: str, variant: str) -> Solution:
    if task_id == "3.1":
        r = task_3_1(int(variant))
        symbolic = {"sequence": r["system"].chain, "Q": r["Q"], "K": r["K"], "T": r["T"]}
    elif task_id == "3.2":
        r = task_3_2(int(variant), vertical=1)
        chain = r["system"].chain
        # Π for the other vertical axes of table 2.1: only the potential energy changes
        potential = {v: symmetric_top(chain, offset=OFFSET, vertical=v, up=True).potential_energy() for v in (2, 3)}
        symbolic = {
            "sequence": chain,
            "Q": r["Q"],
            "K": r["K"],
            "T": r["T"],
            "Pi": {1: r["Pi"], **potential},
            "inertia_about_pole": r["inertia_about_pole"],
        }
    else:
        r = task_3_3()
        symbolic = {
            "sequence": r["system"].chain,
            "K": {"outer": r["K2"], "inner": r["K1"], "rotor": r["K"]},
            "T": r["T"],
        }
    return Solution(task_id, variant, (), (), {}, {}, symbolic)


# --- tasks 3.4–3.6: the equations of motion -----------------------------------------------------------
#: (4.4)'s reduced moments of inertia, as the derivation gives them (J2 differs from the printed one).
J1, J2, J3 = sp.symbols("J_1 J_2 J_3", positive=True)

MOMENTS_K = sp.symbols("M_x M_y M_z")


@disk_cached
def task_3_4(variant) -> dict:
    """Task 3.4: the balanced symmetric gyroscope of task 3.1 by the moment law on the fixed (S), companion (K)
    and rotor (P) axes and by Lagrange, and the proof that these are the same equations.

    The external moment is given by its projections M_x, M_y, M_z on the companion (Résal) axes ξ₂η₂ζ₂; on
    the other axes it is carried by the direction cosine matrices.  The residual columns r_F = lhs − rhs then
    satisfy r_S = A^{SK} r_K = A^{SP} r_P exactly, and Lagrange's equation for q is n_q·r_S (n_q: the axis
    of the rotation q): equivalent wherever the rotation axes are independent.

    >>> r = task_3_4(2)
    >>> r["agree"]
    {'S = A^{SK} K': True, 'S = A^{SP} P': True, 'Lagrange = n_q · S': True}
    """
    system = symmetric_top(table_sequence(variant))
    M_K = sp.Matrix(MOMENTS_K)
    units = {**system.units(), **{m: "N*m" for m in MOMENTS_K}}
    forms = {}
    for frame in (0, 2, 3):
        forms[frame] = moment_law(
            system.angular_momentum(frame=frame),
            system.frame_omega(frame),
            system.to_frame(M_K, 2, frame),
            system.t,
            axes=tuple(AXIS_NAMES[frame]),
            frame=FRAME_NAMES[frame],
            units=units,
            title=f"Закон моментів в осях {FRAME_NAMES[frame]} (${' '.join(AXIS_NAMES[frame])}$)",
        )
    lagrange = lagrange_equations(LagrangeModel.from_system(system, loads=[Load("тіло", MOMENTS_K, 2)]))
    A = system.chain_t
    agree = {
        "S = A^{SK} K": equations_equivalent(forms[0].residuals, forms[2].residuals, A.dcm_between(0, 2)),
        "S = A^{SP} P": equations_equivalent(forms[0].residuals, forms[3].residuals, A.dcm_between(0, 3)),
        "Lagrange = n_q · S": equations_equivalent(lagrange.residuals, forms[0].residuals, axis_matrix(system, 0).T),
    }
    for eom in (*forms.values(), lagrange):
        eom.check_dimensions()
    return {
        "system": system,
        "fixed": forms[0],
        "companion": forms[2],
        "rotor": forms[3],
        "lagrange": lagrange,
        "agree": agree,
        "axes_determinant": tidy(axis_matrix(system, 0).det()),
    }


def task_3_5(variant, vertical=1, up=True, angles=None, moving_pole=False) -> dict:
    """Task 3.5: the symmetric gyropendulum of task 3.2 by Gilbert's form (3.17) and by the moment law in the
    companion axes (3.10) with the gravity moment; shown to be the same equations.

    ``angles`` renames the chain's angles (δ₁, δ₂, φ for the oscillation angles; ψ, ϑ, φ for Euler's);
    ``moving_pole`` gives the suspension point an acceleration w_O(t) (projections on S) — then Π* carries it.
    The moment of the external forces other than gravity is M_x, M_y, M_z on the companion axes.

    >>> r = task_3_5(3, angles=sp.symbols("psi vartheta varphi"))
    >>> r["agree"]
    True
    """
    chain = table_sequence(variant)
    if angles is not None:
        chain = RotationSequence(chain.axes, tuple(angles))
    t = sp.Symbol("t")
    w_O = sp.Matrix([sp.Function(f"w_{n}")(t) for n in ("xi", "eta", "zeta")]) if moving_pole else None
    system = symmetric_top(chain, offset=OFFSET, vertical=vertical, up=up, pole_acceleration=w_O)
    M_K = sp.Matrix(MOMENTS_K)
    units = {**system.units(), **{m: "N*m" for m in MOMENTS_K}}
    gilbert = gilbert_equations(system, loads=[Load("тіло", MOMENTS_K, 2)])
    body = system.bodies[0]
    rho_K = system.center_of_mass(body, 2)
    inertia_force = system.to_frame(system.pole_acceleration, 0, 2) - system.gravity(2)
    rhs = tidy(M_K - MASS * cross(rho_K, inertia_force))
    law = moment_law(
        system.rotational_angular_momentum(body, 2),
        system.frame_omega(2),
        rhs,
        system.t,
        axes=tuple(AXIS_NAMES[2]),
        frame="K",
        units=units,
        title="Закон моментів у супутніх осях K (3.10) з моментом сили тяжіння і сили інерції полюса",
    )
    agree = equations_equivalent(gilbert.residuals, law.residuals, axis_matrix(system, 2).T)
    gilbert.check_dimensions()
    law.check_dimensions()
    return {
        "system": system,
        "gilbert": gilbert,
        "moment_law": law,
        "agree": agree,
        "spin_form": spin_form(system, gilbert, body.name),
    }


def gimbal_euler_ishlinsky(system: BodySystem | None = None, loads=None) -> EquationsOfMotion:
    """Task 3.6 by the Euler–Ishlinsky method: the moment law for the rotor, for rotor + inner gimbal in the inner
    gimbal's axes with the bearing reaction of the outer gimbal (no component along the inner axis), and for the
    outer gimbal about the outer axis; the reaction is eliminated."""
    system = system or gimbal_gyroscope()
    loads = loads if loads is not None else gimbal_loads()
    outer, inner, rotor = system.bodies
    reaction = sp.Matrix([sp.Symbol("N_{x_1}"), 0, sp.Symbol("N_{z_1}")])
    d = Derivation("Гіроскоп у кардановому підвісі: спосіб Ейлера–Ішлинського")
    d.step(
        "реакція зовнішньої рамки на внутрішню: підшипники внутрішньої осі не передають моменту навколо неї",
        sp.Eq(sp.Symbol(r"\mathbf{N}_{1}"), reaction, evaluate=False),
    )
    h_l, h_r = projected_moment_law(
        system, [rotor], 2, 3, loads, d=d, text="ротор: проєкція закону моментів на головну вісь z₁"
    )
    e = [projected_moment_law(system, [inner, rotor], 2, k, loads, reaction) for k in (1, 2, 3)]
    for k, (l_, r_) in enumerate(e):
        d.step(
            f"ротор і внутрішня рамка, осі внутрішньої рамки: проєкція на ${GIMBAL_AXIS_NAMES[2][k]}$",
            sp.Eq(dotted(l_), dotted(r_), evaluate=False),
        )
    solved = sp.solve([sp.Eq(e[0][0], e[0][1]), sp.Eq(e[2][0], e[2][1])], list(reaction[::2]), dict=True)[0]
    d.step("реакції з проєкцій на x₁ і z₁", sp.Eq(reaction, dotted(reaction.subs(solved)), evaluate=False))
    back = -system.to_frame(reaction, 2, 1)
    a_l, a_r = projected_moment_law(system, [outer], 1, 1, loads, back)
    d.step(
        "зовнішня рамка навколо зовнішньої осі x₂, з реакцією внутрішньої рамки",
        sp.Eq(dotted(a_l), dotted(a_r), evaluate=False),
    )
    a_r = a_r.subs(solved)
    moved = tidy(
        a_l - (a_r - sum((x for x in sp.Add.make_args(sp.expand(a_r)) if not x.atoms(sp.Derivative)), sp.Integer(0)))
    )
    raw_alpha = a_l - a_r
    alpha_l = tidy(moved)
    alpha_r = tidy(alpha_l - raw_alpha)
    checked_step(
        d,
        "підставляємо реакції: рівняння для α",
        sp.Eq(dotted(alpha_l), dotted(alpha_r), evaluate=False),
        raw_alpha,
        alpha_l - alpha_r,
    )
    units = {**system.units(), **{m: "N*m" for m in GIMBAL_MOMENTS}}
    return EquationsOfMotion(
        d.title, system.coordinates, (alpha_l, e[1][0], h_l), (alpha_r, e[1][1], h_r), d, units, "N*m"
    )


def _gimbal_moment_law(system: BodySystem, loads) -> EquationsOfMotion:
    """Task 3.6 by the moment law: the whole gyroscope about the outer axis, rotor + inner gimbal about the inner
    axis, the rotor about the main axis — the axes about which the bearings transmit no moment."""
    outer, inner, rotor = system.bodies
    d = Derivation("Гіроскоп у кардановому підвісі: закон моментів")
    eqs = [
        projected_moment_law(
            system, [outer, inner, rotor], 1, 1, loads, d=d, text="увесь гіроскоп: проєкція на зовнішню вісь x₂"
        ),
        projected_moment_law(
            system, [inner, rotor], 2, 2, loads, d=d, text="ротор з внутрішньою рамкою: проєкція на внутрішню вісь y₁"
        ),
        projected_moment_law(system, [rotor], 2, 3, loads, d=d, text="ротор: проєкція на головну вісь z₁"),
    ]
    units = {**system.units(), **{m: "N*m" for m in GIMBAL_MOMENTS}}
    return EquationsOfMotion(
        d.title, system.coordinates, tuple(l for l, _ in eqs), tuple(r for _, r in eqs), d, units, "N*m"
    )


def gimbal_inertia_coefficients(system: BodySystem | None = None) -> dict:
    """From T of the gimbal gyroscope: T = ½ A(β) α̇² + ½ J₃ β̇² + H²/(2J), and A(β) = J₁ + J₂ cos²β.

    Returns A, J1, J2, J3 through the bodies' principal moments (the rotor's spin energy H²/2J taken out).
    """
    system = system or gimbal_gyroscope()
    rotor = system.bodies[2]
    t = system.t
    alpha, beta, gamma = system.coordinates
    w_fig = system.omega(rotor, system.natural_frame(rotor))[system.chain.axes[2] - 1]
    rest = sp.expand(system.kinetic_energy() - J_AXIAL * w_fig**2 / 2)
    rates = [q.diff(t) for q in system.coordinates]
    poly = sp.Poly(rest, *rates)
    A = tidy(2 * poly.coeff_monomial(rates[0] ** 2))
    J3_ = tidy(2 * poly.coeff_monomial(rates[1] ** 2))
    cross_terms = [m for m in poly.monoms() if m not in ((2, 0, 0), (0, 2, 0))]
    if cross_terms:
        raise DerivationError(f"T has cross terms {cross_terms} besides the spin energy")
    J1_ = tidy(A.subs(beta, sp.pi / 2))
    J2_ = tidy(A.subs(beta, 0) - J1_)
    if not trig_zero(A - (J1_ + J2_ * sp.cos(beta) ** 2)):
        raise DerivationError(f"A(β) = {A} is not of the form J1 + J2 cos²β")
    return {"A": A, "J1": J1_, "J2": J2_, "J3": J3_}


def _in_reduced_inertias(expr):
    """Replace the principal moments by J1, J2, J3 of (4.4) (with our J2): J_2X = J1 − J_1Z, J_1X = J2 − J_e + J_1Z,
    J_1Y = J3 − J_e."""
    J2X, J2Y, J2Z, J1X, J1Y, J1Z = GIMBAL_INERTIAS
    return tidy(sp.expand(sp.sympify(expr).subs({J2X: J1 - J1Z, J1X: J2 - J_E + J1Z, J1Y: J3 - J_E})))


@disk_cached
def task_3_6() -> dict:
    """Task 3.6: the gimbal gyroscope by Euler–Ishlinsky, by the moment law and by Lagrange; all three are the same
    equations, and through H and J1, J2, J3 they are the formula sheet's system.

    >>> r = task_3_6()
    >>> r["agree"]
    {'Euler–Ishlinsky = Lagrange': True, 'moment law = Lagrange': True}
    >>> print(dotted(r["reduced"].lhs[0]))
    H*\\dot{\\beta}*cos(beta) - 2*J_2*\\dot{\\alpha}*\\dot{\\beta}*sin(beta)*cos(beta) + \\ddot{\\alpha}*(J_1 +
    J_2*cos(beta)**2)
    """
    system = gimbal_gyroscope()
    loads = gimbal_loads()
    lagrange = lagrange_equations(LagrangeModel.from_system(system, loads=loads))
    ishlinsky = gimbal_euler_ishlinsky(system, loads)
    law = _gimbal_moment_law(system, loads)
    eye = sp.eye(3)
    agree = {
        "Euler–Ishlinsky = Lagrange": equations_equivalent(ishlinsky.residuals, lagrange.residuals, eye),
        "moment law = Lagrange": equations_equivalent(law.residuals, lagrange.residuals, eye),
    }
    for eom in (lagrange, ishlinsky, law):
        eom.check_dimensions()
    spun = spin_form(system, lagrange, "ротор")
    d = Derivation("Через J₁, J₂, J₃ (4.4) і H")
    lhs = tuple(_in_reduced_inertias(e) for e in spun.lhs)
    units = {**spun.units, J1: "kg*m^2", J2: "kg*m^2", J3: "kg*m^2"}
    reduced = EquationsOfMotion(d.title, spun.labels, lhs, spun.rhs, d, units, "N*m")
    for eq in reduced.equations:
        d.step("рівняння", dotted(eq))
    reduced.check_dimensions()
    return {
        "system": system,
        "lagrange": lagrange,
        "euler_ishlinsky": ishlinsky,
        "moment_law": law,
        "agree": agree,
        "spin_form": spun,
        "reduced": reduced,
        "inertias": gimbal_inertia_coefficients(system),
    }


@disk_cached  # in memory, Task.solve keeps each variant's solution
def solve_equations(task_id: str, variant: str) -> Solution:
    if task_id == "3.4":
        r = task_3_4(int(variant))
        methods = {"fixed": r["fixed"], "companion": r["companion"], "rotor": r["rotor"], "lagrange": r["lagrange"]}
    elif task_id == "3.5":
        sequence, angles = GYROPENDULUM_VARIANTS[variant][:2]
        r = task_3_5(sequence, vertical=1, up=True, angles=sp.symbols(angles))
        r["agree"] = {"Жильбер = закон моментів": r["agree"]}
        methods = {"gilbert": r["gilbert"], "moment_law": r["moment_law"], "spin_form": r["spin_form"]}
    else:
        r = task_3_6()
        methods = {
            "euler_ishlinsky": r["euler_ishlinsky"],
            "moment_law": r["moment_law"],
            "lagrange": r["lagrange"],
            "reduced": r["reduced"],
        }
    agree = all(r["agree"].values())
    symbolic = {"sequence": r["system"].chain, "methods": methods, "agree": r["agree"]}
    if "inertias" in r:
        symbolic["inertias"] = r["inertias"]
    return Solution(task_id, variant, (), (), {}, {"agree": "так" if agree else "ні"}, symbolic)


#: Task 3.5: two ways of setting the angles (the formula sheet's two forms), each with ξ vertical.
GYROPENDULUM_VARIANTS = {
    "1": (6, "delta_1 delta_2 varphi", "кути осциляції δ₁, δ₂, φ"),
    "2": (3, "psi vartheta varphi", "кути Ейлера ψ, ϑ, φ"),
}
