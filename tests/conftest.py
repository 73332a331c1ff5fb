"""Fixtures and options of tests/ (the cache switched off and the Agg backend: ../conftest.py)."""
import pytest


@pytest.fixture
def cache_on(tmp_path, monkeypatch):
    """The derivation cache switched on, in a temporary directory (returned)."""
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(tmp_path))
    return tmp_path


def pytest_addoption(parser):
    parser.addoption(
        "--built-book",
        default=None,
        help="path of the built book (_build/html): runs the browser tests in tests/browser against it",
    )
    parser.addoption(
        "--built-pdf",
        default=None,
        help="path of the printed book (_build/pdf/gyrolab.pdf, make pdf): runs the tests in tests/pdf against it",
    )


def pytest_ignore_collect(collection_path, config):
    """The browser tests need a built book and a browser, the PDF tests a printed book: they run only when
    --built-book (--built-pdf) is given."""
    if "browser" in collection_path.parts and config.getoption("--built-book") is None:
        return True
    if "pdf" in collection_path.parts and config.getoption("--built-pdf") is None:
        return True
    return None
