"""The command line (gyrolab.cli.commands), run in-process through main(argv); one real subprocess."""

import csv
import pathlib
import re
import subprocess
import sys

import pytest

from gyrolab import all_tasks, get_task
from gyrolab.cli import commands as cli
from gyrolab.cli.commands import main
from gyrolab.core.task import Task
from gyrolab.teach.formats import group as group_module

GROUP = "ПІБ;№\nКоваль Анна;1\nМельник Петро;2\nШевчук Ірина;3\n"
ROOT = pathlib.Path(__file__).resolve().parent.parent
STUDENTS, TEACHER = "для_студентів", "для_викладача"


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
    assert err.startswith("python -m gyrolab: помилка: ")
    return err


def usage_error(capsys, *argv) -> str:
    code, out, err = run(capsys, *argv)
    assert code == 2, (code, out, err)
    assert "використання: python -m gyrolab" in err and "помилка:" in err and "Traceback" not in err
    return err


def test_list_names_every_task_and_variant(capsys):
    code, out, err = run(capsys, "list")
    assert code == 0 and err == ""
    for task in all_tasks():
        assert f"\n{task.id:<5} {task.title_uk}" in "\n" + out
    assert "      Меркурій; Венера;" in out and "mercury" not in out  # what --variant takes, never an internal id
    assert "9 варіантів" in out and "1 варіант)" in out and "24 варіанти" in out
    assert "Задачі 4.19* і 4.20* — якісні" in out  # the book's tasks that have no variants, and why


def test_solve_prints_the_worked_solution(capsys):
    code, out, err = run(capsys, "solve", "2.12", "--variant", "3")
    assert code == 0 and err == ""
    assert out.startswith("Задача 2.12 — варіант 3\nДано:")
    assert "f: наше 417\u00a0Гц, практикум 417\u00a0Гц — збігається" in out  # numbers as a Ukrainian reader writes them
    assert "ϑₘ: наше 4,73·10⁻²″, практикум 4,73″ — помилка практикуму" in out  # the symbol, not theta_m
    assert "  плече сили від точки підвісу: l = 0,04\u00a0м" in out


def test_solve_by_label_and_single_variant(capsys):
    code, out, _ = run(capsys, "solve", "1.1", "-v", "Земля")
    assert code == 0 and out.startswith("Задача 1.1 — Земля")
    code, out, _ = run(capsys, "solve", "1.3")
    assert code == 0 and out.startswith("Задача 1.3 — суцільна куля")


def test_solve_symbolic_task_prints_its_elements(capsys):
    code, out, _ = run(capsys, "solve", "2.1", "--variant", "1")
    assert code == 0
    assert (
        "Символьні результати:" in out
        and "  елемент (1, 2) матриці напрямних косинусів (a₁₂ = cos(ξ, y)) = −sin β" in out
    )
    code, out, _ = run(capsys, "solve", "2.2", "--variant", "1")
    assert "  проєкція кутової швидкості ω на вісь y = −α̇ sin β + γ̇" in out  # Unicode mathematics, not sympy's sstr


def test_solve_errors(capsys):
    err = data_error(capsys, "solve", "9.9")
    assert "невідома задача «9.9»; є задачі 1.1–1.5, 2.1–2.16, 3.1–3.6, 4.1–4.18, 5.1–5.4." in err
    assert "Задачі 4.19* і 4.20* — якісні" in err  # U17: why the book's 4.19*, 4.20* are not here
    assert "у задачі 2.12 немає варіанта «99»; є: 1, 2, 3" in data_error(capsys, "solve", "2.12", "--variant", "99")
    assert "у задачі 1.1 немає варіанта «Плутон»; є: Меркурій, Венера" in data_error(
        capsys, "solve", "1.1", "-v", "Плутон"
    )
    assert "задача 2.12 має 9 варіантів: виберіть один параметром --variant" in data_error(capsys, "solve", "2.12")


def test_assign_writes_the_folder(capsys, group_file, tmp_path):
    out_dir = tmp_path / "out"
    code, out, err = run(
        capsys, "assign", str(group_file), "--tasks", "1.1, 2.12,2.8", "--seed", "7", "--out", str(out_dir)
    )
    assert code == 0 and err == ""
    assert out == (
        f"Записано 3 аркуші й персональні блокноти в {out_dir / STUDENTS} (роздати студентам), ключ відповідей і "
        f"запис завдання — в {out_dir / TEACHER} (залишити собі: його читає python -m gyrolab grade). Задачі: 1.1, "
        "2.12, 2.8; зерно: 7. Список групи прочитано як CSV, UTF-8, розділювач — крапка з комою.\n"
    )
    assert len(list((out_dir / STUDENTS).glob("*.md"))) == 3
    with open(out_dir / TEACHER / "key.csv", encoding="utf-8-sig", newline="") as f:
        rows = list(csv.DictReader(f, delimiter=";"))
    assert {r["задача"] for r in rows} == {"задача 1.1", "задача 2.12", "задача 2.8"}  # never a bare «1.1»: a date
    assert {r["ПІБ"] for r in rows} == {"Коваль Анна", "Мельник Петро", "Шевчук Ірина"}
    for r in rows:  # the variant by its number or name, as `solve --variant` takes it
        task = get_task(r["задача"].removeprefix("задача "))
        assert task.check_variant(r["варіант"].split(" (")[0]) in task.variants


def test_assign_is_reproducible(capsys, group_file, tmp_path):
    for name in ("a", "b"):
        assert run(capsys, "assign", str(group_file), "-t", "2.12,2.1", "-s", "11", "-o", str(tmp_path / name))[0] == 0
    assert snapshot(tmp_path / "a") == snapshot(tmp_path / "b")  # every file, the manifest too


def test_assign_existing_folder(capsys, group_file, tmp_path):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    err = data_error(capsys, "assign", str(group_file), "--tasks", "1.3", "--seed", "1", "--out", str(out_dir))
    assert f"тека {out_dir} вже існує" in err and "--overwrite" in err
    code, _, _ = run(
        capsys, "assign", str(group_file), "--tasks", "1.3", "--seed", "1", "--out", str(out_dir), "--overwrite"
    )
    assert code == 0 and (out_dir / TEACHER / "key.csv").exists()


@pytest.mark.parametrize(
    "text, message",
    [
        ("ПІБ;№\nКоваль Анна;1\nМельник Петро\n", "рядок 3: комірок у рядку — 1, а стовпців у заголовку — 2 (ПІБ, №)"),
        ("ПІБ;ID\nКоваль Анна;1\nМельник Петро;1\n", "рядок 3: ID «1» уже є в рядку 2"),
        ("ПІБ;№\nКоваль Анна;1\nКоваль Анна;2\n", "рядок 3: ім’я «Коваль Анна» уже є в рядку 2"),  # № is no ID
        ("група,курс\nЛА-31,3\n", "рядок 1: у заголовку «група; курс» немає ні стовпця імен"),
        ("ПІБ;№\n", "у списку немає студентів (лише заголовок)"),
        ("", "файл порожній"),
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
    assert "невідома задача «7.7»" in data_error(
        capsys, "assign", str(group_file), "--tasks", "1.1,7.7", "--seed", "1", "--out", out
    )
    assert "задачу 1.1 названо двічі" in data_error(
        capsys, "assign", str(group_file), "--tasks", "1.1,1.1", "--seed", "1", "--out", out
    )
    err = data_error(capsys, "assign", str(tmp_path / "missing.csv"), "--tasks", "1.1", "--seed", "1", "--out", out)
    assert "missing.csv: немає такого файлу чи теки" in err  # the system's error, in Ukrainian


# --------------------------------------------------------------------- assign: nothing the user made is lost


def snapshot(folder: pathlib.Path) -> dict:
    """Every file and folder under ``folder`` (hidden ones too): path → bytes (None for a folder)."""
    return {str(p.relative_to(folder)): (None if p.is_dir() else p.read_bytes()) for p in sorted(folder.rglob("*"))}


def assign(capsys, group, out, *more, seed="7"):
    return run(capsys, "assign", str(group), "--tasks", "1.1,2.12", "--seed", seed, "--out", str(out), *more)


def test_assign_overwrite_failing_later_keeps_the_previous_output(capsys, group_file, tmp_path, monkeypatch):
    """Issue: `assign --overwrite` deleted the old key first,
    so a later failure left neither the old key nor a new one."""
    out_dir = tmp_path / "out"
    assert assign(capsys, group_file, out_dir)[0] == 0
    before = snapshot(out_dir)
    from gyrolab.teach.formats.group import read_group
    from gyrolab.teach.handout.assign import assign_variants

    third = assign_variants(read_group(group_file), ["1.1", "2.12"], 8).variant(2, "2.12")  # the last student's
    real = Task.solve

    def failing(self, variant, overrides=None):
        if self.id == "2.12" and variant == third:
            raise ValueError("planted failure while solving the third sheet")
        return real(self, variant, overrides)

    monkeypatch.setattr(Task, "solve", failing)
    assert "planted failure" in data_error(
        capsys, "assign", str(group_file), "-t", "1.1,2.12", "-s", "8", "-o", str(out_dir), "--overwrite"
    )  # a planted error passes through
    assert snapshot(out_dir) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["group.csv", "out"]  # no staging folder left


def group_file_text(folder: pathlib.Path, text: str, name: str = "group.csv") -> pathlib.Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def test_assign_overwrite_with_a_file_name_too_long_keeps_the_previous_output(
    capsys, group_file, tmp_path, monkeypatch
):
    """The issue's own example: a file name too long for the file system (here on the third sheet)."""
    out_dir = tmp_path / "out"
    assert assign(capsys, group_file, out_dir)[0] == 0
    before = snapshot(out_dir)
    monkeypatch.setattr(group_module, "SLUG_BYTES", 10_000)  # as before the fix: the whole name in the file name
    long_names = group_file_text(tmp_path, "name\nКоваль Анна\nМельник Петро\n" + "Я" * 200 + "\n", "long.csv")
    err = data_error(capsys, "assign", str(long_names), "-t", "1.1,2.12", "-s", "7", "-o", str(out_dir), "--overwrite")
    assert "задовга назва файлу" in err
    assert snapshot(out_dir) == before


def test_assign_a_200_character_name_gets_its_sheet(capsys, tmp_path):
    long = "Я" * 100 + " " + "Ґ" * 99
    out_dir = tmp_path / "out"
    code, _, err = assign(capsys, group_file_text(tmp_path, f"name\n{long}\nКоваль Анна\n"), out_dir)
    assert code == 0, err
    sheets = sorted((out_dir / STUDENTS).glob("01_*.md"))
    assert len(sheets) == 1 and len(sheets[0].name.encode()) <= 255
    assert long in (out_dir / STUDENTS / sheets[0].with_suffix(".html").name).read_text(encoding="utf-8")


def test_assign_overwrite_keeps_the_teachers_own_files(capsys, group_file, tmp_path):
    """Issue: `assign --overwrite` deleted a teacher's own *.md/*.html in the folder."""
    out_dir = tmp_path / "out"
    assert assign(capsys, group_file, out_dir)[0] == 0
    mine = {}
    for folder in [out_dir, *(p for p in out_dir.rglob("*") if p.is_dir())]:
        for name in ("моє.md", "моє.html", "notes.csv"):
            (folder / name).write_text(f"the teacher's {name} in {folder.name}", encoding="utf-8")
            mine[folder / name] = (folder / name).read_bytes()
    assert assign(capsys, group_file, out_dir, "--overwrite", seed="8")[0] == 0
    assert {p: p.read_bytes() for p in mine} == mine


def test_assign_refuses_an_existing_folder_it_did_not_write(capsys, group_file, tmp_path):
    out_dir = tmp_path / "theirs"
    out_dir.mkdir()
    (out_dir / "key.csv").write_text("someone's own key")
    err = data_error(capsys, "assign", str(group_file), "-t", "1.3", "-s", "1", "-o", str(out_dir), "--overwrite")
    assert "є файли, яких не записував gyrolab" in err
    assert snapshot(out_dir) == {"key.csv": b"someone's own key"}


def project_state():
    """What a refused run must not change: the project's top level, book/ and gyrolab/data (names and contents)."""
    return (
        {p.name for p in ROOT.iterdir()},
        {p.name: p.read_bytes() for p in (ROOT / "book").iterdir() if p.is_file()},
        sorted(p.name for p in (ROOT / "gyrolab" / "data").iterdir()),
    )


@pytest.mark.parametrize("out", ["", "book", ".", "gyrolab/data", "book/sheets", "tests", str(ROOT / "book"), ".."])
def test_assign_refuses_the_projects_folders(capsys, group_file, monkeypatch, out):
    """Issue: `--out ""` meant the current directory; and nothing guarded the project's own folders."""
    monkeypatch.chdir(ROOT)
    before = project_state()
    err = data_error(capsys, "assign", str(group_file), "--tasks", "1.3", "--seed", "1", "--out", out, "--overwrite")
    assert "не вказано теки" in err if out == "" else "проєкт" in err
    assert project_state() == before


def test_assign_out_empty_is_not_the_current_folder(capsys, group_file, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    before = snapshot(tmp_path)
    assert "не вказано теки" in data_error(
        capsys, "assign", str(group_file), "-t", "1.3", "-s", "1", "-o", "", "--overwrite"
    )
    assert snapshot(tmp_path) == before


NASTY = [
    '=HYPERLINK("http://example.com/?leak","натисни")',
    "+1+2",
    "-3+4",
    "@SUM(A1:A9)",
    "=cmd|' /C calc'!A0",
    "'=1+1",
    "Коваль;Анна",
    'Шевчук "Ірина"',
]


def test_assign_exports_are_safe_in_a_spreadsheet(capsys, tmp_path):
    """Issue: a name such as =HYPERLINK(...) ran as a formula when a spreadsheet opened key.csv or variants.csv."""
    import io

    text = io.StringIO()
    writer = csv.writer(text, delimiter=";", lineterminator="\n")
    writer.writerow(["ПІБ", "№"])
    writer.writerows([name, f"=1+{k}" if k % 2 else str(k)] for k, name in enumerate(NASTY))
    out_dir = tmp_path / "out"
    assert assign(capsys, group_file_text(tmp_path, text.getvalue()), out_dir)[0] == 0
    from gyrolab.teach.formats.spreadsheet import spreadsheet_value

    csv_files = sorted(out_dir.rglob("*.csv"))
    assert [p.name for p in csv_files] == ["key.csv", "variants.csv"]
    for path in csv_files:
        with open(path, encoding="utf-8-sig", newline="") as f:
            rows = list(csv.DictReader(f, delimiter=";"))
        for row in rows:
            for cell in row.values():
                assert not cell.startswith(("=", "+", "-", "@", "\t", "\r")) or re.fullmatch(
                    r"[+-]\d+([.,]\d*)?(E[+-]\d+)?", cell
                ), cell
        assert set(NASTY) <= {spreadsheet_value(r["ПІБ"]) for r in rows}  # the apostrophe is all that was added


def test_assign_reports_progress_on_long_runs(capsys, group_file, tmp_path, monkeypatch):
    monkeypatch.setattr(cli, "_PROGRESS_FROM", 3)  # 1000 students by default
    code, out, err = assign(capsys, group_file, tmp_path / "out")
    lines = err.splitlines()
    assert code == 0 and 1 <= len(lines) <= 4, err
    assert lines[-1] == "python -m gyrolab: assign: записано аркушів — 3 з 3; далі — ключ відповідей…"


def test_readme_shows_the_two_folders():
    """The README's teacher section shows where the key goes, apart from the sheets."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## For teachers") :]
    section = section[: section.index("\n## ", 3)]
    assert "--out" in section and STUDENTS in section and TEACHER in section


@pytest.mark.parametrize(
    "argv, message",
    [
        ([], "бракує обов’язкових аргументів: КОМАНДА"),
        (["frobnicate"], "немає такого вибору: «frobnicate»"),
        (["solve"], "бракує обов’язкових аргументів: ЗАДАЧА"),
        (["assign", "g.csv", "--seed", "1", "--out", "o"], "бракує обов’язкових аргументів: --tasks"),
        (["assign", "g.csv", "--tasks", "1.1", "--out", "o"], "бракує обов’язкових аргументів: --seed"),
        (["assign", "g.csv", "--tasks", "1.1", "--seed", "1"], "бракує обов’язкових аргументів: --out"),
        (["assign", "g.csv", "--tasks", "1.1,,2.8", "--seed", "1", "--out", "o"], "потрібні номери задач через кому"),
        (
            ["assign", "g.csv", "--tasks", "1.1", "--seed", "seven", "--out", "o"],
            "зерно має бути цілим числом, наприклад 7; отримано «seven»",
        ),
    ],
)
def test_usage_errors_exit_2(capsys, argv, message):
    assert message in usage_error(capsys, *argv)


def test_help_in_process(capsys):
    code, out, _ = run(capsys, "assign", "--help")
    assert code == 0 and "використання: python -m gyrolab assign" in out and "--overwrite" in out and "ПІБ" in out


def test_python_m_gyrolab_help():
    proc = subprocess.run([sys.executable, "-m", "gyrolab", "--help"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("використання: python -m gyrolab")
    for command in ("list", "solve", "assign"):
        assert command in proc.stdout


def test_cache_shows_clears_and_reports_off(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(tmp_path / "c"))
    code, out, _ = run(capsys, "cache")
    assert code == 0 and str(tmp_path / "c") in out and "порожній" in out
    from gyrolab.course.chapter4.tasks import _task_change_ratio

    _task_change_ratio("4.5", 0)
    code, out, _ = run(capsys, "cache")
    assert code == 0 and "1 запис," in out and "← поточна версія коду" in out
    code, out, _ = run(capsys, "cache", "--clear")
    assert code == 0 and out.startswith("Вилучено 1 запис з кешу виведень")
    assert not list((tmp_path / "c").rglob("*.pickle"))
    monkeypatch.setenv("GYROLAB_CACHE", "off")
    code, out, _ = run(capsys, "cache")
    assert code == 0 and "вимкнено" in out
    assert "очищати нічого" in data_error(capsys, "cache", "--clear")


def test_unwritable_cache_keeps_the_result(tmp_path, monkeypatch):
    from gyrolab.course.chapter4.tasks import _task_change_ratio

    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("GYROLAB_CACHE", "on")
    monkeypatch.setenv("GYROLAB_CACHE_DIR", str(blocker))  # mkdir under a file fails
    assert _task_change_ratio("4.5", 0) == _task_change_ratio.uncached("4.5", 0)


def test_the_help_says_where_an_output_folder_may_be(capsys):
    """Found in review: the help said a folder «inside the project» is refused, but a new folder elsewhere in the
    checkout is written (by design). The help now says the rule the writer keeps."""
    from gyrolab.core.folders import OutputRefused, check_target, project_root

    for command in ("assign", "student-edition"):
        code, out, _ = run(capsys, command, "--help")
        said = " ".join(out.split())
        assert code == 0
        assert "нова тека деінде в копії проєкту — можна" in said and "лежати в них чи містити їх" in said
    root = project_root()
    if root is not None:  # a source checkout: the rule as the writer keeps it
        assert check_target(root / "аркуші-ЛА-31") == (root / "аркуші-ЛА-31").resolve()
        for name in ("book", "tests"):
            with pytest.raises(OutputRefused):
                check_target(root / name / "аркуші")
        with pytest.raises(OutputRefused):
            check_target(root)
