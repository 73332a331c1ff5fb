"""What each animation of gyrolab.present.animation costs a chapter notebook: time to generate and bytes of HTML.

Run by hand (not a timed test): ``python benchmarks/animation.py [--repeat 3]``.  Prints, per animation, the best
of ``repeat`` generations (simulation + encoding, the models already compiled) as seconds and as a fraction of the
1 s a chapter cell may take, the HTML's bytes as a fraction of the 150 kB budget, and once the compilation of the
four models in this process (what the first animation of a notebook pays if nothing before it compiled its model).

Examples
--------
>>> rows = measure(repeat=1, only=("impulse_animation",))
>>> sorted(rows[0]) == ["bytes", "bytes_ratio", "data_bytes", "frames", "name", "seconds", "time_ratio"]
True
"""

from __future__ import annotations

import argparse
import time

from gyrolab.mechanics import models
from gyrolab.present import animation as A

__all__ = ["ANIMATIONS", "TIME_BUDGET_S", "compile_seconds", "measure", "main"]

ANIMATIONS = (
    A.impulse_animation,
    A.step_moment_animation,
    A.gyropendulum_animation,
    A.gimbal_animation,
    A.gyrocompass_animation,
)
#: What one animation cell may take in a notebook build.
TIME_BUDGET_S = 1.0


def compile_seconds() -> float:
    """Seconds to derive (or read from the cache) and compile the four models, once per process."""
    start = time.perf_counter()
    for build in (models.balanced_gyroscope, models.gyropendulum, models.gimbal_model, models.pendulous_gyrocompass):
        build()
    return time.perf_counter() - start


def measure(repeat: int = 3, only=None) -> list[dict]:
    """Per animation: frames, best seconds of ``repeat`` generations, HTML bytes (and of them the data),
    budget ratios."""
    rows = []
    for make in ANIMATIONS:
        if only and make.__name__ not in only:
            continue
        best, anim = float("inf"), None
        for _ in range(repeat):
            start = time.perf_counter()
            anim = make()
            html = anim._repr_html_()
            best = min(best, time.perf_counter() - start)
        data = len(anim.payload()["x"]["b64"]) + len(anim.payload()["y"]["b64"])
        rows.append(
            {
                "name": make.__name__,
                "frames": anim.frames,
                "seconds": best,
                "time_ratio": best / TIME_BUDGET_S,
                "bytes": len(html.encode("utf-8")),
                "data_bytes": data,
                "bytes_ratio": len(html.encode("utf-8")) / A.PAYLOAD_BUDGET,
            }
        )
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    print(f"compiling the four models: {compile_seconds():.2f} s (once per process)")
    print(f"{'animation':26} {'frames':>6} {'time, s':>8} {'of 1 s':>7} {'HTML, B':>8} {'data, B':>8} {'of 150 kB':>9}")
    for r in measure(args.repeat):
        print(
            f"{r['name']:26} {r['frames']:>6} {r['seconds']:>8.3f} {r['time_ratio']:>7.2f} {r['bytes']:>8} "
            f"{r['data_bytes']:>8} {r['bytes_ratio']:>9.2f}"
        )


if __name__ == "__main__":
    main()
