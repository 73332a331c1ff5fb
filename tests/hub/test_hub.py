"""A whole group on a real JupyterHub, on localhost: three students work their personal notebooks, the teacher grades.

The hub is JupyterHub itself (requirements-hub.txt) with its proxy configurable-http-proxy from the npm registry
(tests/hub/package-lock.json, ``make hub-deps``), configured by the workbook's own ``book/_hub/jupyterhub_config.py``
(the single-user environment, the hand-out hook) plus what a test needs: DummyAuthenticator and
SimpleLocalProcessSpawner with the homes under a temporary folder.  Each student logs in with Chromium, finds their
own folder with their own data, runs the notebook, types an answer into the self-check and saves; the teacher
collects the homes (``python -m gyrolab hub collect``) and grades them; the points are what was typed.  At the end
the hub is stopped and no process (found by a marker in its environment), port or file is left.
"""

from __future__ import annotations

import json
import os
import pathlib
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
#: The hub's log and the students' screenshots (tests/output is not committed).
OUTPUT = ROOT / "tests" / "output" / "hub"
sys.path.insert(0, str(ROOT / "tests" / "browser"))
sys.path.insert(0, str(ROOT / "tests" / "hub"))
from hubrun import PROXY, config_head, free_port, marked, start_hub  # noqa: E402
from pagecheck import CHROMIUM_ARGS  # noqa: E402  (how Chromium is started here)

GROUP = "ПІБ,ID\nКоваль Анна,KV-01\nМельник Петро,KV-02\nШевчук Ірина,KV-03\n"
#: The students' logins (their IDs, as JupyterHub lower-cases them) and whether each types the right answer.
USERS = {"kv-01": True, "kv-02": True, "kv-03": False}
#: The teacher's notebook the shared cache is warmed with: one derivation the workbook caches.
WARM_SOURCE = "from gyrolab.course.chapter1.derivations import derive_low_orbit_period\nderive_low_orbit_period()"

if not PROXY.exists():
    pytest.skip(
        f"configurable-http-proxy is not installed ({PROXY}): make hub-deps (npm ci in tests/hub)",
        allow_module_level=True,
    )


def _port_free(port: int) -> bool:
    """Whether nothing listens on ``port`` any more (a closed connection's TIME_WAIT is no listener)."""
    with socket.socket() as s:
        s.settimeout(2)
        return s.connect_ex(("127.0.0.1", port)) != 0


def _wait(predicate, timeout: float, what: str):
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"{what} within {timeout:.0f} s")
        time.sleep(0.3)


def _up(url: str) -> bool:
    try:
        with urllib.request.urlopen(url, timeout=2):
            return True
    except OSError:
        return False


@pytest.fixture(scope="module")
def hub():
    """The assignment handed out through a hub started on localhost; yields (base URL, password, tmp, assignment)."""
    from gyrolab.teach.formats.group import parse_group
    from gyrolab.teach.handout.assign import assign_variants
    from gyrolab.teach.handout.folder import write_assignment
    from gyrolab.teach.hub.warm import warm

    tmp = pathlib.Path(tempfile.mkdtemp(prefix="gyrolab-hub-"))
    assignment = tmp / "ЛА-31"
    write_assignment(assign_variants(parse_group(GROUP), ["1.1"], seed=7), assignment)
    warm_nb = tmp / "прогрів" / "warm.ipynb"
    warm_nb.parent.mkdir()
    warm_nb.write_text(
        json.dumps(
            {
                "nbformat": 4,
                "nbformat_minor": 5,
                "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
                "cells": [
                    {
                        "cell_type": "code",
                        "metadata": {},
                        "source": WARM_SOURCE,
                        "outputs": [],
                        "execution_count": None,
                        "id": "warm",
                    }
                ],
            }
        )
    )
    cache = tmp / "кеш"
    warm(warm_nb, cache)
    homes = tmp / "homes"
    homes.mkdir()
    for login in USERS:  # JupyterLab renders every cell (it otherwise renders only those in view)
        settings = homes / login / ".jupyter" / "lab" / "user-settings" / "@jupyterlab" / "notebook-extension"
        settings.mkdir(parents=True)
        (settings / "tracker.jupyterlab-settings").write_text('{"windowingMode": "none"}')
    port, hub_port, api_port = free_port(), free_port(), free_port()
    password, marker = secrets.token_hex(8), f"GYROLAB_HUB_TEST={secrets.token_hex(8)}"
    config = tmp / "jupyterhub_config.py"
    config.write_text(
        config_head(tmp, (port, hub_port, api_port), marker)
        + f"""c.DummyAuthenticator.password = {password!r}
c.Spawner.environment["MPLBACKEND"] = ""
c.Spawner.start_timeout = 180
c.Spawner.http_timeout = 180
""",
        encoding="utf-8",
    )
    env = dict(
        os.environ,
        GYROLAB_ASSIGNMENT=str(assignment),
        GYROLAB_CACHE_DIR=str(cache),
        GYROLAB_HUB_HOMES=str(homes),
        GYROLAB_HUB_TEST=marker.split("=")[1],
    )
    env.pop("GYROLAB_CACHE", None)
    proc, log = start_hub(tmp, config, env)
    base = f"http://127.0.0.1:{port}"
    try:
        _wait(lambda: proc.poll() is not None or _up(f"{base}/hub/api"), 90, "the hub answered")
        if proc.poll() is not None:
            raise AssertionError("the hub stopped: " + (tmp / "hub.log").read_text()[-3000:])
        yield base, password, tmp, assignment, cache, marker
    finally:
        proc.send_signal(signal.SIGTERM)  # the hub stops the servers it started and its proxy (cleanup_servers)
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()
        deadline = time.monotonic() + 30  # the servers and kernels end a moment after the hub
        while marked(marker) and time.monotonic() < deadline:
            time.sleep(0.3)
        stragglers = marked(marker)
        for pid in stragglers:  # reported below; never left running
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        hub_log = (tmp / "hub.log").read_text(errors="replace")
        OUTPUT.mkdir(parents=True, exist_ok=True)
        (OUTPUT / "hub.log").write_text(hub_log)  # kept for a failure's reader: the temporary folder goes
        shutil.rmtree(tmp, ignore_errors=True)
        assert not stragglers, f"processes left after the hub stopped: {stragglers}\n{hub_log[-2000:]}"
        assert all(_port_free(p) for p in (port, hub_port, api_port)), "a port of the hub is still taken"
        assert not tmp.exists()


def _log_in(context, base: str, login: str, password: str):
    page = context.new_page()
    page.goto(f"{base}/hub/login", timeout=60000)
    form = page.locator("form").inner_text()
    assert "Логін (ваш ID зі списку групи)" in form and "Пароль" in form, form  # the hub's page in Ukrainian
    assert page.locator("#login_submit").get_attribute("value") == "Увійти"
    page.fill("#username_input", login)
    page.fill("#password_input", password)
    page.click("#login_submit")
    return page


#: Words of JupyterHub's own pages (6.1) that a student would meet in English if the workbook's templates were missing.
HUB_ENGLISH = ("Home", "Token", "Logout", "Login", "Start", "Stop", "My Server", "Services", "Admin", "not running")


def _the_hubs_own_pages_are_ukrainian(page, base: str) -> None:
    """The hub's page for a student's server (its navigation bar, its buttons) and the page for a server that is not
    running: Ukrainian words, the page's language Ukrainian (book/_hub/templates)."""
    page.goto(f"{base}/hub/home", timeout=60000)
    nav = page.locator("nav").inner_text()
    assert "Мій сервер" in nav and "Вийти" in nav, nav
    body = page.locator("body").inner_text()
    assert "Зупинити мій сервер" in body and "Відкрити мій сервер" in body, body
    assert [w for w in HUB_ENGLISH if w in body] == [], body
    assert page.evaluate("document.documentElement.lang") == "uk"
    assert page.locator("#dark-theme-toggle").get_attribute("aria-label") == "Світла чи темна тема"


@pytest.mark.parametrize(
    "template, context",
    [
        ("not_running.html", {"failed": False}),
        ("not_running.html", {"failed": True, "failed_message": "немає пам’яті"}),
        ("not_running.html", {"failed": False, "implicit_spawn_seconds": 5}),
        ("home.html", {"default_server": {"active": False}}),
        ("home.html", {"default_server": {"active": True}}),
    ],
)
def test_every_page_of_the_hub_a_student_meets_renders_in_ukrainian(template, context):
    """Rendered as the hub renders them (its loader: the workbook's templates first, upstream's under «templates/»),
    including the pages the hub test does not reach (a server that failed or stopped)."""
    from jinja2 import ChoiceLoader, Environment, FileSystemLoader, PrefixLoader
    from jupyterhub._data import DATA_FILES_PATH  # where JupyterHub finds its own templates

    upstream = pathlib.Path(DATA_FILES_PATH) / "templates"
    ours = ROOT / "book" / "_hub" / "templates"
    loader = ChoiceLoader([PrefixLoader({"templates": FileSystemLoader([upstream])}, "/"), FileSystemLoader([ours])])
    env = Environment(loader=loader, autoescape=True)
    page = env.get_template(template).render(
        static_url=lambda path, **_: f"/static/{path}",
        base_url="/hub/",
        user={"name": "kv-01", "json_escaped_name": "kv-01", "spawner": {"options_form": ""}},
        parsed_scopes=set(),
        services=[],
        logout_url="/hub/logout",
        login_url="/hub/login",
        url="/user/kv-01/",
        spawn_url="/hub/spawn",
        server_name="",
        **context,
    )
    text = re.sub(r"<script.*?</script>|<[^>]+>", " ", page, flags=re.S)
    assert [w for w in HUB_ENGLISH if w in text] == [], text
    assert "Вийти" in text and 'document.documentElement.lang = "uk"' in page


def _right_text(record: dict, number: int) -> tuple[str, str]:
    from gyrolab.teach.typed.key import checkable_answers

    variant = record["students"][number - 1]["variants"]["1.1"]
    first = checkable_answers("1.1", variant)[0]
    return first.name, f"{first.ours_text.replace('.', ',')} {first.unit_text}"


def test_a_group_works_on_the_hub_and_is_graded(hub):
    from playwright.sync_api import sync_playwright

    from gyrolab.cli.commands import main
    from gyrolab.teach.formats.practical import ANSWERS_MIME, read_assignment
    from gyrolab.teach.grading.grade import grade_submissions
    from gyrolab.teach.handout.assign import find_task, variant_name
    from gyrolab.teach.hub.handout import folder_name

    base, password, tmp, assignment, cache, marker = hub
    record = read_assignment(assignment)
    cache_before = sorted((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in cache.rglob("*"))
    assert cache_before and all(not p.stat().st_mode & 0o222 for p in cache.rglob("*"))
    typed, shots = {}, []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=os.environ.get("CHROMIUM", "/usr/bin/chromium"), args=CHROMIUM_ARGS)
        contexts = {login: browser.new_context(viewport={"width": 1400, "height": 1000}) for login in USERS}
        pages = {login: _log_in(contexts[login], base, login, password) for login in USERS}  # the spawns overlap
        try:
            for number, (login, right) in enumerate(USERS.items(), start=1):
                page, student = pages[login], record["students"][number - 1]
                shots.append((page, OUTPUT / f"{login}.png"))
                folder = folder_name(record, student)
                page.wait_for_selector(".lm-MenuBar-itemLabel", timeout=150000)
                labels = page.locator(".lm-MenuBar-itemLabel").all_text_contents()
                assert {"Файл", "Редагування", "Виконати", "Ядро"} <= set(labels), labels  # Ukrainian by default
                listing = page.locator(".jp-DirListing-itemText")
                listing.first.wait_for(timeout=60000)
                assert [t for t in listing.all_text_contents() if not t.startswith(".")] == [folder]  # their own only
                page.locator(".jp-DirListing-item", has_text=folder).dblclick()
                page.locator(".jp-DirListing-item", has_text="chapter1.ipynb").dblclick()
                page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=60000)
                variant = variant_name(find_task("1.1"), student["variants"]["1.1"])
                page.locator(".jp-Notebook .jp-Cell").first.locator(".jp-RenderedMarkdown").wait_for(timeout=60000)
                heading = page.locator(".jp-Notebook .jp-Cell").first.inner_text()
                assert student["name"] in heading and f"варіант «{variant}»" in heading, heading
                page.wait_for_function(
                    "() => [...document.querySelectorAll('.jp-StatusBar-Item, .jp-StatusBar-TextItem')]"
                    ".some(e => /\\|\\s*(Idle|Очікування)/.test(e.textContent))",
                    timeout=120000,
                )
                page.click(".lm-MenuBar-itemLabel:text-is('Виконати')")
                page.click(".lm-Menu-itemLabel:text-is('Запустити всі клітинки')")
                box = page.locator(".gl-selfcheck-box").first
                box.locator(".widget-text input").wait_for(timeout=120000)
                name, text = _right_text(record, number)
                typed[number] = text if right else "1 с"
                box.locator(".widget-text input").fill(typed[number])
                box.locator("button", has_text="Перевірити").click()
                word = "Правильно" if right else "Неправильно"
                page.wait_for_function(
                    "([box, word]) => { const v = box.querySelector('.gl-selfcheck');"
                    " return v && v.innerText.includes(word); }",
                    arg=[box.element_handle(), word],
                    timeout=60000,
                )
                if number == 1:  # the kernel reads the shared, warmed cache
                    work = page.locator(".jp-Notebook .jp-Cell").nth(5)
                    work.locator(".cm-content").click()
                    page.keyboard.type("!python -m gyrolab cache")
                    page.keyboard.press("Shift+Enter")
                    output = work.locator(".jp-OutputArea-output")
                    output.first.wait_for(timeout=60000)
                    # the command's lines arrive as a stream: wait for its last one, not only its first
                    page.wait_for_function(
                        "(e) => /запис/.test(e.innerText)", arg=output.first.element_handle(), timeout=60000
                    )
                    said = output.first.inner_text()
                    assert f"Кеш виведень: {cache}" in said and "1 запис" in said, said
                page.keyboard.press("Escape")
                page.keyboard.press("Control+s")
                saved = pathlib.Path(tmp / "homes" / login / folder / "chapter1.ipynb")
                _wait(lambda: ANSWERS_MIME in saved.read_text(encoding="utf-8"), 60, f"{login}'s notebook saved")
            _the_hubs_own_pages_are_ukrainian(pages[next(iter(USERS))], base)
        except Exception:
            OUTPUT.mkdir(parents=True, exist_ok=True)
            for page, path in shots:
                page.screenshot(path=str(path))
            raise
        browser.close()

    # the teacher collects the homes (as data) and grades what was collected
    assert main(["hub", "collect", str(assignment), "--homes", str(tmp / "homes"), "--out", str(tmp / "здані")]) == 0
    book = grade_submissions(tmp / "здані", assignment)
    points = {s.number: s.total for s in book.students}
    assert points == {1: 1, 2: 1, 3: 0}, points
    for s in book.students:
        (task,) = s.tasks
        answered = {v.name: v.typed for v in task.verdicts if v.typed}
        assert answered == {name: typed[s.number]}, answered
    assert not [p for p in book.problems if "конфлікт" in p.reason]
    assert sorted((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in cache.rglob("*")) == cache_before
    assert re.search(r"gyrolab: «kv-0\d»: скопійовано файлів — 1", (tmp / "hub.log").read_text())
