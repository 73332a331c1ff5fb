"""The practical's shared formats: the assignment record, a personal notebook's identity, the recorded answers.

``assign`` writes the teacher's record of an assignment (``для_викладача/assignment.json``) and each student's
own notebooks, whose metadata say whose they are; a personal notebook's self-check records what the student
typed in a cell output that saving keeps in the ``.ipynb``; ``grade`` reads both back.  This module holds the
formats and their readers — and reads submissions as data only: JSON with a size limit, every field checked,
nothing executed or unpickled.

* The assignment record: ``{"format": 1, "id": …, "digest": …, "seed": 7, "tasks": ["1.1", …], "students":
  [{"number": 1, "id": "KV-01", "name": "…", "variants": {"1.1": "earth", …}}, …]}`` and, optionally, ``"group":
  "ЛА-31"`` (the group file's name; older records have none); ``id`` names the assignment (a digest of its seed and
  tasks), ``digest`` is one of the whole record; ``"hints": false`` where the teacher switched the slips' hints off
  (``assign --no-hints``: the self-check and the feedback say the verdict only; absent means on); ``"fresh": {"2.12":
  {"ф7": {"base": "3", "data": {"J": {"value": 0.0004, "unit": "newton * meter * second ** 2", "shown": "kg*m^2",
  "digits": 1}, …}}, …}, …}`` for ``assign --fresh-variants`` (each student's own variant «фk» of a task with numeric
  data: the book variant it is built on and the data that replace the base's; ``grade`` solves it from here, never
  from a notebook), which also makes the ``id`` another than the book variants' with the same seed.
* A personal notebook's metadata (``nb.metadata["gyrolab"]``): ``{"format": 1, "kind": "personal",
  "assignment": <id>, "student": {"number": …, "id": …, "name": …}, "chapter": 2, "tasks": {"2.12": "3"}}``, and
  ``"mode": "test"`` for a test (:data:`MODES`; an assignment record of a test has ``"mode": "test"`` too, and its
  ``id`` depends on it, so a practice notebook is never one of a test).
* A test's answer cell (any cell type; a markdown cell as ``assign --mode test`` writes it): its metadata
  ``{"gyrolab": {"role": "answer", "task": "2.12", "variant": "3", "answer": "f", "prompt": "**…:**"}}`` and its
  source the prompt followed by what the student wrote in place of «…».  :func:`answer_records` reads these cells of a
  test's notebook as text, never executed, into the records a self-check writes (without a status: nothing was
  checked); a self-check record pasted into a test's notebook is not read.
* A recorded answer: a display output whose data holds :data:`ANSWERS_MIME` → ``{"format": 1, "task": "2.12",
  "variant": "3", "answers": {"f": {"typed": "833 Гц", "status": "right", "attempts": 3}, …}}``; ``attempts`` (how
  many different answers the self-check judged for that quantity, :data:`MAX_ATTEMPTS` at most) is optional: records
  written before it existed have none.

Examples
--------
>>> record = {"format": 1, "seed": 7, "tasks": ["1.3"], "students": [{"number": 1, "id": "KV-01", "name": "Коваль Анна",
...           "variants": {"1.3": "solid_ball"}}]}
>>> record = seal(record)
>>> len(record["id"]), check_assignment(record) is record
(16, True)
>>> nb = {
...     "metadata": {
...         "gyrolab": {
...             "format": 1,
...             "kind": "personal",
...             "assignment": record["id"],
...             "chapter": 1,
...             "student": {"number": 1, "id": "KV-01", "name": "Коваль Анна"},
...             "tasks": {"1.3": "solid_ball"},
...         }
...     },
...     "cells": [
...         {
...             "cell_type": "code",
...             "outputs": [
...                 {
...                     "output_type": "display_data",
...                     "data": {
...                         ANSWERS_MIME: {
...                             "format": 1,
...                             "task": "1.3",
...                             "variant": "solid_ball",
...                             "answers": {"T": {"typed": "0,07 Дж", "status": "right"}},
...                         }
...                     },
...                 }
...             ],
...         }
...     ],
... }
>>> notebook_identity(nb)["student"]["id"]
'KV-01'
>>> [(r["task"], sorted(r["answers"])) for r in answer_records(nb)[0]]
[('1.3', ['T'])]
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import sys
from importlib import resources
from pathlib import Path

# jsonschema imports rfc3987_syntax whenever it is installed (JupyterLab's jupyter-events installs it), for a string
# format («iri») that gyrolab's schema never checks, and that module builds a Lark grammar as it is imported: 1,3 of
# the 2,7 s that importing the command line took (python -X importtime), in every gyrolab command and every grading.
# It is kept out while jsonschema loads (None in sys.modules makes its import fail, which jsonschema expects), and
# left importable for anything else.
_FORMAT_GRAMMAR = "rfc3987_syntax"
_KEPT_OUT = _FORMAT_GRAMMAR not in sys.modules
if _KEPT_OUT:
    sys.modules[_FORMAT_GRAMMAR] = None
try:
    import jsonschema
finally:
    if _KEPT_OUT:
        del sys.modules[_FORMAT_GRAMMAR]

from gyrolab.core.notation.locale import grouped  # noqa: E402  (after jsonschema, above)

__all__ = [
    "FORMAT",
    "MODES",
    "ANSWER_PLACEHOLDER",
    "ASSIGNMENT_FILE",
    "ANSWERS_MIME",
    "NOTEBOOK_KEY",
    "MAX_NOTEBOOK_BYTES",
    "MAX_TYPED",
    "MAX_ATTEMPTS",
    "SubmissionError",
    "assignment_id",
    "seal",
    "check_assignment",
    "check_fresh_variant",
    "read_assignment",
    "notebook_identity",
    "notebook_mode",
    "answer_records",
    "answer_cell_records",
    "written_answer",
    "is_attempts",
    "read_notebook_json",
    "parse_notebook_json",
]

#: The version of every format here; a reader refuses any other.
FORMAT = 1
#: How an assignment is handed out: with the self-check (``practice``, the default) or as a test (``test``: answer
#: cells read by ``grade``, no self-check, nothing of gyrolab in the notebook).
MODES = ("practice", "test")
#: What an answer cell of a test holds where nothing was written yet.
ANSWER_PLACEHOLDER = "…"
#: The teacher's record of an assignment, in ``OUT/для_викладача/``.
ASSIGNMENT_FILE = "assignment.json"
#: The MIME type of the output in which a personal self-check records the typed answers.
ANSWERS_MIME = "application/vnd.gyrolab.answers+json"
#: The key of gyrolab's metadata in a notebook.
NOTEBOOK_KEY = "gyrolab"
#: A submitted notebook larger than this is refused unread (a personal notebook with its outputs is ~100 KB).
MAX_NOTEBOOK_BYTES = 20_000_000
#: What a recorded answer may hold: longer text is no answer a student typed into the self-check (its limit is 2000).
MAX_TYPED = 4000
#: The most checks a recorded answer may count (a student pressing for a term would not reach it).
MAX_ATTEMPTS = 1_000_000

_TASK_ID = re.compile(r"[1-9][0-9]?\.[1-9][0-9]?")
_SHORT = 200


class SubmissionError(ValueError):
    """A submitted file (or the assignment record) cannot be read as what it claims; the message, in Ukrainian
    (a student or a teacher reads it), says why and names the value and what is allowed."""


def _kind(value) -> str:
    return {
        str: "текст",
        int: "число",
        float: "число",
        list: "список",
        dict: "об’єкт",
        bool: "логічне значення",
        type(None): "порожнє значення",
    }.get(type(value), type(value).__name__)


def _digest_of(data: dict) -> str:
    canonical = json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False).encode()
    return hashlib.sha256(canonical).hexdigest()[:16]


def assignment_id(record: dict) -> str:
    """Which assignment this is: 16 hex digits of the SHA-256 of its format, seed and tasks (canonical JSON).

    The students are left out, so that a student added to the end of the list later (``assign --overwrite``
    with the longer list: the others keep their variants) leaves the notebooks already handed out valid; grade
    still matches each notebook to a student of the record by number, ID and name, and checks the variants.
    """
    fields = {k: record.get(k) for k in ("format", "seed", "tasks")}
    if record.get("mode", "practice") != "practice":  # a test is another assignment than practice with its seed
        fields["mode"] = record["mode"]
    if "fresh" in record:  # fresh variants: another assignment than the book's variants with the same seed
        fields["fresh"] = True
    return _digest_of(fields)


def record_digest(record: dict) -> str:
    """16 hex digits of the SHA-256 of the whole record but its ``id`` and ``digest``: an edited record shows."""
    return _digest_of({k: v for k, v in record.items() if k not in ("id", "digest")})


def seal(record: dict) -> dict:
    """``record`` with its ``id`` (:func:`assignment_id`) and ``digest`` (:func:`record_digest`) set."""
    record["id"] = assignment_id(record)
    record["digest"] = record_digest(record)
    return record


def _line_reason(value, what: str, limit: int) -> str:
    return f"{what}: має бути один рядок тексту до {limit} символів, а не {_kind(value)} {str(value)[:40]!r}"


def _text(value, what: str, limit: int = _SHORT) -> str:
    if not isinstance(value, str) or len(value) > limit or "\n" in value or "\r" in value:
        raise SubmissionError(_line_reason(value, what, limit))
    return value


def _variants(value, what: str) -> dict:
    if not isinstance(value, dict) or len(value) > 100:
        raise SubmissionError(
            f"{what}: має бути відповідність «номер задачі → варіант» (до 100 задач), а не {_kind(value)}"
        )
    for task, variant in value.items():
        if not isinstance(task, str) or not _TASK_ID.fullmatch(task):
            raise SubmissionError(f"{what}: «{str(task)[:40]}» не номер задачі (номер — як 2.12)")
        _text(variant, f"{what}: варіант задачі {task}", 60)
    return value


#: A fresh variant's id in a record: «ф» and the student's number (:mod:`gyrolab.teach.typed.fresh`).
_FRESH_ID = re.compile(r"ф[1-9][0-9]{0,5}")
#: A datum's symbol and a pint unit's name, as a fresh variant's data hold them.
_SYMBOL = re.compile(r"[A-Za-z_][A-Za-z0-9_^']{0,39}")
_UNIT = re.compile(r"[A-Za-z0-9_ */^().\-]{0,80}")


def _fresh_datum(value, what: str) -> None:
    if not isinstance(value, dict) or set(value) != {"value", "unit", "shown", "digits"}:
        raise SubmissionError(f"{what}: має бути об’єкт з полями value, unit, shown і digits, а не {_kind(value)}")
    number = value["value"]
    if isinstance(number, bool) or not isinstance(number, (int, float)) or not math.isfinite(number):
        raise SubmissionError(f"{what}: значення має бути скінченним числом, а не {_kind(number)} {str(number)[:40]!r}")
    for field in ("unit", "shown"):
        if not isinstance(value[field], str) or not _UNIT.fullmatch(value[field]):
            raise SubmissionError(f"{what}: одиниця «{str(value[field])[:40]}» не назва одиниці")
    digits = value["digits"]
    if isinstance(digits, bool) or not isinstance(digits, int) or not 1 <= digits <= 15:
        raise SubmissionError(f"{what}: кількість цифр має бути цілим числом від 1 до 15, а не {str(digits)[:20]!r}")


def check_fresh_variant(task: str, variant, entry) -> dict:
    """``entry`` if it describes the fresh variant ``variant`` of ``task`` as a record keeps it (``{"base": …,
    "data": {symbol: {"value": …, "unit": …, "shown": …, "digits": …}}}``); else a :class:`SubmissionError` naming the
    field.  The self-check checks the entry its cell carries the same way.

    >>> datum = {"value": "1", "unit": "kg", "shown": "kg", "digits": 1}
    >>> check_fresh_variant("2.12", "ф7", {"base": "3", "data": {"J": datum}})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    gyrolab.teach.formats.practical.SubmissionError: власний варіант «ф7» задачі 2.12, величина J: значення має ...
    """
    what = f"власний варіант «{str(variant)[:20]}» задачі {task}"
    if not isinstance(variant, str) or not _FRESH_ID.fullmatch(variant):
        raise SubmissionError(f"{what}: його назва має бути «ф» і номер студента, як «ф7»")
    if not isinstance(entry, dict) or set(entry) != {"base", "data"}:
        raise SubmissionError(f"{what}: має бути об’єкт з полями base (варіант практикуму) і data (дані)")
    _text(entry["base"], f"{what}: варіант практикуму, на якому його складено", 60)
    data = entry["data"]
    if not isinstance(data, dict) or not data or len(data) > 40:
        raise SubmissionError(f"{what}: дані мають бути відповідністю «величина → значення» (до 40 величин)")
    for symbol, value in data.items():
        if not isinstance(symbol, str) or not _SYMBOL.fullmatch(symbol):
            raise SubmissionError(f"{what}: «{str(symbol)[:40]}» не позначення величини")
        _fresh_datum(value, f"{what}, величина {symbol}")
    return entry


def _check_fresh(record: dict) -> None:
    """The fresh variants of a record (``"fresh"``): each one that a student has is described, and only those."""
    fresh = record.get("fresh", {})
    if not isinstance(fresh, dict) or not set(fresh) <= set(record["tasks"]):
        raise SubmissionError(
            "власні варіанти в записі завдання мають бути відповідністю «номер задачі → варіанти» "
            "лише для задач завдання"
        )
    for task, variants in fresh.items():
        if not isinstance(variants, dict) or not variants:
            raise SubmissionError(f"власні варіанти задачі {task} у записі завдання пошкоджено")
        for variant, entry in variants.items():
            check_fresh_variant(task, variant, entry)
    for s in record["students"]:
        for task, variant in s["variants"].items():
            if _FRESH_ID.fullmatch(variant) and variant not in fresh.get(task, {}):
                raise SubmissionError(
                    f"студентові №{s['number']} дано власний варіант «{variant}» задачі {task}, а в записі завдання "
                    "немає його даних"
                )


def check_assignment(record) -> dict:
    """``record`` if it is a valid assignment record (format, tasks, students, and an ``id`` that is its digest).

    Raises
    ------
    SubmissionError
        Naming the first field that is wrong.
    """
    if not isinstance(record, dict) or record.get("format") != FORMAT:
        raise SubmissionError(f"це не запис завдання формату {FORMAT} (його пише python -m gyrolab assign)")
    tasks = record.get("tasks")
    if not isinstance(tasks, list) or not tasks or not all(isinstance(t, str) and _TASK_ID.fullmatch(t) for t in tasks):
        raise SubmissionError("у записі завдання немає переліку номерів задач (або він порожній чи пошкоджений)")
    students = record.get("students")
    if not isinstance(students, list) or not students:
        raise SubmissionError("у записі завдання немає студентів")
    for k, s in enumerate(students, start=1):
        if not isinstance(s, dict) or s.get("number") != k:
            raise SubmissionError(f"студента №{k} у записі завдання пошкоджено (номери мають іти 1, 2, …)")
        _text(s.get("id"), f"ID студента №{k}")
        _text(s.get("name"), f"ім’я студента №{k}")
        if set(_variants(s.get("variants"), f"варіанти студента №{k}")) != set(tasks):
            raise SubmissionError(f"варіанти студента №{k} не відповідають саме задачам {', '.join(tasks)}")
    if "group" in record:  # the group's name, since December 2026: older records have none
        _text(record["group"], "назва групи")
    if "hints" in record and not isinstance(record["hints"], bool):
        raise SubmissionError(
            f"підказки в записі завдання мають бути true або false, а не {_kind(record['hints'])} "
            f"{str(record['hints'])[:40]!r}"
        )
    if "mode" in record and record["mode"] not in MODES:
        raise SubmissionError(f"режим завдання «{str(record['mode'])[:40]}» невідомий: має бути practice або test")
    _check_fresh(record)
    if record.get("id") != assignment_id(record) or record.get("digest") != record_digest(record):
        raise SubmissionError("запис завдання змінено після того, як його записав assign (не збігається його дайджест)")
    return record


def read_assignment(path) -> dict:
    """The assignment record at ``path`` (the file, or the ``assign`` output folder holding
    ``для_викладача/assignment.json``)."""
    path = Path(path)
    if path.is_dir():
        candidates = [path / "для_викладача" / ASSIGNMENT_FILE, path / ASSIGNMENT_FILE]
        path = next((p for p in candidates if p.is_file()), candidates[0])
    if not path.is_file():
        raise SubmissionError(
            f"немає запису завдання {str(path)[:200]} (його пише python -m gyrolab assign у для_викладача/)"
        )
    return check_assignment(read_notebook_json(path, what="запис завдання"))


def read_notebook_json(path, *, what: str | None = "файл") -> dict:
    """A JSON file read as data: refused when larger than :data:`MAX_NOTEBOOK_BYTES`, not UTF-8, or not a JSON object.

    The messages are Ukrainian (a student reads them in the self-check, a teacher in the gradebook) and begin with
    ``what`` («файл не JSON …»; with ``what=None``, with the reason itself: «не JSON …»); an error reading the file
    itself (``OSError``) is not caught here.

    >>> import tempfile, os
    >>> with tempfile.NamedTemporaryFile("w", suffix=".ipynb", delete=False) as f:
    ...     _ = f.write('{"cells": [' + "1" * 5000 + ']}')
    >>> read_notebook_json(f.name, what="файл")
    Traceback (most recent call last):
    ...
    gyrolab.teach.formats.practical.SubmissionError: файл містить число з понад 4300 цифрами, тож це не блокнот
    >>> os.unlink(f.name)
    """
    path = Path(path)
    size = path.stat().st_size
    limit = f"читається щонайбільше {grouped(str(MAX_NOTEBOOK_BYTES))}\u00a0Б"
    if size > MAX_NOTEBOOK_BYTES:
        raise SubmissionError(f"{what or 'файл'} завеликий ({grouped(str(size))}\u00a0Б; {limit})")
    with open(path, "rb") as f:  # at most the limit is read, whatever the file grew to since its size was taken
        raw = f.read(MAX_NOTEBOOK_BYTES + 1)
    if len(raw) > MAX_NOTEBOOK_BYTES:
        raise SubmissionError(f"{what or 'файл'} завеликий ({limit})")
    return parse_notebook_json(raw, what=what)


def parse_notebook_json(raw: bytes, *, what: str | None = "файл") -> dict:
    """A JSON object read from ``raw`` (at most :data:`MAX_NOTEBOOK_BYTES` bytes: a file's, or a member's of an
    archive read into memory), refused as :func:`read_notebook_json` refuses it.

    >>> parse_notebook_json(b"[1]")
    Traceback (most recent call last):
    ...
    gyrolab.teach.formats.practical.SubmissionError: файл не об’єкт JSON, тож це не блокнот
    """
    it = f"{what} " if what else ""
    if len(raw) > MAX_NOTEBOOK_BYTES:
        limit = f"читається щонайбільше {grouped(str(MAX_NOTEBOOK_BYTES))}\u00a0Б"
        raise SubmissionError(f"{what or 'файл'} завеликий ({limit})")
    try:
        data = json.loads(raw.decode("utf-8-sig"))
    except UnicodeDecodeError:
        raise SubmissionError(f"{it}не текст у кодуванні UTF-8, тож це не блокнот") from None
    except json.JSONDecodeError as exc:
        raise SubmissionError(f"{it}не JSON (помилка в рядку {exc.lineno}), тож це не блокнот") from None
    except ValueError:  # json's own limit on the digits of an integer (sys.get_int_max_str_digits)
        raise SubmissionError(f"{what or 'файл'} містить число з понад 4300 цифрами, тож це не блокнот") from None
    except RecursionError:
        raise SubmissionError(f"{what or 'файл'} має забагато вкладених структур, тож це не блокнот") from None
    if not isinstance(data, dict):
        raise SubmissionError(f"{it}не об’єкт JSON, тож це не блокнот")
    return data


def _integer(checker, value) -> bool:
    """An integer as Python reads it from JSON: ``3``, never ``3.0`` or ``true``."""
    return isinstance(value, int) and not isinstance(value, bool)


#: The metadata of a personal notebook, described by a versioned JSON schema shipped with the package.
PERSONAL_SCHEMA = json.loads(
    resources.files("gyrolab.teach.formats").joinpath("personal_notebook.v1.json").read_text(encoding="utf-8")
)
_PERSONAL = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("integer", _integer),
)(PERSONAL_SCHEMA)


def _field(error) -> tuple:
    """Where a schema error is, as (field, subfield): the missing field of a ``required`` error counts as there."""
    path = list(error.absolute_path)
    if error.validator == "required":
        path.append(error.message.split("'")[1])
    return tuple(str(p) for p in path[:2])


def _rank(field: tuple) -> tuple[int, int]:
    """The order the fields are named in: the schema's ``x-order``, a student's number before its ID and name."""
    order, parts = PERSONAL_SCHEMA["x-order"], ("number", "id", "name")
    top = order.index(field[0]) if field[0] in order else len(order)
    sub = parts.index(field[1]) if field[0] == "student" and len(field) > 1 and field[1] in parts else -1
    return top, sub


def _identity_reason(own, errors) -> str:
    """The Ukrainian sentence for the first field (in the schema's ``x-order``) that the schema refused."""
    fields = {_field(e) for e in errors}
    if any(f[:1] in (("format",), ("kind",)) or not f for f in fields):
        return f"вид або формат: це не метадані персонального блокнота формату {FORMAT}"
    first = min(fields, key=_rank)
    if first[:1] == ("assignment",):
        return _line_reason(own.get("assignment"), "ідентифікатор завдання", 32)
    if first[:1] == ("student",):
        student = own.get("student")
        if not isinstance(student, dict) or first[1:] in ((), ("number",)):
            return "студент: немає номера студента у списку"
        what = {"id": "студент (ID)", "name": "студент (ім’я)"}[first[1]]
        return _line_reason(student.get(first[1]), what, _SHORT)
    if first[:1] == ("chapter",):
        return "розділ: немає номера розділу"
    if first[:1] == ("mode",):
        return f"режим: має бути practice або test, а не {_kind(own.get('mode'))} {str(own.get('mode'))[:40]!r}"
    tasks = own.get("tasks")
    if not isinstance(tasks, dict) or len(tasks) > 100:
        return f"задачі: має бути відповідність «номер задачі → варіант» (до 100 задач), а не {_kind(tasks)}"
    for task, variant in tasks.items():  # the first task the schema refused, as the notebook lists them
        if not _TASK_ID.fullmatch(task):
            return f"задачі: «{str(task)[:40]}» не номер задачі (номер — як 2.12)"
        if not _PERSONAL.evolve(schema=PERSONAL_SCHEMA["$defs"]["line60"]).is_valid(variant):
            return _line_reason(variant, f"задачі: варіант задачі {task}", 60)
    return "; ".join(sorted(e.message for e in errors))[:200]


def notebook_identity(nb) -> dict | None:
    """The checked ``metadata["gyrolab"]`` of a personal notebook (a dict read from JSON), or None when it has none.

    The metadata are checked against :data:`PERSONAL_SCHEMA` (``personal_notebook.v1.json``); the first field it
    refuses is named in Ukrainian.

    Raises
    ------
    SubmissionError
        When the metadata are there but malformed (a field of the wrong kind, an unknown format).

    Examples
    --------
    >>> meta = {"format": 1, "kind": "personal", "assignment": "a1", "chapter": 2, "tasks": {"2.12": "1"},
    ...         "student": {"number": 1, "id": "KV-01", "name": "Коваль Анна"}}
    >>> notebook_identity({"metadata": {"gyrolab": meta}})["chapter"]
    2
    >>> notebook_identity({"metadata": {"gyrolab": {**meta, "chapter": "2"}}})
    Traceback (most recent call last):
    ...
    gyrolab.teach.formats.practical.SubmissionError: розділ: немає номера розділу
    """
    meta = nb.get("metadata") if isinstance(nb, dict) else None
    own = meta.get(NOTEBOOK_KEY) if isinstance(meta, dict) else None
    if own is None:
        return None
    errors = list(_PERSONAL.iter_errors(own))
    if errors:
        raise SubmissionError(_identity_reason(own if isinstance(own, dict) else {}, errors))
    return own


def _record(data) -> dict:
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise SubmissionError(f"запис відповідей не формату {FORMAT}")
    task = data.get("task")
    if not isinstance(task, str) or not _TASK_ID.fullmatch(task):
        raise SubmissionError(f"запис відповідей не називає номера задачі: «{str(task)[:40]}»")
    _text(data.get("variant"), f"варіант відповідей до задачі {task}", 60)
    answers = data.get("answers")
    if not isinstance(answers, dict) or len(answers) > 100:
        raise SubmissionError(f"відповіді до задачі {task} пошкоджено")
    for name, entry in answers.items():
        _text(name, f"назва відповіді в задачі {task}", 60)
        if not isinstance(entry, dict) or not isinstance(entry.get("typed"), str) or len(entry["typed"]) > MAX_TYPED:
            raise SubmissionError(
                f"відповідь «{name[:40]}» до задачі {task} пошкоджено або вона довша за {MAX_TYPED} символів"
            )
        if "attempts" in entry and not is_attempts(entry["attempts"]):
            raise SubmissionError(
                f"кількість перевірок відповіді «{name[:40]}» до задачі {task} має бути цілим числом від 1 до "
                f"{grouped(str(MAX_ATTEMPTS))}, а не {_kind(entry['attempts'])} {str(entry['attempts'])[:20]!r}"
            )
    return data


def is_attempts(value) -> bool:
    """Whether ``value`` is a count of checks a record may hold: an integer 1…:data:`MAX_ATTEMPTS` (not a bool).

    >>> is_attempts(3), is_attempts(True), is_attempts(0), is_attempts(2.0), is_attempts(10**6 + 1)
    (True, False, False, False, False)
    """
    return isinstance(value, int) and not isinstance(value, bool) and 1 <= value <= MAX_ATTEMPTS


def notebook_mode(nb) -> str:
    """How a notebook (a dict read from JSON) says it was handed out: ``"test"`` or ``"practice"`` (also for a
    notebook without gyrolab's metadata, or whose metadata are malformed: those are refused elsewhere).

    >>> notebook_mode({"metadata": {"gyrolab": {"mode": "test"}}}), notebook_mode({})
    ('test', 'practice')
    """
    meta = nb.get("metadata") if isinstance(nb, dict) else None
    own = meta.get(NOTEBOOK_KEY) if isinstance(meta, dict) else None
    return "test" if isinstance(own, dict) and own.get("mode") == "test" else "practice"


def answer_records(nb, mode: str | None = None) -> tuple[list[dict], list[str]]:
    """Every valid answer record of a notebook (a dict read from JSON), in cell order, and a one-line reason for
    each record skipped as malformed.  A record later in the notebook supersedes an earlier one of the same task and
    answer (the grader decides; this reader only collects).

    In a test (``mode="test"``, or ``mode=None`` and the notebook's metadata say so, :func:`notebook_mode`) the records
    are read from its answer cells (:func:`answer_cell_records`) and nothing else; in practice, from the outputs the
    self-check wrote.  ``grade`` passes the mode of the assignment's record, so editing a notebook's metadata does not
    change which are read.
    """
    if mode is not None and mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}, got {mode!r:.40}")
    if (mode or notebook_mode(nb)) == "test":
        return answer_cell_records(nb)
    return _output_records(nb)


def _output_records(nb) -> tuple[list[dict], list[str]]:
    """The records a self-check wrote into the outputs of a notebook (see :func:`answer_records`)."""
    found, skipped = [], []
    cells = nb.get("cells") if isinstance(nb, dict) else None
    if not isinstance(cells, list):
        return found, ["у блокноті немає клітинок"]
    for cell in cells:
        outputs = cell.get("outputs") if isinstance(cell, dict) else None
        if not isinstance(outputs, list):
            continue
        for out in outputs:
            data = out.get("data") if isinstance(out, dict) else None
            if isinstance(data, dict) and ANSWERS_MIME in data:
                try:
                    found.append(_record(data[ANSWERS_MIME]))
                except SubmissionError as exc:
                    skipped.append(str(exc))
    return found, skipped


def _source(cell) -> str | None:
    """A cell's source as text (nbformat writes a string or a list of lines), or None when it is neither."""
    source = cell.get("source")
    if isinstance(source, list) and all(isinstance(line, str) for line in source):
        return "".join(source)
    return source if isinstance(source, str) else None


def written_answer(source: str, prompt: str | None) -> str:
    """What a student wrote in an answer cell: the source without its prompt and the placeholder «…», stripped.

    >>> written_answer("**Відповідь:** 833 Гц", "**Відповідь:**"), written_answer("**Відповідь:** …", "**Відповідь:**")
    ('833 Гц', '')
    >>> written_answer("**Відповідь:** …\\n\\n4,7·10⁻² ″", "**Відповідь:**")  # typed below, «…» left
    '4,7·10⁻² ″'
    """
    text = source
    if prompt and text.lstrip().startswith(prompt):
        text = text.lstrip()[len(prompt) :]
    text = text.strip()
    if text.startswith(ANSWER_PLACEHOLDER):
        text = text[len(ANSWER_PLACEHOLDER) :].strip()
    return text


def answer_cell_records(nb) -> tuple[list[dict], list[str]]:
    """The answer cells of a test's notebook as records (``{"format": 1, "task": …, "variant": …, "answers": {name:
    {"typed": …}}}``, one per task and variant, in cell order) and a one-line reason for each cell skipped as malformed.
    A cell's text is read, never run; an empty answer (the placeholder left) is no answer.

    >>> cell = {"cell_type": "markdown", "source": ["**Відповідь 2.12:** ", "833 Гц"], "metadata": {"gyrolab": {
    ...     "role": "answer", "task": "2.12", "variant": "3", "answer": "f", "prompt": "**Відповідь 2.12:**"}}}
    >>> answer_cell_records({"cells": [cell]})
    ([{'format': 1, 'task': '2.12', 'variant': '3', 'answers': {'f': {'typed': '833 Гц'}}}], [])
    """
    cells = nb.get("cells") if isinstance(nb, dict) else None
    if not isinstance(cells, list):
        return [], ["у блокноті немає клітинок"]
    grouped_answers: dict[tuple[str, str], dict] = {}
    skipped = []
    for cell in cells:
        meta = cell.get("metadata") if isinstance(cell, dict) else None
        own = meta.get(NOTEBOOK_KEY) if isinstance(meta, dict) else None
        if not isinstance(own, dict) or own.get("role") != "answer":
            continue
        try:
            task = own.get("task")
            if not isinstance(task, str) or not _TASK_ID.fullmatch(task):
                raise SubmissionError(f"клітинка відповіді не називає номера задачі: «{str(task)[:40]}»")
            variant = _text(own.get("variant"), f"варіант клітинки відповіді до задачі {task}", 60)
            name = _text(own.get("answer"), f"назва відповіді в задачі {task}", 60)
            prompt = own.get("prompt")
            source = _source(cell)
            if source is None or (prompt is not None and not isinstance(prompt, str)):
                raise SubmissionError(f"клітинку відповіді «{name[:40]}» до задачі {task} пошкоджено")
            typed = written_answer(source, prompt)
            if len(typed) > MAX_TYPED:
                raise SubmissionError(f"відповідь «{name[:40]}» до задачі {task} довша за {MAX_TYPED} символів")
        except SubmissionError as exc:
            skipped.append(str(exc))
            continue
        if typed:
            grouped_answers.setdefault((task, variant), {})[name] = {"typed": typed}
    records = [
        _record({"format": FORMAT, "task": task, "variant": variant, "answers": answers})
        for (task, variant), answers in grouped_answers.items()
    ]
    return records, skipped
