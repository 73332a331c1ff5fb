"""The built book in a real browser (Debian's Chromium driven by Playwright), served on localhost.

Run after `jupyter-book build`: python -m pytest tests/browser --built-book _build/html
Screenshots go to tests/output/screenshots/.
"""
from __future__ import annotations

import pathlib
import sys

import pytest
from pagecheck import inspect

from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_pdf"))
from print_book import serve  # noqa: E402  (the printer's own local server)
SHOTS = ROOT / "tests" / "output" / "screenshots"


def _toc_pages() -> list[str]:
    return toc_pages(ROOT)


@pytest.fixture(scope="session")
def book_url(pytestconfig):
    built = pathlib.Path(pytestconfig.getoption("--built-book")).resolve()
    if not (built / "index.html").is_file():
        raise FileNotFoundError(f"--built-book {built} has no index.html: build the book first")
    server = serve(built)
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@pytest.fixture(scope="session")
def browser_context(chromium):
    context = chromium.new_context(viewport={"width": 1280, "height": 900}, locale="uk-UA")
    yield context
    context.close()


@pytest.fixture(scope="session")
def phone_context(chromium):
    context = chromium.new_context(viewport={"width": 390, "height": 844}, locale="uk-UA", is_mobile=True)
    yield context
    context.close()


@pytest.mark.parametrize("page_name", _toc_pages())
def test_page_fits_a_phone(phone_context, book_url, page_name):
    """At 390 px nothing is cut off: a formula or table wider than the screen scrolls in its own box."""
    SHOTS.mkdir(parents=True, exist_ok=True)
    report = inspect(phone_context, f"{book_url}/{page_name}.html", screenshot=str(SHOTS / f"phone_{page_name.replace('/', '_')}.png"))
    assert report.problems() == []


@pytest.mark.parametrize("page_name", _toc_pages())
def test_page_renders_offline_in_ukrainian(browser_context, book_url, page_name):
    SHOTS.mkdir(parents=True, exist_ok=True)
    report = inspect(browser_context, f"{book_url}/{page_name}.html", screenshot=str(SHOTS / f"{page_name.replace('/', '_')}.png"))
    assert report.problems() == []
    if "chapter" in page_name or "appendix" in page_name:
        assert report.math > 0, "MathJax rendered no formula"
    if "chapter" in page_name:
        assert report.images > 0 and report.tables > 0
        assert "Показати результат" in report.text  # the collapsed all-variant solutions, labelled in Ukrainian
        # each picker shows its variant statically and says that choosing another needs a running kernel
        assert "виконайте ноутбук у JupyterLab" in report.text


def test_interface_strings_are_ukrainian(browser_context, book_url):
    """The theme's visible strings: search, the page contents, the show/hide toggles."""
    report = inspect(browser_context, f"{book_url}/book/chapter1.html")
    for word in ("Пошук", "Зміст", "Показати результат"):
        assert word in report.page_text, word
    assert "Search" not in report.page_text and "Contents" not in report.page_text


# --- the checks fail when they should: fixture pages ----------------------------------------------------
FIXTURES = {
    "raw_formula.html": '<html lang="uk"><body><main><p>Формула $$\\frac{a}{b}$$ без MathJax.</p></main></body></html>',
    "missing_image.html": '<html lang="uk"><body><main><img src="no-such-figure.png"></main></body></html>',
    "external_request.html": '<html lang="uk"><body><main><script src="https://cdn.example.invalid/x.js"></script></main></body></html>',
    "english.html": '<html lang="en"><body><main><p>text</p></main></body></html>',
    "clipped.html": '<html lang="uk"><body><main><div style="width:200px;overflow:hidden">'
    '<table><tr><td style="white-space:nowrap">дуже довгий рядок таблиці, що не влазить у 200 пікселів</td></tr></table>'
    "</div></main></body></html>",
}


@pytest.fixture(scope="module")
def fixture_url(tmp_path_factory):
    directory = tmp_path_factory.mktemp("fixtures")
    for name, html in FIXTURES.items():
        (directory / name).write_text(html, encoding="utf-8")
    server = serve(directory)
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@pytest.mark.parametrize(
    "name, expected",
    [
        ("raw_formula.html", "raw TeX"),
        ("missing_image.html", "missing or empty images"),
        ("external_request.html", "requests leaving localhost"),
        ("english.html", 'lang="en"'),
        ("clipped.html", "cut off at 1280 px"),
    ],
)
def test_checks_catch_bad_pages(browser_context, fixture_url, name, expected):
    problems = inspect(browser_context, f"{fixture_url}/{name}").problems()
    assert any(expected in p for p in problems), problems


def test_every_chapter_offers_its_notebook_for_download(browser_context, book_url):
    """The page's download button links to the source notebook, which the server returns intact."""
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



# --- figures as a textbook has them (issue 18, item 8) ---------------------------------------------------------
FIGURES_JS = r"""() => {
  const out = [];
  for (const img of (document.querySelector('main') || document.body).querySelectorAll('img')) {
    const alt = (img.getAttribute('alt') || '').trim(), src = img.getAttribute('src') || '';
    if (!alt || /[\/\\]|\.(png|jpe?g|svg|gif)\b|^[0-9a-f]{16,}/i.test(alt)) out.push('alt is a file name or empty: ' + src.slice(-40));
    const figure = img.closest('figure'), caption = figure && figure.querySelector('figcaption');
    if (!figure) out.push('not in a <figure>: ' + src.slice(-40));
    else if (!caption || !/^Рис\. \d+\.\d+\. /.test(caption.textContent.trim())) out.push('no «Рис. N.k.» caption: ' + src.slice(-40));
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


@pytest.mark.parametrize("page_name", [p for p in _toc_pages() if p.startswith("book/chapter")])
def test_every_figure_has_a_caption_and_an_alt_text(browser_context, book_url, page_name):
    """Every image of a chapter: an alt text that is not a file name, inside a <figure> captioned «Рис. N.k. …»."""
    count, problems = _figure_problems(browser_context, f"{book_url}/{page_name}.html")
    assert count > 0 and problems == []


@pytest.mark.parametrize("html, expected", [
    ('<main><img src="a.png"></main>', "alt is a file name or empty"),
    ('<main><img src="a.png" alt="../_images/2ac204.png"></main>', "alt is a file name or empty"),
    ('<main><img src="a.png" alt="Графік періоду від густини планет."></main>', "not in a <figure>"),
    ('<main><figure><img src="a.png" alt="Графік періоду від густини."><figcaption>Fig. 3. Період</figcaption></figure></main>',
     "no «Рис. N.k.» caption"),
    ('<main><figure><img src="a.png" alt="Графік періоду від густини."></figure></main>', "no «Рис. N.k.» caption"),
])
def test_the_figure_check_catches_a_bad_figure(browser_context, html, expected):
    count, problems = _figure_problems(browser_context, html=f'<html lang="uk"><body>{html}</body></html>')
    assert count == 1 and any(expected in p for p in problems), problems
    good = '<main><figure><img src="a.png" alt="Графік періоду від густини."><figcaption>Рис. 1.1. Період</figcaption></figure></main>'
    assert _figure_problems(browser_context, html=good) == (1, [])
