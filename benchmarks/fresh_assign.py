"""``assign --fresh-variants`` for a large group: time and peak memory, as figures (not a timed test).

    python benchmarks/fresh_assign.py                      # 10 000 students, 5 tasks (TASKS)
    python benchmarks/fresh_assign.py --students 1000 --tasks 2.12,4.1

Prints the seconds of each phase — drawing the fresh variants (each candidate solved and its key's answers judged,
:mod:`gyrolab.teach.handout.fresh`), writing the folders (the key, the sheets, the personal notebooks: each fresh
variant's solution handed from drawing to the shared answer key, not solved again, and its sheet section and notebook
block built, searched for leaks and encoded, since no two students share one) — the whole, and the process's peak
resident memory (the libraries included).  The targets of issue 29 are 10 s and 500 MB for 10 000 students.  Runs
with GYROLAB_CACHE=off (derivations, not reads of the cache).

Measured on 2 shared cores (load average 3–5), 1 000 students, medians of 3 runs interleaved with ad58ce7 by
farm-bench: 21.7 s (drawing 7.6, writing 14.5), 269 MB at 8450c97 against 45.4 s (12.1, 33.2), 261 MB at ad58ce7; the
whole process's CPU time 0.49 of ad58ce7's.  10 000 students, one run at 8450c97 (load 3.3): 219.0 s (drawing 80.0,
writing 139.0), 1010 MB — the fresh blocks kept from the leak guard until written (~23 KB each, tracemalloc of 300
students) and the key's solutions (~9 KB each) are most of the memory.

At 1a60021 (unit strings and expressions parsed once, symbols typeset once): 500 students, 3 pairs by farm-bench
against c5e8849, wall ratio 0.65 (drawing 4.0 → 1.8 s, writing 6.0 → 3.9 s); 10 000 students, one run on an idle
machine: 110.9 s (drawing 38.7, writing 72.1), 952 MB.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("GYROLAB_CACHE", "off")
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from gyrolab.teach.formats.group import parse_group  # noqa: E402  (after the path and the cache switch)
from gyrolab.teach.handout.assign import assign_variants  # noqa: E402
from gyrolab.teach.handout.folder import write_assignment  # noqa: E402

#: Five tasks, as the teacher benchmark's (benchmarks/timings.py), two of them (2.12, 4.9) with fresh variants: its 2.8
#: is replaced by 4.9, since 2.8's spans hold a few thousand distinct data only — 10 000 students cannot each have
#: one of their own, and ``assign`` says so (:func:`gyrolab.teach.handout.fresh.capacity`).
TASKS = ("1.1", "2.2", "2.7", "2.12", "4.9")


def _peak_rss_mb() -> float:
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1 << 20) if sys.platform == "darwin" else peak / 1024


def benchmark(n_students: int = 10_000, tasks=TASKS, seed: int = 0) -> dict:
    """The figures of one run: ``draw_s``, ``write_s``, ``seconds`` (both), ``peak_rss_mb``, ``files``, ``fresh``
    (how many fresh variants were drawn)."""
    for task in assign_variants(parse_group("id\nS\n"), tasks, seed, fresh=True).tasks:  # the spans, derived once
        task.solve(task.variants[0])
    text = "id,name\n" + "".join(f"S{i:05d},Студентка-{i} Прізвище\n" for i in range(1, n_students + 1))
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        assignment = assign_variants(parse_group(text), tasks, seed, fresh=True)
        draw_s = time.perf_counter() - start
        written = write_assignment(assignment, Path(tmp) / "out")
        seconds = time.perf_counter() - start
    return {
        "students": n_students,
        "tasks": ",".join(tasks),
        "fresh": sum(len(v) for v in (assignment.fresh or {}).values()),
        "draw_s": draw_s,
        "write_s": seconds - draw_s,
        "seconds": seconds,
        "peak_rss_mb": _peak_rss_mb(),
        "files": len(written),
        "targets": {"seconds": 10, "peak_rss_mb": 500},
    }


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=10_000)
    parser.add_argument("--tasks", default=",".join(TASKS))
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    r = benchmark(args.students, tuple(args.tasks.split(",")), args.seed)
    print(
        f"assign --fresh-variants, {r['students']:,} students × tasks {r['tasks']} ({r['fresh']:,} fresh variants): "
        f"{r['seconds']:.1f} s (target ≤ 10 s) — drawing {r['draw_s']:.1f} s, writing {r['write_s']:.1f} s "
        f"({r['files']:,} files); peak memory {r['peak_rss_mb']:.0f} MB (target ≤ 500 MB)"
    )


if __name__ == "__main__":
    main()
