"""Safe output folders: the teacher's writers never destroy a file the user made.

:func:`output_folder` is what ``assign`` and ``student-edition`` write through:

* **The target is checked first.**  An empty path is refused, and so is a folder that is,
  contains or lies inside one of the project's own folders (:func:`protected_folders`: the
  package, and in a source checkout ``book/``, ``gyrolab/``, ``tests/``, ``benchmarks/``, ``.ci/``,
  ``.git/``, ``.venv/`` and ``_build/``), or that is or contains the checkout's root.  A new
  folder elsewhere in the checkout (``sheets/``) is fine.
* **Everything is written into a staging folder**, never into the target: beside it for
  a new target (``.NAME.gyrolab-new-…``), inside it for an existing one (so that the final
  moves stay on one file system).  A failure while writing — a file name the file
  system refuses, a full disk, an unwritable folder, an error of the caller — removes
  the staging folder and leaves the target exactly as it was.
* **Leftovers of a killed run are removed by the next one.**  Every staging folder holds :data:`STAGING_MARK`
  (the process and the machine that made it).  A run that is killed (SIGKILL, a power cut) leaves its staging
  folder; the next run for the same target removes every staging folder there whose mark names a process of this
  machine that is gone.  A folder named like one but without a valid mark (or of a process still running, or of
  another machine) is never touched: it is recognised by what it holds, not by its name.
* **A manifest** (:data:`MANIFEST`, JSON) lists every file written, with its size and
  SHA-256.  An existing target is replaced only if it carries one (or is empty), and
  with ``overwrite``: then only the files its manifest lists are replaced, each only if
  it is unchanged since it was written (a key annotated by hand is never overwritten),
  and a new file never replaces one the manifest does not list.  The teacher's own files
  in the folder stay where they are.
* **The swap.**  A new target is the staging folder renamed (one atomic rename).  An
  existing one: its listed files are moved into a backup folder inside it, the new files
  moved in, and only then the backup is deleted; if any move fails, the moves done so far
  are undone in reverse, so the previous output is back byte for byte.

What it cannot promise: the swap of an existing target is a sequence of renames, not one,
so a reader during that fraction of a second, or a power cut or ``kill -9`` in it, may see
a mixture (the old files then sit in ``.gyrolab-old-…`` inside the target); nothing is
``fsync``-ed; on Windows a file held open by another program (a spreadsheet showing
``key.csv``) cannot be replaced — the swap is then undone and the error reported.

Examples
--------
>>> import tempfile, pathlib
>>> tmp = pathlib.Path(tempfile.mkdtemp())
>>> with output_folder(tmp / "out", what="example") as folder:
...     _ = folder.write("a/hello.txt", "привіт\\n")
>>> sorted(p.name for p in (tmp / "out").rglob("*"))
['.gyrolab-manifest.json', 'a', 'hello.txt']
>>> with output_folder(tmp / "out", what="example") as folder:
...     pass
Traceback (most recent call last):
...
FileExistsError: тека ... вже існує: виберіть іншу або дозвольте замінити записане в ній (--overwrite)
>>> check_target("")
Traceback (most recent call last):
...
gyrolab.core.folders.OutputRefused: не вказано теки для запису: назвіть теку (наприклад, --out ЛА-31)

The messages are Ukrainian: they reach the teacher through the command line.  :func:`system_message` names an
error of the operating system (a missing file, a full disk) in Ukrainian too.
"""

from __future__ import annotations

import codecs
import errno
import hashlib
import json
import os
import secrets
import shutil
import socket
import stat
import tempfile
from contextlib import contextmanager
from pathlib import Path, PurePosixPath

from gyrolab.core.jsontext import dumps_indented

__all__ = [
    "OutputRefused",
    "OutputFolder",
    "output_folder",
    "check_target",
    "replace_file",
    "remove_leftovers",
    "system_message",
    "STAGING_MARK",
]

#: The manifest's file name, at the top of every folder gyrolab writes.
MANIFEST = ".gyrolab-manifest.json"
#: The folders of a source checkout that nothing is written into (or over).
PROJECT_FOLDERS = (".ci", ".git", ".venv", "_build", "benchmarks", "book", "gyrolab", "tests")

_STAGING = ".gyrolab-new-"
_BACKUP = ".gyrolab-old-"
_FORMAT = 1
#: The file inside every staging folder that says it is gyrolab's own, and whose (process and machine).
STAGING_MARK = ".gyrolab-staging.json"
_MARK_KIND = "gyrolab staging folder"


class OutputRefused(ValueError):
    """The output folder is refused, or the swap would lose a file; the one-line message says why and what to do."""


#: What the operating system's errors mean, in Ukrainian (the C library's own words are English).
_SYSTEM_ERRORS = {
    getattr(errno, code): words
    for code, words in {
        "ENOENT": "немає такого файлу чи теки",
        "EACCES": "немає дозволу",
        "EPERM": "операцію не дозволено",
        "EEXIST": "такий файл чи тека вже є",
        "ENOTDIR": "це не тека",
        "EISDIR": "це тека, а не файл",
        "ENOSPC": "на диску не залишилося місця",
        "EDQUOT": "вичерпано дискову квоту",
        "EROFS": "файлову систему відкрито лише для читання",
        "ENAMETOOLONG": "задовга назва файлу",
        "ENOTEMPTY": "тека не порожня",
        "EBUSY": "файл чи тека зайняті іншою програмою",
        "EMFILE": "відкрито забагато файлів",
        "ELOOP": "забагато символьних посилань поспіль",
        "EXDEV": "не можна перенести на іншу файлову систему",
        "EIO": "помилка введення-виведення",
        "EINVAL": "неприпустимий аргумент",
    }.items()
    if hasattr(errno, code)
}


def system_message(exc: OSError) -> str:
    """What an error of the operating system means, in Ukrainian; one without a message of its own is named by
    its code.

    >>> system_message(FileNotFoundError(2, "No such file or directory", "a.csv"))
    'немає такого файлу чи теки'
    >>> system_message(OSError(errno.EHOSTDOWN, "Host is down"))
    'помилка операційної системи (код EHOSTDOWN)'
    """
    if exc.errno in _SYSTEM_ERRORS:
        return _SYSTEM_ERRORS[exc.errno]
    if exc.errno is not None:
        return f"помилка операційної системи (код {errno.errorcode.get(exc.errno, exc.errno)})"
    return " ".join(str(exc).split())


# --------------------------------------------------------------------- the target


def replace_file(path: Path, data: bytes) -> None:
    """Write ``data`` as the file ``path`` at once: into a temporary file beside it, then swapped in, so that a reader
    (or a crash) sees the whole old file or the whole new one; the folder is made if it is missing.

    Raises
    ------
    OSError
        If the folder cannot be written (the temporary file is removed).

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "a" / "entry.json"
    >>> replace_file(target, b"{}"); replace_file(target, b"[1]")
    >>> target.read_bytes(), sorted(p.name for p in target.parent.iterdir())
    (b'[1]', ['entry.json'])
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, staging = tempfile.mkstemp(dir=path.parent, prefix=".new-", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(staging, path)
    except BaseException:
        Path(staging).unlink(missing_ok=True)
        raise


def _package_folder() -> Path:
    return Path(__file__).resolve().parents[1]


def project_root() -> Path | None:
    """The source checkout the package runs from (the folder holding ``pyproject.toml`` beside ``gyrolab/``), if any."""
    root = _package_folder().parent
    return root if (root / "pyproject.toml").is_file() else None


def protected_folders(extra=()) -> list[Path]:
    """The folders nothing is written into or over: the package, the checkout's :data:`PROJECT_FOLDERS`, ``extra``."""
    folders = [_package_folder()]
    root = project_root()
    if root is not None:
        folders += [root / name for name in PROJECT_FOLDERS if (root / name).is_dir()]
    folders += [Path(p).resolve() for p in extra]
    return list(dict.fromkeys(folders))


def _same(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.normcase(os.path.abspath(a)) == os.path.normcase(os.path.abspath(b))


def _is_or_inside(path: Path, folder: Path) -> bool:
    """Whether ``path`` is ``folder`` or lies inside it (by identity of the existing ancestors: symbolic links,
    letter case on a case-insensitive file system and bind mounts do not fool it)."""
    return any(_same(p, folder) for p in (path, *path.parents))


def check_target(target, protect=()) -> Path:
    """The target folder, resolved, or :class:`OutputRefused` (see the module docstring).

    Raises
    ------
    OutputRefused
        For an empty path, or a folder that is, contains or lies inside a protected folder.
    NotADirectoryError
        If the target is an existing file.
    """
    if target is None or not os.fspath(target).strip():
        raise OutputRefused("не вказано теки для запису: назвіть теку (наприклад, --out ЛА-31)")
    path = Path(os.fspath(target)).expanduser().resolve()
    root = project_root()
    if root is not None and path.exists() and _is_or_inside(root, path):
        how = "це тека проєкту" if _same(path, root) else "у ній лежить проєкт"
        raise OutputRefused(
            f"у теку {target} не записано нічого: {how} {root}; виберіть нову теку, наприклад {root / 'sheets'}"
        )
    for folder in protected_folders(protect):
        if _is_or_inside(path, folder):
            how = "це тека проєкту" if _same(path, folder) else "вона лежить у теці проєкту"
            raise OutputRefused(f"у теку {target} не записано нічого: {how} {folder}; виберіть теку поза нею")
        if path.exists() and _is_or_inside(folder, path):
            raise OutputRefused(
                f"у теку {target} не записано нічого: у ній лежить {folder}, тека проєкту; виберіть нову теку"
            )
    if path.exists() and not path.is_dir():
        raise NotADirectoryError(f"{target} вже існує, і це не тека, а файл: виберіть іншу назву")
    return path


# --------------------------------------------------------------------- the manifest


def _read_manifest(folder: Path) -> dict[str, dict] | None:
    """The files a manifest lists (relative POSIX path → size and SHA-256), or None without a manifest."""
    path = folder / MANIFEST
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        files = data["files"]
        if data.get("format") != _FORMAT or not isinstance(files, dict):
            raise ValueError("unknown format")
        for rel, meta in files.items():
            _check_relative(rel)
            if not (
                isinstance(meta, dict) and isinstance(meta.get("sha256"), str) and isinstance(meta.get("bytes"), int)
            ):
                raise ValueError(f"bad entry {rel!r}")
    except (ValueError, KeyError, TypeError, OSError):
        raise OutputRefused(
            f"перелік записаних файлів {path} пошкоджено, тож не видно, які файли записав gyrolab, а які — ви: "
            "виберіть нову теку"
        ) from None
    return files


def _manifest_what(folder: Path) -> str:
    """Which command wrote the output folder (its manifest's ``what``),
    read after :func:`_read_manifest` accepted it."""
    what = json.loads((folder / MANIFEST).read_text(encoding="utf-8")).get("what")
    if not isinstance(what, str):
        raise OutputRefused(
            f"з переліку {folder / MANIFEST} не видно, яка команда записала цю теку: виберіть нову теку"
        )
    return what


def _check_relative(rel: str) -> str:
    """``rel`` if it names a file inside the folder: POSIX parts, none empty, ``.`` or ``..``, not ours."""
    parts = rel.split("/") if isinstance(rel, str) else []
    if (
        not parts
        or rel.startswith("/")
        or "\\" in rel
        or ":" in parts[0]
        or any(p in ("", ".", "..") for p in parts)
        or rel == MANIFEST
        or parts[0].startswith((_STAGING, _BACKUP))
    ):
        raise ValueError(f"not a file name inside the folder: {rel!r}")
    return rel


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _enclosing_output(path: Path) -> Path | None:
    """The nearest folder above ``path`` that carries a manifest (``path`` is then a part of that output)."""
    return next((p for p in path.parents if (p / MANIFEST).is_file()), None)


# --------------------------------------------------------------------- writing


class _Writer:
    """A file being written into the staging folder: text encoded as asked, bytes counted and hashed."""

    def __init__(self, path: str, encoding: str, done):
        self._file = open(path, "xb")
        self._encoder = codecs.getincrementalencoder(encoding)()
        self._hash = hashlib.sha256()
        self._bytes = 0
        self._done = done

    def write(self, text: str) -> None:
        self.put(self._encoder.encode(text))

    def put(self, data: bytes) -> None:
        """Write bytes as they are (what a binary file holds)."""
        self._hash.update(data)
        self._bytes += len(data)
        self._file.write(data)

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        try:
            if kind is None:
                self.put(self._encoder.encode("", final=True))
        finally:
            self._file.close()
        if kind is None:
            self._done({"bytes": self._bytes, "sha256": self._hash.hexdigest()})


class OutputFolder:
    """The files of one run, written into a staging folder and swapped into the target by :meth:`commit`.

    Use :func:`output_folder`, which commits on success and discards on any error.
    """

    def __init__(self, target, *, overwrite: bool = False, protect=(), what: str = "gyrolab"):
        self.target = check_target(target, protect)
        self.what = what
        self._old = self._previous(target, overwrite)
        self._files: dict[str, dict] = {}
        self._dirs: set[str] = set()
        self._made_parents: list[Path] = []
        beside = f".{self.target.name}{_STAGING}"
        remove_leftovers(self.target.parent, beside)
        if self._old is None:
            self._made_parents = [p for p in reversed(self.target.parents) if not p.exists()]
            where, prefix = self.target.parent, beside
        else:
            remove_leftovers(self.target, _STAGING)
            where, prefix = self.target, _STAGING
        try:
            where.mkdir(parents=True, exist_ok=True)
            self.staging = self._new_folder(where, prefix)
            _mark(self.staging)
        except BaseException:
            if hasattr(self, "staging"):
                shutil.rmtree(self.staging, ignore_errors=True)
            self._remove_made_parents()
            raise

    def _previous(self, target, overwrite: bool) -> dict[str, dict] | None:
        """None for a new target, {} for an empty folder, else the files its manifest lists."""
        if not self.target.exists():
            return None
        files = _read_manifest(self.target)
        with os.scandir(self.target) as entries:
            empty = not any(entries)
        if files is None and not empty:
            outer = _enclosing_output(self.target)
            hint = (
                f"вона — частина теки {outer}, яку записав gyrolab; виберіть нову теку"
                if outer
                else "виберіть нову теку або спорожніть цю"
            )
            raise OutputRefused(
                f"у теці {target} є файли, яких не записував gyrolab (у ній немає переліку {MANIFEST}): {hint}"
            )
        if files is not None and (made_by := _manifest_what(self.target)) != self.what:
            raise OutputRefused(
                f"теку {target} записала команда {made_by}, а не {self.what}; --overwrite замінює лише записане "
                "тією самою командою: виберіть нову теку"
            )
        if not overwrite:
            raise FileExistsError(
                f"тека {target} вже існує: виберіть іншу або дозвольте замінити записане в ній (--overwrite)"
            )
        files = files or {}
        self._check_unchanged(files, deep=False)
        return files

    @staticmethod
    def _new_folder(where: Path, prefix: str) -> Path:
        for _ in range(100):
            path = where / f"{prefix}{secrets.token_hex(4)}"
            try:
                path.mkdir()
                return path
            except FileExistsError:
                continue
        raise FileExistsError(f"не вдалося створити тимчасову теку в {where}")

    # ------------------------------------------------------------ writing

    def open(self, rel: str, encoding: str = "utf-8") -> _Writer:
        """A new file ``rel`` (a POSIX path inside the target) to write text into; use it in a ``with`` block."""
        _check_relative(rel)
        if rel in self._files:
            raise ValueError(f"{rel} is written twice")
        self._files[rel] = {}
        path = os.path.join(self.staging, rel)
        parent = os.path.dirname(path)
        if parent not in self._dirs:
            os.makedirs(parent, exist_ok=True)
            self._dirs.add(parent)
        return _Writer(path, encoding, lambda meta: self._files.__setitem__(rel, meta))

    def write(self, rel: str, text, encoding: str = "utf-8") -> Path:
        """Write ``text`` (a string, or an iterable of strings written one after another) into ``rel``."""
        if isinstance(text, str):  # one piece: encoded at once (``assign`` writes 40 000 of them for 10 000)
            return self.write_bytes(rel, text.encode(encoding))
        with self.open(rel, encoding) as f:
            for piece in text:
                f.write(piece)
        return self.target / rel

    def write_bytes(self, rel: str, data: bytes) -> Path:
        """Write the bytes ``data`` (a PDF, an image) into ``rel``."""
        if not isinstance(data, (bytes, bytearray)):
            raise TypeError(f"write_bytes takes bytes, got {type(data).__name__}")
        with self.open(rel) as f:
            f.put(data)
        return self.target / rel

    @property
    def written(self) -> list[Path]:
        """The files of this run, where they are once committed."""
        return [self.target / rel for rel in self._files]

    # ------------------------------------------------------------ checks

    def _check_unchanged(self, files: dict[str, dict], deep: bool) -> None:
        """Every listed file still there is the one gyrolab wrote (by size; with ``deep``, by SHA-256 too), a plain
        file in a folder of the target (not reached through a symbolic link)."""
        top = os.path.join(os.path.realpath(self.target), "")
        inside: dict[str, bool] = {}
        for rel, meta in files.items():
            path = os.path.join(self.target, rel)
            try:
                st = os.lstat(path)
            except (FileNotFoundError, NotADirectoryError):
                continue
            parent = os.path.dirname(path)
            if parent not in inside:
                inside[parent] = os.path.join(os.path.realpath(parent), "").startswith(top)
            if not stat.S_ISREG(st.st_mode) or not inside[parent]:
                raise OutputRefused(
                    f"{path} — вже не той файл, який записав gyrolab: перенесіть його деінде й запустіть команду знову"
                )
            if st.st_size != meta["bytes"] or (deep and _sha256(path) != meta["sha256"]):
                raise OutputRefused(
                    f"файл {path} змінено після того, як його записав gyrolab: щоб зберегти зміни, перенесіть його "
                    "деінде (або вилучіть) і запустіть команду знову"
                )

    def _check_room(self, old: dict[str, dict]) -> None:
        """No new file (or its folder) would replace anything the old manifest does not list."""
        folders_seen: set[str] = set()
        for rel in self._files:
            parts = PurePosixPath(rel).parts
            for k in range(1, len(parts) + 1):
                sub = "/".join(parts[:k])
                if sub in folders_seen:
                    continue
                path = self.target / sub
                if not os.path.lexists(path) or sub in old:
                    continue
                if k < len(parts) and path.is_dir() and not path.is_symlink():
                    folders_seen.add(sub)
                    continue
                raise OutputRefused(
                    f"{path} заважає: цього файлу gyrolab не записував; перенесіть його деінде й запустіть "
                    "команду знову"
                )

    # ------------------------------------------------------------ the swap

    def commit(self) -> None:
        """Swap the staging folder in (see the module docstring); on any failure the target is as it was (the files
        are :attr:`written`)."""
        if any(not meta for meta in self._files.values()):
            raise RuntimeError("a file is still being written")
        manifest = {
            "written_by": "gyrolab",
            "format": _FORMAT,
            "what": self.what,
            "note": "The files gyrolab wrote here. --overwrite replaces only these, only if unchanged, and keeps "
            "every other file.",
            "files": self._files,
        }
        try:
            (self.staging / MANIFEST).write_text(dumps_indented(manifest) + "\n", encoding="utf-8")
            if self._old is None:
                os.unlink(self.staging / STAGING_MARK)  # the target is the staging folder renamed: no mark in it
                os.rename(self.staging, self.target)
            else:
                self._swap(self._old)
        except BaseException:
            self.discard()
            raise

    def _swap(self, old: dict[str, dict]) -> None:
        self._check_unchanged(old, deep=True)
        self._check_room(old)
        target, staging = str(self.target), str(self.staging)
        backup = str(self._new_folder(self.target, _BACKUP))
        present = [rel for rel in old if os.path.lexists(os.path.join(target, rel))]
        if os.path.exists(os.path.join(target, MANIFEST)):
            present.append(MANIFEST)
        moves: list[tuple[str, str]] = []
        made: list[str] = []
        known: set[str] = set()

        def move(src: str, dst: str) -> None:
            parent = os.path.dirname(dst)
            if parent not in known:
                missing, p = [], parent
                while not os.path.exists(p):
                    missing.append(p)
                    p = os.path.dirname(p)
                os.makedirs(parent, exist_ok=True)
                made.extend(reversed(missing))
                known.add(parent)
            os.replace(src, dst)
            moves.append((src, dst))

        try:
            for rel in present:
                move(os.path.join(target, rel), os.path.join(backup, rel))
            for rel in [*self._files, MANIFEST]:
                move(os.path.join(staging, rel), os.path.join(target, rel))
        except BaseException as exc:
            failed = []
            for src, dst in reversed(moves):
                try:
                    os.replace(dst, src)
                except OSError:
                    failed.append(src)
            for d in reversed(made):
                if not d.startswith(backup):
                    _rmdir_quietly(d)
            if failed:
                reason = system_message(exc) if isinstance(exc, OSError) else " ".join(str(exc).split())
                raise OSError(
                    f"не вдалося замінити файли в {target} ({reason}), і зробленого не вдалося повністю скасувати: "
                    f"попередні файли — в {backup}"
                ) from exc
            shutil.rmtree(backup, ignore_errors=True)
            raise
        emptied = set()  # the folders of the old files (and theirs): removed if nothing is left in them
        for rel in old:
            d = os.path.dirname(rel)
            while d:
                emptied.add(os.path.join(target, d))
                d = os.path.dirname(d)
        for d in sorted(emptied, key=len, reverse=True):
            _rmdir_quietly(d)
        shutil.rmtree(backup, ignore_errors=True)
        shutil.rmtree(staging, ignore_errors=True)

    def discard(self) -> None:
        """Remove the staging folder (and any parent folder this run created); the target is untouched."""
        shutil.rmtree(self.staging, ignore_errors=True)
        self._remove_made_parents()

    def _remove_made_parents(self) -> None:
        for p in reversed(self._made_parents):
            _rmdir_quietly(p)


def _rmdir_quietly(path) -> None:
    try:
        os.rmdir(path)
    except OSError:
        pass


def _mark(staging: Path) -> None:
    """Write :data:`STAGING_MARK` into a new staging folder: gyrolab's own, of this process on this machine."""
    mark = {"kind": _MARK_KIND, "pid": os.getpid(), "host": socket.gethostname()}
    with open(staging / STAGING_MARK, "x", encoding="utf-8") as f:
        json.dump(mark, f)


def _gone(pid: int) -> bool:
    """Whether no process ``pid`` runs on this machine (one of another user still runs: it is not gone)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except (PermissionError, OverflowError, OSError):
        return False
    return False


def _leftover(folder: Path) -> bool:
    """Whether ``folder`` is a staging folder of a gyrolab run that is over: a real folder (not a symbolic link)
    holding a valid :data:`STAGING_MARK` of a process of this machine that is gone."""
    try:
        if not stat.S_ISDIR(os.lstat(folder).st_mode):
            return False
        path = folder / STAGING_MARK
        if not stat.S_ISREG(os.lstat(path).st_mode) or os.lstat(path).st_size > 4096:
            return False
        mark = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    if not isinstance(mark, dict) or mark.get("kind") != _MARK_KIND or mark.get("host") != socket.gethostname():
        return False
    pid = mark.get("pid")
    if isinstance(pid, bool) or not isinstance(pid, int) or pid <= 0 or pid == os.getpid():
        return False
    return _gone(pid)


def remove_leftovers(where, prefix: str) -> list[Path]:
    """Remove the staging folders named ``prefix…`` in ``where`` that a killed run of gyrolab left (see the module
    docstring); returns those removed.  Nothing else is touched, and an error removing one is ignored (the next run
    tries again).

    Examples
    --------
    >>> import tempfile
    >>> where = Path(tempfile.mkdtemp())
    >>> (where / ".gyrolab-new-mine").mkdir()  # named like one, but not gyrolab's: it stays
    >>> remove_leftovers(where, ".gyrolab-new-"), [p.name for p in where.iterdir()]
    ([], ['.gyrolab-new-mine'])
    """
    removed = []
    try:
        entries = [Path(e.path) for e in os.scandir(where) if e.name.startswith(prefix)]
    except OSError:  # no such folder yet, or not readable: nothing of ours to remove
        return removed
    for folder in entries:
        if _leftover(folder):
            shutil.rmtree(folder, ignore_errors=True)
            removed.append(folder)
    return removed


@contextmanager
def output_folder(target, *, overwrite: bool = False, protect=(), what: str = "gyrolab"):
    """An :class:`OutputFolder` for ``target``: committed when the block ends, discarded if it raises.

    Parameters
    ----------
    target : str or Path
        The output folder.
    overwrite : bool
        Allow replacing an earlier output of gyrolab (one with a manifest) or an empty folder.
    protect : iterable of Path
        More folders to refuse, besides :func:`protected_folders` (e.g. the notebooks' source).
    what : str
        Named in the manifest (``"assign"``).

    Raises
    ------
    OutputRefused, FileExistsError, NotADirectoryError
        Before anything is written: see :func:`check_target`; an existing folder without ``overwrite``;
        an existing folder gyrolab did not write.  At the end: a listed file changed since, or a file in the way.
    """
    folder = OutputFolder(target, overwrite=overwrite, protect=protect, what=what)
    try:
        yield folder
    except BaseException:
        folder.discard()
        raise
    folder.commit()
