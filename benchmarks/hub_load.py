"""A group of N students on one JupyterHub at once: spawn time, time to first output, memory per user, the hub's cost.

Run by hand (not a test), after ``make hub-deps``::

    python benchmarks/hub_load.py            # 30 users; --users N for another group
    python benchmarks/hub_load.py --users 30 --out benchmarks/hub-load.md

What it does: ``assign`` hands task 1.1 (chapter 1) out to N students; a JupyterHub is started on localhost as the
hub test starts it (book/_hub/jupyterhub_config.py, DummyAuthenticator, SimpleLocalProcessSpawner, homes in a
temporary folder, configurable-http-proxy from tests/hub), with a service token for the benchmark.  All N servers are
requested at once through the hub's REST API (each gets its personal folder from the hand-out hook); when every one
is ready, each user's kernel is started through its own server and the user's personal notebook is executed cell by
cell over the kernel's websocket — all N at once, as a group that presses «Запустити всі клітинки» together.

Measured: the time from the spawn requests until all servers are ready; per user, the time from the first cell sent
to the first output (the self-check's widget) and to the last cell done; the resident memory (VmRSS of /proc) of each
single-user server and each kernel, after the run, and of the hub and its proxy (idle, and after); the hub's CPU time
over the run; the machine's load average before and after (the machine is shared: figures are honest only with it).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import pathlib
import secrets
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import uuid

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "hub"))
from hubrun import PROXY, config_head, free_port, start_hub  # noqa: E402  (the hub test's own start)
from hubrun import marked as marked_text  # noqa: E402


def marked(marker: bytes) -> list[int]:
    return marked_text(marker.decode())


def rss_mb(pid: int) -> float:
    for line in pathlib.Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


def pss_mb(pid: int) -> float:
    """The proportional set size: shared pages (the libraries every kernel maps) divided among their users."""
    for line in pathlib.Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
        if line.startswith("Pss:"):
            return int(line.split()[1]) / 1024
    return 0.0


def available_mb() -> float:
    for line in pathlib.Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemAvailable:"):
            return int(line.split()[1]) / 1024
    return 0.0


def cpu_s(pid: int) -> float:
    fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def kind(pid: int) -> str:
    cmd = pathlib.Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    if "ipykernel_launcher" in cmd:
        return "kernel"
    if "jupyterhub.singleuser" in cmd or "jupyterhub-singleuser" in cmd:
        return "server"
    if "configurable-http-proxy" in cmd:
        return "proxy"
    if "jupyterhub" in cmd:
        return "hub"
    return "other"


def processes(marker: bytes) -> dict[str, list[int]]:
    out: dict[str, list[int]] = {}
    for pid in marked(marker):
        try:
            out.setdefault(kind(pid), []).append(pid)
        except OSError:
            pass
    return out


def memory(marker: bytes, measure=rss_mb) -> dict[str, list[float]]:
    out = {}
    for what, pids in processes(marker).items():
        values = []
        for pid in pids:
            try:
                values.append(measure(pid))
            except OSError:
                pass
        out[what] = values
    return out


async def api(client, url, token, method="GET", body=None):
    from tornado.httpclient import HTTPRequest

    request = HTTPRequest(
        url,
        method=method,
        headers={"Authorization": f"token {token}"},
        body=None if body is None else json.dumps(body),
        allow_nonstandard_methods=True,
        connect_timeout=600,
        request_timeout=600,
    )
    response = await client.fetch(request, raise_error=False)
    if response.code >= 400:
        raise RuntimeError(f"{method} {url}: {response.code} {response.body[:300]!r}")
    return json.loads(response.body) if response.body else None


async def run_notebook(base, login, token, cells, t0_all):
    """Execute ``cells`` in a new kernel of ``login``'s server: (first output, done) in seconds from ``t0_all``, the
    kinds of the outputs that came after their cell's execute_reply, the longest wait from a reply to its idle, and
    whether every output came late (a reader stopping at the reply would have seen none)."""
    from tornado.httpclient import AsyncHTTPClient, HTTPRequest
    from tornado.websocket import websocket_connect

    client = AsyncHTTPClient()
    kernel = await api(client, f"{base}/user/{login}/api/kernels", token, "POST", {"name": "python3"})
    ws_url = f"{base.replace('http', 'ws')}/user/{login}/api/kernels/{kernel['id']}/channels"
    ws = await websocket_connect(
        HTTPRequest(ws_url, headers={"Authorization": f"token {token}"}, connect_timeout=600, request_timeout=600)
    )
    session = uuid.uuid4().hex
    first, seen, late, lag, early = None, set(), [], 0.0, False
    for code in cells:
        msg_id = uuid.uuid4().hex
        ws.write_message(
            json.dumps(
                {
                    "header": {
                        "msg_id": msg_id,
                        "username": login,
                        "session": session,
                        "msg_type": "execute_request",
                        "version": "5.3",
                        "date": "",
                    },
                    "parent_header": {},
                    "metadata": {},
                    "content": {
                        "code": code,
                        "silent": False,
                        "store_history": True,
                        "user_expressions": {},
                        "allow_stdin": False,
                        "stop_on_error": True,
                    },
                    "channel": "shell",
                    "buffers": [],
                }
            )
        )
        # a cell is done when both its execute_reply (shell) and its «status: idle» (iopub) have come: the two are
        # separate channels, and under load the cell's outputs on iopub can arrive after its reply on shell
        replied = idle = False
        while not (replied and idle):
            raw = await asyncio.wait_for(ws.read_message(), timeout=900)
            if raw is None:
                raise RuntimeError(f"{login}: the kernel's websocket closed")
            if isinstance(raw, bytes):
                continue
            msg = json.loads(raw)
            if msg.get("parent_header", {}).get("msg_id") != msg_id:
                continue
            kind_ = msg["header"]["msg_type"]
            seen.add(kind_)
            if kind_ in ("stream", "display_data", "execute_result"):
                if first is None:
                    first = time.monotonic() - t0_all
                if replied:
                    late.append(kind_)  # an output a reader stopping at execute_reply would not see
                else:
                    early = True
            if kind_ == "error":
                raise RuntimeError(f"{login}: {msg['content'].get('ename')}: {msg['content'].get('evalue')}")
            if kind_ == "execute_reply":
                replied, replied_at = True, time.monotonic()
            if kind_ == "status" and msg["content"].get("execution_state") == "idle":
                idle = True
                if replied:
                    lag = max(lag, time.monotonic() - replied_at)
    done = time.monotonic() - t0_all
    ws.close()
    if first is None:
        print(f"{login}: no output from any cell (messages: {sorted(seen)})", file=sys.stderr)
    return first, done, late, lag, bool(late) and not early


async def load(base, token, users, notebooks, marker):
    from tornado.httpclient import AsyncHTTPClient

    AsyncHTTPClient.configure(None, max_clients=4 * len(users))
    client = AsyncHTTPClient()
    await api(client, f"{base}/hub/api/users", token, "POST", {"usernames": users})
    t0 = time.monotonic()
    await asyncio.gather(*(api(client, f"{base}/hub/api/users/{u}/server", token, "POST", {}) for u in users))
    while True:
        states = await asyncio.gather(*(api(client, f"{base}/hub/api/users/{u}", token) for u in users))
        if all(s["servers"].get("", {}).get("ready") for s in states):
            break
        if time.monotonic() - t0 > 1200:
            raise RuntimeError("the servers were not all ready within 20 minutes")
        await asyncio.sleep(1)
    spawned = time.monotonic() - t0
    idle = memory(marker)
    t1 = time.monotonic()
    results = await asyncio.gather(*(run_notebook(base, u, token, notebooks[u], t1) for u in users))
    return spawned, idle, results


def code_cells(path: pathlib.Path) -> list[str]:
    nb = json.loads(path.read_text(encoding="utf-8"))
    cells = []
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
            if source.strip():
                cells.append(source)
    return cells


def main(argv=None) -> int:
    from gyrolab.teach.formats.group import parse_group
    from gyrolab.teach.handout.assign import assign_variants
    from gyrolab.teach.handout.folder import write_assignment
    from gyrolab.teach.hub.handout import folder_name

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--users", type=int, default=30)
    parser.add_argument("--out", default=None, help="append the results as Markdown to this file")
    args = parser.parse_args(argv)
    if not PROXY.exists():
        print(f"no configurable-http-proxy at {PROXY}: make hub-deps", file=sys.stderr)
        return 1

    tmp = pathlib.Path(tempfile.mkdtemp(prefix="gyrolab-hub-load-"))
    group = "ПІБ,ID\n" + "".join(f"Студент{k:02d} Номер{k:02d},ST-{k:02d}\n" for k in range(1, args.users + 1))
    assignment = tmp / "група"
    write_assignment(assign_variants(parse_group(group), ["1.1"], seed=7), assignment)
    record = json.loads((assignment / "для_викладача" / "assignment.json").read_text(encoding="utf-8"))
    users = [s["id"].lower() for s in record["students"]]
    homes = tmp / "homes"
    homes.mkdir()
    notebooks = {}
    for s in record["students"]:
        folder = assignment / "для_студентів" / folder_name(record, s)
        notebooks[s["id"].lower()] = code_cells(folder / "chapter1.ipynb")
    port, hub_port, api_port = free_port(), free_port(), free_port()
    token, marker = secrets.token_hex(16), secrets.token_hex(8)
    (tmp / "jupyterhub_config.py").write_text(
        config_head(tmp, (port, hub_port, api_port), f"GYROLAB_HUB_LOAD={marker}")
        + f"""c.JupyterHub.concurrent_spawn_limit = 0
c.JupyterHub.services = [{{"name": "load", "api_token": {token!r}}}]
c.JupyterHub.load_roles = [{{"name": "load", "scopes": ["admin:users", "admin:servers", "access:servers"],
                             "services": ["load"]}}]
c.Spawner.start_timeout = 1200
c.Spawner.http_timeout = 1200
""",
        encoding="utf-8",
    )
    env = dict(os.environ, GYROLAB_ASSIGNMENT=str(assignment), GYROLAB_HUB_HOMES=str(homes), GYROLAB_HUB_LOAD=marker)
    env.pop("GYROLAB_CACHE_DIR", None)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # a timeout's TERM still stops the hub (finally)
    load_before = os.getloadavg()
    hub, log = start_hub(tmp, tmp / "jupyterhub_config.py", env)
    base = f"http://127.0.0.1:{port}"
    try:
        import urllib.request

        deadline = time.monotonic() + 120
        while True:
            try:
                urllib.request.urlopen(f"{base}/hub/api", timeout=2).close()
                break
            except OSError:
                if time.monotonic() > deadline or hub.poll() is not None:
                    raise RuntimeError("the hub did not start: " + (tmp / "hub.log").read_text()[-2000:]) from None
                time.sleep(0.5)
        time.sleep(2)
        hub_idle = memory(marker.encode())
        free_before = available_mb()
        cpu0 = {pid: cpu_s(pid) for pid in processes(marker.encode()).get("hub", [])}
        spawned, idle, results = asyncio.run(load(base, token, users, notebooks, marker.encode()))
        after = memory(marker.encode())
        after_pss = memory(marker.encode(), pss_mb)
        free_after = available_mb()
        cpu1 = {pid: cpu_s(pid) for pid in cpu0}
        load_after = os.getloadavg()
    finally:
        hub.send_signal(signal.SIGTERM)
        try:
            hub.wait(timeout=120)
        except subprocess.TimeoutExpired:
            hub.kill()
        log.close()
        deadline = time.monotonic() + 60
        while marked(marker.encode()) and time.monotonic() < deadline:
            time.sleep(0.5)
        for pid in marked(marker.encode()):
            os.kill(pid, signal.SIGKILL)
        shutil.rmtree(tmp, ignore_errors=True)

    silent = sum(r[0] is None for r in results)
    late_only = sum(r[4] for r in results)
    firsts = sorted(r[0] for r in results if r[0] is not None) or [float("nan")]
    dones = sorted(r[1] for r in results)
    servers, kernels = after.get("server", []), after.get("kernel", [])
    hub_mb = sum(after.get("hub", [])) + sum(after.get("proxy", []))
    per_user = statistics.mean(servers) + statistics.mean(kernels)
    pss_user = statistics.mean(after_pss.get("server", [0])) + statistics.mean(after_pss.get("kernel", [0]))

    def q(values, p):
        return values[min(len(values) - 1, round(p * (len(values) - 1)))]

    lines = [
        f"### {args.users} users at once — {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}",
        "",
        f"- machine: {os.cpu_count()} cores, load average before {load_before[0]:.2f} / {load_before[1]:.2f} / "
        f"{load_before[2]:.2f} (1/5/15 min), after {load_after[0]:.2f} / {load_after[1]:.2f} / {load_after[2]:.2f}",
        f"- all {args.users} servers spawned and ready: {spawned:.1f} s after the requests",
        f"- time to first output (the self-check's widget), from the moment all {args.users} start: median "
        f"{statistics.median(firsts):.1f} s, 90th percentile {q(firsts, 0.9):.1f} s, slowest {firsts[-1]:.1f} s",
        f"- users whose notebook gave no output at all: {silent}",
        f"- outputs that came after their cell's execute_reply (a reader stopping at the reply misses them): "
        f"{sum(len(r[2]) for r in results)} ({', '.join(sorted(set(k for r in results for k in r[2]))) or 'none'}), "
        f"in {sum(bool(r[2]) for r in results)} of {args.users} users, of whom {late_only} had no output before "
        f"the reply; the longest wait from a cell's execute_reply to its «status: idle»: "
        f"{max(r[3] for r in results):.2f} s",
        f"- whole notebook executed: median {statistics.median(dones):.1f} s, slowest {dones[-1]:.1f} s",
        f"- memory (VmRSS) per single-user server: median {statistics.median(servers):.0f} MB (idle, before the "
        f"kernels: {statistics.median(idle.get('server', [0])):.0f} MB); per kernel after the notebook: median "
        f"{statistics.median(kernels):.0f} MB, largest {max(kernels):.0f} MB",
        f"- per user (server + kernel): {per_user:.0f} MB resident; proportional (PSS, shared libraries divided "
        f"among the processes): {pss_user:.0f} MB; "
        f"the machine's available memory fell by {free_before - free_after:.0f} MB for {args.users} users "
        f"({(free_before - free_after) / args.users:.0f} MB a user)",
        f"- the hub and its proxy: {sum(hub_idle.get('hub', [])) + sum(hub_idle.get('proxy', [])):.0f} MB idle, "
        f"{hub_mb:.0f} MB with {args.users} users; the hub's CPU time over spawning and the run: "
        f"{sum(cpu1.values()) - sum(cpu0.values()):.1f} s",
        "",
    ]
    text = "\n".join(lines)
    print(text)
    if args.out:
        with open(args.out, "a", encoding="utf-8") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
