"""The student's guide (gyrolab.teach.handout.guide) says the same thing wherever a student reads it."""

import pathlib

from gyrolab.teach.handout.guide import student_guide

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_the_readme_holds_the_guide_word_for_word():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert student_guide() in readme


def test_the_guide_gives_the_command_and_the_rule_on_renaming():
    guide = " ".join(student_guide().split())
    assert "python -m gyrolab lab ТЕКА" in guide and "pip install -r requirements.txt" in guide
    assert "JupyterHub" in guide and "«Зберегти як»" in guide and "перейменовувати безпечно" in guide
    assert "не перейменовуйте" not in guide and "оцінює кожен зданий блокнот" in guide
