"""What a printed PDF is checked for, page by page, with Poppler's own tools (pdftotext, pdftoppm).

Used by tests/pdf/test_pdf.py on the printed book and on planted PDFs that show each check can fail.
"""

from __future__ import annotations

import html
import pathlib
import re
import shutil
import subprocess
import tempfile

from PIL import Image

#: TeX that MathJax should have typeset: any of these in the printed text is a raw formula.
RAW_TEX = re.compile(r"\$\$|\\frac|\\begin\{|\\left\(|\\mathbf\{|\\omega|\\cdot|\\sqrt")
#: A page whose printed area (above the page number) has fewer dark pixels than this share is blank.
BLANK_SHARE = 0.002


def _tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        raise FileNotFoundError(f"{name} is not installed: apt-get install poppler-utils")
    return path


def page_texts(pdf: pathlib.Path) -> list[str]:
    """The text of every page (pdftotext, layout kept), in order."""
    text = subprocess.run(
        [_tool("pdftotext"), "-layout", "-enc", "UTF-8", str(pdf), "-"], check=True, capture_output=True, timeout=300
    ).stdout.decode("utf-8")
    pages = text.split("\f")
    return pages[:-1] if pages and pages[-1].strip() == "" else pages


_PAGE = re.compile(r'<page width="([\d.]+)" height="([\d.]+)">(.*?)</page>', re.S)
_WORD = re.compile(r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">([^<]*)</word>')


def page_words(pdf: pathlib.Path) -> list[tuple[float, float, list]]:
    """Every page's width and height (points) and its words as (x0, y0, x1, y1, text), from ``pdftotext -bbox``."""
    out = subprocess.run(
        [_tool("pdftotext"), "-bbox", "-enc", "UTF-8", str(pdf), "-"], check=True, capture_output=True, timeout=300
    ).stdout.decode("utf-8")
    return [
        (
            float(w),
            float(h),
            [(float(a), float(b), float(c), float(d), html.unescape(t)) for a, b, c, d, t in _WORD.findall(body)],
        )
        for w, h, body in _PAGE.findall(out)
    ]


def outside_margins(pages, margin_pt: float, *, slack: float = 3.0) -> list[tuple[int, str]]:
    """(page, word) for every word that crosses the left or right margin: content cut off at the sheet's edge."""
    found = []
    for k, (width, _, words) in enumerate(pages, start=1):
        found += [(k, t) for x0, _, x1, _, t in words if x0 < margin_pt - slack or x1 > width - margin_pt + slack]
    return found


def page_numbers(pages, footer_pt: float) -> list[str | None]:
    """The text printed in each page's bottom band (below ``footer_pt`` from the bottom edge), or None."""
    found = []
    for width, height, words in pages:
        low = [t for _, y0, _, _, t in words if y0 > height - footer_pt]
        found.append(" ".join(low) or None)
    return found


def page_images(pdf: pathlib.Path, dpi: int = 30) -> list[Image.Image]:
    """Every page rendered by pdftoppm at ``dpi``, greyscale."""
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(
            [_tool("pdftoppm"), "-r", str(dpi), "-gray", "-png", str(pdf), f"{tmp}/p"],
            check=True,
            capture_output=True,
            timeout=600,
        )
        files = sorted(pathlib.Path(tmp).glob("p-*.png"), key=lambda p: int(p.stem.split("-")[1]))
        return [Image.open(f).copy() for f in files]


def blank_pages(images: list[Image.Image], *, footer_share: float = 0.08) -> list[int]:
    """The 1-based numbers of the pages with nothing printed above the page number."""
    blank = []
    for k, im in enumerate(images, start=1):
        body = im.crop((0, 0, im.width, int(im.height * (1 - footer_share))))
        dark = sum(body.histogram()[:200])
        if dark < BLANK_SHARE * body.width * body.height:
            blank.append(k)
    return blank


def normalised(text: str) -> str:
    """Text with runs of white space (and hyphenation at line ends) folded, for searching titles."""
    return " ".join(text.replace("-\n", "").split())


def _lines(words: list, height: float, footer_pt: float) -> list[tuple[float, float, str]]:
    """A sheet's text lines above its footer, top to bottom: (top, height of the line's tallest word, text).

    Words are one line when their vertical centres lie within half a word's height of each other."""
    body = sorted((w for w in words if w[1] < height - footer_pt), key=lambda w: ((w[1] + w[3]) / 2, w[0]))
    lines: list[list] = []
    for x0, y0, x1, y1, text in body:
        centre = (y0 + y1) / 2
        if lines and abs(lines[-1][0] - centre) <= (y1 - y0) / 2:
            lines[-1][3].append((x0, text))
            lines[-1][2] = max(lines[-1][2], y1 - y0)
        else:
            lines.append([centre, y0, y1 - y0, [(x0, text)]])
    return [(top, size, " ".join(t for _, t in sorted(ws))) for _, top, size, ws in lines]


def stranded_headings(pages, headings, footer_pt: float) -> list[tuple[int, str]]:
    """(sheet, heading) for every sheet whose last line of text is one of ``headings`` (normalised): a heading
    left alone at the foot of a sheet, its text on the next."""
    wanted = {normalised(h) for h in headings}
    found = []
    for k, (_, height, words) in enumerate(pages, start=1):
        lines = _lines(words, height, footer_pt)
        if lines and normalised(lines[-1][2]) in wanted:
            found.append((k, lines[-1][2]))
    return found


def parted_lead_ins(pages, footer_pt: float) -> list[tuple[int, str]]:
    """(sheet, line) for every sheet whose last line ends with a colon: a lead-in («…(1.4):») printed apart from the
    formula, list or table it introduces."""
    found = []
    for k, (_, height, words) in enumerate(pages, start=1):
        lines = _lines(words, height, footer_pt)
        if len(lines) > 1 and lines[-1][2].rstrip().endswith(":"):
            found.append((k, lines[-1][2]))
    return found


def tiny_words(pages, smallest_pt: float) -> list[tuple[int, int]]:
    """(sheet, count) for every sheet with words printed smaller than ``smallest_pt`` (a word's box height): a table
    or formula shrunk to fit the column until it cannot be read."""
    found = []
    for k, (_, _, words) in enumerate(pages, start=1):
        n = sum(1 for _, y0, _, y1, t in words if y1 - y0 < smallest_pt and t.strip())
        if n:
            found.append((k, n))
    return found


def structure(reader) -> dict | None:
    """A tagged PDF's logical structure as a screen reader follows it: how many elements of each type (``"/H1"``,
    ``"/Table"`` …) and the alt text of every image (a /Figure with no /Figure inside; a <figure> with its caption is
    one around it); None for an untagged PDF."""
    from collections import Counter

    root = reader.trailer["/Root"]
    if "/StructTreeRoot" not in root or not root.get("/MarkInfo", {}).get("/Marked"):
        return None
    kinds, images = Counter(), []

    def walk(element) -> bool:
        """Counts ``element`` and what is under it; whether a /Figure is among them."""
        element = element.get_object()
        kind = element.get("/S")
        kinds[kind] += 1
        kids = element.get("/K")
        kids = [] if kids is None else kids if isinstance(kids, list) else [kids]
        figure_inside = False
        for kid in kids:
            kid = kid.get_object() if hasattr(kid, "get_object") else kid
            if hasattr(kid, "get") and kid.get("/Type") not in ("/MCR", "/OBJR"):
                figure_inside |= walk(kid)
        if kind == "/Figure" and not figure_inside:
            images.append(str(element.get("/Alt") or ""))
        return figure_inside or kind == "/Figure"

    top = root["/StructTreeRoot"].get_object()["/K"]
    for element in top if isinstance(top, list) else [top]:
        walk(element)
    return {"kinds": kinds, "images": images}
