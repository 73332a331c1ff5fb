"""What the built book shows of the notebooks' code cells: their outputs, not the calls (issue 23, item 2).

A reader of the built book (and of its PDF) needs what a cell shows — a worked solution, a table, a figure — not
``picker("2.1", render=DcmView)`` or an import.  Each code cell of a page of the book therefore carries the myst-nb
tag ``remove-input`` (myst-nb 1.4: the input is not rendered, the outputs are).  ``hide-input`` (the input folded
under a summary) is allowed where a source is worth a look, with the summary's words stated in the cell — but myst-nb
1.4 writes the summary's ``aria-label`` in English («Toggle hidden content», myst_nb/sphinx_.py), so no cell uses it.
JupyterLab ignores these tags and shows every input: students run and edit the cells.  A code cell whose input the built
book still shows needs a reason in :data:`SHOWN_INPUTS`; a reason that no longer matches a cell fails too.
"""

from __future__ import annotations

import copy
import pathlib
import re

import nbformat
import pytest

from gyrolab.present.booktoc import toc_pages

ROOT = pathlib.Path(__file__).resolve().parents[1]
#: The tags with which myst-nb leaves a cell's input out of the page (``remove-cell`` drops the outputs too).
REMOVED = {"remove-input", "remove_input", "remove-cell", "remove_cell"}
#: The tags with which myst-nb folds a cell's input under a summary.
FOLDED = {"hide-input", "hide-cell"}
#: Code cells whose input the built book shows, by notebook and the start of the source, with the reason.
SHOWN_INPUTS: dict = {}  # none today: every input is removed from the built book


def book_notebooks() -> list[pathlib.Path]:
    """The notebooks that are pages of the built book (``_toc.yml``)."""
    return [ROOT / f"{page}.ipynb" for page in toc_pages(ROOT) if (ROOT / f"{page}.ipynb").exists()]


def input_is_removed(cell) -> bool:
    """myst-nb leaves the input out: a removing tag, or the cell-level option ``remove_code_source``."""
    tags = set(cell.metadata.get("tags", []))
    return bool(tags & REMOVED) or cell.metadata.get("mystnb", {}).get("remove_code_source") is True


def input_is_folded(cell) -> bool:
    return bool(set(cell.metadata.get("tags", [])) & FOLDED)


def input_problems(nb, name: str, shown_inputs: dict = SHOWN_INPUTS) -> list[str]:
    """What is wrong with how the built book and JupyterLab show the code cells of notebook ``name``."""
    problems, reasons_used = [], set()
    for k, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        first = cell.source.lstrip().splitlines()[0] if cell.source.strip() else ""
        if cell.metadata.get("jupyter", {}).get("source_hidden"):
            problems.append(f"{name}[{k}]: JupyterLab would fold the input of «{first[:40]}»; students must see it")
        if input_is_removed(cell):
            continue
        if input_is_folded(cell):
            prompts = [cell.metadata.get("mystnb", {}).get(key, "") for key in ("code_prompt_show", "code_prompt_hide")]
            # the book's own prompt («Показати результат», _config.yml) speaks of an output, not of code
            if not all(re.search(r"\bкод", prompt) for prompt in prompts):
                problems.append(
                    f"{name}[{k}]: a folded input needs its own code_prompt_show/code_prompt_hide "
                    f"that say it is code, got {prompts}"
                )
            continue
        reason = next((key for key in shown_inputs if key[0] == name and cell.source.lstrip().startswith(key[1])), None)
        if reason is None:
            problems.append(f"{name}[{k}]: the built book shows the input «{first[:60]}» without a reason")
        else:
            reasons_used.add(reason)
    problems += [
        f"{key[0]}: a reason for a shown input that no cell has: «{key[1]}»"
        for key in shown_inputs
        if key[0] == name and key not in reasons_used
    ]
    return problems


@pytest.mark.parametrize("path", book_notebooks(), ids=lambda p: p.stem)
def test_the_built_book_shows_outputs_not_calls(path):
    assert input_problems(nbformat.read(path, as_version=4), path.name) == []


def test_every_page_of_the_book_is_read():
    assert {p.name for p in book_notebooks()} >= {
        "chapter1.ipynb",
        "chapter2.ipynb",
        "chapter3.ipynb",
        "chapter4.ipynb",
        "errata.ipynb",
        "formula_sheet.ipynb",
        "appendix_planets.ipynb",
    }


def test_the_solution_tags_stay_beside_the_new_ones():
    """The student edition drops the cells tagged ``solution``: tagging the inputs must not have lost one."""
    nb = nbformat.read(ROOT / "book" / "chapter1.ipynb", as_version=4)
    tagged = [cell.metadata.get("tags", []) for cell in nb.cells if cell.source.startswith('picker("1.1", initial=')]
    assert tagged == [["solution", "remove-input"]]


# --------------------------------------------------------------------- the checks can fail


def _chapter1():
    return nbformat.read(ROOT / "book" / "chapter1.ipynb", as_version=4)


def test_an_untagged_code_cell_is_found():
    nb = _chapter1()
    nb.cells.append(nbformat.v4.new_code_cell('picker("1.2")', metadata={"tags": ["solution"]}))
    assert input_problems(nb, "chapter1.ipynb") == [
        f'chapter1.ipynb[{len(nb.cells) - 1}]: the built book shows the input «picker("1.2")» without a reason'
    ]


def test_the_cell_level_option_removes_an_input_too():
    nb = _chapter1()
    nb.cells.append(
        nbformat.v4.new_code_cell("plots.rolling_energy()", metadata={"mystnb": {"remove_code_source": True}})
    )
    assert input_problems(nb, "chapter1.ipynb") == []


def test_a_folded_input_must_say_it_is_code():
    nb = _chapter1()
    prompts = {"code_prompt_show": "Показати код прикладу", "code_prompt_hide": "Сховати код прикладу"}
    nb.cells.append(
        nbformat.v4.new_code_cell("plots.rolling_energy()", metadata={"tags": ["hide-input"], "mystnb": prompts})
    )
    assert input_problems(nb, "chapter1.ipynb") == []
    del nb.cells[-1].metadata["mystnb"]["code_prompt_show"]
    assert len(problems := input_problems(nb, "chapter1.ipynb")) == 1 and "code_prompt_show" in problems[0]


def test_an_input_folded_in_jupyterlab_is_found():
    nb = _chapter1()
    nb.cells[2].metadata["jupyter"] = {"source_hidden": True}
    assert len(problems := input_problems(nb, "chapter1.ipynb")) == 1 and "JupyterLab would fold" in problems[0]


def test_a_stated_reason_that_matches_no_cell_is_found():
    nb = _chapter1()
    shown = {**SHOWN_INPUTS, ("chapter1.ipynb", "print(repr("): "a planted reason"}
    assert input_problems(nb, "chapter1.ipynb", shown) == [
        "chapter1.ipynb: a reason for a shown input that no cell has: «print(repr(»"
    ]


def test_a_stated_reason_lets_its_cell_show_its_input():
    nb = _chapter1()
    cell = copy.deepcopy(nb.cells[2])
    cell.metadata["tags"] = []
    nb.cells.append(cell)
    shown = {("chapter1.ipynb", "from IPython.display import display"): "a planted reason"}
    assert input_problems(nb, "chapter1.ipynb", shown) == []
