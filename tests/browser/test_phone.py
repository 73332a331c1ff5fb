"""A phone is a first-class reader (issue 28, item 1), at 390 × 844 with touch: a vertical swipe over an animation
scrolls the page, a figure opens full size on a tap, a wide table shows that it continues and keeps its caption,
the controls are targets of 44 px at least; and the book has a favicon.

Each check also runs with its defect planted (a style or the script changed on its way to the browser), where it must
fail.  The pages are not typeset (:func:`pagecheck.untypeset`) but for the wide tables, whose width the formulas in
them make: a canvas, a figure and a control are no formula.
"""

from __future__ import annotations

import re
import urllib.request

import pytest
from pagecheck import strictly_replaced, typeset, untypeset

#: The pages with animations, and how many players each has.
ANIMATED = {"book/chapter2": 2, "book/chapter4": 3}
#: Controls a finger must hit, on a phone.
TARGETS = "select.gl-switch-select, select.gl-my-variant-select, div.gl-anim button, p.gl-to-top a"


@pytest.fixture
def phone(chromium):
    context = chromium.new_context(
        viewport={"width": 390, "height": 844}, is_mobile=True, has_touch=True, locale="uk-UA", reduced_motion="reduce"
    )
    context.set_default_timeout(120000)
    yield context
    context.close()


def _open(context, url, *, style=None, script_rewrite=None, formulas=False):
    page = context.new_page()
    if not formulas:
        untypeset(page)
    if script_rewrite:

        def rewritten(route):
            response = route.fetch()  # once: the same response, its text rewritten
            route.fulfill(response=response, body=script_rewrite(response.text()))

        page.route(re.compile(r".*/_static/gyrolab\.js(\?.*)?$"), rewritten)
    page.goto(url, wait_until="load")
    if formulas:
        typeset(page)
    if style:
        page.add_style_tag(content=style)
    return page


def _swipe(page, session, x: float, y: float, dy: float = -250) -> None:
    """A finger put down at (x, y) and drawn ``dy`` px up (negative: the page should scroll down), in ten steps."""
    session.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
    for k in range(1, 11):
        session.send("Input.dispatchTouchEvent", {"type": "touchMove", "touchPoints": [{"x": x, "y": y + dy * k / 10}]})
        page.wait_for_timeout(16)
    session.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
    page.wait_for_timeout(400)


def _swipes(page) -> list[tuple[str, float]]:
    """For every canvas of every player: how far (px) a vertical swipe that starts on it scrolls the page."""
    session = page.context.new_cdp_session(page)
    moved = []
    for i in range(page.locator("div.gl-anim canvas").count()):
        canvas = page.locator("div.gl-anim canvas").nth(i)
        canvas.evaluate("c => c.scrollIntoView({block: 'center'})")
        page.wait_for_timeout(200)
        box = canvas.bounding_box()
        before = page.evaluate("window.scrollY")
        _swipe(page, session, box["x"] + box["width"] / 2, box["y"] + box["height"] * 0.75)
        moved.append((canvas.get_attribute("class"), page.evaluate("window.scrollY") - before))
    session.detach()
    return moved


@pytest.mark.parametrize("page_name", sorted(ANIMATED))
def test_a_vertical_swipe_over_an_animation_scrolls_the_page(phone, book_url, page_name):
    page = _open(phone, f"{book_url}/{page_name}.html")
    try:
        moved = _swipes(page)
    finally:
        page.close()
    assert len(moved) == 2 * ANIMATED[page_name]
    assert [m for m in moved if m[1] < 100] == [], moved


def test_a_canvas_that_keeps_every_touch_is_caught(phone, book_url):
    """Planted: the canvases take every touch again (``touch-action: none``, as they did)."""
    page = _open(phone, f"{book_url}/book/chapter2.html", style="div.gl-anim canvas { touch-action: none !important }")
    try:
        moved = _swipes(page)
    finally:
        page.close()
    assert all(m[1] < 100 for m in moved), moved


def _tap_first_figure(page):
    figure = page.locator("main article figure img").first
    figure.scroll_into_view_if_needed()
    shown = figure.bounding_box()["width"]
    figure.tap()
    page.wait_for_timeout(300)
    dialog = page.locator("dialog.gl-zoom[open] img")
    return shown, (dialog.evaluate("i => i.getBoundingClientRect().width") if dialog.count() else None)


def test_a_figure_opens_full_size_on_a_tap(phone, book_url):
    page = _open(phone, f"{book_url}/book/chapter2.html")
    try:
        shown, full = _tap_first_figure(page)
        assert full is not None and full > 1.5 * shown, (shown, full)
        page.locator("dialog.gl-zoom button").tap()
        assert page.locator("dialog.gl-zoom[open]").count() == 0
    finally:
        page.close()
    planted = _open(  # planted: the script no longer makes figures open
        phone,
        f"{book_url}/book/chapter2.html",
        script_rewrite=lambda js: strictly_replaced(js, "enlargeableFigures();", ""),
    )
    try:
        assert _tap_first_figure(planted)[1] is None
    finally:
        planted.close()


WIDE_JS = r"""() => Array.from(document.querySelectorAll('.gl-scrolls')).filter(b => b.offsetParent).map(b => ({
  shaded: b.classList.contains('gl-more-right'),
  caption: b.previousElementSibling && b.previousElementSibling.matches('p.gl-table-caption') ?
    b.previousElementSibling.textContent.trim().slice(0, 40) : null}))"""


def test_a_wide_table_shows_it_continues_and_keeps_its_caption(phone, book_url):
    page = _open(phone, f"{book_url}/book/chapter2.html", formulas=True)
    try:
        boxes = page.evaluate(WIDE_JS)
        assert boxes and all(b["shaded"] for b in boxes), boxes
        # the book's own table, numbered (issue 28, item 4): «Таблиця 2.1. Задача 2.8: …»
        assert any(re.match(r"Таблиця\s2\.\d+\.\sЗадача 2\.8", b["caption"] or "") for b in boxes), boxes
        box = page.locator(".gl-scrolls", has=page.locator("caption")).first
        caption = box.locator("xpath=preceding-sibling::p[1]")
        x = caption.bounding_box()["x"]
        box.evaluate("b => { b.scrollLeft = 200; }")
        page.wait_for_timeout(100)
        assert abs(caption.bounding_box()["x"] - x) < 1  # the caption stays put while the table scrolls
    finally:
        page.close()
    planted = _open(
        phone,
        f"{book_url}/book/chapter2.html",
        script_rewrite=lambda js: strictly_replaced(
            js, "function shadeScrollBoxes(root, all, own) {", "function shadeScrollBoxes(root, all, own) { return;"
        ),
        formulas=True,
    )
    try:
        assert planted.evaluate(WIDE_JS) == []
    finally:
        planted.close()


SMALL_JS = r"""selector => Array.from(document.querySelectorAll(selector)).filter(e => e.offsetParent)
  .map(e => [e.tagName + '.' + e.className, Math.round(e.getBoundingClientRect().height)]).filter(t => t[1] < 44)"""


@pytest.mark.parametrize("page_name", ["book/chapter2", "book/chapter4"])
def test_controls_are_targets_of_44_px(phone, book_url, page_name):
    page = _open(phone, f"{book_url}/{page_name}.html")
    try:
        assert page.locator(TARGETS).count() > 5
        assert page.evaluate(SMALL_JS, TARGETS) == []
        page.add_style_tag(content="select.gl-switch-select { min-height: 0 !important; height: 27px }")  # planted
        assert page.evaluate(SMALL_JS, TARGETS)
    finally:
        page.close()


def test_the_book_has_a_favicon(phone, book_url):
    page = _open(phone, f"{book_url}/book/chapter1.html")
    try:
        icons = page.eval_on_selector_all("link[rel~='icon']", "ls => ls.map(l => l.href)")
    finally:
        page.close()
    assert icons, "no <link rel=icon>: the browser asks for a missing /favicon.ico"
    with urllib.request.urlopen(icons[0]) as response:
        assert response.status == 200 and b"<svg" in response.read()
