"""The student edition: the chapter notebooks without worked solutions, with a self-check in their place.

In the source notebooks (``book/chapter*.ipynb``) every cell that shows a solution — a variant
picker, a worked solution, a comparison with the book's answers, a derivation, an errata list,
prose that quotes a result or only introduces what such a cell shows — carries the tag ``solution``.
:func:`student_notebook` drops those cells, puts one self-check cell
(:func:`gyrolab.teach.selfcheck.self_check`) where each task's solution cells were, and clears every
output, so nothing computed survives.  :func:`gyrolab.teach.passes.leaks.leaks` is the guard: it searches a notebook's
sources and outputs for any answer of the chapter's tasks (our values at the printed precision and to three
and four significant digits, with a decimal point or comma, the book's printed strings, and the
worded answers), and ``tests/test_student_edition.py`` runs it on every student notebook and on a
planted answer.

**Prose about a solution inside a larger cell.**  A sentence that speaks of what the edition removes
(«Оберіть планету — розв'язок перерахується:», «Точки нижче…») sits in a cell whose other sentences
the student needs.  Two HTML comments mark it, as the tag marks a cell:

* ``<!-- solution -->`` … ``<!-- /solution -->`` — the text between them is dropped from the
  student edition;
* ``<!-- student: текст -->`` — the text is shown in the student edition only (a sentence that
  replaces a dropped one, so the paragraph still reads: «…прецесії:» becomes «…прецесії.»).

Why comments: MyST (Jupyter Book 1) and JupyterLab both pass an HTML comment through as an
invisible raw node, inside a paragraph as well as between blocks, so the built book and the teacher's
notebook read exactly as without the marks.  MyST's own ``%`` comment would end the paragraph it
stands in and shows as text in JupyterLab; splitting the cell moves the sentence into a paragraph of
its own.  A whole paragraph that only introduces a solution is therefore split into a cell of its
own and tagged (a cell boundary is a paragraph boundary: nothing changes in the book); the
comments serve a sentence, or a part of one.  One rule keeps the book unchanged: a mark may open a
line only if it stands alone on it at the start of a paragraph (a line opening with ``<!--`` is an
HTML block in CommonMark: it would end the paragraph and show the rest of its line unformatted).
:func:`book_markdown` is what the book reads; ``tests/test_student_edition.py`` renders every
marked cell both ways with MyST's parser and requires the same HTML.

**Links to pages the student edition does not ship.**  The edition is the chapter notebooks only
(:func:`chapter_notebooks`); a link such as ``[T-1.3.4](errata.ipynb)`` would point at nothing in
the student's folder.  Those pages are in the built book, so the link goes there: to
``html.baseurl`` of ``_config.yml`` when the book has one (``…/book/errata.html``), else — this book
configures no address, and a guessed one would be worse than none — to plain text naming the page
by its title: «T-1.3.4 на сторінці «Помилки практикуму й опорного конспекту» вебверсії зошита».  An
anchor of a cell the edition removed is treated the same way; links between shipped notebooks stay.  The built book
shows every solution, but it is what the students are given to read anyway; the reference names a
page, it copies nothing from it.

Examples
--------
>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[
...     nbformat.v4.new_markdown_cell("Теорія."),
...     nbformat.v4.new_code_cell('picker("2.12")', metadata={"tags": ["solution"]}),
... ])
>>> [c.source for c in student_notebook(nb).cells]
['Теорія.', 'from gyrolab.teach.selfcheck import self_check', 'self_check("2.12")']
>>> text = "Закон прецесії<!-- solution -->:<!-- /solution --><!-- student: . --> Див. [T-1.3.4](errata.ipynb)."
>>> student_markdown(text)
'Закон прецесії. Див. [T-1.3.4](errata.ipynb).'
>>> book_markdown(text)
'Закон прецесії: Див. [T-1.3.4](errata.ipynb).'
"""

from __future__ import annotations

import pathlib
import re
from dataclasses import dataclass, field

import nbformat
import yaml

from gyrolab.core.folders import output_folder
from gyrolab.course.registry import get_task
from gyrolab.teach.passes.leaks import leaks, leaks_text
from gyrolab.teach.typed.answers import solution_answers
from gyrolab.teach.typed.judge import is_checkable

__all__ = [
    "SOLUTION_TAG",
    "tidy_prose",
    "student_notebook",
    "BookPages",
    "book_pages",
    "tasks_in",
    "write_student_edition",
    "chapter_notebooks",
]

SOLUTION_TAG = "solution"
_TASK_CALL = re.compile(r"""(?:(?:get_task|picker|self_check)\(|view\(\s*[\w.]+\s*,)\s*["'](\d+\.\d+)["']""")
_TASK_LOOP = re.compile(r"""for\s+task_id\s+in\s+\(([^)]*)\)""")
_IMPORT = "from gyrolab.teach.selfcheck import self_check"
_PROJECT_BOOK = pathlib.Path(__file__).resolve().parents[3] / "book"


def tasks_in(source: str) -> list[str]:
    """Task numbers a cell's code refers to, in order (``picker("4.1")``, ``for task_id in ("4.3", "4.4")``).

    >>> tasks_in('for task_id in ("4.3", "4.4"):\\n    display(SolutionView(get_task(task_id), ...))')
    ['4.3', '4.4']
    """
    found = _TASK_CALL.findall(source)
    for group in _TASK_LOOP.findall(source):
        found += re.findall(r"""["'](\d+\.\d+)["']""", group)
    return list(dict.fromkeys(found))


def _is_solution(cell) -> bool:
    return SOLUTION_TAG in cell.get("metadata", {}).get("tags", [])


def _has_checkable_answers(task_id: str) -> bool:
    """Whether the self-check can judge anything of this task (the equations of 3.4–3.5 it cannot)."""
    task = get_task(task_id)
    return any(is_checkable(a) for a in solution_answers(task, task.solve(task.variants[0])))


_MARK = re.compile(r"<!-- (?:(?P<open>solution)|(?P<close>/solution)|student: (?P<note>.*?)) -->", re.S)
_LOOSE_MARK = re.compile(r"<!--\s*/?\s*(?:solution|student)", re.I)
_LINE_OF_MARKS = re.compile(r"(?m)^[ \t]*(?:\x00[ \t]*)+\n?")


def _marks(source: str, where: str = "") -> list[re.Match]:
    """The marks of ``source`` in order, checked: spans closed and not nested, notes outside spans."""
    marks = list(_MARK.finditer(source))
    at = f" ({where})" if where else ""
    if len(_LOOSE_MARK.findall(source)) != len(marks):
        bad = next(m.group(0) for m in _LOOSE_MARK.finditer(source) if not any(k.start() == m.start() for k in marks))
        raise ValueError(
            f"позначку{at} написано з помилкою біля «{source[source.index(bad) :][:40]}»; позначки такі: "
            "<!-- solution -->, <!-- /solution --> і <!-- student: текст -->"
        )
    open_at = None
    for m in marks:
        if m["note"] is not None and ("--" in m["note"] or m["note"].startswith(">")):
            raise ValueError(
                f"примітка для студента{at} не може містити «--», бо це закрило б коментар («{m['note'][:40]}»)"
            )
        misplaced = (open_at is not None) if (m["open"] or m["note"] is not None) else (open_at is None)
        if misplaced:
            raise ValueError(
                f"позначки{at} не утворюють пар: «{m.group(0)}» біля «{source[max(m.start() - 40, 0) : m.end()]}»"
            )
        if m["open"]:
            open_at = m
        elif m["close"]:
            open_at = None
    if open_at is not None:
        raise ValueError(f"позначку <!-- solution -->{at} не закрито: «{source[open_at.start() :][:60]}»")
    return marks


def student_markdown(source: str, where: str = "") -> str:
    """What the student edition shows of a markdown cell: marked spans dropped, student notes shown.

    A cell without marks is returned unchanged; in one with marks, the spaces a dropped span leaves at
    the ends of lines and of the cell, and runs of blank lines, are removed.

    >>> student_markdown("Оберіть варіант. <!-- solution -->Точки нижче — наші.<!-- /solution -->")
    'Оберіть варіант.'
    >>> student_markdown("<!-- solution -->Розв'язок вище.<!-- /solution --><!-- student: Розв'яжіть самі. -->")
    "Розв'яжіть самі."
    """
    marks = _marks(source, where)
    if not marks:
        return source
    out, at, inside = [], 0, False
    for m in marks:
        if not inside:
            out.append(source[at : m.start()])
        if m["note"] is not None:
            out.append(m["note"])
        inside = bool(m["open"])
        at = m.end()
    out.append(source[at:])
    return tidy_prose("".join(out))


def tidy_prose(text: str) -> str:
    """Markdown prose without the spaces a dropped span leaves at the ends of lines and of the text, and without
    runs of blank lines.

    >>> tidy_prose("Оберіть варіант. \\n\\n\\n\\nДалі.  ")
    'Оберіть варіант.\\n\\nДалі.'
    """
    return re.sub(r"\n{3,}", "\n\n", re.sub(r"[ \t]+$", "", text, flags=re.M)).strip()


def book_markdown(source: str) -> str:
    """What the built book (and the teacher's notebook) reads of a markdown cell: the marks dropped, the
    marked text kept, the student notes dropped; a line that held only marks goes with them.

    >>> book_markdown("<!-- solution -->\\nОберіть варіант:<!-- /solution --><!-- student: Розв'яжіть. -->")
    'Оберіть варіант:'
    """
    _marks(source)
    return _LINE_OF_MARKS.sub("", _MARK.sub("\x00", source)).replace("\x00", "")


_LINK = re.compile(r"(?<!!)\[(?P<text>[^\]\n]+)\]\((?P<target>[^)\s]+)\)")
_IMAGE_OR_HTML = re.compile(r"!\[[^\]\n]*\]\((?P<target>[^)\s]+)\)|\b(?:href|src)=\"(?P<attr>[^\"]+)\"")
_EXTERNAL = re.compile(r"^(?:[a-zA-Z][a-zA-Z0-9+.-]*:|//)")
_LABEL = re.compile(r"(?m)^\((?P<label>[^()\s]+)\)=[ \t]*$|\b(?:id|name)=\"(?P<id>[^\"]+)\"")


def relative_links(source: str) -> list[str]:
    """The targets of the links, images and HTML ``href``/``src`` of a markdown source that point into the
    book (no scheme), in order: ``errata.ipynb``, ``chapter2.ipynb#nutation``, ``#label``.

    >>> relative_links('[a](errata.ipynb), [b](https://x.org), ![c](fig.png), <a href="#k">d</a>')
    ['errata.ipynb', 'fig.png', '#k']
    """
    found = [(m.start(), m["target"]) for m in _LINK.finditer(source)]
    found += [(m.start(), m["target"] or m["attr"]) for m in _IMAGE_OR_HTML.finditer(source)]
    return [t for _, t in sorted(found) if not _EXTERNAL.match(t)]


def _labels(cells) -> set[str]:
    return {m["label"] or m["id"] for c in cells if c.cell_type == "markdown" for m in _LABEL.finditer(c.source)}


@dataclass(frozen=True)
class BookPages:
    """What the student edition needs to know of the book its notebooks come from.

    Attributes
    ----------
    folder : Path
        The folder of the pages (``book/``).
    shipped : frozenset of str
        The file names the student edition contains (:func:`chapter_notebooks`).
    base_url : str or None
        ``html.baseurl`` of the book's ``_config.yml`` (in the folder above ``folder``), if configured.
    prefix : str
        The path of ``folder`` from the book's root, the folder of ``_config.yml`` (``"book/"``): the
        built page of ``errata.ipynb`` is ``base_url`` + ``book/errata.html``.
    """

    folder: pathlib.Path
    shipped: frozenset
    base_url: str | None
    prefix: str

    def title(self, name: str) -> str:
        """A page's title, its first level-1 heading (the file name if the page is not in ``folder``)."""
        path = self.folder / name
        if not path.is_file():
            return name
        if path.suffix == ".ipynb":
            nb = nbformat.read(path, as_version=4)
            text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
        else:
            text = path.read_text(encoding="utf-8")
        heading = re.search(r"(?m)^#[ \t]+(.+?)[ \t#]*$", text)
        return heading.group(1).strip() if heading else name

    def url(self, name: str, anchor: str = "") -> str | None:
        """The address of a page in the built book, or None when the book configures no base URL."""
        if not self.base_url:
            return None
        page = self.base_url.rstrip("/") + "/" + self.prefix + name.rsplit(".", 1)[0] + ".html"
        return page + (f"#{anchor}" if anchor else "")


def book_pages(book_dir=None) -> BookPages:
    """:class:`BookPages` of a book folder (``book/`` of the project by default).

    >>> pages = book_pages()
    >>> sorted(pages.shipped)[:2], pages.title("errata.ipynb"), pages.base_url
    (['chapter1.ipynb', 'chapter2.ipynb'], 'Помилки практикуму й опорного конспекту', None)
    """
    folder = pathlib.Path(book_dir) if book_dir is not None else _PROJECT_BOOK
    config = folder.parent / "_config.yml"
    base_url, prefix = None, ""
    if config.is_file():
        try:
            settings = yaml.safe_load(config.read_text(encoding="utf-8"))
        except yaml.YAMLError:
            raise ValueError(f"{config} — не коректний YAML, а з нього читається адреса книжки") from None
        html = settings.get("html") if isinstance(settings, dict) else None
        url = html.get("baseurl") if isinstance(html, dict) else None
        base_url = url if isinstance(url, str) and url.strip() else None
        prefix = folder.name + "/"
    return BookPages(folder, frozenset(p.name for p in chapter_notebooks(folder)), base_url, prefix)


def _link_to_book(m: re.Match, pages: BookPages, page: str, anchor: str, title: str = "") -> str:
    """A link to ``page`` of the built book, or the link's text naming that page when the book has no address.

    «див. [помилку T-1.1.3](errata.ipynb)» → «див. помилку T-1.1.3 на сторінці «Помилки практикуму й опорного
    конспекту» вебверсії зошита»; a text that already says it is a page keeps its own word: «див. [сторінку
    даних](…)» → «див. сторінку даних «Додаток. Параметри планет» вебверсії зошита».
    """
    url = pages.url(page, anchor) if page else None
    if url:
        return f"[{m['text']}]({url})"
    title = title or pages.title(page)
    if re.search(r"сторін", m["text"], re.I):
        return f"{m['text']} «{title}» вебверсії зошита"
    return f"{m['text']} на сторінці «{title}» вебверсії зошита"


def _rewrite_links(source: str, pages: BookPages, name: str | None, own_title: str, labels: set[str]) -> str:
    """Links to a page the edition does not ship, or to an anchor of this page it removed, made to point at the book."""

    def rewrite(m: re.Match) -> str:
        target = m["target"]
        if _EXTERNAL.match(target):
            return m.group(0)
        path, _, anchor = target.partition("#")
        own = not path or path == name
        if not own and path in pages.shipped:
            return m.group(0)  # another student notebook: the test checks that its anchors are there
        if own and (not anchor or anchor in labels):
            return m.group(0)
        if own and not name:  # an anchor this page lost, the page's file name unknown: name it by its title
            return _link_to_book(m, pages, "", anchor, own_title)
        return _link_to_book(m, pages, path or name, anchor)

    return _LINK.sub(rewrite, source)


# --------------------------------------------------------------------- the pipeline


@dataclass
class Pass:
    """What the steps of a pass know besides the notebook: the book, the notebook's file name and title, where each
    copied cell was in the source (for a message), and the tasks whose self-checks it inserted."""

    pages: BookPages
    name: str | None
    title: str
    source_index: dict = field(default_factory=dict)  # id(cell) → its index in the source notebook
    checked: list = field(default_factory=list)


def insert_checks(nb, run: Pass):
    """After the first solution code cell of each task the self-check can judge: a self-check of that task (and,
    before the first, the import), so that once the solutions are dropped each stands where its task's were."""
    cells = []
    for cell in nb.cells:
        cells.append(cell)
        if not _is_solution(cell) or cell.cell_type != "code":
            continue
        new = [t for t in tasks_in(cell.source) if t not in run.checked and _has_checkable_answers(t)]
        if new and not run.checked:
            cells.append(nbformat.v4.new_code_cell(_IMPORT))
        for task_id in new:
            cells.append(nbformat.v4.new_code_cell(f'self_check("{task_id}")'))
            run.checked.append(task_id)
    nb.cells = cells
    return nb


def drop_solutions(nb, run: Pass):
    """Every cell tagged :data:`SOLUTION_TAG` removed."""
    nb.cells = [c for c in nb.cells if not _is_solution(c)]
    return nb


def student_prose(nb, run: Pass):
    """Markdown cells without their marked spans, with their student notes (:func:`student_markdown`); a cell left
    empty is dropped."""
    cells = []
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            where = f"{run.name or 'блокнот'}, клітинка {run.source_index.get(id(cell), '?')}"
            cell.source = student_markdown(cell.source, where=where)
            if not cell.source:
                continue
        cells.append(cell)
    nb.cells = cells
    return nb


def clear_outputs(nb, run: Pass):
    """No outputs, no execution counts, no widget state, no attachments: nothing computed survives."""
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
        cell.metadata.pop("widgets", None)
        cell.pop("attachments", None)
    return nb


def rewrite_links(nb, run: Pass):
    """Links to a page the edition does not ship, or to an anchor it removed, made to point at the built book."""
    labels = _labels(nb.cells)
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = _rewrite_links(cell.source, run.pages, run.name, run.title, labels)
    return nb


#: The student edition, step by step (each a function of the notebook and the :class:`Pass`, as nbgrader's
#: preprocessors are); the leak check (:func:`gyrolab.teach.passes.leaks.leaks`) runs on the result.
STUDENT_EDITION = (insert_checks, drop_solutions, student_prose, clear_outputs, rewrite_links)


def student_notebook(nb, pages: BookPages | None = None, name: str | None = None):
    """A copy of ``nb`` without solution cells, with a self-check per task in their place, and no outputs.

    Markdown cells lose their marked spans and show their student notes (:func:`student_markdown`);
    links to a page the edition does not ship go to the built book (see the module docstring).  The steps are
    :data:`STUDENT_EDITION`.

    Parameters
    ----------
    nb : nbformat.NotebookNode
        A chapter notebook.
    pages : BookPages, optional
        The book the notebook belongs to (:func:`book_pages` of the project's ``book/`` by default).
    name : str, optional
        The notebook's file name (``chapter1.ipynb``): a link to one of its own anchors that the
        edition removed then goes to that page of the built book.
    """
    heading = re.search(
        r"(?m)^#[ \t]+(.+?)[ \t#]*$", "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    )
    run = Pass(
        pages if pages is not None else book_pages(), name, heading.group(1).strip() if heading else "цей розділ"
    )
    out = nbformat.v4.new_notebook(metadata=nbformat.from_dict(dict(nb.metadata)))
    for k, cell in enumerate(nb.cells):
        copy = nbformat.from_dict(dict(cell))
        run.source_index[id(copy)] = k
        out.cells.append(copy)
    for step in STUDENT_EDITION:
        out = step(out, run)
    return out


def chapter_notebooks(book: pathlib.Path) -> list[pathlib.Path]:
    """The notebooks the student edition is made of: the chapters (``chapter*.ipynb``) of a book folder."""
    return sorted(pathlib.Path(book).glob("chapter*.ipynb"))


def write_student_edition(out_dir, book_dir=None, overwrite: bool = False) -> list[pathlib.Path]:
    """Write the student edition of every chapter notebook into ``out_dir``.

    Through :func:`gyrolab.core.folders.output_folder`: ``out_dir`` may not be, contain or lie
    inside the notebooks' folder or any other folder of the project (so ``--out book`` can no
    longer replace the teacher's notebooks); every notebook is written and checked first, and
    the folder appears (or replaces an earlier student edition) only when all passed.

    Parameters
    ----------
    out_dir : str or Path
        A new folder, or (with ``overwrite``) an earlier student edition or an empty folder.
    book_dir : str or Path, optional
        The source notebooks (``book/`` of the project by default); protected like the project.
    overwrite : bool
        Replace the notebooks an earlier run wrote (listed in its manifest, each only if
        unchanged since); other files in ``out_dir`` are kept.

    Raises
    ------
    FileExistsError
        If ``out_dir`` exists and ``overwrite`` is false.
    gyrolab.core.folders.OutputRefused
        For a folder of the project or of the notebooks, or a folder gyrolab did not write.
    ValueError
        If a student notebook would still contain an answer (the leak guard); nothing is written.
    """
    book = pathlib.Path(book_dir) if book_dir is not None else _PROJECT_BOOK
    sources = chapter_notebooks(book)
    pages = book_pages(book)
    if not sources:
        raise FileNotFoundError(f"у {book} немає блокнотів розділів (chapter*.ipynb)")
    with output_folder(out_dir, overwrite=overwrite, protect=[book], what="student-edition") as folder:
        for path in sources:
            nb = nbformat.read(path, as_version=4)
            student = student_notebook(nb, pages, name=path.name)
            task_ids = [t for c in nb.cells for t in tasks_in(c.source)]
            found = leaks(student, dict.fromkeys(task_ids))
            if found:
                raise ValueError(
                    f"{path.name}: у студентському виданні ще було б видно відповіді ({leaks_text(found)})"
                )
            nbformat.validate(student)
            text = nbformat.writes(student)
            folder.write(path.name, text if text.endswith("\n") else text + "\n")
    return folder.written
