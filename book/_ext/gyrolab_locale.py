"""The built book's interface in Ukrainian, from one catalogue: ``book/_locales/uk/LC_MESSAGES/sphinx.po``.

Sphinx reads the catalogue of ``locale_dirs`` first and its own ``uk_UA`` one after it, and compiles the ``.po`` to
``sphinx.mo`` itself (Babel) at the start of a build.  What this module adds:

* the JavaScript catalogue: Sphinx copies ``<locale_dir>/uk/LC_MESSAGES/sphinx.js`` to ``_static/translations.js``,
  whence ``Documentation.gettext`` (``_()`` in searchtools.js) takes the search page's messages; Sphinx's own
  ``sphinx.js`` files are made by its release tooling, so ours is written here from the same ``.po``, with every
  message of it (book/_static/gyrolab.js hands sphinx-copybutton its strings through ``Documentation.gettext``);
* ``locale_dirs`` made absolute: the builder looks for ``sphinx.js`` relative to the working directory, the
  catalogue loader relative to the source directory;
* Jupyter Book's English default of the search field's placeholder («Search this book...») replaced by its
  translation from the catalogue.

Neither compiled file is committed (``book/_locales/.gitignore``): the ``.po`` is the source.
"""

from __future__ import annotations

import json
import pathlib

from babel.messages.pofile import read_po
from sphinx.locale import get_translation

#: Jupyter Book 1's default placeholder of the search field (jupyter_book/config.py), which no catalogue reaches.
JUPYTER_BOOK_SEARCH_TEXT = "Search this book..."

_JS_TEMPLATE = "Documentation.addTranslations({json});\n"


def js_catalogue(po_path: pathlib.Path, locale: str) -> str:
    """The JavaScript catalogue Sphinx's ``doctools.js`` reads, from the ``.po`` at ``po_path``.

    Every translated, non-fuzzy message goes in (Sphinx's own tooling keeps only those its scripts use; ours also
    serves gyrolab.js). ``plural_expr`` is the catalogue's plural rule, as ``Documentation.ngettext`` evaluates it.
    """
    with po_path.open("rb") as stream:
        catalog = read_po(stream, locale=locale)
    messages = {}
    for message in catalog:
        if not message.id or message.fuzzy or not message.string:
            continue
        if isinstance(message.id, tuple):
            messages[message.id[0]] = list(message.string)
        else:
            messages[message.id] = message.string
    if not messages:
        raise ValueError(f"{po_path}: no translated message to give the browser")
    payload = {"locale": locale, "messages": messages, "plural_expr": catalog.plural_expr}
    return _JS_TEMPLATE.format(json=json.dumps(payload, ensure_ascii=False, sort_keys=True, indent=1))


def _config_inited(app, config) -> None:
    language = config.language
    absolute = [str((pathlib.Path(app.srcdir) / d).resolve()) for d in config.locale_dirs]
    config.locale_dirs = absolute
    for directory in absolute:
        po_path = pathlib.Path(directory) / language / "LC_MESSAGES" / "sphinx.po"
        if po_path.is_file():
            target = po_path.with_suffix(".js")
            text = js_catalogue(po_path, language)
            if not target.is_file() or target.read_text(encoding="utf-8") != text:
                target.write_text(text, encoding="utf-8")
    options = config.html_theme_options
    if options.get("search_bar_text") == JUPYTER_BOOK_SEARCH_TEXT:
        translated = get_translation("sphinx")(JUPYTER_BOOK_SEARCH_TEXT)
        options["search_bar_text"] = str(translated)


def setup(app):
    # before the builder is made: it looks for translations.js when it starts
    app.connect("config-inited", _config_inited, priority=100)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
