"""book/_ext/gyrolab_sphinx.py's _page_scripts: what each page of the built book loads (issue 28 item 5)."""

from __future__ import annotations

import pathlib
import sys

from sphinx.builders.html._assets import _CascadingStyleSheet, _JavaScript

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import gyrolab_sphinx  # noqa: E402


def _loaded(body: str) -> list[str]:
    context = {
        "body": body,
        "css_files": [_CascadingStyleSheet("_static/sphinx-design.min.css"), _CascadingStyleSheet("_static/x.css")],
        "script_files": [_JavaScript("_static/design-tabs.js"), _JavaScript("_static/x.js")],
    }
    gyrolab_sphinx._page_scripts(None, "book/chapter2", "page.html", context, None)
    return [str(f.filename) for f in context["css_files"] + context["script_files"]]


def test_sphinx_design_is_loaded_only_by_a_page_that_uses_it():
    """jupyter-book loads sphinx-design's style and tabs' script on every page (62 KB; chapter 2's cold visit was then
    2 496 294 bytes of the 2,5·10⁶ allowed): a page without its components goes without them."""
    assert _loaded('<p class="gl-note">Текст</p>') == ["_static/x.css", "_static/x.js"]
    card = '<div class="sd-card sd-sphinx-override docutils">'
    assert _loaded(card) == [
        "_static/sphinx-design.min.css",
        "_static/x.css",
        "_static/design-tabs.js",
        "_static/x.js",
    ]
    assert _loaded('<p class="misd-note">') == ["_static/x.css", "_static/x.js"]  # not sphinx-design's
