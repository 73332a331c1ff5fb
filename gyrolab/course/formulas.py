"""The formula index: every numbered equation of the practicum and every entry of the formula sheet, by number or key.

Each equation the practicum prints with a number — (1.1) … (4.22), transcribed in ``data/equations_practicum.csv``
— is one :class:`Entry` with separate fields for its ``number``, its ``section`` and notes.  An entry holds the
course's :class:`~gyrolab.core.formula.Formula` objects that state it (found by the number they cite) or,
for an equation that is no single formula — a matrix, a system, a definition — the gyrolab objects that
implement or check it, or a note that none does.  The formula sheet (seed 001) numbers nothing: its entries are
reached by the keys of :mod:`gyrolab.course.formula_sheet` (``"СЗГ"``, ``"ГКП"``).

**Reused numbers.**  The practicum prints (1.4) twice (§1.1.2 and §1.3.7) and (2.19), (2.20) twice (§2.1.6,
the nutation amplitude and the forced precession; §2.3.1, the Euler and Krylov matrices).  Both occurrences are
entries, told apart by their section; each says so in :attr:`Entry.reused_in`.  A formula that cites a reused
number belongs to the occurrence in its own ``section`` (the index refuses one whose section matches neither).
:func:`formula` asked for a reused number without a section raises :class:`AmbiguousNumberError` listing the
sections; :func:`entries` returns every match.

**Which tasks use it** is read off the worked solutions: :func:`tasks_using` solves every variant of every task
of the book (:data:`~gyrolab.course.registry.BOOK_TASKS`) once per session and collects the formula of every
step — a step uses an entry when its formula is one of the entry's or cites the entry's number (a ratio built
from a formula cites the same number).

The index is built and checked when first asked for: every CSV row is an entry, no formula cites a number the
CSV lacks, no number and section occur twice, every number is well formed (:func:`build_index` raises otherwise).

Examples
--------
>>> e = formula("4.9")
>>> e.number, e.section, [f.symbol for f in e.formulas]
('4.9', '4.1.2', ['alpha_dot'])
>>> formula("2.19", section="2.3.1").implemented_by
('gyrolab.course.chapter2.formulas.book_euler_matrix', 'gyrolab.mechanics.rotations.RotationSequence.dcm')
>>> formula("2.19")
Traceback (most recent call last):
...
gyrolab.course.formulas.AmbiguousNumberError: the practicum prints (2.19) twice: §2.1.6 (амплітуда нутації після
ударного імпульсу, ϑ_m ≈ M_e·Δt/H), §2.3.1 (матриця напрямних косинусів для кутів Ейлера (номер надруковано вдруге));
give the section, e.g. formula('2.19', section='2.1.6')
>>> [e.section for e in entries("2.19")]
['2.1.6', '2.3.1']
>>> formula("СЗГ").implemented_by
("gyrolab.course.formula_sheet.comparison('СЗГ')",)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from gyrolab.core.formula import EQUATION_NUMBER, SECTION_NUMBER, Formula
from gyrolab.core.tables import read_table
from gyrolab.course import formula_sheet
from gyrolab.course.chapter1 import derivations as chapter1_derivations
from gyrolab.course.chapter2 import derivations as chapter2_derivations
from gyrolab.course.chapter2 import formulas as chapter2_formulas
from gyrolab.course.chapter3 import derivations as chapter3_derivations
from gyrolab.course.chapter4 import derivations as D
from gyrolab.course.chapter4 import errata as chapter4_errata
from gyrolab.course.registry import BOOK_TASKS, CHAPTERS
from gyrolab.mechanics import bodies, kinematics, lagrange, points
from gyrolab.mechanics import rotations as mechanics_rotations

__all__ = ["index", "formula", "entries", "all_entries", "unnumbered_formulas", "tasks_using", "DOMAIN_UK"]

#: The data table of the practicum's numbered equations.
EQUATIONS_TABLE = "equations_practicum.csv"


class AmbiguousNumberError(ValueError):
    """An equation number the book prints in more than one section, asked for without a section."""


@dataclass(frozen=True)
class Entry:
    """One numbered equation of the practicum (or one entry of the formula sheet) and what in gyrolab states it.

    Parameters
    ----------
    number : str
        The equation number as printed (``"2.19"``); ``""`` for a formula-sheet entry.
    section : str
        The section it is printed in (``"2.1.6"``); ``""`` for a formula-sheet entry.
    description_uk : str
        What it is (the CSV's summary, or the sheet's heading), in Ukrainian.
    formulas : tuple of Formula
        The course's formulas that state it.
    implemented_by : tuple of str
        Dotted names of the other gyrolab objects that implement or check it.
    note_uk : str
        What else to know: an erratum, what is not implemented and why.
    key : str
        The formula sheet's key (``"СЗГ"``); ``""`` for the practicum.
    reused_in : tuple of str
        The other sections in which the book prints the same number.
    """

    number: str
    section: str
    description_uk: str
    formulas: tuple = ()
    implemented_by: tuple = ()
    note_uk: str = ""
    key: str = ""
    reused_in: tuple = ()

    @property
    def where_uk(self) -> str:
        """Where the book has it, in Ukrainian: ``"практикум, (2.19), §2.3.1"`` or ``"аркуш формул, «СЗГ»"``."""
        if self.key:
            return f"опорний конспект (без номера), «{self.key}»"
        reused = f"; номер надруковано також у §{', §'.join(self.reused_in)}" if self.reused_in else ""
        return f"практикум, ({self.number}), §{self.section}{reused}"


#: How each rule of :data:`~gyrolab.core.formula.DOMAIN_RULES` reads in Ukrainian, for a parameter ``{}`` (or an
#: expression of several, ``J_ax - J_eq > 0``).
DOMAIN_UK = {
    "positive": "{} > 0",
    "nonnegative": "{} ≥ 0",
    "nonzero": "{} ≠ 0",
    "latitude": "|{}| ≤ 90°",
    "acute": "|{}| < 90°",
    "off_pole": "|{}| < 90° (не на полюсі: формула ділить на cos φ)",
    "axis_angle": "0° ≤ {} ≤ 180°",
}


def domain_uk(f: Formula) -> str:
    """The values a formula's parameters may take, in Ukrainian (``"H > 0; |beta^*| < 90°"``), or ``""``.

    >>> from gyrolab.course.chapter4.formulas import magnus_drift
    >>> domain_uk(magnus_drift)
    'H > 0; |beta^*| < 90°; J_1 ≥ 0'
    """
    return "; ".join(DOMAIN_UK[rule].format(name) for name, rule in f.domain)


def _dotted(obj, argument=None) -> str:
    """``module.qualname`` of a function, class, property or cached property (with a call's argument)."""
    target = getattr(obj, "fget", None) or getattr(obj, "func", None) or obj
    name = f"{target.__module__}.{target.__qualname__}"
    return name if argument is None else f"{name}({argument!r})"


def course_formulas() -> tuple[Formula, ...]:
    """Every formula of the course, in the book's order (each once): each chapter's ``FORMULAS``, then the formulas its
    ``DERIVED_FORMULAS`` derive (the chapters' manifests, :data:`~gyrolab.course.registry.CHAPTERS`).

    >>> len(course_formulas()), course_formulas()[0].symbol
    (97, 'T_m')
    """
    listed = [
        f
        for chapter in CHAPTERS
        for f in (*chapter.FORMULAS, *(f for derive in chapter.DERIVED_FORMULAS for f in derive()))
    ]
    seen: list = []
    for f in listed:  # chapter 4's list repeats chapter 2's spin rate, angular momentum and nutation frequency
        if not any(f is g for g in seen):
            seen.append(f)
    return tuple(seen)


_SHEET_TITLES = {
    "диференціювання": "Диференціювання вектора, заданого в рухомій системі координат",
    "прецесія": "Закон прецесії",
    "СЗГ": "Рівняння руху СЗГ",
    "Булгаков": "Рівняння руху СЗГ у формі Булгакова",
    "РПР, РНР, РВР": "Рівняння прецесійного, нутаційного руху і РВР",
    "ГМ, кути осциляції": "Рівняння руху ГМ на нерухомій основі у кутах осциляції",
    "ГМ, кути Ейлера": "Рівняння руху ГМ на нерухомій основі у кутах Ейлера",
    "ГКП": "Рівняння руху ГКП на нерухомій основі",
    "ГКП, прецесійні (опорні)": "Прецесійні рівняння руху ГКП на рухомій основі в опорних координатах",
    "ГКП, прецесійні (відносні)": "Прецесійні рівняння руху ГКП на рухомій основі у відносних координатах",
    "ГМ, прецесійні (рухома основа)": "Прецесійні рівняння руху ГМ на рухомій основі",
    "МГК": "Прецесійні рівняння руху МГК на рухомій основі",
    "ДГ": "Рівняння руху ДГ на рухомій основі",
}
#: The practicum's equations each sheet entry corresponds to (for the reader; the comparison is in formula_sheet).
_SHEET_NOTES = {
    "диференціювання": "те саме правило, що (2.11)–(2.12) і (3.6) практикуму",
    "прецесія": "закон прецесії (2.16) у проєкціях на осі Резаля, як (2.15) практикуму",
    "СЗГ": "виводиться в задачі 3.4",
    "Булгаков": "закон моментів (3.10) для вектора K",
    "РПР, РНР, РВР": "не виводиться; перевірено розмірності й вільний рух",
    "ГМ, кути осциляції": "виводиться в задачі 3.5; у конспекті інший знак (помилка T-sheet-GM-oscillation)",
    "ГМ, кути Ейлера": "виводиться в задачі 3.5",
    "ГКП": "виводиться в задачі 3.6; J₁, J₂, J₃ — як у (4.4), J₂ виправлено (помилка T-4.4-J2)",
    "ГКП, прецесійні (опорні)": "рухома основа поза моделями gyrolab; перевірено розмірності",
    "ГКП, прецесійні (відносні)": "рухома основа поза моделями gyrolab; перевірено розмірності й граничний випадок",
    "ГМ, прецесійні (рухома основа)": "рухома основа поза моделями gyrolab; перевірено розмірності",
    "МГК": "рухома основа поза моделями gyrolab; перевірено розмірності",
    "ДГ": "рухома основа поза моделями gyrolab; перевірено розмірності й граничний випадок",
}


def _implementations() -> dict:
    """(number, section) → (the gyrolab objects that implement or check the equation, a note in Ukrainian).

    An object is a function, class or property, or ``(function, argument)`` for a call (a formula-sheet comparison).
    """
    sheet = formula_sheet.comparison
    dcm, spherical = mechanics_rotations.RotationSequence.dcm, mechanics_rotations.RotationSequence.dcm_spherical
    inertia = points.PointMasses.inertia_matrix
    return {
        ("1.1", "1.1.1"): ((points.momentum, bodies.BodySystem.momentum, chapter1_derivations.derive_momentum), ""),
        ("1.2", "1.1.1"): (
            (points.center_of_mass_velocity, points.PointMasses.point_velocities, chapter1_derivations.derive_momentum),
            "",
        ),
        ("1.3", "1.1.2"): ((points.angular_momentum_about, points.compare_with_definitions), ""),
        ("1.4", "1.1.2"): (
            (points.angular_momentum_about_pole, bodies.BodySystem.angular_momentum, points.compare_with_definitions),
            "",
        ),
        ("1.5", "1.1.2"): ((points.rotational_angular_momentum, chapter1_derivations.derive_inertia_matrix), ""),
        ("1.6", "1.1.2"): ((inertia, chapter1_derivations.derive_inertia_matrix), ""),
        ("1.7", "1.1.2"): (
            (inertia, chapter1_derivations.derive_inertia_matrix),
            "знак «мінус» у відцентрових моментах, як у практикумі",
        ),
        ("1.8", "1.1.2"): ((points.rotational_angular_momentum, bodies.BodySystem.rotational_angular_momentum), ""),
        ("1.9", "1.1.2"): ((inertia, chapter1_derivations.derive_inertia_matrix), ""),
        ("1.10", "1.1.3"): (
            (points.kinetic_energy, bodies.BodySystem.kinetic_energy, chapter1_derivations.derive_kinetic_energy),
            "висновок після формули надруковано з помилкою (T-1.1.3), сама формула правильна",
        ),
        ("2.1", "2.1.1"): ((), "означення радіус-вектора; окремого об’єкта gyrolab немає"),
        ("2.2", "2.1.1"): ((), "означення; окремого об’єкта gyrolab немає"),
        ("2.3", "2.1.1"): ((kinematics.by_fixed_frame,), "координати в нерухомій системі, R_S = A·R_P"),
        ("2.4", "2.1.1"): ((kinematics.by_fixed_frame,), ""),
        ("2.5", "2.1.1"): ((kinematics.by_fixed_frame,), ""),
        ("2.6", "2.1.1"): (
            (mechanics_rotations.is_orthogonal,),
            "перевіряється для кожної матриці задач 2.1, 2.3, 2.5",
        ),
        ("2.7", "2.1.1"): ((mechanics_rotations.is_orthogonal,), ""),
        ("2.8", "2.1.1"): ((mechanics_rotations.is_orthogonal,), ""),
        ("2.9", "2.1.3"): ((dcm,), "матричний спосіб задач 2.1, 2.3, 2.5"),
        ("2.10", "2.1.3"): (
            (spherical, mechanics_rotations.SphericalPicture),
            "спосіб сферичного трикутника задач 2.1, 2.3",
        ),
        ("2.11", "2.1.4"): (
            (kinematics.by_differentiation_rule, chapter2_derivations.methods_agree, (sheet, "диференціювання")),
            "",
        ),
        ("2.12", "2.1.4"): ((kinematics.by_differentiation_rule, lagrange.moment_law, (sheet, "диференціювання")), ""),
        ("2.13", "2.1.5"): (
            (lagrange.moment_law,),
            "те саме, що (3.10); в опорному конспекті — розділ «Закон моментів» (formula_sheet його не транскрибує)",
        ),
        ("2.14", "2.1.5"): (
            (),
            "прецесійне рівняння не розв’язується окремо; формули, що цитують (2.14), дають власний "
            "кінетичний момент H",
        ),
        ("2.15", "2.1.5"): (((sheet, "прецесія"),), ""),
        ("2.16", "2.1.5"): (((sheet, "прецесія"),), "формули, що цитують (2.16), — його модуль для заданих напрямків"),
        ("2.17", "2.1.5"): ((), ""),
        ("2.19", "2.3.1"): (
            (chapter2_formulas.book_euler_matrix, dcm),
            "надрукована матриця збігається з матричним способом (2.9) — це перевіряє доведення помилки T-2.20",
        ),
        ("2.20", "2.3.1"): (
            (chapter2_formulas.book_krylov_matrix, dcm),
            "надруковано зі зміненим знаком φ (помилка T-2.20)",
        ),
        ("3.1", "3.1"): (
            (),
            "закон імпульсу; в задачах розділу 3 імпульс обчислюється, а рівняння поступального руху не складаються",
        ),
        ("3.2", "3.1"): (
            (lagrange.moment_law, chapter3_derivations.task_3_4),
            "у нерухомих осях — перший спосіб задачі 3.4",
        ),
        ("3.3", "3.1"): (
            (lagrange.lagrange_equations,),
            "в опорному конспекті — розділ «Рівняння Лагранжа другого роду» (formula_sheet його не транскрибує)",
        ),
        ("3.4", "3.1.1"): ((bodies.BodySystem.momentum,), "те саме, що (1.1)"),
        ("3.5", "3.1.1"): ((), "рівняння поступального руху в задачах не складаються"),
        ("3.6", "3.1.2"): ((kinematics.by_differentiation_rule,), "те саме, що (2.11)"),
        ("3.7", "3.1.2"): ((), "проміжна форма; gyrolab складає закон моментів у формі (3.10)"),
        ("3.8", "3.1.2"): ((), "проміжна форма; gyrolab складає закон моментів у формі (3.10)"),
        ("3.9", "3.1.2"): ((bodies.BodySystem.rotational_angular_momentum,), "те саме, що (1.5)–(1.8)"),
        ("3.10", "3.1.2"): (
            (lagrange.moment_law, lagrange.projected_moment_law, chapter3_derivations.task_3_4),
            "в опорному конспекті — розділ «Закон моментів»",
        ),
        ("3.11", "3.1.2"): ((lagrange.moment_law,), ""),
        ("3.12", "3.1.2"): ((bodies.BodySystem.rotational_angular_momentum,), "те саме, що (1.5)"),
        ("3.13", "3.1.2"): ((inertia,), "те саме, що (1.6)"),
        ("3.14", "3.1.2"): ((inertia,), "те саме, що (1.7)"),
        ("3.15", "3.1.2"): ((bodies.BodySystem.rotational_angular_momentum,), "те саме, що (1.8)"),
        ("3.16", "3.1.2"): ((inertia,), "те саме, що (1.9)"),
        ("3.17", "3.1.3"): (
            (lagrange.gilbert_equations, bodies.BodySystem.kinetic_energy_star, chapter3_derivations.task_3_5),
            "в опорному конспекті — розділ «Рівняння Жильбера» (formula_sheet його не транскрибує)",
        ),
        ("3.18", "3.1.3"): ((bodies.BodySystem.potential_energy_star,), ""),
        ("4.1", "4.1.1"): ((), "та сама формула, що (2.18)"),
        ("4.4", "4.1.1"): (
            (chapter4_errata.j2_evidence, D.gimbal_massless_limit),
            "J₂ надруковано з помилкою (T-4.4-J2): поряд виправлена й надрукована",
        ),
        ("4.13", "4.1.2"): (
            (D.derive_rate_gyro_vibration_error,),
            "надруковано з 2c замість 4c (помилка T-4.13): поряд виправлена й надрукована",
        ),
        ("4.21", "4.1.2"): ((), "друга рівність надрукована без π (помилка T-4.21): поряд виправлена й надрукована"),
    }


def _also() -> dict:
    """Formulas that state an equation although they cite another number: (number, section) → formulas."""
    return {("4.1", "4.1.1"): (chapter2_formulas.nutation_frequency,)}


@dataclass(frozen=True)
class FormulaIndex:
    """The built index: every :class:`Entry` (the practicum's in the order printed, then the sheet's) and the
    course's formulas that cite no equation number."""

    entries: tuple
    unnumbered: tuple


def build_index(rows, formulas, implementations=None, also=None, sheet_keys=None) -> FormulaIndex:
    """Build the index from the equation table's rows and the course's formulas, checking that they agree.

    Parameters
    ----------
    rows : sequence of dict
        ``number``, ``section``, ``description`` of each numbered equation (the CSV's rows).
    formulas : sequence of Formula
        The course's formulas; each with a number joins the entry of that number (and section, if reused).
    implementations, also : dict, optional
        ``(number, section) → (objects, note)`` and ``(number, section) → formulas`` for the other entries.
    sheet_keys : sequence of str, optional
        The formula sheet's keys (default: :mod:`gyrolab.course.formula_sheet`'s).

    Raises
    ------
    ValueError
        If a number or section is malformed, a number and section occur twice, a formula cites a number the
        table lacks (or a reused number in neither of its sections), or an implementation names an equation the
        table lacks.

    Examples
    --------
    >>> build_index([{"number": "4,9", "section": "4.1.2", "description": "дрейф"}], [])
    Traceback (most recent call last):
    ...
    ValueError: equations_practicum.csv: number '4,9' (section 4.1.2) is not an equation number of the form N.M (e.g.
    '4.9')
    """
    implementations = {} if implementations is None else implementations
    also = {} if also is None else also
    sheet_keys = tuple(_SHEET_TITLES) if sheet_keys is None else tuple(sheet_keys)
    seen, sections = set(), {}
    for row in rows:
        number, section = row["number"], row["section"]
        if not EQUATION_NUMBER.fullmatch(number):
            raise ValueError(
                f"{EQUATIONS_TABLE}: number {number!r} (section {section}) is not an equation number of the "
                "form N.M (e.g. '4.9')"
            )
        if not SECTION_NUMBER.fullmatch(section) or not number.startswith(section.split(".")[0] + "."):
            raise ValueError(
                f"{EQUATIONS_TABLE}: section {section!r} of ({number}) is not a section of chapter "
                f"{number.split('.')[0]} (e.g. '4.1.2')"
            )
        if (number, section) in seen:
            raise ValueError(f"{EQUATIONS_TABLE}: ({number}) in §{section} is listed twice")
        seen.add((number, section))
        sections.setdefault(number, []).append(section)
    attached: dict = {key: [] for key in seen}
    unnumbered = []
    for f in formulas:
        if not f.number:
            unnumbered.append(f)
            continue
        if f.number not in sections:
            raise ValueError(
                f"formula {f.symbol} ({f.description_uk}) cites ({f.number}), which {EQUATIONS_TABLE} does not list"
            )
        places = sections[f.number]
        if len(places) == 1:
            attached[(f.number, places[0])].append(f)
        elif f.section in places:
            attached[(f.number, f.section)].append(f)
        else:
            raise ValueError(
                f"formula {f.symbol} ({f.description_uk}) cites ({f.number}), which the book prints in "
                f"§{', §'.join(places)}; its section {f.section!r} says neither"
            )
    for table, what in ((implementations, "implementation"), (also, "formula")):
        for key in table:
            if key not in seen:
                raise ValueError(
                    f"an {what} is given for ({key[0]}) in §{key[1]}, which {EQUATIONS_TABLE} does not list"
                )
    out = []
    for row in rows:
        key = (row["number"], row["section"])
        objects, note = implementations.get(key, ((), ""))
        extra = tuple(f for f in also.get(key, ()) if not any(f is g for g in attached[key]))
        out.append(
            Entry(
                row["number"],
                row["section"],
                row["description"],
                tuple(attached[key]) + extra,
                tuple(_dotted(*o) if isinstance(o, tuple) else _dotted(o) for o in objects),
                note,
                reused_in=tuple(s for s in sections[row["number"]] if s != row["section"]),
            )
        )
    for key in sheet_keys:
        out.append(
            Entry(
                "",
                "",
                _SHEET_TITLES.get(key, key),
                (),
                (_dotted(formula_sheet.comparison, key),),
                _SHEET_NOTES.get(key, ""),
                key=key,
            )
        )
    return FormulaIndex(tuple(out), tuple(unnumbered))


@lru_cache(maxsize=None)
def index() -> FormulaIndex:
    """The course's index, built once per session from ``data/equations_practicum.csv`` and :func:`course_formulas`."""
    return build_index(read_table(EQUATIONS_TABLE).rows, course_formulas(), _implementations(), _also())


def all_entries() -> tuple[Entry, ...]:
    """Every entry: the practicum's equations in the order printed, then the formula sheet's entries."""
    return index().entries


def unnumbered_formulas() -> tuple[Formula, ...]:
    """The course's formulas that cite no equation number (stated in a section or a task, or gyrolab's own helpers)."""
    return index().unnumbered


def _normalized(number) -> str:
    text = str(number).strip()
    if text.startswith("(") and text.endswith(")"):
        text = text[1:-1].strip()
    return text


def entries(number) -> tuple[Entry, ...]:
    """Every entry with this equation number (two for a reused one) or formula-sheet key.

    Raises
    ------
    ValueError
        If ``number`` is neither a well-formed equation number the practicum prints nor a formula-sheet key.
    """
    text = _normalized(number)
    found = tuple(e for e in all_entries() if (e.key or e.number) == text)
    if found:
        return found
    keys = ", ".join(f"«{e.key}»" for e in all_entries() if e.key)
    if not EQUATION_NUMBER.fullmatch(text):
        raise ValueError(
            f"{number!r:.80} is not an equation number of the form N.M (e.g. 4.9) nor a formula-sheet key; keys: {keys}"
        )
    ranges = []
    for chapter in sorted({e.number.split(".")[0] for e in all_entries() if e.number}):
        last = max(int(e.number.split(".")[1]) for e in all_entries() if e.number.startswith(f"{chapter}."))
        ranges.append(f"({chapter}.1)–({chapter}.{last})")
    raise ValueError(
        f"the practicum prints no equation ({text:.80}); it numbers {', '.join(ranges)}; formula-sheet keys: {keys}"
    )


def formula(number, section: str | None = None) -> Entry:
    """The entry of an equation number (``"4.9"``, ``"(4.9)"``) or of a formula-sheet key (``"СЗГ"``).

    Raises
    ------
    AmbiguousNumberError
        If the book prints the number in more than one section and ``section`` is not given (the message lists them).
    ValueError
        If there is no such number or key, or the number is not printed in ``section``.
    """
    found = entries(number)
    if section is not None:
        chosen = [e for e in found if e.section == str(section).strip()]
        if not chosen:
            raise ValueError(
                f"({found[0].number or found[0].key}) is not printed in §{section!s:.80}; it is in "
                f"§{', §'.join(e.section for e in found)}"
            )
        return chosen[0]
    if len(found) > 1:
        where = ", ".join(f"§{e.section} ({e.description_uk})" for e in found)
        times = {2: "twice", 3: "three times"}.get(len(found), f"{len(found)} times")
        raise AmbiguousNumberError(
            f"the practicum prints ({found[0].number}) {times}: {where}; "
            f"give the section, e.g. formula({found[0].number!r}, section={found[0].section!r})"
        )
    return found[0]


@lru_cache(maxsize=None)
def _steps() -> tuple:
    """``(task id, formula)`` for every step of every variant's worked solution of the book's tasks.

    A symbolic task (chapters 2–3: derivations, no formula steps) is recognised by its first variant and not
    solved further: that would only re-derive equations with no step to read.
    """
    out = []
    for task in BOOK_TASKS:
        for variant in task.variants:
            steps = task.solve(variant).steps
            if not steps and variant == task.variants[0]:
                break
            out.extend((task.id, step.formula) for step in steps)
    return tuple(out)


def _cites(f: Formula, entry: Entry) -> bool:
    return bool(entry.number) and f.number == entry.number and (not entry.reused_in or f.section == entry.section)


def tasks_using(item) -> tuple[str, ...]:
    """The ids of the book's tasks whose worked solutions use ``item`` — an :class:`Entry` or a :class:`Formula`.

    A step uses an entry when its formula is one of the entry's or cites the entry's number (in its section,
    for a reused number); it uses a formula when its formula is that formula.

    >>> tasks_using(formula("2.19", section="2.1.6")), tasks_using(formula("2.19", section="2.3.1"))
    (('2.12',), ())
    """
    if isinstance(item, Entry):
        used = [task for task, f in _steps() if f in item.formulas or _cites(f, item)]
    elif isinstance(item, Formula):
        used = [task for task, f in _steps() if f == item]
    else:
        raise TypeError(f"tasks_using takes an Entry or a Formula, got {type(item).__name__} {item!r}")
    return tuple(dict.fromkeys(used))
