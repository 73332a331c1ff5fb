"""One Chromium for all browser tests (Playwright's sync API allows one driver per thread)."""

from __future__ import annotations

import os
import pathlib
import sys

import pytest
from pagecheck import CHROMIUM_ARGS, DESKTOP, Visit

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_pdf"))
from print_book import serve  # noqa: E402  (the printer's own local server)

#: How long a page of the built book may take to load (chapter 2 holds hundreds of formulas; a busy machine is slow).
NAVIGATION_MS = 60000


@pytest.fixture(scope="session")
def chromium():
    from playwright.sync_api import sync_playwright

    executable = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    if not pathlib.Path(executable).exists():
        raise FileNotFoundError(f"no Chromium at {executable}: apt-get install chromium (or set CHROMIUM)")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield browser
        browser.close()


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
    # reduced motion: the animations do not play by themselves while a page is measured and photographed
    # (tests/browser/test_animation_player.py plays them)
    context = chromium.new_context(**DESKTOP)
    context.set_default_navigation_timeout(NAVIGATION_MS)
    yield context
    context.close()


@pytest.fixture(scope="session")
def phone_context(chromium):
    context = chromium.new_context(
        viewport={"width": 390, "height": 844}, locale="uk-UA", is_mobile=True, reduced_motion="reduce"
    )
    context.set_default_navigation_timeout(NAVIGATION_MS)
    yield context
    context.close()


@pytest.fixture(scope="session")
def visits(chromium, book_url):
    """``visits("book/chapter2.html")``: that page of the built book visited once, on first use, as a reader first
    meets it (:class:`pagecheck.Visit`), and kept open for every check that only reads it -- the rendering, the
    accessibility rules, the interface's words, the bytes transferred: one typesetting of each page, not four."""
    opened: dict[str, Visit] = {}

    def visit(page_name: str) -> Visit:
        if page_name not in opened:
            opened[page_name] = Visit(chromium, f"{book_url}/{page_name}", NAVIGATION_MS)
        return opened[page_name]

    yield visit
    for v in opened.values():
        v.close()
