"""Dimensions of symbolic equations: every additive term of an equation of motion checked by pint.

:func:`unit_of` gives the unit of a sympy expression from the units of its symbols (a coordinate's
derivatives divide by seconds; sin, cos and their arguments are dimensionless); :func:`check_dimensions`
checks that every term of an equation has the dimension the equation claims, and raises
:class:`TermDimensionError` naming the first term that does not.
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.formula import FormulaDimensionError
from gyrolab.core.units import Q_

__all__ = [
    "TermDimensionError",
    "EnergyDimensionError",
    "MissingUnitError",
    "unit_of",
    "check_dimensions",
    "pretty_unit",
]


class TermDimensionError(FormulaDimensionError):
    """An additive term of an equation does not have the dimension of the equation."""


class EnergyDimensionError(FormulaDimensionError):
    """A kinetic or potential energy that is not an energy."""


class MissingUnitError(KeyError):
    """A symbol whose unit was not given."""

    def __str__(self):  # KeyError would quote the message
        return str(self.args[0])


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
    gyrolab.mechanics.dimensions.TermDimensionError: t + x: x has dimension [length] (m), but t has [time] (s)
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
                raise TermDimensionError(
                    f"{expr}: the exponent {expr.exp} has dimension {exponent_unit.dimensionality}"
                )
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
                    f"{expr}: {a} has dimension {v.dimensionality} ({_unit_str(v)}), but {first} has "
                    f"{u.dimensionality} ({_unit_str(u)})"
                )
        return u
    if isinstance(expr, sp.Function):
        for a in expr.args:
            v = unit_of(a, units)
            if not v.dimensionless:
                raise TermDimensionError(
                    f"{expr}: the argument {a} of {expr.func} has dimension {v.dimensionality}, must be dimensionless"
                )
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
    gyrolab.mechanics.dimensions.TermDimensionError: рівняння для α: the term J*Derivative(alpha(t), t) has dimension
    kg·m²·rad/s, i.e. N·m·s, expected N*m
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
                raise TermDimensionError(f"{name}: the term {term} has dimension {pretty_unit(u)}, expected {expected}")
            out.append((term, u.units))
    return out


def pretty_unit(q) -> str:
    """A unit for an error message: SI base units, then the same in N·m·s when that is what it is."""
    base = q.to_base_units()
    text = f"{base.units:~P}" or "1"
    for name in ("N*m*s", "N*m", "N*s", "J", "N"):
        if base.is_compatible_with(name) and not Q_(1, name).dimensionless:
            return f"{text}, i.e. {name.replace('*', '·')}"
    return text
