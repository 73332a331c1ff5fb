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


def test_the_guide_says_where_the_hub_puts_the_folder_and_who_collects_it():
    """Issue 31: on the department's hub the folder is already in the student's home (``hub handout``), the login is
    the ID of the group list, and ``hub collect`` takes the saved notebooks from there."""
    guide = " ".join(student_guide().split())
    assert "логін на JupyterHub — ваш ID зі списку групи" in guide
    assert "вже є у вашій домашній теці" in guide and "забирає блокноти, збережені у вашій домашній теці" in guide
