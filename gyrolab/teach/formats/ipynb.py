"""A notebook's ``.ipynb`` text as ``nbformat.writes`` makes it, assembled from cells encoded once.

Thousands of personal notebooks share their task blocks: the same cells for every student with the same variant.
``nbformat.writes`` deep-copies, validates and JSON-encodes (with the pure-Python encoder that ``indent`` needs)
every notebook whole; here a cell is encoded once (:func:`cell_text`) and a notebook's text is joined from its
cells' texts and its metadata (:func:`notebook_text`), byte for byte what ``nbformat.writes`` writes for the same
notebook (tests/test_ipynb.py compares them over every kind of personal notebook).  Validation is the caller's, once
per distinct cell (:func:`valid_cells`), not once per notebook — and, where only texts differ, once per shape
(:func:`cells_shape`).

Examples
--------
>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# Так\\nі ні", id="a")])
>>> notebook_text(nb.metadata, [cell_text(c) for c in nb.cells]) == nbformat.writes(nb)
True
"""

from __future__ import annotations

import copy
import json

import nbformat

from gyrolab.core.jsontext import dumps_indented

__all__ = ["cell_text", "notebook_text", "valid_cells", "cells_shape"]

#: The keys of a cell's metadata that the notebook format (nbformat 4.5's schema) says anything of; any other key may
#: hold any value (the schema's ``additionalProperties: true``; tests/test_ipynb.py reads the schema for both).
SCHEMA_METADATA = frozenset({"name", "tags", "jupyter", "execution", "collapsed", "scrolled", "format"})


def _dumps(value) -> str:
    """nbformat's own JSON layout (nbformat.v4.nbjson.JSONWriter.writes: ``indent=1, sort_keys=True``)."""
    return dumps_indented(value, sort_keys=True)


def _indented(text: str, spaces: int) -> str:
    """``text`` with every line after the first indented (JSON strings hold no raw line break, so this is safe)."""
    return text.replace("\n", "\n" + " " * spaces)


def cell_text(cell: dict) -> str:
    """One cell as it stands in a notebook's ``cells`` list in nbformat's layout (the indent of that list included).

    Its source and outputs are split into lines and its ``trusted`` flag dropped, as ``nbformat.writes`` does.

    >>> print(cell_text({"cell_type": "markdown", "id": "x", "metadata": {}, "source": "а\\nб"}))
    {
       "cell_type": "markdown",
       "id": "x",
       "metadata": {},
       "source": [
        "а\\n",
        "б"
       ]
      }
    """
    source, metadata = cell.get("source"), cell.get("metadata")
    if isinstance(source, str) and isinstance(metadata, dict) and not cell.get("outputs") and "attachments" not in cell:
        # nothing but the source to split and the flag to drop: what nbformat's steps below do to such a cell
        one = {**cell, "source": source.splitlines(True)}
        if "trusted" in metadata:
            one["metadata"] = {k: v for k, v in metadata.items() if k != "trusted"}
        return _indented(_dumps(one), 2)
    one = nbformat.from_dict({"cells": [copy.deepcopy(cell)], "metadata": {}})
    nbformat.v4.rwbase.split_lines(one)
    nbformat.v4.rwbase.strip_transient(one)
    return _indented(_dumps(one.cells[0]), 2)


def notebook_text(metadata: dict, cells: list[str], nbformat_version: int = 4, nbformat_minor: int = 5) -> str:
    """The notebook's file text from its metadata and its cells' :func:`cell_text`, as ``nbformat.writes`` makes it.

    No trailing line break, as nbformat's; the metadata's transient keys are dropped as nbformat drops them.
    """
    meta = {k: v for k, v in metadata.items() if k not in ("orig_nbformat", "orig_nbformat_minor", "signature")}
    body = ",\n  ".join(cells)
    listed = f"[\n  {body}\n ]" if cells else "[]"
    return (
        f'{{\n "cells": {listed},\n "metadata": {_indented(_dumps(meta), 1)},\n'
        f' "nbformat": {int(nbformat_version)},\n "nbformat_minor": {int(nbformat_minor)}\n}}'
    )


def valid_cells(cells: list[dict]) -> None:
    """Raise ``nbformat.ValidationError`` unless every cell is a valid nbformat 4.5 cell (checked in one notebook)."""
    nbformat.validate(nbformat.v4.new_notebook(cells=[nbformat.from_dict(c) for c in cells]))


def cells_shape(cells: list[dict]) -> str:
    """What :func:`valid_cells` can tell from ``cells``: each cell as it is, but a source that is one string is ``""``
    (the schema asks of it only that it be a string) and the value of a metadata key the schema names nothing of
    (:data:`SCHEMA_METADATA`) is ``null``.  Cells of one shape are valid or invalid together, so a caller that has
    validated cells of a shape need not validate the next cells of that shape.

    >>> a = {"cell_type": "markdown", "id": "x", "metadata": {"gyrolab": {"v": 1}}, "source": "а"}
    >>> cells_shape([a]) == cells_shape([{**a, "source": "б", "metadata": {"gyrolab": {"v": 2}}}])
    True
    >>> cells_shape([a]) == cells_shape([{**a, "id": "y"}]), cells_shape([a]) == cells_shape([{**a, "source": ["а"]}])
    (False, False)
    """
    shapes = []
    for cell in cells:
        shape = dict(cell)
        if isinstance(shape.get("source"), str):
            shape["source"] = ""
        if isinstance(shape.get("metadata"), dict):
            shape["metadata"] = {k: (v if k in SCHEMA_METADATA else None) for k, v in shape["metadata"].items()}
        shapes.append(shape)
    return json.dumps(shapes, sort_keys=True)
