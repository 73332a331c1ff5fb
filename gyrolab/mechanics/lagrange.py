"""Composing equations of motion (practicum, section 3; tasks 3.4–3.6), step by step and checked.

Three ways, all on a :class:`~gyrolab.mechanics.bodies.BodySystem`:

* Lagrange's equations of the second kind (3.3), and Gilbert's form (3.17) with T* and Π*:
  for every generalized coordinate q the steps ∂T/∂q̇, d/dt ∂T/∂q̇, ∂T/∂q, ∂Π/∂q and the
  equation (:func:`lagrange_equations`);
* the moment law in moving axes (3.10)/(3.11): local derivative + ω_F × K = M
  (:func:`moment_law`, :func:`projected_moment_law`);
* for the gimbal gyroscope, the Euler–Ishlinsky method with the reaction moments of the
  gimbal bearings written out and eliminated (:func:`gimbal_euler_ishlinsky`).

Every compact form shown in a step is verified equal to the raw one by an exact trigonometric
identity test; every additive term of an equation is verified by pint to be a moment
(N·m) for a rotational coordinate (:func:`check_dimensions`).  External moments are
:class:`Load` s on bodies; their generalized forces are Q_q = Σ M·∂ω/∂q̇ (virtual work).

Examples
--------
>>> from gyrolab.mechanics.bodies import dotted
>>> from gyrolab.mechanics.models import gimbal_gyroscope
>>> eom = lagrange_equations(LagrangeModel.from_system(gimbal_gyroscope()))
>>> print(dotted(eom.equation("beta")))
Eq(-J*\\dot{\\alpha}*\\dot{\\gamma}*cos(beta) + \\ddot{\\beta}*(J_1Y + J_e) + \\dot{\\alpha}**2*(-J + J_1X - J_1Z +
J_e)*sin(beta)*cos(beta), Q_beta)
>>> eom.equation("delta")
Traceback (most recent call last):
...
gyrolab.mechanics.lagrange.UnknownCoordinateError: 'delta' is not a generalized coordinate of this model; its
coordinates are: alpha, beta, gamma
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from gyrolab.core.derivation import Derivation, DerivationError
from gyrolab.core.notation.expressions import expression_latex, expression_text, single_brackets
from gyrolab.core.notation.tex import plain_text
from gyrolab.core.units import Q_
from gyrolab.mechanics.bodies import BodySystem, cross, dotted, tidy
from gyrolab.mechanics.dimensions import EnergyDimensionError, check_dimensions, pretty_unit, unit_of
from gyrolab.mechanics.rotations import matrix_trig_zero

__all__ = [
    "UnknownCoordinateError",
    "Load",
    "generalized_forces",
    "LagrangeModel",
    "EquationsOfMotion",
    "lagrange_equations",
    "gilbert_equations",
    "moment_law",
    "projected_moment_law",
    "spin_form",
    "spin_substitution",
    "with_spin",
    "equations_equivalent",
    "axis_matrix",
    "checked_step",
    "H",
]

#: The proper angular momentum of a rotor, H = J ω_z, as a function of time.
H = sp.Function("H")


class UnknownCoordinateError(ValueError):
    """A generalized coordinate that the model does not have."""


# --- loads and generalized forces ---------------------------------------------------------------------
@dataclass(frozen=True)
class Load:
    """A moment acting on a body: projections ``moment`` on frame ``frame`` of the chain.

    An internal torque (a motor between two bodies) is two loads of opposite sign.
    """

    body: str
    moment: tuple
    frame: int

    @property
    def vector(self) -> sp.Matrix:
        return sp.Matrix([sp.sympify(m) for m in self.moment])


def generalized_forces(system: BodySystem, loads) -> dict:
    """Q_q = Σ M·∂ω/∂q̇ over the loads (the virtual work of the moments on δq), for every coordinate.

    >>> from gyrolab.mechanics.models import gimbal_gyroscope, gimbal_loads
    >>> g = gimbal_gyroscope()
    >>> sorted(map(str, generalized_forces(g, gimbal_loads()).values()))
    ['L', 'M_st + R', 'M_st*sin(beta(t)) + N']
    """
    out = {}
    for q in system.coordinates:
        rate = q.diff(system.t)
        total = sp.Integer(0)
        for load in loads:
            b = system.body(load.body)
            partial = system.omega(b).diff(rate)
            total += (system.to_frame(load.vector, load.frame, b.frame).T * partial)[0]
        out[q] = tidy(total)
    return out


def load_moment(system: BodySystem, loads, bodies, frame) -> sp.Matrix:
    """The resultant of the loads acting on ``bodies`` (a subsystem), on ``frame``: internal pairs cancel."""
    names = {system.body(b).name for b in bodies}
    total = sp.zeros(3, 1)
    for load in loads:
        if load.body in names:
            total += system.to_frame(load.vector, load.frame, frame)
    return tidy(total)


def _force_units(forces, units, unit: str) -> dict:
    out = dict(units)
    for e in forces.values():
        for s in sp.sympify(e).free_symbols:
            out.setdefault(s, unit)
    return out


# --- results -----------------------------------------------------------------------------------------
@dataclass
class EquationsOfMotion:
    """A system of derived equations ``lhs[k] = rhs[k]`` with the derivation that produced it."""

    method: str
    labels: tuple
    lhs: tuple
    rhs: tuple
    derivation: Derivation
    units: dict = field(default_factory=dict)
    expected_unit: str = "N*m"
    steps: dict = field(default_factory=dict)

    @property
    def residuals(self) -> sp.Matrix:
        """lhs − rhs as a column (zero on every motion)."""
        return sp.Matrix([a - b for a, b in zip(self.lhs, self.rhs)])

    @property
    def equations(self) -> list:
        return [sp.Eq(a, b, evaluate=False) for a, b in zip(self.lhs, self.rhs)]

    def equation(self, label):
        """The equation for a coordinate (or axis) ``label`` — an object, a symbol or a name."""
        return self.equations[_index(self.labels, label)]

    def check_dimensions(self) -> list:
        """Every term of every equation has :attr:`expected_unit` (raises :class:`TermDimensionError`)."""
        return [
            check_dimensions(eq, self.units, self.expected_unit, name=f"{self.method}, рівняння для {_name(l)}")
            for eq, l in zip(self.equations, self.labels)
        ]

    @property
    def system_heading(self) -> str:
        """The bold heading above the system of equations (bold text, where a browser may not typeset TeX: Unicode)."""
        return f"**{plain_text(self.method)} — система рівнянь**"

    def _repr_markdown_(self) -> str:
        system = r" \\ ".join(
            f"{expression_latex(dotted(a))} &= {expression_latex(dotted(b))}" for a, b in zip(self.lhs, self.rhs)
        )
        return (
            self.derivation._repr_markdown_()
            + f"\n{self.system_heading}\n\n$$ \\begin{{aligned}} {system} \\end{{aligned}} $$\n"
        )

    def __repr__(self) -> str:
        return f"{plain_text(self.method)}:\n" + "\n".join(
            f"  {single_brackets(expression_text(e))}" for e in self.equations
        )


def _name(label) -> str:
    return label.func.__name__ if isinstance(label, sp.core.function.AppliedUndef) else str(label)


def _index(labels, label) -> int:
    wanted = _name(label) if not isinstance(label, str) else label.strip()
    for k, l in enumerate(labels):
        if _name(l) == wanted or l == label:
            return k
    raise UnknownCoordinateError(
        f"{wanted!r} is not a generalized coordinate of this model; its coordinates are: "
        f"{', '.join(_name(l) for l in labels)}"
    )


def checked_step(d: Derivation, text: str, shown, raw, compact) -> None:
    """A step whose compact form is verified against the raw one by the exact trigonometric test."""
    diff = sp.Matrix(raw) - sp.Matrix(compact) if isinstance(raw, sp.MatrixBase) else sp.Matrix([raw - compact])
    if not matrix_trig_zero(diff):
        raise DerivationError(f"{d.title}: step {text!r}: the compact form differs from the computed one")
    d.step(text, shown, check=sp.true)


# --- Lagrange / Gilbert ---------------------------------------------------------------------------------
@dataclass
class LagrangeModel:
    """T and Π through the generalized coordinates, the generalized forces and the units of every symbol."""

    kinetic: sp.Expr
    potential: sp.Expr
    coordinates: tuple
    t: sp.Symbol
    forces: dict
    units: dict
    gilbert: bool = False

    def __post_init__(self):
        self.forces = {q: sp.sympify(self.forces.get(q, sp.Symbol(f"Q_{_name(q)}"))) for q in self.coordinates}
        self.units = _force_units(self.forces, self.units, "N*m")
        for label, expr in (("kinetic energy T", self.kinetic), ("potential energy Π", self.potential)):
            if expr == 0:
                continue
            u = unit_of(expr, self.units)
            if not u.is_compatible_with("J"):
                raise EnergyDimensionError(
                    f"the {label} = {expr} has dimension {pretty_unit(u)}, expected J (kg·m²/s²)"
                )

    @classmethod
    def from_system(cls, system: BodySystem, forces=None, *, gilbert: bool = False, loads=None) -> "LagrangeModel":
        """T, Π (or Gilbert's T*, Π*) of a body system; forces as a dict q → Q_q, or ``loads``."""
        if loads is not None:
            forces = generalized_forces(system, loads)
        kinetic = system.kinetic_energy_star() if gilbert else system.kinetic_energy()
        potential = system.potential_energy_star() if gilbert else system.potential_energy()
        return cls(kinetic, potential, system.coordinates, system.t, dict(forces or {}), system.units(), gilbert)

    def coordinate(self, q):
        """The model's coordinate for an object, symbol or name (raises :class:`UnknownCoordinateError`)."""
        return self.coordinates[_index(self.coordinates, q)]


def _symbol(latex: str) -> sp.Symbol:
    return sp.Symbol(latex)


def lagrange_equations(model: LagrangeModel, coordinates=None) -> EquationsOfMotion:
    """Lagrange's equations (3.3) — or Gilbert's (3.17) for a Gilbert model — one coordinate at a time.

    Parameters
    ----------
    model : LagrangeModel
    coordinates : optional
        A subset of the model's coordinates (objects or names); all by default.

    Raises
    ------
    UnknownCoordinateError
        A coordinate the model does not have.
    """
    qs = tuple(model.coordinate(q) for q in (coordinates if coordinates is not None else model.coordinates))
    star = "^*" if model.gilbert else ""
    title = "Рівняння Жильбера (3.17)" if model.gilbert else "Рівняння Лагранжа другого роду (3.3)"
    d = Derivation(title)
    Tn, Pn = f"T{star}", rf"\Pi{star}"
    d.step(
        "кінетична енергія через узагальнені координати і швидкості",
        sp.Eq(_symbol(Tn), dotted(model.kinetic), evaluate=False),
    )
    d.step("потенціальна енергія", sp.Eq(_symbol(Pn), dotted(model.potential), evaluate=False))
    t = model.t
    lhs, rhs, steps = [], [], {}
    for q in qs:
        qn = sp.latex(sp.Symbol(_name(q)))
        rate = q.diff(t)
        raw = model.kinetic.diff(rate)
        p = tidy(raw)
        checked_step(
            d,
            f"частинна похідна від ${Tn}$ за узагальненою швидкістю $\\dot{{{qn}}}$",
            sp.Eq(_symbol(rf"\frac{{\partial {Tn}}}{{\partial \dot{{{qn}}}}}"), dotted(p), evaluate=False),
            raw,
            p,
        )
        raw_dt = p.diff(t)
        p_dt = tidy(raw_dt)
        checked_step(
            d,
            "повна похідна цього виразу за часом",
            sp.Eq(
                _symbol(rf"\frac{{d}}{{dt}}\frac{{\partial {Tn}}}{{\partial \dot{{{qn}}}}}"),
                dotted(p_dt),
                evaluate=False,
            ),
            raw_dt,
            p_dt,
        )
        raw_q = model.kinetic.diff(q)
        p_q = tidy(raw_q)
        checked_step(
            d,
            f"частинна похідна від ${Tn}$ за узагальненою координатою ${qn}$",
            sp.Eq(_symbol(rf"\frac{{\partial {Tn}}}{{\partial {qn}}}"), dotted(p_q), evaluate=False),
            raw_q,
            p_q,
        )
        raw_pi = model.potential.diff(q)
        pi_q = tidy(raw_pi)
        checked_step(
            d,
            f"частинна похідна від ${Pn}$ за ${qn}$",
            sp.Eq(_symbol(rf"\frac{{\partial {Pn}}}{{\partial {qn}}}"), dotted(pi_q), evaluate=False),
            raw_pi,
            pi_q,
        )
        left = tidy(p_dt - p_q + pi_q)
        checked_step(
            d,
            f"рівняння для координати ${qn}$: зводимо подібні члени",
            sp.Eq(dotted(left), dotted(model.forces[q]), evaluate=False),
            p_dt - p_q + pi_q,
            left,
        )
        lhs.append(left)
        rhs.append(model.forces[q])
        steps[q] = {"dT_dqdot": p, "ddt_dT_dqdot": p_dt, "dT_dq": p_q, "dPi_dq": pi_q}
    eom = EquationsOfMotion(title, qs, tuple(lhs), tuple(rhs), d, model.units, "N*m", steps)
    for q, eq in zip(qs, eom.equations):
        expected = Q_(1, "J") / unit_of(q, model.units)
        check_dimensions(eq, model.units, f"{expected.to_base_units().units}", name=f"{title}, рівняння для {_name(q)}")
    return eom


def gilbert_equations(system: BodySystem, forces=None, *, loads=None) -> EquationsOfMotion:
    """Gilbert's form (3.17): T* as if the pole were fixed, Π* = m(w_O − g)·ρ_C with the pole's acceleration."""
    return lagrange_equations(LagrangeModel.from_system(system, forces, gilbert=True, loads=loads))


# --- the moment law in moving axes ----------------------------------------------------------------------
def moment_law(
    K: sp.Matrix,
    omega: sp.Matrix,
    moment,
    t,
    *,
    axes=("X", "Y", "Z"),
    frame: str = "P",
    units: dict | None = None,
    title: str | None = None,
) -> EquationsOfMotion:
    """(3.10)/(3.11): d̃K/dt + ω_F × K = M in projections on the axes of a frame F.

    ``K`` and ``moment`` are projections on F, ``omega`` the angular velocity of F on its own axes
    (zero for the fixed frame: then the law is dK/dt = M).
    """
    d = Derivation(title or f"Закон моментів в осях {frame} (3.10)")
    moment = sp.Matrix(moment)
    d.step(
        f"проєкції кінетичного моменту на осі {frame}",
        sp.Eq(_symbol(rf"\mathbf{{K}}_{{{frame}}}"), dotted(K), evaluate=False),
    )
    d.step(
        f"кутова швидкість осей {frame}",
        sp.Eq(_symbol(rf"\boldsymbol{{\omega}}^{{{frame}}}"), dotted(omega), evaluate=False),
    )
    raw_local = K.diff(t)
    local = tidy(raw_local)
    checked_step(
        d,
        "локальна похідна, тобто похідні проєкцій за часом",
        sp.Eq(_symbol(r"\frac{\tilde d \mathbf{K}}{dt}"), dotted(local), evaluate=False),
        raw_local,
        local,
    )
    raw_transport = cross(omega, K)
    transport = tidy(raw_transport)
    checked_step(
        d,
        r"переносна складова $\boldsymbol{\omega}\times\mathbf{K}$ (2.12)",
        sp.Eq(_symbol(r"\boldsymbol{\omega}\times\mathbf{K}"), dotted(transport), evaluate=False),
        raw_transport,
        transport,
    )
    lhs = tidy(local + transport)
    checked_step(
        d,
        f"рівняння (3.11) у проєкціях на осі ${', '.join(axes)}$",
        sp.Eq(dotted(lhs), dotted(moment), evaluate=False),
        local + transport,
        lhs,
    )
    return EquationsOfMotion(d.title, tuple(axes), tuple(lhs), tuple(moment), d, units or {}, "N*m")


def projected_moment_law(
    system: BodySystem,
    bodies,
    frame: int,
    axis: int,
    loads,
    reaction=None,
    *,
    d: Derivation | None = None,
    text: str = "",
):
    """One projection of the moment law for a subsystem: (d̃K/dt + ω_F × K)·e_axis = Σ loads·e_axis (+ reaction).

    Returns ``(lhs, rhs)``; the step is added to ``d`` when given.
    """
    K = sp.zeros(3, 1)
    for b in bodies:
        K += system.angular_momentum(b, frame)
    w = system.frame_omega(frame)
    raw = (K.diff(system.t) + cross(w, K))[axis - 1]
    lhs = tidy(raw)
    rhs = load_moment(system, loads, bodies, frame)[axis - 1]
    if reaction is not None:
        rhs = rhs + reaction[axis - 1]
    if d is not None:
        checked_step(d, text, sp.Eq(dotted(lhs), dotted(rhs), evaluate=False), raw, lhs)
    return lhs, rhs


# --- the proper angular momentum H as a variable ---------------------------------------------------------------
def spin_substitution(system: BodySystem, rotor: str):
    """The spin coordinate of a symmetric rotor, its J, the rotor's rate along the figure axis, and the rules
    γ̈ → (dH/dt)/J − …, γ̇ → H/J − … that bring in H = J ω_z (apply the first before the second)."""
    b = system.body(rotor)
    t = system.t
    spin = system.coordinates[b.frame - 1]
    figure = system.chain.axes[b.frame - 1]
    w_fig = system.omega(b, system.natural_frame(b))[figure - 1]
    J = b.inertia[figure - 1]
    rate, rate2 = spin.diff(t), spin.diff(t, 2)
    rest = w_fig - rate
    return spin, J, w_fig, ({rate2: H(t).diff(t) / J - rest.diff(t)}, {rate: H(t) / J - rest})


def with_spin(expr, rules):
    """Apply the two rules of :func:`spin_substitution` and tidy."""
    first, second = rules
    return tidy(sp.expand(sp.sympify(expr).xreplace(first).xreplace(second)))


def spin_form(system: BodySystem, eom: EquationsOfMotion, rotor: str, *, eliminate: bool = True) -> EquationsOfMotion:
    """The equations through H = J ω_z of a symmetric rotor instead of its spin angle, as the book writes them.

    The last rotation's rate γ̇ is replaced through H(t) (and γ̈ through dH/dt); with ``eliminate`` the rate
    dH/dt in the other equations is replaced by the right-hand side of the spin equation dH/dt = Q_γ.  Terms
    free of rates (gravity, moments) are written on the right-hand side.
    """
    spin, J, w_fig, rules = spin_substitution(system, rotor)
    t = system.t
    lhs = [with_spin(e, rules) for e in eom.lhs]
    rhs = list(eom.rhs)
    k = _index(eom.labels, spin)
    if eliminate:
        H_rate = sp.solve(sp.Eq(lhs[k], rhs[k]), H(t).diff(t))[0]
        lhs = [e if i == k else tidy(e.subs(H(t).diff(t), H_rate)) for i, e in enumerate(lhs)]
    for i in range(
        len(lhs)
    ):  # terms without accelerations or rates (gravity, eliminated moments) go to the right, as the book has them
        moved = sum((a for a in sp.Add.make_args(lhs[i]) if not a.atoms(sp.Derivative)), sp.Integer(0))
        lhs[i], rhs[i] = tidy(lhs[i] - moved), tidy(rhs[i] - moved)
    units = dict(eom.units)
    units[H] = "N*m*s"
    d = Derivation(f"{eom.method}: через власний кінетичний момент H")
    d.step("власний кінетичний момент ротора", sp.Eq(sp.Symbol("H"), dotted(J * w_fig), evaluate=False))
    out = EquationsOfMotion(eom.method + ", через H", eom.labels, tuple(lhs), tuple(rhs), d, units, eom.expected_unit)
    for eq, label in zip(out.equations, out.labels):
        d.step(f"рівняння для ${sp.latex(sp.Symbol(_name(label)))}$", dotted(eq))
    return out


# --- equivalence of derived systems ---------------------------------------------------------------------
def equations_equivalent(a: sp.Matrix, b: sp.Matrix, transform: sp.Matrix) -> bool:
    """Whether residuals ``a`` equal ``transform · b`` identically (an exact trigonometric test)."""
    return matrix_trig_zero(sp.Matrix(a) - sp.Matrix(transform) * sp.Matrix(b))


def axis_matrix(system: BodySystem, frame: int) -> sp.Matrix:
    """Columns: the rotation axes n_q (= ∂ω/∂q̇ of the last frame) on ``frame``;
    Lagrange's equations are n_qᵀ·(moment law)."""
    w = system.chain.angular_velocity(frame, system.t, of=3)
    return sp.Matrix.hstack(*(w.diff(q.diff(system.t)) for q in system.coordinates))
