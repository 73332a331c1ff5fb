"""The submissions folder walked as data: hidden files and folders skipped unread, links never followed, only
regular files within the size limit read.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from gyrolab.core.folders import system_message
from gyrolab.core.notation.locale import grouped
from gyrolab.teach.formats.practical import MAX_NOTEBOOK_BYTES
from gyrolab.teach.grading.model import Problems
from gyrolab.teach.grading.text import shown

__all__ = ["submitted_files", "regular_size"]


def submitted_files(folder: Path, problems: Problems):
    """(path, shown name) of every file under ``folder``, hidden files and folders left out, in path order; a folder
    that cannot be listed, or a link to a folder (not followed), is a problem."""
    found = []

    def unlisted(exc: OSError) -> None:
        where = shown(os.path.relpath(exc.filename, folder), 200) if exc.filename else "."
        problems.add(where, f"теку не прочитано ({system_message(exc)}) — пропущено")

    for top, dirs, names in os.walk(folder, onerror=unlisted):
        for d in dirs:
            if not d.startswith(".") and os.path.islink(os.path.join(top, d)):
                problems.add(
                    shown(os.path.relpath(os.path.join(top, d), folder), 200), "посилання на теку — не прочитано"
                )
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not os.path.islink(os.path.join(top, d)))
        for name in names:
            if not name.startswith("."):
                path = Path(top, name)
                found.append((path, shown(os.path.relpath(path, folder), 200)))
    return sorted(found, key=lambda item: item[1])


def regular_size(path: Path, source: str, problems: Problems) -> int | None:
    """The size of a regular file within the limit, else None (and the problem reported)."""
    try:
        st = os.lstat(path)  # a link is not followed: it could point anywhere on the teacher's machine
    except OSError as exc:
        problems.add(source, f"файл не прочитано ({system_message(exc)}) — не оцінено")
        return None
    if stat.S_ISLNK(st.st_mode):
        problems.add(source, "символьне посилання, а не зданий файл — не прочитано")
        return None
    if not stat.S_ISREG(st.st_mode):
        problems.add(source, "не звичайний файл (пристрій чи канал) — пропущено")
        return None
    if st.st_size > MAX_NOTEBOOK_BYTES:
        problems.add(
            source,
            f"файл завеликий ({grouped(str(st.st_size))}\u00a0Б; читається щонайбільше "
            f"{grouped(str(MAX_NOTEBOOK_BYTES))}\u00a0Б) — не оцінено",
        )
        return None
    return st.st_size
