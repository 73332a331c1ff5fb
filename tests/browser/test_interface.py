"""The built book's interface in Ukrainian (issue 23, item 3): the theme's frame, its buttons' tooltips and labels,
the search page's messages, sphinx-copybutton's words, the footer, no English MathJax menu.

Where the words come from: book/_locales/uk/LC_MESSAGES/sphinx.po (Sphinx, pydata-sphinx-theme, the search page,
sphinx-copybutton through book/_static/gyrolab.js), book/_templates (components that write English without a
catalogue), _config.yml (author, copyright, MathJax's menu off).
Run after `jupyter-book build`: python -m pytest tests/browser --built-book _build/html
"""

from __future__ import annotations

import pathlib

import pytest
from pagecheck import english_words, interface_english, run_search

from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[2]

PAGES = [f"{p}.html" for p in toc_pages(ROOT)] + ["genindex.html"]


def _open(context, url):
    page = context.new_page()
    page.goto(url)
    page.wait_for_load_state("load")
    return page


@pytest.mark.parametrize("page_name", PAGES)
def test_every_page_s_interface_is_ukrainian(visits, page_name):
    page = visits(page_name).page
    assert interface_english(page) == []
    assert page.locator(".bd-search input").first.get_attribute("placeholder") == "Шукати в зошиті…"


def test_the_search_page_speaks_ukrainian(browser_context, book_url):
    """The search page's own words and what its script writes: the title, the count of pages found, no result."""
    page = browser_context.new_page()
    try:
        found = run_search(page, book_url, "гіроскоп")
        assert found.startswith("Пошук завершено. Знайдено сторінок: ") and found.rstrip(".").split()[-1].isdigit(), (
            found
        )
        assert page.locator("#search-results h2").inner_text() == "Результати пошуку"
        assert interface_english(page) == []
        nothing = run_search(page, book_url, "гвинтокрилзюзя")
        assert nothing.startswith("Нічого не знайдено"), nothing
        assert interface_english(page) == []
    finally:
        page.close()


def test_the_footer_names_the_source_once_and_the_year(browser_context, book_url):
    """R13: no «Автор» glued to «Укладено …», and «© 2026» without «Copyright»."""
    page = _open(browser_context, f"{book_url}/book/chapter1.html")
    try:
        author = " ".join(page.locator(".component-author").inner_text().split())
        assert author.startswith("Укладено за методичними вказівками Ю. Ф. Лазарєва"), author
        assert "Автор" not in author and "By" not in author
        assert page.locator(".footer-item .copyright").inner_text().strip() == "© 2026"
    finally:
        page.close()


def test_the_icons_are_font_glyphs_without_the_icon_script(browser_context, book_url):
    """Issue 28 item 5: the theme's fontawesome.js (1,49 MB, every icon as SVG) is not loaded; each icon of the
    header, the sidebars and the colour-mode switch is drawn as a glyph of Font Awesome's webfont, cut to the icons
    the book shows."""
    page = _open(browser_context, f"{book_url}/book/chapter2.html")
    try:
        scripts = page.evaluate("[...document.scripts].map(s => s.src).filter(Boolean)")
        assert scripts and not [s for s in scripts if "fontawesome" in s], scripts
        page.evaluate("document.fonts.ready")
        icons = page.evaluate(
            """() => [...document.querySelectorAll('.fa-solid, .fas')].filter(e => e.getClientRects().length)
            .map(e => [e.className, getComputedStyle(e, '::before').content, e.getBoundingClientRect().width])"""
        )
        assert len(icons) >= 5, icons
        for name, glyph, width in icons:
            assert len(glyph.strip('"')) == 1 and 0xF000 <= ord(glyph.strip('"')) <= 0xF8FF, (name, glyph)
            assert width > 8, (name, width)  # drawn: the webfont has the glyph
        loaded = page.evaluate(
            "[...document.fonts].filter(f => f.family.includes('Font Awesome') && f.status === 'loaded')"
            ".map(f => f.weight)"
        )
        assert loaded == ["900"], loaded  # one face: the book's cut of the solid icons (book/_ext/gyrolab_icons.py)
    finally:
        page.close()


def test_copy_buttons_speak_ukrainian(browser_context, book_url):
    """sphinx-copybutton has no Ukrainian: its tooltip, its icon's title and what it says after a copy come from
    the catalogue (book/_static/gyrolab.js).  The appendix prints text outputs, which carry the buttons (the chapters'
    code inputs are removed from the built book)."""
    page = _open(browser_context, f"{book_url}/book/appendix_planets.html")
    try:
        button = page.locator("button.copybtn").first
        assert button.get_attribute("data-tooltip") == "Копіювати"
        assert button.locator("svg title").text_content() == "Копіювати в буфер обміну"
        button.click(force=True)
        page.wait_for_function("b => b.getAttribute('data-tooltip') !== 'Копіювати'", arg=button.element_handle())
        assert button.get_attribute("data-tooltip") in ("Скопійовано", "Не вдалося скопіювати")
        assert interface_english(page) == []
    finally:
        page.close()


def test_mathjax_offers_no_english_menu(browser_context, book_url):
    """MathJax 3's context menu knows only English: it is off (the formulas are still selectable and printed)."""
    page = _open(browser_context, f"{book_url}/book/chapter1.html")
    try:
        page.evaluate("() => MathJax.startup.promise")
        formula = page.locator("mjx-container").first
        formula.scroll_into_view_if_needed()
        formula.click(button="right")
        page.wait_for_timeout(300)
        assert page.locator(".CtxtMenu_Menu, .CtxtMenu_MenuFrame").count() == 0
    finally:
        page.close()


# --- the check fails when it should -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    "html, expected",
    [
        (
            '<header><a href="#main">Skip to main content</a></header><main><article '
            'class="bd-article"><p>Текст</p></article></main>',
            "Skip to main content",
        ),
        (
            '<main><article class="bd-article"><h1>Розділ<a class="headerlink" title="Link to this '
            'heading">#</a></h1></article></main>',
            "Link to this heading",
        ),
        ('<input placeholder="Search this book...">', "Search this book..."),
        ('<button data-tooltip="Copy"><svg><title>Копіювати</title></svg></button>', "Copy"),
        ('<button aria-label="Пошук"><svg><title>Copy to clipboard</title></svg></button>', "Copy to clipboard"),
        (
            "<noscript><p>Please activate JavaScript to enable the search functionality.</p></noscript>",
            "Please activate JavaScript to enable the search functionality.",
        ),
        ("<footer><p>© Copyright 2026.</p></footer>", "© Copyright 2026."),
    ],
)
def test_the_interface_check_catches_english(browser_context, html, expected):
    page = browser_context.new_page()
    try:
        page.set_content(f'<html lang="uk"><head><title>Сторінка</title></head><body>{html}</body></html>')
        assert expected in interface_english(page)
        # the article's own prose is not the interface's (tests/audit reads it)
        page.set_content(
            '<html lang="uk"><head><title>Сторінка</title></head><body><main><article class="bd-article">'
            '<p>Formula T_o</p></article><button title="Угору">Угору</button> Ctrl + K .ipynb</main></body></html>'
        )
        assert interface_english(page) == []
    finally:
        page.close()


def test_the_allow_list_is_short():
    assert english_words(["Ctrl + K", ".ipynb", ".pdf", "бібліотека gyrolab", "увімкніть JavaScript"]) == []
    assert english_words(["Ctrl + Shift"]) == ["Ctrl + Shift"]
