"""What the book's notebooks show a reader, read from their stored outputs (nbval keeps those equal to a fresh run)."""

from __future__ import annotations

import html
import pathlib
import re

import nbformat
import pytest
import sympy as sp

from gyrolab.core.derivation import Derivation

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
#: A display formula whose two sides are the same text: ``$$ g m = g m $$``.
TAUTOLOGY = re.compile(r"^\$\$ (.+?) = (.+?) \$\$$", re.M)


def _markdown_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            text = out.get("data", {}).get("text/markdown")
            if text:
                yield text


def tautologies(markdown: str) -> list[str]:
    return [m.group(0) for m in TAUTOLOGY.finditer(markdown) if m.group(1).strip() == m.group(2).strip()]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_derivation_step_reads_x_equals_x(path):
    found = [t for md in _markdown_outputs(path) for t in tautologies(md)]
    assert found == []


def test_the_check_finds_a_tautology():
    x = sp.Symbol("x")
    shown = "**demo**\n\nкрок ✓\n\n$$ " + sp.latex(x) + " = " + sp.latex(x) + " $$\n"
    assert tautologies(shown) == ["$$ x = x $$"]
    d = Derivation("demo")
    d.step("крок", sp.Eq(x, x, evaluate=False), check=True)
    d.step("інший крок", sp.Eq(x + 1, 1 + x, evaluate=False), check=True)  # prints alike too: x + 1
    assert tautologies(d._repr_markdown_()) == []
    assert d._repr_markdown_().count("✓") == 2


# --------------------------------------------------------------------- typography of the prose we write

#: A straight apostrophe inside a Ukrainian word (розв'язок): the typographic one is ’ (U+2019).
STRAIGHT_APOSTROPHE = re.compile(r"(?<=[А-Яа-яЄєІіЇїҐґ])'(?=[А-Яа-яЄєІіЇїҐґ])")
#: A breakable space between a number and its unit (60 км/год): it takes a no-break space (U+00A0).  (A degree
#: sign takes no space at all: :data:`SPACE_BEFORE_DEGREE`.)
SPACE_BEFORE_UNIT = re.compile(
    r"(?<=\d) (?=(?:км/год|об/хв|км|мм|см|м/с|м|с|кг|г|Гц|Н|Дж|хв|год|рад|Вт|т)(?![А-Яа-яЄєІіЇїҐґA-Za-z]))"
)
#: A breakable space after an abbreviation that a number follows («рис. 2.3», «табл. 4.1», «п. 1.3.4», «с. 12»).
SPACE_AFTER_ABBREVIATION = re.compile(r"(?<![\w.])(?:[Рр]ис|[Тт]абл|п|с)\. (?=\d)")
#: Spaces around a slash between words («після / до»): the slash joins the words without them.
SPACED_SLASH = re.compile(r"(?<=[А-Яа-яЄєІіЇїҐґ]) / (?=[А-Яа-яЄєІіЇїҐґ])")
#: A percent sign glued to its number or after a breakable space («67%», «67 %»): it takes a no-break space.
PERCENT = re.compile(r"(?<=\d)(?: ?)%")
#: A space between a number and a degree, minute or second sign («6 °»): they stand close.
SPACE_BEFORE_DEGREE = re.compile(r"(?<=\d)[ \u00a0](?=[°′″])")
#: The cross outside mathematics: in the prose it is the vector product only, and that is written in math.
CROSS = re.compile(r"×")
#: An internal id of an erratum (T-1.3.4, D-saturn-density, A-2.12-1-theta_m) shown as text.
ERRATUM_ID = re.compile(r"(?<![\w-])[ATD]-(?:\d|[a-z]{3,})[\w.*-]*")
#: What is not prose: code blocks, display and inline math, inline code.
NOT_PROSE = re.compile(r"```.*?```|\$\$.*?\$\$|\$[^$\n]*\$|`[^`\n]*`", re.S)
#: The number that starts a figure's caption: «Рис. 2.3. » is checked by tests/test_figure_captions.py.
CAPTION_NUMBER = re.compile(r"^Рис\. \d+\.\d+\. ")


def typography_problems(markdown: str) -> list[str]:
    prose = NOT_PROSE.sub(" ", markdown)

    def quoted(kind, pattern, before=8, after=8):
        return [f"{kind}: «{prose[max(0, m.start() - before) : m.end() + after]}»" for m in pattern.finditer(prose)]

    found = quoted("straight apostrophe", STRAIGHT_APOSTROPHE, 12, 12)
    found += quoted("breakable space before a unit", SPACE_BEFORE_UNIT)
    found += quoted("breakable space after an abbreviation", SPACE_AFTER_ABBREVIATION)
    found += quoted("spaces around a slash", SPACED_SLASH)
    found += quoted("percent sign without a no-break space", PERCENT)
    found += quoted("space before a degree sign", SPACE_BEFORE_DEGREE)
    found += quoted("cross outside mathematics", CROSS)
    found += quoted("internal erratum id", ERRATUM_ID, 0, 0)
    return found


def _prose_sources():
    yield "index.md", (ROOT / "book" / "index.md").read_text(encoding="utf-8")
    for path in NOTEBOOKS:
        for k, cell in enumerate(nbformat.read(path, as_version=4).cells):
            if cell.cell_type == "markdown":
                yield f"{path.name}[{k}]", cell.source
            shown = cell.metadata.get("mystnb", {})
            caption, alt = shown.get("figure", {}).get("caption"), shown.get("image", {}).get("alt")
            if caption:
                yield f"{path.name}[{k}] caption", CAPTION_NUMBER.sub("", caption)
            if alt:
                yield f"{path.name}[{k}] alt", alt


def test_the_prose_keeps_its_typography():
    found = [f"{name}: {p}" for name, text in _prose_sources() for p in typography_problems(text)]
    assert found == []


def test_the_typography_check_can_fail():
    planted = "Розв'язок: корабель іде зі швидкістю 60 км/год. Формула $a' = 2 м$ і код `x = 'a'` — не проза."
    assert typography_problems(planted) == [
        "straight apostrophe: «Розв'язок: корабе»",
        "breakable space before a unit: «кістю 60 км/год. »",
    ]


@pytest.mark.parametrize(
    "planted, kind",
    [
        ("як на рис. 2.3 видно", "breakable space after an abbreviation"),
        ("дані табл. 4.1", "breakable space after an abbreviation"),
        ("у п. 1.3.4 практикуму", "breakable space after an abbreviation"),
        ("відношення «після / до»", "spaces around a slash"),
        ("частка 67% енергії", "percent sign without a no-break space"),
        ("частка 67 % енергії", "percent sign without a no-break space"),
        ("кут 6 ° від осі", "space before a degree sign"),
        ("надруковане = наше × 2", "cross outside mathematics"),
        ("див. [T-1.3.4](errata.ipynb)", "internal erratum id"),
        ("див. D-saturn-density", "internal erratum id"),
    ],
)
def test_each_typography_check_can_fail(planted, kind):
    """Each planted defect is found once and by its own check; the corrected text passes."""
    assert [p.split(":")[0] for p in typography_problems(planted)] == [kind]
    fixed = {
        "рис. 2": "рис.\u00a02",
        "табл. 4": "табл.\u00a04",
        "п. 1": "п.\u00a01",
        "після / до": "після/до",
        "67% ": "67\u00a0% ",
        "67 % ": "67\u00a0% ",
        "6 °": "6°",
        "наше × 2": "2 · наше",
        "[T-1.3.4]": "[помилку до п.\u00a01.3.4]",
        "D-saturn-density": "помилку в додатку",
    }
    for wrong, right in fixed.items():
        planted = planted.replace(wrong, right)
    assert typography_problems(planted) == []


def test_the_typography_check_reads_math_and_code_as_not_prose():
    assert typography_problems("вектор $\\mathbf a\\times\\mathbf b$, код `x = 67%` і $$6\\ ° $$") == []


# --------------------------------------------------------------------- a truth value never stands for a formula

#: A boolean, None or NaN typeset where a formula belongs: ``$$ \text{False} $$``, ``$\mathrm{True}$``.
BOOLEAN_FORMULA = re.compile(
    r"\\(?:text|mathrm)\{\s*(?:False|True|None|nan|NaN)\s*\}|\$\$\s*(?:False|True|None|nan)\s*\$\$"
)


def test_no_stored_output_shows_a_truth_value_for_a_formula():
    found = [
        (path.stem, m.group(0))
        for path in NOTEBOOKS
        for md in _markdown_outputs(path)
        for m in BOOLEAN_FORMULA.finditer(md)
    ]
    assert found == []


@pytest.mark.parametrize("task_id", ["3.4", "3.5", "3.6"])
def test_every_variant_of_the_equations_of_motion_shows_its_formulas(task_id):
    """153 derivation steps of chapter 3 once printed ``\\text{False}``: a relation of matrices evaluated to a bool."""
    from gyrolab import get_task
    from gyrolab.present.equations_views import EquationsView

    task = get_task(task_id)
    for variant in task.variants:
        shown = EquationsView(task, task.solve(variant))._repr_markdown_()
        assert BOOLEAN_FORMULA.findall(shown) == [], (task_id, variant)
        assert r"\mathbf{K}" in shown or task_id != "3.4", "the projections of K are shown as a formula"


def test_a_derivation_refuses_a_truth_value_as_its_formula():
    K = sp.Symbol("K")
    d = Derivation("demo")
    with pytest.raises(TypeError, match=r"step 'проєкції' shows False, not a formula"):
        d.step("проєкції", sp.Eq(K, sp.Matrix([1, 2])))  # evaluates to False
    d.step("проєкції", sp.Eq(K, sp.Matrix([1, 2]), evaluate=False))
    assert r"\left[\begin{matrix}1\\2\end{matrix}\right]" in d._repr_markdown_()
    assert BOOLEAN_FORMULA.findall("ось $$ \\text{False} $$ і $\\mathrm{None}$") == ["\\text{False}", "\\mathrm{None}"]


# --------------------------------------------------------------------- references to the practicum's tables

#: A reference to a numbered table in the text («таблиці 2.2», «таблицею 2.1», «табл. 4.1», «таблиці 2.1/2.2»).
TABLE_REFERENCE = re.compile(
    r"(?<!\w)[тТ]абл(?:иц[яіеюь]|ицею|\.)\s*\d+\.\d+(?:\s*(?:,|і|та|–|—|/)\s*\d+\.\d+)*(?=(?P<after>[^\n]{0,40}))"
)


def unqualified_table_references(text: str) -> list[str]:
    """References to a numbered table that do not say whose it is: the book numbers its own tables «Таблиця 2.3.»
    (book/_ext/gyrolab_sphinx.py), so a table of the practicum or of the lecture notes is named so after its number."""
    found = []
    for m in TABLE_REFERENCE.finditer(text):
        if not re.match(r"\s*(?:практикуму|опорного конспекту)", m["after"]):
            found.append(" ".join(text[max(0, m.start() - 12) : m.end()].split()))
    return found


def _reader_texts():
    """(where, text) of what the book's pages show: the prose, the figures' captions, the stored outputs' text, and
    the data files whose text reaches a page (the errata's explanations)."""
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for k, cell in enumerate(nb.cells):
            where = f"{path.stem}, cell {k}"
            if cell.cell_type == "markdown":
                yield where, cell.source
            yield where, cell.metadata.get("mystnb", {}).get("figure", {}).get("caption", "")
            for out in cell.get("outputs", []):
                for mime in ("text/markdown", "text/html", "text/plain"):
                    if mime in out.get("data", {}):
                        yield where, html.unescape(re.sub(r"<[^>]+>", "", out["data"][mime]))
    for path in sorted((ROOT / "gyrolab" / "data").glob("*.csv")):
        yield path.name, path.read_text(encoding="utf-8")


def test_every_reference_to_a_numbered_table_says_whose_it_is():
    assert [(where, ref) for where, text in _reader_texts() for ref in unqualified_table_references(text)] == []


def test_the_table_reference_check_can_fail():
    text = (
        "за таблицею 2.1 практикуму, у заголовку таблиці 2.10 (або ні); табл. 4.1 опорного конспекту, таблиці 2.1/2.2"
    )
    assert unqualified_table_references(text) == ["у заголовку таблиці 2.10", "конспекту, таблиці 2.1/2.2"]
