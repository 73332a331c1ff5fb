"""The book by keyboard alone (issue 30, item 3): on every page, Tab reaches every control -- the variant switches,
«Мій варіант», the animation players' buttons, the search, the download menu, «↑ На початок розділу» -- each with a
focus the reader can see, the article's controls in the order the page shows them, and no formula on the way but one
that is wider than its place (a box that scrolls, which a reader without a mouse must be able to reach).

The pages are the readers' own (conftest.visits: typeset, so the formulas are there to be stopped at).  Each check
also runs on a fixture page with the defect planted, where it must report it.
"""

from __future__ import annotations

import pytest
from pagecheck import untypeset
from test_built_book import ROOT, serve_pages

from gyrolab.present.booktoc import toc_pages

#: The controls a reader must reach, wherever they are shown.
CONTROLS = (
    "select.gl-switch-select, select.gl-my-variant-select, div.gl-anim button, p.gl-to-top a, "
    "button.search-button__button, .dropdown-download-buttons > button"
)

#: Mark every shown control (``data-gl-key``: its index in document order) and forget any focus.
MARK_JS = r"""(selector) => {
  document.activeElement && document.activeElement.blur();
  window.scrollTo(0, 0);
  const shown = [...document.querySelectorAll(selector)].filter(e => e.offsetParent !== null);
  shown.forEach((e, i) => { e.dataset.glKey = String(i); });
  return shown.length;
}"""

#: The element that has the focus now: its control key, whether it is a formula (and one that scrolls), whether its
#: focus can be seen (an outline or a shadow drawn while it is focused), and a name for messages.
FOCUSED_JS = r"""() => {
  const e = document.activeElement;
  if (!e || e === document.body || e === document.documentElement) return null;
  if (e.dataset.glStop === undefined) e.dataset.glStop = String(window.glStops = (window.glStops || 0) + 1);
  const s = getComputedStyle(e);
  const outline = s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) > 0;
  const shadow = s.boxShadow && s.boxShadow !== 'none';
  const formula = e.matches('span.math, mjx-container') || !!e.closest('mjx-container');
  const math = formula && e.querySelector('mjx-math');
  return {
    stop: Number(e.dataset.glStop),
    key: e.dataset.glKey === undefined ? null : Number(e.dataset.glKey),
    formula, scrolls: !!math && math.getBoundingClientRect().width > e.clientWidth + 1,
    visible: outline || shadow,
    name: (e.tagName.toLowerCase() + '.' + [...e.classList].join('.') + ' ' +
           (e.getAttribute('aria-label') || e.textContent || '').trim().slice(0, 40)),
  };
}"""

#: Tab presses before a page is given up as a trap (chapter 2 has about 130 stops).
MOST_STOPS = 600


def tab_through(page) -> dict:
    """Tab from the top of the loaded ``page`` until the focus leaves it or comes back to its first stop: the controls
    never reached, the controls reached out of the page's order, the stops whose focus cannot be seen, the formula stops
    that do not scroll, and the number of stops."""
    shown = page.evaluate(MARK_JS, CONTROLS)
    stops, reached, met = [], [], set()
    for _ in range(MOST_STOPS):
        page.keyboard.press("Tab")
        now = page.evaluate(FOCUSED_JS)
        if now is None or now["stop"] in met:
            break
        met.add(now["stop"])
        stops.append(now)
        if now["key"] is not None and now["key"] not in reached:
            reached.append(now["key"])
    else:
        raise AssertionError(f"{page.url}: still tabbing after {MOST_STOPS} stops (a trap?): {stops[-3:]}")
    return {
        "unreached": sorted(set(range(shown)) - set(reached)),
        "out_of_order": [k for i, k in enumerate(reached[1:]) if k < reached[i]],
        "unseen": sorted({s["name"] for s in stops if not s["visible"]}),
        "needless_formula_stops": [s["name"] for s in stops if s["formula"] and not s["scrolls"]],
        "stops": len(stops),
        "controls": shown,
    }


@pytest.mark.parametrize("page_name", toc_pages(ROOT))
def test_tab_reaches_every_control_with_a_visible_focus(visits, page_name):
    page = visits(f"{page_name}.html").page
    seen = tab_through(page)
    assert seen["controls"] > 0 and seen["stops"] >= seen["controls"], seen
    assert (seen["unreached"], seen["out_of_order"], seen["unseen"], seen["needless_formula_stops"]) == (
        [],
        [],
        [],
        [],
    ), seen


FIXTURES = {
    # a switch no key reaches (tabindex -1), a button whose focus is drawn as nothing, a formula that fits but stops
    "planted.html": '<html lang="uk"><head><meta charset="utf-8"><style>button:focus { outline: none; }</style>'
    '</head><body><main><div class="gl-switch"><select class="gl-switch-select" tabindex="-1"><option>1</option>'
    '</select></div><div class="gl-anim"><button type="button">▶</button></div>'
    '<span class="math" tabindex="0" style="display:block;width:300px"><mjx-container>'
    '<mjx-math style="display:inline-block;width:20px">x</mjx-math></mjx-container></span>'
    '<p class="gl-to-top"><a href="#">↑ На початок розділу</a></p></main></body></html>',
    # two controls whose tab order (tabindex) is the reverse of the page's
    "reversed.html": '<html lang="uk"><head><meta charset="utf-8"></head><body><main>'
    '<p class="gl-to-top"><a href="#a" tabindex="2">перше</a></p>'
    '<p class="gl-to-top"><a href="#b" tabindex="1">друге</a></p></main></body></html>',
}


def test_the_check_catches_an_unreachable_control_an_unseen_focus_and_a_needless_stop(
    browser_context, tmp_path_factory
):
    for url in serve_pages(tmp_path_factory, "keyboard", FIXTURES):
        page = browser_context.new_page()
        try:
            page.goto(f"{url}/planted.html")
            seen = tab_through(page)
            assert seen["unreached"] == [0], seen  # the switch
            assert any(name.startswith("button") for name in seen["unseen"]), seen
            assert seen["needless_formula_stops"] and seen["needless_formula_stops"][0].startswith("span.math"), seen
            page.goto(f"{url}/reversed.html")
            assert tab_through(page)["out_of_order"] == [0], "the second link was reached first"
        finally:
            page.close()


def test_the_download_menu_opens_and_is_walked_by_keyboard(browser_context, book_url):
    """The download button opens its menu on Enter; the arrow keys walk its two items (the notebook, the print to PDF)
    with a focus the reader can see; Esc closes it and gives the focus back to the button."""
    page = browser_context.new_page()
    untypeset(page)  # a menu is read, no formula
    page.goto(f"{book_url}/book/chapter1.html", wait_until="load")
    toggle = page.locator(".dropdown-download-buttons > button")
    toggle.focus()
    page.keyboard.press("Enter")
    page.wait_for_function("() => document.querySelector('.dropdown-download-buttons .dropdown-menu.show')")
    assert toggle.get_attribute("aria-expanded") == "true"
    walked = []
    for _ in range(2):
        page.keyboard.press("ArrowDown")
        now = page.evaluate(FOCUSED_JS)
        walked.append((now["name"], now["visible"]))
    assert [name.split(" ", 1)[1] for name, _ in walked] == [".ipynb", ".pdf"], walked
    assert all(visible for _, visible in walked), walked
    page.keyboard.press("Escape")
    page.wait_for_function("() => !document.querySelector('.dropdown-download-buttons .dropdown-menu.show')")
    assert page.evaluate("() => document.activeElement.matches('.dropdown-download-buttons > button')")
    page.close()
