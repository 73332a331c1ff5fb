"""Derivations remembered on disk between sessions, addressed by gyrolab's own code.

The symbolic derivations of chapters 3 and 4 and the formula sheet, and the simulation sweeps, take seconds;
their results depend only on their arguments and on gyrolab itself.  :func:`disk_cached` stores such a result
(pickled) the first time it is computed and reads it back in later sessions — a notebook run again, the next
chapter that needs the same equations, the book build after the tests.

* **Invalidation by content.**  Entries live under a *namespace*: the SHA-256 of every file of the gyrolab
  package (code and data) and of the versions of Python, sympy, numpy, scipy and pint.  Any change to any of
  them starts a new, empty namespace; nothing is ever read that an older code computed.  Only the three most
  recent namespaces are kept.
* **Where.**  ``$GYROLAB_CACHE_DIR``, else ``$XDG_CACHE_HOME/gyrolab``, else ``~/.cache/gyrolab``.
* **Off switch.**  ``GYROLAB_CACHE=off`` computes everything afresh and writes nothing; the test suite runs
  that way, so every test and every notebook under test exercises the derivations themselves.
* **Only simple keys.**  Arguments must be str, int, float, bool, None or tuples of them (their ``repr`` is the
  key); anything else is refused with a ``TypeError`` rather than keyed by an address that changes per session.
* An entry that cannot be read (a crash half-way through writing, another pickle protocol) is recomputed and
  rewritten: a cache miss, never a different answer.  A cache that cannot be written (read-only, disk full)
  only means the result is not kept.
* ``python -m gyrolab cache`` shows where the cache is and what it holds; ``--clear`` empties it.
* Entries are pickles, and loading a pickle can run code: the directory must be writable only by people
  whose code you would run anyway (your own home by default).

Examples
--------
>>> import os, tempfile
>>> calls = []
>>> @disk_cached
... def square(x):
...     calls.append(x)
...     return x * x
>>> with tempfile.TemporaryDirectory() as d:
...     os.environ["GYROLAB_CACHE_DIR"], saved = d, os.environ.pop("GYROLAB_CACHE", None)
...     try:
...         first, again = square(12), square(12)
...     finally:
...         del os.environ["GYROLAB_CACHE_DIR"]
...         if saved is not None:
...             os.environ["GYROLAB_CACHE"] = saved
>>> first, again, calls
(144, 144, [12])
"""
from __future__ import annotations

import functools
import hashlib
import logging
import os
import pickle
import shutil
import sys
import tempfile
from importlib import metadata
from pathlib import Path

__all__ = ["disk_cached", "cache_dir", "code_digest", "summary", "clear", "CACHED_FUNCTIONS", "KEPT_NAMESPACES"]

log = logging.getLogger(__name__)

#: How many namespaces (code versions) stay on disk; older ones are removed when a new one is first written.
KEPT_NAMESPACES = 3
#: Every function wrapped by :func:`disk_cached`, by its dotted name (for tests and maintenance).
CACHED_FUNCTIONS: dict = {}

_PACKAGE = Path(__file__).resolve().parent
_SIMPLE = (str, int, float, bool, type(None))
_pruned: set = set()


def cache_dir() -> Path | None:
    """The cache's root directory, or ``None`` when ``GYROLAB_CACHE=off``.

    Raises
    ------
    ValueError
        If ``GYROLAB_CACHE`` is set to anything but ``on`` or ``off``.
    """
    switch = os.environ.get("GYROLAB_CACHE", "on").strip().lower()
    if switch not in ("on", "off"):
        raise ValueError(f"GYROLAB_CACHE must be 'on' or 'off', got {os.environ['GYROLAB_CACHE']!r}")
    if switch == "off":
        return None
    if os.environ.get("GYROLAB_CACHE_DIR"):
        return Path(os.environ["GYROLAB_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "gyrolab"


@functools.lru_cache(maxsize=None)
def code_digest() -> str:
    """SHA-256 of the gyrolab package's files (paths and contents) and of the versions the results depend on."""
    h = hashlib.sha256()
    for path in sorted(p for p in _PACKAGE.rglob("*") if p.is_file() and "__pycache__" not in p.parts):
        h.update(str(path.relative_to(_PACKAGE)).encode())
        h.update(path.read_bytes())
    h.update(sys.version.encode())
    for dist in ("sympy", "numpy", "scipy", "pint"):
        h.update(f"{dist}={metadata.version(dist)}".encode())
    return h.hexdigest()


def _check_key_part(value, where: str) -> None:
    if isinstance(value, tuple):
        for item in value:
            _check_key_part(item, where)
    elif not isinstance(value, _SIMPLE):
        raise TypeError(f"{where}: a disk-cached argument must be str, int, float, bool, None or a tuple of them, "
                        f"got {type(value).__name__} {value!r}")


def _prune(root: Path, keep: str) -> None:
    """Remove all but the :data:`KEPT_NAMESPACES` most recently written namespaces (``keep`` always stays)."""
    if root in _pruned:
        return
    _pruned.add(root)
    try:
        others = sorted((p for p in root.iterdir() if p.is_dir() and p.name != keep), key=lambda p: p.stat().st_mtime, reverse=True)
    except OSError:  # the root is not a readable directory: nothing of ours to prune
        return
    for old in others[KEPT_NAMESPACES - 1:]:
        shutil.rmtree(old, ignore_errors=True)


def _load(path: Path, key: str):
    """(True, value) for a readable entry stored under ``key``; (False, None) for a miss."""
    try:
        with path.open("rb") as f:
            stored_key, value = pickle.load(f)
    except FileNotFoundError:
        return False, None
    except Exception as exc:  # a torn or foreign file: recompute and overwrite it
        log.info("unreadable cache entry %s (%s); recomputing", path, exc)
        return False, None
    return (True, value) if stored_key == key else (False, None)


def _store(path: Path, key: str, value, name: str) -> None:
    try:
        payload = pickle.dumps((key, value), protocol=pickle.HIGHEST_PROTOCOL)
    except Exception as exc:
        raise TypeError(f"{name}: its result cannot be stored on disk ({exc}); do not mark it @disk_cached") from exc
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
        os.replace(tmp, path)  # atomic: a reader sees the whole entry or none
    except OSError as exc:  # a read-only shared cache, a full disk: the result stands, it is just not kept
        log.info("cannot write cache entry %s (%s)", path, exc)


def summary() -> dict:
    """What is on disk: the root, whether the cache is on, the current namespace, and per namespace the number
    of entries and their size in bytes."""
    root = cache_dir()
    out = {"root": root, "on": root is not None, "current": code_digest()[:20], "namespaces": {}}
    if root is not None and root.is_dir():
        for ns in sorted(p for p in root.iterdir() if p.is_dir()):
            files = list(ns.rglob("*.pickle"))
            out["namespaces"][ns.name] = (len(files), sum(f.stat().st_size for f in files))
    return out


def clear() -> int:
    """Remove every stored entry (all namespaces); returns how many there were.

    Raises
    ------
    ValueError
        If the cache is off (there is nothing it would own).
    """
    root = cache_dir()
    if root is None:
        raise ValueError("the derivation cache is off (GYROLAB_CACHE=off): nothing to clear")
    n = sum(count for count, _ in summary()["namespaces"].values())
    if root.is_dir():
        shutil.rmtree(root)
    return n


def disk_cached(func):
    """Decorator: remember ``func``'s result on disk, keyed by its arguments and gyrolab's code (see the module).

    The wrapper has ``uncached``, the original function, for tests that must compute afresh.

    Raises
    ------
    TypeError
        At call time, for an argument that is not a simple value, or a result that cannot be pickled.
    """
    name = f"{func.__module__}.{func.__qualname__}"

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        root = cache_dir()
        if root is None:
            return func(*args, **kwargs)
        for value in (*args, *kwargs.values()):
            _check_key_part(value, name)
        key = repr((args, sorted(kwargs.items())))
        namespace = code_digest()[:20]
        path = root / namespace / name / (hashlib.sha256(key.encode()).hexdigest()[:32] + ".pickle")
        found, value = _load(path, key)
        if found:
            return value
        value = func(*args, **kwargs)
        _store(path, key, value, name)
        _prune(root, namespace)
        return value

    wrapper.uncached = func
    CACHED_FUNCTIONS[name] = wrapper
    return wrapper
