"""Shared test setup."""
import os

import matplotlib

matplotlib.use("Agg")

# Every test, doctest and notebook under test derives afresh: nothing is read from the derivation cache of an
# earlier run (gyrolab.cache).  The kernels nbval starts inherit this.  tests/test_cache.py turns it on in a
# temporary directory to test the cache itself.
os.environ["GYROLAB_CACHE"] = "off"


def pytest_addoption(parser):
    parser.addoption(
        "--built-book",
        default=None,
        help="path of the built book (_build/html): runs the browser tests in tests/browser against it",
    )


def pytest_ignore_collect(collection_path, config):
    """The browser tests need a built book and a browser: they run only when --built-book is given."""
    if "browser" in collection_path.parts and config.getoption("--built-book") is None:
        return True
    return None
