"""Test setup for every path pytest collects (gyrolab/'s doctests, tests/, book/'s notebooks under nbval)."""

import os

import matplotlib

matplotlib.use("Agg")

# Every test, doctest and notebook under test derives afresh: nothing is read from, or written to, the
# derivation cache of a user or an earlier run (gyrolab.core.cache).  The kernels nbval starts inherit this.
# tests/test_cache.py and tests/test_figures.py turn it on in a temporary directory (fixture cache_on).
os.environ["GYROLAB_CACHE"] = "off"
