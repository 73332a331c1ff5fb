"""The page says only what it has (issue 23, item 4): no sentence about sliders, keys or the mouse where there are
none -- on a phone (390 px, touch, no keyboard) and on paper (print media) -- and none about running a cell in the
built book.  The pages are not typeset (:func:`pagecheck.untypeset`): the sentences are read, not the formulas.
(The PDF's text: tests/pdf/test_pdf.py; JupyterLab's: tests/browser/test_jupyterlab.py.)

Run after `jupyter-book build`: python -m pytest tests/browser --built-book _build/html
"""

from __future__ import annotations

import pathlib

import pytest
from pagecheck import interaction_sentences, lay_out_all, untypeset

from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _main_text(page) -> str:
    # what the reader sees (innerText: laid out, so what the medium's CSS hides is not there), without code inputs,
    # every section laid out (pagecheck.lay_out_all: as for a reader who has scrolled through the page)
    lay_out_all(page)
    return page.evaluate("""() => { const style = document.createElement('style');
        style.textContent = 'div.cell_input, code { display: none !important; }';
        document.head.appendChild(style);
        const text = document.querySelector('main').innerText;
        style.remove();
        return text; }""")


@pytest.fixture(scope="module")
def touch_phone(chromium):
    context = chromium.new_context(
        viewport={"width": 390, "height": 844}, locale="uk-UA", is_mobile=True, has_touch=True, reduced_motion="reduce"
    )
    context.set_default_navigation_timeout(60000)
    untypeset(context)
    yield context
    context.close()


@pytest.mark.parametrize("page_name", toc_pages(ROOT))
def test_a_phone_is_told_nothing_about_keys_mice_or_sliders(touch_phone, book_url, page_name):
    page = touch_phone.new_page()
    page.goto(f"{book_url}/{page_name}.html")
    assert page.evaluate("matchMedia('(hover: none)').matches && matchMedia('(pointer: coarse)').matches")
    try:
        assert interaction_sentences(_main_text(page)) == []
    finally:
        page.close()


@pytest.mark.parametrize("page_name", toc_pages(ROOT))
def test_paper_is_told_nothing_about_keys_mice_or_sliders(browser_context, book_url, page_name):
    page = browser_context.new_page()
    untypeset(page)
    page.goto(f"{book_url}/{page_name}.html")
    page.emulate_media(media="print")
    try:
        assert interaction_sentences(_main_text(page)) == []
    finally:
        page.close()


def test_each_medium_gets_its_own_sentence(chromium, book_url):
    """Chapter 2's fig. 2.8 and its animations: a desktop screen is told to choose above the figure and which keys
    the players take; a phone gets no keys; paper gets the values of the printed case and that a frame is printed."""
    desk = chromium.new_context(viewport={"width": 1280, "height": 900}, locale="uk-UA", reduced_motion="reduce")
    desk.set_default_navigation_timeout(60000)
    untypeset(desk)
    page = desk.new_page()
    page.goto(f"{book_url}/book/chapter2.html")
    screen = _main_text(page)
    assert "над рисунком оберіть одне з кількох поєднань" in screen and "Клавіші: пробіл" in screen
    assert (
        "змінюйте повзунками" not in screen and "На папері" not in screen and "На рис.\u00a02.8 — ротор" not in screen
    )
    page.emulate_media(media="print")
    paper = _main_text(page)
    assert (
        "На рис.\u00a02.8 — ротор задачі 2.12" in paper
    )  # a no-break space after «рис.» and "На папері — один кадр" in paper
    assert "над рисунком оберіть" not in paper and "перетягуючи" not in paper
    desk.close()
    phone = chromium.new_context(
        viewport={"width": 390, "height": 844}, is_mobile=True, has_touch=True, reduced_motion="reduce"
    )
    phone.set_default_navigation_timeout(60000)
    untypeset(phone)
    page = phone.new_page()
    page.goto(f"{book_url}/book/chapter2.html")
    text = _main_text(page)
    assert "над рисунком оберіть" in text and "перетягуючи його" in text and "Клавіші" not in text
    phone.close()


@pytest.mark.parametrize(
    "html",
    [
        # a sentence for JupyterLab that the book forgot to mark, and one marked for the wrong medium
        "<main><p>Спробуйте самі: змінюйте повзунками швидкість ротора.</p></main>",
        '<main><div class="gl-only-web" hidden="hidden"><p>Рисунок можна повертати мишею.</p></div></main>',
        '<main><p class="gl-anim-note gl-anim-keys">Клавіші: пробіл — відтворити.</p></main>',
    ],
)
def test_the_check_catches_a_sentence_the_medium_lacks(touch_phone, book_url, html):
    page = touch_phone.new_page()
    page.goto(f"{book_url}/book/index.html")  # the book's stylesheet, then a planted page body
    page.evaluate("html => { document.querySelector('main').outerHTML = html; }", html)
    try:
        assert interaction_sentences(_main_text(page)) != []
    finally:
        page.close()
