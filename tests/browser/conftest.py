"""One Chromium for all browser tests (Playwright's sync API allows one driver per thread)."""
from __future__ import annotations

import os
import pathlib

import pytest
from pagecheck import CHROMIUM_ARGS


@pytest.fixture(scope="session")
def chromium():
    from playwright.sync_api import sync_playwright

    executable = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    if not pathlib.Path(executable).exists():
        raise FileNotFoundError(f"no Chromium at {executable}: apt-get install chromium (or set CHROMIUM)")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield browser
        browser.close()
