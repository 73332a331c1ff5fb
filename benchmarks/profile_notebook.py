"""Profile one notebook's cold run, by hand (not a timed test):
python benchmarks/profile_notebook.py chapter2 [--cprofile out.prof]

The notebook runs in an in-process IPython kernel (its display hooks, the widgets' comms and the inline backend as
in a real kernel, which a script from ``nbconvert --to script`` lacks: there the pickers' and views' renderings
would not run), with an empty derivation cache (a fresh ``GYROLAB_CACHE_DIR``).  Printed: the CPU seconds of the
import cell and of the rest, and the costliest cells.  With ``--cprofile`` every cell after the first runs under
cProfile and the statistics are written for ``python -m pstats``; cProfile inflates sympy's many small calls
several times over, so read its shares beside the CPU seconds of the plain run.  Findings:
benchmarks/cold-notebooks.md.
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pathlib
import tempfile
import time

import nbformat
from ipykernel.inprocess.manager import InProcessKernelManager

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("notebook", help="a notebook of book/ by its stem, e.g. chapter2")
    parser.add_argument(
        "--cprofile", metavar="FILE", help="profile the cells after the first and write the statistics here"
    )
    parser.add_argument("--cells", type=int, default=15, help="how many of the costliest cells to list")
    args = parser.parse_args()
    path = ROOT / "book" / f"{args.notebook}.ipynb"
    if not path.exists():
        parser.error(f"no notebook {path}")
    os.environ["GYROLAB_CACHE"] = "on"
    os.environ["GYROLAB_CACHE_DIR"] = tempfile.mkdtemp(prefix="gyrolab-cold-")
    cells = [c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code"]
    os.chdir(path.parent)
    manager = InProcessKernelManager()
    manager.start_kernel()
    shell = manager.kernel.shell
    shell.run_cell("%matplotlib inline")
    profile = cProfile.Profile() if args.cprofile else None
    spent = []
    for k, source in enumerate(cells):
        start = time.process_time()
        if profile is not None and k == 1:
            profile.enable()
        result = shell.run_cell(source)
        spent.append((time.process_time() - start, k, (source.strip().splitlines() or [""])[0][:80]))
        if not result.success:
            raise SystemExit(f"cell {k} failed: {result.error_in_exec or result.error_before_exec}")
    if profile is not None:
        profile.disable()
        profile.dump_stats(args.cprofile)
    print(
        f"{path.name}: import cell {spent[0][0]:.2f} s CPU, the other {len(cells) - 1} cells "
        f"{sum(s for s, _, _ in spent[1:]):.2f} s CPU"
    )
    for seconds, k, first_line in sorted(spent[1:], reverse=True)[: args.cells]:
        print(f"{seconds:6.2f} s  cell {k:3d}  {first_line}")


if __name__ == "__main__":
    main()
