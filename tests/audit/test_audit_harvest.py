"""The surfaces' harvesters (tests/audit/surfaces.py) read what a person sees, and a surface's test (strict.py) fails
as it should: each on planted pages, files, figures and outputs."""

from __future__ import annotations

import io
import json
import pathlib

import matplotlib
import PIL.Image
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import strict  # noqa: E402
import surfaces  # noqa: E402
from catalogue import Finding  # noqa: E402

from gyrolab.present.figures import png_of  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]

#: A page of the built book with a defect planted in each place a reader reads, and the same defects where no reader
#: reads them (a script, a style, a code cell's input).
PAGE = """<html lang="uk"><head><title>Розділ 9</title><style>.x { content: "2 варіантів"; }</style>
<script>var s = "Рівняння лагранжа";</script></head><body>
<a class="skip-link" href="#main">Skip to main content</a>
<h2>Задача 9.1<a class="headerlink" href="#z" title="Link to this heading">#</a></h2>
<div class="cell docutils container">\
<div class="cell_input docutils container"><pre>x = H*u_m**2  # 54 надрукованих відповідей</pre></div>
<div class="cell_output docutils container"><div class="gl-switch docutils container">
<div class="gl-variant gl-variant-shown docutils container"><p>Період: 25 772 років</p></div>
<div class="gl-variant docutils container"><p>Варіант, що схований: 433 діб і рівняння жильбера</p>
<img alt="Рисунок: omega_pr" src="../_images/x.png"></div></div>
<div class="output text_plain highlight-myst-ansi notranslate">\
<div class="highlight"><pre>[ 2.9  -0.1 ]</pre></div></div>
</div></div>
<p>Формула <span class="math notranslate nohighlight">\\(\\text{False}\\)</span>, а поруч $$ True $$ і \\(\\xi_2\\);
у тексті ж \\psi і <code class="docutils literal notranslate"><span class="pre">gyrolab/data/x.csv</span></code>,
<code class="docutils literal notranslate"><span class="pre">python -m gyrolab</span></code>.</p>
<div class="math notranslate nohighlight">\\[ M = 6.420 \\cdot 10^{23} \\]</div>
<table><tr><th>довжина маятника з періодом $T_c$</th><td>T<sub>o</sub>, Дж</td></tr></table>
<button title="Toggle secondary sidebar" aria-label="Color mode"></button><input placeholder="Search this book...">
</body></html>"""


def _kinds(findings):
    return sorted((f.kind, f.match) for f in findings)


def test_a_page_is_read_where_a_reader_reads_it():
    found = _kinds(surfaces.judge(surfaces.html_segments(PAGE, "book/chapter9.html")))
    assert found == sorted(
        [
            ("english", "Skip"),
            ("english", "to"),
            ("english", "main"),
            ("english", "content"),
            ("english", "Link"),
            ("english", "to"),
            ("english", "this"),
            ("english", "heading"),
            ("numeral-agreement", "25 772 років"),
            ("numeral-agreement", "433 діб"),
            ("proper-name-case", "жильбера"),
            ("identifier", "omega_pr"),
            ("decimal-point", "2.9"),
            ("hyphen-minus", "-0"),
            ("decimal-point", "0.1"),
            ("truth-value", "\\text{False}"),
            ("truth-value", "True"),
            ("raw-tex", "\\psi"),
            ("identifier", "gyrolab/data/x.csv"),
            ("decimal-point", "6.420"),
            ("raw-tex", "$T_c$"),
            ("english", "Toggle"),
            ("english", "secondary"),
            ("english", "sidebar"),
            ("english", "Color"),
            ("english", "mode"),
            ("english", "Search"),
            ("english", "this"),
            ("english", "book"),
        ]
    )


def test_math_is_split_from_the_text_and_a_subscript_from_its_base():
    segments = surfaces.html_segments(PAGE, "p")
    math = [s.text for s in segments if s.context == "math"]
    assert math == ["\\text{False}", "True", "\\xi_2", "M = 6.420 \\cdot 10^{23}"]
    assert [s.text for s in segments if s.context == "code"] == ["gyrolab/data/x.csv", "python -m gyrolab"]
    assert not [
        f for f in surfaces.judge(segments) if f.match in ("To", "\\xi_2", "python")
    ]  # T<sub>o</sub>, math, code
    assert {s.at for s in segments if "433" in s.text} == {"Задача 9.1"}


def test_markdown_is_read_rendered():
    found = _kinds(
        surfaces.judge(
            surfaces.markdown_segments(
                "**Дано:** $M = 6.420 \\cdot 10^{23}$, $$ \\text{None} $$; _курсив_ і `benchmarks/run.py`", "sheet .md"
            )
        )
    )
    assert found == [("decimal-point", "6.420"), ("identifier", "benchmarks/run.py"), ("truth-value", "\\text{None}")]


def test_a_csv_file_is_read_cell_by_cell():
    found = surfaces.judge(
        surfaces.csv_segments("\ufeffno;ПІБ;ours\n1;Коваль Анна;-0,5\n2;Мельник Петро;2.578e4\n", "key.csv")
    )
    assert [(f.kind, f.match, f.at) for f in found] == [
        ("english", "no", "рядок 1, стовпець 1"),
        ("english", "ours", "рядок 1, стовпець 3"),
        ("decimal-point", "2.578e4", "рядок 3, стовпець 3"),
    ]


def _figure_png() -> bytes:
    fig, ax = plt.subplots()
    ax.plot([0, 0.0005], [1, 2], label="T-4.21")
    ax.annotate("0.0002", (0.0002, 1.5))  # png_of writes the ticks in the reader's notation; a text can still err
    ax.set_title("удар тривалістю 0.001 с, $T_c = 2\\pi\\sqrt{R/g}$")
    ax.set_xlabel("$\\vartheta_m$, ″")
    ax.legend()
    data = png_of(fig)
    plt.close(fig)
    return data


def test_a_figure_is_read_by_the_texts_it_carries():
    from gyrolab.present.figures import png_texts

    found = surfaces.judge(surfaces.figure_segments(png_texts(_figure_png()), "book/chapter9.html", "x.png"))
    kinds = {(f.kind, f.match) for f in found}
    assert ("identifier", "T-4.21") in kinds and ("decimal-point", "0.001") in kinds
    assert ("decimal-point", "0.0002") in kinds  # an annotation
    assert not [f for f in found if f.kind == "raw-tex"]  # mathtext is math


def _built(tmp_path, page=PAGE) -> pathlib.Path:
    """A built book: every page of _toc.yml (the planted page as the first chapter), a search page, a figure."""
    from gyrolab.present.booktoc import toc_pages

    built = tmp_path / "html"
    for name in toc_pages(ROOT):
        path = built / f"{name}.html"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(
            page if name == "book/chapter1" else '<html lang="uk"><body><p>Порожньо.</p></body></html>',
            encoding="utf-8",
        )
    (built / "search.html").write_text("<html><body><h1>Search</h1></body></html>", encoding="utf-8")
    (built / "_images").mkdir()
    (built / "_images" / "x.png").write_bytes(_figure_png())
    (built / "_static").mkdir()
    return built


def test_the_pages_surface_reads_every_page_and_the_search_page(tmp_path):
    found = surfaces.pages_surface(_built(tmp_path))
    assert {f.where for f in found} == {"book/chapter1.html", "search.html"}
    assert ("search.html", "Search") in {(f.where, f.match) for f in found}


def test_an_animation_is_read_by_the_words_it_draws_and_its_number_format(tmp_path):
    data = {
        "title": "Рух: 2 варіантів",
        "xlabel": "omega_pr",
        "minus": "-",
        "decimal": ".",
        "x": {"b64": "AAAA"},
        "kind": "rotor",
    }
    page = PAGE.replace(
        "</body>", f'<script type="application/json" class="gl-anim-data">{json.dumps(data)}</script></body>'
    )
    found = [f for f in surfaces.pages_surface(_built(tmp_path, page)) if f.at.startswith("анімація")]
    assert _kinds(found) == [
        ("decimal-point", 'decimal: "."'),
        ("hyphen-minus", 'minus: "-"'),
        ("identifier", "omega_pr"),
        ("numeral-agreement", "2 варіантів"),
    ]


def test_the_themes_scripts_are_read_unless_translated(tmp_path):
    built = _built(tmp_path)
    (built / "_static" / "searchtools.js").write_text(
        'x = _("Search Results"); y = _(`Searching`); z = _("Пошук")', encoding="utf-8"
    )
    (built / "_static" / "copybutton.js").write_text(
        "const messages = {\n  'en': {\n    'copy': 'Copy',\n  },\n  'de' : {\n    'copy': 'Kopieren',\n  },\n}\n",
        encoding="utf-8",
    )
    assert _kinds(surfaces.judge(surfaces.interface_segments(built))) == [
        ("english", "Copy"),
        ("english", "Results"),
        ("english", "Search"),
        ("english", "Searching"),
    ]
    (built / "_static" / "translations.js").write_text(
        'Documentation.addTranslations({"locale": "uk", "messages": {"Search Results": "Результати пошуку"}, '
        '"plural_expr": "0"});',
        encoding="utf-8",
    )
    assert _kinds(surfaces.judge(surfaces.interface_segments(built))) == [("english", "Copy"), ("english", "Searching")]


def test_the_search_index_shows_a_headings_tex_and_indexes_tex_commands(tmp_path):
    built = _built(tmp_path)
    index = {
        "titles": ["Задача 4.2: дзига з ml^2 = J_e"],
        "alltitles": {"Кути": []},
        "terms": {"frac": 1, "cdot": 1, "гіроскоп": 1, "code": 1},
    }
    (built / "searchindex.js").write_text(f"Search.setIndex({json.dumps(index)})", encoding="utf-8")
    page = '<html><body><p>code <span class="math">\\(\\frac{1}{2} \\cdot x\\)</span></p></body></html>'
    (built / "book" / "chapter2.html").write_text(page, encoding="utf-8")
    found = surfaces.search_surface(built)
    assert _kinds(found) == [("raw-tex", "^"), ("raw-tex", "_"), ("raw-tex", "cdot"), ("raw-tex", "frac")]


def test_every_figure_a_page_shows_is_read_and_one_without_texts_fails(tmp_path):
    built = _built(tmp_path)
    found = surfaces.figures_surface(built)
    assert {(f.where, f.at) for f in found} == {("book/chapter1.html", "x.png")}
    bare = io.BytesIO()
    PIL.Image.new("RGB", (2, 2)).save(bare, format="PNG")  # a PNG not drawn by gyrolab: no texts chunk
    (built / "_images" / "x.png").write_bytes(bare.getvalue())
    with pytest.raises(ValueError, match="PNGs without their figure's texts"):
        surfaces.figures_surface(built)


def test_a_missing_page_is_an_error_not_a_clean_surface(tmp_path):
    built = _built(tmp_path)
    (built / "book" / "errata.html").unlink()
    with pytest.raises(FileNotFoundError, match="errata.html"):
        surfaces.pages_surface(built)


def test_a_printed_page_is_read_by_paragraphs_and_cells_and_its_part():
    sheet = (
        "Розділ 1\n\n   Текст, що переноситься: у 1,5 рази\n   на другий рядок.\n\n   ω      -0,01      T day\n\n"
        "   за умовою задачі: k = 47\n   період власного обертання\n"
    )  # MathJax's 4/7 at a line's end: no count
    found = surfaces.printed_findings(["Титул", sheet], [(1, "Розділ 1")], {"day"})
    assert [(f.where, f.at, f.kind, f.match) for f in found] == [
        ("PDF: Розділ 1", "аркуш 2", "numeral-agreement", "1,5 рази"),
        ("PDF: Розділ 1", "аркуш 2", "hyphen-minus", "-0"),
    ]


def test_math_and_code_words_of_the_sources(tmp_path):
    (tmp_path / "index.md").write_text("Виконайте `make lab`; $T_{day} = a t$.", encoding="utf-8")
    surfaces._MATH_WORDS = None
    try:
        words = surfaces.math_and_code_words(tmp_path)
    finally:
        surfaces._MATH_WORDS = None
    assert {"make", "lab", "T", "day", "Tday", "at"} <= words and "Виконайте" not in words


def test_a_command_is_read_on_both_streams_with_what_the_teacher_typed_left_out(monkeypatch):
    def run(argv):
        return (
            2,
            "usage: python -m gyrolab [-h] {list,solve} ...\n    list      list the tasks\n",
            f"python -m gyrolab: error: invalid choice: '{argv[0]}' in /tmp/x/a (2 варіантів)\n",
        )

    monkeypatch.setattr(surfaces, "_run", run)
    segments = surfaces._command_segments("bogus", ["bogus"], {"/tmp/x": "ТЕКА"})
    assert [s.where for s in segments] == ["bogus (stdout)", "bogus (stderr)"]
    assert "'…'" in segments[1].text and "ТЕКА/a" in segments[1].text and "bogus" not in segments[1].text
    found = _kinds(surfaces.judge(segments))
    assert found == sorted(
        [
            ("english", "choice"),
            ("english", "error"),
            ("english", "invalid"),
            ("english", "in"),
            ("english", "list"),
            ("english", "tasks"),
            ("english", "the"),
            ("english", "usage"),
            ("numeral-agreement", "2 варіантів"),
        ]
    )


def test_a_widget_box_is_read_by_its_words_and_its_verdict():
    import ipywidgets
    from IPython.display import HTML

    out = ipywidgets.Output()
    out.append_display_data(HTML("<div>✘ Неправильно: 2 варіантів</div>"))
    box = ipywidgets.VBox(
        [
            ipywidgets.Dropdown(description="Quantity:", options=[("omega_pr", "w")]),
            ipywidgets.HBox(
                [ipywidgets.Text(placeholder="e.g. 833 hertz"), ipywidgets.Button(description="Перевірити")]
            ),
            out,
        ]
    )
    found = _kinds(surfaces.judge(surfaces.widget_segments(box, "self-check")))
    assert found == [
        ("english", "Quantity"),
        ("english", "hertz"),
        ("identifier", "omega_pr"),
        ("numeral-agreement", "2 варіантів"),
    ]


def test_what_a_student_typed_is_theirs():
    assert (
        surfaces._without_typed("Не вдалося прочитати «Гц**9**9»: «x»", "833 Гц**9**9")
        == "Не вдалося прочитати «…»: «x»"
    )
    segments = surfaces._without_answers([surfaces.Segment("gradebook.html", "введено «3.255 с» і «0.5»")], {"3.255 с"})
    assert segments[0].text == "введено «…» і «0.5»"
    assert surfaces.typing_examples("напр. «sin(alpha)*cos(beta)»") == "напр. «sin(alpha)·cos(beta)»"
    assert surfaces.typing_examples("вираз, напр. sin(a)*b^2") == "вираз, напр. sin(a)·bˆ2"
    assert surfaces.typing_examples("H*u_m**2; наприклад 2") == "H*u_m**2; наприклад 2"


# --------------------------------------------------------------------- strictness

F = Finding("english", "Home", "На початок (Home)", "book/chapter2.html", "анімація 1")


def test_a_surface_with_any_finding_fails_and_names_it():
    check_ok = strict.check("pages", [])  # nothing found: passes
    assert check_ok is None
    with pytest.raises(
        AssertionError, match=r"(?s)1 reader-text defects on surface «pages».*book/chapter2.html · english · «Home»"
    ):
        strict.check("pages", [F])
    assert "… and 1 more" in strict.failure("pages", [F, F], limit=1)
