"""Composing equations of motion (practicum, section 3; tasks 3.4–3.6), step by step and checked.

Three ways, all on a :class:`~gyrolab.bodies.BodySystem`:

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
>>> from gyrolab.bodies import dotted, gimbal_gyroscope
>>> eom = lagrange_equations(LagrangeModel.from_system(gimbal_gyroscope()))
>>> print(dotted(eom.equation("beta")))
Eq(-J*\\dot{\\alpha}*\\dot{\\gamma}*cos(beta) + \\ddot{\\beta}*(J_1Y + J_e) + \\dot{\\alpha}**2*(-J + J_1X - J_1Z + J_e)*sin(beta)*cos(beta), Q_beta)
>>> eom.equation("delta")
Traceback (most recent call last):
...
gyrolab.lagrange.UnknownCoordinateError: 'delta' is not a generalized coordinate of this model; its coordinates are: alpha, beta, gamma
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import sympy as sp

from .bodies import (
    GIMBAL_INERTIAS,
    J_AXIAL,
    J_E,
    MASS,
    OFFSET,
    BodySystem,
    cross,
    dotted,
    gimbal_gyroscope,
    symmetric_top,
    table_sequence,
    tidy,
)
from .cache import disk_cached
from .derivation import Derivation, DerivationError
from .formula import FormulaDimensionError
from .rotations import AXIS_NAMES, FRAME_NAMES, GIMBAL_AXIS_NAMES, RotationSequence, matrix_trig_zero, trig_zero
from .units import Q_

__all__ = [
    "TermDimensionError",
    "EnergyDimensionError",
    "MissingUnitError",
    "UnknownCoordinateError",
    "unit_of",
    "check_dimensions",
    "Load",
    "generalized_forces",
    "load_moment",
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
    "gimbal_loads",
    "gimbal_euler_ishlinsky",
    "gimbal_inertia_coefficients",
    "j2_evidence",
    "j2_erratum_text",
    "task_3_4",
    "task_3_5",
    "task_3_6",
    "benchmark_gimbal",
    "H",
]

#: The proper angular momentum of a rotor, H = J ω_z, as a function of time.
H = sp.Function("H")


# --- dimensions ------------------------------------------------------------------------------------
class TermDimensionError(FormulaDimensionError):
    """An additive term of an equation does not have the dimension of the equation."""


class EnergyDimensionError(FormulaDimensionError):
    """A kinetic or potential energy that is not an energy."""


class MissingUnitError(KeyError):
    """A symbol whose unit was not given."""

    def __str__(self):  # KeyError would quote the message
        return str(self.args[0])


class UnknownCoordinateError(ValueError):
    """A generalized coordinate that the model does not have."""


def _lookup_unit(expr, units):
    for key in (expr, getattr(expr, "func", None), str(expr), getattr(getattr(expr, "func", None), "__name__", None)):
        if key is not None and key in units:
            return Q_(1, units[key])
    raise MissingUnitError(f"no unit given for {expr}; known: {', '.join(sorted(str(k) for k in units))}")


def unit_of(expr, units: dict):
    """The unit of a sympy expression as a pint quantity of magnitude 1, computed by the units system.

    ``units`` maps symbols and angle functions (or their names) to unit strings.  Sums must be of one
    dimension, arguments of sin, cos … dimensionless, a derivative d/dt divides by the unit of t.

    >>> x, t = sp.symbols("x t")
    >>> unit_of(sp.Symbol("m") * sp.Derivative(sp.Function("x")(t), t, 2), {"m": "kg", "x": "m", t: "s"}).units
    <Unit('kilogram * meter / second ** 2')>
    >>> unit_of(x + t, {x: "m", t: "s"})
    Traceback (most recent call last):
    ...
    gyrolab.lagrange.TermDimensionError: t + x: x has dimension [length] (m), but t has [time] (s)
    """
    expr = sp.sympify(expr)
    if expr.is_Number or expr in (sp.pi, sp.E):
        return Q_(1, "dimensionless")
    if isinstance(expr, (sp.Symbol, sp.core.function.AppliedUndef)):
        return _lookup_unit(expr, units)
    if isinstance(expr, sp.Derivative):
        u = unit_of(expr.expr, units)
        for v, n in expr.variable_count:
            u = u / unit_of(v, units) ** int(n)
        return u
    if expr.is_Mul:
        u = Q_(1, "dimensionless")
        for a in expr.args:
            u = u * unit_of(a, units)
        return u
    if expr.is_Pow:
        if not expr.exp.is_Number:
            exponent_unit = unit_of(expr.exp, units)
            if not exponent_unit.dimensionless:
                raise TermDimensionError(f"{expr}: the exponent {expr.exp} has dimension {exponent_unit.dimensionality}")
            base = unit_of(expr.base, units)
            if not base.dimensionless:
                raise TermDimensionError(f"{expr}: a dimensional base {expr.base} with a symbolic exponent")
            return Q_(1, "dimensionless")
        return unit_of(expr.base, units) ** float(expr.exp)
    if expr.is_Add:
        first, *rest = expr.args
        u = unit_of(first, units)
        for a in rest:
            v = unit_of(a, units)
            if not v.is_compatible_with(u):
                raise TermDimensionError(
                    f"{expr}: {a} has dimension {v.dimensionality} ({_unit_str(v)}), but {first} has {u.dimensionality} ({_unit_str(u)})"
                )
        return u
    if isinstance(expr, sp.Function):
        for a in expr.args:
            v = unit_of(a, units)
            if not v.dimensionless:
                raise TermDimensionError(f"{expr}: the argument {a} of {expr.func} has dimension {v.dimensionality}, must be dimensionless")
        return Q_(1, "dimensionless")
    raise TypeError(f"cannot find the unit of {expr!r} ({type(expr).__name__})")


def _unit_str(q) -> str:
    return f"{q.to_base_units().units:~P}" or "1"


def check_dimensions(equation, units: dict, expected: str, *, name: str = "equation") -> list:
    """Verify that every additive term of both sides of ``equation`` has the dimension of ``expected``.

    Returns ``(term, unit)`` pairs; raises :class:`TermDimensionError` naming the first wrong term.

    >>> J, t = sp.Symbol("J"), sp.Symbol("t")
    >>> a = sp.Function("alpha")(t)
    >>> u = {J: "kg*m^2", a: "rad", t: "s", "M": "N*m"}
    >>> [str(unit) for _, unit in check_dimensions(sp.Eq(J * a.diff(t, 2), sp.Symbol("M")), u, "N*m")]
    ['kg·m²·rad/s²', 'm·N']
    >>> check_dimensions(sp.Eq(J * a.diff(t, 2) + J * a.diff(t), sp.Symbol("M")), u, "N*m", name="рівняння для α")
    Traceback (most recent call last):
    ...
    gyrolab.lagrange.TermDimensionError: рівняння для α: the term J*Derivative(alpha(t), t) has dimension kg·m²·rad/s, i.e. N·m·s, expected N*m
    """
    target = Q_(1, expected)
    sides = (equation.lhs, equation.rhs) if isinstance(equation, sp.Equality) else (equation,)
    out = []
    for side in sides:
        for term in sp.Add.make_args(side):
            if term == 0:
                continue
            u = unit_of(term, units)
            if not u.is_compatible_with(target):
                raise TermDimensionError(f"{name}: the term {term} has dimension {_pretty(u)}, expected {expected}")
            out.append((term, u.units))
    return out


def _pretty(q) -> str:
    """A unit for an error message: SI base units, then the same in N·m·s when that is what it is."""
    base = q.to_base_units()
    text = f"{base.units:~P}" or "1"
    for name in ("N*m*s", "N*m", "N*s", "J", "N"):
        if base.is_compatible_with(name) and not Q_(1, name).dimensionless:
            return f"{text}, i.e. {name.replace('*', '·')}"
    return text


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

    >>> from gyrolab.bodies import gimbal_gyroscope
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
        return [check_dimensions(eq, self.units, self.expected_unit, name=f"{self.method}, рівняння для {_name(l)}")
                for eq, l in zip(self.equations, self.labels)]

    def _repr_markdown_(self) -> str:
        system = r" \\ ".join(f"{sp.latex(dotted(a))} &= {sp.latex(dotted(b))}" for a, b in zip(self.lhs, self.rhs))
        return self.derivation._repr_markdown_() + f"\n**{self.method}: система рівнянь**\n\n$$ \\begin{{aligned}} {system} \\end{{aligned}} $$\n"

    def __repr__(self) -> str:
        return f"{self.method}:\n" + "\n".join(f"  {sp.sstr(dotted(e))}" for e in self.equations)


def _name(label) -> str:
    return label.func.__name__ if isinstance(label, sp.core.function.AppliedUndef) else str(label)


def _index(labels, label) -> int:
    wanted = _name(label) if not isinstance(label, str) else label.strip()
    for k, l in enumerate(labels):
        if _name(l) == wanted or l == label:
            return k
    raise UnknownCoordinateError(
        f"{wanted!r} is not a generalized coordinate of this model; its coordinates are: {', '.join(_name(l) for l in labels)}"
    )


def _checked(d: Derivation, text: str, shown, raw, compact) -> None:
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
                raise EnergyDimensionError(f"the {label} = {expr} has dimension {_pretty(u)}, expected J (kg·m²/s²)")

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
    d.step("кінетична енергія через узагальнені координати і швидкості", sp.Eq(_symbol(Tn), dotted(model.kinetic)))
    d.step("потенціальна енергія", sp.Eq(_symbol(Pn), dotted(model.potential)))
    t = model.t
    lhs, rhs, steps = [], [], {}
    for q in qs:
        qn = sp.latex(sp.Symbol(_name(q)))
        rate = q.diff(t)
        raw = model.kinetic.diff(rate)
        p = tidy(raw)
        _checked(d, f"частинна похідна від ${Tn}$ за узагальненою швидкістю $\\dot{{{qn}}}$",
                 sp.Eq(_symbol(rf"\frac{{\partial {Tn}}}{{\partial \dot{{{qn}}}}}"), dotted(p)), raw, p)
        raw_dt = p.diff(t)
        p_dt = tidy(raw_dt)
        _checked(d, "повна похідна цього виразу за часом",
                 sp.Eq(_symbol(rf"\frac{{d}}{{dt}}\frac{{\partial {Tn}}}{{\partial \dot{{{qn}}}}}"), dotted(p_dt)), raw_dt, p_dt)
        raw_q = model.kinetic.diff(q)
        p_q = tidy(raw_q)
        _checked(d, f"частинна похідна від ${Tn}$ за узагальненою координатою ${qn}$",
                 sp.Eq(_symbol(rf"\frac{{\partial {Tn}}}{{\partial {qn}}}"), dotted(p_q)), raw_q, p_q)
        raw_pi = model.potential.diff(q)
        pi_q = tidy(raw_pi)
        _checked(d, f"частинна похідна від ${Pn}$ за ${qn}$",
                 sp.Eq(_symbol(rf"\frac{{\partial {Pn}}}{{\partial {qn}}}"), dotted(pi_q)), raw_pi, pi_q)
        left = tidy(p_dt - p_q + pi_q)
        _checked(d, f"рівняння для координати ${qn}$: зводимо подібні члени",
                 sp.Eq(dotted(left), dotted(model.forces[q])), p_dt - p_q + pi_q, left)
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
def moment_law(K: sp.Matrix, omega: sp.Matrix, moment, t, *, axes=("X", "Y", "Z"), frame: str = "P",
               units: dict | None = None, title: str | None = None) -> EquationsOfMotion:
    """(3.10)/(3.11): d̃K/dt + ω_F × K = M in projections on the axes of a frame F.

    ``K`` and ``moment`` are projections on F, ``omega`` the angular velocity of F on its own axes
    (zero for the fixed frame: then the law is dK/dt = M).
    """
    d = Derivation(title or f"Закон моментів в осях {frame} (3.10)")
    moment = sp.Matrix(moment)
    d.step(f"проєкції моменту імпульсу на осі {frame}", sp.Eq(_symbol(rf"\mathbf{{K}}_{{{frame}}}"), dotted(K)))
    d.step(f"кутова швидкість осей {frame}", sp.Eq(_symbol(rf"\boldsymbol{{\omega}}^{{{frame}}}"), dotted(omega)))
    raw_local = K.diff(t)
    local = tidy(raw_local)
    _checked(d, "локальна похідна: похідні від проєкцій", sp.Eq(_symbol(r"\frac{\tilde d \mathbf{K}}{dt}"), dotted(local)), raw_local, local)
    raw_transport = cross(omega, K)
    transport = tidy(raw_transport)
    _checked(d, r"переносна складова $\boldsymbol{\omega}\times\mathbf{K}$ (2.12)",
             sp.Eq(_symbol(r"\boldsymbol{\omega}\times\mathbf{K}"), dotted(transport)), raw_transport, transport)
    lhs = tidy(local + transport)
    _checked(d, f"рівняння (3.11) в проєкціях на осі {', '.join(axes)}", sp.Eq(dotted(lhs), dotted(moment)), local + transport, lhs)
    return EquationsOfMotion(d.title, tuple(axes), tuple(lhs), tuple(moment), d, units or {}, "N*m")


def projected_moment_law(system: BodySystem, bodies, frame: int, axis: int, loads, reaction=None, *, d: Derivation | None = None,
                         text: str = ""):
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
        _checked(d, text, sp.Eq(dotted(lhs), dotted(rhs)), raw, lhs)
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
    for i in range(len(lhs)):  # terms without accelerations or rates (gravity, eliminated moments) go to the right, as the book has them
        moved = sum((a for a in sp.Add.make_args(lhs[i]) if not a.atoms(sp.Derivative)), sp.Integer(0))
        lhs[i], rhs[i] = tidy(lhs[i] - moved), tidy(rhs[i] - moved)
    units = dict(eom.units)
    units[H] = "N*m*s"
    d = Derivation(f"{eom.method}: через власний кінетичний момент H")
    d.step("власний кінетичний момент ротора", sp.Eq(sp.Symbol("H"), dotted(J * w_fig)))
    out = EquationsOfMotion(eom.method + ", через H", eom.labels, tuple(lhs), tuple(rhs), d, units, eom.expected_unit)
    for eq, label in zip(out.equations, out.labels):
        d.step(f"рівняння для {sp.latex(sp.Symbol(_name(label)))}", dotted(eq))
    return out


# --- equivalence of derived systems ---------------------------------------------------------------------
def equations_equivalent(a: sp.Matrix, b: sp.Matrix, transform: sp.Matrix) -> bool:
    """Whether residuals ``a`` equal ``transform · b`` identically (an exact trigonometric test)."""
    return matrix_trig_zero(sp.Matrix(a) - sp.Matrix(transform) * sp.Matrix(b))


def _axis_matrix(system: BodySystem, frame: int) -> sp.Matrix:
    """Columns: the rotation axes n_q (= ∂ω/∂q̇ of the last frame) on ``frame``; Lagrange's equations are n_qᵀ·(moment law)."""
    w = system.chain.angular_velocity(frame, system.t, of=3)
    return sp.Matrix.hstack(*(w.diff(q.diff(system.t)) for q in system.coordinates))


# --- task 3.4: the balanced symmetric gyroscope ------------------------------------------------------------------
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
            system.angular_momentum(frame=frame), system.frame_omega(frame), system.to_frame(M_K, 2, frame), system.t,
            axes=tuple(AXIS_NAMES[frame]), frame=FRAME_NAMES[frame], units=units,
            title=f"Закон моментів в осях {FRAME_NAMES[frame]} ({' '.join(AXIS_NAMES[frame])})",
        )
    lagrange = lagrange_equations(LagrangeModel.from_system(system, loads=[Load("тіло", MOMENTS_K, 2)]))
    A = system.chain_t
    agree = {
        "S = A^{SK} K": equations_equivalent(forms[0].residuals, forms[2].residuals, A.dcm_between(0, 2)),
        "S = A^{SP} P": equations_equivalent(forms[0].residuals, forms[3].residuals, A.dcm_between(0, 3)),
        "Lagrange = n_q · S": equations_equivalent(lagrange.residuals, forms[0].residuals, _axis_matrix(system, 0).T),
    }
    for eom in (*forms.values(), lagrange):
        eom.check_dimensions()
    return {"system": system, "fixed": forms[0], "companion": forms[2], "rotor": forms[3], "lagrange": lagrange,
            "agree": agree, "axes_determinant": tidy(_axis_matrix(system, 0).det())}


# --- task 3.5: the gyropendulum ----------------------------------------------------------------------------------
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
    law = moment_law(system.rotational_angular_momentum(body, 2), system.frame_omega(2), rhs, system.t,
                     axes=tuple(AXIS_NAMES[2]), frame="K", units=units,
                     title="Закон моментів в супутніх осях K (3.10) з моментом сили тяжіння і сили інерції полюса")
    agree = equations_equivalent(gilbert.residuals, law.residuals, _axis_matrix(system, 2).T)
    gilbert.check_dimensions()
    law.check_dimensions()
    return {"system": system, "gilbert": gilbert, "moment_law": law, "agree": agree,
            "spin_form": spin_form(system, gilbert, body.name)}


# --- task 3.6: the gimbal gyroscope ---------------------------------------------------------------------------------
GIMBAL_MOMENTS = sp.symbols("N L R M_st")
#: (4.4)'s reduced moments of inertia, as the derivation gives them (J2 differs from the printed one).
J1, J2, J3 = sp.symbols("J_1 J_2 J_3", positive=True)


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


def gimbal_euler_ishlinsky(system: BodySystem | None = None, loads=None) -> EquationsOfMotion:
    """Task 3.6 by the Euler–Ishlinsky method: the moment law for the rotor, for rotor + inner gimbal in the inner
    gimbal's axes with the bearing reaction of the outer gimbal (no component along the inner axis), and for the
    outer gimbal about the outer axis; the reaction is eliminated."""
    system = system or gimbal_gyroscope()
    loads = loads if loads is not None else gimbal_loads()
    outer, inner, rotor = system.bodies
    reaction = sp.Matrix([sp.Symbol("N_{x_1}"), 0, sp.Symbol("N_{z_1}")])
    d = Derivation("Гіроскоп у кардановому підвісі: спосіб Ейлера–Ішлинського")
    d.step("реакція зовнішньої рамки на внутрішню: підшипники внутрішньої осі не передають моменту навколо неї",
           sp.Eq(_symbol(r"\mathbf{N}_{1}"), reaction))
    h_l, h_r = projected_moment_law(system, [rotor], 2, 3, loads, d=d, text="ротор: проєкція закону моментів на головну вісь z₁")
    e = [projected_moment_law(system, [inner, rotor], 2, k, loads, reaction) for k in (1, 2, 3)]
    for k, (l_, r_) in enumerate(e):
        d.step(f"ротор і внутрішня рамка, осі внутрішньої рамки: проєкція на {GIMBAL_AXIS_NAMES[2][k]}", sp.Eq(dotted(l_), dotted(r_)))
    solved = sp.solve([sp.Eq(e[0][0], e[0][1]), sp.Eq(e[2][0], e[2][1])], list(reaction[::2]), dict=True)[0]
    d.step("реакції з проєкцій на x₁ і z₁", sp.Eq(reaction, dotted(reaction.subs(solved))))
    back = -system.to_frame(reaction, 2, 1)
    a_l, a_r = projected_moment_law(system, [outer], 1, 1, loads, back)
    d.step("зовнішня рамка навколо зовнішньої осі x₂, з реакцією внутрішньої рамки", sp.Eq(dotted(a_l), dotted(a_r)))
    a_r = a_r.subs(solved)
    moved = tidy(a_l - (a_r - sum((x for x in sp.Add.make_args(sp.expand(a_r)) if not x.atoms(sp.Derivative)), sp.Integer(0))))
    raw_alpha = a_l - a_r
    alpha_l = tidy(moved)
    alpha_r = tidy(alpha_l - raw_alpha)
    _checked(d, "підставляємо реакції: рівняння для α", sp.Eq(dotted(alpha_l), dotted(alpha_r)), raw_alpha, alpha_l - alpha_r)
    units = {**system.units(), **{m: "N*m" for m in GIMBAL_MOMENTS}}
    return EquationsOfMotion(d.title, system.coordinates, (alpha_l, e[1][0], h_l), (alpha_r, e[1][1], h_r), d, units, "N*m")


def _gimbal_moment_law(system: BodySystem, loads) -> EquationsOfMotion:
    """Task 3.6 by the moment law: the whole gyroscope about the outer axis, rotor + inner gimbal about the inner
    axis, the rotor about the main axis — the axes about which the bearings transmit no moment."""
    outer, inner, rotor = system.bodies
    d = Derivation("Гіроскоп у кардановому підвісі: закон моментів")
    eqs = [
        projected_moment_law(system, [outer, inner, rotor], 1, 1, loads, d=d, text="увесь гіроскоп: проєкція на зовнішню вісь x₂"),
        projected_moment_law(system, [inner, rotor], 2, 2, loads, d=d, text="ротор з внутрішньою рамкою: проєкція на внутрішню вісь y₁"),
        projected_moment_law(system, [rotor], 2, 3, loads, d=d, text="ротор: проєкція на головну вісь z₁"),
    ]
    units = {**system.units(), **{m: "N*m" for m in GIMBAL_MOMENTS}}
    return EquationsOfMotion(d.title, system.coordinates, tuple(l for l, _ in eqs), tuple(r for _, r in eqs), d, units, "N*m")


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


def j2_evidence() -> dict:
    """Evidence for the erratum of (4.4): the coefficient of α̇²/2 in T against the printed J₂ = J_1X + J_1Y − J_e.

    >>> e = j2_evidence()
    >>> e["J2"], e["printed_J2"], e["printed_minus_ours"]
    (J_1X - J_1Z + J_e, J_1X + J_1Y - J_e, J_1Y + J_1Z - 2*J_e)
    >>> e["J1_agrees"], e["J3_agrees"], e["A_at_beta_0"]
    (True, True, J_1X + J_2X + J_e)
    """
    c = gimbal_inertia_coefficients()
    J2X, J2Y, J2Z, J1X, J1Y, J1Z = GIMBAL_INERTIAS
    printed = {"J1": J2X + J1Z, "J2": J1X + J1Y - J_E, "J3": J1Y + J_E}
    beta = sp.Function("beta")(sp.Symbol("t"))
    return {
        "A": c["A"], "J1": c["J1"], "J2": c["J2"], "J3": c["J3"],
        "printed_J2": printed["J2"],
        "printed_minus_ours": sp.expand(printed["J2"] - c["J2"]),
        "J1_agrees": sp.expand(printed["J1"] - c["J1"]) == 0,
        "J3_agrees": sp.expand(printed["J3"] - c["J3"]) == 0,
        # at β = 0 every body's x-axis lies along the outer axis: the moment about it is read off directly
        "A_at_beta_0": sp.expand(c["A"].subs(beta, 0)),
    }


def j2_erratum_text() -> str:
    """The evidence as one Ukrainian line, for a text erratum's check function."""
    e = j2_evidence()
    assert not e["printed_minus_ours"] == 0 and e["J1_agrees"] and e["J3_agrees"]
    return (f"з T гіроскопа в кардановому підвісі коефіцієнт при α̇²/2: A(β) = {sp.sstr(e['J1'])} + ({sp.sstr(e['J2'])})·cos²β; "
            f"отже J₂ = {sp.sstr(e['J2'])}, а надруковане J₂ = {sp.sstr(e['printed_J2'])} більше на {sp.sstr(e['printed_minus_ours'])}; "
            f"при β = 0 момент інерції навколо зовнішньої осі A(0) = {sp.sstr(e['A_at_beta_0'])}; J₁ і J₃ збігаються")


def _in_reduced_inertias(expr):
    """Replace the principal moments by J1, J2, J3 of (4.4) (with our J2): J_2X = J1 − J_1Z, J_1X = J2 − J_e + J_1Z, J_1Y = J3 − J_e."""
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
    H*\\dot{\\beta}*cos(beta) - 2*J_2*\\dot{\\alpha}*\\dot{\\beta}*sin(beta)*cos(beta) + \\ddot{\\alpha}*(J_1 + J_2*cos(beta)**2)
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
    return {"system": system, "lagrange": lagrange, "euler_ishlinsky": ishlinsky, "moment_law": law,
            "agree": agree, "spin_form": spun, "reduced": reduced, "inertias": gimbal_inertia_coefficients(system)}


# --- speed --------------------------------------------------------------------------------------------------------
def _mechanics_gimbal():
    """The gimbal gyroscope in sympy.physics.mechanics, and its LagrangesMethod (for the benchmark and the tests)."""
    from sympy.physics.mechanics import LagrangesMethod, Lagrangian, Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

    a, b, c = dynamicsymbols("alpha beta gamma")
    J2X, J2Y, J2Z, J1X, J1Y, J1Z = GIMBAL_INERTIAS
    base, outer, inner, rotor = (ReferenceFrame(n) for n in ("C", "F2", "F1", "R"))
    outer.orient_axis(base, base.x, a)
    inner.orient_axis(outer, outer.y, b)
    rotor.orient_axis(inner, inner.z, c)
    O = Point("O")
    O.set_vel(base, 0)
    bodies = [
        RigidBody("outer", O, outer, 0, (inertia(outer, J2X, J2Y, J2Z), O)),
        RigidBody("inner", O, inner, 0, (inertia(inner, J1X, J1Y, J1Z), O)),
        RigidBody("rotor", O, rotor, 0, (inertia(rotor, J_E, J_E, J_AXIAL), O)),
    ]
    N, L, R, M_st = GIMBAL_MOMENTS
    loads = [(outer, N * base.x - L * outer.y), (inner, L * outer.y - R * inner.z), (rotor, (R + M_st) * inner.z)]
    lm = LagrangesMethod(Lagrangian(base, *bodies), [a, b, c], forcelist=loads, frame=base)
    return lm


def benchmark_gimbal(repeat: int = 3) -> dict:
    """Time our derivation of the gimbal gyroscope's equations (with every check) against LagrangesMethod.

    Returns the best of ``repeat`` runs in seconds for each, and ``ratio`` = ours / LagrangesMethod.
    The target is ours ≤ 3 s.
    """
    ours, theirs = [], []
    for _ in range(repeat):
        start = time.perf_counter()
        eom = lagrange_equations(LagrangeModel.from_system(gimbal_gyroscope(), loads=gimbal_loads()))
        eom.check_dimensions()
        ours.append(time.perf_counter() - start)
        start = time.perf_counter()
        _mechanics_gimbal().form_lagranges_equations()
        theirs.append(time.perf_counter() - start)
    return {"ours_s": min(ours), "lagranges_method_s": min(theirs), "ratio": min(ours) / min(theirs)}
