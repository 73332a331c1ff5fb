"""Small Sphinx fixes for the built book.

* Jupyter Book 1 registers the inline scripts of sphinx-togglebutton twice (once with the file name ``None``, once
  with ``''``); the duplicates are dropped.
* sphinx-thebe is not loaded: Jupyter Book always adds it (its configuration script, its own script and style, and
  a ``text/x-thebe-config`` block in every page), but the book has no live-code button, and thebe would run the
  cells on a Binder server, off localhost.  (Its scripts, registered twice, also made every page log "Identifier
  'THEBE_JS_URL' has already been declared" in the browser console.)
* The widgets' saved state is not shipped: the kernel that executes a notebook (nbclient, ``store_widget_state``)
  saves every widget's state in the notebook's metadata (``widgets``), and myst-nb writes it into the page as a
  ``<script type="application/vnd.jupyter.widget-state+json">`` (0.52 MB of chapter 2's 1.14 MB) for a widget
  manager to read -- but the book loads none (``nb_ipywidgets_js: {}``) and shows each widget's static rendering
  (``nb_mime_priority_overrides``), so nothing reads it; it is dropped from every page.
* The variant switches (gyrolab/present/switch.py): the kernels that execute the book's notebooks are told to
  pre-render every variant of every picker (``GYROLAB_STATIC_VARIANTS=all``, inherited from this process), and the
  variants' figures, which arrive as data URIs inside the switch's Markdown, are written as image files under
  ``_images/`` as myst-nb writes a cell's own images — loaded only when their variant is chosen (``loading="lazy"``
  on a hidden image), with the cell's alt text (``mystnb.image.alt``) as myst-nb gives it to an image output.
* The icons' font is cut to the icons the book shows (:mod:`gyrolab_icons`).
* MathJax is loaded as the components the book uses (:data:`MATHJAX_PATH`), without the context menu it switches off.
* The book has a favicon (``book/_static/favicon.svg``: without one, every page's visit asked for a missing
  ``/favicon.ico``).
* A downloaded notebook says how to run it: its copy under ``_sources/`` (the page's download button) opens with a
  Markdown cell on getting gyrolab, the library its cells call (:func:`with_how_to_run`).
* The motion players' code is shipped once a page: each player of a notebook's output carries the player's code
  inline (gyrolab.present.animation, so that an output plays by itself in JupyterLab), 19 KB a copy; in the book
  the copies are dropped and the page loads ``_static/gyrolab-player.js`` (deferred), which starts every player
  on it (:func:`_shared_player`).
* The book's own tables are numbered as its figures are: each table with a caption, in the page's order, gets
  «Таблиця N.k.» before its caption (N the chapter's number, «Д» on the appendix; :func:`_number_tables`). A
  table inside a variant switch would be numbered once for each variant, so one fails the build.
* The pages' indentation is not shipped: the theme's templates indent every line of the frame (about 1,9 KB a page);
  when the build has finished, each page's lines lose their leading blanks and the empty lines go — outside
  ``<pre>``, ``<textarea>`` and ``<script>``, whose text is kept as written (:func:`without_indentation`).
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import json
import os
import pathlib
import re

from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util.osutil import relative_uri

#: The variable gyrolab.present.switch reads (STATIC_VARIANTS_ENV); set before any notebook is executed.
STATIC_VARIANTS_ENV = "GYROLAB_STATIC_VARIANTS"
_PNG_URI = "data:image/png;base64,"


#: The MIME type of the widgets' saved state (myst_nb.core.render.WIDGET_STATE_MIMETYPE), which no page needs.
WIDGET_STATE_MIMETYPE = "application/vnd.jupyter.widget-state+json"


#: What sphinx-thebe puts in every page (sphinx_thebe.init_thebe_core, update_thebe_context).
_THEBE_FILES = ("sphinx-thebe.js", "sphinx-thebe.css")
_THEBE_SCRIPT_BODY = "const THEBE_JS_URL"
_THEBE_RAW = ('type="text/x-thebe-config"', "<script>kernelName")


#: sphinx-design's style and its tabs' script, which jupyter-book loads on every page (62 KB): a page keeps them only
#: if it uses one of sphinx-design's components (an ``sd-`` class in its body); no page of the book does today.
_DESIGN_FILES = ("sphinx-design.min.css", "design-tabs.js")
_DESIGN_CLASS = re.compile(r'class="(?:[^"]*\s)?sd-')


def _page_scripts(app, pagename, templatename, context, doctree):
    """The page's scripts and styles without duplicates, without thebe, without the widgets' saved state, and without
    sphinx-design's where the page has none of its components."""
    unused = _THEBE_FILES if _DESIGN_CLASS.search(context.get("body") or "") else _THEBE_FILES + _DESIGN_FILES
    context["css_files"] = [
        c for c in context.get("css_files", []) if not str(getattr(c, "filename", c)).endswith(unused)
    ]
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, unique = set(), []
    for script in scripts:
        attributes = getattr(script, "attributes", {})
        if attributes.get("type") == WIDGET_STATE_MIMETYPE:
            continue
        if str(getattr(script, "filename", "") or "").endswith(unused) or attributes.get("body", "").startswith(
            _THEBE_SCRIPT_BODY
        ):
            continue
        filename = getattr(script, "filename", script) or ""
        key = (str(filename), tuple(sorted(attributes.items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


def _drop_thebe_config(app, doctree, docname):
    """The ``<script type="text/x-thebe-config">`` and ``kernelName`` blocks sphinx-thebe adds to every page."""
    for raw in list(doctree.findall(nodes.raw)):
        if any(marker in raw.astext() for marker in _THEBE_RAW):
            raw.parent.remove(raw)


#: The player's file under ``_static`` (written at the build's end from gyrolab.present.animation.shared_player).
PLAYER_FILE = "gyrolab-player.js"


def _shared_player(app, doctree, docname):
    """Each motion player's inline copy of the player's code dropped, the first replaced by the page's one deferred
    ``<script src>`` of :data:`PLAYER_FILE`; a player whose inline code is not gyrolab's current one fails the build
    (it would be left without its code)."""
    from gyrolab.present.animation import player_call  # deferred: only a page with a player needs it

    call, first = player_call(), True
    for raw in list(doctree.findall(nodes.raw)):
        text = raw.astext()
        if 'class="gl-anim"' not in text:
            continue
        if call not in text:
            raise ValueError(f"{docname}: a motion player without gyrolab's current player code (re-execute it)")
        src = relative_uri(app.builder.get_target_uri(docname), f"_static/{PLAYER_FILE}")
        shared = f'<script defer src="{src}"></script>' if first else ""
        raw.replace_self(nodes.raw(raw.rawsource, text.replace(call, shared), format=raw.get("format", "html")))
        first = False


def _write_player(app, exception) -> None:
    if exception is None and app.builder.format == "html":
        from gyrolab.present.animation import shared_player  # deferred: as above

        (pathlib.Path(app.outdir) / "_static" / PLAYER_FILE).write_text(shared_player(), encoding="utf-8")


#: A page whose captioned tables are numbered, and the number's first part: ``book/chapter3`` → ``3``.
_TABLE_PAGES = re.compile(r"book/chapter(?P<chapter>\d+)|book/(?P<appendix>appendix)_\w+")
_CAPTION = re.compile(r"<caption\b[^>]*>")


def table_prefix(docname: str) -> str | None:
    """The first part of a table's number on the page ``docname`` (None: its tables are not numbered).

    >>> table_prefix("book/chapter2"), table_prefix("book/appendix_planets"), table_prefix("book/errata")
    ('2', 'Д', None)
    """
    found = _TABLE_PAGES.fullmatch(docname)
    if found is None:
        return None
    return found["chapter"] or "Д"


def _number_tables(app, doctree, docname):
    """«Таблиця N.k.» before the caption of every captioned table of the page, in its order: the tables of the
    outputs (raw HTML ``<caption>``) and of the prose (a docutils table's title)."""
    prefix = table_prefix(docname)
    if prefix is None:
        return
    count = 0

    def number() -> str:
        nonlocal count
        count += 1
        return f"Таблиця\u00a0{prefix}.{count}."

    def in_switch(node) -> bool:
        return (
            _ancestor(node, lambda n: isinstance(n, nodes.Element) and "gl-variant" in n.get("classes", [])) is not None
        )

    for node in list(doctree.findall(lambda n: isinstance(n, (nodes.raw, nodes.table)))):
        if isinstance(node, nodes.table):
            titles = [c for c in node.children if isinstance(c, nodes.title)]
            if titles:
                titles[0].insert(0, nodes.inline("", number() + " ", classes=["gl-table-number"]))
            continue
        text = node.astext()
        if "<caption" not in text:
            continue
        if "gl-variant" in text or in_switch(node):
            raise ValueError(f"{docname}: a captioned table inside a variant switch would be numbered once a variant")
        numbered = _CAPTION.sub(lambda m: f'{m.group(0)}<span class="gl-table-number">{number()}</span> ', text)
        node.replace_self(nodes.raw(node.rawsource, numbered, format=node.get("format", "html")))


def _ancestor(node, test):
    while node is not None and not test(node):
        node = node.parent
    return node


class SwitchImages(SphinxPostTransform):
    """The PNG data URIs of the variant switches as files in ``_images/``, lazy when hidden, with the cell's alt."""

    default_priority = 900  # after myst-nb has chosen each output's MIME type
    formats = ("html",)

    def run(self, **kwargs) -> None:
        images = pathlib.Path(self.app.builder.outdir) / "_images"
        page = self.app.builder.get_target_uri(self.env.docname)
        for image in list(self.document.findall(nodes.image)):
            uri = image.get("uri", "")
            variant = _ancestor(image.parent, lambda n: isinstance(n, nodes.container) and "gl-variant" in n["classes"])
            if variant is None or not uri.startswith(_PNG_URI):
                continue
            try:
                data = base64.b64decode(uri[len(_PNG_URI) :], validate=True)
            except binascii.Error as exc:
                raise ValueError(f"{self.env.docname}: a variant switch's image is not valid base64 ({exc})") from exc
            name = f"{hashlib.sha256(data).hexdigest()}.png"
            images.mkdir(parents=True, exist_ok=True)
            if not (images / name).exists():
                (images / name).write_bytes(data)
            image["uri"] = relative_uri(page, f"_images/{name}")
            if "gl-variant-shown" not in variant["classes"]:
                image["loading"] = "lazy"
            cell = _ancestor(
                image.parent, lambda n: isinstance(n, nodes.container) and n.get("nb_element") == "cell_code"
            )
            metadata = cell.get("cell_metadata", {}) if cell is not None else {}
            alt = (
                metadata.get("mystnb", {}).get("image", {}).get("alt")
                if isinstance(metadata.get("mystnb"), dict)
                else None
            )
            if alt:
                image["alt"] = f"{alt} {image.get('alt', '')}".strip()


#: What keeps its text as written: preformatted text, a text area, a script.
_VERBATIM = re.compile(r"(<pre\b.*?</pre>|<textarea\b.*?</textarea>|<script\b.*?</script>)", re.S | re.I)


def without_indentation(page: str) -> str:
    """``page`` (HTML) without the blanks that begin its lines and without empty lines, but inside ``<pre>``,
    ``<textarea>`` and ``<script>``: a line break stays a line break, so no two words run together.

    >>> without_indentation("<div>\\n    <p>a\\n      b</p>\\n\\n  <pre>  x\\n    y</pre>\\n</div>")
    '<div>\\n<p>a\\nb</p>\\n<pre>  x\\n    y</pre>\\n</div>'
    """
    parts = _VERBATIM.split(page)
    for i in range(0, len(parts), 2):  # the even parts lie outside the verbatim elements
        parts[i] = re.sub(r"\n\s*\n", "\n", re.sub(r"\n[ \t]+", "\n", parts[i]))
    return "".join(parts)


def _pages_without_indentation(app, exception) -> None:
    """Every HTML page of a finished build rewritten by :func:`without_indentation` (a temporary file swapped in)."""
    if exception is not None or app.builder.format != "html":
        return
    for page in pathlib.Path(app.outdir).rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        lean = without_indentation(text)
        if lean != text:
            temporary = page.with_name(page.name + ".tmp")
            temporary.write_text(lean, encoding="utf-8")
            temporary.replace(page)


#: The favicon, from the book's root (the repository's).
FAVICON = "book/_static/favicon.svg"

#: The first cell of a downloaded notebook: what its cells need and how to get it (README, «Як відкрити свою теку»).
HOW_TO_RUN = (
    "**Як виконати цей блокнот.** Його клітинки обчислює бібліотека практикуму gyrolab: без неї вони не виконаються.\n"
    "На JupyterHub кафедри бібліотеку вже встановлено — відкрийте блокнот там. На власному комп’ютері (потрібні\n"
    "Python 3.11 і git) отримайте зошит разом з його середовищем (адресу зошита дає викладач):\n"
    "\n"
    "```\n"
    "git clone АДРЕСА_ЗОШИТА gyrolab && cd gyrolab\n"
    "python -m venv .venv && .venv/bin/python -m pip install -r requirements.txt\n"
    "```\n"
    "\n"
    "і відкрийте блокнот у JupyterLab з цього середовища: `.venv/bin/jupyter lab`."
)
HOW_TO_RUN_ID = "gyrolab-how-to-run"


def with_how_to_run(notebook: dict) -> dict:
    """``notebook`` (its JSON) with :data:`HOW_TO_RUN` as its first cell, once.

    >>> nb = with_how_to_run({"cells": [{"cell_type": "code", "id": "a", "source": "1"}], "nbformat": 4})
    >>> [c["id"] for c in with_how_to_run(nb)["cells"]], nb["cells"][0]["source"].startswith("**Як виконати")
    (['gyrolab-how-to-run', 'a'], True)
    """
    if not (notebook["cells"] and notebook["cells"][0].get("id") == HOW_TO_RUN_ID):
        cell = {"cell_type": "markdown", "id": HOW_TO_RUN_ID, "metadata": {}, "source": HOW_TO_RUN}
        notebook["cells"].insert(0, cell)
    return notebook


def _downloads_with_how_to_run(app, exception) -> None:
    """Every notebook of a finished build's ``_sources/`` (what the download button gives) through
    :func:`with_how_to_run`."""
    if exception is not None or app.builder.format != "html":
        return
    for path in (pathlib.Path(app.outdir) / "_sources").rglob("*.ipynb"):
        notebook = with_how_to_run(json.loads(path.read_text(encoding="utf-8")))
        path.write_text(json.dumps(notebook, ensure_ascii=False, indent=1) + "\n", encoding="utf-8")


def _favicon(app, config) -> None:
    if not config.html_favicon:
        config.html_favicon = FAVICON


#: The MathJax the pages load: the startup component, which loads what ``mathjax3_config``'s ``loader.load`` names
#: (the TeX input, the CHTML output, the assistive MathML for screen readers) — not sphinx-mathjax-offline's
#: ``tex-chtml.js``, 426 KB of which is the context menu the book switches off (``enableMenu: false``).
MATHJAX_PATH = "mathjax/startup.js"


def _mathjax_components(app, config):
    """sphinx-mathjax-offline sets ``mathjax_path`` in its setup; the book's choice is set once every setup has run."""
    config.mathjax_path = MATHJAX_PATH


def setup(app):
    os.environ[STATIC_VARIANTS_ENV] = "all"
    app.connect("config-inited", _favicon)
    app.connect("config-inited", _mathjax_components)
    app.connect("build-finished", _downloads_with_how_to_run)
    app.connect("build-finished", _pages_without_indentation)
    app.add_post_transform(SwitchImages)
    app.connect("html-page-context", _page_scripts, priority=900)
    app.connect("doctree-resolved", _drop_thebe_config, priority=900)  # after sphinx-thebe's own (500)
    app.connect("doctree-resolved", _shared_player)
    app.connect("doctree-resolved", _number_tables)
    app.connect("build-finished", _write_player)
    app.setup_extension("gyrolab_locale")
    app.setup_extension("gyrolab_search")
    app.setup_extension("gyrolab_icons")
    return {"parallel_read_safe": True, "parallel_write_safe": True}
