"""The practical's shared formats (gyrolab.teach.formats.practical): a personal notebook's metadata described by a
versioned JSON schema shipped with the package, and refused field by field with the Ukrainian sentences of old."""

import json
import subprocess
import sys
from importlib import resources

import jsonschema
import pytest

from gyrolab.teach.formats.practical import FORMAT, PERSONAL_SCHEMA, SubmissionError, notebook_identity

GOOD = {
    "format": 1,
    "kind": "personal",
    "assignment": "a1b2",
    "chapter": 2,
    "tasks": {"2.12": "1", "2.13": "2"},
    "student": {"number": 1, "id": "KV-01", "name": "Коваль Анна"},
}


def _identity(**changes):
    meta = json.loads(json.dumps(GOOD))
    for path, value in changes.items():
        where, *rest = path.split("__")
        if rest:
            meta[where][rest[0]] = value
        elif value is ...:
            del meta[where]
        else:
            meta[where] = value
    return notebook_identity({"metadata": {"gyrolab": meta}})


def test_the_schema_is_shipped_versioned_and_valid():
    text = resources.files("gyrolab.teach.formats").joinpath("personal_notebook.v1.json").read_text(encoding="utf-8")
    schema = json.loads(text)
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema == PERSONAL_SCHEMA and schema["properties"]["format"] == {"const": FORMAT} and "v1" in schema["$id"]
    assert set(schema["x-order"]) | {"kind"} == set(schema["required"])
    assert _identity() == GOOD and notebook_identity({"metadata": {}}) is None


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"kind": "sheet"}, "вид або формат: це не метадані персонального блокнота формату 1"),
        ({"format": 2}, "вид або формат: це не метадані персонального блокнота формату 1"),
        (
            {"format": True},
            "вид або формат: це не метадані персонального блокнота формату 1",
        ),  # JSON true is no format 1
        (
            {"assignment": "x" * 33},
            "ідентифікатор завдання: має бути один рядок тексту до 32 символів, а не текст "
            "'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx'",
        ),
        (
            {"assignment": ...},
            "ідентифікатор завдання: має бути один рядок тексту до 32 символів, а не порожнє значення 'None'",
        ),
        ({"student__number": "1", "chapter": None}, "студент: немає номера студента у списку"),
        ({"student__number": True}, "студент: немає номера студента у списку"),
        (
            {"student__id": "a\nb", "student__name": 5},
            "студент (ID): має бути один рядок тексту до 200 символів, а не текст 'a\\nb'",
        ),
        (
            {"student__name": ["Анна"]},
            "студент (ім’я): має бути один рядок тексту до 200 символів, а не список \"['Анна']\"",
        ),
        ({"chapter": 2.0}, "розділ: немає номера розділу"),
        ({"tasks": []}, "задачі: має бути відповідність «номер задачі → варіант» (до 100 задач), а не список"),
        ({"tasks": {"2.12": "1", "2.12\n": "1"}}, "задачі: «2.12\n» не номер задачі (номер — як 2.12)"),
        (
            {"tasks": {"2.12": "1", "2.13": 3}},
            "задачі: варіант задачі 2.13: має бути один рядок тексту до 60 символів, а не число '3'",
        ),
    ],
)
def test_a_planted_bad_metadata_is_refused_naming_the_field(changes, message):
    with pytest.raises(SubmissionError) as refused:
        _identity(**changes)
    assert str(refused.value) == message


def test_loading_the_formats_does_not_build_an_unused_format_grammar():
    """jsonschema would import rfc3987_syntax (installed with JupyterLab), whose grammar takes ~1,3 s to build, for a
    string format gyrolab's schema never checks: loading gyrolab's formats (every command does) keeps it out, and
    leaves it importable for anything else."""
    code = (
        "import sys, importlib.util\n"
        "import gyrolab.teach.formats.practical\n"
        "print('rfc3987_syntax' in sys.modules, importlib.util.find_spec('rfc3987_syntax') is not None)\n"
    )
    loaded, installed = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.split()
    assert loaded == "False"
    if installed == "True":  # (with JupyterLab installed it is; then it must still import)
        subprocess.run([sys.executable, "-c", "import gyrolab.teach.formats.practical, rfc3987_syntax"], check=True)
