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
