"""Navigation a textbook has (issue 28, item 4): every task in the page's contents, heading levels without jumps, a
contents on the pages whose sections a report writes, a way back to the top of a long page.

Each check also runs on a fixture page with the defect planted, where it must report it.
"""

from __future__ import annotations

import pytest
from pagecheck import strictly_replaced, typeset, untypeset
from test_built_book import ROOT, serve_pages
from test_phone import _open as open_page

from gyrolab.present.booktoc import toc_pages

#: Heading levels of the page's text (the article, not the theme's frame) that skip one: h1 → h3.
JUMPS_JS = r"""() => {
  const out = [];
  let last = 0;
  for (const h of document.querySelectorAll('article h1, article h2, article h3, article h4, article h5, article h6')) {
    const level = Number(h.tagName[1]);
    if (last && level > last + 1) out.push(`h${last} → h${level}: ${h.textContent.trim().slice(0, 60)}`);
    last = level;
  }
  return out;
}"""

#: The page's contents: the theme's (the secondary sidebar, nav.page-toc) and a report's own (nav.gl-page-contents),
#: as the entries' texts; and the entries whose target is not on the page.
CONTENTS_JS = r"""() => {
  const links = Array.from(document.querySelectorAll('nav.page-toc a, nav.gl-page-contents a'));
  const missing = links.filter(a => !document.getElementById(decodeURIComponent(a.hash.slice(1))));
  return {entries: links.map(a => a.textContent.trim()), missing: missing.map(a => a.hash)};
}"""


#: The captions of the page's tables, in order, as the reader sees them (those of a variant switch's panels too).
CAPTIONS_JS = r"""() => Array.from(document.querySelectorAll('article caption'))
  .map(c => c.textContent.replace(/[ \t\n]+/g, ' ').trim())"""

#: The pages whose tables are numbered (book/_ext/gyrolab_sphinx.py, table_prefix): each one's first part and how
#: many captioned tables it has (chapter 3's one table, in its prose, has no caption).
NUMBERED_TABLES = {
    "book/chapter1": ("1", 5),
    "book/chapter2": ("2", 6),
    "book/chapter3": ("3", 0),
    "book/chapter4": ("4", 4),
    "book/chapter5": ("5", 4),
    "book/appendix_planets": ("Д", 4),
}


def table_number_problems(captions: list[str], prefix: str) -> list[str]:
    """What is wrong with the numbers of a page's tables: each caption «Таблиця P.k. …», k = 1, 2, … in order."""
    return [
        f"table {k}: {caption[:50]!r} should start «Таблиця {prefix}.{k}. »"
        for k, caption in enumerate(captions, start=1)
        if not caption.startswith(f"Таблиця\u00a0{prefix}.{k}. ")
    ]


def _open(context, url):
    """The page at ``url``, loaded, not typeset (:func:`pagecheck.untypeset`): headings and links are read."""
    page = context.new_page()
    untypeset(page)
    page.goto(url, wait_until="load")
    return page


def seen(context, url: str, script: str):
    """What ``script`` (a function, in JavaScript) returns on the page at ``url``, once it has loaded."""
    page = _open(context, url)
    try:
        return page.evaluate(script)
    finally:
        page.close()


@pytest.mark.parametrize("page_name", [*toc_pages(ROOT)])
def test_heading_levels_do_not_jump(browser_context, book_url, page_name):
    assert seen(browser_context, f"{book_url}/{page_name}.html", JUMPS_JS) == []


def test_every_task_of_chapter_2_has_its_heading_in_the_page_contents(browser_context, book_url):
    contents = seen(browser_context, f"{book_url}/book/chapter2.html", CONTENTS_JS)
    assert contents["missing"] == []
    listed = " | ".join(contents["entries"])
    tasks = ["2.1–2.2", "2.3–2.4", "2.5–2.6", "2.7", *(f"2.{n}" for n in range(8, 17))]
    assert [t for t in tasks if f"Задач{'і' if '–' in t else 'а'} {t}" not in listed] == [], listed


@pytest.mark.parametrize("page_name", ["book/formula_sheet", "book/errata"])
def test_the_pages_a_report_writes_have_their_contents(browser_context, book_url, page_name):
    contents = seen(browser_context, f"{book_url}/{page_name}.html", CONTENTS_JS)
    assert len(contents["entries"]) >= 4 and contents["missing"] == [], contents


def test_a_long_page_leads_back_to_its_top(browser_context, book_url):
    page = _open(browser_context, f"{book_url}/book/chapter2.html")
    try:
        backs = page.locator("p.gl-to-top a")
        assert backs.count() >= 5
        backs.nth(2).click()
        # the chapter's title back in view, under the theme's header
        page.wait_for_function(
            "() => { const r = document.querySelector('article h1').getBoundingClientRect();"
            " return r.top >= 0 && r.top < 200; }"
        )
    finally:
        page.close()


FIXTURES = {
    "jump.html": '<html lang="uk"><head><meta charset="utf-8"></head><body><main><article><h1>Формули</h1>'
    "<h3>Закон прецесії</h3></article></main></body></html>",
    "dangling.html": '<html lang="uk"><head><meta charset="utf-8"></head><body><main><article><h1>Помилки</h1>'
    '<nav class="gl-page-contents"><a href="#nowhere">Розділ 1</a></nav></article></main></body></html>',
}


def test_the_checks_catch_a_jump_and_a_dangling_entry(browser_context, tmp_path_factory):
    for url in serve_pages(tmp_path_factory, "navigation", FIXTURES):
        assert seen(browser_context, f"{url}/jump.html", JUMPS_JS) == ["h1 → h3: Закон прецесії"]
        assert seen(browser_context, f"{url}/dangling.html", CONTENTS_JS)["missing"] == ["#nowhere"]


@pytest.mark.parametrize("page_name", sorted(NUMBERED_TABLES))
def test_the_books_tables_are_numbered_in_order(browser_context, book_url, page_name):
    """Issue 28, item 4: the book's own tables numbered as its figures are («Таблиця 2.3.»), in the page's order."""
    prefix, count = NUMBERED_TABLES[page_name]
    captions = seen(browser_context, f"{book_url}/{page_name}.html", CAPTIONS_JS)
    assert len(captions) == count and table_number_problems(captions, prefix) == [], captions


def test_every_chapter_and_the_appendix_are_checked_for_table_numbers():
    assert set(NUMBERED_TABLES) == {p for p in toc_pages(ROOT) if p.startswith(("book/chapter", "book/appendix"))}


def test_the_table_number_check_can_fail():
    captions = ["Таблиця\u00a02.1. Задача 2.8", "Таблиця\u00a02.3. Задача 2.9", "Задача 2.10", "Таблиця 2.4. Пробіл"]
    assert [p.split(":")[0] for p in table_number_problems(captions, "2")] == ["table 2", "table 3", "table 4"]


#: The first block the reader sees under the page's sticky header (its place among the page's blocks, its text),
#: and how far the page is scrolled.
AT_THE_TOP_JS = """() => {
  const blocks = [...document.querySelectorAll('main h2, main h3, main p, main li')];
  const k = blocks.findIndex(e => e.getBoundingClientRect().bottom > 60);
  return k < 0 ? null : [k, blocks[k].textContent.trim().slice(0, 60), scrollY];
}"""

#: Whether the block ``k`` (of :data:`AT_THE_TOP_JS`) is on the screen.
ON_SCREEN_JS = """(k) => {
  const r = [...document.querySelectorAll('main h2, main h3, main p, main li')][k].getBoundingClientRect();
  return r.bottom > 0 && r.top < innerHeight;
}"""


def _settled_top(page):
    """:data:`AT_THE_TOP_JS` once the page has stopped moving (sections laid out, figures loaded: on a busy machine
    this takes a while), read twice 300 ms apart."""
    last = None
    for _ in range(40):
        now = page.evaluate(AT_THE_TOP_JS)
        if now == last:
            return now[:2]
        last = now
        page.wait_for_timeout(300)
    raise AssertionError(f"the page is still moving: {last}")


def _reloaded_place(browser_context, url: str, planted: bool) -> tuple[str, bool]:
    """The block at the top of chapter 2 scrolled to 60 % of its height, and whether it is on the screen after a
    reload."""
    # planted: the script without its keeping of the place
    rewrite = (
        (
            lambda js: strictly_replaced(
                js, "placeKeeping(window.MathJax && MathJax.startup && MathJax.startup.promise);", ""
            )
        )
        if planted
        else None
    )
    page = open_page(browser_context, url, script_rewrite=rewrite, formulas=True)
    try:
        for _ in range(2):  # the sections passed are laid out on the way, and the page's height changes with them
            page.evaluate("() => window.scrollTo(0, document.documentElement.scrollHeight * 0.6)")
            page.wait_for_timeout(500)
        k, text = _settled_top(page)
        page.reload(wait_until="load")
        typeset(page)
        _settled_top(page)
        return text, page.evaluate(ON_SCREEN_JS, k)
    finally:
        page.close()


def test_a_reload_brings_the_reader_back_to_the_same_place(browser_context, book_url):
    """The sections below the screen are laid out as the reader reaches them (gyrolab.css), so the height above a
    place is an estimate after a reload, and the browser's own restoring of the scroll offset landed chapter 2 pages
    away. gyrolab.js keeps the place as the block at the window's top and returns to it: that block is on the screen
    again. Planted: without that, it is not."""
    url = f"{book_url}/book/chapter2.html"
    text, shown = _reloaded_place(browser_context, url, planted=False)
    assert shown, text
    text, shown = _reloaded_place(browser_context, url, planted=True)
    assert not shown, text
