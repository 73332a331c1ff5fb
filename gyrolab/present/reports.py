"""Book pages generated from data: the planet tables side by side, their self-consistency, the errata.

Each report has an HTML representation for the book and a plain-text one that
nbval compares.

Examples
--------
>>> print(repr(PlanetSourcesTable()).splitlines()[0])
Параметри планет: додаток практикуму (П); * — опорний конспект (К) подає інше значення
>>> len(ErrataReport().answer_rows) > 0
True
"""
from __future__ import annotations

import html

import sympy as sp

from gyrolab.core.check import compare_task
from gyrolab.core.errata import answer_errata, text_errata
from gyrolab.core.invariants import InvariantError
from gyrolab.core.tables import read_table
from gyrolab.core.units import unit_text
from gyrolab.course.chapter4.tasks import planet_periods
from gyrolab.course.errata import PROOFS
from gyrolab.course.formula_sheet import compare_all
from gyrolab.course.planets import FIELDS, all_planets, compare_sources, density_from_mass, get_planet, gravitational_constant, surface_gravity_from_mass
from gyrolab.course.registry import get_task
from gyrolab.mechanics.bodies import dotted
from gyrolab.present.captions import caption, result_symbol
from gyrolab.present.views import erratum_anchor, printed_unit_text

__all__ = ["PlanetSourcesTable", "PlanetConsistencyTable", "PlanetPeriodsTable", "FormulaSheetReport", "ErrataReport",
           "gravitational_constants", "source_differences"]

_FIELD_UK = {
    "radius": "радіус поверхні",
    "mean_density": "середня густина",
    "mass": "маса",
    "gravity": "прискорення вільного падіння",
    "rotation_period_days": "період власного обертання",
    "rotation_period": "період власного обертання",
    "orbit_radius": "радіус орбіти",
    "orbital_period_days": "період обігу",
    "orbital_period": "період обігу",
}


def _text_table(rows) -> str:
    widths = [max(len(str(r[i])) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows)


def _html_table(header, rows, marks=None, caption="") -> str:
    marks = marks or set()
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = []
    for i, r in enumerate(rows):
        cells = "".join(
            f"<td class='gl-diff'><b>{html.escape(str(c))}</b></td>" if (i, j) in marks else f"<td>{html.escape(str(c))}</td>"
            for j, c in enumerate(r)
        )
        body.append(f"<tr>{cells}</tr>")
    cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
    return f"<table class='gl-table'>{cap}<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


class PlanetSourcesTable:
    """The planet parameters laid out as in the seeds (parameters × planets), both sources in one table.

    A cell shows the practicum's printed value; where the formula sheet's value differs (not only
    in how it is written), the cell shows both, «П … / К …», and is highlighted.
    """

    #: The seeds' two groups of bodies.
    GROUPS = {"планети земної групи": ("mercury", "venus", "earth", "moon", "mars"), "планети-гіганти": ("jupiter", "saturn", "uranus", "neptune")}

    def __init__(self):
        self.differences = {(d.planet, d.field) for d in compare_sources()}
        self._practicum = read_table("planets_practicum.csv")
        self._sheet = read_table("planets_formula_sheet.csv")

    def _cell(self, planet_id: str, field: str) -> tuple[str, bool]:
        p, q = get_planet(planet_id), get_planet(planet_id, "formula_sheet")
        if (planet_id, field) in self.differences:
            sheet_unit = printed_unit_text(self._sheet.unit(field))
            return f"П {p.printed[field]} / К {q.printed[field]} {sheet_unit}", True
        return p.printed[field], False

    def _rows(self, planets):
        rows, marks = [], set()
        for i, field in enumerate(FIELDS):
            row = [f"{_FIELD_UK[field]}, {printed_unit_text(self._practicum.unit(field))}"]
            for j, pid in enumerate(planets, start=1):
                text, differs = self._cell(pid, field)
                row.append(text + (" *" if differs else ""))
                if differs:
                    marks.add((i, j))
            rows.append(row)
        return rows, marks

    def __repr__(self):
        out = ["Параметри планет: додаток практикуму (П); * — опорний конспект (К) подає інше значення"]
        for title, planets in self.GROUPS.items():
            rows, _ = self._rows(planets)
            header = ["параметр"] + [get_planet(p).name_uk for p in planets]
            out += ["", title, _text_table([header] + rows)]
        return "\n".join(out)

    def _repr_html_(self):
        out = []
        for title, planets in self.GROUPS.items():
            rows, marks = self._rows(planets)
            header = ["параметр"] + [get_planet(p).name_uk for p in planets]
            n = len(marks)
            out.append(_html_table(header, rows, marks, f"{title.capitalize()}: П — додаток практикуму, К — опорний конспект; виділено розбіжності ({n})"))
        return "\n".join(out)


class PlanetConsistencyTable:
    """Each table checked against itself: γM/R² vs the printed g, M/(4/3πR³) vs the printed ρ, days vs seconds."""

    def __init__(self, source: str = "practicum"):
        self.source = source
        self.header = ["планета", "g надр., м/с²", "γM/R², м/с²", "ρ надр., кг/м³", "M/(4/3πR³), кг/м³", "період обігу: доби/секунди"]
        self.rows = []
        for p in all_planets(source):
            ratio = float((p.orbital_period_days / p.orbital_period).to(""))
            self.rows.append(
                [
                    p.name_uk,
                    p.printed["gravity"],
                    f"{surface_gravity_from_mass(p).magnitude:.3f}",
                    p.printed["mean_density"],
                    f"{density_from_mass(p).magnitude:.0f}",
                    f"{ratio:.4f}",
                ]
            )

    def __repr__(self):
        return f"Самоузгодженість таблиці ({self.source})\n" + _text_table([self.header] + self.rows)

    def _repr_html_(self):
        return _html_table(self.header, self.rows, caption=f"Таблиця «{self.source}», перевірена сама собою")


class ErrataReport:
    """The errata page: printed answers that are wrong, and wrong formulas, claims and data of the seeds.

    Every answer erratum is re-verified by the checker while the report is built,
    every text erratum by its check function, whose computed evidence the report shows.
    """

    def __init__(self, chapter: str | None = None):
        self.chapter = chapter
        errata = [e for e in answer_errata() if chapter is None or str(e.chapter) == chapter]
        compared = {}
        for task_id in dict.fromkeys(e.task for e in errata):
            for c in compare_task(get_task(task_id)):
                compared[(c.task, c.variant, c.quantity)] = c
        self.answer_rows = []
        for e in errata:
            c = compared[(e.task, e.variant, e.quantity)]
            if c.status != "erratum":
                raise InvariantError(f"erratum {e.id} does not reproduce: {c.erratum_problem or c.status}")
            task = get_task(e.task)
            label, symbol = task.quantity(e.quantity).label_uk, result_symbol(task.solve(e.variant), e.quantity)
            named = (caption(label, symbol), caption(label, symbol, html=True))  # plain text, HTML: never the internal name
            self.answer_rows.append((e, c, task.variant_labels.get(e.variant, e.variant), named))
        self.text_rows = []
        for t in text_errata():
            if chapter is not None and t.chapter != chapter:
                continue
            if t.id not in PROOFS:
                raise InvariantError(f"text erratum {t.id} has no proof")
            self.text_rows.append((t, PROOFS[t.id]()))

    def __repr__(self):
        lines = ["Похибки у надрукованих відповідях:"]
        for e, c, variant, (named, _) in self.answer_rows:
            lines.append(f"  {e.id}: задача {e.task}, {variant}, {named}: книга {e.printed}, наше {c.ours_text} — {e.cause}")
        lines.append("Похибки в тексті й даних:")
        for t, evidence in self.text_rows:
            lines.append(f"  {t.id} ({t.where}): {t.cause}")
        return "\n".join(lines)

    def _repr_html_(self):
        out = []
        by_chapter: dict = {}
        for row in self.answer_rows:
            by_chapter.setdefault(str(row[0].chapter), []).append(row)
        for chapter, rows in by_chapter.items():
            out.append(f"<h3>Розділ {html.escape(chapter)}: надруковані відповіді</h3>")
            groups_of_rows: dict = {}
            for row in rows:  # one card per (task, quantity, cause, hypothesis): a cause repeated in every row is one finding
                e = row[0]
                groups_of_rows.setdefault((e.task, e.quantity, e.cause, e.hypothesis), []).append(row)
            for group in groups_of_rows.values():
                out.append(_answer_card(group[0]) if len(group) == 1 else _answer_group_card(group))
        groups: dict = {}
        for t, evidence in self.text_rows:
            groups.setdefault(t.chapter, []).append((t, evidence))
        for chapter, rows in groups.items():
            title = "Додаток: дані планет" if chapter == "appendix" else f"Розділ {chapter}: теорія"
            out.append(f"<h3>{html.escape(title)}</h3>")
            for t, evidence in rows:
                out.append(
                    _card(
                        t.id,
                        html.escape(t.where),
                        [
                            ("надруковано", html.escape(t.printed)),
                            ("правильно", html.escape(t.corrected)),
                            ("причина", html.escape(t.cause)),
                            ("обчислено під час побудови", html.escape(evidence)),
                        ],
                        html.escape(t.evidence),
                    )
                )
        return "\n".join(out)


def _answer_card(row) -> str:
    e, c, variant, (_, named) = row
    unit = html.escape(printed_unit_text(c.unit))
    return _card(
        e.id,
        f"задача {html.escape(e.task)}, {html.escape(variant)}: {named}",
        [
            ("книга", f"{html.escape(e.printed)} {unit}"),
            ("наше", f"<b>{html.escape(c.ours_text)}</b> {unit}"),
            ("причина", html.escape(e.cause)),
            ("гіпотеза, перевірена обчисленням", html.escape(e.hypothesis_uk)),
        ],
        html.escape(e.evidence),
    )


def _answer_group_card(rows) -> str:
    """Errata of one quantity of one task with the same cause and hypothesis: one card, a row per variant.

    Every erratum keeps its anchor (on its table row), so links from the comparison tables still land on it.
    """
    e0, c0, _, (_, named) = rows[0]
    unit = html.escape(printed_unit_text(c0.unit))
    body = "".join(
        f"<tr id='{erratum_anchor(e.id)}'><td>{html.escape(variant)}</td><td>{html.escape(e.printed)}</td>"
        f"<td><b>{html.escape(c.ours_text)}</b></td></tr>"
        for e, c, variant, _ in rows
    )
    table = f"<table class='gl-table'><thead><tr><th>варіант</th><th>книга, {unit}</th><th>наше, {unit}</th></tr></thead><tbody>{body}</tbody></table>"
    evidences = list(dict.fromkeys(e.evidence for e, _, _, _ in rows))
    items = "".join(
        f"<dt>{html.escape(k)}</dt><dd>{v}</dd>"
        for k, v in (("причина", html.escape(e0.cause)), ("гіпотеза, перевірена обчисленням", html.escape(e0.hypothesis_uk)))
    )
    ids = f"{rows[0][0].id} … {rows[-1][0].id}"
    return (
        f"<div class='gl-erratum-card'><p><b>{html.escape(ids)}</b> — задача {html.escape(e0.task)}: {named}, "
        f"{len(rows)} варіантів</p>{table}<dl class='gl-fields'>{items}</dl>"
        + "".join(f"<p>{html.escape(text)}</p>" for text in evidences)
        + "</div>"
    )


def _card(erratum_id: str, title_html: str, fields, evidence_html: str) -> str:
    """One erratum as a block: id and where (HTML, escaped by the caller), a short field list, the evidence paragraph."""
    items = "".join(f"<dt>{html.escape(k)}</dt><dd>{v}</dd>" for k, v in fields)
    return (
        f"<div class='gl-erratum-card' id='{erratum_anchor(erratum_id)}'>"
        f"<p><b>{html.escape(erratum_id)}</b> — {title_html}</p>"
        f"<dl class='gl-fields'>{items}</dl><p>{evidence_html}</p></div>"
    )


class PlanetPeriodsTable:
    """Per planet: the Schuler period and the reference instrument's natural periods (chapter 4)."""

    #: column → (heading, display unit)
    COLUMNS = {
        "schuler": ("період Шулера", "min"),
        "pendulous_compass": ("маятниковий гірокомпас (4.8)", "min"),
        "two_degree_compass": ("двоступеневий гірокомпас (4.7)", "s"),
        "gyropendulum_slow": ("гіромаятник, повільні (прецесійні) коливання (4.2)", "s"),
        "gyropendulum_fast": ("гіромаятник, нутаційні коливання (4.3)", "ms"),
    }

    def __init__(self):

        self.rows = [(p, planet_periods(p.id)) for p in all_planets()]

    def _table(self):

        header = ["планета", *(f"{h}, {unit_text(u)}" for h, u in self.COLUMNS.values())]
        rows = [[p.name_uk, *(f"{periods[k].to(u).magnitude:.4g}" for k, (_, u) in self.COLUMNS.items())] for p, periods in self.rows]
        return header, rows

    def __repr__(self):
        header, rows = self._table()
        return "Періоди на планетах (еталонний прилад)\n" + _text_table([header, *rows])

    def _repr_html_(self):
        header, rows = self._table()
        return _html_table(header, rows, caption="Періоди на планетах для еталонного приладу (data/reference_instrument.csv)")


class FormulaSheetReport:
    """Every equation of the lecture formula sheet, typeset, with how our derivation compares (chapter 3)."""

    VERDICT_UK = {"reproduced": "відтворено нашим виведенням", "differs": "розходиться з нашим виведенням", "not derivable": "поза моделями курсу"}
    #: where the workbook derives (or uses) each entry
    WHERE = {
        "диференціювання": "розділ 2, правило (2.11)/(2.12); задача 2.7",
        "прецесія": "розділ 2, закон прецесії (2.15)/(2.16)",
        "СЗГ": "розділ 3, задача 3.4",
        "Булгаков": "розділ 3, закон моментів для K = K·z_K",
        "РПР, РНР, РВР": "—",
        "ГМ, кути осциляції": "розділ 3, задача 3.5 (варіант 1)",
        "ГМ, кути Ейлера": "розділ 3, задача 3.5 (варіант 2)",
        "ГКП": "розділ 3, задача 3.6",
        "ГКП, прецесійні (опорні)": "—",
        "ГКП, прецесійні (відносні)": "граничний випадок — задача 3.6",
        "ГМ, прецесійні (рухома основа)": "—",
        "МГК": "—",
        "ДГ": "граничний випадок — задача 3.6",
    }

    def __init__(self):

        self.comparisons = compare_all()

    def _equations_latex(self, c) -> str:

        rows = r" \\ ".join(f"{sp.latex(dotted(e.lhs))} &= {sp.latex(dotted(e.rhs))}" for e in c.sheet)
        return rf"\begin{{aligned}} {rows} \end{{aligned}}"

    def _repr_markdown_(self) -> str:
        lines = []
        for c in self.comparisons:
            mark = {"reproduced": "✓", "differs": "✗", "not derivable": "—"}[c.verdict]
            lines += [
                f"### {c.title_uk}", "", f"$$ {self._equations_latex(c)} $$", "",
                f"**{mark} {self.VERDICT_UK[c.verdict]}.** Де в зошиті: {self.WHERE.get(c.key, '—')}.", "",
                c.detail.replace("*", r"\*").replace("_", r"\_") + ".", "",
            ]
        return "\n".join(lines)

    def __repr__(self) -> str:
        return "\n".join(f"{c.key}: {c.verdict}" for c in self.comparisons)


def gravitational_constants() -> str:
    """The gravitational constant γ as each place of the seeds prints it, one line each."""
    return "\n".join(f"{source:20s} γ = {gravitational_constant(source):~P}" for source in ("practicum_text", "practicum_appendix", "formula_sheet"))


def source_differences() -> str:
    """Every datum on which the two planet tables differ: both printed values and the relative difference."""
    return "\n".join(
        f"{d.planet:8s} {d.field:13s} практикум: {d.printed_practicum:>8s}   конспект: {d.printed_formula_sheet:>8s}   різниця {100 * d.relative:+.1f} %"
        for d in compare_sources()
    )
