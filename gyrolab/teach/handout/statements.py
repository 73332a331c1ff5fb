"""The statements of the book's tasks and the titles of its chapters, as the personal notebooks print them.

A statement is marked in the metadata of the markdown cell that holds it (CONTRIBUTING, «Marking a statement»):
``metadata["gyrolab"]["statements"] = [{"task": "2.8", "from": "**2.8.** Ротор", "to": "один від одного."}, …]``
— the statement is the cell's text from the first character of ``from`` to the last of ``to`` (statements may
overlap: «**2.9** — те саме…» extends 2.8's).  What a personal notebook shows is that text as the student edition
shows it (:func:`~gyrolab.teach.passes.student_edition.student_notebook`: solution spans dropped,
student notes shown, links to pages it does not ship pointed at the built book).

The package ships them (:data:`SHIPPED`, ``statements.json``): an installed gyrolab, which has no ``book/``, writes
the same personal notebooks as the checkout.  A maintainer who edits a statement regenerates the file::

    python -m gyrolab.teach.handout.statements book

and ``tests/test_statements.py`` fails while the shipped file and the book disagree.

Examples
--------
>>> shipped()["titles"]["1"]
'Розділ 1. Головні динамічні величини'
>>> shipped()["statements"]["2.9"].splitlines()[-1]
'**2.9** — те саме для гребних коліс пароплава (вісь поперечна, хитавиця бортова).'
"""

from __future__ import annotations

import json
import pathlib
import re
import sys

import nbformat

from gyrolab.teach.passes.student_edition import BookPages, book_pages, chapter_notebooks, student_notebook, tidy_prose

__all__ = ["SHIPPED", "statement_spans", "task_statements", "read_book", "shipped", "write_shipped"]

#: The statements and chapter titles the package ships, read from the book by :func:`write_shipped`.
SHIPPED = pathlib.Path(__file__).with_name("statements.json")
#: A statement's ends while the student edition runs: characters it leaves alone (Unicode's private use area).
_OPEN, _CLOSE, _END = "\ue000", "\ue001", "\ue002"
_HIDDEN = re.compile("\ue000([0-9.]+)\ue002|\ue001([0-9.]+)\ue002")


def statement_spans(cell, where: str = "") -> dict[str, tuple[int, int]]:
    """Where each statement of a markdown cell's metadata lies in its source: task → (start, end).

    >>> marks = [{"task": "2.8", "from": "**2.8.**", "to": "Ротор."},
    ...          {"task": "2.9", "from": "**2.8.**", "to": "те саме."}]
    >>> cell = nbformat.v4.new_markdown_cell("**2.8.** Ротор.\\n**2.9** — те саме.",
    ...                                      metadata={"gyrolab": {"statements": marks}})
    >>> statement_spans(cell)
    {'2.8': (0, 15), '2.9': (0, 34)}
    >>> cell.metadata["gyrolab"]["statements"][0]["to"] = "Статор."
    >>> statement_spans(cell, "chapter2.ipynb, клітинка 3")
    Traceback (most recent call last):
    ...
    ValueError: кінця умови задачі 2.8 («Статор.») немає в тексті (chapter2.ipynb, клітинка 3)
    """
    at = f" ({where})" if where else ""
    entries = cell.get("metadata", {}).get("gyrolab", {}).get("statements", [])
    if not isinstance(entries, list):
        raise ValueError(f"statements у метаданих клітинки{at} мають бути списком, а не {type(entries).__name__}")
    source, spans = cell.source, {}
    for entry in entries:
        if not (
            isinstance(entry, dict)
            and set(entry) == {"task", "from", "to"}
            and all(isinstance(entry[k], str) and entry[k] for k in entry)
        ):
            raise ValueError(f"умова{at} має бути записом {{task, from, to}} з непорожніх рядків: {entry!r:.80}")
        task, start_text, end_text = entry["task"], entry["from"], entry["to"]
        if task in spans:
            raise ValueError(f"умову задачі {task}{at} позначено двічі")
        if source.count(start_text) != 1:
            found = "немає в тексті" if start_text not in source else "трапляється в тексті не раз"
            raise ValueError(f"початку умови задачі {task} («{start_text[:40]}») {found}{at}")
        start = source.index(start_text)
        end = source.find(end_text, start)
        if end < 0:
            raise ValueError(f"кінця умови задачі {task} («{end_text[:40]}») немає в тексті{at}")
        spans[task] = (start, end + len(end_text))
    return spans


#: Marks each cell of a chapter notebook with its place, to find it again in the student edition of the notebook.
_PLACE = "gyrolab-place"


def task_statements(nb, pages: BookPages | None = None, name: str | None = None) -> dict[str, str]:
    """The statement of each task marked in a chapter notebook's cells (:func:`statement_spans`), by task number, as
    the student edition
    shows it; ``pages`` and ``name`` are passed on to
    :func:`~gyrolab.teach.passes.student_edition.student_notebook`.

    >>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(
    ...     "### Задача 1.2. Орбіта\\n\\nЗнайти орбітальний момент інерції.<!-- solution --> Він великий."
    ...     "<!-- /solution -->\\n\\n**Метод.** $J_o = M R_o^2$.",
    ...     metadata={"gyrolab": {"statements": [{"task": "1.2", "from": "Знайти", "to": "<!-- /solution -->"}]}})])
    >>> task_statements(nb)
    {'1.2': 'Знайти орбітальний момент інерції.'}
    """
    marked = nbformat.from_dict(nb)
    for k, cell in enumerate(marked.cells):
        cell.setdefault("metadata", {})[_PLACE] = k
        if cell.cell_type != "markdown":
            continue
        ends = []
        for task, (start, end) in statement_spans(cell, f"{name or 'блокнот'}, клітинка {k}").items():
            ends += [(start, 1, f"{_OPEN}{task}{_END}"), (end, 0, f"{_CLOSE}{task}{_END}")]
        source = cell.source
        for at, _, mark in sorted(ends, reverse=True):  # at one place a close goes before an open
            source = source[:at] + mark + source[at:]
        cell.source = source
    found: dict[str, str] = {}
    for cell in student_notebook(marked, pages, name=name).cells:
        if cell.cell_type != "markdown" or _OPEN not in cell.source:
            continue
        shown, opened = cell.source, {}
        for m in _HIDDEN.finditer(shown):
            if m.group(1):
                opened[m.group(1)] = m.end()
            else:
                text = _HIDDEN.sub("", shown[opened.pop(m.group(2)) : m.start()])
                found[m.group(2)] = tidy_prose(text)
    return found


def _title(nb) -> str | None:
    """A chapter's heading: the first line of its first markdown cell, if it is a level-1 heading."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            first = cell.source.strip().splitlines()[:1]
            return first[0][2:].strip() if first and first[0].startswith("# ") else None
    return None


def read_book(book_dir) -> dict:
    """The chapters' titles (by chapter number, as a string) and the tasks' statements (by task number) of the
    chapter notebooks in ``book_dir``."""
    book = pathlib.Path(book_dir)
    if not book.is_dir():
        raise ValueError(f"немає теки зошита {book}: у ній мають бути блокноти розділів chapterN.ipynb")
    pages = book_pages(book)
    titles: dict[str, str] = {}
    statements: dict[str, str] = {}
    for path in chapter_notebooks(book):
        nb = nbformat.read(path, as_version=4)
        chapter = re.fullmatch(r"chapter(\d+)\.ipynb", path.name)
        title = _title(nb)
        if chapter and title:
            titles[chapter.group(1)] = title
        statements.update(task_statements(nb, pages, name=path.name))
    return {"titles": titles, "statements": statements}


def shipped() -> dict:
    """The titles and statements the package ships (:data:`SHIPPED`)."""
    return json.loads(SHIPPED.read_text(encoding="utf-8"))


def write_shipped(book_dir, path=SHIPPED) -> pathlib.Path:
    """Read the book's titles and statements (:func:`read_book`) into ``path``, replacing it whole."""
    path = pathlib.Path(path)
    text = json.dumps(read_book(book_dir), ensure_ascii=False, indent=1, sort_keys=True) + "\n"
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text, encoding="utf-8")
    partial.replace(path)
    return path


if __name__ == "__main__":  # python -m gyrolab.teach.handout.statements BOOK_DIR
    if len(sys.argv) != 2:
        sys.exit("вкажіть теку зошита: python -m gyrolab.teach.handout.statements book")
    print(write_shipped(sys.argv[1]))
