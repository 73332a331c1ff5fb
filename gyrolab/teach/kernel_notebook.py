"""Which notebook file this kernel runs for — asked of the Jupyter server that started it, not a name written earlier.

A personal notebook's self-check restores the answers that *its own* notebook holds.  The file name ``assign`` wrote
into the cell (``notebook="chapter2.ipynb"``) is wrong as soon as the student saves the notebook under another name
(«Зберегти як»), duplicates it or works on a downloaded copy: the cell would then restore another file's answers —
or none, and the next save would write them empty.  So the kernel asks, in this order:

1. **the Jupyter server**: the running servers of this user (their ``jpserver-*.json`` files in Jupyter's runtime
   folder, :func:`jupyter_core.paths.jupyter_runtime_dir`) are asked for their sessions (``GET /api/sessions``, the
   server's token or, on a JupyterHub, ``JUPYTERHUB_API_TOKEN``); the session whose kernel is this kernel names the
   notebook as it is *now* — JupyterLab moves the session when a notebook is saved under another name or renamed;
2. **the kernel's environment**: ``JPY_SESSION_NAME``, which the server sets when it starts (or restarts) the kernel;
   VS Code's ``__vsc_ipynb_file__``;
3. **the name given** (``notebook=``), relative to the kernel's working folder: a kernel that no notebook server
   started (``jupyter execute``, nbclient, the tests).

Each step costs at most a local HTTP request with a one-second timeout per running server; nothing is cached (the
answer changes when the student renames the notebook).

Examples
--------
Outside a kernel only the name given can tell:

>>> import pathlib, tempfile
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> (folder / "chapter2.ipynb").write_text("{}", encoding="utf-8")
2
>>> found = notebook_file("chapter2.ipynb", cwd=folder, environ={})
>>> found.path.name, found.how
('chapter2.ipynb', 'name')
>>> notebook_file("chapter3.ipynb", cwd=folder, environ={}) is None
True
"""

from __future__ import annotations

import json
import os
import re
import urllib.error
import urllib.request
from dataclasses import dataclass
from pathlib import Path

from jupyter_core.paths import jupyter_runtime_dir

__all__ = ["FoundNotebook", "notebook_file", "server_sessions"]

#: How long one running server may take to list its sessions (a local request; a hung server must not hang the cell).
TIMEOUT = 1.0
#: The largest sessions listing read (a server with thousands of sessions is not a student's).
MAX_LISTING = 1_000_000


@dataclass(frozen=True)
class FoundNotebook:
    """The notebook file a kernel runs for, and how it was found: ``server``, ``environment`` or ``name``."""

    path: Path
    how: str


def notebook_file(
    name=None, *, cwd=None, environ=None, user_ns=None, kernel=None, runtime_dir=None
) -> FoundNotebook | None:
    """The notebook this kernel runs for (see the module docstring), or None when no step finds an existing file.

    Parameters
    ----------
    name : str or os.PathLike, optional
        The name the cell was given (step 3), relative to ``cwd``.
    cwd : path, optional
        The kernel's working folder (``os.getcwd()`` by default).
    environ : mapping, optional
        The environment (``os.environ`` by default): ``JPY_SESSION_NAME``, ``JUPYTERHUB_API_TOKEN``.
    user_ns : mapping, optional
        The kernel's namespace (VS Code's ``__vsc_ipynb_file__``); the running IPython's by default.
    kernel : str, optional
        This kernel's id (from its connection file by default; None outside a kernel).
    runtime_dir : path, optional
        Jupyter's runtime folder, where running servers leave their ``jpserver-*.json`` files.
    """
    environ = os.environ if environ is None else environ
    cwd = Path(os.getcwd() if cwd is None else cwd)
    kernel = _kernel_id() if kernel is None else kernel
    if kernel is not None:
        for path in server_sessions(environ, runtime_dir).get(kernel, []):
            if path.is_file():
                return FoundNotebook(path, "server")
    if user_ns is None:
        user_ns = _user_namespace()
    for candidate in (environ.get("JPY_SESSION_NAME", ""), str(user_ns.get("__vsc_ipynb_file__", ""))):
        if candidate.endswith(".ipynb"):
            path = Path(candidate) if Path(candidate).is_absolute() else cwd / candidate
            if path.is_file():
                return FoundNotebook(path, "environment")
    if name is not None:
        path = cwd / Path(name)
        if path.exists():  # also a folder or an unreadable file: the reader then says what is wrong with it
            return FoundNotebook(path, "name")
    return None


def server_sessions(environ=None, runtime_dir=None) -> dict[str, list[Path]]:
    """The notebooks of every running Jupyter server of this user, by kernel id: ``{kernel id: [notebook path]}``.

    A server that does not answer within :data:`TIMEOUT`, refuses the token or answers no JSON list is left out
    (it cannot be the server of this kernel: that one is alive and ours).
    """
    environ = os.environ if environ is None else environ
    folder = Path(runtime_dir or jupyter_runtime_dir())
    found: dict[str, list[Path]] = {}
    if not folder.is_dir():
        return found
    for info_file in sorted(folder.glob("jpserver-*.json")):
        try:
            info = json.loads(info_file.read_text(encoding="utf-8"))
        except (OSError, ValueError):  # a server writing its file just now, or one that left a damaged file behind
            continue
        if not isinstance(info, dict) or not _alive(info.get("pid")) or not info.get("url") or info.get("sock"):
            continue
        for session in _sessions(info, environ.get("JUPYTERHUB_API_TOKEN", "")):
            kernel, path = (session.get("kernel") or {}).get("id"), session.get("path")
            if isinstance(kernel, str) and isinstance(path, str) and path.endswith(".ipynb"):
                found.setdefault(kernel, []).append(Path(str(info.get("root_dir", ""))) / path)
    return found


def _sessions(info: dict, hub_token: str) -> list[dict]:
    token = info.get("token") or hub_token
    request = urllib.request.Request(
        str(info["url"]).rstrip("/") + "/api/sessions", headers={"Authorization": f"token {token}"} if token else {}
    )
    try:
        with urllib.request.urlopen(request, timeout=TIMEOUT) as response:
            listing = json.loads(response.read(MAX_LISTING + 1)[:MAX_LISTING])
    except (OSError, ValueError, urllib.error.URLError):  # not our server, or not answering: see server_sessions
        return []
    return [s for s in listing if isinstance(s, dict)] if isinstance(listing, list) else []


def _alive(pid) -> bool:
    if isinstance(pid, bool) or not isinstance(pid, int) or pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # alive, another user's
        return True
    return True


def _kernel_id() -> str | None:
    """This kernel's id (from its connection file ``kernel-<id>.json``), or None outside an IPython kernel."""
    try:
        from ipykernel.kernelapp import IPKernelApp  # deferred: only a running kernel has a connection file
    except ImportError:
        return None
    if not IPKernelApp.initialized():
        return None
    match = re.fullmatch(r"kernel-(.+)\.json", Path(IPKernelApp.instance().connection_file).name)
    return match.group(1) if match else None


def _user_namespace() -> dict:
    try:
        from IPython import get_ipython  # deferred: IPython is there whenever a kernel is
    except ImportError:
        return {}
    shell = get_ipython()
    return shell.user_ns if shell is not None else {}
