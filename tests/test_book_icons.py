"""book/_ext/gyrolab_icons.py: the icons' font cut to the icons the book shows (issue 28 item 5)."""

from __future__ import annotations

import pathlib
import shutil
import sys

import pydata_sphinx_theme
import pytest
from fontTools.ttLib import TTFont

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import gyrolab_icons  # noqa: E402

THEME = pathlib.Path(pydata_sphinx_theme.__file__).parent / "theme" / "pydata_sphinx_theme" / "static"


def _built(tmp_path, page: str, script: str = "") -> pathlib.Path:
    """A built book's outline: the theme's stylesheet and solid font where the build puts them, one page."""
    static = tmp_path / "_static"
    for name in (gyrolab_icons.THEME_CSS, gyrolab_icons.SOLID_TTF):
        (static / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(THEME / name, static / name)
    (static / "scripts").mkdir(exist_ok=True)
    (static / "scripts" / "theme.js").write_text(script, encoding="utf-8")
    (static / "scripts" / "fontawesome.js").write_text('"fa-anchor"', encoding="utf-8")  # names every icon
    (tmp_path / "page.html").write_text(page, encoding="utf-8")
    return tmp_path


def test_the_cut_font_holds_the_icons_the_pages_and_scripts_name_and_no_other(tmp_path):
    page = '<i class="fa-solid fa-bars"></i><span class="fas fa-download fa-lg"></span>'
    out = _built(tmp_path, page, script='icon.className = "fa-solid fa-xmark"')
    codes = gyrolab_icons.write_icons_font(out)
    css = gyrolab_icons.icon_codepoints((out / "_static" / gyrolab_icons.THEME_CSS).read_text(encoding="utf-8"))
    assert codes == sorted(css[n] for n in ("fa-bars", "fa-download", "fa-xmark"))
    font = TTFont(out / "_static" / gyrolab_icons.ICONS_FONT)
    assert font.flavor == "woff" and sorted(font.getBestCmap()) == codes
    whole = (out / "_static" / gyrolab_icons.SOLID_TTF).stat().st_size
    assert (out / "_static" / gyrolab_icons.ICONS_FONT).stat().st_size * 50 < whole


def test_an_icon_the_font_lacks_is_refused(tmp_path, monkeypatch):
    out = _built(tmp_path, '<i class="fa-solid fa-bars"></i>')
    monkeypatch.setattr(gyrolab_icons, "icon_codepoints", lambda css: {"fa-bars": 0xE000 - 1})
    with pytest.raises(RuntimeError, match="no glyph for 0xdfff"):
        gyrolab_icons.write_icons_font(out)


def test_the_theme_maps_aliases_and_styles_name_no_glyph():
    css = gyrolab_icons.icon_codepoints((THEME / gyrolab_icons.THEME_CSS).read_text(encoding="utf-8"))
    assert css["fa-bars"] == css["fa-navicon"] == 0xF0C9 and "fa-solid" not in css and "fa-lg" not in css
    assert len(css) > 1500
