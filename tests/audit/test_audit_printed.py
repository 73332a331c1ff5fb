"""The printed book holds no reader-text defect.  Runs with
``--built-pdf _build/pdf/gyrolab.pdf`` (tests/conftest.py)."""

import pathlib

import pytest
from strict import check
from surfaces import pdf_surface


def test_the_printed_book_sheet_by_sheet(pytestconfig):
    option = pytestconfig.getoption("--built-pdf")
    if option is None:  # the file named on the command line, without the option
        raise pytest.UsageError(
            "tests/audit/test_audit_printed.py reads the printed book: give --built-pdf _build/pdf/gyrolab.pdf"
        )
    path = pathlib.Path(option).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"--built-pdf {path} does not exist: make pdf first")
    check("pdf", pdf_surface(path))
