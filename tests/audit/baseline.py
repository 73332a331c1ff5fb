"""The open defects of every surface, as they stand: ``tests/audit/known.json``.

The baseline is a list of defects still to fix, not an allow-list: issue 23's goal is an empty file.  Each entry is
one defect on one surface — its kind, the stable place (``where``) and the offending text (``match``) — with how
many times it occurs there (``count``) and one example for the person who fixes it (an excerpt and a finer place).
A surface's test fails on a finding the baseline does not list (a new defect, or one more of a listed defect) and on
an entry that occurs fewer times than it says (a defect fixed without its entry removed): the file can only shrink,
and it never goes stale.  Whoever fixes a defect lowers its count or deletes its entry; ``python
tests/audit/report.py --update-known`` rewrites the entries of the surfaces it ran from what they find.

Examples
--------
>>> from catalogue import Finding
>>> found = [Finding("english", "Home", "На початок (Home)", "book/chapter2.html")] * 2
>>> known = {"entries": [entry("pages", found[0], 1)]}
>>> differences("pages", found, known)
(['pages · book/chapter2.html · english · «Home»: 2 found, 1 known — e.g. На початок (Home)'], [])
>>> differences("pages", found[:1], known), differences("pages", [], known)[1]
(([], []), ['pages · book/chapter2.html · english · «Home»: 1 known, 0 found — fixed? lower the count or delete the entry'])
"""
from __future__ import annotations

import json
import pathlib
from collections import Counter

from catalogue import KINDS, Finding

__all__ = ["KNOWN", "ABOUT", "load", "save", "entry", "differences", "updated", "counts", "message", "check"]

KNOWN = pathlib.Path(__file__).with_name("known.json")
ABOUT = ("The reader-text defects still open on each surface (CONTRIBUTING.md, 'The reader-text audit'). "
         "Not an allow-list: a defect fixed is an entry deleted, and issue 23's goal is an empty list. "
         "An entry is counted by surface, where, kind and match; 'example' only helps to find it.")


def _key(surface: str, f: Finding) -> tuple:
    return surface, f.where, f.kind, f.match


def load(path: pathlib.Path = KNOWN) -> dict:
    """The baseline as stored (an empty one when the file does not exist yet)."""
    if not path.exists():
        return {"about": ABOUT, "entries": []}
    data = json.loads(path.read_text(encoding="utf-8"))
    for e in data["entries"]:
        if e["kind"] not in KINDS or not isinstance(e["count"], int) or e["count"] < 1:
            raise ValueError(f"{path}: a malformed entry {e}: kind one of {', '.join(KINDS)}, count a positive whole number")
    return data


def save(known: dict, path: pathlib.Path = KNOWN) -> None:
    entries = sorted(known["entries"], key=lambda e: (e["surface"], e["where"], KINDS.index(e["kind"]), e["match"]))
    lines = ",\n".join("  " + json.dumps(e, ensure_ascii=False) for e in entries)  # an entry a line: diffs read as a list
    path.write_text(f'{{\n "about": {json.dumps(ABOUT, ensure_ascii=False)},\n "entries": [\n{lines}\n ]\n}}\n', encoding="utf-8")


def entry(surface: str, f: Finding, count: int) -> dict:
    example = f"{f.at}: {f.excerpt}" if f.at else f.excerpt
    return {"surface": surface, "where": f.where, "kind": f.kind, "match": f.match, "count": count, "example": example}


def _known_counts(surface: str, known: dict) -> Counter:
    return Counter({(e["surface"], e["where"], e["kind"], e["match"]): e["count"] for e in known["entries"] if e["surface"] == surface})


def differences(surface: str, findings: list[Finding], known: dict) -> tuple[list[str], list[str]]:
    """What ``findings`` of ``surface`` have that the baseline does not (new), and what the baseline lists that no
    longer occurs as often (gone), one line each."""
    found = Counter(_key(surface, f) for f in findings)
    first = {}
    for f in findings:
        first.setdefault(_key(surface, f), f)
    listed = _known_counts(surface, known)
    new = [f"{' · '.join(k[:3])} · «{k[3]}»: {n} found, {listed[k]} known — e.g. {_example(first[k])}"
           for k, n in sorted(found.items()) if n > listed[k]]
    gone = [f"{' · '.join(k[:3])} · «{k[3]}»: {n} known, {found[k]} found — fixed? lower the count or delete the entry"
            for k, n in sorted(listed.items()) if n > found[k]]
    return new, gone


def _example(f: Finding) -> str:
    return f"{f.at}: {f.excerpt}" if f.at else f.excerpt


def message(surface: str, new: list[str], gone: list[str], limit: int = 40) -> str:
    """The failure of a surface's test: what is new, what is gone, and what to do."""
    parts = []
    if new:
        parts.append(f"{len(new)} defects on surface «{surface}» that tests/audit/known.json does not list "
                     f"(fix them; the catalogue is tests/audit/catalogue.py):\n  " + "\n  ".join(new[:limit]))
    if gone:
        parts.append(f"{len(gone)} entries of tests/audit/known.json for surface «{surface}» no longer occur as often "
                     f"(lower their count or delete them):\n  " + "\n  ".join(gone[:limit]))
    return "\n".join(parts)


def updated(known: dict, findings_by_surface: dict[str, list[Finding]]) -> dict:
    """The baseline with the entries of the surfaces in ``findings_by_surface`` replaced by what they found; the
    other surfaces' entries kept."""
    entries = [e for e in known["entries"] if e["surface"] not in findings_by_surface]
    for surface, findings in findings_by_surface.items():
        found = Counter(_key(surface, f) for f in findings)
        first = {}
        for f in findings:
            first.setdefault(_key(surface, f), f)
        entries += [entry(surface, first[k], n) for k, n in found.items()]
    return {"about": ABOUT, "entries": entries}


def counts(findings_by_surface: dict[str, list[Finding]]) -> dict[str, Counter]:
    """How many findings of each kind each surface has."""
    return {surface: Counter(f.kind for f in findings) for surface, findings in findings_by_surface.items()}


def check(surface: str, findings: list[Finding]) -> None:
    """Fail (``AssertionError``, this is a test's helper) unless ``findings`` are exactly what known.json lists for
    ``surface``."""
    new, gone = differences(surface, findings, load())
    if new or gone:
        raise AssertionError(message(surface, new, gone))
