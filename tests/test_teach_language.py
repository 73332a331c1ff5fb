"""What the teacher's and the student's tools write, read as a person reads it (issue 23, items 1, 3, 6): the command
line (help, usage errors, summaries, data errors), the files a teacher opens (sheets, key, variant table, personal
notebooks, gradebook, feedback) and the self-check's messages for a corpus of typed answers.

:func:`defects` is a small reader of Ukrainian text for these surfaces; each check kind has a planted defect that
it finds and a correct near-miss that it leaves alone (``test_each_check_finds_its_planted_defect``), and each
surface a planted defect in the real writer that the surface's test finds (``test_a_planted_defect_…``).  The
general catalogue of every page of the book is the audit's (``tests/audit``); these tests hold the teaching tools to
the same kinds and run without a built book.

The surfaces are read with a few carve-outs, each for what is not the tools' own words: the text a person typed,
quoted back in «…» (an echo of a student's or a teacher's input); a temporary folder (shown as ТЕКА); a spreadsheet's
number in a CSV cell (``-6,24E-02`` is the spreadsheet's own notation); what is inside ``$…$`` in Markdown is judged
as TeX (a decimal point only); the assignment uses tasks whose course texts (labels, captions, given data) the
course writes in the book's notation (1.1, 1.3, 2.1, 2.12, 2.16, 4.1): the course's own texts are judged by the
views' tests and the audit.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import io
import json
import re
import subprocess
from html.parser import HTMLParser

import pytest
import sympy as sp
from babel.messages.extract import extract_python
from babel.messages.pofile import read_po

from gyrolab.cli import argparse_uk
from gyrolab.cli import commands as cli
from gyrolab.cli.commands import main
from gyrolab.core.notation.words import PHRASES, agreeing
from gyrolab.teach.formats import spreadsheet
from gyrolab.teach.formats.group import parse_group
from gyrolab.teach.formats.practical import ANSWERS_MIME, read_assignment
from gyrolab.teach.grading import gradebook
from gyrolab.teach.grading.grade import record_tasks
from gyrolab.teach.handout import key
from gyrolab.teach.handout.assign import assign_variants
from gyrolab.teach.handout.folder import STUDENTS_FOLDER, write_assignment
from gyrolab.teach.selfcheck import self_check
from gyrolab.teach.typed import judge as answer_check
from gyrolab.teach.typed import verdict as verdict_module
from gyrolab.teach.typed.key import AnswerKey, check_answer, checkable_answers
from gyrolab.teach.typed.slips import Slip
from gyrolab.teach.typed.verdict import Verdict

# --------------------------------------------------------------------- the reader

#: Latin words a Ukrainian text of the tools may hold, each a name: the program, software and formats the teacher
#: works with, a student's ID (the group list's own column), keys of the keyboard, a standard cited by its title.
ALLOWED_WORDS = frozenset(
    {
        "gyrolab",
        "Python",
        "JupyterLab",
        "JupyterHub",
        "Jupyter",
        "git",
        "Moodle",
        "CSV",
        "HTML",
        "Markdown",
        "JSON",
        "UTF",
        "BOM",
        "ID",
        "Ctrl",
        "Shift",
        "Enter",
        "IERS",
        "Conventions",
        "YAML",
        "ipynb",
    }
)
#: Functions of mathematics written in Latin letters in Ukrainian too.
MATH_WORDS = frozenset({"sin", "cos", "tg", "ctg", "arctg", "ln", "exp", "lg", "max", "min"})
#: Short English words (the long ones are any Latin word of four letters or more with a vowel).
SHORT_WORDS = frozenset(
    {
        "the",
        "and",
        "of",
        "to",
        "in",
        "is",
        "it",
        "for",
        "on",
        "or",
        "not",
        "no",
        "by",
        "at",
        "an",
        "as",
        "be",
        "are",
        "was",
        "has",
        "all",
        "any",
        "can",
        "may",
        "but",
        "one",
        "two",
        "see",
        "use",
        "run",
        "per",
        "off",
        "set",
        "new",
        "yes",
        "out",
        "own",
        "day",
        "did",
        "get",
        "via",
        "too",
        "why",
        "how",
        "now",
        "if",
        "so",
        "up",
        "do",
        "we",
        "got",
        "key",
        "ours",
    }
)
#: What is code by intent: the program and its commands as typed (``python -m gyrolab assign``, 'solve'), an option
#: (``--variant``), an environment variable or its setting (``GYROLAB_CACHE=off``), a file's name (``key.csv``).
_COMMANDS = r"(?:list|solve|formula|assign|student-edition|grade|cache)"
_CODE = re.compile(
    rf"python -m gyrolab(?: {_COMMANDS}\b)?|'{_COMMANDS}'|(?m:^[ \t]+{_COMMANDS}(?=[ \t]{{2,}}|$))"
    r"|(?<![\w-])--?[a-z][\w-]*"
    r"|\b[A-Z][A-Z0-9]*(?:_[A-Z0-9]+)+(?:=\w+)?"
    r"|[\w.-]+\.(?:csv|html|md|ipynb|json|py|po|txt|xlsx)\b"
)
_LATIN_WORD = re.compile(r"(?<![\w\\])[A-Za-z]+(?![\w(])")
_VOWEL = re.compile(r"[aeiouyAEIOUY]")
#: A dotted number that is a reference (задача 2.12, рівняння (4.9), §4.1.2, «Задачі: 1.1, 2.12») or a program's
#: version (Python 3.11), not a decimal.
_REFERENCE = re.compile(
    r"(?:[Зз]адач\w*|[Рр]озділ\w*|[Рр]івнянн\w*|[Нн]омер\w*|§|\(|Python)(?:[\s:,]|наприклад|як-от)*"
    r"(?:\d+(?:\.\d+)+\*?\)?(?:\s*(?:,|;|і|й|–|\.)\s*))*$"
)
_DOTTED = re.compile(r"(?<![\w.,])\d+(?:\.\d+)+(?![\w])")
_E_NOTATION = re.compile(r"(?<![\w.,])\d+(?:[.,]\d+)?[eE][-+]?\d+(?![\w])")
_HYPHEN_MINUS = re.compile(r"(?<![\w\d)])-\d")
_IDENTIFIER = re.compile(
    r"(?<![\w\\])[A-Za-zΑ-ω][\w′']*(?:_[\w′']+)+"  # theta_m, T_m, alpha_dot
    r"|(?<![\w-])[ATD]-(?:\d+(?:\.\d+)*|[a-z]+)-[\w.-]+"  # an erratum's id, A-2.12-1-theta_m
    r"|\b[a-z]+\[\d[\d,\]\[]*"  # an answer's path, dcm[1,2]
    r"|\bgyrolab(?:\.\w+)+"
)  # a module path
_CODE_SYNTAX = re.compile(r"\*\*|(?<=[\w)])\*(?=[\w(])|\bsqrt\(|\bDerivative\(|\btan\(|\batan\(|\blog\(|\d\^[-+]?\d")
_RAW_TEX = re.compile(r"\\[A-Za-z]+|\{,\}|[_^]\{")
#: «студент(ів)», «проблем(и)»: a numeral's noun with its ending in brackets.
_BRACKETED_ENDING = re.compile(r"[^\W\d_]\((?:ів|и|а|і|ей)\)")
_NUMERAL = re.compile(
    r"(?<![\w.,])(\d{1,3}(?:[\u00a0\u202f ]\d{3})+|\d+)(,\d+)?(?:·10[⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+)?[ "
    r"\u00a0]+([^\W\d_]+)(?:[ \u00a0]+([^\W\d_]+))?"
)
_FORMS = {form: phrase for phrase, forms in PHRASES.items() for form in forms}


def _english(text: str) -> list[str]:
    code = [m.span() for m in _CODE.finditer(text)]
    found = []
    for m in _LATIN_WORD.finditer(text):
        word = m.group(0)
        if any(a <= m.start() and m.end() <= b for a, b in code) or word in ALLOWED_WORDS or word in MATH_WORDS:
            continue
        if len(word) <= 3 and word.lower() not in SHORT_WORDS:
            continue  # a symbol: mgl, HU, Tc
        if len(word) > 3 and not _VOWEL.search(word) or word.isupper() and len(word) < 4:
            continue
        found.append(word)
    return found


#: What makes a dotted number a decimal: a leading zero, a power of ten or a unit after it, a value's word before it.
_DECIMAL_AFTER = re.compile(r"[\u00a0 ]?(?:·10|×10|[eE]\d|%|°|″|′|[^\W\d_]{1,3}(?:[·/⁻¹²³]|\b))")
_DECIMAL_BEFORE = re.compile(r"(?:[=≈<>≤≥]|наше|практикум\w*|значення|введено)\s*$")


def _decimal_points(text: str) -> list[str]:
    """A dotted number that reads as a decimal: it starts with 0, or a unit, a power of ten or a sign of a value
    stands by it; a reference (задача 2.12, (4.9), §4.1.2, a task's number heading a line of a list) is none."""
    found = []
    for m in _DOTTED.finditer(text):
        if m.group(0).count(".") > 1 or _REFERENCE.search(text[max(0, m.start() - 80) : m.start()]):
            continue  # a section (4.1.2), a reference
        after, before = text[m.end() : m.end() + 6], text[max(0, m.start() - 12) : m.start()]
        if (
            m.group(0).startswith("0.")
            or _DECIMAL_AFTER.match(after)
            and not after.lstrip().startswith(("задач", "варіант"))
            or _DECIMAL_BEFORE.search(before)
        ):
            found.append(m.group(0))
    return found + _E_NOTATION.findall(text)


def _disagreements(text: str) -> list[str]:
    found = [m.group(0) for m in _BRACKETED_ENDING.finditer(text)]
    for m in _NUMERAL.finditer(text):
        number = m.group(1) + (m.group(2) or "")
        for words in ((m.group(3), m.group(4)), (m.group(3), None)):
            written = " ".join(w for w in words if w)
            phrase = _FORMS.get(written)
            if phrase is not None:
                if agreeing(number, phrase) != written:
                    found.append(f"{number} {written}")
                break
    return found


def defects(text: str, *, math: bool = False) -> list[tuple[str, str]]:
    """Every defect of ``text`` as ``(kind, what)``: English words, decimal points and e-notation, a hyphen-minus
    before a number, internal names, programmer's syntax, TeX outside math, a numeral disagreeing with its noun.
    With ``math``, ``text`` is TeX (inside ``$…$``): only a decimal point is looked for."""
    if math:
        return [("decimal-point", m) for m in re.findall(r"(?<![\w.])\d+\.\d+", text)]
    found = [("english", w) for w in _english(text)]
    found += [("decimal-point", d) for d in _decimal_points(text)]
    found += [("hyphen-minus", m.group(0)) for m in _HYPHEN_MINUS.finditer(text)]
    found += [("identifier", m.group(0)) for m in _IDENTIFIER.finditer(_CODE.sub(" ", text))]
    found += [("code-syntax", m.group(0)) for m in _CODE_SYNTAX.finditer(text)]
    found += [("raw-tex", m.group(0)) for m in _RAW_TEX.finditer(text)]
    found += [("numeral-agreement", d) for d in _disagreements(text)]
    return found


def without_echo(text: str, typed=()) -> str:
    """``text`` less what a person typed, quoted back in «…» (whole, a part, or its start cut with «…»)."""
    pieces = [str(t) for t in typed if str(t)]

    def echo(m):
        quoted = m.group(1).rstrip("…").strip()
        return "«…»" if quoted and any(quoted in t or quoted in " ".join(t.split()) for t in pieces) else m.group(0)

    text = re.sub(r"«([^«»]*)»", echo, text)
    return re.sub(r"'([^']*)'", lambda m: "'…'" if m.group(1) and m.group(1) in pieces else m.group(0), text)


# --------------------------------------------------------------------- the reader can fail


@pytest.mark.parametrize(
    "kind, planted, near_miss",
    [
        (
            "english",
            "wrote 3 sheets to out",
            "Записано 3 аркуші в out.csv; python -m gyrolab list; --overwrite; 'solve'",
        ),
        ("english", "частота (hertz)", "sin β, tg α, Jₑ, Moodle, CSV, ID, GYROLAB_CACHE=off"),
        ("decimal-point", "наше 6.420·10²³ кг", "задача 2.12, §4.1.2, (4.9), задачі 1.1, 2.12 і 2.16; 6,420·10²³"),
        ("decimal-point", "наше 2.578e4", "наше 25\u00a0776"),
        ("hyphen-minus", "значення -2,02·10⁻¹¹", "−2,02·10⁻¹¹, KV-01, ЛА-31"),
        ("identifier", "величина theta_m, помилка A-2.12-1-theta_m, dcm[1,2]", "для_студентів, GYROLAB_CACHE_DIR, θₘ"),
        ("code-syntax", "H = J*Omega, l**2*m, sqrt(L/g), множник 10^4", "H = JΩ, l²m, √(L/g), «a·cos(b) + c²», 10⁴"),
        ("raw-tex", r"осі \xi_2, 6{,}420", "осі ξ₂, 6,420"),
        (
            "numeral-agreement",
            "3 студент(ів), 2 варіантів, 54 надрукованих відповідей, у 1,5 рази",
            "3 студенти, 2 варіанти, 1,5 раза, 21 бал",
        ),
    ],
)
def test_each_check_finds_its_planted_defect(kind, planted, near_miss):
    assert any(k == kind for k, _ in defects(planted)), defects(planted)
    assert [d for d in defects(near_miss) if d[0] == kind] == [], defects(near_miss)


def test_a_decimal_point_in_tex_is_found():
    assert defects(r"M = 6.420 \cdot 10^{23}", math=True) == [("decimal-point", "6.420")]
    assert defects(r"M = 6{,}420 \cdot 10^{23}", math=True) == []


# --------------------------------------------------------------------- the command line


def run(argv, typed=()) -> str:
    """What ``python -m gyrolab ARGV`` prints (stdout and stderr), less what was typed and quoted back."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        main([str(a) for a in argv])
    pieces = [piece for a in argv for piece in [str(a), *str(a).split(",")] if piece]
    return without_echo(out.getvalue() + err.getvalue(), pieces + list(typed))


def cli_defects(tmp_path) -> dict[str, list]:
    """The defects of every command's help, usage errors, a normal run and its data errors."""
    group = tmp_path / "group.csv"
    group.write_text("ПІБ;ID\nКоваленко Олена Петрівна;KV-01\nМельник Петро;KV-02\n", encoding="utf-8")
    bad = tmp_path / "bad.csv"
    bad.write_text("ПІБ;ID\nКоваль Анна;1\nМельник Петро;1\n", encoding="utf-8")
    out = tmp_path / "завдання"
    runs = {"--help": ["--help"], "(no command)": [], "bogus": ["bogus"]}
    for command in ("list", "solve", "formula", "assign", "student-edition", "grade", "cache"):
        runs[f"{command} --help"] = [command, "--help"]
    runs.update(
        {
            "list": ["list"],
            "solve 9.9": ["solve", "9.9"],
            "solve 2.12": ["solve", "2.12"],
            "solve 2.12 -v 99": ["solve", "2.12", "-v", "99"],
            "solve 1.1 -v Плутон": ["solve", "1.1", "-v", "Плутон"],
            "formula 4.9": ["formula", "4.9"],
            "formula 2.19": ["formula", "2.19"],
            "formula 7.7": ["formula", "7.7"],
            "formula 2.19 --section 9": ["formula", "2.19", "--section", "9"],
            "formula": ["formula"],
            "assign": ["assign", group, "-t", "1.1,2.12", "-s", "1", "-o", out],
            "assign again": ["assign", group, "-t", "1.1,2.12", "-s", "1", "-o", out],
            "assign bad group": ["assign", bad, "-t", "1.1", "-s", "1", "-o", tmp_path / "o2"],
            "assign no group": ["assign", tmp_path / "nowhere.csv", "-t", "1.1", "-s", "1", "-o", tmp_path / "o3"],
            "assign unknown task": ["assign", group, "-t", "1.1,9.9", "-s", "1", "-o", tmp_path / "o4"],
            "assign twice": ["assign", group, "-t", "1.1,1.1", "-s", "1", "-o", tmp_path / "o5"],
            "assign bad seed": ["assign", group, "-t", "1.1", "-s", "сім", "-o", tmp_path / "o6"],
            "assign empty task": ["assign", group, "-t", "1.1,", "-s", "1", "-o", tmp_path / "o7"],
            "assign no --out": ["assign", group, "-t", "1.1", "-s", "1"],
            "grade no record": ["grade", tmp_path, "--assignment", tmp_path / "o3", "--out", tmp_path / "g1"],
            "grade into the submissions": ["grade", tmp_path, "--assignment", out, "--out", tmp_path / "g2"],
        }
    )
    found = {}
    env = {"GYROLAB_CACHE": "on", "GYROLAB_CACHE_DIR": str(tmp_path / "кеш"), "COLUMNS": "100"}
    with pytest.MonkeyPatch.context() as mp:
        for k, v in env.items():
            mp.setenv(k, v)
        for label, argv in runs.items():
            found[label] = defects(run(argv).replace(str(tmp_path), "ТЕКА"))
        for label, argv in {"cache": ["cache"], "cache --clear": ["cache", "--clear"]}.items():
            found[label] = defects(run(argv).replace(str(tmp_path), "ТЕКА"))
        mp.setenv("GYROLAB_CACHE", "off")
        found["cache off"] = defects(run(["cache"]))
        found["cache off --clear"] = defects(run(["cache", "--clear"]))
        mp.setenv("GYROLAB_CACHE", "може")
        found["cache switch"] = defects(run(["cache"], typed=["може"]))  # the value, typed into the environment
    out2, err2 = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out2), contextlib.redirect_stderr(err2):
        main(["solve", "2.2", "-v", "1"])
    symbolic = out2.getvalue().split("Символьні результати:", 1)[
        1
    ]  # what the command line writes itself (the view: views' tests)
    found["solve 2.2 symbolic results"] = defects(symbolic)
    return {label: d for label, d in found.items() if d}


def test_the_command_line_writes_ukrainian(tmp_path):
    assert cli_defects(tmp_path) == {}


def test_a_planted_defect_in_the_command_line_is_found(tmp_path, monkeypatch):
    monkeypatch.setattr(cli, "counted", lambda n, phrase: f"{n} варіантів")  # a hand-made plural: «1 варіантів»
    found = cli_defects(tmp_path)
    assert ("numeral-agreement", "1 варіантів") in found["list"]


def test_argparse_speaks_ukrainian_in_usage_help_and_errors(capsys):
    for argv in ([], ["bogus"], ["solve"], ["assign", "g.csv"], ["--help"], ["grade", "--help"], ["list", "--bogus"]):
        main(argv)
    out, err = capsys.readouterr()
    text = out + err
    for english in (
        "usage:",
        "error:",
        "the following arguments",
        "show this help",
        "positional arguments",
        "options:",
        "invalid choice",
        "unrecognized arguments",
    ):
        assert english not in text
    assert "незрозумілі аргументи: --bogus" in text  # argparse writes this one in parse_args, not parse_known_args
    assert "використання: python -m gyrolab" in text and "показати цю довідку й завершити роботу" in text
    assert "бракує обов’язкових аргументів: ЗАДАЧА" in text and "немає такого вибору: «bogus»" in text


def test_argparse_is_english_again_outside_our_parser(capsys):
    """The catalogue is the parser's, not the process's: another parser (pytest's own) keeps its language."""
    main(["bogus"])
    capsys.readouterr()
    parser = argparse.ArgumentParser(prog="інший")
    assert parser.format_usage().startswith("usage: інший")


def _argparse_messages() -> list[tuple[str, str | None]]:
    """Every message the running Python's argparse passes to gettext: (msgid, msgid_plural)."""
    with open(argparse.__file__, "rb") as f:
        found = []
        for _, function, message, _ in extract_python(f, {"_": None, "ngettext": (1, 2)}, [], {}):
            if isinstance(message, tuple):
                found.append((message[0], message[1]))
            elif message is not None:
                found.append((message, None))
    return found


def test_the_catalogue_translates_every_message_of_this_pythons_argparse():
    """A Python whose argparse says something new fails here, instead of printing it in English."""
    with open(argparse_uk.CATALOGUE, "rb") as f:
        catalog = read_po(f, locale="uk")
    translated = {(m.id if isinstance(m.id, str) else m.id[0]): m for m in catalog if m.id}
    missing = [msgid for msgid, _ in _argparse_messages() if msgid not in translated or not translated[msgid].string]
    assert missing == []
    assert not [m.id for m in catalog if m.fuzzy and m.id]


def test_every_translation_takes_the_arguments_of_its_message():
    """Each translated message formats with what argparse gives its English one (the same %-placeholders)."""
    t = argparse_uk.translations()
    for msgid, plural in _argparse_messages():
        names = re.findall(r"%\((\w+)\)[rsd]", msgid)
        args = {n: "x" for n in names} if names else ("x",) * len(re.findall(r"%[rsd]", msgid))
        english = msgid % args if args else msgid
        for n in (1, 2, 5) if plural else (None,):
            shown = t.ngettext(msgid, plural, n) if plural else t.gettext(msgid)
            assert shown != msgid, msgid
            assert (shown % args if args else shown) and english, msgid
    assert t.ngettext("expected %s argument", "expected %s arguments", 1) % 1 == "після параметра потрібне 1 значення"
    assert t.ngettext("expected %s argument", "expected %s arguments", 3) % 3 == "після параметра потрібні 3 значення"
    assert t.ngettext("expected %s argument", "expected %s arguments", 11) % 11 == "після параметра потрібно 11 значень"


def test_a_missing_translation_is_found(tmp_path, monkeypatch):
    """The completeness check can fail: a catalogue without «usage: » misses it."""
    text = argparse_uk.CATALOGUE.read_text(encoding="utf-8").replace('msgid "usage: "\nmsgstr "використання: "\n', "")
    planted = tmp_path / "argparse.po"
    planted.write_text(text, encoding="utf-8")
    with open(planted, "rb") as f:
        catalog = read_po(f, locale="uk")
    assert "usage: " not in {m.id for m in catalog} and "usage: " in {m for m, _ in _argparse_messages()}


# --------------------------------------------------------------------- the files a teacher opens

#: Tasks whose course texts are the book's notation (see the module docstring): numbers with an erratum, a word, a
#: symbolic task, a single variant, a period in days.
TASKS = ["1.1", "2.12", "4.1", "2.1", "1.3", "2.16"]


class _Text(HTMLParser):
    """The text of a page as a reader sees it, less subscripts and superscripts (a symbol's parts: m<sub>bc</sub>)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.parts, self.skip = [], 0

    def handle_starttag(self, tag, attrs):
        if tag in ("style", "script", "sub", "sup"):
            self.skip += 1
        self.parts += [f"\n{v}\n" for k, v in attrs if k == "title" and v]  # a tooltip is read too
        self.parts.append("\n")

    def handle_endtag(self, tag):
        if tag in ("style", "script", "sub", "sup"):
            self.skip -= 1
        self.parts.append("\n")

    def handle_data(self, data):
        if not self.skip:
            self.parts.append(data)


def html_text(page: str) -> str:
    reader = _Text()
    reader.feed(page)
    return "".join(reader.parts)


def markdown_defects(text: str) -> list:
    """Markdown: its math (``$…$``) judged as TeX, code (fenced blocks and ```…``` spans: commands to copy) left
    out, the rest as text (markup and escapes taken off)."""
    found = []
    text = re.sub(r"(?ms)^[ \t]*```.*?^[ \t]*```[ \t]*$", " ", text)  # a command to copy is code, not prose
    text = re.sub(r"`[^`\n]+`", " ", text)
    for formula in re.findall(r"\$([^$]+)\$", text):
        found += defects(formula, math=True)
    prose = re.sub(r"\$[^$]+\$", " ", text)
    prose = re.sub(r"\\([\\`*_\[\]<>$|~&#])", r"\1", prose.replace("**", " "))
    return found + defects(prose)


_SPREADSHEET_NUMBER = re.compile(r"-?\d+(?:,\d+)?(?:E[-+]\d+)?")


def csv_defects(text: str) -> list:
    """A CSV file, cell by cell; a cell holding only a number is the spreadsheet's number, not text."""
    found = []
    for row in csv.reader(io.StringIO(text.lstrip("\ufeff")), delimiter=";"):
        for cell in row:
            if not _SPREADSHEET_NUMBER.fullmatch(cell.strip()):
                found += defects(spreadsheet.spreadsheet_value(cell))
    return found


def _graded(tmp_path, out):
    """Grade the assignment in ``out``: the first student's chapter 2 notebook with answers (a right one, an
    erratum's value, one without its unit, an unreadable one), a broken notebook and a stray file."""
    subs = tmp_path / "здані"
    subs.mkdir()
    nb = json.loads(next((out / STUDENTS_FOLDER).glob("01_*/chapter2.ipynb")).read_text(encoding="utf-8"))
    answer_key = AnswerKey(tasks=record_tasks(read_assignment(out)))  # a fresh variant's answers too
    for cell in nb["cells"]:
        meta = cell["metadata"].get("gyrolab", {})
        if meta.get("role") == "check":
            answers = {
                a.name: {"typed": typed, "status": "?"}
                for a, typed in zip(
                    answer_key.checkable(meta["task"], meta["variant"]), ["1111 Гц", "0,48 ″", "159", "abc"]
                )
            }
            cell["outputs"] = [
                {
                    "output_type": "display_data",
                    "metadata": {},
                    "data": {
                        ANSWERS_MIME: {
                            "format": 1,
                            "task": meta["task"],
                            "variant": meta["variant"],
                            "answers": answers,
                        }
                    },
                }
            ]
    (subs / "a.ipynb").write_text(json.dumps(nb), encoding="utf-8")
    (subs / "bad.ipynb").write_text("{", encoding="utf-8")
    (subs / "readme.txt").write_text("x", encoding="utf-8")
    graded = tmp_path / "оцінки"
    assert main(["grade", str(subs), "--assignment", str(out), "--out", str(graded)]) == 0
    return graded


def files_defects(tmp_path, capsys, fresh: bool = False) -> dict[str, list]:
    """The defects of every file ``assign`` (with fresh variants, ``fresh``) and ``grade`` write, by file."""
    group = parse_group("ПІБ\nКоваленко Олена Петрівна\nМельник Петро\nШевчук Ірина\n")  # no IDs: the gradebook says so
    out = tmp_path / "завдання"
    write_assignment(assign_variants(group, TASKS, 1, fresh=fresh), out)
    graded = _graded(tmp_path, out)
    capsys.readouterr()
    found: dict[str, list] = {}
    for path in sorted(p for p in [*out.rglob("*"), *graded.rglob("*")] if p.is_file() and not p.name.startswith(".")):
        if path.suffix == ".xlsx":  # a workbook: its text cells, as the spreadsheet shows them
            import openpyxl  # deferred: only this file type needs it

            rows = openpyxl.load_workbook(path, read_only=True).active.iter_rows(values_only=True)
            cells = [c for row in rows for c in row if isinstance(c, str)]
            found[path.name] = [x for c in cells if not _SPREADSHEET_NUMBER.fullmatch(c) for x in defects(c)]
            continue
        if path.suffix == ".pdf":  # the group's picture for print: its text, as pdftotext reads it
            text = subprocess.run(["pdftotext", str(path), "-"], capture_output=True, text=True, check=True).stdout
            found[path.name] = defects(text)
            continue
        text = path.read_text(encoding="utf-8-sig")
        if path.suffix == ".md":
            found[path.name] = markdown_defects(text)
        elif path.suffix == ".html":
            found[path.name] = defects(html_text(text))
        elif path.suffix == ".csv":
            found[path.name] = csv_defects(text)
        elif path.suffix == ".ipynb":
            d = []
            for cell in json.loads(text)["cells"]:
                source = "".join(cell["source"])
                if cell["cell_type"] == "markdown":
                    d += markdown_defects(source)
                else:  # the comments, the student's to read; the code is Python
                    d += [x for line in source.splitlines() if "#" in line for x in defects(line.split("#", 1)[1])]
            found[f"{path.parent.name}/{path.name}"] = d
    return {name: d for name, d in found.items() if d}


def test_the_files_a_teacher_opens_are_ukrainian(tmp_path, capsys):
    assert files_defects(tmp_path, capsys) == {}


def test_the_files_of_fresh_variants_are_ukrainian(tmp_path, capsys):
    """``assign --fresh-variants``: the labels with their data («ф1 (J = 4·10⁻⁴ кг·м², …)»), the key without the
    book's answer, the notebooks' self-check calls with their data, the gradebook of fresh variants."""
    assert files_defects(tmp_path, capsys, fresh=True) == {}


def test_a_planted_defect_in_the_files_is_found(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(
        key, "KEY_COLUMNS", ("no", "name", "id", "task", "variant", "quantity", "ours", "unit", "printed", "erratum")
    )
    monkeypatch.setattr(
        gradebook, "counted", lambda n, phrase: f"{n} студент(ів)" if phrase == "студент" else f"{n} {phrase}"
    )
    found = files_defects(tmp_path, capsys)
    assert ("english", "printed") in found["key.csv"] and ("english", "name") in found["key.csv"]
    assert any(k == "numeral-agreement" for k, _ in found["gradebook.html"])


# --------------------------------------------------------------------- the self-check


def _corpus(a) -> list[str]:
    """What a student may type for answer ``a``: right and wrong values in several units and forms, junk."""
    junk = ["", "abc", "1e999999 Гц", "833 Гц**9**9**9", "(" * 40 + ")" * 40, "x" * 300, "1,2,3", "10^10^10", "--5"]
    if a.kind == "number":
        value = float(a.printed.value) if a.printed is not None and hasattr(a.printed, "value") else 1.0
        return junk + [
            f"{a.ours_text} {a.unit_text}",
            a.ours_text,
            f"{a.ours_text} м",
            f"{a.ours_text} Гц",
            f"{a.ours_text} рад/с",
            f"{a.ours_text} фут",
            f"{a.ours_text} degC",
            f"{value * 10:g} {a.unit_text}",
            f"-{a.ours_text} {a.unit_text}",
            f"{value * 2:g} {a.unit_text}",
            "1 " + a.unit_text,
            f"{a.ours_text} 1/с",
        ]
    if a.kind == "expression":
        text = a.ours_text
        return junk + [text, sp.sstr(a.ours), f"−({text})", "sin(x)", "sin(α, β)", "sin β²", "os", "0,5", "2*", "sin"]
    return junk + ["Гориз.", "верт", "не знаю"]


#: The tasks and variants whose self-check messages are read: numbers (with errata, a frequency, angular
#: velocities in с⁻¹, days), words, expressions.
SELF_CHECKED = [
    ("2.12", "1"),
    ("4.1", "2"),
    ("1.1", "earth"),
    ("2.16", "1"),
    ("2.10", "1"),
    ("2.1", "1"),
    ("2.2", "1"),
    ("2.8", "1"),
]


def self_check_defects(pairs=SELF_CHECKED) -> dict[str, list]:
    """The defects of every message of the self-check for the corpus (its echo of what was typed taken off), the
    record's summary and the boxes' hints."""
    found: dict[str, list] = {}
    for task, variant in pairs:
        for a in checkable_answers(task, variant):
            for typed in _corpus(a):
                message = check_answer(task, variant, a.name, typed).message
                d = defects(without_echo(message, [typed]))
                if d:
                    found[f"{task} {a.name} «{typed[:30]}»: {message[:120]}"] = d
        box = self_check(task, variant=variant, fixed=True, notebook="no-such-notebook.ipynb")
        box.text.value = "1"
        texts = [
            box.record_bundle["text/plain"],
            box.note or "",
            box.text.placeholder,
            box._repr_mimebundle_()["text/markdown"],
        ]
        for text in texts:
            d = defects(text)
            if d:
                found[f"{task} box: {text[:80]}"] = d
    return found


def test_the_self_check_speaks_ukrainian_for_any_answer():
    assert self_check_defects() == {}


def test_a_planted_defect_in_the_self_check_is_found(monkeypatch):
    monkeypatch.setitem(
        verdict_module._WORDS, Verdict.NO_UNIT, "no unit"
    )  # the box below records «1», a number without its unit
    monkeypatch.setattr(answer_check, "number_slip", lambda *args, **kw: Slip("decade", "", "(множник 10^1)"))
    found = self_check_defects([("2.12", "1")])
    assert any(("english", "unit") in d for d in found.values())  # the record's summary names the verdicts
    assert any(k == "code-syntax" and "^" in what for d in found.values() for k, what in d)  # «10^1», not «10¹»


# --------------------------------------------------------------------- the judge: what the editor found


def test_an_angular_velocity_given_in_hertz_is_a_wrong_unit():
    """U15: ω₁ of 4.1 is in с⁻¹; «0,0078 Гц» (the same number in hertz, which pint takes for с⁻¹) is not right."""
    a = checkable_answers("4.1", "4")[0]
    assert a.name == "omega_1"
    r = check_answer("4.1", "4", "omega_1", f"{a.ours_text.replace('.', ',')} Гц")
    assert r.status == "wrong_unit" and "ω = 2πf" in r.message
    assert check_answer("4.1", "4", "omega_1", f"{a.ours_text.replace('.', ',')} с⁻¹").ok
    assert check_answer("4.1", "4", "omega_1", f"{a.ours_text.replace('.', ',')} рад/с").ok
    assert check_answer("2.12", "1", "f", "833 1/с").ok  # a frequency in с⁻¹ is still a frequency


def test_a_decimal_comma_is_read_in_an_expression_as_in_a_number():
    """U16: «0,5» means the same in «0,5 Гц» and in «0,5(cos(β − γ) + cos(β + γ))»."""
    assert check_answer("2.1", "1", "dcm[1,1]", "0,5(cos(β − γ) + cos(β + γ))").ok
    assert check_answer("2.1", "1", "dcm[1,1]", "0.5(cos(β − γ) + cos(β + γ))").ok


def test_the_example_unit_is_the_tasks_own():
    """U4: «потрібна, наприклад, Дж», not the printed column's «10²⁹ кг·м²/с²»."""
    message = check_answer("1.1", "earth", "T", "2,11 Н").message
    assert message.endswith("(потрібна, наприклад, Дж).") and "10²⁹" not in message
    assert "1\u00a0значущу" not in check_answer("2.16", "1", "T_nut", "0,4 р.").message
