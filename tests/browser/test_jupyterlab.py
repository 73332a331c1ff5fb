"""The chapter notebooks in JupyterLab, as a student uses them: run all cells, switch a variant, see the change.

Starts JupyterLab (from requirements.txt) on 127.0.0.1 with a random token in a private
configuration directory, opens a copy of the chapter 1 notebook in headless Chromium and drives
the UI: clears the saved outputs, runs all cells, switches the planet of a solution picker and of
a plot picker, and checks that the solution and the figure change.  JupyterLab gets the workbook's own
defaults exactly as ``make lab`` gives them (``JUPYTER_CONFIG_PATH=book/_lab``): its interface is Ukrainian,
so the menus are driven by their Ukrainian names.
"""

from __future__ import annotations

import os
import pathlib
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHOTS = ROOT / "tests" / "output" / "screenshots"
LAB_DEFAULTS = ROOT / "book" / "_lab"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start_lab(home: pathlib.Path, work: pathlib.Path, command: list[str] | None = None):
    """JupyterLab on ``work`` in a private configuration under ``home``, as ``make lab`` starts it; yields (base,
    token).  ``command`` starts it instead of ``python -m jupyterlab`` (``python -m gyrolab lab FOLDER --``, which
    names the folder and sets the workbook's defaults itself); the server's options follow it."""
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(
        os.environ,
        JUPYTER_CONFIG_DIR=str(home / "config"),
        JUPYTER_DATA_DIR=str(home / "data"),
        JUPYTER_RUNTIME_DIR=str(home / "runtime"),
        JUPYTERLAB_WORKSPACES_DIR=str(home / "workspaces"),
        JUPYTERLAB_SETTINGS_DIR=str(home / "settings"),
    )
    if command is None:
        env["JUPYTER_CONFIG_PATH"] = str(LAB_DEFAULTS)  # as make lab starts it: the Ukrainian interface
    env.pop("MPLBACKEND", None)  # the kernel uses the inline backend only if MPLBACKEND is unset
    # render every cell (JupyterLab 4 otherwise renders only the cells in view) and skip the news prompt
    settings = home / "settings"
    (settings / "@jupyterlab" / "notebook-extension").mkdir(parents=True)
    (settings / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings").write_text(
        '{"windowingMode": "none"}'
    )
    (settings / "@jupyterlab" / "apputils-extension").mkdir(parents=True)
    (settings / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings").write_text(
        '{"fetchNews": "false"}'
    )
    log = open(home / "jupyterlab.log", "w")
    proc = subprocess.Popen(
        [
            *(command or [sys.executable, "-m", "jupyterlab"]),
            "--no-browser",
            "--ip=127.0.0.1",
            f"--port={port}",
            f"--IdentityProvider.token={token}",
            *([f"--ServerApp.root_dir={work}"] if command is None else []),  # a command names the folder itself
            "--allow-root",
            "--ServerApp.allow_remote_access=False",
        ],
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    base = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while True:
        try:
            urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2)
            break
        except OSError:
            if proc.poll() is not None or time.monotonic() > deadline:
                proc.kill()
                raise RuntimeError(
                    "JupyterLab did not start within 60 s:\n" + (home / "jupyterlab.log").read_text()[-3000:]
                )
            time.sleep(0.5)
    try:
        yield base, token
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    home = tmp_path_factory.mktemp("jupyter")
    # a copy of the notebook, so that JupyterLab's autosave can never touch the repository
    work = home / "work"
    (work / "book").mkdir(parents=True)
    shutil.copy(ROOT / "book" / "chapter1.ipynb", work / "book" / "chapter1.ipynb")
    shutil.copy(ROOT / "book" / "chapter2.ipynb", work / "book" / "chapter2.ipynb")
    yield from _start_lab(home, work)


@pytest.fixture(scope="module")
def lab_page(lab, chromium):
    base, token = lab
    context = chromium.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    external = []

    def route(r):
        if "127.0.0.1" in r.request.url or r.request.url.startswith("data:"):
            r.continue_()
        else:
            external.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.goto(f"{base}/lab/tree/book/chapter1.ipynb?token={token}", timeout=60000)
    page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=60000)
    _wait_kernel_idle(page)
    yield page, external
    context.close()


def _wait_kernel_idle(page, timeout_ms: int = 90000) -> None:
    """Wait until the status bar says the kernel is idle (it has started and connected)."""
    page.wait_for_function(
        "() => [...document.querySelectorAll('.jp-StatusBar-Item, .jp-StatusBar-TextItem')]"
        ".some(e => /ipykernel\\)?\\s*\\|\\s*(Idle|Очікування)/.test(e.textContent))",
        timeout=timeout_ms,
    )


def _menu(page, menu: str, item: str):
    page.click(f".lm-MenuBar-itemLabel:text-is('{menu}')")
    page.click(f".lm-Menu-itemLabel:text-is('{item}')")


def _run_all_fresh(page):
    """Clear the saved outputs first, so that what appears afterwards comes from this run."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    _menu(page, "Редагування", "Очистити вихідні дані всіх клітинок")
    page.wait_for_function("document.querySelectorAll('.jp-OutputArea-output').length === 0", timeout=30000)
    for attempt in range(3):
        _wait_kernel_idle(page)
        _menu(page, "Виконати", "Запустити всі клітинки")
        try:  # the first cell has run: execution really started
            page.wait_for_selector(".jp-InputPrompt:text-matches('\\[1\\]')", timeout=30000)
            return
        except PlaywrightTimeout:
            if attempt == 2:
                raise


def test_make_lab_starts_it_the_same_way():
    """The test's JupyterLab is the students' one: make lab runs ``python -m gyrolab lab``, which points
    JUPYTER_CONFIG_PATH at the same folder."""
    from gyrolab.cli.lab import LAB_SETTINGS

    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert "$(BIN)/python -m gyrolab lab book/" in makefile and LAB_SETTINGS == LAB_DEFAULTS
    overrides = (LAB_DEFAULTS / "labconfig" / "default_setting_overrides.json").read_text(encoding="utf-8")
    assert '"locale": "uk_UA"' in overrides


def test_interface_is_ukrainian(lab_page):
    page, _ = lab_page
    labels = page.locator(".lm-MenuBar-itemLabel").all_text_contents()
    assert {"Файл", "Редагування", "Виконати", "Ядро"} <= set(labels), labels


def test_run_all_switch_variant_and_plot(lab_page):
    page, external = lab_page
    _run_all_fresh(page)
    # the last cell's output (the errata list) appears when the whole notebook has run
    try:
        page.wait_for_selector(".jp-OutputArea-output :text('Розділ 1: надруковані відповіді')", timeout=120000)
    finally:
        SHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SHOTS / "jupyterlab_after_run_all.png"))
    page.wait_for_selector(".widget-output :text('Задача 1.1 — Земля')", timeout=30000)
    dropdowns = page.locator(".widget-dropdown select")
    assert dropdowns.count() >= 3
    dropdowns.nth(0).select_option(label="Марс")
    page.wait_for_selector(".widget-output :text('Задача 1.1 — Марс')", timeout=30000)
    # the plot picker (second dropdown): the figure changes when another planet is chosen
    images = page.locator(".widget-output img")
    first = images.first.get_attribute("src")
    dropdowns.nth(1).select_option(label="Сатурн")
    page.wait_for_function(
        "src => { const i = document.querySelector('.widget-output img'); return i && i.src !== src; }",
        arg=first,
        timeout=30000,
    )
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / "jupyterlab_chapter1.png"))
    errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']")
    assert errors.count() == 0
    assert external == [], f"JupyterLab requested outside hosts: {external}"


# --------------------------------------------------------------------- the practical, start to finish


@pytest.fixture(scope="module")
def personal(tmp_path_factory):
    """An assignment of task 2.12 to one student, and JupyterLab on the student's own folder (as handed out)."""
    from gyrolab.teach.formats.group import parse_group
    from gyrolab.teach.handout.assign import assign_variants
    from gyrolab.teach.handout.folder import STUDENTS_FOLDER, write_assignment

    home = tmp_path_factory.mktemp("practical")
    out = home / "out"
    assignment = assign_variants(parse_group("name,id\nКоваль Анна,KV-01\n"), ["2.12"], seed=3)
    write_assignment(assignment, out)
    (folder,) = [p for p in (out / STUDENTS_FOLDER).glob("01_*") if p.is_dir()]
    for served in _start_lab(home, folder):
        yield served, out, folder, assignment.variant(0, "2.12")


def test_a_personal_notebook_answered_saved_and_graded(personal, chromium):
    """A student opens their notebook, checks two answers (one right, one wrong), saves it through the UI;
    grade finds both answers in the saved file, with the right verdicts."""
    import json

    from gyrolab.teach.formats.practical import ANSWERS_MIME
    from gyrolab.teach.grading.grade import grade_submissions
    from gyrolab.teach.typed.key import checkable_answers

    (base, token), out, folder, variant = personal
    f, theta = checkable_answers("2.12", variant)
    right = f"{f.ours_text} {f.unit_text}"
    context = chromium.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    page.goto(f"{base}/lab/tree/chapter2.ipynb?token={token}", timeout=60000)
    page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=60000)
    _wait_kernel_idle(page)
    _menu(page, "Виконати", "Запустити всі клітинки")
    page.wait_for_selector(".widget-text input", timeout=120000)
    quantity = page.locator(".widget-dropdown select").nth(1)
    answer = page.locator(".widget-text input").first

    def check(caption: str, typed: str, shows: str) -> None:
        quantity.select_option(label=caption)
        # choosing a quantity makes the kernel fill the field with what was saved for it: let that land first
        page.wait_for_function("el => el.value === ''", arg=answer.element_handle(), timeout=30000)
        _wait_kernel_idle(page)
        answer.fill(typed)
        answer.press("Enter")
        page.wait_for_selector(shows, timeout=30000)

    check(f.caption, right, ".jp-OutputArea-output :text('перевірено відповідей — 1 з 2')")
    page.wait_for_selector(".gl-selfcheck:has-text('Правильно')", timeout=30000)
    check(theta.caption, "5 ″", ".jp-OutputArea-output :text('перевірено відповідей — 2 з 2')")
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / "jupyterlab_personal_notebook.png"))
    page.locator(
        '.jp-NotebookPanel-toolbar [data-command="docmanager:save"]'
    ).first.click()  # the toolbar's save button
    saved = folder / "chapter2.ipynb"
    deadline = time.monotonic() + 30
    while ANSWERS_MIME not in saved.read_text(encoding="utf-8") or '"typed": "5 ″"' not in saved.read_text(
        encoding="utf-8"
    ):
        if time.monotonic() > deadline:
            raise AssertionError("the saved notebook holds no record of both answers 30 s after saving")
        time.sleep(0.5)
    context.close()
    nb = json.loads(saved.read_text(encoding="utf-8"))
    assert nb["metadata"]["gyrolab"]["student"]["id"] == "KV-01"
    book = grade_submissions(folder, out)
    (student,) = book.students
    (task,) = student.tasks
    assert {v.name: v.status for v in task.verdicts} == {f.name: "right", theta.name: "wrong"}
    assert (task.points, task.maximum) == (1, 2) and tuple(book.problems) == ()


def test_text_for_one_medium_in_jupyterlab(lab, chromium):
    """A notebook's Markdown says what JupyterLab has: the sentence for JupyterLab (sliders that move) is shown, the
    built book's and the printed book's (``hidden`` in the Markdown, shown there by book/_static/gyrolab.css) are not
    -- JupyterLab's sanitizer keeps the class and the attribute."""
    base, token = lab
    context = chromium.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    page.route(
        "**/*",
        lambda r: r.continue_() if "127.0.0.1" in r.request.url or r.request.url.startswith("data:") else r.abort(),
    )
    page.goto(f"{base}/lab/tree/book/chapter2.ipynb?token={token}", timeout=60000)
    page.wait_for_selector(".jp-MarkdownOutput div.gl-only-lab", state="attached", timeout=60000)
    lab_only = page.locator(".jp-MarkdownOutput div.gl-only-lab").first
    lab_only.scroll_into_view_if_needed()
    assert lab_only.is_visible() and "змінюйте повзунками" in lab_only.inner_text()
    for other in ("gl-only-web", "gl-only-print"):
        hidden = page.locator(f".jp-MarkdownOutput div.{other}")
        assert hidden.count() >= 1 and hidden.first.get_attribute("hidden") is not None
        assert not hidden.first.is_visible(), other
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / "jupyterlab_chapter2_one_medium.png"))
    context.close()
