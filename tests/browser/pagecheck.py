"""What a reader's browser sees on a page of the built book, as data that tests can judge.

Used by tests/browser/test_built_book.py on every page of _toc.yml, and on fixture pages that
prove each check catches what it should.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlparse

#: Chromium flags for this closed network (see the machine notes): no background traffic, no sandbox as root.
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

#: The reader's desktop window: what a new browser context for the book's pages is given (conftest.browser_context,
#: :class:`Visit`); the animations do not play by themselves while a page is measured and photographed.
DESKTOP = {"viewport": {"width": 1280, "height": 900}, "locale": "uk-UA", "reduced_motion": "reduce"}

#: MathJax's script, wherever a page asks for it.
MATHJAX = re.compile(r".*/_static/mathjax/.*")


def untypeset(target) -> None:
    """Answer MathJax's script with an empty one on ``target`` (a page or a context): the page's formulas stay TeX.

    For the checks whose subject is not a formula -- a switch, a swipe, a heading, a sentence, a control's size:
    typesetting is most of a visit's time on these machines (chapter 2: the 444 formulas it shows, of 1 359, take
    about 4 of the 5 s), and the book's script works without MathJax (gyrolab.js asks whether it is there).  What
    reads formulas (test_built_book's rendering, the phone's fit and wide tables, axe-core, the interface, the page
    weight) loads the page as a reader gets it."""
    target.route(
        MATHJAX,
        lambda route: route.fulfill(
            status=200, content_type="text/javascript", body="/* this check reads no formula */"
        ),
    )


def strictly_replaced(text: str, old: str, new: str) -> str:
    """``text`` with ``old`` replaced by ``new`` -- a planted defect: an error if ``old`` is not there (the code it
    plants into has changed, and the planted check would pass for nothing)."""
    if old not in text:
        raise AssertionError(f"nothing to plant into: {old!r} is not in the script")
    return text.replace(old, new)


def typeset(page) -> None:
    """Wait until MathJax has typeset the loaded ``page`` (at once where the page has no MathJax)."""
    page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise : null")


#: A variant a switch hides (gyrolab/present/switch.py); its formulas are typeset when it is first shown.
HIDDEN_VARIANT = "div.gl-switch div.gl-variant:not(.gl-variant-shown)"

#: TeX that MathJax should have replaced: any of these left in the visible text is a raw formula.
RAW_TEX = re.compile(r"\$\$|\\frac|\\begin\{|\\left\(|\\mathbf\{|\\omega|\\cdot")

#: Formulas, tables, figures, code, the animations' canvases and the switches' selects that stick out of the window
#: or are cut by an ancestor with ``overflow: hidden`` or ``content-visibility: auto`` (the book's sections contain
#: their painting) -- unless a scrolling ancestor that fits the window holds it (the reader can scroll there); a
#: scrolling box wider than the window is judged in turn by its own ancestors.
CLIPPED_JS = r"""() => {
  const vw = window.innerWidth, out = [];
  const main = document.querySelector('main') || document.body;
  for (const e of main.querySelectorAll('mjx-container, table, img, pre, canvas, select')) {
    let r = e.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) continue;
    let a = e.parentElement, scrolls = false, cutBy = null;
    while (a && a !== document.documentElement) {
      const s = getComputedStyle(a), ar = a.getBoundingClientRect();
      if (s.overflowX === 'auto' || s.overflowX === 'scroll') {
        // A box that scrolls shows all of its content -- if the box itself can be seen: judge the box next.
        if (ar.right <= vw + 1) { scrolls = true; break; }
        r = ar;
      } else if ((s.overflowX === 'hidden' || s.overflowX === 'clip' || s.contentVisibility === 'auto')
                 && r.right > ar.right + 1) {  // (content-visibility contains the section's painting: a clip)
        cutBy = a.tagName.toLowerCase() + '.' + a.className; break;
      }
      a = a.parentElement;
    }
    if (!scrolls && (cutBy || r.right > vw + 1))
      out.push(e.tagName.toLowerCase() + ' cut by ' + (cutBy || 'the window') + ': '
               + (e.textContent || e.getAttribute('src') || '').slice(0, 50));
  }
  return out;
}"""


@dataclass
class PageReport:
    url: str
    console_errors: list = field(default_factory=list)
    external_requests: list = field(default_factory=list)
    raw_tex: list = field(default_factory=list)
    tex_errors: list = field(default_factory=list)
    untypeset: list = field(default_factory=list)
    deferred_math: int = 0
    broken_images: list = field(default_factory=list)
    clipped: list = field(default_factory=list)
    images: int = 0
    tables: int = 0
    math: int = 0
    lang: str = ""
    width: int = 0
    text: str = ""
    page_text: str = ""

    def problems(self) -> list[str]:
        out = []
        if self.console_errors:
            out.append(f"console errors: {self.console_errors}")
        if self.external_requests:
            out.append(f"requests leaving localhost: {self.external_requests}")
        if self.raw_tex:
            out.append(f"raw TeX in the page text: {self.raw_tex[:5]}")
        if self.untypeset:
            out.append(f"{len(self.untypeset)} shown formulas not typeset: {self.untypeset[:3]}")
        if self.tex_errors:
            out.append(f"{len(self.tex_errors)} formulas of hidden variants MathJax cannot read: {self.tex_errors[:3]}")
        if self.broken_images:
            out.append(f"missing or empty images: {self.broken_images}")
        if self.clipped:
            out.append(f"{len(self.clipped)} elements cut off at {self.width} px: {self.clipped[:3]}")
        if self.lang != "uk":
            out.append(f'<html lang="{self.lang}">, expected "uk"')
        return out


def _is_local(url: str) -> bool:
    parsed = urlparse(url)
    return parsed.scheme in ("data", "blob", "about") or parsed.hostname in ("127.0.0.1", "localhost", "::1")


def watch(page, report: PageReport) -> None:
    """Record on ``report`` what ``page`` logs as an error, and every request to a host other than localhost --
    aborted before it leaves.  Set before the page is loaded."""

    def route(r):
        if _is_local(r.request.url):
            r.continue_()
        else:
            report.external_requests.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.on("console", lambda m: report.console_errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: report.console_errors.append(str(e)))


#: The book's sections are laid out as the reader reaches them (book/_static/gyrolab.css, content-visibility: auto), and
#: the browser's innerText leaves out the text of a section it has not laid out yet: a check that reads the text of a
#: whole page has every section laid out first, as it is for a reader who has scrolled through the page.
LAY_OUT_ALL_CSS = "article.bd-article section section { content-visibility: visible !important; }"


def lay_out_all(page) -> None:
    """Have the browser lay out every section of the loaded ``page`` (:data:`LAY_OUT_ALL_CSS`)."""
    page.add_style_tag(content=LAY_OUT_ALL_CSS)


def read_page(page, report: PageReport, screenshot: str | None = None, hidden_figures: bool = True) -> PageReport:
    """Fill ``report`` with what the reader gets on the loaded ``page``, once MathJax has finished.

    With ``hidden_figures``, the figures of the variants a switch hides (loaded lazily, when chosen) are loaded too
    and checked like the others."""
    page.evaluate(
        """async (hidden) => {
            if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
            // the hidden variants' figures load only when chosen (loading="lazy"): load them all, so that every
            // one is checked as an image that is really there -- or leave them out of the check
            if (hidden) document.querySelectorAll('img[loading="lazy"]').forEach(i => { i.loading = 'eager'; });
            const checked = [...document.images].filter(i => hidden || i.loading !== 'lazy');
            await Promise.all(checked.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
        }""",
        hidden_figures,
    )
    report.lang = page.evaluate("document.documentElement.lang")
    # A hidden variant's formulas are typeset when the variant is first shown (book/_static/gyrolab.js): here they
    # are still TeX. Each is read by MathJax's TeX input (no layout, so cheap), and an error is a problem as a
    # wrongly typeset formula is; the text around them is checked with the rest.
    deferred = page.evaluate(
        r"""(hiddenVariant) => {
            const math = [...document.querySelectorAll('.math')].filter(m => !m.querySelector('mjx-container'));
            const hidden = math.filter(m => m.closest(hiddenVariant)), errors = [];
            if (hidden.length && window.MathJax && MathJax.tex2mml) for (const m of hidden) {
                const tex = m.textContent.trim(), display = !tex.startsWith('\\(');
                const body = tex.replace(/^(\\\(|\\\[|\$\$)/, '').replace(/(\\\)|\\\]|\$\$)$/, '');
                // a TeX error is an <merror>; an undefined command (MathJax's noundefined) is shown in red
                if (/<merror|mathcolor="red"/.test(MathJax.tex2mml(body, {display}))) errors.push(tex.slice(0, 80));
            }
            const started = !!(window.MathJax && MathJax.startup && MathJax.startup.promise);
            const shown = started ? math.filter(m => !m.closest(hiddenVariant)) : [];
            return [hidden.length, errors, shown.map(m => m.textContent.trim().slice(0, 80))];
        }""",
        HIDDEN_VARIANT,
    )
    report.deferred_math, report.tex_errors, report.untypeset = deferred
    report.clipped = page.evaluate(CLIPPED_JS)  # as the reader gets it: each section's painting contained
    lay_out_all(page)
    report.text = page.evaluate(
        """(hiddenVariant) => { const main = (document.querySelector('main') || document.body).cloneNode(true);
                   main.querySelectorAll('div.cell_input, code, script, style, mjx-container, .MathJax')
                       .forEach(e => e.remove());
                   // the formulas of hidden variants, not typeset yet: read above
                   main.querySelectorAll(hiddenVariant + ' .math').forEach(e => e.remove());
                   // code shown in prose is code; a cell's printed output is what the reader reads
                   main.querySelectorAll('pre').forEach(e => { if (!e.closest('div.cell_output')) e.remove(); });
                   return main.innerText; }""",
        HIDDEN_VARIANT,
    )
    report.raw_tex = RAW_TEX.findall(report.text)
    report.page_text = page.evaluate("document.body.innerText")
    report.broken_images = page.evaluate(
        "hidden => [...document.images].filter(i => hidden || i.loading !== 'lazy')"
        ".filter(i => !i.complete || i.naturalWidth === 0).map(i => i.src)",
        hidden_figures,
    )
    report.images = page.evaluate("document.images.length")
    report.tables = page.evaluate("document.querySelectorAll('main table').length")
    report.math = page.evaluate("document.querySelectorAll('mjx-container').length")
    report.width = page.evaluate("window.innerWidth")
    if screenshot:
        page.screenshot(path=screenshot, full_page=True)
    return report


def inspect(
    context, url: str, screenshot: str | None = None, timeout_ms: int = 20000, hidden_figures: bool = True
) -> PageReport:
    """Load ``url`` in a new page of ``context``, let MathJax finish, and report what the reader gets (:func:`watch`,
    :func:`read_page`)."""
    report = PageReport(url)
    page = context.new_page()
    watch(page, report)
    page.goto(url, wait_until="load", timeout=timeout_ms)
    read_page(page, report, screenshot, hidden_figures)
    page.close()
    return report


class Visit:
    """A page of the built book as a reader first meets it at the desktop width: a new browser context (nothing in
    its cache), the page loaded, typeset and quiet on the network, what it logged and asked of other hosts recorded
    from the start (:func:`watch`), and the bytes it transferred on the way (:attr:`weight`, as
    :func:`page_weight`).  The page stays open for the checks that only read it; one that changes it (a choice, a
    planted defect) opens its own."""

    def __init__(self, browser, url: str, timeout_ms: int = 60000):
        self.url = url
        self.report = PageReport(url)
        self.context = browser.new_context(**DESKTOP)
        self.context.set_default_navigation_timeout(timeout_ms)
        self.page = self.context.new_page()
        watch(self.page, self.report)
        self.weight = page_weight(self.page, url, timeout_ms)
        self._read = False

    def read(self, screenshot: str | None = None) -> PageReport:
        """The page's :class:`PageReport` (:func:`read_page`, the hidden variants' figures loaded too), read once."""
        if not self._read:
            read_page(self.page, self.report, screenshot)
            self._read = True
        return self.report

    def close(self) -> None:
        self.context.close()


# --- the interface in Ukrainian (issue 23, item 3) -----------------------------------------------------------------
#: Latin-letter words the interface may show: file formats on the download buttons, keys as printed on a keyboard
#: (the search's shortcut, the animation players' tooltips), the names of programs (the contents list the headings,
#: «Як працювати в JupyterLab»).
INTERFACE_ALLOWED = frozenset({"ipynb", "md", "pdf", "Ctrl", "K", "Home", "End", "JavaScript", "JupyterLab", "gyrolab"})

#: Every string of a page's interface: the text of everything outside the article (hidden parts too: menus, dialogs,
#: the back-to-top button, what <noscript> would show), and everywhere -- the article included -- the attributes a
#: reader meets as text (title, aria-label, placeholder, a tooltip's data attributes) and the titles of SVG icons.
#: The article's own prose is read by tests/audit, and so are the lines of other pages that the search page quotes;
#: formulas (a heading's, in the contents) are not words.
INTERFACE_JS = r"""() => {
  const out = [];
  const article = document.querySelector('article.bd-article');
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  let n;
  while ((n = walker.nextNode())) {
    const p = n.parentElement;
    // the article, and the contents' links that repeat its headings (tests/audit reads those as the page's text)
    if (!p || (article && article.contains(n))
        || p.closest('script, style, mjx-container, #search-results ul.search, .toc-entry a, nav.bd-links a')) continue;
    let t = n.textContent;
    if (p.closest('noscript')) t = new DOMParser().parseFromString(t, 'text/html').body.textContent;
    if (t.trim()) out.push(t.trim());
  }
  for (const e of document.querySelectorAll(
      '[title], [aria-label], [placeholder], [data-bs-title], [data-tooltip], [aria-description]'))
    for (const a of ['title', 'aria-label', 'placeholder', 'data-bs-title', 'data-tooltip', 'aria-description']) {
      const v = e.getAttribute(a);
      if (v && v.trim()) out.push(v.trim());
    }
  for (const t of document.querySelectorAll('svg title')) if (t.textContent.trim()) out.push(t.textContent.trim());
  out.push(document.title);
  return [...new Set(out)];
}"""

_LATIN_WORD = re.compile(r"[A-Za-z]+")


def english_words(strings, allowed=INTERFACE_ALLOWED) -> list[str]:
    """The strings among ``strings`` that hold a Latin-letter word not in ``allowed``.

    >>> english_words(["Угору", "Back to top", "Ctrl + K", ".ipynb"])
    ['Back to top']
    """
    return [s for s in strings if any(w not in allowed for w in _LATIN_WORD.findall(s))]


def interface_english(page) -> list[str]:
    """The interface strings of a loaded ``page`` that are not Ukrainian."""
    return english_words(page.evaluate(INTERFACE_JS))


def run_search(page, book_url: str, query: str) -> str:
    """Search the built book for ``query`` on its search page, wait until every result's lines are shown, and return
    the page's summary («Пошук завершено. …» or «Нічого не знайдено. …»)."""
    page.goto(f"{book_url}/search.html?q={query}")
    page.wait_for_function(
        """() => { const s = document.querySelector('#search-results .search-summary');
                                      return s && /завершено|Нічого/.test(s.textContent); }""",
        timeout=30000,
    )
    # each result's lines are fetched from its page after the list is shown
    page.wait_for_function(
        """() => [...document.querySelectorAll('#search-results ul.search > li')]
                                      .every(li => li.querySelector('p.context'))""",
        timeout=30000,
    )
    return page.locator("#search-results .search-summary").inner_text()


# --- the page says only what it has (issue 23, item 4) ----------------------------------------------------------
#: What a sentence about an interface the medium lacks says: sliders, keys, a mouse; running a cell.
INTERACTION = re.compile(
    r"повзун\w*|клавіш\w*|\bмиш(?:а|і|у|ею|кою|ці)\b|виконання клітинки|запустіть клітинку", re.IGNORECASE
)


def interaction_sentences(text: str) -> list[str]:
    """The sentences of ``text`` that speak of sliders, keys, the mouse or running a cell.

    >>> interaction_sentences("Рис. 2.8. Кути. Змінюйте повзунками швидкість. Клавіші: пробіл — пауза.")
    ['Змінюйте повзунками швидкість.', 'Клавіші: пробіл — пауза.']
    """
    sentences = re.split(r"(?<=[.!?])\s+", " ".join(text.split()))
    return [s for s in sentences if INTERACTION.search(s)]


# --- weight (issue 23, item 4 of «Must hold») ------------------------------------------------------------------------
#: What a page must not carry: the widgets' saved state (nothing reads it: the book loads no widget manager) and
#: sphinx-thebe's configuration (the book has no live code).
DEAD_WEIGHT = ("application/vnd.jupyter.widget-state+json", "text/x-thebe-config", "THEBE_JS_URL")


def dead_weight(html_text: str) -> list[str]:
    """Which of :data:`DEAD_WEIGHT` a page's HTML holds.

    >>> dead_weight('<script type="application/vnd.jupyter.widget-state+json">{}</script>')
    ['application/vnd.jupyter.widget-state+json']
    """
    return [marker for marker in DEAD_WEIGHT if marker in html_text]


#: The mark book/_static/gyrolab.js sets on the page's clock when the formulas of its first view are typeset (those
#: of the sections the browser has laid out; the rest follow, a section at a time, before MathJax.startup.promise).
FIRST_VIEW_MARK = "gyrolab: first view typeset"


def page_weight(page, url: str, timeout_ms: int = 60000) -> dict:
    """What loading ``url`` in ``page`` transfers, until the load event, MathJax's typesetting and a quiet network:
    the page's own HTML bytes, all bytes (every response body, the HTML included), the number of responses and the
    URLs (served by the test's own uncompressed server, so bytes are the files' sizes); and when MathJax was done
    (seconds since the navigation began, as the page's clock says: reported, never a test's limit -- these machines
    are noisy), with the formulas it typeset by then out of the page's all."""
    sizes = {}

    def done(response):
        try:
            sizes[response.url] = len(response.body())
        except Exception as exc:  # a redirect or an aborted response has no body: counted as nothing, named
            sizes[response.url] = 0
            sizes.setdefault("errors", []).append(f"{response.url}: {exc}")

    page.on("response", done)
    page.goto(url, wait_until="load", timeout=timeout_ms)
    typeset(page)
    # when the reader has the page ready (its clock: since the navigation began), and how many formulas it typeset;
    # when its first view was (what the browser had laid out: book/_static/gyrolab.js, FIRST_VIEW_MARK)
    ready = page.evaluate(
        "() => [performance.now(), document.querySelectorAll('mjx-container').length,"
        " document.querySelectorAll('.math').length,"
        f" (performance.getEntriesByName('{FIRST_VIEW_MARK}')[0] || {{startTime: null}}).startTime]"
    )
    page.wait_for_load_state("networkidle", timeout=timeout_ms)
    page.remove_listener("response", done)
    errors = sizes.pop("errors", [])
    if errors:
        raise RuntimeError(f"{url}: responses without a body: {errors}")
    return {
        "html": sizes.get(url, 0),
        "total": sum(sizes.values()),
        "responses": len(sizes),
        "urls": sorted(sizes),
        "ready_s": ready[0] / 1000,
        "first_view_s": None if ready[3] is None else ready[3] / 1000,
        "typeset": ready[1],
        "formulas": ready[2],
    }


#: axe-core's rules, as the npm registry gives them (pinned in tests/browser/package-lock.json; ``make browser-deps``).
AXE = Path(__file__).resolve().parent / "node_modules" / "axe-core" / "axe.min.js"
#: The rule sets of WCAG 2.1 levels A and AA (axe-core's tags).
WCAG_21_AA = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]


#: The theme's «Угору» button as a reader going back up meets it: the page scrolled down, and the button shown as
#: pydata-sphinx-theme's scroll handler shows it (``style.display = "block"`` on a scroll upwards below the header;
#: the next scroll event that is not upwards hides it again, so a test sets it itself).  Returns whether it is shown
#: after the book's own rules, its box, and how far the page is scrolled.
SHOW_BACK_TO_TOP_JS = """async () => {
  window.scrollTo(0, 2600);
  await new Promise(r => requestAnimationFrame(() => setTimeout(r, 50)));
  const b = document.getElementById('pst-back-to-top');
  b.style.display = 'block';
  const r = b.getBoundingClientRect();
  const shown = getComputedStyle(b).display !== 'none';
  return {shown, box: [r.left, r.top, r.width, r.height], scrollY: window.scrollY};
}"""


def axe_violations(page, include: list[str] | None = None, impacts=("serious", "critical")) -> list[str]:
    """axe-core's WCAG 2.1 A/AA violations of ``impacts`` on the page as it is now (or within the ``include``
    selectors), one line per rule: its id, impact, the number of elements and the first few of them.

    Raises FileNotFoundError if axe-core is not installed (``make browser-deps``)."""
    if not AXE.is_file():
        raise FileNotFoundError(f"no axe-core at {AXE}: run make browser-deps (npm ci --prefix tests/browser)")
    if not page.evaluate("() => !!window.axe"):
        page.add_script_tag(content=AXE.read_text(encoding="utf-8"))
    result = page.evaluate(
        """async ([include, tags]) => await axe.run(include ? {include: include.map(s => [s])} : document,
               {runOnly: {type: 'tag', values: tags}, resultTypes: ['violations']})""",
        [include, WCAG_21_AA],
    )
    lines = []
    for v in result["violations"]:
        if v["impact"] in impacts:
            where = "; ".join(" ".join(map(str, n["target"])) for n in v["nodes"][:3])
            lines.append(f"{v['id']} ({v['impact']}, {len(v['nodes'])} elements): {where}")
    return lines
