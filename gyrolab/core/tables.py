"""Loading the book's tables from ``gyrolab/data``.

Every table is a CSV file whose leading ``#`` lines say where it was printed.
Column headers carry their unit in brackets (``"radius [km]"``); cells keep the
printed strings, so that the printed precision stays known.

Examples
--------
>>> t = read_table("answers_1_1.csv")
>>> t.unit("J")
'1e37 kg*m^2'
>>> t.rows[2]["planet"], t.rows[2]["J"]
('earth', '7.936')
>>> t.source.splitlines()[0][:40]
'Printed answers to task 1.1 (practicum, '
"""

from __future__ import annotations

import csv
import io
import os
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

from gyrolab.core.printed import parse_printed
from gyrolab.core.units import ureg

__all__ = ["Table", "read_table"]

_HEADER = re.compile(r"^(?P<name>[^\[\]]+?)\s*(?:\[(?P<unit>[^\]]+)\])?$")


@dataclass(frozen=True)
class Table:
    """A data table: column names, their units, the printed cells and the source note."""

    filename: str
    source: str
    columns: tuple[str, ...]
    units: dict
    rows: tuple[dict, ...]

    def unit(self, column: str) -> str | None:
        """The unit of ``column`` as written in the header (``None`` for a unitless column)."""
        if column not in self.units:
            raise KeyError(f"{self.filename} has no column {column!r}; columns: {', '.join(self.columns)}")
        return self.units[column]

    def column(self, column: str) -> list[str]:
        """All printed cells of ``column``."""
        self.unit(column)
        return [row[column] for row in self.rows]

    def quantity(self, row: dict, column: str):
        """The printed cell ``row[column]`` times the column's unit, as a pint quantity.

        >>> t = read_table("planets_practicum.csv")
        >>> t.quantity(t.row("planet", "earth"), "radius")
        <Quantity(6378.0, 'kilometer')>
        """
        return parse_printed(row[column]) * ureg.parse_expression(self.unit(column))

    def variants(self) -> tuple[str, ...]:
        """The ``variant`` column: a task's variant ids, in the table's order."""
        return tuple(self.column("variant"))

    def variant_labels(self, fmt) -> dict:
        """``{variant: fmt(row)}`` over the rows: the Ukrainian labels of a task's variants."""
        return {row["variant"]: fmt(row) for row in self.rows}

    def row(self, key_column: str, key: str) -> dict:
        """The row whose ``key_column`` equals ``key``."""
        for row in self.rows:
            if row[key_column] == key:
                return row
        known = ", ".join(r[key_column] for r in self.rows)
        raise KeyError(f"{self.filename}: no row with {key_column}={key!r}; known: {known}")


def list_tables() -> list[str]:
    """Names of all data files shipped with gyrolab."""
    return sorted(p.name for p in resources.files("gyrolab.data").iterdir() if p.name.endswith(".csv"))


def read_table(source) -> Table:
    """Read a table: ``gyrolab/data/<source>`` for a name (``"tasks_4_1.csv"``), or the file at a path.

    ``#`` lines at the top are the source note.  The package's own tables are read once per process; a file
    given by its path (a new task's table while it is being written, a test's) is read on every call.

    Raises
    ------
    FileNotFoundError
        If no such table is shipped (the message lists the ones that are), or no file is at the path.
    ValueError
        For a malformed header or a row with the wrong number of cells (the message names file and line).
    """
    if isinstance(source, os.PathLike):
        path = Path(source)
        if not path.is_file():
            raise FileNotFoundError(f"no table file {str(path)!r}")
        return _parse(path.read_text(encoding="utf-8"), str(path))
    if not isinstance(source, str):
        raise TypeError(
            "a table is named by its file name in gyrolab/data or given as a path, got "
            f"{type(source).__name__} {source!r}"
        )
    return _package_table(source)


@lru_cache(maxsize=None)
def _package_table(filename: str) -> Table:
    path = resources.files("gyrolab.data") / filename
    if not path.is_file():
        raise FileNotFoundError(f"no data table {filename!r}; available: {', '.join(list_tables())}")
    return _parse(path.read_text(encoding="utf-8"), filename)


def _parse(text: str, filename: str) -> Table:
    lines = text.splitlines()
    note = []
    while lines and lines[0].startswith("#"):
        note.append(lines.pop(0).lstrip("#").strip())
    reader = csv.reader(io.StringIO("\n".join(lines)))
    header = next(reader)
    columns, units = [], {}
    for cell in header:
        m = _HEADER.match(cell.strip())
        if m is None:
            raise ValueError(
                f"{filename}: header cell {cell!r} is not 'name' or 'name [unit]' (use [dimensionless] for a ratio)"
            )
        name = m.group("name").strip()
        if name in units:
            raise ValueError(f"{filename}: column {name!r} appears twice in the header")
        columns.append(name)
        units[name] = m.group("unit")
    rows = []
    for lineno, cells in enumerate(reader, start=len(note) + 2):
        if not cells:
            continue
        if len(cells) != len(columns):
            raise ValueError(f"{filename}, line {lineno}: {len(cells)} cells, header has {len(columns)}")
        rows.append(dict(zip(columns, (c.strip() for c in cells))))
    return Table(filename, "\n".join(note), tuple(columns), units, tuple(rows))
