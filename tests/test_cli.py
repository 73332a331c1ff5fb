"""The command line (gyrolab.teach.cli), run in-process through main(argv); one real subprocess."""
import csv
import subprocess
import sys

import pytest

from gyrolab import all_tasks, get_task
from gyrolab.teach.cli import main

GROUP = "ПІБ;№\nКоваль Анна;1\nМельник Петро;2\nШевчук Ірина;3\n"


@pytest.fixture
def group_file(tmp_path):
    path = tmp_path / "group.csv"
    path.write_text(GROUP, encoding="utf-8")
    return path


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def data_error(capsys, *argv) -> str:
    """A data error: exit status 1, one line on stderr, no traceback, nothing on stdout."""
    code, out, err = run(capsys, *argv)
    assert code == 1, (code, out, err)
    assert out == "" and err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("python -m gyrolab: error: ")
    return err


def usage_error(capsys, *argv) -> str:
    code, out, err = run(capsys, *argv)
    assert code == 2, (code, out, err)
    assert "usage: python -m gyrolab" in err and "error:" in err and "Traceback" not in err
    return err


def test_list_names_every_task_and_variant(capsys):
    code, out, err = run(capsys, "list")
    assert code == 0 and err == ""
    for task in all_tasks():
        assert f"\n{task.id:<5} {task.title_uk}" in "\n" + out
    assert "mercury (Меркурій)" in out and "9 variants" in out and "1 variant)" in out


def test_solve_prints_the_worked_solution(capsys):
    code, out, err = run(capsys, "solve", "2.12", "--variant", "3")
    assert code == 0 and err == ""
    assert out.startswith("Задача 2.12 — варіант 3\nДано:")
    assert "f: наше 417, книга 417 [Гц] — збігається" in out
    assert "theta_m: наше 4.73e-2, книга 4.73 [″] — похибка книги" in out


def test_solve_by_label_and_single_variant(capsys):
    code, out, _ = run(capsys, "solve", "1.1", "-v", "Земля")
    assert code == 0 and out.startswith("Задача 1.1 — Земля")
    code, out, _ = run(capsys, "solve", "1.3")
    assert code == 0 and out.startswith("Задача 1.3 — суцільна куля")


def test_solve_symbolic_task_prints_its_elements(capsys):
    code, out, _ = run(capsys, "solve", "2.1", "--variant", "1")
    assert code == 0
    assert "Символьні результати:" in out and "  dcm[1,2] = -sin(beta)" in out
    code, out, _ = run(capsys, "solve", "2.2", "--variant", "1")
    assert "  omega[3][2] = -alpha_dot*sin(beta) + gamma_dot" in out


def test_solve_errors(capsys):
    assert "unknown task '9.9'; known: 1.1" in data_error(capsys, "solve", "9.9")
    assert "task 2.12 has no variant '99'; choose one of: 1, 2" in data_error(capsys, "solve", "2.12", "--variant", "99")
    assert "task 2.12 has 9 variants; choose one with --variant" in data_error(capsys, "solve", "2.12")


def test_assign_writes_the_folder(capsys, group_file, tmp_path):
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "assign", str(group_file), "--tasks", "1.1, 2.12,2.8", "--seed", "7", "--out", str(out_dir))
    assert code == 0 and err == ""
    assert out == f"wrote 3 sheets and the answer key to {out_dir} (tasks 1.1, 2.12, 2.8; seed 7)\n"
    assert len(list((out_dir / "sheets").glob("*.md"))) == 3
    with open(out_dir / "key.csv", encoding="utf-8-sig", newline="") as f:
        rows = list(csv.DictReader(f))
    assert {r["task"] for r in rows} == {"1.1", "2.12", "2.8"}
    assert {r["name"] for r in rows} == {"Коваль Анна", "Мельник Петро", "Шевчук Ірина"}
    for r in rows:
        assert r["variant"] in get_task(r["task"]).variants


def test_assign_is_reproducible(capsys, group_file, tmp_path):
    for name in ("a", "b"):
        assert run(capsys, "assign", str(group_file), "-t", "2.12,2.1", "-s", "11", "-o", str(tmp_path / name))[0] == 0
    assert (tmp_path / "a" / "key.csv").read_bytes() == (tmp_path / "b" / "key.csv").read_bytes()
    assert (tmp_path / "a" / "sheets.html").read_bytes() == (tmp_path / "b" / "sheets.html").read_bytes()


def test_assign_existing_folder(capsys, group_file, tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    err = data_error(capsys, "assign", str(group_file), "--tasks", "1.3", "--seed", "1", "--out", str(out_dir))
    assert f"output folder {out_dir} already exists" in err and "--overwrite" in err
    code, _, _ = run(capsys, "assign", str(group_file), "--tasks", "1.3", "--seed", "1", "--out", str(out_dir), "--overwrite")
    assert code == 0 and (out_dir / "key.csv").exists()


@pytest.mark.parametrize(
    "text, message",
    [
        ("ПІБ;№\nКоваль Анна;1\nМельник Петро\n", "line 3: 1 cell, the header has 2 (ПІБ, №)"),
        ("ПІБ;№\nКоваль Анна;1\nМельник Петро;1\n", "line 3: duplicate ID '1', first on line 2"),
        ("прізвище,група\nКоваль,ЛА-31\n", "line 1: the header 'прізвище,група' has no name column"),
        ("ПІБ;№\n", "no students (only a header)"),
        ("", "empty file"),
    ],
)
def test_assign_bad_group_list(capsys, tmp_path, text, message):
    path = tmp_path / "group.csv"
    path.write_text(text, encoding="utf-8")
    err = data_error(capsys, "assign", str(path), "--tasks", "1.1", "--seed", "1", "--out", str(tmp_path / "out"))
    assert f"{path}" in err and message in err
    assert not (tmp_path / "out").exists()  # nothing written on an error


def test_assign_data_errors(capsys, group_file, tmp_path):
    out = str(tmp_path / "out")
    assert "unknown task '7.7'" in data_error(capsys, "assign", str(group_file), "--tasks", "1.1,7.7", "--seed", "1", "--out", out)
    assert "task 1.1 is listed twice" in data_error(capsys, "assign", str(group_file), "--tasks", "1.1,1.1", "--seed", "1", "--out", out)
    err = data_error(capsys, "assign", str(tmp_path / "missing.csv"), "--tasks", "1.1", "--seed", "1", "--out", out)
    assert "missing.csv: No such file or directory" in err


@pytest.mark.parametrize(
    "argv, message",
    [
        ([], "the following arguments are required: COMMAND"),
        (["frobnicate"], "invalid choice: 'frobnicate'"),
        (["solve"], "the following arguments are required: TASK"),
        (["assign", "g.csv", "--seed", "1", "--out", "o"], "the following arguments are required: --tasks"),
        (["assign", "g.csv", "--tasks", "1.1", "--out", "o"], "the following arguments are required: --seed"),
        (["assign", "g.csv", "--tasks", "1.1", "--seed", "1"], "the following arguments are required: --out"),
        (["assign", "g.csv", "--tasks", "1.1,,2.8", "--seed", "1", "--out", "o"], "expected task numbers separated by commas"),
        (["assign", "g.csv", "--tasks", "1.1", "--seed", "seven", "--out", "o"], "invalid int value: 'seven'"),
    ],
)
def test_usage_errors_exit_2(capsys, argv, message):
    assert message in usage_error(capsys, *argv)


def test_help_in_process(capsys):
    code, out, _ = run(capsys, "assign", "--help")
    assert code == 0 and "usage: python -m gyrolab assign" in out and "--overwrite" in out and "ПІБ" in out


def test_python_m_gyrolab_help():
    proc = subprocess.run([sys.executable, "-m", "gyrolab", "--help"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: python -m gyrolab")
    for command in ("list", "solve", "assign"):
        assert command in proc.stdout


def test_cache_shows_clears_and_reports_off(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(tmp_path / "c"))
    code, out, _ = run(capsys, "cache")
    assert code == 0 and str(tmp_path / "c") in out and "empty" in out
    from gyrolab.course.chapter4.tasks import _task_change_ratio

    _task_change_ratio("4.5", 0)
    code, out, _ = run(capsys, "cache")
    assert code == 0 and "1 entries" in out and "← this code" in out
    code, out, _ = run(capsys, "cache", "--clear")
    assert code == 0 and out.startswith("removed 1 stored derivations")
    assert not list((tmp_path / "c").rglob("*.pickle"))
    monkeypatch.setenv("GYROLAB_CACHE", "off")
    code, out, _ = run(capsys, "cache")
    assert code == 0 and "off" in out
    assert "nothing to clear" in data_error(capsys, "cache", "--clear")


def test_unwritable_cache_keeps_the_result(tmp_path, monkeypatch):
    from gyrolab.course.chapter4.tasks import _task_change_ratio

    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(blocker))  # mkdir under a file fails
    assert _task_change_ratio("4.5", 0) == _task_change_ratio.uncached("4.5", 0)
