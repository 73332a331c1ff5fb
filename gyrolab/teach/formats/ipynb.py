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
from json.encoder import encode_basestring

import nbformat

from gyrolab.core.jsontext import dumps_indented

__all__ = ["cell_text", "notebook_text", "metadata_text", "fill_text", "fill_lines", "valid_cells", "cells_shape"]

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


def metadata_text(metadata: dict) -> str:
    """The notebook's metadata as it stands in its file (:func:`notebook_text`): the transient keys dropped, as
    nbformat drops them, and indented as the value of ``"metadata"``."""
    meta = {k: v for k, v in metadata.items() if k not in ("orig_nbformat", "orig_nbformat_minor", "signature")}
    return _indented(_dumps(meta), 1)


def notebook_text(metadata: dict | str, cells: list[str], nbformat_version: int = 4, nbformat_minor: int = 5) -> str:
    """The notebook's file text from its metadata (a dict, or its :func:`metadata_text`) and its cells'
    :func:`cell_text`, as ``nbformat.writes`` makes it.

    No trailing line break, as nbformat's; the metadata's transient keys are dropped as nbformat drops them.
    """
    meta = metadata if isinstance(metadata, str) else metadata_text(metadata)
    body = ",\n  ".join(cells)
    listed = f"[\n  {body}\n ]" if cells else "[]"
    return (
        f'{{\n "cells": {listed},\n "metadata": {meta},\n'
        f' "nbformat": {int(nbformat_version)},\n "nbformat_minor": {int(nbformat_minor)}\n}}'
    )


def fill_text(template: str, holes: dict[str, object]) -> str:
    """``template`` (JSON text of nbformat's layout) with each string value ``hole`` in it replaced by the value
    ``holes[hole]`` encoded where the hole stood (indented to its line), as if that value had been encoded there.

    For notebooks that differ in a few values only (a group's personal notebooks: the student, the variants), the
    rest is encoded once.  Each hole must stand exactly once in ``template``, as a value (``ValueError`` else).

    >>> t = _dumps({"a": {"who": "?who", "n": 1}})
    >>> who = {"name": "Ївга", "id": "1"}
    >>> fill_text(t, {"?who": who}) == _dumps({"a": {"who": who, "n": 1}})
    True
    """
    for hole, value in holes.items():
        encoded = encode_basestring(hole)
        before, found, after = template.partition(encoded)
        if not found or encoded in after:
            raise ValueError(f"the hole {hole!r} is not in the template exactly once")
        line = before[before.rfind("\n") + 1 :]
        template = before + _indented(_dumps(value), len(line) - len(line.lstrip(" "))) + after
    return template


def fill_lines(text: str, holes: dict[str, str]) -> str:
    r"""A :func:`cell_text` whose source holds each ``hole`` as a line of its own (ending with a line break), with
    that line replaced by the lines of ``holes[hole]`` (text ending with a line break, or empty): what
    :func:`cell_text` would make of the source with that text in place of the hole line.

    Splitting into lines is splitting each part: the text before a hole ends with a line break, and so does the
    hole's text.  ``ValueError`` if a hole is not in ``text`` exactly once as a line, or its text does not end so.

    >>> cell = {"cell_type": "markdown", "id": "t", "metadata": {}, "source": "# Так\n?who\nкінець"}
    >>> filled = fill_lines(cell_text(cell), {"?who\n": "**ПІБ:** Ївга\u2028Ко  \n"})
    >>> filled == cell_text({**cell, "source": "# Так\n**ПІБ:** Ївга\u2028Ко  \nкінець"})
    True
    >>> fill_lines(cell_text(cell), {"?who\n": ""}) == cell_text({**cell, "source": "# Так\nкінець"})
    True
    """
    for hole, lines in holes.items():
        encoded = encode_basestring(hole)
        before, found, after = text.partition(encoded)
        pad = before[before.rfind("\n") + 1 :]
        if not found or encoded in after or pad.strip() or not hole.endswith("\n") or "\n" in hole[:-1]:
            raise ValueError(f"the hole {hole!r} is not a line of the cell exactly once")
        if lines and not lines.endswith("\n"):
            raise ValueError(f"a hole's text must end with a line break: {lines[-40:]!r}")
        parts = lines.splitlines(True)
        if parts:
            text = before + (",\n" + pad).join(map(encode_basestring, parts)) + after
        elif before.endswith(",\n" + pad):  # nothing in its place: the line goes, with the comma before it
            text = before[: -len(",\n" + pad)] + after
        else:  # the first line: the comma after it goes
            text = before + after.removeprefix(",\n" + pad)
    return text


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
