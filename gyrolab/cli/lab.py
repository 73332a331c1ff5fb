"""``python -m gyrolab lab [ТЕКА]``: JupyterLab on a student's folder, in Ukrainian throughout.

Two parts:

* the command: :func:`lab_environment` is the environment JupyterLab gets -- the workbook's JupyterLab settings
  (:data:`LAB_SETTINGS`, ``book/_lab``) put first in ``JUPYTER_CONFIG_PATH`` and ``JUPYTER_PATH``, before whatever
  the user had there, so that the interface opens in Ukrainian, the news prompt never asks and the kernel's help
  links are named in Ukrainian (``book/_lab/kernels/python3``); :func:`lab_command` is the command line
  (``python -m jupyterlab --ServerApp.root_dir=ТЕКА``, then any options for JupyterLab itself);
  :func:`check_folder` refuses a folder that does not exist, in Ukrainian, before anything starts;
* a Jupyter server extension (this module, enabled by ``book/_lab/jupyter_server_config.json``) that fills the gaps
  of the Ukrainian language pack: the pack (``jupyterlab-language-pack-uk-UA``, its newest release) lacks some of
  the strings of JupyterLab's menus («Open Recent», «Close and Shut Down Notebook…», «Workspaces»…), which JupyterLab
  then shows in English.  The missing ones are in this package's catalogue, ``locale/uk/LC_MESSAGES/jupyterlab.po``
  (:data:`CATALOGUE`, a gettext text file read by Babel, as :mod:`gyrolab.cli.argparse_uk` reads argparse's).  The
  pack's own translations always win; the catalogue only adds what the pack does not have.  JupyterLab's
  supplement mechanism for this (a ``jupyterlab.locale`` entry point merged by ``jupyterlab_server``) cannot be used:
  it compares the two catalogues' versions, and the pack's version is the word ``jupyterlab``, which does not parse.
  So the extension wraps the two places ``jupyterlab_server`` reads the pack: the catalogue it sends to the browser
  (``translations_handler.get_language_pack``) and the gettext translations it uses for the settings schemas (the
  menus' own labels, ``TranslationBundle.update_locale``, through gettext's fallback).

What no catalogue reaches is what JupyterLab 4.5 shows without its translator: a file type's name («Зберегти
Notebook», «Python File») and the tooltip «More commands» of the toolbar's overflow button.  The notebook's debugger,
whose toolbar button is another such string («Enable Debugger»), is switched off (``labconfig/page_config.json``).

Examples
--------
>>> env = lab_environment({"JUPYTER_CONFIG_PATH": "/мої/налаштування"})
>>> env["JUPYTER_CONFIG_PATH"].split(os.pathsep) == [str(LAB_SETTINGS), "/мої/налаштування"]
True
>>> supplement("uk_UA")["Open Recent"]
['Відкрити нещодавні']
>>> supplement("de_DE")
{}
"""

from __future__ import annotations

import functools
import gettext
import importlib.util
import io
import os
import pathlib
import signal
import subprocess
import sys

from babel.messages.mofile import write_mo
from babel.messages.pofile import read_po

__all__ = [
    "LAB_SETTINGS",
    "CATALOGUE",
    "check_folder",
    "lab_environment",
    "lab_command",
    "run_lab",
    "supplement",
    "supplement_translations",
]

#: The workbook's JupyterLab settings (``labconfig/default_setting_overrides.json``, ``jupyter_server_config.json``).
LAB_SETTINGS = pathlib.Path(__file__).resolve().parents[2] / "book" / "_lab"
#: What the language pack lacks, in Ukrainian: JupyterLab's msgids (with their contexts) and their translations.
CATALOGUE = pathlib.Path(__file__).with_name("locale") / "uk" / "LC_MESSAGES" / "jupyterlab.po"
#: The language of :data:`CATALOGUE` (a locale ``uk_UA`` is this language).
_LANGUAGE = "uk"


# --------------------------------------------------------------------- the command


def check_folder(folder) -> pathlib.Path:
    """The folder to open, absolute; a ``ValueError`` in Ukrainian if it does not exist or is not a folder.

    >>> check_folder("/немає/такої/теки")
    Traceback (most recent call last):
    ...
    ValueError: теки «/немає/такої/теки» немає: перевірте назву або спершу створіть теку
    """
    path = pathlib.Path(folder).expanduser()
    if not path.exists():
        raise ValueError(f"теки «{folder}» немає: перевірте назву або спершу створіть теку")
    if not path.is_dir():
        raise ValueError(f"«{folder}» — файл, а не тека: вкажіть теку, у якій лежить блокнот")
    return path.resolve()


def lab_environment(environ=None) -> dict:
    """``environ`` (the process's environment by default) with :data:`LAB_SETTINGS` first in ``JUPYTER_CONFIG_PATH``
    (the workbook's defaults) and in ``JUPYTER_PATH`` (its ``python3`` kernel: ipykernel's, with the Help menu's
    links named in Ukrainian), and after it what the user had there: their own settings are not lost."""
    env = dict(os.environ if environ is None else environ)
    if not (LAB_SETTINGS / "labconfig" / "default_setting_overrides.json").is_file():
        raise ValueError(
            f"не знайдено налаштувань JupyterLab зошита ({LAB_SETTINGS}): gyrolab має бути встановлено з теки "
            "зошита командою pip install -r requirements.txt"
        )
    for name in ("JUPYTER_CONFIG_PATH", "JUPYTER_PATH"):
        before = [p for p in env.get(name, "").split(os.pathsep) if p and p != str(LAB_SETTINGS)]
        env[name] = os.pathsep.join([str(LAB_SETTINGS), *before])
    return env


def lab_command(folder: pathlib.Path, options=()) -> list[str]:
    """The command that starts JupyterLab on ``folder``; ``options`` go to JupyterLab (``--port=8890``).

    >>> lab_command(pathlib.Path("/студент"), ["--no-browser"])[1:]
    ['-m', 'jupyterlab', '--ServerApp.root_dir=/студент', '--no-browser']
    """
    return [sys.executable, "-m", "jupyterlab", f"--ServerApp.root_dir={folder}", *options]


def run_lab(folder, options=(), start=None) -> int:
    """Start JupyterLab on ``folder`` with the workbook's settings and wait until it stops; its exit status.

    ``start`` starts the command (:class:`subprocess.Popen`; a test passes its own).  Ctrl+C reaches JupyterLab too,
    which asks whether to stop (or stops, on a second one): the wait goes on until it has.  A request to stop sent to
    this command alone (SIGTERM: ``kill``, a service manager, a test's fixture; SIGHUP: the terminal closed) is passed
    on to JupyterLab, which stops its kernels and exits — it is not left running on its own."""
    path = check_folder(folder)
    if importlib.util.find_spec("jupyterlab") is None:
        raise ValueError(
            "JupyterLab не встановлено в цьому середовищі Python: виконайте в теці зошита "
            "pip install -r requirements.txt"
        )
    process = (start or subprocess.Popen)(lab_command(path, options), env=lab_environment())
    passed_on = [s for s in (getattr(signal, "SIGTERM", None), getattr(signal, "SIGHUP", None)) if s is not None]
    before = {s: signal.signal(s, lambda signum, _frame: process.send_signal(signum)) for s in passed_on}
    try:
        while True:
            try:
                return process.wait()
            except KeyboardInterrupt:  # JupyterLab has it as well and decides: keep waiting for it
                continue
    finally:
        for s, handler in before.items():
            signal.signal(s, handler)


# --------------------------------------------------------------------- the language pack's gaps


@functools.lru_cache(maxsize=None)
def _catalogue():
    with open(CATALOGUE, "rb") as f:
        return read_po(f, locale=_LANGUAGE)


def supplement(locale: str) -> dict:
    """:data:`CATALOGUE` in the form JupyterLab's browser side reads (``msgid`` or ``context\\x04msgid`` → the list of
    forms), for ``locale``; empty for another language."""
    if locale.replace("-", "_").split("_")[0] != _LANGUAGE:
        return {}
    out = {}
    for message in _catalogue():
        if not message.id or not message.string:
            continue
        msgid = message.id if isinstance(message.id, str) else message.id[0]
        key = f"{message.context}\x04{msgid}" if message.context else msgid
        out[key] = [message.string] if isinstance(message.string, str) else list(message.string)
    return out


@functools.lru_cache(maxsize=None)
def supplement_translations() -> gettext.GNUTranslations:
    """:data:`CATALOGUE` as gettext translations (compiled in memory): the fallback of the pack's.

    >>> supplement_translations().pgettext("menu", "Save and Export Notebook As")
    'Зберегти й експортувати блокнот як'
    """
    compiled = io.BytesIO()
    write_mo(compiled, _catalogue())
    compiled.seek(0)
    return gettext.GNUTranslations(compiled)


def _with_supplement(get_language_pack):
    @functools.wraps(get_language_pack)
    def wrapped(locale_):
        data, message = get_language_pack(locale_)
        if "jupyterlab" in data:
            data["jupyterlab"] = {**supplement(locale_), **data["jupyterlab"]}  # the pack's own win
        return data, message

    wrapped.gyrolab_supplement = True
    return wrapped


def _with_fallback(update_locale):
    @functools.wraps(update_locale)
    def wrapped(self, locale_):
        update_locale(self, locale_)
        if self._domain == "jupyterlab" and supplement(locale_):
            self._translator.add_fallback(supplement_translations())

    wrapped.gyrolab_supplement = True
    return wrapped


def _jupyter_server_extension_points():
    return [{"module": "gyrolab.cli.lab"}]


def _load_jupyter_server_extension(serverapp) -> None:
    """Fill the language pack's gaps in this server (see the module docstring)."""
    from jupyterlab_server import translation_utils, translations_handler  # deferred: only a server imports them

    if not getattr(translations_handler.get_language_pack, "gyrolab_supplement", False):
        translations_handler.get_language_pack = _with_supplement(translations_handler.get_language_pack)
    bundle = translation_utils.TranslationBundle
    if not getattr(bundle.update_locale, "gyrolab_supplement", False):
        bundle.update_locale = _with_fallback(bundle.update_locale)
        for loaded in translation_utils.translator._TRANSLATORS.values():
            loaded.update_locale(loaded._locale)
    serverapp.log.info("gyrolab: доповнено український переклад JupyterLab (%s)", CATALOGUE.name)
