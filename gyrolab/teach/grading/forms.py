"""The teacher's answer forms (CSV, contract §4) parsed: the usable rows, and a problem for every other one."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from gyrolab.core.folders import system_message
from gyrolab.present.captions import variant_label
from gyrolab.teach.formats.group import ID_HEADERS, NAME_HEADERS
from gyrolab.teach.formats.practical import MAX_TYPED
from gyrolab.teach.grading.files import regular_size
from gyrolab.teach.grading.model import Problems
from gyrolab.teach.grading.text import shown
from gyrolab.teach.typed.key import AnswerKey, norm

__all__ = ["read_form"]

_FORM_COLUMNS = {
    "task": ("task", "задача"),
    "quantity": ("quantity", "величина"),
    "answer": ("answer", "відповідь"),
    "variant": ("variant", "варіант"),
    "id": ID_HEADERS,
    "name": NAME_HEADERS,
}


def read_form(
    path: Path, source: str, record: dict, key: AnswerKey, problems: Problems
) -> list[tuple[int, str, str, str, str]]:
    """The answers of an answer form: (student number, task, answer name, typed, source) per usable row."""
    if regular_size(path, source, problems) is None:
        return []
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        problems.add(source, f"файл не прочитано ({system_message(exc)}) — не оцінено")
        return []
    except UnicodeDecodeError:
        problems.add(source, "CSV не в кодуванні UTF-8 — не прочитано (збережіть як «CSV UTF-8»)")
        return []
    header_line = next((line for line in text.splitlines() if line.strip()), "")
    delimiter = ";" if header_line.count(";") > header_line.count(",") else ","
    try:
        rows = list(csv.reader(io.StringIO(text, newline=""), delimiter=delimiter, strict=True))
    except csv.Error:
        problems.add(source, "не CSV (рядки не розбираються на комірки) — не прочитано")
        return []
    rows = [(n, row) for n, row in enumerate(rows, start=1) if any(cell.strip() for cell in row)]
    if not rows:
        problems.add(source, "порожній CSV — пропущено")
        return []
    header = [cell.strip().lower() for cell in rows[0][1]]
    column = {
        what: next((i for i, h in enumerate(header) if h in names), None) for what, names in _FORM_COLUMNS.items()
    }
    if None in (column["task"], column["quantity"], column["answer"]) or (
        column["id"] is None and column["name"] is None
    ):
        problems.add(
            source,
            "у CSV немає стовпців ПІБ або ID, задача, величина й відповідь, тож це не форма відповідей — пропущено",
        )
        return []
    by_id = {norm(s["id"]): s for s in record["students"] if s["id"]}
    by_name = {norm(s["name"]): s for s in record["students"] if s["name"]}
    found = []
    for n, row in rows[1:]:
        where = f"рядок {n}"
        if len(row) > len(header):  # «0,082 ″» unquoted in a comma-separated form: the value split in two
            problems.add(
                source,
                f"{where}: комірок більше ({len(row)}), ніж стовпців у заголовку ({len(header)}) — "
                "мабуть, десяткова кома у файлі з роздільником «,»: візьміть відповідь у лапки або "
                "збережіть форму з роздільником «;»; не оцінено",
            )
            continue
        cell = {what: (row[i].strip() if i is not None and i < len(row) else "") for what, i in column.items()}
        student = by_id.get(norm(cell["id"])) if cell["id"] else by_name.get(norm(cell["name"]))
        if student is None:
            problems.add(source, f"{where}: невідомий студент «{shown(cell['id'] or cell['name'], 60)}» — пропущено")
            continue
        task, typed = cell["task"], cell["answer"]
        if task not in student["variants"]:
            problems.add(source, f"{where}: задачі «{shown(task, 20)}» у завданні немає — пропущено")
            continue
        variant = student["variants"][task]
        if (
            cell["variant"] and _variant_named(task, cell["variant"], key) != variant
        ):  # by its id or its label: «Нептун»
            problems.add(
                source,
                f"{where}: варіант «{shown(cell['variant'], 20)}» задачі {task}, а студентові задано "
                f"«{variant_label(key.task(task), variant)}» — не оцінено",
            )
            continue
        answer = key.find(task, variant, cell["quantity"])
        if answer is None:
            problems.add(source, f"{where}: у задачі {task} немає величини «{shown(cell['quantity'], 40)}» — пропущено")
        elif len(typed) > MAX_TYPED:
            problems.add(source, f"{where}: відповідь довша за {MAX_TYPED} символів — не оцінено")
        elif typed:
            found.append((student["number"], task, answer.name, typed, f"{source}, {where}"))
    return found


def _variant_named(task: str, text: str, key: AnswerKey | None = None) -> str | None:
    """The variant of ``task`` that ``text`` names, by its id or its label (``neptune``, «Нептун»; «ф7», a fresh
    variant of ``key``'s assignment), or None."""
    try:
        return (key or AnswerKey()).task(task).check_variant(text)
    except (KeyError, ValueError):
        return None
