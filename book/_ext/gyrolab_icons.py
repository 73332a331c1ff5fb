"""The icons' font, cut to the icons the book shows.

The theme draws its icons (the menu, search, download, full screen, the colour modes, the page's contents…) as glyphs
of Font Awesome's solid webfont, ``fa-solid-900.woff2``: 156 KB for the ~1 970 glyphs of the font, of which the book
shows about fifteen.  When the build has finished, the glyphs of every icon named in a page (a class ``fa-…`` of the
built HTML) or by the theme's scripts (``_static/scripts/*.js``, which add the close button's ``fa-xmark``) are cut
from the theme's own copy of the font (its TrueType file, with fontTools, which matplotlib already brings) into
``_static/gyrolab-icons.woff`` (about 3 KB), and ``book/_static/gyrolab.css`` declares that file for the solid face
of «Font Awesome 6 Free» after the theme's declaration, so a browser fetches it instead of the whole font.  An icon's
code point is read from the theme's stylesheet (``.fa-bars:before{content:"\\f0c9"}``), where the icon classes are
defined; a class that names no glyph (``fa-solid``, ``fa-lg``) is a style, not an icon.
"""

from __future__ import annotations

import pathlib
import re

#: The subset's file under ``_static`` (book/_static/gyrolab.css declares it).
ICONS_FONT = "gyrolab-icons.woff"
#: The theme's solid face, as TrueType (fontTools reads it without brotli, which woff2 would need).
SOLID_TTF = "vendor/fontawesome/webfonts/fa-solid-900.ttf"
#: The theme's stylesheet, which maps each icon class to its code point.
THEME_CSS = "styles/pydata-sphinx-theme.css"

_CLASS = re.compile(r"\bfa-[a-z0-9-]+")
_RULE = re.compile(r"([^{}]+)\{content:\s*\"\\([0-9a-f]{4,5})\"\}")


def icon_codepoints(css: str) -> dict[str, int]:
    """Every icon class of a Font Awesome stylesheet and its code point, aliases included.

    >>> icon_codepoints('.fa-bars:before,.fa-navicon:before{content:"\\\\f0c9"}.fa-lg{font-size:1.25em}')
    {'fa-bars': 61641, 'fa-navicon': 61641}
    """
    found = {}
    for selectors, code in _RULE.findall(css):
        for name in re.findall(r"\.(fa-[a-z0-9-]+):+before", selectors):
            found.setdefault(name, int(code, 16))
    return found


def used_icons(static: pathlib.Path, pages) -> set[str]:
    """The ``fa-…`` class names of the built pages and of the theme's scripts (not ``fontawesome.js``, which the
    book does not load: it names every icon)."""
    names = set()
    for page in pages:
        names.update(_CLASS.findall(pathlib.Path(page).read_text(encoding="utf-8")))
    for script in (static / "scripts").glob("*.js"):
        if script.name != "fontawesome.js":
            names.update(_CLASS.findall(script.read_text(encoding="utf-8")))
    return names


def write_icons_font(outdir: pathlib.Path) -> list[int]:
    """Cut the solid face to the icons the built book at ``outdir`` uses; the code points kept, in order.

    Raises
    ------
    RuntimeError
        If the font lacks a glyph of an icon a page names (the theme and its font disagree).
    """
    from fontTools import subset
    from fontTools.ttLib import TTFont

    static = pathlib.Path(outdir) / "_static"
    codes = icon_codepoints((static / THEME_CSS).read_text(encoding="utf-8"))
    wanted = sorted({codes[n] for n in used_icons(static, pathlib.Path(outdir).rglob("*.html")) if n in codes})
    font = TTFont(static / SOLID_TTF)
    missing = [hex(c) for c in wanted if c not in font.getBestCmap()]
    if missing:
        raise RuntimeError(f"the theme's solid icon font has no glyph for {', '.join(missing)}")
    options = subset.Options()
    options.flavor = "woff"
    options.layout_features = []
    options.name_IDs = ["*"]  # the font's licence and names travel with the cut font
    options.notdef_outline = True
    cutter = subset.Subsetter(options)
    cutter.populate(unicodes=wanted)
    cutter.subset(font)
    temporary = static / (ICONS_FONT + ".tmp")
    font.flavor = "woff"
    font.save(temporary)
    temporary.replace(static / ICONS_FONT)
    return wanted


def _after_build(app, exception) -> None:
    if exception is None and app.builder.format == "html":
        write_icons_font(pathlib.Path(app.outdir))


def setup(app):
    app.connect("build-finished", _after_build)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
