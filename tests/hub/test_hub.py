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
#: Latin words a Ukrainian hub page may hold: names (of the software, a protocol, a time zone), the group list's
#: column «ID» (the login) and the logins below.
NAMES = {
    "JupyterHub",
    "JupyterLab",
    "Jupyter",
    "API",
    "OAuth",
    "UTC",
    "HTTP",
    "HTTPS",
    "JavaScript",
    "Prometheus",
    "ID",
    "kv",
}
#: The admin page's note names the React panel's English buttons, in «…» (book/_hub/templates/admin.html).
ADMIN_BUTTONS = {"Start", "Stop", "Server", "Access", "Edit", "User", "Add", "Users", "Shutdown", "Hub"}


def _english(html: str, allowed=frozenset()) -> list[str]:
    """The English words a reader meets in the page ``html``: its text and the attributes shown on hover or read
    aloud (title, aria-label, placeholder, alt, a button's value), without its scripts, the technical identifiers
    (a token's scopes in <pre>, the hub's own folded message, addresses) and the names in :data:`NAMES`."""
    html = re.sub(r"<(script|style|pre)\b.*?</\1>", " ", html, flags=re.S | re.I)
    html = re.sub(r'<details class="small">.*?</details>', " ", html, flags=re.S)
    shown = re.findall(r'\b(?:title|aria-label|placeholder|alt)="([^"]*)"', html)
    shown += re.findall(r'<input[^>]*type="submit"[^>]*value="([^"]*)"', html)
    text = " ".join([re.sub(r"<[^>]+>", " ", html), *shown])
    text = re.sub(r"(https?:/)?/[\w./:!=%-]*|\{\{.*?\}\}", " ", text)
    return [w for w in re.findall(r"[A-Za-z][A-Za-z’']+", text) if w not in NAMES | set(allowed)]


def _the_hubs_own_pages_are_ukrainian(page, base: str) -> None:
    """The hub's page for a student's server (its navigation bar, its buttons), the token page (a token made and
    listed), a page that is not there (404), and the page once the server is stopped: Ukrainian words, the page's
    language Ukrainian (book/_hub/templates)."""
    page.goto(f"{base}/hub/home", timeout=60000)
    nav = page.locator("nav").inner_text()
    assert "Мій сервер" in nav and "Вийти" in nav, nav
    body = page.locator("body").inner_text()
    assert "Зупинити мій сервер" in body and "Відкрити мій сервер" in body, body
    assert [w for w in HUB_ENGLISH if w in body] == [], body
    assert page.evaluate("document.documentElement.lang") == "uk"
    assert page.locator("#dark-theme-toggle").get_attribute("aria-label") == "Світла чи темна тема"
    assert _english(page.content()) == [], page.content()

    page.goto(f"{base}/hub/token", timeout=60000)
    assert "Створити токен" in page.locator("#request-token-form").inner_text()
    page.fill("#token-note", "для перевірки")
    page.click("#request-token-form button[type=submit]")
    page.locator("#token-result").wait_for(timeout=30000)
    page.wait_for_function("() => document.querySelector('#token-result').textContent.length > 20", timeout=30000)
    page.reload()
    table = page.locator("#api-tokens-table").inner_text()
    assert "для перевірки" in table and "Відкликати" in table and "UTC" in table, table
    assert "сервер /user/" in page.locator("#oauth-tokens-table").inner_text()  # the hub's «Server at …», worded
    assert _english(page.content()) == [], page.content()

    response = page.goto(f"{base}/hub/немає-такої-сторінки", timeout=60000)
    assert response.status == 404
    assert "Помилка 404: Сторінку не знайдено" in page.locator("h1").inner_text()
    assert _english(page.content()) == [], page.content()

    page.goto(f"{base}/hub/home", timeout=60000)  # home.js relabels the button in English once the server stops
    page.click("#stop")
    page.wait_for_function("() => document.querySelector('#stop').offsetParent === null", timeout=120000)
    assert page.locator("#start").inner_text().strip() == "Запустити мій сервер"
    assert page.locator("#start").get_attribute("title") == "Запустити мій сервер"
    assert _english(page.content()) == [], page.content()


def _token(note, scopes, *, expires=None):
    from datetime import datetime

    moment = datetime(2026, 12, 25, 14, 5)
    return {
        "note": note,
        "scopes": scopes,
        "last_activity": moment,
        "created": moment,
        "expires_at": expires,
        "api_id": "a1",
    }


def _contexts():
    """(template, context) for every page of JupyterHub 6.1 this workbook's hub can show, in its states."""
    from datetime import datetime

    client = {
        "description": "Server at /user/kv-01/",
        "tokens": [{"scopes": ["access:servers!server=kv-01/"]}],
        "last_activity": None,
        "created": datetime(2026, 12, 25, 9, 0),
        "token_id": "o1",
    }
    tokens = [
        _token("Server at /user/kv-01/", ["access:servers!server=kv-01/"]),
        _token("для перевірки", ["inherit"], expires=datetime(2026, 12, 26, 14, 5)),
        _token("Requested via api", []),
    ]
    scopes = [
        {
            "scope": "access:servers",
            "description": "Access user servers via API or browser.",
            "filter": "server kv-00/",
        },
        {"scope": "read:users:name", "description": "Read names of users.", "filter": "only you"},
    ]
    oauth_client = {"description": "Звіти кафедри", "redirect_uri": "/services/zvit/oauth_callback"}
    return [
        ("not_running.html", {"failed": False}),
        ("not_running.html", {"failed": True, "failed_message": "немає пам’яті"}),
        ("not_running.html", {"failed": False, "implicit_spawn_seconds": 5}),
        ("home.html", {"default_server": {"active": False}}),
        ("home.html", {"default_server": {"active": True}}),
        ("login.html", {"login_term_url": "/умови"}),
        ("login.html", {"login_error": "Неправильний логін або пароль", "user": None}),
        ("spawn_pending.html", {"progress_url": "/hub/api/users/kv-01/server/progress"}),
        ("stop_pending.html", {}),
        (
            "token.html",
            {
                "api_tokens": tokens,
                "oauth_clients": [client],
                "token_expires_in_max_seconds": 0,
                "token_expires_in_options_html": '<option value="">Never</option>',
            },
        ),
        (
            "token.html",
            {
                "api_tokens": [],
                "oauth_clients": [],
                "token_expires_in_max_seconds": 2 * 86400,
                "token_expires_in_options_html": '<option value="">Max (48 hours)</option>',
            },
        ),
        (
            "token.html",
            {
                "api_tokens": [],
                "oauth_clients": [],
                "token_expires_in_max_seconds": 86400,
                "token_expires_in_options_html": '<option value="86400">1 Day</option>',
            },
        ),
        ("error.html", {"status_code": 403, "status_message": "Forbidden", "message": "Action is not authorized"}),
        ("error.html", {"status_code": 500, "status_message": "Internal Server Error", "message": None}),
        (
            "error.html",
            {
                "status_code": 503,
                "status_message": "Service Unavailable",
                "message_html": "Your server appears to be down.",
            },
        ),
        ("error.html", {"status_code": 418, "status_message": "I'm a Teapot"}),
        ("404.html", {"status_code": 404, "status_message": "Not Found"}),
        ("logout.html", {"user": None}),
        (
            "spawn.html",
            {
                "for_user": {"name": "kv-02"},
                "error_message": "немає місця",
                "spawner_options_form": '<label>Образ <select name="image"></select></label>',
            },
        ),
        (
            "oauth.html",
            {
                "oauth_client": oauth_client,
                "allowed_scopes": ["access:servers!server=kv-00/"],
                "scope_descriptions": scopes,
            },
        ),
        (
            "oauth.html",
            {
                "oauth_client": oauth_client,
                "allowed_scopes": [],
                "scope_descriptions": [{"scope": None, "description": "Identify", "filter": ""}],
            },
        ),
        (
            "accept-share.html",
            {
                "owner": {"name": "kv-00"},
                "spawner": {"name": ""},
                "spawner_ready": False,
                "spawner_url": "/user/kv-00/",
                "scope_descriptions": scopes,
                "code": "c",
                "next_url": "/user/kv-00/",
            },
        ),
        ("admin.html", {"api_page_limit": 50, "server_version": "6.1.1", "parsed_scopes": {"admin-ui"}}),
    ]


def _hub_environment():
    """Jinja as the hub sets it up (its loader: the workbook's templates first, upstream's under «templates/»)."""
    from jinja2 import ChoiceLoader, Environment, FileSystemLoader, PrefixLoader
    from jupyterhub._data import DATA_FILES_PATH  # where JupyterHub finds its own templates

    upstream = pathlib.Path(DATA_FILES_PATH) / "templates"
    ours = ROOT / "book" / "_hub" / "templates"
    loader = ChoiceLoader(
        [PrefixLoader({"templates": FileSystemLoader([upstream])}, "/"), FileSystemLoader([ours, upstream])]
    )
    return Environment(loader=loader, autoescape=True), upstream, ours


def _render(template: str, context: dict) -> str:
    env, _, _ = _hub_environment()
    namespace = dict(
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
        xsrf="x",
    )
    namespace.update(context)
    return env.get_template(template).render(**namespace)


@pytest.mark.parametrize("template, context", _contexts(), ids=lambda v: v if isinstance(v, str) else "")
def test_every_page_of_the_hub_a_reader_meets_renders_in_ukrainian(template, context):
    """Every page of the hub a student or the teacher can meet, rendered as the hub renders them — including those
    the hub test does not reach (a server that failed, an error, the authorization and sharing pages): no English
    word in its text or its labels, the page's language Ukrainian."""
    page = _render(template, context)
    allowed = ADMIN_BUTTONS if template == "admin.html" else ()
    assert _english(page, allowed) == [], page
    text = re.sub(r"<script.*?</script>|<[^>]+>", " ", page, flags=re.S)
    assert [w for w in HUB_ENGLISH if w in text and w not in allowed] == []
    assert '<html lang="uk">' in page
    if context.get("user", True) is not None:
        assert "Вийти" in page or template in (
            "login.html",
            "error.html",
            "404.html",
            "oauth.html",
            "accept-share.html",
        )
    for technical in (context.get("message"), context.get("message_html")):  # the hub's own English: folded
        if technical:
            assert re.search(r'<details class="small">.*' + re.escape(technical), page, flags=re.S), page


def test_every_template_of_the_hub_has_its_ukrainian_page():
    """Each of JupyterHub's page templates is overridden (a new one, after an upgrade, fails here until worded), and
    the copied frame keeps upstream's blocks and ids, which other templates and the hub's scripts rely on."""
    _, upstream, ours = _hub_environment()
    assert sorted(p.name for p in upstream.glob("*.html")) == sorted(
        p.name for p in ours.glob("*.html") if not p.name.startswith("_")
    )
    assert {template for template, _ in _contexts()} == {p.name for p in upstream.glob("*.html")} - {"page.html"}
    blocks = re.compile(r"{%\s*block\s+(\w+)")
    theirs, mine = (upstream / "page.html").read_text(), (ours / "page.html").read_text()
    assert set(blocks.findall(theirs)) == set(blocks.findall(mine))
    ids = set(re.findall(r'\bid="([\w-]+)"', theirs)) | {"error-dialog"}  # upstream's modal('Error') makes that id
    assert ids <= set(re.findall(r'\bid="([\w-]+)"', mine)), ids - set(re.findall(r'\bid="([\w-]+)"', mine))


def test_the_hubs_scripts_english_labels_are_worded_again():
    """The English labels upstream's scripts set on the pages (home.js, once the server stops; the hub's progress
    messages while it starts) are each given a Ukrainian word by the workbook's templates."""
    from jupyterhub._data import DATA_FILES_PATH

    home_js = (pathlib.Path(DATA_FILES_PATH) / "static" / "js" / "home.js").read_text()
    stop = home_js[home_js.index('$("#stop").click') :]
    labels = re.findall(r'\.(?:text|attr\("title",)\s*\(?\s*"([^"]+)"\)', stop[: stop.index("});\n  });") + 1])
    assert labels, stop
    home = (ROOT / "book" / "_hub" / "templates" / "home.html").read_text()
    assert all(f'"{label}":' in home for label in labels), labels
    pending = (ROOT / "book" / "_hub" / "templates" / "spawn_pending.html").read_text()
    for message in ("Server requested", "Spawning server...", "Spawn cancelled", "Spawn failed", "Server ready at"):
        assert message in pending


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
                # (JupyterLab attaches the rendered Markdown before it fills it: CI once read '' here)
                page.locator(".jp-Notebook .jp-Cell").first.locator(".jp-RenderedMarkdown > *").first.wait_for(
                    timeout=60000
                )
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
