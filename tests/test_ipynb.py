"""gyrolab.teach.formats.ipynb: a notebook's text joined from cells encoded once is nbformat's own, byte for byte.

The personal notebooks of a group are written this way (PersonalNotebooks.text); nbformat.writes of the same
notebook node is the reference, over both modes, every task of the course and awkward names.
"""

from __future__ import annotations

import random

import nbformat
import pytest

from gyrolab import all_tasks
from gyrolab.teach.formats.group import parse_group
from gyrolab.teach.formats.ipynb import SCHEMA_METADATA, cell_text, cells_shape, notebook_text, valid_cells
from gyrolab.teach.handout.assign import assign_variants
from gyrolab.teach.handout.personal import PersonalNotebooks

#: Names with JSON's and Markdown's special characters, a line separator and a non-BMP character.
GROUP = 'id;ПІБ\nA1;Коваль Анна\nB"2;<b>$x$</b> Ім’я\nC3;Ярош \\ Б\u2028 Ω 𝛀\n'


def _reference(notebooks: PersonalNotebooks, student: int, chapter: int) -> str:
    return nbformat.writes(notebooks.notebook(student, chapter)) + "\n"


@pytest.mark.parametrize("mode", ["practice", "test"])
def test_personal_notebook_text_is_nbformats_own(mode):
    ids = [t.id for t in all_tasks()]
    compared = 0
    for seed in range(4):  # every task of the course appears in some notebook over the seeds
        tasks = ids if seed == 0 else random.Random(seed).sample(ids, 9)
        notebooks = PersonalNotebooks(assign_variants(parse_group(GROUP), tasks, seed, mode=mode), "запис-1")
        for student in range(3):
            for chapter in notebooks.chapters(student):
                text = notebooks.text(student, chapter)
                assert text == _reference(notebooks, student, chapter), (mode, seed, student, chapter)
                nbformat.validate(nbformat.reads(text, as_version=4))
                compared += 1
    assert compared >= 4 * 3 * 2


def test_cell_text_of_every_kind_of_cell():
    outputs = [
        nbformat.v4.new_output("stream", text="рядок 1\nрядок 2\n"),
        nbformat.v4.new_output("display_data", data={"text/plain": "a\nb", "text/html": "<p>\n</p>"}),
        nbformat.v4.new_output("execute_result", data={"text/plain": "3"}, execution_count=2),
    ]
    cells = [
        nbformat.v4.new_code_cell("x = 1\ny = 2\n", id="c1", outputs=outputs, execution_count=2),
        nbformat.v4.new_markdown_cell("", id="m0", metadata={"trusted": True, "tags": ["a"]}),
        nbformat.v4.new_raw_cell("сирий\n", id="r1"),
    ]
    nb = nbformat.v4.new_notebook(cells=cells, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3"}})
    nb.metadata["signature"] = "x"  # transient: nbformat drops it when writing
    assert notebook_text(nb.metadata, [cell_text(c) for c in nb.cells]) == nbformat.writes(nb)
    empty = nbformat.v4.new_notebook()
    assert notebook_text(empty.metadata, []) == nbformat.writes(empty)


def test_a_wrong_indent_would_be_seen():
    """The comparison above can fail: one space more inside the cells list is another file."""
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("a\nb", id="m")])
    wrong = notebook_text(nb.metadata, [cell_text(nb.cells[0]).replace("\n", "\n ")])
    assert wrong != nbformat.writes(nb)
    assert nbformat.reads(wrong, as_version=4) == nbformat.reads(nbformat.writes(nb), as_version=4)


def test_an_invalid_block_is_refused():
    with pytest.raises(nbformat.ValidationError):
        valid_cells([{"cell_type": "markdown", "id": "x", "metadata": {}, "source": "a", "outputs": []}])


def test_cells_of_one_shape_are_what_the_schema_judges_alike():
    """cells_shape keeps what nbformat 4.5's schema says anything of: a source is a string or a list of strings, and
    nothing is asked of a cell metadata key other than SCHEMA_METADATA (the schema read here, so that an nbformat
    whose schema says more fails this test)."""
    import json
    import pathlib

    schema = json.loads((pathlib.Path(nbformat.__file__).parent / "v4" / "nbformat.v4.5.schema.json").read_text())
    defs = schema["definitions"]
    assert defs["misc"]["source"] == {
        "description": "Contents of the cell, represented as an array of lines.",
        "$ref": "#/definitions/misc/multiline_string",
    }
    assert defs["misc"]["multiline_string"] == {
        "oneOf": [{"type": "string"}, {"type": "array", "items": {"type": "string"}}]
    }
    for kind in ("markdown_cell", "code_cell", "raw_cell"):
        cell = defs[kind]["properties"]
        assert cell["source"] == {"$ref": "#/definitions/misc/source"}
        assert cell["metadata"]["additionalProperties"] is True
        assert set(cell["metadata"]["properties"]) <= SCHEMA_METADATA
    bad = {"cell_type": "markdown", "id": "x", "metadata": {"tags": "not a list", "gyrolab": {"v": 1}}, "source": "а"}
    good = {**bad, "metadata": {"gyrolab": [1, "б"]}, "source": "інше"}
    valid_cells([good])
    with pytest.raises(nbformat.ValidationError):
        valid_cells([bad])
    assert cells_shape([good]) == cells_shape([{**good, "source": "", "metadata": {"gyrolab": None}}])
    assert cells_shape([bad]) != cells_shape([good])
