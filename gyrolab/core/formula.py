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
>>> period = Formula("T_m", 2 * sp.pi * sp.sqrt(L / g), unit="s", section="1.3.1")
>>> period.evaluate(L=Q_(1, "m"), g=Q_(9.8062, "m/s^2")).to("s")
<Quantity(2.00645..., 'second')>
>>> period.evaluate(L=Q_(1, "m"))
Traceback (most recent call last):
...
ValueError: formula T_m (1.3.1) needs g; given: L
>>> Formula("T_m", 2 * sp.pi * sp.sqrt(L / g), "s", section="1.3.1", domain=(("g", "positive"),)).evaluate(
...     L=Q_(1, "m"), g=Q_(-1, "m/s^2")
... )
Traceback (most recent call last):
...
ValueError: formula T_m (1.3.1): g = -1 m/s² is not allowed; it needs a positive value

A value that is not a finite number — NaN or infinite, in any unit — is refused wherever it enters, and so is a
result that comes out non-finite (an overflow); a ``domain`` entry may also constrain an expression of several
parameters:

>>> period.evaluate(L=Q_(float("nan"), "m"), g=Q_(9.8062, "m/s^2"))
Traceback (most recent call last):
...
ValueError: formula T_m (1.3.1): L = nan m is not allowed; it needs a finite value (not NaN or infinite)
>>> a, b = sp.symbols("a b")
>>> Formula("x", L / (a - b), "m", domain=((a - b, "nonzero"),)).evaluate(L=Q_(1, "m"), a=Q_(2, ""), b=Q_(2, ""))
Traceback (most recent call last):
...
ValueError: formula x: a - b = 0 is not allowed; it needs a nonzero value

Where the book has a formula is kept in separate fields — the equation ``number`` as printed, the
``section``, the ``task`` whose solution states it, a ``note`` from :data:`NOTES` — and :attr:`Formula.ref`
composes the short citation the views print from them:

>>> exact = Formula("omega_1", L / g, "s", "4.2", section="4.1.1", note="точно")
>>> exact.number, exact.section, exact.note, exact.ref
('4.2', '4.1.1', 'точно', '4.2*')
>>> Formula("T_c", L / g, "s", section="1.3.4", note="як надруковано").ref
'1.3.4 (як надруковано)'
>>> Formula("r", g / L, "1/s", description_uk="відношення", **exact.citation).ref
'4.2*'
>>> Formula("T_m", L / g, "s", "4,9")
Traceback (most recent call last):
...
ValueError: formula T_m: number '4,9' is not an equation number; the allowed form is N.M as printed (digits and one dot,
e.g. '4.9'), or '' for a formula the book does not number
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import pint
import sympy as sp
from sympy.printing.precedence import PRECEDENCE

from gyrolab.core.notation.expressions import expression_latex
from gyrolab.core.notation.numbers import quantity_latex, substituted_unit
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.core.notation.units import unit_text
from gyrolab.core.units import ureg

__all__ = [
    "Formula",
    "FormulaDimensionError",
    "DOMAIN_RULES",
    "NOTES",
    "EQUATION_NUMBER",
    "SECTION_NUMBER",
    "all_finite",
]


class _Value(sp.Symbol):
    """A parameter of a formula replaced by its value in a substitution.

    It sorts as the symbol it replaces (the same name and class key: the factors stay in the formula's order) and
    has a precedence between a sum's and a product's, so that sympy's printer brackets it exactly where a value with
    a unit needs brackets — as a factor of a product and as the base of a power — and nowhere else: not as a term of a
    sum, a function's argument, a numerator or denominator, or under a root sign.
    """

    precedence = (PRECEDENCE["Add"] + PRECEDENCE["Mul"]) // 2
    #: not a bare symbol to the printer, which would bracket a power's base a second time when its TeX holds a ``^``
    is_Symbol = False

    @classmethod
    def class_key(cls):
        return sp.Symbol.class_key()


class FormulaDimensionError(ValueError):
    """A formula's result does not have the dimension the formula declares.

    The message (English) is for a programmer; :attr:`message_uk` says the same to a reader, in the book's units:

    >>> e = FormulaDimensionError("…", ureg.Unit("kg/s^2"), "J")
    >>> e.message_uk
    'дає одиницю кг/с², а мала б дати Дж (кг·м²/с²)'
    """

    def __init__(self, message: str, result_units=None, claimed_unit: str = ""):
        super().__init__(message)
        self.result_units, self.claimed_unit = result_units, claimed_unit

    @property
    def message_uk(self) -> str:
        """What the units checker found, in Ukrainian, for a page: «дає одиницю кг/с², а мала б дати Дж (кг·м²/с²)»."""
        got = "іншу"
        if self.result_units is not None:  # in base units, the radians (a ratio of lengths) left out: ½Mω² is in kg/s²
            base = ureg.Quantity(1, self.result_units).to_base_units().units
            got = unit_text(base / ureg.radian ** base._units.get("radian", 0))
        claimed = unit_text(self.claimed_unit)
        base = unit_text(ureg.Quantity(1, self.claimed_unit).to_base_units().units)
        return f"дає одиницю {got}, а мала б дати {claimed}" + (f" ({base})" if base != claimed else "")


def _check_citation(symbol: str, name: str, value: str, form: re.Pattern, allowed: str) -> None:
    if not isinstance(value, str):
        raise ValueError(f"formula {symbol}: {name} must be a string, got {type(value).__name__} {value!r}")
    if value and not form.fullmatch(value):
        hint = ""
        if name == "number" and SECTION_NUMBER.fullmatch(value):
            hint = f" (it looks like a section: pass section={value!r})"
        elif name == "number" and TASK_REFERENCE.fullmatch(value):
            hint = (
                f" (it looks like a task: pass task={value!r}, or note='точно' for an exact form of "
                f"({value.rstrip('*')}))"
            )
        raise ValueError(
            f"formula {symbol}: {name} {value!r} is not {_ARTICLE[name]}; the allowed form is {allowed}{hint}"
        )


_ARTICLE = {"number": "an equation number", "section": "a section number", "task": "a task reference"}


def _latitude_deg(q) -> np.ndarray:
    return np.asarray(q.to("deg").magnitude)


def all_finite(q) -> bool:
    """Whether every value of a quantity (or number, or array) is a finite real number: not NaN, not ±inf, not complex.

    >>> from gyrolab.core.units import Q_
    >>> all_finite(Q_(3, "km")), all_finite(Q_(float("inf"), "s")), all_finite(Q_(np.array([1.0, np.nan]), "m"))
    (True, False, False)
    """
    m = np.asarray(getattr(q, "magnitude", q))
    if np.iscomplexobj(m):
        return False
    try:
        return bool(np.all(np.isfinite(m.astype(float))))
    except (TypeError, ValueError, OverflowError):  # not a number at all, or an integer beyond any float
        return False


#: Rules a formula may impose on a parameter (or on an expression of its parameters): name → (test on the
#: quantity, what is allowed).  Finiteness is not a rule: every value must be finite, whatever its rule.
DOMAIN_RULES = {
    "positive": (lambda q: np.all(np.asarray(q.magnitude) > 0), "a positive value"),
    "nonnegative": (lambda q: np.all(np.asarray(q.magnitude) >= 0), "a non-negative value"),
    "nonzero": (lambda q: np.all(np.asarray(q.magnitude) != 0), "a nonzero value"),
    "latitude": (lambda q: np.all(np.abs(_latitude_deg(q)) <= 90), "a latitude in [−90°, 90°]"),
    "acute": (lambda q: np.all(np.abs(_latitude_deg(q)) < 90), "an angle strictly between −90° and 90°"),
    "off_pole": (
        lambda q: np.all(np.abs(_latitude_deg(q)) < 90),
        "a latitude strictly between −90° and 90° (the formula divides by cos φ, which is 0 at a pole)",
    ),
    "axis_angle": (
        lambda q: np.all((_latitude_deg(q) >= 0) & (_latitude_deg(q) <= 180)),
        "an angle between two axes, in [0°, 180°]",
    ),
}


#: An equation number as printed: chapter, a dot, the number within the chapter (``"4.9"``, ``"2.19"``).
EQUATION_NUMBER = re.compile(r"[1-9][0-9]*\.[1-9][0-9]*")
#: A section of the book: two or three numbers (``"4.1"``, ``"1.3.4"``).
SECTION_NUMBER = re.compile(r"[1-9][0-9]*(?:\.[1-9][0-9]*){1,2}")
#: A task, starred or not, and optionally its lettered part (``"2.15*"``, ``"1.1 е)"``).
TASK_REFERENCE = re.compile(r"[1-9][0-9]*\.[1-9][0-9]*\*?(?: [а-яєіїґ]\))?")

#: The notes a formula may carry about how it stands to the printed one: note → (what it means, in Ukrainian;
#: how :attr:`Formula.ref` shows it after a section or task; how it shows it after an equation number).
#: The two renderings keep ``ref`` the short citation the views have always printed.
NOTES = {
    "виправлено": ("виправлено проти надрукованого", ", виправлено", ""),
    "як надруковано": ("як надруковано (з помилкою, див. перелік помилок)", " (як надруковано)", ""),
    "точно": ("точна форма, виведена gyrolab (у практикумі — наближена)", "*", "*"),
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
    number : str
        The book's equation number as printed (``"4.9"``), or ``""`` when the book does not number it;
        see :data:`EQUATION_NUMBER`.
    description_uk : str
        What the result is, in Ukrainian.
    domain : tuple of (parameter, rule) pairs
        Values a parameter may take, checked before evaluating; rules are the keys of
        :data:`DOMAIN_RULES` (``("H", "positive")``, ``("varphi", "off_pole")``).  The parameter may also be a
        sympy expression of the parameters, for a condition on several at once (``(J_ax - J_eq, "positive")``).
        Every value must be finite in any case.
    condition_uk : str
        When the formula holds (the approximation it rests on), in Ukrainian.
    lhs_latex : str
        How to typeset the left-hand side when the symbol's own LaTeX would mislead
        (a ratio ``\omega_1'/\omega_1`` stored under the result name ``omega_1``).
    section : str
        The section where the book states this form (``"4.1.2"``), or ``""``; see :data:`SECTION_NUMBER`.
    note : str
        How it stands to the printed formula: ``""`` (as printed) or a key of :data:`NOTES`
        (``"виправлено"``, ``"як надруковано"``, ``"точно"``).
    task : str
        The task whose solution states it, when the book prints it nowhere else (``"1.1 е)"``, ``"2.15*"``);
        see :data:`TASK_REFERENCE`.

    Raises
    ------
    ValueError
        If ``number``, ``section``, ``task`` or ``note`` is not of its allowed form (the message names both),
        or a ``domain`` entry names no parameter of the formula or a rule not in :data:`DOMAIN_RULES`.
    """

    symbol: str
    expr: sp.Expr
    unit: str
    number: str = ""
    description_uk: str = ""
    domain: tuple = field(default=(), compare=False)
    condition_uk: str = field(default="", compare=False)
    lhs_latex: str = field(default="", compare=False)
    section: str = ""
    note: str = ""
    task: str = ""

    def __post_init__(self):
        _check_citation(
            self.symbol,
            "number",
            self.number,
            EQUATION_NUMBER,
            "N.M as printed (digits and one dot, e.g. '4.9'), or '' for a formula the book does not number",
        )
        _check_citation(
            self.symbol, "section", self.section, SECTION_NUMBER, "two or three numbers with dots (e.g. '4.1.2'), or ''"
        )
        _check_citation(
            self.symbol,
            "task",
            self.task,
            TASK_REFERENCE,
            "a task number, starred or not, with its lettered part if any (e.g. '2.15*', '1.1 е)'), or ''",
        )
        if self.note and self.note not in NOTES:
            raise ValueError(
                f"formula {self.symbol}: note {self.note!r} is not one of {', '.join(map(repr, NOTES))} (or '')"
            )
        if self.domain:
            self._check_domain_entries()

    def _check_domain_entries(self) -> None:
        names = {s.name for s in getattr(self.expr, "free_symbols", ())}
        for entry in self.domain:
            if not (isinstance(entry, tuple) and len(entry) == 2):
                raise ValueError(f"formula {self.symbol}: a domain entry is a pair (parameter, rule), got {entry!r}")
            target, rule = entry
            if rule not in DOMAIN_RULES:
                raise ValueError(
                    f"formula {self.symbol}: the domain rule {rule!r} of {target} is not one of "
                    f"{', '.join(DOMAIN_RULES)}"
                )
            used = {target} if isinstance(target, str) else {s.name for s in getattr(target, "free_symbols", ())}
            if not isinstance(target, (str, sp.Expr)) or not used or not used <= names:
                raise ValueError(
                    f"formula {self.symbol}: a domain entry must name a parameter or an expression of them; got "
                    f"{target!r} (parameters: {', '.join(sorted(names)) or 'none'})"
                )

    @property
    def citation(self) -> dict:
        """Where the book has it — ``number``, ``section``, ``note``, ``task`` — as keywords for another formula that
        cites the same place (a ratio built from this formula)."""
        return {"number": self.number, "section": self.section, "note": self.note, "task": self.task}

    @property
    def ref(self) -> str:
        """The short citation the views print: the equation number (``"4.9"``, ``"4.2*"`` for an exact form),
        else the task or the section with the note (``"1.3.4, виправлено"``), or ``""``."""
        if self.number:
            return self.number + (NOTES[self.note][2] if self.note else "")
        where = self.task or self.section
        return where + (NOTES[self.note][1] if where and self.note else "")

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
            If a parameter is missing, a value is not finite (NaN, ±inf) or outside the formula's :attr:`domain`,
            or the result is not a finite real number (an overflow); the message names the value.
        TypeError
            If a value is not a pint quantity.
        FormulaDimensionError
            If the result's dimension differs from :attr:`unit`'s.
        """
        names = [s.name for s in self.parameters]
        missing = [n for n in names if n not in values]
        if missing:
            raise ValueError(
                f"{self._label()} needs {', '.join(missing)}; given: {', '.join(sorted(values)) or 'nothing'}"
            )
        args = []
        for n in names:
            v = values[n]
            if not isinstance(v, pint.Quantity):
                raise TypeError(f"{self._label()}: {n} must be a pint Quantity, got {type(v).__name__} {v!r}")
            if not all_finite(v):
                raise ValueError(
                    f"{self._label()}: {n} = {v:~P} is not allowed; it needs a finite value (not NaN or infinite)"
                )
            args.append(v)
        self._check_domain(values)
        try:
            with np.errstate(all="ignore"):  # a non-finite result is refused below, with the values that gave it
                result = self._numeric(*args)
        except (ZeroDivisionError, OverflowError) as exc:
            raise ValueError(f"{self._label()}: cannot be evaluated at {self._values_text(values)} ({exc})") from exc
        if not isinstance(result, pint.Quantity):
            result = ureg.Quantity(result, "dimensionless")
        if not result.is_compatible_with(self.unit):
            raise FormulaDimensionError(
                f"{self._label()}: the result has dimension {result.dimensionality}, "
                f"but the formula claims {self.unit} ({ureg.Quantity(1, self.unit).dimensionality})",
                result.units,
                self.unit,
            )
        with np.errstate(all="ignore"):
            result = result.to(self.unit)
        if not all_finite(result):
            raise ValueError(
                f"{self._label()}: the result {self.symbol} = {result:~P} is not a finite real number at "
                f"{self._values_text(values)}; the values overflow or lie outside where the formula holds"
            )
        return result

    def _values_text(self, values) -> str:
        return ", ".join(f"{s.name} = {values[s.name]:~P}" for s in self.parameters) or "no parameters"

    @cached_property
    def _domain_tests(self) -> tuple:
        """``(name shown, how to compute the constrained value from the values, rule)`` for each domain entry."""
        tests = []
        for target, rule in self.domain:
            if isinstance(target, str):
                tests.append((target, None, rule))
            else:
                symbols = tuple(sorted(target.free_symbols, key=lambda s: s.name))
                tests.append(
                    (str(target), (tuple(s.name for s in symbols), sp.lambdify(symbols, target, modules="numpy")), rule)
                )
        return tuple(tests)

    def _check_domain(self, values) -> None:
        for name, compute, rule in self._domain_tests:
            test, allowed = DOMAIN_RULES[rule]
            if compute is None:
                q = values[name]
            else:
                needed, numeric = compute
                try:
                    with np.errstate(all="ignore"):
                        q = numeric(*(values[n] for n in needed))
                except (ZeroDivisionError, OverflowError) as exc:  # pint's power of a float overflows in Python
                    raise ValueError(
                        f"{self._label()}: {name} cannot be evaluated at {self._values_text(values)} ({exc})"
                    ) from exc
                if not isinstance(q, pint.Quantity):
                    q = ureg.Quantity(q, "dimensionless")
            if not all_finite(q) or not test(q):
                raise ValueError(f"{self._label()}: {name} = {q:~P} is not allowed; it needs {allowed}")

    @cached_property
    def _expr_latex(self) -> str:
        return expression_latex(self.expr)

    def latex(self) -> str:
        """``symbol = expr`` in LaTeX."""
        return f"{self.lhs_latex or symbol_latex(self.symbol)} = {self._expr_latex}"

    def substitution_latex(self, values: dict, written: dict | None = None) -> str:
        r"""The right-hand side with every parameter replaced by its value, bracketed only where a reader needs the
        brackets.

        ``written`` says how the solution writes each value: ``name → (unit, digits, trim)`` — the value is shown in
        ``unit`` if that is coherent SI, else in SI (:func:`substituted_unit`), with ``digits`` significant digits (its
        source's; ``None``: four) (``trim``: trailing zeros dropped, for a datum stated exactly); four digits in SI by
        default.

        >>> import sympy as sp
        >>> from gyrolab.core.units import Q_
        >>> L, g, phi = sp.symbols("L g varphi")
        >>> Formula("T", 2 * sp.pi * sp.sqrt(L / g), "s").substitution_latex(
        ...     {"L": Q_(1, "m"), "g": Q_(9.8062, "m/s^2")}
        ... )
        '2 \\pi \\sqrt{\\frac{1\\ \\text{м}}{9{,}806\\ \\text{м}/\\text{с}^{2}}}'
        >>> Formula("x", L * sp.sin(phi) - g * L**2, "m").substitution_latex(
        ...     {"L": Q_(5, "cm"), "g": Q_(-1, "1/m"), "varphi": Q_(0.5, "rad")},
        ...     {"L": ("cm", 1, False), "varphi": (None, 4, True)},
        ... )
        '- \\left(0{,}05\\ \\text{м}\\right)^{2} \\left(- 1\\ \\text{м}^{-1}\\right) + \\left(0{,}05\\ \\text{м}\\right)
        \\sin{\\left(0{,}5\\ \\text{рад} \\right)}'
        """
        names, replace = {}, {}
        for s in self.parameters:
            unit, digits, trim = (written or {}).get(s.name, (None, None, False))
            q = substituted_unit(values[s.name], unit)
            value = _Value(s.name)
            negative = float(q.magnitude) < 0
            names[value] = quantity_latex(-q if negative else q, digits=digits, trim=trim)
            replace[s] = sp.Mul(sp.S.NegativeOne, value, evaluate=False) if negative else value
        with sp.evaluate(False):
            shown = self.expr.xreplace(replace)
        return expression_latex(shown, names)
