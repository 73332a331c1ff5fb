"""The reader-text audit's counts: ``python tests/audit/report.py [--built-book _build/html] [--built-pdf FILE]``.

Runs every surface it can (tests/audit/surfaces.py: the ones that need no build always; the built pages, the search
index and the figures with ``--built-book``; the printed book with ``--built-pdf``) and prints a table of how many
defects of each kind (tests/audit/catalogue.py) each surface has (every surface's test requires none).

* ``--list [FILE]`` writes every finding, one a line (surface, where, kind, the match, the finer place, an excerpt),
  to FILE or to stdout;
* ``--surface NAME`` (repeatable) runs only those surfaces;
* ``--summary`` ends with one line of counts (what ``.ci/run`` puts in its summary).

Examples
--------
>>> from catalogue import Finding
>>> print(table({"cli": [Finding("english", "usage", "usage: …", "--help (stdout)")]}, {"cli": 1.23}))
kind                 cli  total
truth-value            0      0
raw-tex                0      0
code-syntax            0      0
identifier             0      0
english                1      1
decimal-point          0      0
hyphen-minus           0      0
numeral-agreement      0      0
proper-name-case       0      0
total                  1      1
seconds              1.2
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
for _path in (str(ROOT), str(HERE)):  # the checkout's gyrolab, and the audit's own modules
    if _path not in sys.path:
        sys.path.insert(0, _path)

from catalogue import KINDS  # noqa: E402
from strict import counts  # noqa: E402
from surfaces import SURFACES, run_surface  # noqa: E402

__all__ = ["main", "table", "summary"]


def table(findings_by_surface: dict, seconds: dict) -> str:
    """Counts per kind (rows) per surface (columns), with the totals and the time taken."""
    names = list(findings_by_surface)
    per = counts(findings_by_surface)
    widths = [max(6, len(n) + 1) for n in names]

    def row(label, cells, total=""):
        return label.ljust(18) + "".join(str(c).rjust(w) for c, w in zip(cells, widths)) + str(total).rjust(7)

    lines = [row("kind", names, "total")]
    for kind in KINDS:
        cells = [per[n][kind] for n in names]
        lines.append(row(kind, cells, sum(cells)))
    totals = [sum(per[n].values()) for n in names]
    lines.append(row("total", totals, sum(totals)))
    lines.append(row("seconds", [f"{seconds[n]:.1f}" for n in names]).rstrip())
    return "\n".join(lines)


def summary(findings_by_surface: dict) -> str:
    """One line: the defects found, by kind, and by surface.

    >>> from catalogue import Finding
    >>> summary({"cli": [Finding("english", "usage", "")], "pages": []})
    '1 open defects (english 1; cli 1, pages 0)'
    """
    per = counts(findings_by_surface)
    by_kind = {k: sum(c[k] for c in per.values()) for k in KINDS}
    kinds = ", ".join(f"{k} {n}" for k, n in by_kind.items() if n)
    surfaces = ", ".join(f"{s} {sum(c.values())}" for s, c in per.items())
    return f"{sum(by_kind.values())} open defects ({kinds}{'; ' if kinds else ''}{surfaces})"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python tests/audit/report.py",
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--built-book", type=pathlib.Path, help="the built book (_build/html): pages, search, figures")
    parser.add_argument("--built-pdf", type=pathlib.Path, help="the printed book (_build/pdf/gyrolab.pdf)")
    parser.add_argument("--surface", action="append", choices=list(SURFACES), help="run only this surface (repeatable)")
    parser.add_argument("--list", nargs="?", const="-", metavar="FILE", help="write every finding to FILE (or stdout)")
    parser.add_argument("--summary", action="store_true", help="end with one line of counts, by kind and by surface")
    args = parser.parse_args(argv)
    os.environ["GYROLAB_CACHE"] = "off"  # as the test suite runs them (conftest.py)
    chosen = args.surface or [
        name
        for name, (needs, _) in SURFACES.items()
        if needs is None or (needs == "book" and args.built_book) or (needs == "pdf" and args.built_pdf)
    ]
    findings, seconds = {}, {}
    for name in chosen:
        start = time.perf_counter()
        findings[name] = run_surface(name, args.built_book, args.built_pdf)
        seconds[name] = time.perf_counter() - start
    skipped = [n for n in SURFACES if n not in findings]
    print(table(findings, seconds))
    if skipped:
        print(f"not run: {', '.join(skipped)} (--built-book, --built-pdf)")
    if args.summary:
        print(summary(findings) + (f"; not run: {', '.join(skipped)}" if skipped else ""))
    if args.list:
        lines = [f"{s}\t{f.where}\t{f.kind}\t{f.match}\t{f.at}\t{f.excerpt}" for s, fs in findings.items() for f in fs]
        if args.list == "-":
            print("\n".join(lines))
        else:
            pathlib.Path(args.list).write_text("\n".join(lines) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
