"""Small Sphinx fixes for the built book.

* Jupyter Book 1 registers the inline scripts of sphinx-thebe and sphinx-togglebutton twice
  (once with the file name ``None``, once with ``''``), so every page logs "Identifier
  'THEBE_JS_URL' has already been declared" in the browser console; the duplicates are dropped.
"""
from __future__ import annotations


def _dedupe_scripts(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, unique = set(), []
    for script in scripts:
        filename = getattr(script, "filename", script) or ""
        key = (str(filename), tuple(sorted(getattr(script, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


def setup(app):
    app.connect("html-page-context", _dedupe_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
