"""``python -m gyrolab lab [ТЕКА]`` (gyrolab.cli.lab): the arguments, the environment JupyterLab gets, and the
catalogue that fills the language pack's gaps -- without starting a server (tests/browser/test_lab_menus.py starts
one, the way a student does)."""

from __future__ import annotations

import gettext
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import jupyterlab_language_pack_uk_UA
import pytest
from jupyterlab.commands import get_app_dir

from gyrolab.cli import lab
from gyrolab.cli.commands import main

ROOT = pathlib.Path(__file__).resolve().parent.parent


class FakeLab:
    """Stands for :class:`subprocess.Popen`: records what would be started, and exits with ``status``."""

    started: list = []
    status = 0

    def __init__(self, command, env):
        FakeLab.started.append((command, env))

    def wait(self):
        return FakeLab.status


@pytest.fixture
def fake_lab(monkeypatch):
    FakeLab.started, FakeLab.status = [], 0
    monkeypatch.setattr(lab.subprocess, "Popen", FakeLab)
    return FakeLab


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_opens_the_folder_with_the_workbooks_settings(capsys, fake_lab, tmp_path, monkeypatch):
    monkeypatch.setenv("JUPYTER_CONFIG_PATH", "/мої/налаштування")
    monkeypatch.delenv("JUPYTER_PATH", raising=False)
    folder = tmp_path / "Коваль Анна"
    folder.mkdir()
    code, out, err = run(capsys, "lab", str(folder))
    assert (code, err) == (0, "")
    assert f"JupyterLab відкриває теку {folder} (українською)" in out
    ((command, env),) = fake_lab.started
    assert command == [sys.executable, "-m", "jupyterlab", f"--ServerApp.root_dir={folder}"]
    # the workbook's settings first, what the user had after them
    assert env["JUPYTER_CONFIG_PATH"] == os.pathsep.join([str(ROOT / "book" / "_lab"), "/мої/налаштування"])
    assert env["JUPYTER_PATH"] == str(ROOT / "book" / "_lab")
    assert env["HOME"] == os.environ["HOME"]  # the rest of the environment is the user's


def test_the_current_folder_by_default_and_jupyterlabs_own_options(capsys, fake_lab, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert run(capsys, "lab")[0] == 0
    assert run(capsys, "lab", "--", "--port=8890", "--no-browser")[0] == 0
    assert run(capsys, "lab", ".", "--", "--port=8890")[0] == 0
    root = f"--ServerApp.root_dir={tmp_path.resolve()}"
    assert [c[3:] for c, _ in fake_lab.started] == [
        [root],
        [root, "--port=8890", "--no-browser"],
        [root, "--port=8890"],
    ]


def test_jupyterlabs_exit_status_is_the_commands(capsys, fake_lab, tmp_path):
    fake_lab.status = 3
    assert run(capsys, "lab", str(tmp_path))[0] == 3


def test_a_folder_that_does_not_exist_is_refused(capsys, fake_lab, tmp_path):
    missing = tmp_path / "немає"
    code, out, err = run(capsys, "lab", str(missing))
    assert (code, out) == (1, "") and err.count("\n") == 1 and "Traceback" not in err
    assert err == f"python -m gyrolab: помилка: теки «{missing}» немає: перевірте назву або спершу створіть теку\n"
    (tmp_path / "chapter2.ipynb").write_text("{}", encoding="utf-8")
    code, _, err = run(capsys, "lab", str(tmp_path / "chapter2.ipynb"))
    assert code == 1 and "— файл, а не тека: вкажіть теку, у якій лежить блокнот" in err
    assert fake_lab.started == []  # nothing was started


def test_the_environment_keeps_the_users_paths_once(monkeypatch):
    mine = str(lab.LAB_SETTINGS)
    env = lab.lab_environment({"JUPYTER_CONFIG_PATH": os.pathsep.join(["/a", mine, "/b"]), "PATH": "/bin"})
    assert env["JUPYTER_CONFIG_PATH"].split(os.pathsep) == [mine, "/a", "/b"]
    assert env["JUPYTER_PATH"] == mine and env["PATH"] == "/bin"
    assert lab.lab_environment({})["JUPYTER_CONFIG_PATH"] == mine


def test_help_is_ukrainian(capsys):
    code, out, _ = run(capsys, "lab", "--help")
    assert code == 0 and "використання: python -m gyrolab lab [-h] [ТЕКА]" in out
    assert "тека з блокнотами (типово — поточна тека)" in out
    assert "lab" in run(capsys, "--help")[1]


# --------------------------------------------------------------------- the workbook's JupyterLab settings


def test_the_settings_switch_the_language_and_the_news_prompt():
    overrides = json.loads((lab.LAB_SETTINGS / "labconfig" / "default_setting_overrides.json").read_text("utf-8"))
    assert overrides["@jupyterlab/translation-extension:plugin"] == {"locale": "uk_UA"}
    # the setting's id and values as JupyterLab's own schema has them
    schema = json.loads(
        (
            pathlib.Path(get_app_dir()) / "schemas" / "@jupyterlab" / "apputils-extension" / "notification.json"
        ).read_text("utf-8")
    )
    news = overrides["@jupyterlab/apputils-extension:notification"]["fetchNews"]
    assert news == "false" and news in [v["const"] for v in schema["properties"]["fetchNews"]["oneOf"]]
    server = json.loads((lab.LAB_SETTINGS / "jupyter_server_config.json").read_text("utf-8"))
    assert server["ServerApp"]["jpserver_extensions"] == {"gyrolab.cli.lab": True}
    assert lab._jupyter_server_extension_points() == [{"module": "gyrolab.cli.lab"}]


# --------------------------------------------------------------------- the language pack's gaps


def _pack() -> dict:
    path = pathlib.Path(jupyterlab_language_pack_uk_UA.__file__).parent / "locale" / "uk_UA" / "LC_MESSAGES"
    return json.loads((path / "jupyterlab.json").read_text("utf-8"))


def _jupyterlab_text() -> str:
    app = pathlib.Path(get_app_dir())
    files = [*app.glob("static/*.js"), *app.glob("schemas/**/*.json")]
    return "".join(f.read_text("utf-8", errors="replace") for f in files)


def test_every_entry_fills_a_gap_of_this_jupyterlab():
    """Each msgid of the catalogue is one the installed JupyterLab uses and the pack does not translate: no dead
    entry, none that hides the pack's own translation."""
    text, pack, entries = _jupyterlab_text(), _pack(), lab.supplement("uk_UA")
    assert len(entries) >= 30
    for key, forms in entries.items():
        msgid = key.split("\x04")[-1]
        assert json.dumps(msgid, ensure_ascii=False) in text or json.dumps(msgid) in text, msgid
        assert key not in pack, key
        assert forms and all(forms) and not any(c in "".join(forms) for c in "'\""), (key, forms)


def test_the_pack_wins_and_the_catalogue_fills_the_gaps():
    def get_language_pack(locale_):
        return {"jupyterlab": {"": {"domain": "jupyterlab"}, "Open Recent": ["пакет"], "Save": ["Зберегти"]}}, ""

    wrapped = lab._with_supplement(get_language_pack)
    data, message = wrapped("uk_UA")
    assert message == "" and data["jupyterlab"]["Open Recent"] == ["пакет"]  # the pack's own
    assert data["jupyterlab"]["Workspaces"] == ["Робочі області"] and data["jupyterlab"]["Save"] == ["Зберегти"]
    assert data["jupyterlab"]["menu\x04Save and Export Notebook As"] == ["Зберегти й експортувати блокнот як"]
    english = lab._with_supplement(lambda locale_: ({"jupyterlab": {"Save": ["Speichern"]}}, ""))("de_DE")[0]
    assert english == {"jupyterlab": {"Save": ["Speichern"]}}  # another language: untouched


def test_the_settings_menus_labels_fall_back_on_the_catalogue():
    class Bundle:
        _domain = "jupyterlab"

        def update_locale(self, locale_):
            self._translator = gettext.NullTranslations()

    Bundle.update_locale = lab._with_fallback(Bundle.update_locale)
    bundle = Bundle()
    bundle.update_locale("uk_UA")
    assert bundle._translator.pgettext("menu", "Code Folding") == "Згортання коду"
    assert bundle._translator.gettext("Unknown") == "Unknown"
    bundle.update_locale("en")
    assert bundle._translator.pgettext("menu", "Code Folding") == "Code Folding"


def test_the_extension_fills_jupyterlab_servers_own_catalogue(monkeypatch):
    """Loaded into a server, the extension wraps jupyterlab_server's real functions (pinned in requirements.txt):
    the catalogue the browser gets and the settings' menu labels both have the pack's gaps filled."""
    from jupyterlab_server import translation_utils, translations_handler

    bundle = translation_utils.TranslationBundle
    monkeypatch.setattr(translations_handler, "get_language_pack", translations_handler.get_language_pack)
    monkeypatch.setattr(bundle, "update_locale", bundle.update_locale)
    before, _ = translations_handler.get_language_pack("uk_UA")
    assert "Open Recent" not in before["jupyterlab"]  # the gap, as the pack leaves it

    class Server:
        class log:
            info = staticmethod(lambda *args: None)

    lab._load_jupyter_server_extension(Server)
    lab._load_jupyter_server_extension(Server)  # a second load wraps nothing twice
    after, message = translations_handler.get_language_pack("uk_UA")
    assert message == "" and after["jupyterlab"]["Open Recent"] == ["Відкрити нещодавні"]
    assert after["jupyterlab"]["Save"] == before["jupyterlab"]["Save"]  # the pack's own stay
    assert not getattr(translations_handler.get_language_pack.__wrapped__, "gyrolab_supplement", False)
    menus = bundle("jupyterlab", "uk_UA")
    assert menus.pgettext("menu", "Save and Export Notebook As") == "Зберегти й експортувати блокнот як"
    assert menus.pgettext("menu", "File") == "Файл"  # the pack's


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads a process's state in /proc")
def test_a_stop_sent_to_the_command_stops_jupyterlab_too(tmp_path):
    """``kill`` of ``python -m gyrolab lab`` (as a service manager or a test's fixture stops it) stops JupyterLab: the
    stand-in JupyterLab writes its process ID, the command gets SIGTERM, and the stand-in is gone within 10 s (it was
    left running, an orphan holding its port and kernels, before the signal was passed on)."""
    pid_file = tmp_path / "lab.pid"
    stand_in = f"import os, time; open({str(pid_file)!r}, 'w').write(str(os.getpid())); time.sleep(120)"
    script = (
        "import subprocess, sys\n"
        "from gyrolab.cli.lab import run_lab\n"
        f"sys.exit(run_lab({str(tmp_path)!r}, start=lambda command, env: subprocess.Popen([sys.executable, '-c', "
        f"{stand_in!r}])))\n"
    )
    command = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT)
    deadline = time.monotonic() + 60
    while not (pid_file.exists() and pid_file.read_text()) and time.monotonic() < deadline:
        time.sleep(0.05)
    lab_pid = int(pid_file.read_text())
    try:
        command.send_signal(signal.SIGTERM)
        command.wait(timeout=30)
        deadline = time.monotonic() + 10
        while _running(lab_pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _running(lab_pid), "JupyterLab left running after its command was stopped"
    finally:
        if _running(lab_pid):
            os.kill(lab_pid, signal.SIGKILL)


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as f:  # a zombie (exited, not yet reaped) has stopped
        return f.read().split(")")[-1].split()[0] != "Z"
