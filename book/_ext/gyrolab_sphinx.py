"""Small Sphinx fixes for the built book.

* Jupyter Book 1 registers the inline scripts of sphinx-thebe and sphinx-togglebutton twice
  (once with the file name ``None``, once with ``''``), so every page logs "Identifier
  'THEBE_JS_URL' has already been declared" in the browser console; the duplicates are dropped.
* The variant switches (gyrolab/present/switch.py): the kernels that execute the book's notebooks are told to
  pre-render every variant of every picker (``GYROLAB_STATIC_VARIANTS=all``, inherited from this process), and the
  variants' figures, which arrive as data URIs inside the switch's Markdown, are written as image files under
  ``_images/`` as myst-nb writes a cell's own images — loaded only when their variant is chosen (``loading="lazy"``
  on a hidden image), with the cell's alt text (``mystnb.image.alt``) as myst-nb gives it to an image output.
"""
from __future__ import annotations

import base64
import binascii
import hashlib
import os
import pathlib

from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.util.osutil import relative_uri

#: The variable gyrolab.present.switch reads (STATIC_VARIANTS_ENV); set before any notebook is executed.
STATIC_VARIANTS_ENV = "GYROLAB_STATIC_VARIANTS"
_PNG_URI = "data:image/png;base64,"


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
                data = base64.b64decode(uri[len(_PNG_URI):], validate=True)
            except binascii.Error as exc:
                raise ValueError(f"{self.env.docname}: a variant switch's image is not valid base64 ({exc})") from exc
            name = f"{hashlib.sha256(data).hexdigest()}.png"
            images.mkdir(parents=True, exist_ok=True)
            if not (images / name).exists():
                (images / name).write_bytes(data)
            image["uri"] = relative_uri(page, f"_images/{name}")
            if "gl-variant-shown" not in variant["classes"]:
                image["loading"] = "lazy"
            cell = _ancestor(image.parent, lambda n: isinstance(n, nodes.container) and n.get("nb_element") == "cell_code")
            metadata = cell.get("cell_metadata", {}) if cell is not None else {}
            alt = metadata.get("mystnb", {}).get("image", {}).get("alt") if isinstance(metadata.get("mystnb"), dict) else None
            if alt:
                image["alt"] = f"{alt} {image.get('alt', '')}".strip()


def setup(app):
    os.environ[STATIC_VARIANTS_ENV] = "all"
    app.add_post_transform(SwitchImages)
    app.connect("html-page-context", _dedupe_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
