"""The printed book (make pdf) as a reader gets it: every page rendered by pdftoppm, its text by pdftotext.

Run after ``make pdf``: ``python -m pytest tests/pdf --built-pdf _build/pdf/gyrolab.pdf``.  Checks: A4 sheets;
no blank page; contents and bookmarks that list every page of the book, its sections and its tasks with the sheet
each starts on (each page's sheet opening with its title, each heading printed on its sheet); page numbers on every
sheet but the title; the PDF says its language is Ukrainian; no raw LaTeX left in the text; the figures are there.
The checks themselves are shown to fail on planted PDFs (a blank sheet, raw TeX).
"""

from __future__ import annotations

import html
import json
import pathlib
import re
import sys
import sysconfig

import pytest
from pypdf import PdfReader, PdfWriter

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from pdfcheck import (
    RAW_TEX,
    blank_pages,
    normalised,
    outside_margins,
    page_images,
    page_numbers,
    page_texts,
    page_words,
    parted_lead_ins,
    stranded_headings,
    structure,
    tiny_words,
)  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_pdf"))
from print_book import (  # noqa: E402
    _BREAK_JS,
    _FIT_JS,
    _PAPER_JS,
    CHROMIUM,
    INTRODUCTION,
    MIN_TABLE_ZOOM,
    PAPER,
    TEACHER_PRINTS,
    PrintError,
    heading_sheets,
    print_sheets,
    serve,
)

from gyrolab.core.folders import OutputRefused  # noqa: E402
from gyrolab.present.booktoc import toc_pages  # noqa: E402

sys.path.insert(0, str(ROOT / "tests" / "browser"))
from pagecheck import CHROMIUM_ARGS, interaction_sentences  # noqa: E402  (the browser tests' reader of the same)

A4 = (595.3, 841.9)  # points
MM = 72 / 25.4  # points per millimetre


def _source_cells(page: str) -> list[dict]:
    """A page of the book as its source holds it: a notebook's cells, or a Markdown page as one Markdown cell."""
    md = ROOT / f"{page}.md"
    if md.exists():
        return [{"cell_type": "markdown", "source": md.read_text(encoding="utf-8")}]
    return json.loads((ROOT / f"{page}.ipynb").read_text(encoding="utf-8"))["cells"]


def _markdown_lines(cells: list[dict]) -> list[str]:
    return [line for c in cells if c["cell_type"] == "markdown" for line in "".join(c["source"]).splitlines()]


def _source_title(page: str) -> str:
    """The first heading of a page of the book, read from its source (not from the PDF under test)."""
    heading = next(line for line in _markdown_lines(_source_cells(page)) if line.startswith("# "))
    return " ".join(re.sub(r"[*_`]", "", heading[2:]).split())


def _source_headings() -> list[str]:
    """Every heading (#–####) of the book's notebooks, from their sources, as printed (no inline formulas)."""
    found = []
    for page in toc_pages(ROOT):
        if not (ROOT / f"{page}.ipynb").exists():
            continue
        for line in _markdown_lines(_source_cells(page)):
            m = re.match(r"#{1,4} (.+)", line)
            if m and "$" not in m[1]:
                found.append(" ".join(re.sub(r"[*_`]", "", m[1]).split()))
    return found


@pytest.fixture(scope="module")
def pdf(pytestconfig) -> pathlib.Path:
    path = pathlib.Path(pytestconfig.getoption("--built-pdf")).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"--built-pdf {path} does not exist: make pdf first")
    return path


@pytest.fixture(scope="module")
def texts(pdf):
    return page_texts(pdf)


@pytest.fixture(scope="module")
def reader(pdf):
    return PdfReader(pdf)


def test_a4_sheets_and_page_count(reader, texts):
    assert len(reader.pages) == len(texts) >= 30
    for k, page in enumerate(reader.pages, start=1):
        width, height = float(page.mediabox.width), float(page.mediabox.height)
        assert abs(width - A4[0]) < 2 and abs(height - A4[1]) < 2, f"sheet {k} is {width}×{height} pt, not A4"


def test_no_blank_page(pdf):
    images = page_images(pdf)
    assert len(images) == len(PdfReader(pdf).pages)
    assert blank_pages(images) == []


def _plain(heading: str) -> str:
    """A heading compared as printed: Markdown's escapes and emphasis marks and the star of a starred task left out."""
    return " ".join(re.sub(r"[\\*_`]", "", heading).split())


def _source_sections(page: str) -> list[tuple[int, str]]:
    """``(level, text)`` of the sections (##, <h2>) and of the tasks and topics in them (###, <h3>) of a page, in the
    order of its source: its Markdown, and the headings its stored outputs print (the formula sheet's sections, an
    errata table's title)."""
    found = []
    for cell in _source_cells(page):
        for line in _markdown_lines([cell]):
            m = re.match(r"(#{2,3}) (.+)", line)
            if m:
                found.append((len(m[1]), _plain(m[2])))
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            shown = next((data[m] for m in ("text/html", "text/markdown") if m in data), "")
            shown = "".join(shown) if isinstance(shown, list) else shown
            for level, inner in re.findall(r"<h([23])\b[^>]*>(.*?)</h\1>", shown, re.S):
                found.append((int(level), _plain(html.unescape(re.sub(r"<[^>]+>", "", inner)))))
    return found


def _outline(reader) -> list[tuple[int, str, int]]:
    """The PDF's bookmarks in order: ``(depth, title, sheet number)``, depth 0 for the pages of the book."""
    flat = []

    def walk(items, depth):
        for item in items:
            if isinstance(item, list):
                walk(item, depth + 1)
            else:
                flat.append((depth, item.title, reader.get_destination_page_number(item) + 1))

    walk(reader.outline, 0)
    return flat


def contents_entries(lines) -> list[tuple[str, int]]:
    """The entries of the contents as pdftotext reads them: ``(name, sheet number)``; a name that wraps goes on in
    the next line, which ends with the number.

    >>> contents_entries(["Зміст", "Вступ 3", "Задача 2.13: вимушена прецесія і нутація після", "моменту 47", "2"])
    [('Вступ', 3), ('Задача 2.13: вимушена прецесія і нутація після моменту', 47)]
    """
    entries, pending = [], []
    for line in lines[1:]:
        found = re.match(r"\s*(\S.*?)\s+(\d+)\s*$", line)
        if found:
            entries.append((" ".join([*pending, found.group(1)]), int(found.group(2))))
            pending = []
        elif line.strip() and not line.strip().isdigit():  # a name that wraps (not the sheet's own number)
            pending.append(line.strip())
    return entries


def misplaced_headings(texts: list[str], outline) -> list[tuple[str, int]]:
    """The bookmarks below page level whose sheet does not print their heading: ``(title, sheet)``."""
    return [
        (title, sheet)
        for depth, title, sheet in outline
        if depth and _plain(title)[:40] not in _plain(texts[sheet - 1])
    ]


def test_contents_and_bookmarks_list_every_page_section_and_task_where_it_starts(texts, reader):
    """Issue 28 item 2: the contents and the bookmarks go down to the sections (##) and the tasks and topics in them
    (###), each with the sheet where its heading is printed; the pages of the book at the top, each sheet a page's
    entry names opening with that page's title."""
    outline = _outline(reader)
    assert outline[0] == (0, "Зміст", 2)
    pages = toc_pages(ROOT)
    tops = [(title, sheet) for depth, title, sheet in outline[1:] if depth == 0]
    assert len(tops) == len(pages) and tops[0][0] == INTRODUCTION, tops
    numbers = [sheet for _, sheet in tops]
    assert numbers == sorted(numbers)
    for page, number in zip(pages[1:], numbers[1:]):
        # the sheet the contents name opens with that page's title (the heading may wrap over lines)
        title = _source_title(page)
        assert normalised(texts[number - 1]).startswith(title[:40]), (page, number, texts[number - 1][:200])
    # below each page: its sections and their tasks, in the source's order and depth
    below, page_no = {}, -1
    for depth, title, sheet in outline[1:]:
        if depth == 0:
            page_no += 1
            below[pages[page_no]] = []
        else:
            below[pages[page_no]].append((depth + 1, _plain(title)))
    for page in pages:
        assert below[page] == _source_sections(page), page
    assert sum(map(len, below.values())) > 90
    assert misplaced_headings(texts, outline) == []
    # the contents: the same entries, with the same sheets, on the sheets before the first page of the book
    contents = [line for text in texts[1 : numbers[0] - 1] for line in text.splitlines()]
    assert contents[0].strip() == "Зміст"
    listed = contents_entries(contents)
    assert [(_plain(n), k) for n, k in listed] == [(_plain(t), k) for _, t, k in outline[1:]], listed


def test_a_bookmark_on_the_wrong_sheet_is_found():
    texts = ["", "Зміст", "Розділ 1\n1.1. Теорія", "Задача 1.2: маятник"]
    right = [(0, "Розділ 1", 3), (1, "1.1. Теорія", 3), (2, "Задача 1.2: маятник", 4)]
    assert misplaced_headings(texts, right) == []
    assert misplaced_headings(texts, [*right[:2], (2, "Задача 1.2: маятник", 3)]) == [("Задача 1.2: маятник", 3)]


def test_a_headings_sheet_is_read_from_the_pages_structure(tmp_path):
    """print_book's heading_sheets: a section heading pushed to the second sheet by the text before it is found
    there, a task heading after it too, and a heading of the first sheet on the first."""
    from playwright.sync_api import sync_playwright

    body = "<h1>Розділ 9</h1><h2>9.1. Теорія</h2><div style='height:1500px'>Текст.</div>"
    body += "<h2>9.2. Задачі</h2><h3>Задача 9.1: дзиґа</h3><p>Умова.</p>"
    path = tmp_path / "headings.pdf"
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 657, "height": 1000})
        page.set_content(f'<html lang="uk"><body><main>{body}</main></body></html>')
        page.pdf(path=str(path), tagged=True, **PAPER)
        browser.close()
    assert heading_sheets(PdfReader(path)) == [(1, 0), (2, 0), (2, 1), (3, 1)]


@pytest.fixture(scope="module")
def words(pdf):
    return page_words(pdf)


def test_every_sheet_but_the_title_is_numbered(words):
    # the number sits in the bottom margin (20 mm), and nothing else does
    numbers = page_numbers(words, footer_pt=18 * MM)
    assert numbers[0] is None
    assert numbers[1:] == [str(k) for k in range(2, len(words) + 1)]


def test_nothing_is_cut_off_at_the_sheet_edge(words):
    # a formula or table wider than the column would run into the 18 mm side margins (and be clipped there)
    assert outside_margins(words, margin_pt=18 * MM) == []


def test_language_and_title(reader):
    assert reader.trailer["/Root"]["/Lang"] == "uk"
    assert "робочий зошит" in reader.metadata.title


def test_no_raw_latex(texts):
    leftovers = {k + 1: RAW_TEX.findall(t) for k, t in enumerate(texts) if RAW_TEX.search(t)}
    assert leftovers == {}


def test_the_formulas_are_printed_as_text(texts):
    """On screen MathJax draws SVG; the printer has each page set its formulas in CHTML instead (print_book's
    PAPER_OUTPUT_JS, read by gyrolab.js), whose glyphs are text: a reader's search of the PDF finds a formula, as here
    the law of cosines of §2.1. Chapter 2 printed with the screen's SVG has none of it (and 40 sheets, not 46: the
    paper pass that sets wide formulas in lines reads CHTML's rows)."""
    text = " ".join(" ".join(t.split()) for t in texts)
    assert "cos a = cos b cos c + sin b sin c cos A" in text


def test_figures_are_printed(reader):
    images = sum(len(page.images) for page in reader.pages)
    assert images >= 20, f"only {images} images in the PDF"


def test_no_code_inputs_or_navigation(texts):
    whole = "\n".join(texts)
    for plumbing in ("picker(", "from gyrolab", "import ", "Показати результат", "Наступна", "Попередня"):
        assert plumbing not in whole, plumbing


# --------------------------------------------------------------------- what a teacher prints


@pytest.fixture(scope="module")
def printed_sheets(tmp_path_factory):
    from gyrolab.teach.formats.group import parse_group
    from gyrolab.teach.handout.assign import assign_variants
    from gyrolab.teach.handout.folder import write_assignment

    home = tmp_path_factory.mktemp("sheets")
    group = parse_group("name,id\nКоваль Анна,KV-01\nПетренко Ольга,KV-02\nСидоренко Марко,KV-03\n")
    write_assignment(assign_variants(group, ["1.1", "2.12", "4.1"], seed=7), home / "ЛА-31")
    return home, print_sheets(home / "ЛА-31", home / "ЛА-31-друк")


def test_the_sheets_print_one_student_after_another_and_the_key_apart(printed_sheets):
    home, written = printed_sheets
    assert [p.name for p in written] == list(TEACHER_PRINTS.values())
    sheets, key = (page_texts(p) for p in written)
    firsts = [k for k, text in enumerate(sheets) if "Індивідуальне завдання" in text]
    assert len(firsts) == 3 and firsts[0] == 0  # each student's sheet starts a new sheet of paper
    for k, name in zip(firsts, ("Коваль Анна", "Петренко Ольга", "Сидоренко Марко")):
        assert name in sheets[k]
    assert "Ключ відповідей" in key[0] and not any("Ключ відповідей" in t for t in sheets)
    for path in written:
        assert blank_pages(page_images(path)) == []
        assert not any(RAW_TEX.search(t) for t in page_texts(path))
        assert outside_margins(page_words(path), margin_pt=18 * MM) == []


def test_the_teachers_print_is_refused_where_it_could_do_harm(printed_sheets, tmp_path):
    home, _ = printed_sheets
    with pytest.raises(PrintError, match="поруч із текою assign"):
        print_sheets(home / "ЛА-31", home / "ЛА-31" / "друк")
    (tmp_path / "notes.txt").write_text("мої нотатки", encoding="utf-8")
    with pytest.raises(OutputRefused, match="є файли, яких не записував gyrolab"):
        print_sheets(home / "ЛА-31", tmp_path)
    assert (tmp_path / "notes.txt").read_text(encoding="utf-8") == "мої нотатки"
    with pytest.raises(PrintError, match="не тека, яку записала команда assign"):
        print_sheets(tmp_path, home / "elsewhere")
    with pytest.raises(PrintError, match="джерела проєкту"):
        print_sheets(home / "ЛА-31", ROOT / "book" / "друк")


# --------------------------------------------------------------------- the checks can fail


def test_a_blank_sheet_is_found(tmp_path, pdf):
    planted = tmp_path / "blank.pdf"
    writer = PdfWriter()
    writer.append(PdfReader(pdf), pages=(2, 4))
    writer.add_blank_page(width=A4[0], height=A4[1])
    writer.write(planted)
    assert blank_pages(page_images(planted)) == [3]


def _text_pdf(path: pathlib.Path, text: bytes, x: float = 72, y: float = 700) -> pathlib.Path:
    """A one-sheet A4 PDF with one line of text at (x, y) points, written by pypdf itself."""
    from pypdf.generic import DecodedStreamObject, DictionaryObject, NameObject

    writer = PdfWriter()
    page = writer.add_blank_page(width=A4[0], height=A4[1])
    font = DictionaryObject(
        {
            NameObject("/Type"): NameObject("/Font"),
            NameObject("/Subtype"): NameObject("/Type1"),
            NameObject("/BaseFont"): NameObject("/Helvetica"),
        }
    )
    page[NameObject("/Resources")] = DictionaryObject(
        {NameObject("/Font"): DictionaryObject({NameObject("/F1"): writer._add_object(font)})}
    )
    stream = DecodedStreamObject()
    stream.set_data(b"BT /F1 12 Tf %.1f %.1f Td (" % (x, y) + text + b") Tj ET")
    page[NameObject("/Contents")] = writer._add_object(stream)
    writer.write(path)
    return path


def test_raw_tex_is_found(tmp_path):
    # as when MathJax did not run, or an output printed a formula's LaTeX source
    planted = _text_pdf(tmp_path / "tex.pdf", rb"T = \\frac{1}{2} J \\omega^2")
    assert RAW_TEX.findall(page_texts(planted)[0]) == ["\\frac", "\\omega"]


def test_paper_is_told_nothing_about_keys_mice_or_sliders(texts):
    """Nothing moves on paper: no sentence about sliders, keys, the mouse or running a cell (issue 23, item 4;
    the built book's pages on a phone and in print media: tests/browser/test_media.py)."""
    found = {k + 1: interaction_sentences(t) for k, t in enumerate(texts) if interaction_sentences(t)}
    assert found == {}


def test_a_sentence_about_sliders_is_found_in_a_pdf(tmp_path):
    """The check above reads Ukrainian from a PDF that Chromium printed, as the book's PDF is printed."""
    from playwright.sync_api import sync_playwright

    planted = tmp_path / "sliders.pdf"
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page()
        page.set_content(
            '<html lang="uk"><body><p>Рис. 2.8. Спробуйте самі: змінюйте повзунками швидкість ротора.</p>'
            "<p>Клавіші: пробіл — відтворити.</p></body></html>"
        )
        page.pdf(path=str(planted), format="A4")
        browser.close()
    assert interaction_sentences(page_texts(planted)[0]) == [
        "Спробуйте самі: змінюйте повзунками швидкість ротора.",
        "Клавіші: пробіл — відтворити.",
    ]


def test_text_past_the_margin_and_a_missing_number_are_found(tmp_path):
    planted = page_words(_text_pdf(tmp_path / "wide.pdf", b"a formula that runs off the sheet", x=450))
    assert outside_margins(planted, margin_pt=18 * MM)[:3] == [(1, "runs"), (1, "off"), (1, "the")]
    assert page_numbers(planted, footer_pt=18 * MM) == [None]
    low = page_words(_text_pdf(tmp_path / "low.pdf", b"7", x=290, y=25))
    assert page_numbers(low, footer_pt=18 * MM) == ["7"] and outside_margins(low, margin_pt=18 * MM) == []


#: The bottom band of a sheet that holds its number (the bottom margin).
FOOTER_PT = 20 * MM


def test_no_heading_stands_alone_at_a_sheets_foot(words):
    headings = _source_headings()
    assert len(headings) > 50
    assert stranded_headings(words, headings, FOOTER_PT) == []


def test_every_lead_in_is_printed_with_what_it_introduces(words):
    """«Кінетичний момент … (1.4):» and its formula, «Дано:» and its list: on one sheet (print_book's _PAPER_JS)."""
    assert parted_lead_ins(words, FOOTER_PT) == []


def _printed(tmp_path, body: str, paper_js: bool) -> tuple[pathlib.Path, dict]:
    """A fixture page printed as the book is (A4, the book's margins), with or without the book's paper pass."""
    from playwright.sync_api import sync_playwright

    path = tmp_path / f"fixture-{paper_js}.pdf"
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 657, "height": 1000})
        page.set_content(f'<html lang="uk"><body style="font-size:10.5pt"><main>{body}</main></body></html>')
        page.emulate_media(media="print")
        if paper_js:
            page.evaluate(_PAPER_JS, MIN_TABLE_ZOOM)
        parts = page.evaluate(
            "() => [...document.querySelectorAll('table')].map(t => [t.getBoundingClientRect().width, "
            "t.rows[0].cells.length, t.caption ? t.caption.textContent : ''])"
        )
        room = page.evaluate("document.querySelector('main').getBoundingClientRect().width")
        page.pdf(path=str(path), **PAPER)
        browser.close()
    return path, {"parts": parts, "room": room}


def test_the_paper_pass_keeps_a_lead_in_with_its_formula(tmp_path):
    """A lead-in that falls at a sheet's foot, before a display formula laid out as the theme lays them (a flex
    box, where Chromium ignores break-after: avoid): parted without the pass, together with it."""
    # the sheet holds 259 mm = 979 px: the filler and the lead-in fit, the formula does not
    filler = '<div style="height:950px">Текст, що заповнює аркуш.</div>'
    body = filler + '<p style="margin:0">Енергія обертального руху (1.10):</p>'
    body += '<div style="display:flex;height:80px">T = Jω²/2</div>'
    before, _ = _printed(tmp_path, body, paper_js=False)
    after, _ = _printed(tmp_path, body, paper_js=True)
    assert parted_lead_ins(page_words(before), FOOTER_PT) == [(1, "Енергія обертального руху (1.10):")]
    assert parted_lead_ins(page_words(after), FOOTER_PT) == []


def test_the_paper_pass_prints_a_wide_table_in_parts_that_can_be_read(tmp_path):
    """A table of 25 columns would print at a third of its size (1 823 px in 641); the pass cuts it by groups of
    columns, each part with the first column again and readable at MIN_TABLE_ZOOM or larger, captioned
    «(продовження)»."""
    head = "<tr><th>варіант</th>" + "".join(f"<th>величина {k}</th>" for k in range(24)) + "</tr>"
    rows = "".join(
        f"<tr><th>{v}</th>" + "".join(f"<td>{v * 1000 + k},125</td>" for k in range(24)) + "</tr>" for v in range(3)
    )
    body = f"<table><caption>Порівняння</caption>{head}{rows}</table>"
    pdf, seen = _printed(tmp_path, body, paper_js=True)
    parts = seen["parts"]
    assert len(parts) >= 2 and all(width * MIN_TABLE_ZOOM <= seen["room"] + 1 for width, _, _ in parts), seen
    assert sum(cells - 1 for _, cells, _ in parts) == 24  # every column once, the first in every part
    assert parts[0][2] == "Порівняння" and all(c == "Порівняння (продовження)" for _, _, c in parts[1:])
    text = normalised(" ".join(page_texts(pdf)))
    assert all(f"{k},125" in text for k in range(24)) and text.count("варіант") == len(parts), text


def _printed_formula(tmp_path, tex: str, break_chains: bool) -> pathlib.Path:
    """A display formula typeset by the book's MathJax (sphinx-mathjax-offline's copy), printed as the book is."""
    from playwright.sync_api import sync_playwright

    mathjax = pathlib.Path(sysconfig.get_paths()["purelib"]) / "sphinx-mathjax-offline" / "static" / "mathjax"
    site = tmp_path / f"site-{break_chains}"
    site.mkdir()
    (site / "mathjax").symlink_to(mathjax)
    (site / "index.html").write_text(
        '<!DOCTYPE html><html lang="uk"><head><meta charset="utf-8"><script src="mathjax/tex-chtml.js"></script>'
        f'</head><body style="font-size:10.5pt"><main><p>Формула:</p><div class="math">\\[{html.escape(tex)}\\]</div>'
        "</main></body></html>",
        encoding="utf-8",
    )
    path = tmp_path / f"formula-{break_chains}.pdf"
    server = serve(site)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 657, "height": 1000})
            page.goto(f"http://127.0.0.1:{server.server_address[1]}/index.html", wait_until="load")
            page.evaluate("MathJax.startup.promise")
            page.emulate_media(media="print")
            assert page.evaluate(_BREAK_JS if break_chains else "() => 0") == int(break_chains)
            page.evaluate(_FIT_JS)
            page.pdf(path=str(path), **PAPER)
            browser.close()
    finally:
        server.shutdown()
    return path


def test_a_chain_too_wide_for_the_column_is_printed_in_lines_not_shrunk(tmp_path):
    """Issue 28 item 2: «θ = formula = values = result» half as wide again as the column was scaled below 7 pt;
    print_book's _BREAK_JS sets it again with each «=» on a line of its own, and the result is printed full size."""
    values = r" \left(1{,}234\ \text{кг}\cdot\text{м}^{2}\right)" * 6
    tex = (
        r"\theta = \frac{H \omega_{\text{вх}} \left(t - J / D\right) \left(1 - e^{- D t / J}\right) "
        r"\sin{\left(\varphi \right)} \left(1 + \frac{H^{2}}{J D}\right)}"
        r"{D \cos{\left(\varphi \right)}} = "
        rf"\frac{{{values}}}{{\left(0{{,}}01\ \text{{Н}}\cdot\text{{м}}\cdot\text{{с}}\right)}} = 0{{,}}2271"
    )
    sizes = {}
    for break_chains in (False, True):
        sheets = page_words(_printed_formula(tmp_path, tex, break_chains))
        assert len(sheets) == 1
        words = sheets[0][2]
        result = [y1 - y0 for _, y0, _, y1, t in words if "2271" in t]
        assert len(result) == 1, words
        sizes[break_chains] = result[0]
        lines = {round(y0) for _, y0, _, _, t in words if t == "="}
        assert len(lines) == (3 if break_chains else 1), (break_chains, words)
    assert sizes[False] < 7 <= sizes[True], sizes


def test_vectors_equated_too_wide_are_printed_as_equations_in_lines(tmp_path):
    """Chapter 3's equations of motion in projections, «[a₁; a₂] = [b₁; b₂]» with sums wider than the column: one
    equation a row, each sum broken before a «+» or «−» outside the brackets, nothing scaled below 7 pt."""
    term = r"J \dot{\alpha} \dot{\gamma} \sin{\left(\alpha \right)} \cos{\left(\beta \right)}"
    long = " + ".join([term] * 9)
    tex = (
        rf"\left[\begin{{matrix}}{long}\\J_{{e}} \ddot{{\beta}}\end{{matrix}}\right] = "
        r"\left[\begin{matrix}M_{x} \cos{\left(\beta \right)}\\M_{y}\end{matrix}\right]"
    )
    sizes = {}
    for break_chains in (False, True):
        sheets = page_words(_printed_formula(tmp_path, tex, break_chains))
        words = [w for sheet in sheets for w in sheet[2]]
        sizes[break_chains] = min(y1 - y0 for _, y0, _, y1, t in words if t.startswith("cos"))
        if break_chains:
            assert len({round(y0) for _, y0, _, _, t in words if t == "="}) == 2, words  # one equation a row
            assert outside_margins(sheets, margin_pt=18 * MM) == []
    assert sizes[False] < 7 <= sizes[True], sizes


#: Chapter 3's equation of motion for α (the gimbal, Lagrange's way): one «=», a left side wider than the column.
GIMBAL_ALPHA = (
    r"J \ddot{\gamma} \sin{\left(\beta \right)} + J \dot{\beta} \dot{\gamma} \cos{\left(\beta \right)} + "
    r"\ddot{\alpha} \left(J + J_{1Z} + J_{2X} + \left(- J + J_{1X} - J_{1Z} + J_{e}\right) "
    r"\cos^{2}{\left(\beta \right)}\right) + 2 \dot{\alpha} \dot{\beta} \left(J - J_{1X} + J_{1Z} - J_{e}\right) "
    r"\sin{\left(\beta \right)} \cos{\left(\beta \right)} = M_{\text{st}} \sin{\left(\beta \right)} + N"
)


def test_one_equation_too_wide_is_printed_in_lines_not_shrunk(tmp_path):
    """Chapter 3's equation of motion for α (the gimbal, Lagrange's way), one «=» with a left side wider than the
    column: it was scaled to 4 pt (sheet 98 of the book). _BREAK_JS breaks its sum before a «+» outside the brackets
    and sets «= M_st sin β + N» on a line of its own, at full size and inside the margins."""
    tex = GIMBAL_ALPHA
    sizes = {}
    for break_chains in (False, True):
        sheets = page_words(_printed_formula(tmp_path, tex, break_chains))
        words = [w for sheet in sheets for w in sheet[2]]
        sizes[break_chains] = min(y1 - y0 for _, y0, _, y1, t in words if t.startswith(("sin", "cos")))
        if break_chains:
            equals = [(x0, y0) for x0, y0, _, _, t in words if t == "="]
            lines = {round(y0) for _, y0, _, _, t in words if t.strip()} - {
                round(y0) for _, y0, _, _, t in words if t == "Формула:"
            }
            assert len(equals) == 1 and len(lines) >= 3, words  # the sum in lines, then «= …» on its own
            assert outside_margins(sheets, margin_pt=18 * MM) == []
    assert sizes[False] < 7 <= sizes[True], sizes


#: No word's box (pdftotext's, in points) is lower than this unless it was shrunk to fit. The book's text at 10,5 pt
#: gives 12,2 pt boxes and its formulas' glyphs 8,7 pt (MathJax's boxes are tight, about 0,83 of the size); a table
#: at its 7 pt floor (MIN_TABLE_ZOOM) sets its formulas in 6,1 pt boxes and their indices in 4,3 pt ones.
SHRUNK_PT = 4.0


def test_nothing_is_shrunk_below_4_pt(words):
    """Issue 28 item 2: sheets 35-41 (task 2.1's lines of the spherical method, one formula each) and 98-100 (chapter
    3's equations of motion, one «=» each) were scaled to 3-4 pt: 105 words on 7 sheets. Each step of a line is now a
    formula of its own, and an equation too wide is set in lines (print_book's _BREAK_JS)."""
    assert tiny_words(words, SHRUNK_PT) == []


def test_a_formula_shrunk_to_fit_is_found(tmp_path):
    sheets = page_words(_printed_formula(tmp_path, GIMBAL_ALPHA, break_chains=False))
    assert [sheet for sheet, _ in tiny_words(sheets, SHRUNK_PT)] == [1]  # the book's sheet 98, as it was


def test_the_book_is_tagged_for_screen_readers(reader):
    """Issue 30 item 5: the printed book keeps the pages' logical structure (Chromium's tagged PDF of each page,
    grafted by print_book into one tree): a /Document per page of the book, its headings, tables and lists, and every
    image's alt text; the language Ukrainian; an outline (test_contents_list_every_page_where_it_starts)."""
    tagged = structure(reader)
    assert tagged is not None, "the PDF is not tagged"
    kinds, images = tagged["kinds"], tagged["images"]
    pages = toc_pages(ROOT)
    assert kinds["/Document"] == len(pages) and kinds["/H1"] == len(pages), kinds
    assert kinds["/H2"] > 40 and kinds["/Table"] > 50 and kinds["/L"] > 0 and kinds["/P"] > 500, kinds
    assert len(images) > 30 and [a for a in images if not a.strip()] == [], images
    assert reader.trailer["/Root"]["/Lang"] == "uk"


def test_an_untagged_pdf_is_found(tmp_path):
    planted = _text_pdf(tmp_path / "untagged.pdf", b"no structure")
    assert structure(PdfReader(planted)) is None
