"""Print the built book as one A4 PDF: title page, contents with page numbers, every page of the book.

Route: the built HTML pages (``make book``) are printed by the system Chromium through Playwright, the same
browser and driver the browser tests use, and joined with pypdf.  Why not the alternatives:

* Jupyter Book 1's ``pdfhtml`` builder prints through pyppeteer, which downloads its own Chromium on first
  use -- this machine (and CI) reaches only the package registries;
* ``pdflatex``/``xelatex`` needs a TeX distribution of ~1 GB with Cyrillic fonts, and would typeset the
  notebooks' HTML outputs (tables, worked solutions) poorly or not at all;
* printing the HTML keeps the formulas exactly as MathJax sets them on the pages, the figures, the tables,
  and the print rules of ``book/_static/gyrolab.css`` (no navigation, no code inputs, one variant per task).

Chromium cannot number pages across documents nor fill a table of contents with page numbers (CSS
``target-counter`` is not supported), so the book is printed in two passes: each page of the table of
contents first (every chapter starts on a new sheet because each is its own document), then the title and
contents sheets from the page counts, then a transparent overlay of page numbers (also printed by Chromium)
merged onto every page but the title.  The contents and the PDF's outline (bookmarks) go down to the sections and
the tasks (h1–h3): each heading's text as its page shows it, its sheet from the page's tagged structure (Chromium's
own outline loses the spaces where a heading wraps and repeats a wrapped heading, so it is not used).  The PDF has
``/Lang (uk)`` and the pages' logical structure for screen readers (each page printed tagged, the trees grafted
into one: :class:`_Structure`).  On paper a lead-in stays with what it introduces and a table too wide to read
is printed in parts (``_PAPER_JS``).

Usage (``make pdf`` runs the first; the second prints what a teacher hands out and keeps)::

    python book/_pdf/print_book.py book _build/html _build/pdf/gyrolab.pdf
    python book/_pdf/print_book.py sheets ЛА-31/ ЛА-31-друк/

The book is written to a temporary file beside the target and moved into place at the end; the target
must be a ``.pdf`` file that is not inside the book's sources.  The sheets and the key are one unit, written through
:func:`gyrolab.core.folders.output_folder` (both or neither; a disk error is one Ukrainian line, status 1).
"""

from __future__ import annotations

import argparse
import functools
import html
import http.server
import os
import pathlib
import sys
import tempfile
import threading
from urllib.parse import urlparse

import yaml
from pypdf import PdfReader, PdfWriter
from pypdf.generic import (
    ArrayObject,
    BooleanObject,
    DictionaryObject,
    IndirectObject,
    NameObject,
    NumberObject,
    TextStringObject,
)

from gyrolab.core.folders import output_folder, system_message
from gyrolab.core.notation.words import counted
from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--font-render-hinting=none"]
#: The sheet and its margins (Chromium's units).  The page numbers sit in the bottom margin.
PAPER = {"format": "A4", "margin": {"top": "18mm", "bottom": "20mm", "left": "18mm", "right": "18mm"}}


#: The contents' name for the book's first page (whose own heading is the book's title).
INTRODUCTION = "Вступ"


class PrintError(RuntimeError):
    """The book cannot be printed as asked; the message says why."""


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # an access log is nobody's business here
        pass


def serve(directory: pathlib.Path) -> http.server.ThreadingHTTPServer:
    """A quiet HTTP server of ``directory`` on a free port of 127.0.0.1, in a daemon thread (``shutdown()`` ends it);
    the browser tests serve the built book with it too."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


_READY_JS = """async () => {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
    // a hidden variant's figure (loading="lazy", gyrolab/present/switch.py) is not printed and never loads: skip it
    const printed = [...document.images].filter(i => !(i.loading === 'lazy' && i.offsetParent === null));
    await Promise.all(printed.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
    await document.fonts.ready;
}"""


#: A sheet's printable width in CSS pixels (A4 less the margins): the pages are laid out at this width.
PRINT_WIDTH = round((210 - 2 * 18) / 25.4 * 96)

#: The smallest scale a table may be printed at (10,5 pt text becomes 7 pt): a table that would need less is printed
#: in parts, by groups of its columns, each with the table's first column (the variant) again.
MIN_TABLE_ZOOM = 0.67

#: Before the fitting below: a lead-in that ends with a colon («…(1.4):», «Дано:») stays on the sheet of what it
#: introduces; and a table too wide for MIN_TABLE_ZOOM is split into parts by groups of columns, cut only where no
#: cell spans the cut, each part as wide as the column allows at a readable size, its caption «(продовження)».
_PAPER_JS = """(minZoom) => {
    const main = document.querySelector('main') || document.body;
    for (const p of [...main.querySelectorAll('p')]) {
        if (!p.textContent.trim().endsWith(':')) continue;
        // a lead-in after a lead-in («Розв’язання:», «Період … (2.15*):»): the box the first made takes the next too
        const held = p.parentElement.classList.contains('gl-keep') && p === p.parentElement.lastElementChild;
        const from = held ? p.parentElement : p;
        let next = from.nextElementSibling;
        while (next && next.getClientRects().length === 0) next = next.nextElementSibling;  // not printed
        if (next) {  // in one box that is not broken (Chromium does not honour break-after: avoid before a flex
            // box, as MathJax's display formulas are here)
            let keep = from;
            if (!held) {
                keep = document.createElement('div');
                keep.className = 'gl-keep';
                keep.style.breakInside = 'avoid';
                p.before(keep);
                keep.append(p);
            }
            keep.append(next);
            continue;
        }
        // the paragraph ends its box (a notebook cell's output or its Markdown): what it introduces is the next cell's
        for (let e = p; e && e !== main; e = e === e.parentElement.lastElementChild ? e.parentElement : null) {
            e.style.breakAfter = 'avoid';
        }
    }
    const grid = (table) => {
        const occupied = [], rows = [];
        [...table.rows].forEach((tr, r) => {
            rows.push([]);
            let c = 0;
            for (const cell of tr.cells) {
                while ((occupied[r] || [])[c]) c++;
                const span = cell.colSpan || 1, down = cell.rowSpan || 1;
                rows[r].push({cell, col: c, span});
                for (let i = 0; i < down; i++) for (let j = 0; j < span; j++) (occupied[r + i] ||= [])[c + j] = true;
                c += span;
            }
        });
        return rows;
    };
    const right = main.getBoundingClientRect().right;
    for (const table of [...main.querySelectorAll('table')]) {
        if (table.closest('table') !== table || table.rows.length === 0) continue;  // a table in a table: its own
        const room = Math.min(table.parentElement.getBoundingClientRect().right, right)
            - table.getBoundingClientRect().left;
        const need = Math.max(table.scrollWidth, table.getBoundingClientRect().width);
        if (!(room > 0 && need * minZoom > room)) continue;
        const rows = grid(table);
        const n = Math.max(...rows.map(r => r.reduce((m, e) => Math.max(m, e.col + e.span), 0)));
        const widths = new Array(n).fill(0), cuts = new Array(n + 1).fill(true);
        for (const r of rows) for (const e of r) {
            if (e.span === 1) widths[e.col] = Math.max(widths[e.col], e.cell.getBoundingClientRect().width);
            for (let k = e.col + 1; k < e.col + e.span; k++) cuts[k] = false;
        }
        const stub = rows[0].length ? rows[0][0].span : 1;  // the first column: the variant, kept in every part
        if (!cuts[stub]) continue;
        const stubWidth = widths.slice(0, stub).reduce((x, y) => x + y, 0);
        const wide = (from, to) => stubWidth + widths.slice(from, to).reduce((x, y) => x + y, 0);
        const ends = [];
        for (let k = stub + 1; k < n; k++) if (cuts[k]) ends.push(k);
        ends.push(n);
        const groups = [];
        for (let start = stub; start < n;) {
            let end = null;
            for (const k of ends) {
                if (k <= start) continue;
                if (end === null || wide(start, k) * minZoom <= room) end = k; else break;
            }
            groups.push([start, end]);
            start = end;
        }
        if (groups.length < 2) continue;
        const caption = table.caption ? table.caption.textContent.trim() : '';
        let after = table;
        groups.forEach(([a, b], g) => {
            const part = table.cloneNode(true);
            grid(part).forEach(r => r.forEach(e => {
                const keep = e.col < stub || (e.col >= a && e.col + e.span <= b);
                if (!keep) e.cell.remove();
            }));
            if (g > 0) {
                const cap = part.caption || part.createCaption();
                cap.textContent = caption ? `${caption} (продовження)` : '(продовження таблиці)';
            }
            part.classList.add('gl-table-part');
            after.after(part);
            after = part;
        });
        table.remove();
    }
}"""

#: Before the paper pass, a display formula too wide for the column is set again by MathJax in lines (TeX's aligned),
#: from its own TeX, where it is an equation or a system of them — paper cannot scroll, and a formula scaled down to
#: the column's width is printed too small to read:
#:
#: * a chain «x = formula = values = result»: each «=» begins a line; one equation too wide, «sum = sum»
#:   (chapter 3's equations of motion), likewise, its sums broken as below;
#: * vectors equated, «[a₁; a₂; a₃] = [b₁; b₂; b₃]» (chapter 3's equations of motion in projections): one equation a
#:   row, «a₁ = b₁»; a symbol equal to a vector, «dK/dt = [v₁; v₂; v₃]»: «[dK/dt]₁ = v₁» …;
#: * a system already aligned: its equations as they are; a left side too long (a sum) is broken as well, and each
#:   right side follows on a line of its own;
#: * and a line still too wide: broken before a «+» or «−» outside any brackets, the rest indented, as often as it
#:   takes (measured on the typeset lines).
#:
#: What is still too wide after that (one product longer than the column) is scaled (``_FIT_JS``).
_BREAK_JS = r"""async () => {
    if (!(window.MathJax && MathJax.startup && MathJax.startup.document)) return 0;
    const main = document.querySelector('main') || document.body;
    const right = main.getBoundingClientRect().right;
    const doc = MathJax.startup.document;
    // the pieces of tex between the separators `at` finds outside braces and \left … \right
    const split = (tex, at) => {
        const parts = [];
        let depth = 0, start = 0;
        for (let i = 0; i < tex.length; i++) {
            const c = tex[i];
            if (c === '\\') {
                const word = /^\\[a-zA-Z]+/.exec(tex.slice(i));
                if (word && word[0] === '\\left') depth++;
                else if (word && word[0] === '\\right') depth--;
                else if (depth === 0 && tex[i + 1] === '\\' && at === 'row') {
                    parts.push(tex.slice(start, i));
                    start = i + 2;
                }
                i += word ? word[0].length - 1 : 1;
                continue;
            }
            if (c === '{') depth++;
            else if (c === '}') depth--;
            else if (depth === 0 && at === '=' && c === '=') { parts.push(tex.slice(start, i)); start = i + 1; }
            else if (depth === 0 && at === '&' && c === '&') { parts.push(tex.slice(start, i)); start = i + 1; }
            else if (depth === 0 && at === '+' && (c === '+' || c === '-') && tex.slice(start, i).trim()) {
                parts.push(tex.slice(start, i)); start = i;
            }
        }
        parts.push(tex.slice(start));
        return parts.map(p => p.trim());
    };
    const vector = (part) => {  // the rows of a column vector, or null
        const m = /^\\left\[\\begin\{matrix\}([\s\S]*)\\end\{matrix\}\\right\]$/.exec(part);
        if (!m || /\\begin\{matrix\}/.test(m[1])) return null;
        const rows = split(m[1], 'row');
        return rows.some(r => split(r, '&').length > 1) ? null : rows;
    };
    const equations = (tex) => {  // [lhs, [rhs, …]] of each equation of tex, or null
        if (/\\(tag|label)\b/.test(tex)) return null;  // a numbered formula cannot be set as an aligned block
        tex = tex.trim().replace(/^\\begin\{split\}([\s\S]*)\\end\{split\}$/, '$1').trim();
        const aligned = /^\\begin\{aligned\}([\s\S]*)\\end\{aligned\}$/.exec(tex);
        if (aligned) {
            const rows = split(aligned[1], 'row').map(r => split(r.replace(/&=/g, '='), '='));
            return rows.every(r => r.length >= 2 && r.every(p => p)) ? rows.map(r => [r[0], r.slice(1)]) : null;
        }
        if (/\\begin\{(?!matrix)|\\\\(?![^]*\\end\{matrix\})/.test(tex)) return null;
        const parts = split(tex, '=');
        if (parts.length < 2 || parts.some(p => !p)) return null;
        const vectors = parts.map(vector);
        const n = vectors[1] ? vectors[1].length : 0;
        if (n > 1 && vectors.slice(1).every(v => v && v.length === n) && (!vectors[0] || vectors[0].length === n)) {
            return [...Array(n).keys()].map(i => [
                vectors[0] ? vectors[0][i] : `\\left[${parts[0]}\\right]_{${i + 1}}`,
                vectors.slice(1).map(v => v[i]),
            ]);
        }
        if (vectors.some(v => v)) return null;
        return [[parts[0], parts.slice(1)]];  // a chain, or one equation (its sums broken below)
    };
    const set = (lines) => '\\begin{aligned}' + lines.map((line, n) => {
        const chunks = [];
        const size = line.terms.join(' ').length / line.groups;
        let chunk = [];
        for (const term of line.terms) {
            if (chunk.length && chunks.length < line.groups - 1 && chunk.join(' ').length + term.length / 2 > size) {
                chunks.push(chunk); chunk = [];
            }
            chunk.push(term);
        }
        chunks.push(chunk);
        line.chunks = chunks.length;
        const text = chunks.map((c, k) => (k ? '&\\quad {} ' : line.head) + c.join(' ')).join(' \\\\ ');
        return n === 0 ? text : (line.equation ? ' \\\\[0.6em] ' : ' \\\\ ') + text;  // a gap between equations
    }).join('') + '\\end{aligned}';
    const width = (cell) => {
        let left = Infinity, end = -Infinity;
        for (const e of cell.querySelectorAll('*')) {
            const r = e.getBoundingClientRect();
            if (r.width > 0) { left = Math.min(left, r.left); end = Math.max(end, r.right); }
        }
        return end > left ? end - left : 0;
    };
    let broken = 0;
    for (const e of [...main.querySelectorAll('mjx-container[display="true"]')]) {
        if (e.getClientRects().length === 0) continue;  // not printed (a hidden variant)
        const inner = e.querySelector(':scope > mjx-math') || e;
        const room = Math.min(e.parentElement.getBoundingClientRect().right, right) - e.getBoundingClientRect().left;
        const need = Math.max(inner.scrollWidth, inner.getBoundingClientRect().width);
        if (!(room > 0 && need > room + 1)) continue;
        const items = doc.getMathItemsWithin(e);
        if (items.length !== 1) continue;
        const found = equations(items[0].math);
        if (!found) continue;
        const lines = [];
        for (const [lhs, rhs] of found) {
            const first = lines.length;
            if (lhs.length <= 80) {  // a short left side: the «=» aligned under each other
                rhs.forEach((piece, k) => {
                    lines.push({head: (k ? '' : lhs) + ' &= ', terms: split(piece, '+'), groups: 1});
                });
            } else {  // a long one (a sum): broken too, each right side after it on a line of its own
                lines.push({head: '& ', terms: split(lhs, '+'), groups: 1});
                rhs.forEach(piece => lines.push({head: '&\\quad = ', terms: split(piece, '+'), groups: 1}));
            }
            if (found.length > 1) lines[first].equation = true;
        }
        let node = e;
        for (let pass = 0; pass < 6; pass++) {
            const next = document.createElement('span');
            next.textContent = '\\[' + set(lines) + '\\]';
            MathJax.typesetClear([node]);
            node.replaceWith(next);
            node = next;
            await MathJax.typesetPromise([node]);
            const rows = [...node.querySelectorAll('mjx-mtr')];
            const total = lines.reduce((n, l) => n + l.chunks, 0);
            if (rows.length !== total) break;  // not laid out as asked: leave it to the scaling
            const left = node.getBoundingClientRect().left;
            let row = 0, again = false;
            for (const line of lines) {
                const wide = rows.slice(row, row + line.chunks).some(tr => {
                    const cells = tr.querySelectorAll(':scope > mjx-mtd');
                    const last = cells[cells.length - 1];
                    return last.getBoundingClientRect().left + width(last) - left > room + 1;
                });
                row += line.chunks;
                if (wide && line.groups < line.terms.length) { line.groups++; again = true; }
            }
            if (!again) break;
        }
        broken++;
    }
    return broken;
}"""

#: What does not fit the sheet's width is scaled down to fit (a scrolling box cannot scroll on paper):
#: display formulas, tables, code and images wider than the column, and paragraphs and list items whose
#: inline formulas run past its edge.
_FIT_JS = """() => {
    const main = document.querySelector('main') || document.body;
    const right = main.getBoundingClientRect().right;
    for (const e of main.querySelectorAll('mjx-container[display="true"], table, pre, img, li, p')) {
        if (e.closest('[style*="zoom"]')) continue;
        const inner = e.matches('mjx-container') ? (e.querySelector(':scope > mjx-math') || e) : e;
        const box = e.getBoundingClientRect();
        const room = Math.min(e.parentElement.getBoundingClientRect().right, right) - box.left;
        const need = Math.max(inner.scrollWidth, inner.getBoundingClientRect().width);
        if (room > 0 && need > room + 1) { e.style.zoom = (room / need).toFixed(3); }
    }
}"""


def _local_only(route):
    host = urlparse(route.request.url).hostname
    if route.request.url.startswith(("data:", "blob:", "file:")) or host in ("127.0.0.1", "localhost"):
        route.continue_()
    else:  # the book is offline; nothing is fetched from elsewhere, not even for printing
        route.abort()


#: The headings a sheet prints (h1–h3 of the page's main text that are shown: a hidden variant's are not), each as
#: ``[level, text]`` in the page's order, the permalink sign left out: the contents' and the bookmarks' entries.
_HEADINGS_JS = """() => {
    const main = document.querySelector('main') || document.body;
    return [...main.querySelectorAll('h1, h2, h3')].filter(h => h.getClientRects().length > 0).map(h => {
        const copy = h.cloneNode(true);
        copy.querySelectorAll('.headerlink, .toc-backref').forEach(a => a.remove());
        return [Number(h.tagName[1]), copy.textContent.replace(/\\s+/g, ' ').trim()];
    });
}"""


def _print_url(context, url: str, path: pathlib.Path) -> tuple[str, list]:
    """Print one page of the book to ``path``; its title and its printed headings (:data:`_HEADINGS_JS`)."""
    page = context.new_page()
    page.route("**/*", _local_only)
    page.goto(url, wait_until="load", timeout=60000)
    page.evaluate(_READY_JS)
    title = page.evaluate("(document.querySelector('main h1') || {}).textContent || document.title")
    page.emulate_media(media="print")
    page.evaluate(_BREAK_JS)
    page.evaluate(_PAPER_JS, MIN_TABLE_ZOOM)
    page.evaluate(_FIT_JS)
    headings = page.evaluate(_HEADINGS_JS)
    page.pdf(path=str(path), print_background=True, tagged=True, **PAPER)  # tagged: the structure for screen readers
    page.close()
    return " ".join(title.replace("#", "").split()), headings


def _kids(element) -> list:
    kids = element.raw_get("/K") if "/K" in element else None
    kids = kids.get_object() if isinstance(kids, IndirectObject) else kids
    return [] if kids is None else list(kids) if isinstance(kids, ArrayObject) else [kids]


def _first_content(element, inherited=None):
    """``(page reference, marked-content id)`` of a structure element's first content — a marked-content id on the
    element's /Pg (or the /Pg it inherits), a marked-content reference, a kid element's — or None."""
    page = element.raw_get("/Pg") if "/Pg" in element else inherited
    for kid in _kids(element):
        kid = kid.get_object() if isinstance(kid, IndirectObject) else kid
        if isinstance(kid, int) and isinstance(page, IndirectObject):
            return page, int(kid)
        if isinstance(kid, DictionaryObject) and kid.get("/Type") == "/MCR":
            return (kid.raw_get("/Pg") if "/Pg" in kid else page), int(kid["/MCID"])
        if isinstance(kid, DictionaryObject) and kid.get("/Type") != "/OBJR":
            found = _first_content(kid, page)
            if found is not None:
                return found
    return None


def _marked_texts(page) -> dict[int, str]:
    """The text a page shows inside each of its marked contents, by marked-content id (one pass over the page)."""
    stack, shown = [], {}
    properties = page["/Resources"].get("/Properties", {}) if "/Resources" in page else {}

    def before(operator, operands, *_):
        if operator == b"BDC":
            tag = operands[1]
            tag = properties.get(tag, {}) if isinstance(tag, NameObject) else tag
            stack.append(tag.get("/MCID") if isinstance(tag, DictionaryObject) else None)
        elif operator == b"BMC":
            stack.append(None)
        elif operator == b"EMC" and stack:
            stack.pop()

    def text(shown_text, *_):
        for mcid in stack:
            if mcid is not None:
                shown[mcid] = shown.get(mcid, "") + shown_text

    page.extract_text(visitor_operand_before=before, visitor_text=text)
    return shown


def _structure_tree(reader: PdfReader):
    """A printed page's structure tree (Chromium prints each page tagged), or :class:`PrintError`."""
    tree = reader.trailer["/Root"].get("/StructTreeRoot")
    if tree is None:
        raise PrintError("Chromium printed a page without its structure (tagged PDF)")
    return tree.get_object()


def heading_sheets(reader: PdfReader) -> list[tuple[int, int]]:
    """``(level, sheet index)`` of every heading H1–H3 of a tagged PDF's structure, in the structure's order (the
    page's): Chromium tags each printed ``<hN>`` as /HN.  A heading that Chromium moved to the next sheet (to keep it
    with what follows) is referenced on the sheet before, by a marked content that shows nothing there: it is on the
    next sheet."""
    pages = {page.indirect_reference.idnum: k for k, page in enumerate(reader.pages)}
    marked: dict[int, dict[int, str]] = {}  # each sheet's marked texts, read once
    found = []

    def walk(element):
        role = element.get("/S")
        if role in ("/H1", "/H2", "/H3"):
            content = _first_content(element)
            if content is None:
                raise PrintError(f"a heading {role[1:]} of the printed page has no text on any sheet")
            sheet = pages[content[0].idnum]
            if sheet not in marked:
                marked[sheet] = _marked_texts(reader.pages[sheet])
            if not marked[sheet].get(content[1], "").strip() and sheet + 1 < len(reader.pages):
                sheet += 1
            found.append((int(role[2]), sheet))
            return
        for kid in _kids(element):
            kid = kid.get_object() if isinstance(kid, IndirectObject) else kid
            if isinstance(kid, DictionaryObject) and kid.get("/Type") not in ("/MCR", "/OBJR"):
                walk(kid)

    walk(_structure_tree(reader))
    return found


def _number_tree(tree) -> list:
    """A PDF number tree's (key, value) pairs, its kids' too."""
    tree = tree.get_object()
    nums = tree.get("/Nums", [])
    pairs = [(int(nums[i]), nums[i + 1]) for i in range(0, len(nums), 2)]
    for kid in tree.get("/Kids", []):
        pairs += _number_tree(kid)
    return pairs


class _Structure:
    """The logical structure of the joined book (headings, paragraphs, lists, tables, figures with their alt text —
    what a screen reader follows), grafted from each page's tagged PDF: one /Document element per page of the book
    under the book's /StructTreeRoot, each page's parent-tree keys (its /StructParents and its links'
    /StructParent) moved past the previous pages'.  The title, contents and page numbers are untagged."""

    def __init__(self, writer: PdfWriter):
        self.writer = writer
        self.root = DictionaryObject({NameObject("/Type"): NameObject("/StructTreeRoot")})
        self.root_ref = writer._add_object(self.root)
        self.kids, self.nums, self.offset = ArrayObject(), ArrayObject(), 0

    def graft(self, reader: PdfReader, pages) -> None:
        tree = _structure_tree(reader)
        top = tree["/K"].get_object()
        for element in top if isinstance(top, ArrayObject) else [tree["/K"]]:
            copy = element.clone(self.writer)
            copy.get_object()[NameObject("/P")] = self.root_ref
            self.kids.append(copy if isinstance(copy, IndirectObject) else self.writer._add_object(copy))
        for key, value in _number_tree(tree["/ParentTree"]):
            self.nums += [NumberObject(key + self.offset), value.clone(self.writer)]
        for page in pages:
            if "/StructParents" in page:
                page[NameObject("/StructParents")] = NumberObject(int(page["/StructParents"]) + self.offset)
            for annotation in page.get("/Annots", None) or []:
                annotation = annotation.get_object()
                if "/StructParent" in annotation:
                    key = int(annotation["/StructParent"]) + self.offset
                    annotation[NameObject("/StructParent")] = NumberObject(key)
        self.offset += int(tree.get("/ParentTreeNextKey", 0))

    def close(self) -> None:
        self.root[NameObject("/K")] = self.kids
        self.root[NameObject("/ParentTree")] = self.writer._add_object(
            DictionaryObject({NameObject("/Nums"): self.nums})
        )
        self.root[NameObject("/ParentTreeNextKey")] = NumberObject(self.offset)
        self.writer._root_object[NameObject("/StructTreeRoot")] = self.root_ref
        self.writer._root_object[NameObject("/MarkInfo")] = DictionaryObject(
            {NameObject("/Marked"): BooleanObject(True)}
        )
        # what the pages' own trees held and the book's does not (each old root, its ID tree): not written
        self.writer.compress_identical_objects(remove_duplicates=False, remove_unreferenced=True)


def _print_html(context, text: str, path: pathlib.Path, *, paper=None) -> None:
    page = context.new_page()
    page.route("**/*", _local_only)
    page.set_content(text, wait_until="load")
    page.evaluate("document.fonts.ready")
    page.pdf(path=str(path), print_background=False, **(paper or PAPER))
    page.close()


_FRONT = """<!DOCTYPE html><html lang="uk"><head><meta charset="utf-8"><style>
  body {{ font-family: "DejaVu Sans", sans-serif; color: #222; }}
  .title {{ height: 240mm; display: flex; flex-direction: column; justify-content: center; text-align: center;
            page-break-after: always; }}
  .title h1 {{ font-size: 26pt; margin: 0 0 12mm; }} .title p {{ font-size: 12pt; margin: 0 12mm; line-height: 1.5; }}
  h2 {{ font-size: 18pt; margin: 0 0 8mm; }}
  ol {{ list-style: none; padding: 0; font-size: 12pt; }}
  li {{ display: flex; align-items: last baseline; margin: 0 0 1.6mm; break-inside: avoid; }}
  li.level-1 {{ font-weight: bold; margin-top: 4mm; }} li.level-1:first-child {{ margin-top: 0; }}
  li.level-2 {{ font-size: 10.5pt; padding-left: 6mm; }} li.level-3 {{ font-size: 9.5pt; padding-left: 12mm; }}
  li .name {{ flex: none; max-width: 85%; }} li .dots {{ flex: 1; border-bottom: 1px dotted #888; margin: 0 2mm; }}
  li .page {{ flex: none; }}
</style></head><body>
<section class="title"><h1>{title}</h1><p>{author}</p></section>
<section><h2>Зміст</h2><ol>{entries}</ol></section>
</body></html>"""


def _front_matter(title: str, author: str, entries) -> str:
    """The title sheet and the contents: ``entries`` are ``(level, name, sheet number)`` — a page of the book (1),
    its sections (2) and the tasks and topics within them (3)."""
    items = "".join(
        f'<li class="level-{level}"><span class="name">{html.escape(name)}</span><span class="dots"></span><span '
        f'class="page">{number}</span></li>'
        for level, name, number in entries
    )
    return _FRONT.format(title=html.escape(title), author=html.escape(author), entries=items)


def _numbers(count: int, first: int) -> str:
    """An HTML document of ``count`` empty A4 sheets, each with its page number at the bottom centre."""
    sheets = "".join(f'<div class="sheet"><span>{first + k}</span></div>' for k in range(count))
    return (
        "<!DOCTYPE html><html><head><meta charset='utf-8'><style>@page { size: A4; margin: 0; } "
        "body { margin: 0; font-family: 'DejaVu Sans', sans-serif; font-size: 10pt; color: #444; } "
        ".sheet { position: relative; width: 210mm; height: 297mm; page-break-after: always; overflow: hidden; } "
        ".sheet span { position: absolute; bottom: 9mm; left: 0; right: 0; text-align: center; }"
        "</style></head><body>" + sheets + "</body></html>"
    )


def _sections(name: str, headings: list, reader: PdfReader) -> list[tuple[int, str, int]]:
    """``(level, text, sheet index)`` of the sections (h2) and of the tasks and topics in them (h3) of one printed
    page: their texts as the page shows them, their sheets from the PDF's structure — the same headings in the same
    order, or the page cannot be listed (:class:`PrintError`)."""
    sheets = heading_sheets(reader)
    if [level for level, _ in headings] != [level for level, _ in sheets]:
        raise PrintError(
            f"{name}: the page shows headings of levels {[lv for lv, _ in headings]}, its PDF tags "
            f"{[lv for lv, _ in sheets]}; the contents cannot say where each is"
        )
    listed, shown = [], {}  # each sheet's text, without white space, read once
    for (level, text), (_, sheet) in zip(headings, sheets):
        if sheet not in shown:
            shown[sheet] = "".join(reader.pages[sheet].extract_text().split())
        if "".join(text.split())[:24] not in shown[sheet]:
            raise PrintError(f"{name}: the heading «{text[:60]}» is not on sheet {sheet + 1} of its page, as tagged")
        if level > 1:
            listed.append((level, text, sheet))
    return listed


def print_book(built: pathlib.Path, out: pathlib.Path, *, root: pathlib.Path = ROOT) -> dict:
    """Print the built book at ``built`` (``_build/html``) to ``out``; returns what was printed (for the summary)."""
    from playwright.sync_api import sync_playwright  # deferred: Playwright starts a driver process on import

    built, out = pathlib.Path(built).resolve(), pathlib.Path(out).resolve()
    if not (built / "index.html").is_file():
        raise PrintError(f"no built book at {built} (build it first: make book)")
    if out.suffix.lower() != ".pdf":
        raise PrintError(f"the output must be a .pdf file, got {out}")
    for source in (root / "book", root / "gyrolab", root / "tests"):
        if out.is_relative_to(source):
            raise PrintError(f"refusing to write the PDF into the sources ({source}); choose a path under _build/")
    if out.exists() and out.is_dir():
        raise PrintError(f"{out} is a folder, not a .pdf file")
    if not pathlib.Path(CHROMIUM).exists():
        raise PrintError(f"no Chromium at {CHROMIUM}: apt-get install chromium (or set CHROMIUM)")
    config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8"))
    pages = toc_pages(root)
    out.parent.mkdir(parents=True, exist_ok=True)
    server = serve(built)
    base = f"http://127.0.0.1:{server.server_address[1]}"
    with tempfile.TemporaryDirectory(prefix=".print-", dir=out.parent) as tmp, sync_playwright() as p:
        tmp = pathlib.Path(tmp)
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        context = browser.new_context(locale="uk-UA", viewport={"width": PRINT_WIDTH, "height": 1000})
        parts = []
        for k, name in enumerate(pages):
            if not (built / f"{name}.html").is_file():
                raise PrintError(f"the built book has no page {name}.html (is the build complete?)")
            path = tmp / f"{k:02d}.pdf"
            title, headings = _print_url(context, f"{base}/{name}.html", path)
            reader = PdfReader(path)
            # the root page's heading is the book's title, which the title sheet already shows
            parts.append((INTRODUCTION if k == 0 else title, _sections(name, headings, reader), reader))
        # the front matter: the title sheet, then the contents, as many sheets as its entries take
        front_pages = 2
        for _ in range(4):
            entries, number = [], front_pages + 1
            for title, sections, reader in parts:
                entries.append((1, title, number))
                entries += [(level, text, number + sheet) for level, text, sheet in sections]
                number += len(reader.pages)
            front = tmp / "front.pdf"
            _print_html(context, _front_matter(config["title"], config.get("author", ""), entries), front)
            front_reader = PdfReader(front)
            if len(front_reader.pages) == front_pages:
                break
            front_pages = len(front_reader.pages)  # the numbers moved: print the contents again with them
        else:
            raise PrintError(f"the contents' sheet count does not settle (last {front_pages})")
        total = number - 1
        numbers = tmp / "numbers.pdf"
        _print_html(
            context,
            _numbers(total - 1, 2),
            numbers,
            paper={"format": "A4", "margin": {"top": "0", "bottom": "0", "left": "0", "right": "0"}},
        )
        number_reader = PdfReader(numbers)
        browser.close()

        writer = PdfWriter()
        for page in front_reader.pages:
            writer.add_page(page)
        starts = []
        structure = _Structure(writer)
        for title, sections, reader in parts:
            starts.append((title, len(writer.pages)))
            for page in reader.pages:
                writer.add_page(page)
            structure.graft(reader, writer.pages[starts[-1][1] :])
        structure.close()
        for k in range(1, len(writer.pages)):  # every sheet but the title gets its number
            writer.pages[k].merge_page(number_reader.pages[k - 1])
        writer.add_outline_item(title="Зміст", page_number=1)
        for (title, index), (_, sections, _) in zip(starts, parts):
            chapter = writer.add_outline_item(title=title, page_number=index, is_open=False)
            section = chapter
            for level, text, sheet in sections:
                parent = chapter if level == 2 else section
                item = writer.add_outline_item(title=text, page_number=index + sheet, parent=parent, is_open=False)
                if level == 2:
                    section = item
        writer.add_metadata(
            {
                "/Title": config["title"],
                "/Author": config.get("author", ""),
                "/Creator": "gyrolab book/_pdf/print_book.py (Chromium, pypdf)",
            }
        )
        writer._root_object[NameObject("/Lang")] = TextStringObject("uk")
        partial = tmp / "book.pdf"
        with open(partial, "wb") as f:
            writer.write(f)
        os.replace(partial, out)
    server.shutdown()
    return {
        "pages": total,
        "chapters": [(t, i + 1) for t, i in starts],
        "headings": sum(len(sections) for _, sections, _ in parts),
    }


#: What ``sheets`` prints from an ``assign`` folder, and the PDF each becomes: the students' sheets (one per
#: sheet of paper, as ``sheets.html`` lays them out) and the answer key.  Two files, so the key never has to be
#: printed with, or sent beside, the sheets.
TEACHER_PRINTS = {"для_студентів/sheets.html": "аркуші_студентів.pdf", "для_викладача/key.html": "ключ_відповідей.pdf"}


#: The manifest's ``what`` of a folder ``sheets`` wrote (:func:`gyrolab.core.folders.output_folder`).
SHEETS_WHAT = "print_book sheets"


def _render_sheets(sources: dict) -> dict:
    """Each of ``sources`` (a path in the ``assign`` folder → the PDF's name) printed by Chromium: name → bytes."""
    from playwright.sync_api import sync_playwright  # deferred: Playwright starts a driver process on import

    printed = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        context = browser.new_context(locale="uk-UA", viewport={"width": PRINT_WIDTH, "height": 1000})
        for path, name in sources.items():
            page = context.new_page()
            page.route("**/*", _local_only)
            page.goto(path.as_uri(), wait_until="load", timeout=60000)
            page.evaluate(_READY_JS)
            page.emulate_media(media="print")
            page.evaluate(_FIT_JS)
            printed[name] = page.pdf(print_background=True, **PAPER)
            page.close()
        browser.close()
    return printed


def print_sheets(
    assignment: pathlib.Path, out: pathlib.Path, *, root: pathlib.Path = ROOT, render=None
) -> list[pathlib.Path]:
    """Print an ``assign`` folder's sheets and key (:data:`TEACHER_PRINTS`) as A4 PDFs into the folder ``out``.

    The two PDFs are one unit: both are printed first, written into a staging folder and swapped in together at the
    end (:func:`gyrolab.core.folders.output_folder`), so that ``out`` holds both of one assignment or is as it was —
    never new sheets beside an old key.  ``out`` may be new, empty, or an earlier output of this command (replaced;
    the teacher's own files in it stay); it may not be, lie in or hold the ``assign`` folder (whose files ``assign
    --overwrite`` manages) or one of the project's folders.  ``render`` prints (Chromium by default; a test passes
    its own).

    Raises
    ------
    PrintError
        The ``assign`` folder is not one, or there is no Chromium (Ukrainian message).
    OutputRefused, FileExistsError, NotADirectoryError, OSError
        From the folder writer: a refused ``out``, a full or read-only disk (``out`` then as it was).
    """
    assignment, out = pathlib.Path(assignment).resolve(), pathlib.Path(out).resolve()
    sources = {assignment / rel: name for rel, name in TEACHER_PRINTS.items()}
    missing = [rel for rel in TEACHER_PRINTS if not (assignment / rel).is_file()]
    if missing:
        raise PrintError(
            f"{assignment} — не тека, яку записала команда assign: немає {', '.join(missing)} (запишіть її командою "
            "python -m gyrolab assign)"
        )
    if out == assignment or out.is_relative_to(assignment) or assignment.is_relative_to(out):
        raise PrintError(
            f"друкуйте в теку поруч із текою assign, а не в {out} (файлами теки assign керує assign --overwrite)"
        )
    for source in (root / "book", root / "gyrolab", root / "tests"):
        if out.is_relative_to(source):
            raise PrintError(f"у джерела проєкту ({source}) нічого не записано: виберіть теку поза ними")
    if render is None and not pathlib.Path(CHROMIUM).exists():
        raise PrintError(
            f"немає Chromium у {CHROMIUM}: встановіть його (apt-get install chromium) або вкажіть CHROMIUM"
        )
    with output_folder(out, overwrite=True, what=SHEETS_WHAT) as folder:  # refused before anything is printed
        for name, data in (render or _render_sheets)(sources).items():
            folder.write_bytes(name, data)
    return [out / name for name in TEACHER_PRINTS.values()]


def _one_line(exc: BaseException) -> str:
    """An error as one line: an operating system's by the file and what happened, in Ukrainian."""
    if isinstance(exc, OSError) and exc.errno is not None:
        text = system_message(exc)
        return f"{exc.filename}: {text}" if exc.filename else text
    return " ".join(str(exc).split())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        description="Print the built book as one A4 PDF, or an assign folder's sheets and key."
    )
    commands = parser.add_subparsers(dest="command")
    book = commands.add_parser("book", help="the built book (make book) as one PDF (what make pdf runs)")
    book.add_argument("built", type=pathlib.Path, help="the built HTML book, e.g. _build/html")
    book.add_argument("out", type=pathlib.Path, help="the PDF to write, e.g. _build/pdf/gyrolab.pdf")
    sheets = commands.add_parser("sheets", help="an assign folder's sheets and answer key as two PDFs")
    sheets.add_argument("assignment", type=pathlib.Path, help="the folder python -m gyrolab assign wrote, e.g. ЛА-31/")
    sheets.add_argument("out", type=pathlib.Path, help="a new folder beside it for the PDFs, e.g. ЛА-31-друк/")
    args = parser.parse_args(argv)
    try:
        if args.command == "sheets":
            for path in print_sheets(args.assignment, args.out):
                print(f"{path}: {counted(len(PdfReader(path).pages), 'сторінка')}")
            return 0
        if args.command != "book":
            parser.error("choose book or sheets")
        summary = print_book(args.built, args.out)
    except PrintError as exc:
        print(f"print_book: {exc}", file=sys.stderr)
        return 2
    except (ValueError, OSError) as exc:  # the folder writer's refusals, a full or read-only disk: one line
        print(f"print_book: помилка: {_one_line(exc)}", file=sys.stderr)
        return 1
    print(f"{args.out}: {summary['pages']} pages, {len(summary['chapters'])} parts")
    return 0


if __name__ == "__main__":
    sys.exit(main())
