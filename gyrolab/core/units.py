"""Units at the boundary: one pint registry for the whole package.

Inside gyrolab every formula works on :class:`pint.Quantity` values, so that a
formula that is dimensionally wrong fails loudly instead of returning a number
in the wrong unit.  This module owns the registry and the Ukrainian spelling of
units used in the book.

Examples
--------
>>> from gyrolab.core.units import Q_, unit_latex
>>> Q_(1, "min").to("s")
<Quantity(60, 'second')>
>>> unit_latex("kg*m^2/s")
'\\\\text{кг}\\\\cdot\\\\text{м}^{2}\\\\cdot\\\\text{с}^{-1}'
"""
from __future__ import annotations

import pint

__all__ = ["ureg", "Q_", "as_quantity", "unit_latex", "unit_text", "magnitude_in", "superscript", "UK_UNIT_NAMES"]

ureg = pint.UnitRegistry()
ureg.formatter.default_format = "~P"
Q_ = ureg.Quantity

#: Ukrainian abbreviations of the base and derived units used in the book.
UK_UNIT_NAMES = {
    "meter": "м",
    "kilometer": "км",
    "centimeter": "см",
    "second": "с",
    "millisecond": "мс",
    "minute": "хв",
    "hour": "год",
    "day": "діб",
    "kilogram": "кг",
    "gram": "г",
    "radian": "рад",
    "degree": "°",
    "newton": "Н",
    "joule": "Дж",
    "metric_ton": "т",
    "revolutions_per_minute": "об/хв",
    "arcsecond": "″",
    "arcminute": "′",
    "hertz": "Гц",
    "year": "р.",
    "watt": "Вт",
}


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
            f"{name} must be a number, a string with a unit or a pint Quantity, "
            f"got {type(value).__name__} {value!r}"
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


def _unit_parts(unit):
    u = ureg.Unit(unit) if isinstance(unit, str) else unit
    return [(str(name), int(power) if float(power).is_integer() else power) for name, power in u._units.items()]


def unit_latex(unit) -> str:
    """LaTeX of a unit with Ukrainian abbreviations, negative powers written out.

    Examples
    --------
    >>> unit_latex("m/s^2")
    '\\\\text{м}\\\\cdot\\\\text{с}^{-2}'
    >>> unit_latex("dimensionless")
    ''
    """
    parts = []
    for name, power in _unit_parts(unit):
        text = UK_UNIT_NAMES.get(name, name)
        parts.append(rf"\text{{{text}}}" + ("" if power == 1 else f"^{{{power}}}"))
    return r"\cdot".join(parts)


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def superscript(text) -> str:
    """Digits and minus signs as superscripts, for plain-text powers: ``superscript(-11)`` → ``'⁻¹¹'``.

    >>> "10" + superscript(-11)
    '10⁻¹¹'
    """
    return str(text).translate(_SUPERSCRIPT)


def unit_text(unit) -> str:
    """Plain-text unit with Ukrainian abbreviations, e.g. ``кг·м²/с``.

    Examples
    --------
    >>> unit_text("kg*m^2/s")
    'кг·м²·с⁻¹'
    """
    parts = []
    for name, power in _unit_parts(unit):
        text = UK_UNIT_NAMES.get(name, name)
        parts.append(text + ("" if power == 1 else superscript(power)))
    return "·".join(parts)
