"""The built book — its pages (every variant), the search index, the figures — holds no reader-text defect.

Runs with
``--built-book _build/html`` (tests/conftest.py)."""

import pathlib

import pytest
from strict import check
from surfaces import figures_surface, pages_surface, search_surface


@pytest.fixture(scope="module")
def built(pytestconfig) -> pathlib.Path:
    option = pytestconfig.getoption("--built-book")
    if option is None:  # the file named on the command line, without the option
        raise pytest.UsageError("tests/audit/test_audit_built.py reads the built book: give --built-book _build/html")
    path = pathlib.Path(option).resolve()
    if not (path / "index.html").is_file():
        raise FileNotFoundError(f"--built-book {path} holds no built book: jupyter-book build . first")
    return path


def test_the_pages_as_a_reader_reads_them(built):
    check("pages", pages_surface(built))


def test_the_search_index(built):
    check("search", search_surface(built))


def test_the_figures_by_their_texts(built):
    check("figures", figures_surface(built))
