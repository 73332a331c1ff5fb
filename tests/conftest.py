"""Shared test setup."""
import matplotlib

matplotlib.use("Agg")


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
