"""Which notebook a kernel runs for (gyrolab.teach.kernel_notebook), against a stand-in Jupyter server: the session
of this kernel names the notebook as it is now — after «Зберегти як», the copy, not the file assign wrote."""

import http.server
import json
import os
import threading

import pytest

from gyrolab.teach.kernel_notebook import notebook_file, server_sessions

KERNEL = "0b9f2a44-1111-4c3e-9d5e-1234567890ab"


class _Sessions(http.server.BaseHTTPRequestHandler):
    sessions: list = []
    token = "secret"
    seen: list = []

    def do_GET(self):  # noqa: N802 (the name http.server calls)
        type(self).seen.append((self.path, self.headers.get("Authorization")))
        if self.path != "/api/sessions" or self.headers.get("Authorization") != f"token {self.token}":
            self.send_response(403)
            self.end_headers()
            return
        body = json.dumps(self.sessions).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, *args):  # quiet
        pass


@pytest.fixture
def server(tmp_path):
    """A stand-in Jupyter server on localhost and its runtime folder (with its jpserver file), serving ``root``."""
    root, runtime = tmp_path / "root", tmp_path / "runtime"
    root.mkdir()
    runtime.mkdir()
    httpd = http.server.HTTPServer(("127.0.0.1", 0), _Sessions)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    info = {
        "pid": os.getpid(),
        "url": f"http://127.0.0.1:{httpd.server_port}/",
        "token": "secret",
        "root_dir": str(root),
    }
    (runtime / f"jpserver-{os.getpid()}.json").write_text(json.dumps(info), encoding="utf-8")
    _Sessions.seen = []
    yield root, runtime
    httpd.shutdown()
    httpd.server_close()


def session(path, kernel=KERNEL):
    return {"id": "s1", "path": path, "type": "notebook", "kernel": {"id": kernel, "name": "python3"}}


def test_the_server_names_the_notebook_as_it_is_now(server, monkeypatch):
    root, runtime = server
    (root / "chapter2.ipynb").write_text("{}", encoding="utf-8")  # the file assign wrote, with other answers
    (root / "Дем’яненко_розділ2.ipynb").write_text("{}", encoding="utf-8")  # saved as, and open now
    monkeypatch.setattr(
        _Sessions, "sessions", [session("chapter2.ipynb", "another-kernel"), session("Дем’яненко_розділ2.ipynb")]
    )
    found = notebook_file("chapter2.ipynb", cwd=root, environ={}, user_ns={}, kernel=KERNEL, runtime_dir=runtime)
    assert (found.path, found.how) == (root / "Дем’яненко_розділ2.ipynb", "server")
    assert _Sessions.seen == [("/api/sessions", "token secret")]


def test_without_the_server_the_kernels_environment_then_the_name(server, monkeypatch):
    root, runtime = server
    (root / "chapter2.ipynb").write_text("{}", encoding="utf-8")
    (root / "copy.ipynb").write_text("{}", encoding="utf-8")
    monkeypatch.setattr(_Sessions, "sessions", [])  # no session of this kernel (nbclient, jupyter execute)
    environ = {"JPY_SESSION_NAME": str(root / "copy.ipynb")}
    found = notebook_file("chapter2.ipynb", cwd=root, environ=environ, user_ns={}, kernel=KERNEL, runtime_dir=runtime)
    assert (found.path, found.how) == (root / "copy.ipynb", "environment")
    vsc = notebook_file("x.ipynb", cwd=root, environ={}, user_ns={"__vsc_ipynb_file__": str(root / "copy.ipynb")})
    assert (vsc.path, vsc.how) == (root / "copy.ipynb", "environment")
    found = notebook_file("chapter2.ipynb", cwd=root, environ={}, user_ns={}, kernel=KERNEL, runtime_dir=runtime)
    assert (found.path, found.how) == (root / "chapter2.ipynb", "name")


def test_a_hub_token_serves_when_the_server_file_has_none(server, monkeypatch):
    root, runtime = server
    (info_file,) = runtime.glob("jpserver-*.json")
    info_file.write_text(json.dumps({**json.loads(info_file.read_text()), "token": ""}), encoding="utf-8")
    monkeypatch.setattr(_Sessions, "sessions", [session("a.ipynb")])
    assert server_sessions({"JUPYTERHUB_API_TOKEN": "secret"}, runtime) == {KERNEL: [root / "a.ipynb"]}
    assert server_sessions({}, runtime) == {}  # refused (403): not this kernel's server


@pytest.mark.parametrize(
    "info",
    [
        "not json",
        json.dumps([1]),
        json.dumps({"pid": 2**22 + 12345, "url": "http://127.0.0.1:9/"}),  # no such process
        json.dumps({"pid": os.getpid(), "url": "http://127.0.0.1:9/", "token": "x"}),  # nobody listens there
        json.dumps({"pid": os.getpid(), "url": "", "token": "x"}),
        json.dumps({"pid": True, "url": "http://127.0.0.1:9/"}),
    ],
    ids=["not JSON", "not an object", "dead server", "closed port", "no url", "a bool pid"],
)
def test_a_stale_or_damaged_server_file_is_passed_over(tmp_path, info):
    (tmp_path / "jpserver-1.json").write_text(info, encoding="utf-8")
    assert server_sessions({}, tmp_path) == {}
