"""The built book in a real browser (Debian's Chromium driven by Playwright), served on localhost.

Run after `jupyter-book build`: python -m pytest tests/browser --built-book _build/html
Screenshots go to tests/output/screenshots/.
"""

from __future__ import annotations

import base64
import pathlib
import sys

import pytest
from matplotlib.figure import Figure
from pagecheck import DESKTOP, inspect, typeset, untypeset
from playwright.sync_api import expect

from gyrolab.present.booktoc import toc_pages
from gyrolab.present.figures import png_of

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_pdf"))
from print_book import serve  # noqa: E402  (the printer's own local server)

SHOTS = ROOT / "tests" / "output" / "screenshots"


def _toc_pages() -> list[str]:
    return toc_pages(ROOT)


@pytest.mark.parametrize("page_name", _toc_pages())
def test_page_fits_a_phone(phone_context, book_url, page_name):
    """At 390 px nothing is cut off: a formula or table wider than the screen scrolls in its own box."""
    SHOTS.mkdir(parents=True, exist_ok=True)
    # (the hidden variants' figures are checked once, at desktop width, by the next test)
    report = inspect(
        phone_context,
        f"{book_url}/{page_name}.html",
        screenshot=str(SHOTS / f"phone_{page_name.replace('/', '_')}.png"),
        hidden_figures=False,
    )
    assert report.problems() == []


@pytest.mark.parametrize("page_name", _toc_pages())
def test_page_renders_offline_in_ukrainian(visits, page_name):
    SHOTS.mkdir(parents=True, exist_ok=True)
    report = visits(f"{page_name}.html").read(screenshot=str(SHOTS / f"{page_name.replace('/', '_')}.png"))
    assert report.problems() == []
    if "chapter" in page_name or "appendix" in page_name:
        assert report.math > 0, "MathJax rendered no formula"
    if "chapter" in page_name:
        assert report.images > 0 and report.tables > 0
        # each picker is a switch over its variants, labelled in Ukrainian (test_choosing_a_variant_… below)
        assert "Варіант:" in report.text and "Інший варіант можна обрати" not in report.text


def test_interface_strings_are_ukrainian(visits):
    """The theme's visible strings: search, the page contents; the variant switches'."""
    report = visits("book/chapter1.html").read()
    for word in ("Пошук", "Зміст", "Варіант:"):
        assert word in report.page_text, word
    assert "Search" not in report.page_text and "Contents" not in report.page_text


# --- the checks fail when they should: fixture pages ----------------------------------------------------
FIXTURES = {
    "raw_formula.html": '<html lang="uk"><body><main><p>Формула $$\\frac{a}{b}$$ без MathJax.</p></main></body></html>',
    "missing_image.html": '<html lang="uk"><body><main><img src="no-such-figure.png"></main></body></html>',
    # a switch's hidden variant whose figure file is missing: loaded lazily, only when chosen, but checked all the same
    "missing_hidden_figure.html": '<html lang="uk"><body><main><div style="display:none">'
    '<img loading="lazy" alt="Графік." src="no-such-variant.png"></div></main></body></html>',
    "external_request.html": '<html lang="uk"><body><main><script src="https://cdn.example.invalid/x.js"></script></main></body></html>',
    "english.html": '<html lang="en"><body><main><p>text</p></main></body></html>',
    "clipped.html": '<html lang="uk"><body><main><div style="width:200px;overflow:hidden">'
    '<table><tr><td style="white-space:nowrap">дуже довгий рядок таблиці, що не влазить у 200 '
    "пікселів</td></tr></table>"
    "</div></main></body></html>",
    # a section laid out only when the reader reaches it (the book's gyrolab.css) contains its painting: a table
    # wider than the section is cut at its edge, well inside the window
    "clipped_by_section.html": '<html lang="uk"><body><main><section style="width:200px;content-visibility:auto">'
    '<table><tr><td style="white-space:nowrap">дуже довгий рядок таблиці, що не влазить у 200 '
    "пікселів</td></tr></table></section></main></body></html>",
}


def serve_pages(tmp_path_factory, folder: str, pages: dict[str, str]):
    """Serve ``pages`` (file name → HTML) from a new temporary folder on localhost; yields the base URL."""
    directory = tmp_path_factory.mktemp(folder)
    for name, html in pages.items():
        (directory / name).write_text(html, encoding="utf-8")
    server = serve(directory)
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@pytest.fixture(scope="module")
def fixture_url(tmp_path_factory):
    yield from serve_pages(tmp_path_factory, "fixtures", FIXTURES)


@pytest.mark.parametrize(
    "name, expected",
    [
        ("raw_formula.html", "raw TeX"),
        ("missing_image.html", "missing or empty images"),
        ("missing_hidden_figure.html", "missing or empty images"),
        ("external_request.html", "requests leaving localhost"),
        ("english.html", 'lang="en"'),
        ("clipped.html", "cut off at 1280 px"),
        ("clipped_by_section.html", "cut off at 1280 px"),
    ],
)
def test_checks_catch_bad_pages(browser_context, fixture_url, name, expected):
    problems = inspect(browser_context, f"{fixture_url}/{name}").problems()
    assert any(expected in p for p in problems), problems


# A switch whose hidden variant has a formula MathJax cannot read, and a shown formula MathJax left untouched: the
# book's MathJax (from the book's server) with gyrolab.js's way of typesetting only what shows, and without it.
MATHJAX_FIXTURES = {
    "hidden_bad_tex.html": '<html lang="uk"><head><script>window.MathJax = {{}}</script>'
    '<script src="{book}/_static/gyrolab.js"></script><script defer src="{book}/_static/mathjax/tex-chtml.js">'
    '</script></head><body><main><div class="gl-switch"><div class="gl-variant gl-variant-shown">'
    '<span class="math">\\(a + b\\)</span></div><div class="gl-variant"><span class="math">\\(\\frac{{a}}\\)</span>'
    "</div></div></main></body></html>",
    "shown_untypeset.html": '<html lang="uk"><head><script>window.MathJax = {{startup: {{typeset: false}}}}</script>'
    '<script defer src="{book}/_static/mathjax/tex-chtml.js"></script></head><body><main>'
    '<p><span class="math">\\(x\\)</span> і <span class="math">\\(y\\)</span></p></main></body></html>',
}


@pytest.fixture(scope="module")
def mathjax_fixture_url(tmp_path_factory, book_url):
    pages = {name: html.format(book=book_url) for name, html in MATHJAX_FIXTURES.items()}
    yield from serve_pages(tmp_path_factory, "mathjax-fixtures", pages)


@pytest.mark.parametrize(
    "name, expected",
    [
        ("hidden_bad_tex.html", "formulas of hidden variants MathJax cannot read"),
        ("shown_untypeset.html", "not typeset"),
    ],
)
def test_formula_checks_catch_bad_pages(browser_context, mathjax_fixture_url, name, expected):
    problems = inspect(browser_context, f"{mathjax_fixture_url}/{name}").problems()
    assert any(expected in p for p in problems), problems


def test_a_hidden_variant_is_typeset_when_first_shown(chromium, book_url):
    """Issue 28, item 5: MathJax typesets what shows (chapter 2's hidden variants hold 915 of its 1 359 formulas);
    a variant's formulas are typeset when a reader first chooses it, and MathJax's promise covers that too.
    (A context of its own: the choice is remembered, and the other tests expect the first variant.)"""
    context = chromium.new_context(**DESKTOP)
    page = context.new_page()
    page.goto(f"{book_url}/book/chapter2.html", wait_until="load")
    typeset(page)
    count = """(select) => { const own = [...select.closest('.gl-switch').querySelectorAll(':scope > .gl-variant')];
        return own.map(v => [v.querySelectorAll('.math').length,
                             v.querySelectorAll('.math mjx-container').length]); }"""
    select = page.locator("select.gl-switch-select").first
    before = select.evaluate(count)
    shown = select.evaluate("s => s.selectedIndex")
    other = next(i for i, (n, _) in enumerate(before) if i != shown and n > 0)
    assert before[shown][0] > 0 and before[shown][0] == before[shown][1], before  # the shown variant typeset
    assert all(done == 0 for i, (_, done) in enumerate(before) if i != shown), before  # the hidden ones not yet
    select.select_option(index=other)
    typeset(page)
    after = select.evaluate(count)
    assert after[other][0] == after[other][1] > 0, after
    assert all(done == 0 for i, (_, done) in enumerate(after) if i not in (shown, other)), after
    context.close()


def test_every_chapter_offers_its_notebook_for_download(chromium, book_url):
    """The page's download button links to the source notebook, which the server returns intact.

    (The link is in the page's HTML; without scripts the page does not spend seconds typesetting its formulas first.)"""
    browser_context = chromium.new_context(java_script_enabled=False)
    import json
    import urllib.request

    import nbformat

    for page_name in _toc_pages():
        if not page_name.startswith("book/chapter"):
            continue
        page = browser_context.new_page()
        page.goto(f"{book_url}/{page_name}.html")
        links = page.eval_on_selector_all("a[href$='.ipynb']", "els => els.map(e => e.href)")
        page.close()
        source = [href for href in links if "_sources" in href]
        assert source, f"{page_name}: no download link to the .ipynb"
        with urllib.request.urlopen(source[0]) as response:
            notebook = nbformat.reads(json.dumps(json.load(response)), as_version=4)
        nbformat.validate(notebook)
        assert any(c.cell_type == "code" and "gyrolab" in c.source for c in notebook.cells)
        # its first cell says how to get gyrolab, which its cells need (book/_ext/gyrolab_sphinx.py, issue 28)
        first = notebook.cells[0]
        assert first.cell_type == "markdown" and "gyrolab" in first.source and "pip install" in first.source, first
    browser_context.close()


# --- figures as a textbook has them (issue 18, item 8) ---------------------------------------------------------
FIGURES_JS = r"""() => {
  const out = [];
  for (const img of (document.querySelector('main') || document.body).querySelectorAll('img')) {
    const alt = (img.getAttribute('alt') || '').trim(), src = img.getAttribute('src') || '';
    // a path or an image file's name (a unit like «об/хв» in a variant's label is words, not a path)
    if (!alt || /(^|\s)(\.\.?\/|\/|_images\/)|\\|\.(png|jpe?g|svg|gif)\b|^[0-9a-f]{16,}/i.test(alt))
      out.push('alt is a file name or empty: ' + src.slice(-40));
    const figure = img.closest('figure'), caption = figure && figure.querySelector('figcaption');
    if (!figure) out.push('not in a <figure>: ' + src.slice(-40));
    else if (!caption || !/^Рис\.\u00a0\d+\.\d+\. /.test(caption.textContent.trim()))
      out.push('no «Рис. N.k.» caption: ' + src.slice(-40));
  }
  return out;
}"""


def _figure_problems(context, url=None, html=None) -> tuple[int, list[str]]:
    """(number of images in main, what is wrong with them) on a page, or on ``html`` (a planted case)."""
    page = context.new_page()
    if html is None:
        page.goto(url)
    else:
        page.set_content(html)
    count = page.eval_on_selector_all("main img", "els => els.length")
    problems = page.evaluate(FIGURES_JS)
    page.close()
    return count, problems


@pytest.fixture(scope="module")
def static_context(chromium):
    """A browser without scripts: the page as its HTML has it (figures, captions, alt texts), without seconds of
    MathJax typesetting first."""
    context = chromium.new_context(viewport={"width": 1280, "height": 900}, locale="uk-UA", java_script_enabled=False)
    yield context
    context.close()


@pytest.mark.parametrize("page_name", [p for p in _toc_pages() if p.startswith("book/chapter")])
def test_every_figure_has_a_caption_and_an_alt_text(static_context, book_url, page_name):
    """Every image of a chapter: an alt text that is not a file name, inside a <figure> captioned «Рис. N.k. …»."""
    count, problems = _figure_problems(static_context, f"{book_url}/{page_name}.html")
    assert count > 0 and problems == []


@pytest.mark.parametrize(
    "html, expected",
    [
        ('<main><img src="a.png"></main>', "alt is a file name or empty"),
        ('<main><img src="a.png" alt="../_images/2ac204.png"></main>', "alt is a file name or empty"),
        ('<main><img src="a.png" alt="_images/2ac204"></main>', "alt is a file name or empty"),
        ('<main><img src="a.png" alt="Графік періоду від густини планет."></main>', "not in a <figure>"),
        (
            '<main><figure><img src="a.png" alt="Графік періоду від густини."><figcaption>Fig. 3. '
            "Період</figcaption></figure></main>",
            "no «Рис. N.k.» caption",
        ),
        ('<main><figure><img src="a.png" alt="Графік періоду від густини."></figure></main>', "no «Рис. N.k.» caption"),
        # a breaking space after «Рис.»: the number may land on the next line
        (
            '<main><figure><img src="a.png" alt="Графік періоду від густини."><figcaption>Рис. 1.1. '
            "Період</figcaption></figure></main>",
            "no «Рис. N.k.» caption",
        ),
    ],
)
def test_the_figure_check_catches_a_bad_figure(browser_context, html, expected):
    count, problems = _figure_problems(browser_context, html=f'<html lang="uk"><body>{html}</body></html>')
    assert count == 1 and any(expected in p for p in problems), problems
    good = (
        '<main><figure><img src="a.png" alt="Графік періоду від густини."><figcaption>Рис.\u00a01.1. '
        "Період</figcaption></figure></main>"
    )
    assert _figure_problems(browser_context, html=good) == (1, [])


# --- figures sharp on a high-density screen (issue 23, item 5) ---------------------------------------------------
SHARP_JS = r"""async () => {
  const images = [...(document.querySelector('main') || document.body).querySelectorAll('img')];
  images.forEach(i => { i.loading = 'eager'; });  // the hidden variants' figures too
  await Promise.all(images.map(i => i.complete ? null : new Promise(done => { i.onload = i.onerror = done; })));
  return images.map(i => {
    const shown = parseFloat(i.style.width || i.getAttribute('width') || '0');
    return !shown ? 'no displayed width (shown at its pixels): ' + i.src.slice(-40)
         : i.naturalWidth < 2 * shown ? `${i.naturalWidth} pixels for ${shown} px: ${i.src.slice(-40)}` : null;
  }).filter(Boolean);
}"""


def _sharpness_problems(context, url=None, html=None) -> list[str]:
    page = context.new_page()
    page.goto(url) if html is None else page.set_content(html)
    problems = page.evaluate(SHARP_JS)
    page.close()
    return problems


@pytest.mark.parametrize("page_name", [p for p in _toc_pages() if p.startswith("book/chapter")])
def test_every_figure_has_twice_the_pixels_it_is_shown_with(static_context, book_url, page_name):
    """A figure's PNG has two pixels per CSS px of its displayed width (gyrolab.present.figures.DPI): sharp on a
    high-density screen and in print, at the size a 1x figure had."""
    assert _sharpness_problems(static_context, f"{book_url}/{page_name}.html") == []


def test_the_sharpness_check_catches_a_1x_figure(static_context):
    data = base64.b64encode(png_of(Figure(figsize=(2.0, 1.0)))).decode()  # 360 pixels, shown 180 px wide
    page = '<main><img src="data:image/png;base64,{}" style="{}"></main>'
    assert _sharpness_problems(static_context, html=page.format(data, "width: 180px;")) == []
    assert "360 pixels for 360 px" in _sharpness_problems(static_context, html=page.format(data, "width: 360px;"))[0]
    assert "no displayed width" in _sharpness_problems(static_context, html=page.format(data, ""))[0]


# --- variants switch without a kernel (issue 18, item 1) -----------------------------------------------------
SHOWN_JS = r"""task => Array.from(document.querySelectorAll(`select.gl-switch-select[data-task="${task}"]`))
  .map(select => {
  const shown = Array.from(select.closest('.gl-switch').children)
    .filter(el => el.classList.contains('gl-variant') && el.offsetParent !== null);
  const img = shown.length === 1 ? shown[0].querySelector('img') : null;
  return {value: select.value, shown: shown.length, text: shown.length === 1 ? shown[0].innerText : '',
          img: img ? img.getAttribute('src') : null, loaded: img ? img.complete && img.naturalWidth > 0 : null,
          alt: img ? img.alt : null};
})"""


def _switches(page, task):
    page.wait_for_function(
        "() => !window.MathJax || !MathJax.version || MathJax.startup.promise"
    )  # loaded, or not at all
    typeset(page)
    page.wait_for_function("() => Array.from(document.images).every(i => i.loading === 'lazy' || i.complete)")
    return page.evaluate(SHOWN_JS, task)


def _choose(page, task, label, *, keyboard=False):
    select = page.locator(f'select.gl-switch-select[data-task="{task}"]').first
    if keyboard:
        select.focus()
        page.keyboard.press("ArrowDown")
    else:
        select.select_option(label=label)
    # a hidden variant's figure is loaded lazily: once shown, and near the window
    page.evaluate(LOAD_SHOWN_JS, task)
    page.wait_for_function(LOADED_JS, arg=task)


LOAD_SHOWN_JS = r"""task => document.querySelectorAll(`select.gl-switch-select[data-task="${task}"]`)
  .forEach(select => {
  const img = Array.from(select.closest('.gl-switch').querySelectorAll('.gl-variant-shown img'))[0];
  if (img) img.scrollIntoView();
})"""
LOADED_JS = r"""task => Array.from(document.querySelectorAll(`select.gl-switch-select[data-task="${task}"]`))
  .every(select => Array.from(select.closest('.gl-switch').querySelectorAll('.gl-variant-shown img'))
    .every(i => i.complete && i.naturalWidth > 0))"""


@pytest.mark.parametrize(
    "page_name, task, first, other, solution_words",
    [
        ("book/chapter1", "1.1", "Земля", "Марс", "Задача 1.1 — Марс"),
        ("book/chapter2", "2.1", "1", "2", "Задача 2.1"),
    ],
)
def test_choosing_a_variant_shows_its_solution_and_figure(
    browser_context, book_url, page_name, task, first, other, solution_words
):
    """A task's switch shows one variant; choosing another shows its worked solution and figure, in every switch of
    the task on the page (the solution and the figure follow together), typeset, with the figure loaded."""
    page = browser_context.new_page()
    errors = []
    # (the browser's own request for /favicon.ico, which the book does not have, is not the page's)
    page.on(
        "response",
        lambda r: (
            errors.append(f"{r.status} {r.url}") if r.status >= 400 and not r.url.endswith("/favicon.ico") else None
        ),
    )
    page.on(
        "console",
        lambda m: errors.append(m.text) if m.type == "error" and "Failed to load resource" not in m.text else None,
    )
    page.goto(f"{book_url}/{page_name}.html")
    page.evaluate(LOAD_SHOWN_JS, task)  # the figure is loaded lazily: scrolled to, as a reader reaches it
    page.wait_for_function(LOADED_JS, arg=task)
    before = _switches(page, task)
    assert len(before) >= 2 and all(s["shown"] == 1 for s in before), before
    figure_before = next(s for s in before if s["img"])
    assert figure_before["loaded"], figure_before
    label = page.locator(f'select.gl-switch-select[data-task="{task}"] option:checked').first.text_content()
    assert label.startswith(first)

    options = page.locator(f'select.gl-switch-select[data-task="{task}"]').first.locator("option").all_text_contents()
    option = next(o for o in options if o.startswith(other))
    _choose(page, task, option)
    after = _switches(page, task)
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / f"switch_{task}.png"), full_page=False)
    assert all(s["shown"] == 1 and s["value"] == after[0]["value"] != before[0]["value"] for s in after), after
    solution = next(s for s in after if not s["img"])
    assert solution_words in solution["text"] and solution["text"] != next(s for s in before if not s["img"])["text"]
    assert "\\frac" not in solution["text"] and "$" not in solution["text"]  # typeset by MathJax, not raw TeX
    figure_after = next(s for s in after if s["img"])
    assert figure_after["img"] != figure_before["img"] and figure_after["loaded"], figure_after
    assert option in figure_after["alt"] and len(figure_after["alt"]) > len(option) + 20

    _choose(page, task, None, keyboard=True)  # the select is a native control: the keyboard moves it too
    assert _switches(page, task)[0]["value"] not in (before[0]["value"], after[0]["value"])
    assert errors == []
    page.close()


def test_without_javascript_and_in_print_the_initial_variant_is_named(chromium, book_url):
    """No script: the select is hidden, the initial variant is shown and named; in print,
    likewise for the chosen one."""
    context = chromium.new_context(viewport={"width": 1280, "height": 900}, java_script_enabled=False)
    page = context.new_page()
    page.goto(f"{book_url}/book/chapter1.html")
    switch = page.locator(".gl-switch").first
    switch.scroll_into_view_if_needed()  # laid out once the reader comes near it (gyrolab.css), the next frame
    assert not switch.locator("select").is_visible()
    expect(switch.locator(".gl-switch-current")).to_have_text("Варіант: Земля")
    assert switch.locator(".gl-variant").filter(has_text="Задача 1.1 — Земля").is_visible()
    assert not switch.locator(".gl-variant").filter(has_text="Задача 1.1 — Марс").is_visible()
    context.close()

    page = chromium.new_page()
    page.goto(f"{book_url}/book/chapter1.html")
    page.locator('select.gl-switch-select[data-task="1.1"]').first.select_option(label="Марс")
    page.emulate_media(media="print")
    switch = page.locator(".gl-switch").first
    assert not switch.locator("select").is_visible()
    assert switch.locator(".gl-switch-current").inner_text() == "Варіант: Марс"
    assert switch.locator(".gl-variant").filter(has_text="Задача 1.1 — Марс").is_visible()
    page.close()


# --- a slider figure without a kernel (issue 23, item 4) -------------------------------------------------------------
SLIDER = "figure:apex_traces"  # chapter 2's SliderFigure (fig. 2.8): a switch over pre-rendered positions


def test_a_slider_figure_switches_between_pre_rendered_positions(browser_context, book_url):
    """The built book has no kernel to move fig. 2.8's sliders: a select over a few positions, each drawn when the book
    was built; choosing one (by mouse or keyboard) shows its picture, loaded only then, with the values named."""
    page = browser_context.new_page()
    untypeset(page)  # a picture and its select are read, no formula (pagecheck.untypeset)
    page.goto(f"{book_url}/book/chapter2.html")
    before = _switches(page, SLIDER)
    assert len(before) == 1 and before[0]["shown"] == 1 and before[0]["loaded"], before
    select = page.locator(f'select.gl-switch-select[data-task="{SLIDER}"]')
    options = select.locator("option").all_text_contents()
    assert len(options) >= 4 and options[0].startswith("n = 3000") and "0,01" in options[0], options
    hidden = page.eval_on_selector_all(
        f'select[data-task="{SLIDER}"]',
        """s => [...s[0].closest('.gl-switch')
        .querySelectorAll('.gl-variant:not(.gl-variant-shown) img')].map(i => i.loading)""",
    )
    assert hidden and set(hidden) == {"lazy"}, hidden  # the other positions' pictures wait until chosen
    slow = next(o for o in options if o.startswith("n = 600") and "M = 2" in o)
    _choose(page, SLIDER, slow)
    after = _switches(page, SLIDER)[0]
    assert after["img"] != before[0]["img"] and after["loaded"] and "Значення: n = 600" in after["alt"], after
    _choose(page, SLIDER, None, keyboard=True)
    assert _switches(page, SLIDER)[0]["img"] not in (before[0]["img"], after["img"])
    # and the code that builds the sliders is JupyterLab's, not the reader's
    assert "SliderFigure(" not in page.locator("main").inner_text()
    page.close()
