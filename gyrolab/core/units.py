"""Units at the boundary: one pint registry for the whole package.

Inside gyrolab every formula works on :class:`pint.Quantity` values, so that a
formula that is dimensionally wrong fails loudly instead of returning a number
in the wrong unit.  This module owns the registry; how a unit is written for a
reader (Ukrainian names, powers as superscripts) is :mod:`gyrolab.core.notation.units`.

Examples
--------
>>> from gyrolab.core.units import Q_
>>> Q_(1, "min").to("s")
<Quantity(60, 'second')>
"""

from __future__ import annotations

import functools

import pint

__all__ = ["ureg", "Q_", "as_quantity", "magnitude_in"]


class _Registry(pint.UnitRegistry):
    """pint's registry, with a compound unit string («kg*m^2», «rad/s») and a scaled one («1e-4 kg*m^2», a table
    column's unit) parsed once, not at every use.

    pint keeps what it parsed, but reads it back only for a string that is one unit's name (its issue #1097: a
    context could define the unit later); so ``Q_(x, "kg*m^2")`` and ``q.to("rad/s")`` tokenize the string every
    time, and ``parse_expression`` evaluates its tree every time.  gyrolab defines no unit and uses no context, so
    what a string parses to never changes: it is kept, for the last :data:`_PARSED` strings of each kind, and
    ``parse_expression`` hands out a new quantity each call (never the kept one, which nobody can change).
    """

    def _parse_units_as_container(self, input_string, as_delta=True, case_sensitive=True):
        return _parsed(self, input_string, as_delta, case_sensitive)

    def parse_expression(self, input_string, case_sensitive=None, **values):
        if values or not isinstance(input_string, str):
            return super().parse_expression(input_string, case_sensitive, **values)
        magnitude, units = _expression(self, input_string, case_sensitive)
        return magnitude if units is None else self.Quantity(magnitude, units)


#: How many strings :class:`_Registry` keeps parsed, of each kind: the course writes a few hundred; a student's
#: typed units (``parse_expression`` in gyrolab.teach.typed) pass here too, and cannot grow it past this.
_PARSED = 4096


@functools.lru_cache(maxsize=_PARSED)
def _parsed(registry, input_string, as_delta, case_sensitive):
    return pint.UnitRegistry._parse_units_as_container(registry, input_string, as_delta, case_sensitive)


@functools.lru_cache(maxsize=_PARSED)
def _expression(registry, input_string, case_sensitive):
    """``(magnitude, units container)`` of a parsed expression, or ``(number, None)`` where it is a bare number."""
    q = pint.UnitRegistry.parse_expression(registry, input_string, case_sensitive)
    return (q.magnitude, q._units) if isinstance(q, pint.Quantity) else (q, None)


ureg = _Registry()
ureg.formatter.default_format = "~P"
Q_ = ureg.Quantity


def as_quantity(value, unit: str | None = None, *, name: str = "value") -> pint.Quantity:
    """Return ``value`` as a quantity, parsing strings such as ``"10 cm"``.

    Parameters
    ----------
    value : pint.Quantity, str or float
        A quantity, a string with a unit, or a plain number (then ``unit`` is required).
    unit : str, optional
        The unit of a plain number, and the dimension a quantity must have.
    name : str
        Used in error messages.

    Raises
    ------
    TypeError
        If ``value`` is neither a number, a string nor a quantity.
    ValueError
        If the dimension does not match ``unit``.

    Examples
    --------
    >>> as_quantity("10 cm", "m").to("m")
    <Quantity(0.1, 'meter')>
    >>> as_quantity(2.0, "kg")
    <Quantity(2.0, 'kilogram')>
    """
    if isinstance(value, str):
        q = ureg.Quantity(value)
    elif isinstance(value, pint.Quantity):
        q = value
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        if unit is None:
            raise TypeError(f"{name}={value!r} is a bare number; give it a unit")
        q = Q_(float(value), unit)
    else:
        raise TypeError(
            f"{name} must be a number, a string with a unit or a pint Quantity, got {type(value).__name__} {value!r}"
        )
    if unit is not None and not q.is_compatible_with(unit):
        raise ValueError(
            f"{name}={q:~P} has the wrong dimension: expected a quantity in {unit} "
            f"({ureg.Quantity(1, unit).dimensionality}), got {q.dimensionality}"
        )
    return q


def magnitude_in(q: pint.Quantity, unit: str) -> float:
    """Magnitude of ``q`` in ``unit``, where ``unit`` may carry a scale ("1e37 kg*m^2").

    Examples
    --------
    >>> magnitude_in(Q_(7.9e37, "kg*m^2"), "1e37 kg*m^2")
    7.9
    """
    scale = ureg.parse_expression(unit)
    return float((q / scale).to("dimensionless").magnitude)
