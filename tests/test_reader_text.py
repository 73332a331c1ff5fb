"""What the book's notebooks show a reader, read from their stored outputs (nbval keeps those equal to a fresh run)."""
from __future__ import annotations

import pathlib
import re

import nbformat
import pytest
import sympy as sp

from gyrolab.core.derivation import Derivation

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
#: A display formula whose two sides are the same text: ``$$ g m = g m $$``.
TAUTOLOGY = re.compile(r"^\$\$ (.+?) = (.+?) \$\$$", re.M)


def _markdown_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            text = out.get("data", {}).get("text/markdown")
            if text:
                yield text


def tautologies(markdown: str) -> list[str]:
    return [m.group(0) for m in TAUTOLOGY.finditer(markdown) if m.group(1).strip() == m.group(2).strip()]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_derivation_step_reads_x_equals_x(path):
    found = [t for md in _markdown_outputs(path) for t in tautologies(md)]
    assert found == []


def test_the_check_finds_a_tautology():
    x = sp.Symbol("x")
    shown = "**demo**\n\nкрок ✓\n\n$$ " + sp.latex(x) + " = " + sp.latex(x) + " $$\n"
    assert tautologies(shown) == ["$$ x = x $$"]
    d = Derivation("demo")
    d.step("крок", sp.Eq(x, x, evaluate=False), check=True)
    d.step("інший крок", sp.Eq(x + 1, 1 + x, evaluate=False), check=True)  # prints alike too: x + 1
    assert tautologies(d._repr_markdown_()) == []
    assert d._repr_markdown_().count("✓") == 2
