"""The base of every view and report: a title, a plain-text form, and a form for the page (Markdown or HTML).

Every object :mod:`gyrolab.present` shows — a worked solution, a comparison table, a report, a simulation's table,
an animation — derives from :class:`View`:

* :meth:`View.title` — what it shows, in words (``""`` for none);
* :meth:`View._text` — its plain text: its ``repr``, which nbval compares, the stream and the CLI print;
* :meth:`MarkdownView._markdown` (Markdown with LaTeX) or :meth:`HtmlView._html` — what the page shows, as IPython's
  ``_repr_markdown_`` / ``_repr_html_``.

The parts they share are written here once: a title in bold (:meth:`View.heading`), a Markdown table
(:func:`markdown_table`), a plain-text table of aligned columns (:func:`text_table`); HTML tables are
:func:`gyrolab.present.html.table`'s.  :class:`TaskView` is a view of one variant of a task (or of the whole task).

Examples
--------
>>> class Greeting(MarkdownView):
...     def title(self): return "Вітання"
...     def _text(self): return f"{self.title()}: добрий день"
...     def _markdown(self): return f"{self.heading()}\\n\\n{markdown_table(['хто', 'що'], [['усі', 'a|b']])}"
>>> Greeting()
Вітання: добрий день
>>> print(Greeting()._repr_markdown_())
**Вітання**
<BLANKLINE>
| хто | що |
|---|---|
| усі | a\\|b |
"""

from __future__ import annotations

from gyrolab.core.task import Solution, Task

__all__ = ["View", "MarkdownView", "HtmlView", "TaskView", "markdown_table", "text_table"]


class View:
    """What every view and report is: a :meth:`title`, a plain text (:meth:`_text`, its ``repr``) and a page form
    (:class:`MarkdownView` or :class:`HtmlView`)."""

    def title(self) -> str:
        """What the view shows, in words: the first line of its text and its heading on the page (``""``: none)."""
        return ""

    def heading(self) -> str:
        """The title as the page's Markdown writes it, in bold."""
        return f"**{self.title()}**"

    def _text(self) -> str:
        """The plain text: Unicode symbols, no markup."""
        raise NotImplementedError(f"{type(self).__name__} has no plain text")

    def __repr__(self) -> str:
        return self._text()


class MarkdownView(View):
    """A view the page shows as Markdown with LaTeX (:meth:`_markdown`)."""

    def _markdown(self) -> str:
        raise NotImplementedError(f"{type(self).__name__} has no Markdown")

    def _repr_markdown_(self) -> str:
        return self._markdown()


class HtmlView(View):
    """A view the page shows as HTML (:meth:`_html`)."""

    def _html(self) -> str:
        raise NotImplementedError(f"{type(self).__name__} has no HTML")

    def _repr_html_(self) -> str:
        return self._html()


class TaskView(MarkdownView):
    """A view of one variant of a task, or with ``solution`` None of the whole task."""

    def __init__(self, task: Task, solution: Solution | None):
        self.task, self.solution = task, solution


def markdown_table(header, rows, *, escape: bool = True) -> str:
    r"""A Markdown table: the ``header`` cells, a rule, a line per row; with ``escape``, a ``|`` in a cell is
    escaped (it would end the cell).

    >>> print(markdown_table(["a", "b"], [["1", "x|y"]]))
    | a | b |
    |---|---|
    | 1 | x\|y |
    """

    def line(cells) -> str:
        return "| " + " | ".join(c.replace("|", r"\|") if escape else c for c in cells) + " |"

    header = list(header)
    return "\n".join([line(header), "|" + "---|" * len(header), *(line(r) for r in rows)])


def text_table(rows) -> str:
    """Rows of plain text in aligned columns, two spaces apart, no trailing spaces (the first row is the header).

    >>> print(text_table([["планета", "g"], ["Земля", "9,81"]]))
    планета  g
    Земля    9,81
    """
    rows = [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows)
