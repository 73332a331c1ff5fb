"""Planet parameters from the two seeds: the practicum's appendix and the formula sheet.

The two tables are not identical (the giants' mean densities differ, and some
values are printed with different precision); both are kept and
:func:`compare_sources` lists the differences.  The tasks use the practicum's
appendix, as the practicum asks.

The periods are printed twice, in days and in seconds.  The printed answers of
chapter 1 were computed from the seconds column (for Venus, 2100·10⁴ s rather
than 243.0185 days), so :class:`Planet` exposes the seconds column as
``rotation_period`` and ``orbital_period``; the day values are kept beside them.

Examples
--------
>>> earth = get_planet("earth")
>>> earth.name_uk, earth.gravity
('Земля', <Quantity(9.8062, 'meter / second ** 2')>)
>>> get_planet("Земля") is earth
True
>>> get_planet("pluto")
Traceback (most recent call last):
...
ValueError: unknown planet 'pluto'; known: mercury (Меркурій), venus (Венера), earth (Земля), moon (Місяць), mars
(Марс), jupiter (Юпітер), saturn (Сатурн), uranus (Уран), neptune (Нептун)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import pint

from gyrolab.core.cache import disk_cached
from gyrolab.core.invariants import check
from gyrolab.core.notation.numbers import reader_number, reader_text
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.tables import read_table

__all__ = [
    "Planet",
    "PLANET_IDS",
    "get_planet",
    "all_planets",
    "gravitational_constant",
    "gravitational_constant_digits",
    "compare_sources",
    "FIELDS",
    "surface_gravity_from_mass",
    "density_from_mass",
    "PROOFS",
]

#: The two planet tables, by source id.
SOURCES = {
    "practicum": "planets_practicum.csv",
    "formula_sheet": "planets_formula_sheet.csv",
}

FIELDS = (
    "radius",
    "mean_density",
    "mass",
    "gravity",
    "rotation_period_days",
    "rotation_period",
    "orbit_radius",
    "orbital_period_days",
    "orbital_period",
)


@dataclass(frozen=True)
class Planet:
    """One planet (or the Moon) as one seed prints it; all fields are pint quantities."""

    id: str
    name_uk: str
    source: str
    radius: pint.Quantity
    mean_density: pint.Quantity
    mass: pint.Quantity
    gravity: pint.Quantity
    rotation_period_days: pint.Quantity
    rotation_period: pint.Quantity
    orbit_radius: pint.Quantity
    orbital_period_days: pint.Quantity
    orbital_period: pint.Quantity
    printed: dict

    def __repr__(self) -> str:  # keep notebook output short
        return f"Planet({self.id!r}, source={self.source!r})"

    @property
    def on_uk(self) -> str:
        """Where on the planet, in Ukrainian: «на Землі», «на Місяці» (the locative a datum's description needs).

        >>> get_planet("moon").on_uk
        'на Місяці'
        """
        return "на " + _LOCATIVE_UK[self.id]

    @property
    def of_uk(self) -> str:
        """The planet's name in the genitive case: «Землі», «Місяця» (радіус Місяця).

        >>> get_planet("moon").of_uk
        'Місяця'
        """
        return _GENITIVE_UK[self.id]

    def digits(self, field: str) -> int:
        """The significant digits the seed prints ``field`` with (``"0,0735"``: three; ``"6378"``: four), so that a
        worked solution gives the datum as the table does.

        >>> get_planet("moon").digits("mass"), get_planet("earth").digits("radius")
        (3, 4)
        """
        if field not in self.printed:
            raise KeyError(f"a planet has no field {field!r}; fields: {', '.join(FIELDS)}")
        return PrintedNumber.parse(self.printed[field]).significant


#: The planets' names in the genitive case.
_GENITIVE_UK = {
    "mercury": "Меркурія",
    "venus": "Венери",
    "earth": "Землі",
    "moon": "Місяця",
    "mars": "Марса",
    "jupiter": "Юпітера",
    "saturn": "Сатурна",
    "uranus": "Урана",
    "neptune": "Нептуна",
}
#: The planets' names in the locative case, after «на».
_LOCATIVE_UK = {
    "mercury": "Меркурії",
    "venus": "Венері",
    "earth": "Землі",
    "moon": "Місяці",
    "mars": "Марсі",
    "jupiter": "Юпітері",
    "saturn": "Сатурні",
    "uranus": "Урані",
    "neptune": "Нептуні",
}


@lru_cache(maxsize=None)
def _load(source: str) -> dict:
    table = read_table(SOURCES[source])
    planets = {}
    for row in table.rows:
        values = {f: table.quantity(row, f) for f in FIELDS}
        planets[row["planet"]] = Planet(
            id=row["planet"],
            name_uk=row["name_uk"],
            source=source,
            printed={f: row[f] for f in FIELDS},
            **values,
        )
    return planets


def _check_source(source: str) -> None:
    if source not in SOURCES:
        raise ValueError(f"unknown planet table {source!r}; known: {', '.join(SOURCES)}")


#: Planet ids in the order of the book's tables.
PLANET_IDS = tuple(_load("practicum"))


def all_planets(source: str = "practicum") -> list[Planet]:
    """All planets of one table, in the book's order."""
    _check_source(source)
    return list(_load(source).values())


def get_planet(name: str, source: str = "practicum") -> Planet:
    """Look a planet up by id (``"earth"``) or Ukrainian name (``"Земля"``), case-insensitive.

    Raises
    ------
    TypeError
        If ``name`` is not a string.
    ValueError
        For an unknown planet (the message lists the known ones) or an unknown source.
    """
    _check_source(source)
    if not isinstance(name, str):
        raise TypeError(f"planet name must be a string, got {type(name).__name__} {name!r}")
    planets = _load(source)
    key = name.strip().lower()
    for p in planets.values():
        if key in (p.id, p.name_uk.lower()):
            return p
    known = ", ".join(f"{p.id} ({p.name_uk})" for p in planets.values())
    raise ValueError(f"unknown planet {name!r}; known: {known}")


def gravitational_constant(source: str = "practicum_appendix") -> pint.Quantity:
    """The gravitational constant γ as one place of the seeds prints it.

    The practicum's text (section 1.3.4) boxes 6.673·10⁻¹¹; its appendix and the
    formula sheet print 6.6738·10⁻¹¹ m³/(kg·s²).

    Examples
    --------
    >>> gravitational_constant()
    <Quantity(6.6738e-11, 'meter ** 3 / kilogram / second ** 2')>
    >>> gravitational_constant("practicum_text").magnitude
    6.673e-11
    """
    table = read_table("constants.csv")
    row = table.row("source", source) if source in table.column("source") else None
    if row is None:
        raise ValueError(
            f"unknown source {source!r} of the gravitational constant; known: {', '.join(table.column('source'))}"
        )
    return table.quantity(row, "gamma")


def gravitational_constant_digits(source: str = "practicum_appendix") -> int:
    """The significant digits one place of the seeds prints γ with.

    >>> gravitational_constant_digits(), gravitational_constant_digits("practicum_text")
    (5, 4)
    """
    gravitational_constant(source)  # an unknown source is refused there
    return PrintedNumber.parse(read_table("constants.csv").row("source", source)["gamma"]).significant


@dataclass(frozen=True)
class SourceDifference:
    """One parameter of one planet on which the two seeds differ."""

    planet: str
    field: str
    practicum: pint.Quantity
    formula_sheet: pint.Quantity
    printed_practicum: str
    printed_formula_sheet: str

    @property
    def relative(self) -> float:
        """(formula sheet − practicum) / practicum."""
        return float(((self.formula_sheet - self.practicum) / self.practicum).to("dimensionless").magnitude)


def compare_sources(rtol: float = 1e-12) -> list[SourceDifference]:
    """Every parameter whose value differs between the two planet tables.

    Values printed with different units or powers of ten but equal in value are
    not differences.

    Examples
    --------
    >>> sorted({d.field for d in compare_sources()})
    ['mass', 'mean_density']
    """
    diffs = []
    for p in all_planets("practicum"):
        q = get_planet(p.id, "formula_sheet")
        for f in FIELDS:
            a, b = getattr(p, f), getattr(q, f).to(getattr(p, f).units)
            if abs((b - a).magnitude) > rtol * abs(a.magnitude):
                diffs.append(SourceDifference(p.id, f, a, b, p.printed[f], q.printed[f]))
    return diffs


# --- proofs of the data errata of the planet tables (see gyrolab/data/errata_text.csv) -----------


def surface_gravity_from_mass(planet: Planet) -> pint.Quantity:
    """γ·M/R², to check a table's printed gravity against its own mass and radius."""
    return (gravitational_constant() * planet.mass / planet.radius**2).to("m/s^2")


def density_from_mass(planet: Planet) -> pint.Quantity:
    """M / (4/3·π·R³), to check a table's printed mean density against its own mass and radius."""
    return (planet.mass / (4 / 3 * math.pi * planet.radius**3)).to("kg/m^3")


@disk_cached
def _check_sheet_moon_mass() -> str:
    sheet, practicum = get_planet("moon", "formula_sheet"), get_planet("moon")
    g_sheet, g_pr = surface_gravity_from_mass(sheet), surface_gravity_from_mass(practicum)
    printed = sheet.gravity
    check(
        abs(g_sheet / printed - 0.1) < 0.01,
        f"the sheet's Moon mass should give a tenth of its printed g, got {g_sheet:~P}",
    )
    check(abs(g_pr / printed - 1) < 0.03, f"the practicum's Moon mass should give the printed g, got {g_pr:~P}")
    unit = "\u00a0м/с²"
    return (
        f"γM/R² = {reader_text(g_sheet.magnitude, '.3f')}{unit} за конспектом і "
        f"{reader_text(g_pr.magnitude, '.3f')}{unit} за практикумом; надруковано "
        f"{reader_number(PrintedNumber.parse(sheet.printed['gravity']).text)}{unit}"
    )


@disk_cached
def _check_moon_orbital_days() -> str:
    ratios = {p.id: float((p.orbital_period_days / p.orbital_period).to("")) for p in all_planets()}
    moon = ratios.pop("moon")
    check(abs(moon - 1) > 2e-3, f"the Moon's two orbital periods should disagree, ratio {moon}")
    check(
        all(abs(r - 1) < 2e-4 for r in ratios.values()),
        f"the other planets' two orbital periods should agree: {ratios}",
    )
    return (
        f"відношення періоду обігу в добах до періоду в секундах для Місяця — {reader_text(moon, '.4f')}, "
        f"для решти тіл — {reader_text(min(ratios.values()), '.5f')}…{reader_text(max(ratios.values()), '.5f')}"
    )


@disk_cached
def _check_saturn_density() -> str:
    rel = {p.id: float((p.mean_density / density_from_mass(p)).to("")) - 1 for p in all_planets()}
    saturn = rel.pop("saturn")
    check(saturn > 0.2, f"Saturn's printed density should exceed M/V by over 20 %, got {saturn:+.1%}")
    check(
        all(abs(r) < 0.08 for r in rel.values()),
        f"the other planets' printed densities should be within 8 % of M/V: {rel}",
    )
    return (
        f"надрукована густина Сатурна більша за обчислену 3M/(4πR³) на {reader_text(100 * saturn, '.0f')}\u00a0%, "
        f"для решти планет різниця — до {reader_text(100 * max(map(abs, rel.values())), '.0f')}\u00a0%"
    )


#: The errata of the planet tables and the functions that prove them (each returns its evidence as one line).
PROOFS = {
    "D-sheet-moon-mass": _check_sheet_moon_mass,
    "D-moon-orbital-days": _check_moon_orbital_days,
    "D-saturn-density": _check_saturn_density,
}
