"""Formulas: one sympy expression each, evaluated on pint quantities.

A :class:`Formula` is the single source of a relation of the book: the same
expression is typeset in the notebook, substituted with the given numbers, and
evaluated.  Evaluation goes through ``sympy.lambdify`` on pint quantities, so
the unit of the result is *computed*; a formula whose result does not have the
dimension it claims raises :class:`FormulaDimensionError`.

Examples
--------
>>> import sympy as sp
>>> from gyrolab.core.units import Q_
>>> L, g = sp.symbols("L g", positive=True)
>>> period = Formula("T_m", 2 * sp.pi * sp.sqrt(L / g), unit="s", ref="1.3.1")
>>> period.evaluate(L=Q_(1, "m"), g=Q_(9.8062, "m/s^2")).to("s")
<Quantity(2.00645..., 'second')>
>>> period.evaluate(L=Q_(1, "m"))
Traceback (most recent call last):
...
ValueError: formula T_m (1.3.1) needs g; given: L
>>> Formula("T_m", 2 * sp.pi * sp.sqrt(L / g), "s", "1.3.1", domain=(("g", "positive"),)).evaluate(L=Q_(1, "m"), g=Q_(-1, "m/s^2"))
Traceback (most recent call last):
...
ValueError: formula T_m (1.3.1): g = -1 m/s² is not allowed; it needs a positive value
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import pint
import sympy as sp

from gyrolab.core.units import unit_latex, ureg

__all__ = ["Formula", "FormulaDimensionError", "DOMAIN_RULES", "quantity_latex"]


class FormulaDimensionError(ValueError):
    """A formula's result does not have the dimension the formula declares."""


def quantity_latex(q: pint.Quantity, unit: str | None = None, digits: int = 4) -> str:
    r"""LaTeX of a quantity with ``digits`` significant digits, e.g. ``5.787\cdot 10^{33}\ \text{кг}…``.

    Examples
    --------
    >>> from gyrolab.core.units import Q_
    >>> quantity_latex(Q_(5.7867e33, "kg*m^2/s"))
    '5.787 \\cdot 10^{33}\\ \\text{кг}\\cdot\\text{м}^{2}\\cdot\\text{с}^{-1}'
    >>> quantity_latex(Q_(84.45, "min"))
    '84.45\\ \\text{хв}'
    """
    if unit is not None:
        q = q.to(unit)
    x = float(q.magnitude)
    unit_tex = unit_latex(q.units)  # angles are dimensionless for pint but still have a unit to show
    return number_latex(x, digits) + (r"\ " + unit_tex if unit_tex else "")


def number_latex(x: float, digits: int = 4) -> str:
    r"""A number with ``digits`` significant digits; powers of ten as ``\cdot 10^{n}`` outside [0.01, 1e5).

    Whole numbers below 10⁵ are written without decimals (``1``, ``6378``).
    """
    if x == 0:
        return "0"
    if float(x).is_integer() and abs(x) < 1e5:
        return str(int(x))
    exp = int(np.floor(np.log10(abs(x))))
    if -2 <= exp < 5:
        decimals = max(digits - 1 - exp, 0)
        return f"{x:.{decimals}f}"
    mantissa = x / 10.0**exp
    if round(abs(mantissa), digits - 1) >= 10:
        mantissa /= 10
        exp += 1
    return f"{mantissa:.{digits - 1}f} \\cdot 10^{{{exp}}}"


def _latitude_deg(q) -> np.ndarray:
    return np.asarray(q.to("deg").magnitude)


#: Rules a formula may impose on a parameter: name → (test on the quantity, what is allowed).
DOMAIN_RULES = {
    "positive": (lambda q: np.all(np.asarray(q.magnitude) > 0), "a positive value"),
    "nonzero": (lambda q: np.all(np.asarray(q.magnitude) != 0), "a nonzero value"),
    "latitude": (lambda q: np.all(np.abs(_latitude_deg(q)) <= 90), "a latitude in [−90°, 90°]"),
    "acute": (lambda q: np.all(np.abs(_latitude_deg(q)) < 90), "an angle strictly between −90° and 90°"),
    "off_pole": (
        lambda q: np.all(np.abs(_latitude_deg(q)) < 90),
        "a latitude strictly between −90° and 90° (the formula divides by cos φ, which is 0 at a pole)",
    ),
}


@dataclass(frozen=True)
class Formula:
    r"""A named relation ``symbol = expr`` with the unit of its result.

    Parameters
    ----------
    symbol : str
        Name of the result (LaTeX-friendly, e.g. ``"T_m"``).
    expr : sympy.Expr
        The right-hand side; its free symbols are the parameters.
    unit : str
        The unit the result is expressed in (its dimension is checked).
    ref : str
        Where the book states it (equation number or section).
    description_uk : str
        What the result is, in Ukrainian.
    domain : tuple of (parameter, rule) pairs
        Values a parameter may take, checked before evaluating; rules are the keys of
        :data:`DOMAIN_RULES` (``("H", "positive")``, ``("varphi", "off_pole")``).
    condition_uk : str
        When the formula holds (the approximation it rests on), in Ukrainian.
    lhs_latex : str
        How to typeset the left-hand side when the symbol's own LaTeX would mislead
        (a ratio ``\omega_1'/\omega_1`` stored under the result name ``omega_1``).
    """

    symbol: str
    expr: sp.Expr
    unit: str
    ref: str = ""
    description_uk: str = ""
    domain: tuple = field(default=(), compare=False)
    condition_uk: str = field(default="", compare=False)
    lhs_latex: str = field(default="", compare=False)

    @cached_property
    def parameters(self) -> tuple[sp.Symbol, ...]:
        """Free symbols of the expression, sorted by name."""
        return tuple(sorted(self.expr.free_symbols, key=lambda s: s.name))

    @cached_property
    def _numeric(self):
        return sp.lambdify(self.parameters, self.expr, modules="numpy")

    @property
    def lhs(self) -> sp.Symbol:
        return sp.Symbol(self.symbol)

    def _label(self) -> str:
        return f"formula {self.symbol}" + (f" ({self.ref})" if self.ref else "")

    def evaluate(self, **values: pint.Quantity) -> pint.Quantity:
        """Evaluate on quantities given by parameter name; returns a quantity in :attr:`unit`.

        Raises
        ------
        ValueError
            If a parameter is missing.
        TypeError
            If a value is not a pint quantity.
        FormulaDimensionError
            If the result's dimension differs from :attr:`unit`'s.
        """
        names = [s.name for s in self.parameters]
        missing = [n for n in names if n not in values]
        if missing:
            raise ValueError(f"{self._label()} needs {', '.join(missing)}; given: {', '.join(sorted(values)) or 'nothing'}")
        args = []
        for n in names:
            v = values[n]
            if not isinstance(v, pint.Quantity):
                raise TypeError(f"{self._label()}: {n} must be a pint Quantity, got {type(v).__name__} {v!r}")
            args.append(v)
        self._check_domain(values)
        result = self._numeric(*args)
        if not isinstance(result, pint.Quantity):
            result = ureg.Quantity(result, "dimensionless")
        if not result.is_compatible_with(self.unit):
            raise FormulaDimensionError(
                f"{self._label()}: the result has dimension {result.dimensionality}, "
                f"but the formula claims {self.unit} ({ureg.Quantity(1, self.unit).dimensionality})"
            )
        return result.to(self.unit)

    def _check_domain(self, values) -> None:
        for name, rule in self.domain:
            test, allowed = DOMAIN_RULES[rule]
            if name in values and not test(values[name]):
                raise ValueError(f"{self._label()}: {name} = {values[name]:~P} is not allowed; it needs {allowed}")

    @cached_property
    def _latex_template(self) -> str:
        """The expression's LaTeX with each parameter as a placeholder token (typeset once, filled per call)."""
        names = {s: f"\\gyrolabslot{{{i}}}" for i, s in enumerate(self.parameters)}
        return sp.latex(self.expr, symbol_names=names)

    @cached_property
    def _expr_latex(self) -> str:
        return sp.latex(self.expr)

    def latex(self) -> str:
        """``symbol = expr`` in LaTeX."""
        return f"{self.lhs_latex or sp.latex(self.lhs)} = {self._expr_latex}"

    def substitution_latex(self, values: dict) -> str:
        """The right-hand side with every parameter replaced by its value in SI units.

        SI throughout, so that the arithmetic of the substitution can be followed by hand.
        """
        out = self._latex_template
        for i, s in enumerate(self.parameters):
            q = values[s.name].to_base_units()
            text = rf"\left({quantity_latex(q)}\right)"
            out = out.replace(f"\\gyrolabslot{{{i}}}", text)
        return out
