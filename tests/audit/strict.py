"""Every surface of the audit is strict: its test fails on any finding, each listed with where it is and how to see it.

Issue 23 ended with no open defect on any surface; the baseline of open defects that the audit kept while they were
being fixed (``known.json``) went with them.  A new defect fails its surface's test at once.

Examples
--------
>>> from catalogue import Finding
>>> found = [Finding("english", "Home", "На початок (Home)", "book/chapter2.html", "заголовок")]
>>> print(failure("pages", found))
1 reader-text defects on surface «pages» (the catalogue: tests/audit/catalogue.py):
  book/chapter2.html · english · «Home» — заголовок: На початок (Home)
>>> failure("pages", [])
''
"""

from __future__ import annotations

from collections import Counter

from catalogue import Finding

__all__ = ["failure", "check", "counts"]


def failure(surface: str, findings: list[Finding], limit: int = 40) -> str:
    """The failure of a surface's test: every finding (the first ``limit``), or ``""`` when there is none."""
    if not findings:
        return ""
    lines = [f"{f.where} · {f.kind} · «{f.match}» — {f.at + ': ' if f.at else ''}{f.excerpt}" for f in findings[:limit]]
    more = f"\n  … and {len(findings) - limit} more" if len(findings) > limit else ""
    return (
        f"{len(findings)} reader-text defects on surface «{surface}» (the catalogue: tests/audit/catalogue.py):\n  "
        + "\n  ".join(lines)
        + more
    )


def check(surface: str, findings: list[Finding]) -> None:
    """Fail (``AssertionError``: this is a test's helper) on any finding of ``surface``."""
    if findings:
        raise AssertionError(failure(surface, findings))


def counts(findings_by_surface: dict[str, list[Finding]]) -> dict[str, Counter]:
    """How many findings of each kind each surface has."""
    return {surface: Counter(f.kind for f in findings) for surface, findings in findings_by_surface.items()}
