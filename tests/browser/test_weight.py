"""Page weight (issue 23, «Must hold»): no page's own HTML heavier than at the start of the issue, the widgets' saved
state and sphinx-thebe not shipped, the search index loaded by the search page only.

The bytes a page transfers when it loads are written to tests/output/weight.md (page, HTML, all bytes, responses).
Run after `jupyter-book build`: python -m pytest tests/browser --built-book _build/html
"""

from __future__ import annotations

import pathlib
import re

import pytest
from pagecheck import FIRST_VIEW_MARK, HIDDEN_VARIANT, dead_weight, lay_out_all, typeset

from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUTPUT = ROOT / "tests" / "output"

#: Each page's own HTML, in bytes, as built at the start of issue 23 (commit 9d9ca56): the ceiling; a page added
#: since, or content added on purpose, sets its own ceiling here with the reason beside it.
HTML_BYTES_BEFORE = {
    "book/index.html": 28_301,
    "book/chapter1.html": 266_341,
    "book/chapter2.html": 1_144_216,
    "book/chapter3.html": 514_248,
    "book/chapter4.html": 494_878,
    # added in issue 27 («Поза практикумом»): 191 730 as first built; + §5.4 and task 5.4 (coning, issue 27 item 5,
    # six variants pre-rendered): 235 355 as built, to the kB; + the players' table of their colours, measured by
    # tests/test_contrast.py (issue 30, item 4: 840 bytes in each of the page's two players): 237 091 as built;
    # + the second physics review's conditions (§5.1's extremes and curve, §5.2's period, §5.3's ramp lag; issue 27):
    # 238 427 as built
    "book/chapter5.html": 239_000,
    "book/formula_sheet.html": 35_231,  # 33 952 + the page's own «Зміст» (issue 28, item 4): 1 279 bytes of links
    "book/appendix_planets.html": 31_842,
    "book/errata.html": 53_051,
    "search.html": 14_322,
    "genindex.html": 13_667,
}


#: The most a page may transfer on a cold visit (issue 28, item 5), in bytes.
TRANSFER_CEILING = 2_500_000


@pytest.fixture(scope="module")
def built(pytestconfig) -> pathlib.Path:
    return pathlib.Path(pytestconfig.getoption("--built-book")).resolve()


def test_every_page_is_listed():
    assert sorted(HTML_BYTES_BEFORE) == sorted(
        [f"{p}.html" for p in toc_pages(ROOT)] + ["search.html", "genindex.html"]
    )


@pytest.mark.parametrize("page_name", sorted(HTML_BYTES_BEFORE))
def test_no_page_is_heavier_than_before(built, page_name):
    size = (built / page_name).stat().st_size
    assert size <= HTML_BYTES_BEFORE[page_name], f"{page_name}: {size} bytes, {HTML_BYTES_BEFORE[page_name]} before"


def test_no_page_ships_what_nothing_reads(built):
    pages = sorted(built.rglob("*.html"))
    assert len(pages) >= len(HTML_BYTES_BEFORE)
    assert {
        str(p.relative_to(built)): dead_weight(p.read_text(encoding="utf-8"))
        for p in pages
        if dead_weight(p.read_text(encoding="utf-8"))
    } == {}


def test_the_check_finds_the_widget_state_of_the_book_as_it_was():
    """The HTML of chapter 2 as built before: 0.52 MB of widget state and thebe's configuration."""
    before = (
        '<script type="application/vnd.jupyter.widget-state+json">{"state": {}}</script>'
        '<script>const THEBE_JS_URL = "https://unpkg.com/thebe@0.8.2/lib/index.js"</script>'
        '<script type="text/x-thebe-config">{}</script>'
    )
    assert dead_weight(before) == list(
        ("application/vnd.jupyter.widget-state+json", "text/x-thebe-config", "THEBE_JS_URL")
    )


def test_what_each_page_transfers(visits):
    """A cold visit of every page (each in a new browser context: conftest.visits): only the search page fetches the
    search index and its stemmer; the table of bytes goes to tests/output/weight.md."""
    rows = []
    for name in [f"{p}.html" for p in toc_pages(ROOT)] + ["search.html"]:
        weight = visits(name).weight
        searching = [u for u in weight["urls"] if u.endswith(("searchindex.js", "language_data.js", "searchtools.js"))]
        assert bool(searching) == (name == "search.html"), (name, searching)
        # the icons: glyphs of the book's cut of the solid webfont (3 KB), neither the theme's SVG script nor its font
        assert not [u for u in weight["urls"] if "fontawesome.js" in u or "fa-solid-900" in u], name
        assert weight["typeset"] <= weight["formulas"], weight  # hidden variants wait until shown
        # sphinx-design's style and script (62 KB), which no page's components use (gyrolab_sphinx, _page_scripts)
        assert not [u for u in weight["urls"] if "sphinx-design" in u or "design-tabs" in u], name
        # issue 28, item 5: every page at most 2,5·10⁶ bytes on a cold visit (chapter 2 was 2 501 124 with a copy
        # of the players' code inside each player)
        assert weight["total"] <= TRANSFER_CEILING, (name, weight["total"])
        row = f"| {name} | {weight['html']:,} | {weight['total']:,} | {weight['responses']} |".replace(",", " ")
        ready = f"{weight['ready_s']:.1f}".replace(".", ",")
        first = "–" if weight["first_view_s"] is None else f"{weight['first_view_s']:.1f}".replace(".", ",")
        typeset = f"{weight['typeset']:,} of {weight['formulas']:,}".replace(",", " ")
        rows.append(f"{row} {first} | {ready} | {typeset} |")
    OUTPUT.mkdir(parents=True, exist_ok=True)
    (OUTPUT / "weight.md").write_text(
        "| page | HTML, bytes | transferred, bytes | responses | first view typeset, s | MathJax done, s"
        " | formulas typeset |\n"
        "|---|---:|---:|---:|---:|---:|---:|\n" + "\n".join(rows) + "\n",
        encoding="utf-8",
    )


def test_the_players_code_is_shipped_once_a_page(built):
    """Each motion player of a notebook's output carries the player's code (19 KB); the book drops those copies and
    loads _static/gyrolab-player.js once a page with a player (book/_ext/gyrolab_sphinx.py)."""
    from gyrolab.present.animation import shared_player

    marker = 'querySelector("script.gl-anim-data")'  # a line of the player's code
    players = {}
    for page in sorted(built.rglob("*.html")):
        text = page.read_text(encoding="utf-8")
        if 'class="gl-anim"' in text:
            players[str(page.relative_to(built))] = (
                text.count('class="gl-anim"'),
                text.count(marker),
                len(re.findall(r'<script defer src="(?:\.\./)*_static/gyrolab-player\.js"></script>', text)),
            )
    assert set(players) == {"book/chapter2.html", "book/chapter4.html", "book/chapter5.html"}, players
    assert all(n >= 1 and inline == 0 and shared == 1 for n, inline, shared in players.values()), players
    assert (built / "_static" / "gyrolab-player.js").read_text(encoding="utf-8") == shared_player()


#: Of a page's shown formulas (not in a hidden variant): how many, how many MathJax has not typeset yet, how many of
#: those lie where the browser has laid the page out (what the reader sees, or is near), whether its first ten are
#: typeset, and how many typeset formulas are not measured yet (neither marked as fitting nor made a stop of the tab
#: order: book/_static/gyrolab.js).
#: A page's shown formulas, as a JavaScript expression: its ``.math`` elements outside a hidden variant.
SHOWN_MATH_JS = f"[...document.querySelectorAll('.math')].filter(m => !m.closest('{HIDDEN_VARIANT}'))"

TYPESET_STATE_JS = """() => {
  const shown = %s;
  const waiting = shown.filter(m => !m.querySelector('mjx-container'));
  const boxes = [...document.querySelectorAll("span.math, mjx-container[display='true']")].filter(b =>
      !b.matches('span.math mjx-container') && b.querySelector('mjx-math') && !b.closest('%s'));
  return {shown: shown.length, waiting: waiting.length,
          waiting_in_view: waiting.filter(m => m.checkVisibility({contentVisibilityAuto: true})).length,
          top_typeset: shown.slice(0, 10).every(m => m.querySelector('mjx-container')),
          unmeasured: boxes.filter(b => !b.classList.contains('gl-fits') && b.getAttribute('role') !== 'group').length};
}""" % (SHOWN_MATH_JS, HIDDEN_VARIANT)

#: Waits (on the page's own clock, every frame) for the mark of the first view's formulas typeset.
FIRST_VIEW_JS = f"() => performance.getEntriesByName('{FIRST_VIEW_MARK}').length > 0"


def _first_view(page, url: str) -> dict:
    """Open ``url`` and return its :data:`TYPESET_STATE_JS` as soon as its first view is typeset."""
    page.goto(url, wait_until="commit")
    page.wait_for_function(FIRST_VIEW_JS, polling="raf", timeout=60000)
    return page.evaluate(TYPESET_STATE_JS)


@pytest.mark.parametrize("page_name", ["book/chapter2.html", "book/chapter3.html", "book/chapter4.html"])
def test_a_pages_first_view_is_laid_out_a_few_times_not_once_a_formula(chromium, book_url, page_name):
    """gyrolab.js measures which formulas are wider than their place: every read before any write, so the page is
    laid out a few times, not once for each of its typeset formulas (chapter 2: 452 layouts before, 447 formulas;
    Chromium's own count, Performance.getMetrics): 26-53 by the first view's mark here, of which 22-39 before
    MathJax begins (the page's own loading). The sections typeset later are measured one at a time."""
    context = chromium.new_context(viewport={"width": 1366, "height": 768})
    try:
        page = context.new_page()
        cdp = context.new_cdp_session(page)
        cdp.send("Performance.enable")
        state = _first_view(page, f"{book_url}/{page_name}")
        layouts = {m["name"]: m["value"] for m in cdp.send("Performance.getMetrics")["metrics"]}["LayoutCount"]
        assert state["shown"] - state["waiting"] > 20 and layouts < 100, (state, layouts)
    finally:
        context.close()


def test_the_first_view_is_typeset_first_and_the_rest_before_mathjax_is_done(browser_context, book_url):
    """Issue 28, item 5 (chapter 2 ready in ≤ 3 s): the page was ready when MathJax had typeset all 495 formulas it
    shows, 3,1-3,7 s here; the first view typesets those of the sections the browser has laid out, and the rest
    follow a section at a time. MathJax.startup.promise still means that every shown formula is typeset and measured
    (the print script and the tests wait on it). Planted: typesetting every shown formula at once leaves none waiting
    at the mark (and measured all at once, the sections left out are laid out: the test above)."""
    page = browser_context.new_page()
    try:
        first = _first_view(page, f"{book_url}/book/chapter2.html")
        # the page's first formulas, at its top, are typeset and measured, and so is every formula typeset by now;
        # most of the page waits (447 of 495 at 1366×768)
        assert first["top_typeset"] and first["unmeasured"] == 0, first
        assert first["waiting"] > first["shown"] // 2, first
        typeset(page)
        assert page.evaluate(TYPESET_STATE_JS) == dict(first, waiting=0, waiting_in_view=0), first
    finally:
        page.close()


def test_the_section_the_reader_comes_to_is_typeset_next(browser_context, book_url):
    """A reader who goes straight to a formula four fifths down chapter 2 does not wait for the sections between: the
    section the browser lays out there (contentvisibilityautostatechange) goes to the front of the queue. Planted: in
    page order, every formula above it is typeset before it."""
    page = browser_context.new_page()
    try:
        _first_view(page, f"{book_url}/book/chapter2.html")
        # the shown formula four fifths of the way down, scrolled to (the browser keeps it in the window while the
        # sections around it are laid out: scroll anchoring)
        typeset_already = page.evaluate(
            """() => {
              const shown = %s;
              const target = shown[Math.floor(shown.length * 0.8)];
              target.setAttribute('data-test-target', '');
              target.scrollIntoView({block: 'center'});
              return !!target.querySelector('mjx-container');
            }"""
            % SHOWN_MATH_JS
        )
        assert not typeset_already
        page.wait_for_function("() => document.querySelector('[data-test-target] mjx-container')", polling="raf")
        # how many shown formulas above it still wait
        above = page.evaluate(
            """() => {
              const target = document.querySelector('[data-test-target]');
              return %s.filter(m => !m.querySelector('mjx-container')
                  && (m.compareDocumentPosition(target) & Node.DOCUMENT_POSITION_FOLLOWING)).length;
            }"""
            % SHOWN_MATH_JS
        )
        assert above > 100, above  # in page order, none would (328-334 here, under load too)
        typeset(page)
        assert page.evaluate(TYPESET_STATE_JS)["waiting"] == 0
    finally:
        page.close()


def test_printing_typesets_what_is_still_tex_at_once(browser_context, book_url):
    """The browser prints right after the page's beforeprint, which cannot wait: what the queue has not reached is
    typeset and measured in the event's handler (MathJax.typeset; no TeX extension is fetched meanwhile). Planted:
    without the handler, the sections not laid out would print their TeX."""
    page = browser_context.new_page()
    try:
        _first_view(page, f"{book_url}/book/chapter2.html")
        state = page.evaluate(
            "() => { window.dispatchEvent(new Event('beforeprint')); return (" + TYPESET_STATE_JS + ")(); }"
        )
        assert state["waiting"] == 0 and state["unmeasured"] == 0 and state["shown"] > 400, state
    finally:
        page.close()


#: Of a page's sections (h2 and below), how many the browser laid out, and how many it left out for now: a section's
#: contents are skipped when checkVisibility, asked to count content-visibility, says its first child cannot be seen.
LAID_OUT_JS = """() => {
  const sections = [...document.querySelectorAll('article.bd-article section section')];
  const skipped = sections.filter(s => s.firstElementChild
      && !s.firstElementChild.checkVisibility({contentVisibilityAuto: true}));
  return [sections.length, skipped.length, scrollY];
}"""


def test_a_long_page_lays_out_first_only_what_the_reader_sees(browser_context, book_url):
    """Issue 28, item 5: chapter 2's first layout with its 447 typeset formulas took 1,1 s of the 3,0-3,7 s before
    MathJax was done. The sections off the screen are left out of it (book/_static/gyrolab.css, content-visibility),
    and laid out as the reader comes near them: at the top of the page most of chapter 2's sections wait; scrolled to
    the end, the first ones wait instead. Planted: without the rule every section is laid out at once."""
    page = browser_context.new_page()
    try:
        page.goto(f"{book_url}/book/chapter2.html", wait_until="load")
        typeset(page)
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        sections, skipped, _ = page.evaluate(LAID_OUT_JS)
        assert sections > 20 and skipped > sections // 2, (sections, skipped)
        first_shown = page.evaluate(
            "() => document.querySelector('article.bd-article section section > *')"
            ".checkVisibility({contentVisibilityAuto: true})"
        )
        assert first_shown
        lay_out_all(page)
        page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        assert page.evaluate(LAID_OUT_JS)[1] == 0  # planted: nothing waits
    finally:
        page.close()
