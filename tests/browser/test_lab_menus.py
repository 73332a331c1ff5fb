"""Every word of JupyterLab's menus a student reads is Ukrainian (issue 25, item 6).

JupyterLab is started the way a student starts it -- ``python -m gyrolab lab ТЕКА`` on the student's own folder,
which gives the workbook's defaults (``book/_lab``) -- with a personal notebook open.  The test then reads, as the
student's eyes do, every item of every top-level menu and of every submenu (recursively), the right-click menu of a
notebook cell, the tooltips of the notebook's toolbar and any notification shown on start (the news prompt), and
judges each text with the reader-text audit's English detector (:func:`catalogue.english`).  Only the names listed
in :data:`UNTRANSLATED` -- names of software, formats and languages, each with the reason it stays as it is --
may be Latin.

The lab-starting helpers are those of ``test_jupyterlab.py``: the same private configuration, the same waiting.
"""

from __future__ import annotations

import pathlib
import sys

import pytest
from test_jupyterlab import _start_lab, _wait_kernel_idle

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "audit"))
from catalogue import english  # noqa: E402  (the reader-text audit's detector, one for the whole project)

#: Names a student reads untranslated by design, and why.  Nothing else Latin may appear.
UNTRANSLATED = {
    "JupyterLab": "the application's name",
    "Jupyter": "the project's name",
    "Python": "the language's name (Файл Python, ядро Python 3, Довідка Python)",
    "ipykernel": "the kernel's name, as the kernel reports it (Python 3 (ipykernel))",
    "IPython": "a library's name (Довідка IPython: the kernel's help links)",
    "Matplotlib": "as IPython",
    "pandas": "as IPython (pandas writes its name in lower case)",
    "CodeMirror": "the text editor's name, and the name of one of its themes (Тема текстового редактора)",
    "jupyter": "the name of the text editor's other theme, as CodeMirror's theme list spells it",
    "Asciidoc": "a format's name, as nbconvert's exporter is named (Зберегти й експортувати блокнот як)",
    "reStructuredText": "as Asciidoc",
    "Webhtml": "as Asciidoc: nbconvert's exporter of HTML through a browser",
    "Webpdf": "as Asciidoc: nbconvert's exporter of PDF through a browser",
    "LaTeX": "a format's name (Зберегти й експортувати блокнот як)",
    "English": "the language menu names each language in English as well, so that a reader lost in a language "
    "they cannot read finds theirs",
    "Ukrainian": "as English",
    "Ukraine": "as English",
}
#: Submenus whose every item is a name, and why: their items are not judged.
NAME_LISTS = {
    "Перегляд → Виділення синтаксису текстового редактора": "the names of programming languages and file formats "
    "(CodeMirror's list of modes, Asterisk to YAML)",
}
#: Menus whose items may be the student's own folders and files (``/home/…/моя_тека/chapter2.ipynb``): a path is
#: a name the student gave.
PATH_LISTS = ("Файл → Відкрити нещодавні",)
#: English that no catalogue can reach: JupyterLab shows these strings without passing them through its translator
#: (a defect of JupyterLab 4.5, not of the language pack).  Each must still occur -- the list only shrinks.
JUPYTERLAB_DEFECTS = {
    "Notebook": "a file type's name in «Зберегти Notebook», «Дублювати Notebook»…: JupyterLab's document registry "
    "names its file types with the null translator, before any language is loaded",
    "Python File": "the same, in Файл → Створити",
    "More commands": "the tooltip of the toolbar's overflow button (…), built with the null translator",
}


# --------------------------------------------------------------------- reading what the student sees

#: The items of the innermost open menu, as the student sees them: hidden items left out.
_ITEMS_JS = r"""(level) => {
  const menu = document.querySelectorAll('.lm-Menu')[level];
  return [...menu.querySelectorAll(':scope > ul > li.lm-Menu-item')]
    .filter(li => li.offsetParent !== null && li.dataset.type !== 'separator')
    .map(li => ({submenu: li.dataset.type === 'submenu',
                 label: li.querySelector('.lm-Menu-itemLabel').textContent.trim()}));
}"""


def _close_menus(page) -> None:
    """Escape closes the innermost menu: press it until no menu is open."""
    for _ in range(6):
        if page.evaluate("document.querySelectorAll('.lm-Menu').length") == 0:
            return
        page.keyboard.press("Escape")
        page.wait_for_timeout(100)
    raise AssertionError("a menu stays open after six presses of Escape")


def _open(page, opener, path: list[int]) -> None:
    """Close every menu, open the first one with ``opener`` and then the submenus at the indices of ``path``."""
    _close_menus(page)
    opener()
    page.wait_for_function("document.querySelectorAll('.lm-Menu').length === 1", timeout=10000)
    for level, index in enumerate(path):
        item = page.locator(".lm-Menu").nth(level).locator(":scope > ul > li.lm-Menu-item:visible")
        visible = [i for i in range(item.count()) if item.nth(i).get_attribute("data-type") != "separator"]
        item.nth(visible[index]).hover()
        page.wait_for_function(f"document.querySelectorAll('.lm-Menu').length === {level + 2}", timeout=10000)


def read_menu(page, opener, name: str) -> list[tuple[str, str]]:
    """Every item of the menu ``opener`` opens and of its submenus: ``(where, label)``, ``where`` the path of labels
    (``Файл → Нещодавні``)."""
    read: list[tuple[str, str]] = []

    def walk(path: list[int], where: str) -> None:
        _open(page, opener, path)
        items = page.evaluate(_ITEMS_JS, len(path))
        for index, item in enumerate(items):
            read.append((where, item["label"]))
            if item["submenu"]:
                walk([*path, index], f"{where} → {item['label']}")

    walk([], name)
    _close_menus(page)
    return read


def english_words(texts: list[tuple[str, str]]) -> list[str]:
    """``where: text [words]`` for each text with an English word outside :data:`UNTRANSLATED` (the names of
    :data:`NAME_LISTS`, the paths of :data:`PATH_LISTS` and :data:`JUPYTERLAB_DEFECTS` left out).

    >>> english_words([("Файл", "Open Recent"), ("Файл", "Зберегти Notebook"), ("Ядро", "Python 3 (ipykernel)")])
    ['Файл: «Open Recent» [Open, Recent]']
    >>> english_words([("Файл → Відкрити нещодавні", "/home/anna/work"), ("Файл → Відкрити нещодавні", "Clear All")])
    ['Файл → Відкрити нещодавні: «Clear All» [Clear, All]']
    """
    found = []
    for where, text in texts:
        if where in NAME_LISTS or (where in PATH_LISTS and (text.startswith(("/", "~")) or text[1:3] == ":\\")):
            continue
        judged = text
        for defect in JUPYTERLAB_DEFECTS:
            judged = judged.replace(defect, "")
        words = [f.match for f in english(judged) if f.match not in UNTRANSLATED]
        if words:
            found.append(f"{where}: «{text}» [{', '.join(words)}]")
    return found


def defects_seen(texts: list[tuple[str, str]]) -> set[str]:
    """The entries of :data:`JUPYTERLAB_DEFECTS` that occur in ``texts``."""
    return {d for d in JUPYTERLAB_DEFECTS if any(d in text for _, text in texts)}


# --------------------------------------------------------------------- JupyterLab as the student starts it


@pytest.fixture(scope="module")
def student_lab(tmp_path_factory):
    """A personal notebook of two tasks of chapter 2, and ``python -m gyrolab lab`` on the student's folder."""
    from gyrolab.teach.formats.group import parse_group
    from gyrolab.teach.handout.assign import assign_variants
    from gyrolab.teach.handout.folder import STUDENTS_FOLDER, write_assignment

    home = tmp_path_factory.mktemp("student")
    out = home / "out"
    write_assignment(assign_variants(parse_group("name,id\nКоваль Анна,KV-01\n"), ["2.1", "2.12"], seed=3), out)
    (folder,) = [p for p in (out / STUDENTS_FOLDER).glob("01_*") if p.is_dir()]
    command = [sys.executable, "-m", "gyrolab", "lab", str(folder), "--"]
    for served in _start_lab(home, folder, command):
        # the helper silences the news prompt in the user's settings: here the workbook's defaults must do it
        (home / "settings" / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings").unlink()
        yield served


@pytest.fixture(scope="module")
def student_page(student_lab, chromium):
    base, token = student_lab
    context = chromium.new_context(viewport={"width": 1400, "height": 1000}, locale="uk-UA")
    page = context.new_page()
    page.goto(f"{base}/lab/tree/chapter2.ipynb?token={token}", timeout=60000)
    page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=60000)
    _wait_kernel_idle(page)
    page.wait_for_timeout(3000)  # the news prompt, if any, comes a moment after the start
    yield page
    context.close()


def _main_menus(page) -> list[tuple[str, str]]:
    tops = page.locator(".lm-MenuBar-itemLabel").all_text_contents()
    read = [("рядок меню", label) for label in tops]
    for label in tops:
        read += read_menu(page, lambda label=label: page.click(f".lm-MenuBar-itemLabel:text-is('{label}')"), label)
    return read


def _toolbar_tips(page) -> list[tuple[str, str]]:
    tips = page.locator(".jp-NotebookPanel-toolbar [title]").evaluate_all("es => es.map(e => e.title)")
    return [("панель інструментів блокнота", tip) for tip in tips if tip.strip()]


def test_every_menu_item_is_ukrainian(student_page):
    read = _main_menus(student_page)
    assert len(read) > 250, f"only {len(read)} menu items read"  # the menus were really opened and walked
    menus = {where.split(" → ")[0] for where, _ in read}
    assert {"Файл", "Редагування", "Перегляд", "Виконати", "Ядро", "Вкладки", "Налаштування", "Довідка"} <= menus
    assert ("Файл", "Відкрити нещодавні") in read and ("Довідка", "Довідка NumPy") in read  # the gaps filled
    assert english_words(read) == []
    assert defects_seen(read) == {"Notebook", "Python File"}  # JupyterLab's own; gone once it translates them


def test_cell_context_menu_is_ukrainian(student_page):
    cell = student_page.locator(".jp-Notebook .jp-Cell").first
    read = read_menu(student_page, lambda: cell.click(button="right"), "контекстне меню клітинки")
    assert len(read) > 10 and ("контекстне меню клітинки", "Копіювати клітинку") in read, read
    assert english_words(read) == []


def test_toolbar_tooltips_are_ukrainian(student_page):
    tips = _toolbar_tips(student_page)
    assert len(tips) >= 10 and ("панель інструментів блокнота", "Перезапустити ядро") in tips, tips
    assert english_words(tips) == []
    assert defects_seen(tips) == {"More commands"}


def test_no_news_prompt_and_no_english_notification(student_page):
    toasts = student_page.locator(".Toastify__toast").all_text_contents()
    assert not any("Jupyter" in t for t in toasts), toasts  # the news prompt is switched off (book/_lab)
    assert english_words([("сповіщення", t) for t in toasts]) == []


def test_a_planted_english_label_fails(student_page):
    """The reader reads what the page shows: an English label planted in the menu bar and a tooltip is caught."""
    page = student_page
    page.evaluate(
        "() => { document.querySelector('.lm-MenuBar-itemLabel').dataset.was = "
        "document.querySelector('.lm-MenuBar-itemLabel').textContent;"
        "document.querySelector('.lm-MenuBar-itemLabel').textContent = 'File';"
        "document.querySelector('.jp-NotebookPanel-toolbar [title]').title = 'Save and create checkpoint'; }"
    )
    try:
        tops = [("рядок меню", label) for label in page.locator(".lm-MenuBar-itemLabel").all_text_contents()]
        assert english_words(tops) == ["рядок меню: «File» [File]"]
        assert "панель інструментів блокнота: «Save and create checkpoint» [Save, and, create, checkpoint]" in (
            english_words(_toolbar_tips(page))
        )
    finally:
        page.reload()
        page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=60000)
