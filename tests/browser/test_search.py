"""Search that understands Ukrainian (issue 23, item 3): one stemmer in the index and in the browser, and result
lines without TeX.

The index is built with snowballstemmer's Ukrainian stemmer (book/_ext/gyrolab_search.py); the search page stems
what the reader types with the same stemmer translated to JavaScript at build time.  The tests: the forms of one
word find the same pages; the browser's stemmer gives Python's stem for every word of the book (and a planted slip
in the translation is caught); the lines quoted under each result hold no TeX.
Run after `jupyter-book build`: python -m pytest tests/browser --built-book _build/html
"""

from __future__ import annotations

import html
import inspect
import pathlib
import re
import sys

import pytest
from pagecheck import run_search

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import gyrolab_search  # noqa: E402  (the book's own Sphinx extension, not a package)

#: TeX a reader should never see in a result's lines: a control word or \( \[, or a dollar sign.
TEX = re.compile(r"\\[A-Za-z(\[{]|\$")


@pytest.fixture(scope="module")
def search_page(browser_context, book_url):
    page = browser_context.new_page()
    yield page
    page.close()


def _results(page, book_url, query):
    """(the pages found, the lines quoted under them) for ``query``."""
    run_search(page, book_url, query)
    found = page.eval_on_selector_all("#search-results ul.search > li > a", "as => as.map(a => a.getAttribute('href'))")
    lines = page.eval_on_selector_all("#search-results ul.search p.context", "ps => ps.map(p => p.textContent)")
    return sorted(set(f.split("#")[0] for f in found)), lines


def test_the_forms_of_a_word_find_the_same_pages(search_page, book_url):
    pages = {q: _results(search_page, book_url, q)[0] for q in ("гіроскоп", "гіроскопа", "гіроскопів", "гіроскопом")}
    assert len(pages["гіроскоп"]) >= 5, pages
    assert all(found == pages["гіроскоп"] for found in pages.values()), pages


def test_result_lines_hold_no_tex(search_page, book_url):
    """The lines under each result are the page's text with its formulas left out, not their TeX source (the pages'
    HTML does hold TeX, which MathJax typesets in the browser: the next test)."""
    for query in ("кінетичний момент", "прецесія", "нутація"):
        found, lines = _results(search_page, book_url, query)
        assert found and lines, query
        assert [line for line in lines if TEX.search(line)] == [], query
        assert [line for line in lines if "Показати результат" in line or ".ipynb" in line] == [], query


def test_pages_hold_tex_for_the_check_to_catch(search_page, book_url):
    """Sphinx's own way of reading a page's text (the search page's Search.htmlToText before gyrolab.js wraps it)
    keeps the TeX: the wrapper is what removes it."""
    _results(search_page, book_url, "прецесія")
    source = search_page.evaluate("""async () => (await fetch('book/chapter2.html')).text()""")
    raw = search_page.evaluate(
        """html => { const d = new DOMParser().parseFromString(html, 'text/html');
                                            return d.querySelector('[role="main"]').textContent; }""",
        source,
    )
    assert TEX.search(raw)
    cleaned = search_page.evaluate("html => Search.htmlToText(html)", source)
    assert not TEX.search(cleaned) and "прецес" in cleaned


def _book_words() -> list[str]:
    """Every Cyrillic word of the built pages' text, lower-cased."""
    words = set()
    for page in sorted((ROOT / "_build" / "html" / "book").glob("*.html")):
        text = html.unescape(re.sub(r"<[^>]+>", " ", page.read_text(encoding="utf-8")))
        words.update(w.lower() for w in re.findall(r"\w+", text) if re.search("[а-яіїєґ]", w.lower()))
    return sorted(words)


def _stem_in_browser(page, js: str | None, words: list[str]) -> list[str]:
    if js is not None:  # a stemmer of our own making, in a blank page
        page.set_content("<html><body></body></html>")
        page.add_script_tag(content=js)
    return page.evaluate("words => { const s = new Stemmer(); return words.map(w => s.stemWord(w)); }", words)


@pytest.fixture(scope="module")
def words(book_url):
    found = _book_words()
    assert len(found) > 1000, len(found)
    return found


def test_the_browser_stems_every_word_as_the_index_does(search_page, book_url, words):
    """The search page's Stemmer (language_data.js) and snowballstemmer's Ukrainian stemmer agree on every word."""
    _results(search_page, book_url, "гіроскоп")
    python = gyrolab_search.ukrainian_stemmer.UkrainianStemmer()
    expected = [python.stemWord(w) for w in words]
    assert sum(e != w for e, w in zip(expected, words)) > len(words) // 3  # the stemmer does change words
    browser = _stem_in_browser(search_page, None, words)
    assert [(w, e, b) for w, e, b in zip(words, expected, browser) if e != b] == []


def test_a_slip_in_the_translation_is_caught(search_page, words):
    """The comparison above fails for a stemmer translated from a slightly wrong source: one ending fewer."""
    source = inspect.getsource(gyrolab_search.ukrainian_stemmer)
    planted = source.replace('Among("ів", ', 'Among("ЖЖ", ', 1)
    assert planted != source
    js = gyrolab_search.RUNTIME_JS.read_text(encoding="utf-8") + gyrolab_search.python_to_js(
        planted, "UkrainianStemmer"
    )
    python = gyrolab_search.ukrainian_stemmer.UkrainianStemmer()
    browser = _stem_in_browser(search_page, js, words)
    assert any(python.stemWord(w) != b for w, b in zip(words, browser))


def test_the_translator_refuses_what_it_does_not_know():
    with pytest.raises(gyrolab_search.TranslationError):
        gyrolab_search.python_to_js("class S:\n    def _stem(self):\n        print(self)\n", "S")
    with pytest.raises(gyrolab_search.TranslationError):
        gyrolab_search.python_to_js("class S:\n    def _stem(self):\n        raise lab0()\n", "S")
