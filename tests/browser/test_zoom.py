"""Every reader can read it (issue 30, item 4): at 200 % zoom nothing is cut and no page scrolls sideways.

A reader who zooms a 1280 × 800 window to 200 % gets a layout of 640 × 400 CSS px drawn at a device scale factor of
2: that is the context here.  On every page of _toc.yml the document itself must not scroll sideways
(``document.scrollingElement``'s scroll width within its client width), and nothing may be cut off
(:data:`pagecheck.CLIPPED_JS`, as at phone width): a formula or table wider than the column scrolls in its own box,
which is what the phone's checks accept too.

Each page is visited once, loaded at that width from the start (MathJax typesets its shown formulas once, for the
640 px layout; a desktop visit resized would typeset them again).  The first screen of chapters 2 and 4 is kept in
tests/output/screenshots/ (zoom200_*.png), for a person to look at.

The checks also run with their defects planted in a page (an element 900 px wide; wide tables cut by their
ancestors), where they must fail.
"""

from __future__ import annotations

import pathlib

import pytest
from pagecheck import CLIPPED_JS, SHOW_BACK_TO_TOP_JS, typeset

from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHOTS = ROOT / "tests" / "output" / "screenshots"

#: A 1280 × 800 window at 200 % zoom: what the page's layout sees, and the pixels it is drawn with.
ZOOM_200 = {
    "viewport": {"width": 640, "height": 400},
    "device_scale_factor": 2,
    "locale": "uk-UA",
    "reduced_motion": "reduce",
}
#: The pages whose first screen is photographed at that zoom.
PHOTOGRAPHED = {"book/chapter2", "book/chapter4"}

#: The document's own horizontal scroll: [scrollWidth, clientWidth].
SCROLL_JS = "() => [document.scrollingElement.scrollWidth, document.scrollingElement.clientWidth]"


@pytest.fixture(scope="module")
def zoomed(chromium):
    context = chromium.new_context(**ZOOM_200)
    context.set_default_navigation_timeout(120000)
    yield context
    context.close()


def open_zoomed(context, url: str, *, style: str | None = None, script: str | None = None):
    """``url`` loaded in a new page of ``context``, its shown formulas typeset; then ``style`` added and ``script``
    run (a planted defect)."""
    page = context.new_page()
    page.goto(url, wait_until="load")
    typeset(page)
    if style:
        page.add_style_tag(content=style)
    if script:
        page.evaluate(script)
    return page


def zoom_problems(page) -> list[str]:
    """What is wrong with the loaded ``page`` for a reader at this zoom: the document scrolls sideways, or something
    is cut off."""
    scroll_width, client_width = page.evaluate(SCROLL_JS)
    problems = []
    if scroll_width > client_width:
        problems.append(f"the page scrolls sideways: scrollWidth {scroll_width} > clientWidth {client_width}")
    clipped = page.evaluate(CLIPPED_JS)
    if clipped:
        problems.append(f"{len(clipped)} elements cut off at {client_width} px: {clipped[:3]}")
    return problems


@pytest.mark.parametrize("page_name", toc_pages(ROOT))
def test_page_reads_at_200_percent_zoom(zoomed, book_url, page_name):
    page = open_zoomed(zoomed, f"{book_url}/{page_name}.html")
    try:
        if page_name in PHOTOGRAPHED:
            SHOTS.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(SHOTS / f"zoom200_{page_name.replace('/', '_')}.png"))
        assert page.evaluate("innerWidth") == 640
        assert zoom_problems(page) == []
    finally:
        page.close()


#: Planted on the errata page (the quickest to load): an element of a fixed 900 px in the article, and the wide
#: tables' scroll boxes made to cut them instead (the page itself then does not scroll: only the clipping check sees).
PLANTED = [
    (
        None,
        "document.querySelector('main article').insertAdjacentHTML('afterbegin', '<div style=\"width:900px\">x</div>')",
        "the page scrolls sideways",
    ),
    (
        "div.pst-scrollable-table-container, div.output.text_html { overflow-x: hidden !important }"
        " main table { min-width: 900px }",
        None,
        "elements cut off at 640 px",
    ),
]


@pytest.mark.parametrize("style, script, expected", PLANTED, ids=["fixed-900px", "table-cut"])
def test_the_zoom_check_catches_a_planted_defect(zoomed, book_url, style, script, expected):
    page = open_zoomed(zoomed, f"{book_url}/book/errata.html", style=style, script=script)
    try:
        problems = zoom_problems(page)
    finally:
        page.close()
    assert any(expected in p for p in problems), problems


def test_at_200_percent_zoom_no_back_to_top_button_covers_the_text(zoomed, book_url):
    """In a window 400 CSS px tall the theme's «Угору» button, 31 px tall, covered a line of text wherever the reader
    scrolled back up (noticed at stop 38): at that height the book goes without it."""
    page = open_zoomed(zoomed, f"{book_url}/book/errata.html")
    try:
        button = page.evaluate(SHOW_BACK_TO_TOP_JS)
        assert button["scrollY"] > 0 and not button["shown"], button
    finally:
        page.close()
