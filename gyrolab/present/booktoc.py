"""The book's table of contents (``_toc.yml``) as a list of pages, for CI and the browser tests.

Examples
--------
>>> import pathlib
>>> toc_pages(pathlib.Path(__file__).resolve().parents[2])[0]
'book/index'
"""

from __future__ import annotations

import pathlib

import yaml

__all__ = ["toc_pages"]


def toc_pages(root: pathlib.Path) -> list[str]:
    """Every page of ``root/_toc.yml`` (root first, then chapters and their sections, in order)."""
    toc = yaml.safe_load((pathlib.Path(root) / "_toc.yml").read_text(encoding="utf-8"))

    def walk(entry):
        if "file" in entry:
            yield entry["file"]
        for key in ("chapters", "sections", "parts"):
            for child in entry.get(key, []):
                yield from walk(child)

    return [toc["root"], *walk(toc)]
