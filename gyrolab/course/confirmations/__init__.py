"""The qualitative answers of chapters 2 and 4 beside the full motion: what a confirmation holds.

A qualitative task asks how a quantity changes (a frequency when the rotor is slowed, an error on the Moon) or
compares two cases (an impact about one axis or the other).  The book answers with an approximate formula.  A
:class:`Confirmation` sets that answer beside the full model's: the situation simulated
(:mod:`.chapter2`, :mod:`.chapter4`), one :class:`Check`
per quantity (the formula's value, the model's, and the tolerance the approximation's own order allows), what the
full motion adds, and how well the runs kept their invariants.  Where no model of gyrolab describes the
instrument, the confirmation says why.

This package module holds only the types: :mod:`.chapter2` and :mod:`.chapter4` import it, never the other way round.

Examples
--------
>>> c = Check("менша частота ω₁, після / до", 2.0, 2.00002, 5e-5, "ε = J′mgl/H²")
>>> c.agrees, c.direction_formula, c.direction_model
(True, 1, 1)
>>> Check("більша частота ω₂, після / до", 1.0, 0.99998, 5e-5).direction_model
0
>>> Confirmation("4.4", "", "той самий прилад на Місяці", reason_uk="гіротахометра в gyrolab немає").verdict_uk
'модель не застосовна: гіротахометра в gyrolab немає'
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from gyrolab.core.invariants import InvariantError

__all__ = [
    "DIRECTION_UK",
    "Check",
    "Confirmation",
    "direction",
    "MEASUREMENT_RTOL",
    "NUMBER",
    "number",
    "general",
    "by_sign",
    "invariant_summary",
]

#: The words for a ratio after / before: it grows, falls or stays (within the tolerance).
DIRECTION_UK = {1: "збільшиться", -1: "зменшиться", 0: "не зміниться"}

#: The resolution of a frequency, period or mean rate read off a run integrated at rtol = 1e-10 (zero crossings,
#: fits with the oscillation's harmonics; :mod:`gyrolab.mechanics.measure`): every tolerance adds it.
MEASUREMENT_RTOL = 1e-7


#: A number inside a reader's text, as gyrolab formats it (``1.969``, ``3e-13``), marked for the view to write it as a
#: Ukrainian reader does (:func:`gyrolab.core.notation.numbers.reader_number`: the decimal comma, ·10ⁿ) — with the
#: noun that follows it, if any, to agree with the number as written (``⟦1.969|раз⟧`` → «1,969 раза»).
NUMBER = re.compile(r"⟦([^⟧|]*)(?:\|([^⟧]*))?⟧")


def general(value: float, digits: int = 6) -> str:
    """``value`` to ``digits`` significant digits, trailing zeros dropped, in the programmer's notation a view reads:
    a power of ten outside [0.01, 10⁵), as every view of gyrolab writes one
    (:func:`gyrolab.core.notation.numbers.significant`).

    >>> (
    ...     general(0.00018, 2),
    ...     general(0.0054, 2),
    ...     general(0.021, 2),
    ...     general(25776.2, 5),
    ...     general(1.797e22, 4),
    ...     general(2.0, 5),
    ... )
    ('1.8e-04', '5.4e-03', '0.021', '25776', '1.797e+22', '2')
    """
    x = float(value)
    if x != 0 and math.isfinite(x) and not (0.01 <= abs(float(f"{x:.{digits}g}")) < 1e5):
        mantissa, _, power = f"{x:.{max(digits - 1, 0)}e}".partition("e")
        if "." in mantissa:
            mantissa = mantissa.rstrip("0").rstrip(".")
        return f"{mantissa}e{power}"
    return f"{x:.{digits}g}"


_GENERAL = re.compile(r"\.?(\d*)g")


def number(value: float, spec: str = ".4g", noun: str = "") -> str:
    """``value`` formatted by ``spec`` and marked as a number of a reader's text (see :data:`NUMBER`), with the ``noun``
    (a key of :data:`gyrolab.core.notation.words.PHRASES`) that is to agree with it.

    A general spec (``".4g"``, ``"g"``) follows :func:`general`: small and large magnitudes always with a power of ten,
    so one table never mixes ``0,00018`` with ``1,8·10⁻⁴``.

    >>> (
    ...     number(1.96928, ".4g"),
    ...     NUMBER.findall("у " + number(0.00038, ".2g") + " рад/с"),
    ...     number(5, "02d"),
    ...     number(1.5, "g", "раз"),
    ... )
    ('⟦1.969⟧', [('3.8e-04', '')], '⟦05⟧', '⟦1.5|раз⟧')
    """
    found = _GENERAL.fullmatch(spec)
    text = general(value, int(found[1] or 6)) if found is not None else f"{value:{spec}}"
    return f"⟦{text}|{noun}⟧" if noun else f"⟦{text}⟧"


def by_sign(value: float, positive: str, negative: str, what: str = "the value") -> str:
    """``positive`` or ``negative`` by the sign of ``value`` — a word beside a computed value, never fixed.

    Raises :class:`~gyrolab.core.invariants.InvariantError` for zero or nan: no word then describes the value.

    >>> by_sign(-2.0, "повільніше", "швидше"), by_sign(1e-9, "більший", "менший")
    ('швидше', 'більший')
    """
    if not math.isfinite(value) or value == 0:
        raise InvariantError(f"{what} is {value!r}: neither «{positive}» nor «{negative}» describes it")
    return positive if value > 0 else negative


#: The invariants of gyrolab's models (:mod:`gyrolab.mechanics.models`) by name, in Ukrainian.
INVARIANT_UK = {
    "energy": "енергія",
    "H": "власний кінетичний момент H",
    "K_xi": "кінетичний момент відносно нерухомої осі ξ",
    "K_vertical": "кінетичний момент відносно вертикалі",
    "K_outer": "кінетичний момент відносно зовнішньої осі",
}


def invariant_summary(*drifts: dict, energy_uk: str = "") -> tuple[float, tuple]:
    """The largest relative drift of the invariants checked (``{name: drift}`` of each run) and their Ukrainian names.

    ``energy_uk`` names the energy where it is not T + Π alone (under a constant moment: T − M·β).

    >>> invariant_summary({"energy": 1e-14, "H": 3e-14}, {"H": 2e-14, "K_outer": 1e-15})
    (3e-14, ('енергія', 'власний кінетичний момент H', 'кінетичний момент відносно зовнішньої осі'))
    """
    names = []
    for d in drifts:
        for k in d:
            name = (energy_uk or INVARIANT_UK[k]) if k == "energy" else INVARIANT_UK[k]
            if name not in names:
                names.append(name)
    return max((v for d in drifts for v in d.values()), default=float("nan")), tuple(names)


def direction(ratio: float, band: float = 0.0) -> int:
    """+1 if ``ratio`` (after / before) exceeds 1 by more than ``band``, −1 if it falls short by more, else 0.

    >>> direction(2.0), direction(0.5), direction(1.00001, 1e-4)
    (1, -1, 0)
    """
    if not (math.isfinite(ratio) and ratio > 0):
        raise ValueError(f"a ratio after / before must be a positive number, got {ratio!r}")
    if ratio > 1 + band:
        return 1
    if ratio < 1 - band:
        return -1
    return 0


@dataclass(frozen=True)
class Check:
    """One quantity of a task: the approximate formula's value and the full model's.

    Attributes
    ----------
    label_uk : str
        What the quantity is, with its unit («менша частота ω₁, після / до», «період прецесії, роки»).
    formula : float or None
        The formula's value (the book's answer); None where the formula says nothing about the quantity
        (a secular drift, an amplitude the answer does not name): the row is what the model adds.
    model : float
        The full model's value, read off the simulated motion.
    tolerance : float
        The relative difference the approximation allows: twice its first neglected term (the neglected terms
        form a series in a small parameter ε, whose remainder stays below 2ε while ε < 1/2) plus
        :data:`MEASUREMENT_RTOL`.  Not tuned to the result.
    basis_uk : str
        The small parameter the tolerance comes from, with its value.
    ratio : bool
        The quantity is a ratio after / before (its direction of change is compared) or a value.
    note_uk : str
        What the row shows beyond the formula, when it is outside the tolerance or the formula is silent.
    absolute_unit_uk : str
        Empty for a relative comparison; else the unit of an absolute one (a quantity whose formula value is 0, such as
        an angle the law says vanishes): the deviation is model − formula and the tolerance is in this unit.
    """

    label_uk: str
    formula: float | None
    model: float
    tolerance: float = 0.0
    basis_uk: str = ""
    ratio: bool = True
    note_uk: str = ""
    absolute_unit_uk: str = ""

    def __post_init__(self):
        if self.absolute_unit_uk and self.ratio:
            raise ValueError(
                f"«{self.label_uk}»: a ratio after / before is compared relatively, not in {self.absolute_unit_uk!r}"
            )

    @property
    def deviation(self) -> float:
        """model / formula − 1 (model − formula for an absolute row; nan where the formula is silent)."""
        if self.formula is None:
            return float("nan")
        if self.absolute_unit_uk:
            return self.model - self.formula
        if self.formula == 0:
            return float("nan")
        return self.model / self.formula - 1.0

    @property
    def agrees(self) -> bool:
        """The model's value lies within the tolerance of the formula's (False where the formula is silent)."""
        return self.formula is not None and abs(self.deviation) <= self.tolerance

    @property
    def direction_formula(self) -> int:
        """The formula's direction of change (+1, −1, 0) of a ratio row."""
        if not self.ratio or self.formula is None:
            raise ValueError(
                f"«{self.label_uk}» is not a ratio after / before with a formula: it has no direction of change"
            )
        return direction(self.formula, self.tolerance)

    @property
    def direction_model(self) -> int:
        """The full model's direction of change (+1, −1, 0) of a ratio row, with the same tolerance as the formula's."""
        if not self.ratio:
            raise ValueError(f"«{self.label_uk}» is not a ratio after / before: it has no direction of change")
        return direction(self.model, self.tolerance)

    @property
    def verdict_uk(self) -> str:
        """«підтверджено» within the tolerance (and, for a ratio, in the same direction), else «уточнено — …»."""
        same_way = not self.ratio or self.formula is None or self.direction_formula == self.direction_model
        if self.agrees and same_way:
            return "підтверджено"
        if not self.note_uk:
            raise InvariantError(
                f"«{self.label_uk}»: the full model differs from the formula ({self.model!r} against {self.formula!r}) "
                "and no note says why"
            )
        return f"уточнено — {self.note_uk}"


@dataclass(frozen=True)
class Confirmation:
    """A qualitative task's answer by its formula beside the full model's.

    Attributes
    ----------
    task_id : str
    model_uk : str
        The full model used («повні нелінійні рівняння розділу 3 для гіромаятника»); empty where none applies.
    situation_uk : str
        What was simulated: the instrument, its data, the change.
    checks : tuple of Check
    refinement_uk : str
        What the book's answer should add or change (empty when the full motion adds nothing the answer lacks).
    notes_uk : tuple of str
        What else the full motion shows (second-order changes, where the approximation stops holding).
    reason_uk : str
        Why no model applies (for ``model_uk`` empty).
    invariant_drift : float
        The largest relative drift of the conserved quantities over the runs used; nan for a model without invariants
        (the gyrocompass's precession equations).
    invariants_uk : tuple of str
        The names of the invariants that drift was taken over — only those the runs conserve (under a moment that
        works, the energy is not among them); see :func:`invariant_summary`.
    """

    task_id: str
    model_uk: str
    situation_uk: str
    checks: tuple = ()
    refinement_uk: str = ""
    notes_uk: tuple = field(default_factory=tuple)
    reason_uk: str = ""
    invariant_drift: float = float("nan")
    invariants_uk: tuple = ()

    def __post_init__(self):
        if not self.model_uk and not self.reason_uk:
            raise ValueError(
                f"task {self.task_id}: a confirmation without a model must say why none applies (reason_uk)"
            )
        if math.isfinite(self.invariant_drift) and not self.invariants_uk:
            raise ValueError(
                f"task {self.task_id}: an invariants' drift needs the names of the invariants checked (invariants_uk)"
            )

    @property
    def applicable(self) -> bool:
        """A model of gyrolab describes the task's instrument."""
        return bool(self.model_uk)

    @property
    def confirmed(self) -> bool:
        """Every row with a formula agrees within its tolerance and, for a ratio, changes the same way."""
        return self.applicable and all(c.verdict_uk == "підтверджено" for c in self.checks if c.formula is not None)

    @property
    def verdict_uk(self) -> str:
        """«підтверджено», «уточнено — …» or «модель не застосовна: …»."""
        if not self.applicable:
            return f"модель не застосовна: {self.reason_uk}"
        if self.confirmed and not self.refinement_uk:
            return "підтверджено"
        if not self.refinement_uk:
            raise InvariantError(
                f"task {self.task_id}: the full model refines the answer, but no refinement is written"
            )
        return f"уточнено — {self.refinement_uk}"

    def check(self, label_start: str) -> Check:
        """The row whose label, its numbers unmarked (``⟦60⟧`` as ``60``), starts with ``label_start``."""
        for c in self.checks:
            if NUMBER.sub(lambda m: m[1], c.label_uk).startswith(label_start):
                return c
        raise KeyError(
            f"task {self.task_id} has no row starting with {label_start!r}; rows: {[c.label_uk for c in self.checks]}"
        )
