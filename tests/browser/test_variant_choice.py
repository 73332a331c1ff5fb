"""The chosen variant follows the reader (issue 28, item 3): switches over the same set of variants move together, the
choice survives a reload and travels in a link, and every option of a switch reads differently.  The pages are not
typeset (MathJax answered with an empty script, :func:`pagecheck.untypeset`): these checks read switches, not formulas.

Each check is run once on the built book and once on the book with a planted defect (the page or its script rewritten
on its way to the browser, ``page.route``), where it must fail.
"""

from __future__ import annotations

import re

import pytest
from pagecheck import untypeset
from test_navigation import seen

#: A switch's shown variant: the select's value and the text of the one container displayed.
SHOWN_JS = r"""task => Array.from(document.querySelectorAll(`select.gl-switch-select[data-task="${task}"]`))
  .map(select => {
    const shown = Array.from(select.closest('.gl-switch').children)
      .filter(el => el.classList.contains('gl-variant') && el.offsetParent !== null);
    return {value: select.value, shown: shown.length, text: shown.length === 1 ? shown[0].innerText.slice(0, 80) : ''};
  })"""

#: The options of every select on the page that read alike, and those that are a bare number beside others.
ALIKE_JS = r"""() => {
  const out = [];
  for (const select of document.querySelectorAll('select.gl-switch-select, select.gl-my-variant-select')) {
    const texts = Array.from(select.options).map(o => o.text.trim());
    const twice = texts.filter((t, i) => texts.indexOf(t) !== i);
    if (twice.length) out.push(`${select.dataset.task}: ${twice.join(' | ')} twice`);
    const bare = texts.filter(t => /^\d+$/.test(t));
    if (texts.length > 1 && bare.length) out.push(`${select.dataset.task}: bare numbers ${bare.join(', ')}`);
    const digits = texts.filter(t => /[A-Za-zα-ωΑ-Ω]\d/.test(t));  // ζ1 where ζ₁ is meant
    if (digits.length) out.push(`${select.dataset.task}: subscripts as digits ${digits.join(' | ')}`);
  }
  return out;
}"""


def _open(context, url, rewrite=None, script_rewrite=None):
    """A page of the built book, with ``rewrite(html)`` applied to the page and ``script_rewrite(js)`` to
    gyrolab.js on their way (a planted defect); not typeset (:func:`pagecheck.untypeset`: a switch is no formula)."""
    page = context.new_page()
    untypeset(page)
    if rewrite:
        page.route(
            re.compile(r".*/book/chapter\d\.html(\?.*)?$"),
            lambda route: route.fulfill(response=route.fetch(), body=rewrite(route.fetch().text())),
        )
    if script_rewrite:
        page.route(
            re.compile(r".*/_static/gyrolab\.js(\?.*)?$"),
            lambda route: route.fulfill(response=route.fetch(), body=script_rewrite(route.fetch().text())),
        )
    page.goto(url, wait_until="load")
    return page


def _shown(page, task):
    return page.evaluate(SHOWN_JS, task)


def _pick(page, task, starts):
    select = page.locator(f'select.gl-switch-select[data-task="{task}"]').first
    option = next(o for o in select.locator("option").all_text_contents() if o.startswith(starts))
    select.select_option(label=option)
    return option


def _follows(context, url, **planted):
    """What goes wrong when the reader picks variant 5 in task 2.1 (an empty list: nothing)."""
    page = _open(context, url, **planted)
    try:
        _pick(page, "2.1", "5 (")
        problems = []
        for task in ("2.1", "2.2"):
            shown = _shown(page, task)
            if not shown or any(s["value"] != "5" or s["shown"] != 1 for s in shown):
                problems.append(f"{task} shows {shown}")
        mine = page.locator("select.gl-my-variant-select").first
        if not mine.count() or mine.input_value() != "5":
            problems.append("the page's «Мій варіант» does not follow")
        if any(s["value"] != "1" for s in _shown(page, "2.3")):  # another set of variants: left alone
            problems.append(f"2.3 moved too: {_shown(page, '2.3')}")
        return problems
    finally:
        page.close()


def test_choosing_in_one_task_moves_every_switch_over_the_same_variants(chromium, book_url):
    context = chromium.new_context(viewport={"width": 1280, "height": 900}, reduced_motion="reduce")
    try:
        assert _follows(context, f"{book_url}/book/chapter2.html") == []
        # planted: task 2.2's switches no longer say they offer the same variants as 2.1's
        planted = _follows(
            context,
            f"{book_url}/book/chapter2.html",
            rewrite=lambda html: re.sub(r'(data-task="2\.2" data-set=")[^"]+', r"\1set-planted", html),
        )
        assert any(p.startswith("2.2 shows") for p in planted), planted
    finally:
        context.close()


def test_the_page_level_my_variant_control_moves_the_tasks_that_share_it(chromium, book_url):
    context = chromium.new_context(viewport={"width": 390, "height": 844}, is_mobile=True, reduced_motion="reduce")
    page = _open(context, f"{book_url}/book/chapter2.html")
    try:
        box = page.locator("div.gl-my-variant")
        labels = box.locator("label").all_inner_texts()
        assert [label.split(":")[0] for label in labels] == ["Задачі 2.1, 2.2", "Задачі 2.3, 2.4", "Задачі 2.5, 2.6"]
        # near the top: in the first screen, under the title
        assert box.bounding_box()["y"] < 844, box.bounding_box()
        box.locator("select").first.select_option(value="7")
        assert {s["value"] for t in ("2.1", "2.2") for s in _shown(page, t)} == {"7"}
        assert box.locator("select").first.bounding_box()["height"] >= 44  # a finger's target
    finally:
        page.close()
        context.close()


def _kept(chromium, url, **planted):
    """The reader picks variant 4 in 2.1; what the reloaded page, a new visit without the address's choice (the
    browser's storage) and a shared link in another browser show for 2.2."""
    context = chromium.new_context(viewport={"width": 1280, "height": 900}, reduced_motion="reduce")
    other = chromium.new_context(viewport={"width": 1280, "height": 900}, reduced_motion="reduce")
    try:
        page = _open(context, url, **planted)
        _pick(page, "2.1", "4 (")
        link = page.url
        page.close()
        seen = {}
        page = _open(context, link, **planted)
        seen["reload"] = _shown(page, "2.2")[0]["value"]
        page.close()
        page = _open(context, url, **planted)
        seen["storage"] = _shown(page, "2.2")[0]["value"]
        page.close()
        page = _open(other, link, **planted)
        seen["link"] = _shown(page, "2.2")[0]["value"]
        page.close()
        return link, seen
    finally:
        context.close()
        other.close()


def test_the_choice_survives_a_reload_and_a_shared_link_opens_on_it(chromium, book_url):
    url = f"{book_url}/book/chapter2.html"
    link, seen = _kept(chromium, url)
    assert link.endswith("?2.1=4"), link
    assert seen == {"reload": "4", "storage": "4", "link": "4"}, seen
    # planted: the script forgets to read the address and the storage
    _, forgetful = _kept(
        chromium,
        url,
        script_rewrite=lambda js: js.replace("address.get(task)", "null").replace(
            "localStorage.getItem(STORE + set)", "null"
        ),
    )
    assert forgetful == {"reload": "1", "storage": "1", "link": "1"}, forgetful


def test_a_link_to_another_chapter_opens_on_its_own_default(chromium, book_url):
    """An address naming a variant no switch offers is ignored (the page's default stands)."""
    context = chromium.new_context(viewport={"width": 1280, "height": 900}, reduced_motion="reduce")
    page = _open(context, f"{book_url}/book/chapter2.html?2.1=99")
    try:
        assert {s["value"] for s in _shown(page, "2.2")} == {"1"}
    finally:
        page.close()
        context.close()


@pytest.mark.parametrize("chapter", ["chapter1", "chapter2", "chapter3", "chapter4"])
def test_every_option_of_a_switch_reads_differently(browser_context, book_url, chapter):
    assert seen(browser_context, f"{book_url}/book/{chapter}.html", ALIKE_JS) == []


def test_options_that_read_alike_are_caught(browser_context, book_url):
    """Planted: 2.10's option 6 named as its option 2 was before («Місяць, 90°»), and 2.8's as bare numbers."""

    def plant(html):
        html = re.sub(r'(<option value="6"[^>]*>)6 \(Місяць, 90°[^<]*', r"\g<1>2 (Місяць, 90°)", html)
        html = re.sub(r'(data-task="2\.8".*?<option value="6"[^>]*>)[^<]*', r"\g<1>6", html, count=1, flags=re.S)
        return html.replace("2 (Місяць, 90°; H = 1\xa0Н·м·с)", "2 (Місяць, 90°)")

    page = _open(browser_context, f"{book_url}/book/chapter2.html", rewrite=plant)
    try:
        found = page.evaluate(ALIKE_JS)
    finally:
        page.close()
    assert any(p.startswith("2.10:") and "twice" in p for p in found), found
    assert any(p.startswith("2.8: bare numbers 6") for p in found), found
