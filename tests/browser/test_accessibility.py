"""Every reader can read it (issue 30): WCAG 2.1 levels A and AA on every page of the built book, by axe-core.

axe-core (the rules browser vendors and auditors use) comes from the npm registry, pinned with its hash in
tests/browser/package-lock.json and installed by ``make browser-deps`` (``npm ci``) — not vendored: the registry is
reachable wherever the tests run, and the lock file keeps the exact rules.  A page passes with no serious or critical
violation, at the desktop width (1280 px); fixture pages show that each kind of violation found before is caught.
"""

from __future__ import annotations

import pytest
from pagecheck import SHOW_BACK_TO_TOP_JS, axe_violations, typeset
from test_built_book import ROOT, serve_pages

from gyrolab.present.booktoc import toc_pages


def _pages() -> list[str]:
    return [*toc_pages(ROOT), "search"]


def _open(context, url: str):
    page = context.new_page()
    page.goto(url, wait_until="load")
    typeset(page)
    return page


@pytest.mark.parametrize("page_name", _pages())
def test_no_serious_violation_of_wcag_21_aa(visits, page_name):
    assert axe_violations(visits(f"{page_name}.html").page) == []


def test_the_back_to_top_button_once_shown_is_legible(phone_context, book_url):
    """The theme's «Угору» button appears only as the reader scrolls back up, and only in windows under 1 200 px
    (sphinx-book-theme hides it wider), so the page-wide check above never saw it: white on the theme's orange,
    2,46:1 (noticed at stop 38).  Shown on a phone, in the window's right corner, it passes axe-core."""
    page = _open(phone_context, f"{book_url}/book/errata.html")
    try:
        button = page.evaluate(SHOW_BACK_TO_TOP_JS)
        assert button["shown"], button
        left, _, width, _ = button["box"]
        assert left + width > 0.75 * page.evaluate("innerWidth"), button  # in the corner, not mid-text
        assert button["box"][3] >= 44, button  # a finger's target (issue 28)
        assert axe_violations(page, include=["#pst-back-to-top"]) == []
    finally:
        page.close()


# --- the check fails when it should: the kinds the book had (axe-core 4.14, December 2026) ------------------------
FIXTURES = {
    # a link in the theme's blue on the erratum cells' amber: 4.39 : 1
    "faint.html": '<html lang="uk"><body><main><table><tr><td style="background:#fff4e0">'
    '<a href="#" style="color:#176de8"><b>4,932·10²³</b></a></td></tr></table></main></body></html>',
    # the theme's search button: «Пошук Ctrl+K» shown, «Пошук» said
    "mislabelled.html": '<html lang="uk"><body><main><button aria-label="Пошук">Пошук <kbd>Ctrl</kbd>+<kbd>K</kbd>'
    "</button></main></body></html>",
    # a formula wider than its box that scrolls, but no key reaches it
    "unreachable.html": '<html lang="uk"><body><main><div style="width:200px;overflow-x:auto">'
    '<span style="display:inline-block;width:600px">дуже довга формула</span></div></main></body></html>',
}


@pytest.fixture(scope="module")
def fixture_url(tmp_path_factory):
    yield from serve_pages(tmp_path_factory, "a11y", FIXTURES)


@pytest.mark.parametrize(
    "name, rule",
    [
        ("faint.html", "color-contrast"),
        ("mislabelled.html", "label-content-name-mismatch"),
        ("unreachable.html", "scrollable-region-focusable"),
    ],
)
def test_the_check_catches_a_planted_violation(browser_context, fixture_url, name, rule):
    page = _open(browser_context, f"{fixture_url}/{name}")
    try:
        found = axe_violations(page)
    finally:
        page.close()
    assert any(line.startswith(rule) for line in found), found
