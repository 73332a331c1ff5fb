"""HTML as gyrolab writes it: escaping, a table (header, rows, marked cells, caption), a standalone page.

The one writer of HTML markup for the views and reports of :mod:`gyrolab.present` and the teaching tools' pages
(the key, the gradebook, the sheets).  Text is escaped once, here (:func:`escape`); markup that is already HTML is
passed as :class:`Markup` and kept as it is.  A table is a list of rows, each a list of cells: a ``str`` is text
(escaped), a :class:`Markup` is HTML, a :func:`cell` is a cell with attributes (a row's heading, a span, a class).
Attributes are written in the quote the caller names (``'`` or ``"``), so every page keeps the bytes it has.

Examples
--------
>>> table(["планета", "g, м/с²"], [["Земля", "9,81"], ["Марс", "3,7 <"]], marks={(1, 1)}, caption="g")
"<table class='gl-table'><caption>g</caption><thead><tr><th>планета</th><th>g,
м/с²</th></tr></thead><tbody><tr><td>Земля</td><td>9,81</td></tr><tr><td>Марс</td><td class='gl-diff'><b>3,7
&lt;</b></td></tr></tbody></table>"
>>> row([cell("1", rowspan=2), Markup("<b>x</b>")], end="\\n")
'<tr><td rowspan="2">1</td><td><b>x</b></td></tr>\\n'
>>> head, tail = page_halves("Ключ", style="p{}")
>>> head + "<p>x</p>" + tail == page("Ключ", "<p>x</p>", style="p{}")
True
"""

from __future__ import annotations

import html as _html
from collections.abc import Iterable, Mapping

__all__ = [
    "Markup",
    "escape",
    "attributes",
    "element",
    "cell",
    "row",
    "table_open",
    "TABLE_CLOSE",
    "table",
    "page",
    "page_halves",
]

#: What ends a table :func:`table_open` began (after its rows).
TABLE_CLOSE = "</tbody></table>"


class Markup(str):
    """Text that is already HTML: :func:`escape` and the cells of :func:`table` keep it as it is.

    >>> escape(Markup("<b>1</b>")), escape("<b>1</b>")
    ('<b>1</b>', '&lt;b&gt;1&lt;/b&gt;')
    """


class _Cell(Markup):
    """A cell :func:`cell` wrote: a row takes it as it is."""


class _Row(Markup):
    """A row :func:`row` wrote: a table takes it as it is."""


def escape(text) -> str:
    """``text`` (any object, as ``str``) with ``& < > " '`` escaped — unless it is :class:`Markup`.

    >>> escape("a & «b» 'c'"), escape(3)
    ('a &amp; «b» &#x27;c&#x27;', '3')
    """
    return text if isinstance(text, Markup) else _html.escape(str(text))


def attributes(values: Mapping | None = None, quote: str = '"') -> str:
    """HTML attributes (each after a space), their values escaped, in ``quote``; ``None`` and ``False`` values left out.

    >>> attributes({"class": "gl-agree", "id": None}, quote="'"), attributes({"colspan": 2})
    (" class='gl-agree'", ' colspan="2"')
    """
    if quote not in ("'", '"'):
        raise ValueError(f"an attribute's quote is ' or \", got {quote!r}")
    return "".join(
        f" {name}={quote}{escape(value)}{quote}"
        for name, value in (values or {}).items()
        if value is not None and value is not False
    )


def _named(attrs: dict) -> dict:
    """Keyword attributes by their HTML names: ``class_`` is ``class``."""
    return {name.rstrip("_"): value for name, value in attrs.items()}


def element(tag: str, content="", *, quote: str = '"', **attrs) -> Markup:
    """An element ``<tag …>content</tag>``: ``content`` text (escaped) or :class:`Markup` (kept), ``attrs`` as in
    :func:`cell`.

    >>> element("p", "a < b"), element("ul", Markup(element("li", "x")), class_="gl")
    ('<p>a &lt; b</p>', '<ul class="gl"><li>x</li></ul>')
    """
    return Markup(f"<{tag}{attributes(_named(attrs), quote)}>{escape(content)}</{tag}>")


def cell(content, *, header: bool = False, quote: str = '"', **attrs) -> Markup:
    """A table cell: ``<td>`` (``<th>`` with ``header``) around ``content`` — text escaped, :class:`Markup` kept —
    with ``attrs`` (``class_`` for ``class``) in ``quote``.

    >>> cell("a<b", header=True, colspan=2), cell(Markup("<b>1</b>"), class_="gl-bad", quote="'")
    ('<th colspan="2">a&lt;b</th>', "<td class='gl-bad'><b>1</b></td>")
    """
    return _Cell(element("th" if header else "td", content, quote=quote, **attrs))


def _cells(cells: Iterable, header: bool) -> str:
    """A row's cells: a :func:`cell` as it is, any other item as a plain cell of its text (or Markup)."""
    return "".join(c if isinstance(c, _Cell) else cell(c, header=header) for c in cells)


def row(cells: Iterable, *, header: bool = False, end: str = "", quote: str = '"', **attrs) -> Markup:
    """A table row ``<tr>`` of ``cells`` (``<th>`` cells with ``header``), then ``end`` (a newline, in a page written
    row by row); ``attrs`` as in :func:`cell`.

    >>> row(["a", cell("b", header=True)], id="r-1", quote="'")
    "<tr id='r-1'><td>a</td><th>b</th></tr>"
    """
    return _Row(f"<tr{attributes(_named(attrs), quote)}>{_cells(cells, header)}</tr>{end}")


def table_open(
    header: Iterable = (),
    *,
    caption: str = "",
    class_: str | None = "gl-table",
    quote: str = "'",
    header_rows: Iterable | None = None,
) -> Markup:
    """A table up to its first row: ``<table>``, its ``caption`` (text), its head — one row of ``header`` cells, or
    several rows, ``header_rows`` — and ``<tbody>``; its class ``class_`` (None: none) in ``quote``.  For a page
    written row by row: the rows (:func:`row`) follow, then :data:`TABLE_CLOSE`.

    >>> table_open(["№", "ПІБ"], class_=None) + row(["1", "Ann"], end="\\n") + TABLE_CLOSE
    '<table><thead><tr><th>№</th><th>ПІБ</th></tr></thead><tbody><tr><td>1</td><td>Ann</td></tr>\\n</tbody></table>'
    """
    heads = [header] if header_rows is None else list(header_rows)
    top = f"<caption>{escape(caption)}</caption>" if caption else ""
    return Markup(
        f"<table{attributes({'class': class_}, quote)}>{top}<thead>"
        f"{''.join(row(r, header=True) for r in heads)}</thead><tbody>"
    )


def table(
    header: Iterable,
    rows: Iterable,
    *,
    marks: Iterable = (),
    caption: str = "",
    class_: str | None = "gl-table",
    quote: str = "'",
    header_rows: Iterable | None = None,
) -> Markup:
    """A whole table: :func:`table_open`'s head (``header`` or ``header_rows``, ``caption``, ``class_``, ``quote``), a
    body of ``rows``, :data:`TABLE_CLOSE`.

    A cell is text (escaped), :class:`Markup` (kept), or a :func:`cell`; a row is a list of cells or a :func:`row`.
    ``marks``, ``(row, column)`` positions in ``rows``, are the cells set apart: bold, class ``gl-diff`` (in ``quote``).

    >>> table([], [["1"]], header_rows=[[cell("x", header=True, rowspan=2)]], class_="gl-compare", quote='"')
    '<table class="gl-compare"><thead><tr><th rowspan="2">x</th></tr></thead><tbody><tr><td>1</td></tr></tbody></table>'
    """
    marked = set(marks)
    body = []
    for i, r in enumerate(rows):
        if isinstance(r, _Row):
            body.append(r)
            continue
        cells = [
            cell(Markup(f"<b>{escape(c)}</b>"), class_="gl-diff", quote=quote) if (i, j) in marked else c
            for j, c in enumerate(r)
        ]
        body.append(row(cells))
    head = table_open(header, caption=caption, class_=class_, quote=quote, header_rows=header_rows)
    return Markup(f"{head}{''.join(body)}{TABLE_CLOSE}")


def page(title: str, body: str = "", *, style: str = "", head: str = "", lang: str = "uk") -> str:
    """A standalone HTML page (UTF-8, in ``lang``): its ``title`` (text), ``style`` (CSS) and any more ``head``
    markup (after the style), and ``body`` (HTML), each on lines of their own.

    >>> print(page("T", "<p>x</p>", style="p{}"))
    <!DOCTYPE html>
    <html lang="uk">
    <head>
    <meta charset="utf-8">
    <title>T</title>
    <style>p{}</style>
    </head>
    <body>
    <p>x</p>
    </body>
    </html>
    <BLANKLINE>
    """
    return (
        f'<!DOCTYPE html>\n<html lang="{escape(lang)}">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{escape(title)}</title>\n<style>{style}</style>\n{head}</head>\n<body>\n{body}\n</body>\n</html>\n"
    )


def page_halves(title: str, **options) -> tuple[str, str]:
    """:func:`page` before and after its body, for a page written piece by piece (``options`` as :func:`page`'s).

    >>> page_halves("T", style="")[1]
    '\\n</body>\\n</html>\\n'
    """
    head, _, tail = page(title, "\0", **options).partition("\0")
    return head, tail
