"""Benchmark, run by hand (not a timed test): python benchmarks/selfcheck.py [--repeat 5] [--slowest 20] [--sample N]

The response of one self-check: every typed answer of the corpus (tests/data/typed_corpus.json, written out for
every variant as ``tests/test_typed_corpus.py`` does) judged once, unremembered (the judge itself, as a press of
«Перевірити» with a text not typed before), each variant solved beforehand (the self-check solves its variant once,
when the cell runs).  Then the slowest entries are judged again ``--repeat`` times and their median kept: a first
measurement on a shared machine may hold a garbage collection or another process's turn.

Reported: the median and the 99th percentile of all checks, the slowest entries (median of the repeats), and each
as a ratio to the floor — the median of judging ``833 Гц`` for 2.12's frequency, the plainest check.  Target:
every check ≤ 100 ms.  Machines are noisy: compare ratios, not seconds.
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from test_typed_corpus import _cases  # noqa: E402  (the corpus, written out as its test does)

from gyrolab.teach.typed.judge import judge_answer  # noqa: E402

#: The target response of one check, in seconds.
TARGET = 0.100


def _once(key, task, variant, answer, typed) -> float:
    """One check, not remembered: the judge itself, with the variant's symbols (the self-check's key holds them)."""
    symbols = key._variant(task, variant).symbols
    start = time.perf_counter()
    judge_answer(answer, typed, symbols=symbols)
    return time.perf_counter() - start


def run(repeat: int = 5, slowest: int = 20, sample: int | None = None, corpus=None) -> dict:
    """Time the corpus (``corpus``: the key and the cases, written out afresh when omitted); returns the figures
    (seconds) and the slowest entries."""
    key, cases = corpus if corpus is not None else _cases()[:2]
    if sample is not None:
        cases = cases[:: max(len(cases) // sample, 1)][:sample]
    floor_answer = key.answer("2.12", "1", "f")
    floor = statistics.median(_once(key, "2.12", "1", floor_answer, "833 Гц") for _ in range(max(repeat, 5)))
    times = sorted(((_once(key, t, v, a, typed), t.id, v, a.name, typed) for t, v, a, _, typed in cases), reverse=True)
    worst = []
    for _, task, variant, name, typed in times[:slowest]:
        a = key.answer(task, variant, name)
        worst.append(
            (statistics.median(_once(key, task, variant, a, typed) for _ in range(repeat)), task, variant, typed)
        )
    worst.sort(reverse=True)
    all_times = sorted(t for t, *_ in times)
    return {
        "checks": len(all_times),
        "floor": floor,
        "median": statistics.median(all_times),
        "p99": all_times[int(0.99 * (len(all_times) - 1))],
        "worst": worst,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--slowest", type=int, default=20)
    parser.add_argument("--sample", type=int, default=None, help="judge only this many entries, evenly spread")
    args = parser.parse_args(argv)
    r = run(args.repeat, args.slowest, args.sample)
    floor = r["floor"]
    print(
        f"self-check: {r['checks']} typed answers of the corpus, one check each (floor «833 Гц»: {floor * 1e3:.2f} ms)"
    )
    print(
        f"  median {r['median'] * 1e3:.2f} ms ({r['median'] / floor:.1f}× floor), 99th percentile "
        f"{r['p99'] * 1e3:.1f} ms ({r['p99'] / floor:.1f}× floor)"
    )
    print(f"  slowest {len(r['worst'])} (median of {args.repeat}):")
    for t, task, variant, typed in r["worst"]:
        print(f"    {t * 1e3:7.1f} ms  {t / floor:6.1f}× floor  {task} {variant}  {typed[:70]}")
    over = [w for w in r["worst"] if w[0] > TARGET]
    print(f"  target ≤ {TARGET * 1e3:.0f} ms per check: {'met' if not over else f'{len(over)} over'}")
    return 0 if not over else 1


if __name__ == "__main__":
    sys.exit(main())
