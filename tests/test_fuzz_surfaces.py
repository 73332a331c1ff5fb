"""Every public surface fuzzed: whatever a caller passes, the outcome is a correct result or a one-line error.

* task numbers and variants of any type (``get_task``, ``Task.check_variant``, ``Task.solve``, ``view``, ``picker``,
  ``check_answer``): a result, or a ``ValueError``/``TypeError`` on one line that names what is allowed and repeats at
  most a short part of what it was given;
* overrides of given data (``Task.solve(variant, overrides)``): keys and values of any type, quantities of any unit
  (offset units such as °C included), arrays — a correct solution or such an error;
* the command line (``main(argv)`` and a few real ``python -m gyrolab`` processes): exit status 0, 1 or 2, on 1
  exactly one line ``python -m gyrolab: помилка: …``, never a traceback — whatever the arguments, the locale, the output
  encoding, a reader that goes away early or an output that cannot be written;
* the derivation cache (``GYROLAB_CACHE``, ``GYROLAB_CACHE_DIR``): the result computed and right whatever the switch
  says, the directory is (a file, unwritable, a long or odd path) or its entries hold (garbage, torn, another pickle
  protocol); ``cache`` and ``cache --clear`` print a correct listing or one line;
* every notebook ``student-edition`` writes is valid.

Covered elsewhere and not repeated here: the group list and the sheets and keys written from it
(tests/test_assign.py, tests/test_output.py), self-check text (tests/test_selfcheck_hostile.py), formulas and given
data with random magnitudes (tests/test_domains.py).  A defect the fuzzing found has a plain test below with the
example found ("Found: …"); each failed before its fix.
"""

import contextlib
import functools
import io
import json
import os
import pathlib
import pickle
import re
import subprocess
import sys
import tempfile
from datetime import timedelta

import nbformat
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gyrolab import all_tasks, get_task
from gyrolab.cli.commands import main
from gyrolab.core import cache
from gyrolab.core.folders import output_folder
from gyrolab.core.formula import all_finite
from gyrolab.core.task import Solution, Task
from gyrolab.core.units import Q_
from gyrolab.course.registry import is_book_task
from gyrolab.present.captions import variant_title
from gyrolab.present.rendering import Rendering, view
from gyrolab.present.views import ComparisonTable, SolutionView
from gyrolab.present.widgets import VariantPicker, picker
from gyrolab.teach.passes import student_edition
from gyrolab.teach.typed.judge import CheckResult
from gyrolab.teach.typed.key import check_answer

ROOT = pathlib.Path(__file__).resolve().parent.parent
TASK_IDS = tuple(t.id for t in all_tasks())
#: Tasks whose solve takes a fraction of a second without the cache (3.4–3.6 derive for about a second).
FAST = tuple(t for t in TASK_IDS if t not in ("3.4", "3.5", "3.6"))
#: What an error message may be long at most: the allowed values it lists and a short part of the input.
MAX_MESSAGE = 800
PREFIX = "python -m gyrolab: помилка: "


def check_error(exc: BaseException, *allowed: str) -> str:
    """A ValueError or TypeError on one line, of bounded length, naming what is allowed (one of ``allowed``)."""
    assert isinstance(exc, (ValueError, TypeError)), f"{type(exc).__name__}: {exc}"
    message = str(exc)
    assert message and len(message.splitlines()) == 1 and "\r" not in message, repr(message)
    assert len(message) <= MAX_MESSAGE, f"{len(message)} characters: {message[:200]}…"
    assert not allowed or any(a in message for a in allowed), message
    return message


# ---------------------------------------------------------------------------------------- what a caller may pass


class _Unprintable:
    """An object whose str() fails: what is refused must not be turned into text first."""

    def __str__(self):
        raise RuntimeError("str() called on a value that should have been refused by its type")


TEXT = st.text(st.characters(blacklist_categories=("Cs",)), max_size=12)
LONG = st.builds(
    lambda s, n: s * n, st.sampled_from(["x", "1.1", "Я", " ", "\n", "\u2028", "'"]), st.integers(300, 5000)
)


def anything(*near) -> st.SearchStrategy:
    """Any value a caller might pass: the right ones and near misses (``near``), any text, numbers of every kind,
    None, bytes, containers, objects."""
    real = st.sampled_from(near) if near else st.nothing()
    return st.one_of(
        real,
        real.map(lambda s: f" {s}\n"),
        real.map(str.upper),
        real.map(lambda s: s + "0"),
        real.map(lambda s: float(s) if s.replace(".", "", 1).isdigit() else s),
        TEXT,
        LONG,
        st.text(st.characters(min_codepoint=0xD800, max_codepoint=0xDFFF), min_size=1, max_size=2),
        st.integers(),
        st.integers(0, 20),
        st.floats(),
        st.sampled_from([1.1, 2.1, 2.10, 4.9, 2.12]),
        st.booleans(),
        st.none(),
        st.binary(max_size=6),
        st.lists(st.integers(), max_size=2),
        st.dictionaries(TEXT, st.integers(), max_size=2),
        st.tuples(TEXT),
        st.builds(object),
        st.builds(_Unprintable),
        st.just(np.float64(1.1)),
        st.just(np.int64(1)),
        st.just(np.str_("1")),
        st.just(np.array(["1", "2"])),
        st.complex_numbers(max_magnitude=10),
    )


@settings(max_examples=200, deadline=timedelta(seconds=2), suppress_health_check=[HealthCheck.too_slow])
@given(anything(*TASK_IDS))
def test_any_task_number(value):
    try:
        task = get_task(value)
    except (ValueError, TypeError) as exc:
        message = check_error(exc, "known:", "must be a string")
        assert not (isinstance(value, str) and value.strip() in TASK_IDS), message
        return
    assert isinstance(value, str) and task.id == value.strip()  # never another task than the one named


@settings(max_examples=200, deadline=timedelta(seconds=2), suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(all_tasks()), st.data())
def test_any_variant(task, data):
    value = data.draw(anything(*task.variants, *task.variant_labels.values()))
    try:
        variant = task.check_variant(value)
    except (ValueError, TypeError) as exc:
        check_error(exc, "choose one of", "must be a string or an integer")
        return
    key = str(value).strip()
    assert variant in task.variants and (key == variant or key.lower() == task.variant_labels[variant].lower())


@settings(max_examples=120, deadline=timedelta(seconds=5), suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["1.1", "1.3", "2.1", "2.12", "4.2"]), st.data())
def test_any_variant_solved_shown_and_picked(task_id, data):
    task = get_task(task_id)
    value = data.draw(anything(*task.variants, *task.variant_labels.values()))
    how = data.draw(st.sampled_from(["solve", "view", "view of the object", "picker"]))
    if value is None and how.startswith("view"):
        return  # view(render, task) with no variant is a view of the whole task: SolutionView needs a solution
    try:
        if how == "solve":
            shown = task.solve(value)
        elif how == "picker":
            shown = picker(task_id, initial=value)
        else:
            shown = view(SolutionView, task_id if how == "view" else task, value)
    except (ValueError, TypeError) as exc:
        check_error(exc, "choose one of", "must be a string or an integer")
        return
    variant = task.check_variant(value if value is not None else task.variants[0])
    if how == "solve":
        assert isinstance(shown, Solution) and (shown.task_id, shown.variant) == (task_id, variant)
    elif how == "picker":
        assert isinstance(shown, VariantPicker) and shown.variant == variant and shown.error is None
    else:
        assert isinstance(shown, Rendering) and repr(shown).startswith(
            f"Задача {task_id} — {variant_title(task, variant)}"
        )


@settings(max_examples=200, deadline=timedelta(seconds=5), suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_any_task_and_variant_shown_by_view_and_picker(data):
    """The task argument itself of any type: by number, as an object, or neither."""
    task = data.draw(st.one_of(anything(*FAST), st.sampled_from(FAST).map(get_task)))
    how = data.draw(st.sampled_from(["view", "comparison", "picker"]))
    valid = isinstance(task, Task) or (isinstance(task, str) and task.strip() in TASK_IDS)
    try:
        if how == "picker":
            shown = picker(task)
        elif how == "view":
            shown = view(SolutionView, task, data.draw(st.sampled_from(["1", 1])))
        else:
            shown = view(ComparisonTable, task)
    except (ValueError, TypeError) as exc:
        check_error(exc, "known:", "must be a string", "choose one of")
        assert not valid or how == "view"  # variant "1" of a task whose variants are named
        return
    assert valid
    expected = task if isinstance(task, Task) else get_task(task)
    if how == "picker":
        assert shown.task is expected and shown.error is None
    else:
        assert isinstance(shown, Rendering) and repr(shown).startswith(f"Задача {expected.id}")


@settings(max_examples=200, deadline=timedelta(seconds=5), suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_any_arguments_to_check_answer(data):
    task_id = data.draw(st.one_of(anything("1.1", "2.1", "2.10", "2.12"), st.sampled_from(FAST)))
    known = get_task(task_id) if isinstance(task_id, str) and task_id.strip() in TASK_IDS else None
    variant = data.draw(anything(*known.variants) if known else anything("1", "earth"))
    quantity = data.draw(anything(*(q.name for q in known.quantities)) if known else anything("f", "dcm[1,2]"))
    try:
        result = check_answer(task_id, variant, quantity, "1")
    except (ValueError, TypeError) as exc:
        check_error(exc, "known:", "must be a string", "choose one of", "answers:", "free text")
        return
    assert isinstance(result, CheckResult) and isinstance(result.message, str)
    assert known is not None and isinstance(quantity, str)


# --- found by the fuzzing: task numbers and variants ------------------------------------------------------------


def test_a_float_task_number_is_refused_not_read_as_another_task():
    """Found: get_task(2.10) gave task 2.1 (str(2.10) == "2.1"); view, picker, assign and check_answer with it too."""
    with pytest.raises(TypeError, match=r"^a task number must be a string such as '2\.10'"):
        get_task(2.10)
    assert not is_book_task(2.10)  # was True: the number of task 2.1
    with pytest.raises(TypeError, match="must be a string"):
        check_answer(2.10, "1", "M", "1")
    with pytest.raises(TypeError, match="must be a string"):
        get_task(_Unprintable())  # was the RuntimeError of its str()


@pytest.mark.parametrize("call", [lambda v: view(SolutionView, v, "1"), lambda v: view(ComparisonTable, v), picker])
def test_view_and_picker_of_something_that_is_no_task_say_what_is_allowed(call):
    """Found: view(SolutionView, 1.1, "1") and picker(None) raised AttributeError:
    'float' object has no attribute 'solve'."""
    for value in (1.1, None, b"1.1"):
        with pytest.raises(TypeError, match="a task number must be a string"):
            call(value)


def test_a_long_task_number_or_variant_is_not_repeated_in_full():
    """Found: get_task("x" * 10000) and check_variant("x" * 10000) repeated all 10000 characters in their message."""
    for call in (get_task, get_task("1.1").check_variant):
        with pytest.raises(ValueError) as info:
            call("x" * 10000)
        check_error(info.value)


def test_check_answer_refuses_an_answer_name_that_is_no_string():
    """Found: check_answer("2.12", "1", np.array(["f", "g"]), "1") raised numpy's "truth value … is ambiguous"."""
    with pytest.raises(
        TypeError,
        match=r"^the answer's name must be a string such as 'f' or 'dcm\[1,2\]' \(checkable_answers lists them\), "
        r"got ndarray",
    ):
        check_answer("2.12", "1", np.array(["f", "g"]), "1")
    with pytest.raises(TypeError, match="the answer's name must be a string"):
        check_answer("2.12", "1", _Unprintable(), "1")


# ------------------------------------------------------------------------------------------------------- overrides

OVERRIDE_TASKS = ("1.1", "1.3", "2.8", "2.10", "2.12", "2.15", "4.2", "4.9", "4.14")
UNITS = [
    "m",
    "km",
    "ft",
    "kg",
    "g",
    "s",
    "min",
    "day",
    "rad",
    "deg",
    "arcsec",
    "degC",
    "degF",
    "kelvin",
    "delta_degC",
    "",
    "percent",
    "1/s",
    "rpm",
    "Hz",
    "deg/hour",
    "N",
    "N*m",
    "N*m*s",
    "m/s",
    "m/s^2",
    "kg*m^2",
    "kg/m^3",
    "N/m",
]


@functools.cache
def _base(task_id: str) -> Solution:
    task = get_task(task_id)
    return task.solve(task.variants[0])


def _magnitudes():
    return st.one_of(
        st.floats(),
        st.integers(-(10**6), 10**6),
        st.sampled_from([0, -0.0, 10**400, 2**1100, 1e-320]),
        st.complex_numbers(max_magnitude=1e3, allow_nan=False),
        st.lists(st.floats(-1e3, 1e3, allow_nan=False), max_size=3).map(np.array),
    )


def _override_values():
    return st.one_of(
        st.builds(Q_, _magnitudes(), st.sampled_from(UNITS)),
        st.none(),
        TEXT,
        st.integers(),
        st.floats(),
        st.lists(st.integers(), max_size=2),
        st.just(np.arange(3)),
        st.builds(object),
    )


@pytest.mark.parametrize(
    "value, message",
    [
        (Q_(np.array([]), "rad"), "must be a single number, as the task's own value is; got shape (0,)"),
        (Q_(np.array([1.0, 2.0]), ""), "must be a single number"),
        (Q_(1e-320, "rad"), "whose reciprocal is finite, got"),
        (Q_(2.0**512, "rad"), "cannot be evaluated at s ="),
    ],
)
def test_an_override_hypothesis_found_is_refused_by_name(value, message):
    """Task 4.2's distance ratio s (found by test_any_overrides): an empty array, a subnormal number, an overflow."""
    with pytest.raises(ValueError, match=re.escape(message)):
        get_task("4.2").solve("1", {"s": value})


@settings(max_examples=250, deadline=timedelta(seconds=3), suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(OVERRIDE_TASKS + ("2.1",)), st.data())
def test_any_overrides(task_id, data):
    task = get_task(task_id)
    symbols = [g.symbol for g in _base(task_id).given] or ["J"]
    keys = st.one_of(
        st.sampled_from(symbols),
        st.sampled_from(symbols).map(lambda s: s + "\n"),
        TEXT,
        LONG,
        st.integers(),
        st.none(),
        st.tuples(TEXT),
    )
    overrides = data.draw(
        st.one_of(
            st.dictionaries(keys, _override_values(), max_size=3),
            st.dictionaries(st.sampled_from(symbols), _override_values(), max_size=3),
            st.none(),
            TEXT,
            st.lists(st.tuples(TEXT, st.integers()), max_size=2),
            st.integers(),
            st.builds(object),
        )
    )
    try:
        solution = task.solve(task.variants[0], overrides)
    except (ValueError, TypeError) as exc:
        check_error(
            exc,
            "must be",
            "needs",
            "not allowed",
            "unknown given data",
            "wrong dimension",
            "symbolic",
            "not a finite real number",
            "no default domain",
            "cannot be evaluated",
        )
        return
    assert isinstance(solution, Solution) and solution.task_id == task_id
    given_values = {g.symbol: g.value for g in solution.given}
    for symbol, value in dict(overrides or {}).items():
        assert given_values[symbol] is value  # the override is what the solution used
    base = _base(task_id).results
    assert list(solution.results) == list(base)
    for name, result in solution.results.items():
        assert all_finite(result) and result.is_compatible_with(base[name]), (name, result)


def _compatible_units(q):
    return [
        u
        for u in UNITS + ["mm", "lb", "hour", "g*cm^2", "g/cm^3", "dyn", "km/h", "mrad", "turn"]
        if Q_(1, u).is_compatible_with(q)
    ]


@settings(max_examples=80, deadline=timedelta(seconds=3), suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(OVERRIDE_TASKS), st.data())
def test_an_override_in_another_unit_changes_nothing(task_id, data):
    """A given datum overridden by its own value in another unit (°C and ° against K and rad included) gives the same
    results: the units are converted, never dropped."""
    base = _base(task_id)
    given = data.draw(st.sampled_from(base.given))
    unit = data.draw(st.sampled_from(_compatible_units(given.value) or [str(given.value.units)]))
    other = given.value.to(unit)
    try:
        solution = get_task(task_id).solve(base.variant, {given.symbol: other})
    except ValueError as exc:  # only at a domain's edge, where the conversion rounds across it (90° in mrad)
        check_error(exc, "not allowed")
        assert not np.array_equal(other.to(given.value.units).magnitude, given.value.magnitude), str(exc)
        return
    for name, result in base.results.items():
        assert np.allclose(solution.results[name].to(result.units).magnitude, result.magnitude, rtol=1e-9, atol=0), name


# --- found by the fuzzing: overrides ------------------------------------------------------------------------------


@pytest.mark.parametrize("overrides", ["L", 1, ["L"], object()])
def test_overrides_that_are_no_mapping_say_what_they_must_be(overrides):
    """Found: solve("earth", "L") said "dictionary update sequence element #0 has length 1; 2 is required", and
    solve("earth", 1) "'int' object is not iterable"."""
    with pytest.raises(
        TypeError, match=r"^overrides of task 1\.1 must be a mapping of given data's symbols to pint quantities"
    ):
        get_task("1.1").solve("earth", overrides)


@pytest.mark.parametrize("task_id", ["1.1", "2.1"])
def test_an_override_key_that_is_no_string_says_what_it_must_be(task_id):
    """Found: solve("earth", {1: Q_(1, "m")}) said "sequence item 0: expected str instance, int found" (2.1:
    the same)."""
    task = get_task(task_id)
    with pytest.raises(
        TypeError,
        match=rf"^task {task_id}: an override's key must be the symbol of a given datum \(a string\), got int 1",
    ):
        task.solve(task.variants[0], {1: Q_(1, "m")})


def test_unknown_override_names_stay_on_one_line_and_short():
    """Found: an override named "L\\n" put a line break into the error;
    a name of 5000 characters was repeated in full."""
    for name in ("L\n", "z" * 5000):
        with pytest.raises(ValueError, match="overrides for unknown given data") as info:
            get_task("1.1").solve("earth", {name: Q_(1, "m")})
        check_error(info.value)
    with pytest.raises(
        ValueError, match=r"task 1\.1, overrides for unknown given data: 'L\\n' \(the given data: L, M,"
    ):
        get_task("1.1").solve("earth", {"L\n": Q_(1, "m")})
    with pytest.raises(ValueError, match=r"symbolic: it has no given data to override \(got 'J\\n'\)"):
        get_task("2.1").solve("1", {"J\n": 1})


@pytest.mark.parametrize("magnitude", [10**400, 2**1100, 10**5000], ids=["10^400", "2^1100", "10^5000"])
def test_an_integer_too_large_for_a_float_is_not_a_finite_value(magnitude):
    """Found: solve("earth", {"L": Q_(10**400, "m")}) raised OverflowError: int too large to convert to float; the
    message then repeated all 401 digits (and 10**5000 cannot even be printed)."""
    with pytest.raises(
        ValueError, match=r"^task 1\.1, L = .* is not allowed: it needs a finite value \(a length\)$"
    ) as info:
        get_task("1.1").solve("earth", {"L": Q_(magnitude, "m")})
    check_error(info.value)


# ------------------------------------------------------------------------------------------------ the command line

WORDS = [
    "list",
    "solve",
    "formula",
    "assign",
    "student-edition",
    "cache",
    "--clear",
    "--list",
    "--section",
    "--variant",
    "-v",
    "--tasks",
    "-t",
    "--seed",
    "-s",
    "--out",
    "-o",
    "--overwrite",
    "-h",
    "--help",
    "--",
    "-",
    "--var",
    "--sec",
    "-1",
    "7",
    "1.1",
    "2.12",
    "4.9",
    "1.4",
    "2.3.1",
    "1",
    "99",
    "Земля",
    "СЗГ",
    "1.1,2.12",
    "1.1,,2.8",
    "1e5",
    "group.csv",
    "missing.csv",
    "folder",
    "out",
    "book",
    ".",
]
#: Junk, but never an absolute path or one leading out of the fresh folder the command runs in.
JUNK = TEXT.filter(lambda s: "\x00" not in s and not s.startswith(("/", "~")) and ".." not in s)
ARG = st.one_of(st.sampled_from(WORDS), st.sampled_from(WORDS), JUNK, LONG)
ARGV = st.one_of(
    st.lists(ARG, max_size=7),
    st.tuples(st.sampled_from(WORDS[:6]), st.lists(ARG, max_size=6)).map(lambda t: [t[0], *t[1]]),
)


@contextlib.contextmanager
def _workdir(base: pathlib.Path):
    """A fresh folder as the current one, holding a group list, a folder and no 'missing.csv'; the cache off and every
    default location of it inside (so that nothing of the user's is ever read or cleared)."""
    with tempfile.TemporaryDirectory(dir=base) as tmp, pytest.MonkeyPatch.context() as mp:
        here = pathlib.Path(tmp)
        (here / "group.csv").write_text("ПІБ;№\nКоваль Анна;1\nМельник Петро;2\n", encoding="utf-8")
        (here / "folder").mkdir()
        mp.chdir(here)
        mp.setenv("HOME", str(here / "home"))
        mp.setenv("XDG_CACHE_HOME", str(here / "xdg"))
        mp.setenv("GYROLAB_CACHE_DIR", str(here / "cache"))
        mp.setenv("GYROLAB_CACHE", "off")
        yield here


def _quick_student_edition(out_dir, overwrite=False):
    """The student edition's folder checks and writing, with one small notebook instead of four (5 s each run)."""
    with output_folder(out_dir, overwrite=overwrite, protect=[ROOT / "book"], what="student-edition") as folder:
        folder.write("chapter0.ipynb", nbformat.writes(nbformat.v4.new_notebook()) + "\n")
    return folder.written


def _run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def check_outcome(code, out, err, argv=()):
    """0 (nothing on stderr), 2 (argparse's usage error) or 1 (one error line, nothing on stdout); never a traceback."""
    assert code in (0, 1, 2), (code, argv)
    assert "Traceback" not in err and "Exception ignored" not in err, err
    if code == 0:
        assert err == "", err
    elif code == 2:
        assert "використання: python -m gyrolab" in err and "помилка:" in err, err
    else:
        assert out == "" and err.count("\n") == 1 and err.endswith("\n") and err.startswith(PREFIX), err
        assert len(err) <= MAX_MESSAGE + len(PREFIX) + 1, f"{len(err)} characters: {err[:200]}…"


@settings(
    max_examples=150,
    deadline=timedelta(seconds=20),
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(ARGV)
def test_any_command_line(tmp_path_factory, monkeypatch, argv):
    monkeypatch.setattr(student_edition, "write_student_edition", _quick_student_edition)
    with _workdir(tmp_path_factory.getbasetemp()):
        code, out, err = _run(argv)
    check_outcome(code, out, err, argv)


@pytest.mark.parametrize("group", ["missing.csv", "folder", "group\x00.csv", "x" * 5000, "нема/групи.csv"])
def test_a_group_file_that_cannot_be_read_is_one_line(tmp_path, group):
    with _workdir(tmp_path):
        code, out, err = _run(["assign", group, "--tasks", "1.1", "--seed", "1", "--out", "out"])
        assert not pathlib.Path("out").exists()
    check_outcome(code, out, err)
    assert code == 1


def test_an_unreadable_group_file_is_one_line(tmp_path):
    with _workdir(tmp_path) as here:
        (here / "group.csv").chmod(0)
        code, out, err = _run(["assign", "group.csv", "--tasks", "1.1", "--seed", "1", "--out", "out"])
    check_outcome(code, out, err)
    assert code == 0 if os.geteuid() == 0 else "немає дозволу" in err  # root reads it anyway


# --- found by the fuzzing: the command line in-process ---------------------------------------------------------


@pytest.mark.parametrize("argv", [["list"], ["assign", "--help"]])
def test_an_output_encoding_without_cyrillic_escapes_what_it_cannot_show(monkeypatch, argv):
    """Found: with an ASCII stdout, `list` failed with exit status 1 ("'ascii' codec can't encode characters in position
    6-12"), `assign --help` with a traceback (its epilog names the column ПІБ), and `assign` reported the error after
    it had written every file, for the «для_студентів» its last line names."""
    expected = _run(argv)[1]
    raw = io.BytesIO()
    stream = io.TextIOWrapper(raw, encoding="ascii")
    monkeypatch.setattr(sys, "stdout", stream)
    assert main(argv) == 0
    stream.flush()
    assert raw.getvalue().decode("ascii") == expected.encode("ascii", "backslashreplace").decode("ascii")


def test_a_broken_stdout_that_is_no_file_is_a_quiet_stop(monkeypatch):
    """Found: a stdout that is not a file (a notebook's, a test's) and whose reader is gone made the handler of the
    broken pipe itself fail (io.UnsupportedOperation: fileno)."""

    class Gone(io.StringIO):
        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

    monkeypatch.setattr(sys, "stdout", Gone())
    assert main(["list"]) == 1


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs Linux's /dev/full")
def test_an_output_on_a_full_disk_is_one_error_line(monkeypatch, capsys):
    """Found: `python -m gyrolab solve 1.3 > /dev/full` printed its error line, then "Exception ignored in:
    <_io.TextIOWrapper name='<stdout>'…> OSError: [Errno 28] No space left on device" when Python flushed stdout at
    exit, and exited 120."""
    with open("/dev/full", "w", encoding="utf-8") as full:
        monkeypatch.setattr(sys, "stdout", full)
        code = main(["solve", "1.3"])
        full.flush()  # what the exit does: nothing is left to fail on
    assert code == 1 and capsys.readouterr().err == f"{PREFIX}на диску не залишилося місця\n"


def test_a_long_formula_number_or_section_is_not_repeated_in_full(capsys):
    """Found: `formula` and `formula 1.4 --section` repeated an argument of 5000 characters
    in full in the error line."""
    for argv in (["formula", "9" * 5000 + ".1"], ["formula", "x" * 5000], ["formula", "1.4", "--section", "x" * 5000]):
        code = main(argv)
        out, err = capsys.readouterr()
        check_outcome(code, out, err, argv)
        assert code == 1


# --- real processes: environment, encodings, readers that go away (each costs a second or two) ----------------------


def _environment(**extra) -> dict:
    """An ordinary shell's environment (PYTHONUNBUFFERED, if the caller has it, hides how output is buffered)."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONUNBUFFERED", "PYTHONIOENCODING", "LC_ALL", "LANG")}
    env.update(GYROLAB_CACHE="off", **extra)
    return env


def _process(argv, tmp_path, **extra):
    return subprocess.Popen(
        [sys.executable, "-m", "gyrolab", *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=tmp_path,
        env=_environment(**extra),
    )


def test_python_m_gyrolab_with_an_ascii_output(tmp_path):
    """Found: PYTHONIOENCODING=ascii (or a C locale without UTF-8 mode): `list` exited 1 with "'ascii' codec can't
    encode characters"; now what the encoding cannot show is written as \\u escapes."""
    proc = _process(["list"], tmp_path, PYTHONIOENCODING="ascii", LC_ALL="C")
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0 and err == b"", err
    text = out.decode("ascii")
    assert text.startswith("1.1   \\u041c\\u0430\\u044f\\u0442\\u043d\\u0438\\u043a")
    assert text == _run(["list"])[1].encode("ascii", "backslashreplace").decode("ascii")


def test_python_m_gyrolab_in_the_c_locale(tmp_path):
    """Python's UTF-8 mode in the C locale: Ukrainian as UTF-8 (C.UTF-8: the next test)."""
    proc = _process(["solve", "1.3"], tmp_path, LC_ALL="C", LANG="C")
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0 and err == b"", err
    assert out.decode("utf-8").startswith("Задача 1.3 — суцільна куля\nДано:")


def test_a_reader_that_goes_away_before_the_output_stops_it_quietly(tmp_path):
    """Found: `python -m gyrolab solve 1.3 | head -c 0` (a short output, written when the process ends) exited 120 with
    "Exception ignored in: <_io.TextIOWrapper name='<stdout>'…> BrokenPipeError: [Errno 32] Broken pipe"."""
    proc = _process(["solve", "1.3"], tmp_path)
    proc.stdout.close()  # before the process has started to write
    err = proc.stderr.read()
    assert proc.wait(timeout=120) == 1 and err == b"", err


def test_a_reader_that_takes_ten_bytes_and_goes(tmp_path):
    """`python -m gyrolab list | head -c 10`, in the C.UTF-8 locale."""
    proc = _process(["list"], tmp_path, LC_ALL="C.UTF-8", LANG="C.UTF-8")
    assert proc.stdout.read(10) == "1.1   Ма".encode()
    proc.stdout.close()
    err = proc.stderr.read()
    assert proc.wait(timeout=120) in (0, 1) and err == b"", err


def test_python_m_gyrolab_assign_a_folder(tmp_path):
    proc = _process(
        ["assign", str(tmp_path), "--tasks", "1.1", "--seed", "1", "--out", str(tmp_path / "out")], tmp_path
    )
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 1 and out == b""
    assert err.decode() == f"{PREFIX}{tmp_path}: це тека, а не файл\n"


# ------------------------------------------------------------------------------------------------------------ cache


def _counting():
    calls = []

    @cache.disk_cached
    def derive(n):
        calls.append(n)
        return ("x", n, n * n)

    return derive, calls


@contextlib.contextmanager
def _cache_at(base: pathlib.Path, directory, switch="on"):
    """The cache switched by ``switch`` at ``directory`` (a path, or a function of a fresh folder giving one), and
    every default location of it inside that folder."""
    with tempfile.TemporaryDirectory(dir=base) as tmp, pytest.MonkeyPatch.context() as mp:
        here = pathlib.Path(tmp)
        mp.setenv("HOME", str(here / "home"))
        mp.setenv("XDG_CACHE_HOME", str(here / "xdg"))
        mp.setenv("GYROLAB_CACHE", switch)
        mp.setenv("GYROLAB_CACHE_DIR", str(directory(here) if callable(directory) else directory))
        mp.setattr(cache, "_pruned", set())
        mp.setattr(cache, "_warned", set())
        try:
            yield here
        finally:
            with contextlib.suppress(OSError):  # an unwritable folder made by a test must not stop the clean-up
                for p in here.rglob("*"):
                    if p.is_dir() and not p.is_symlink():
                        p.chmod(0o700)


def check_cache_command(code, out, err) -> list[str]:
    """`cache`: a listing (a first line naming the folder, a line per namespace or "empty") or one error line."""
    check_outcome(code, out, err)
    lines = out.splitlines()
    if code == 0:
        assert lines[0].startswith(("Кеш виведень", "Вилучено ")) and all(
            line.startswith("  ") for line in lines[1:]
        ), out
        one_line = lines[0].startswith(("Вилучено ", "Кеш виведень вимкнено (GYROLAB_CACHE=off)"))
        assert one_line == (len(lines) == 1) and (
            one_line or lines[0].endswith(f"(поточна версія коду — розділ {cache.code_digest()[:20]})")
        )
    return lines


def _namespaces_on_disk(root: pathlib.Path) -> list:
    try:
        return [
            p for p in root.iterdir() if p.is_dir() and len(p.name) == 20 and set(p.name) <= set("0123456789abcdef")
        ]
    except OSError:
        return []


#: Names of a cache folder under a fresh one: any text, but never an absolute path or one leading out of it.
NAMES = st.one_of(
    st.text(st.characters(blacklist_characters="\x00", blacklist_categories=("Cs",)), min_size=1, max_size=20).filter(
        lambda s: not s.startswith("/") and ".." not in s
    ),
    st.sampled_from(
        ["..", "~", "~root", " ", "\n", "a\nb", "-", "*", "$HOME", "\udcff\udcfe", "é" * 130, "Я" * 200, "a/" * 400]
    ),
)


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow]
)
@given(
    name=NAMES,
    entry=st.one_of(st.none(), st.binary(max_size=40), st.integers(0, 60), st.integers(0, pickle.HIGHEST_PROTOCOL)),
    how=st.sampled_from(["garbage", "torn", "protocol"]),
)
def test_any_cache_directory_and_entry(tmp_path_factory, name, entry, how):
    """A derivation is computed and right wherever the cache is and whatever its entry holds;
    a foreign protocol is read."""
    with _cache_at(tmp_path_factory.getbasetemp(), lambda here: here / "c" / name) as here:
        derive, calls = _counting()
        assert derive(7) == ("x", 7, 49)
        entries = list((here / "c").rglob("*.pickle")) if (here / "c").is_dir() else []
        for path in entries:
            if how == "garbage" and isinstance(entry, bytes):
                path.write_bytes(entry)
            elif how == "torn" and isinstance(entry, int):
                path.write_bytes(path.read_bytes()[:entry])
            elif how == "protocol" and isinstance(entry, int) and entry <= pickle.HIGHEST_PROTOCOL:
                key, value = pickle.loads(path.read_bytes())
                path.write_bytes(pickle.dumps((key, value), protocol=entry))
        assert derive(7) == ("x", 7, 49)
        if how == "protocol" and entries and isinstance(entry, int) and entry <= pickle.HIGHEST_PROTOCOL:
            assert calls == [7]  # read back, not recomputed
        code, out, err = _run(["cache"])
        listing = check_cache_command(code, out, err)
        assert code == 1 or len(listing) == 1 + max(1, len(_namespaces_on_disk(here / "c" / name)))
        check_cache_command(*_run(["cache", "--clear"]))
        assert not _namespaces_on_disk(here / "c" / name)
        assert derive(7) == ("x", 7, 49)


@pytest.mark.parametrize(
    "where", ["a file", "inside a file", "unwritable", "long", "odd characters", "a link to nowhere"]
)
def test_a_cache_directory_that_cannot_hold_entries(tmp_path, where):
    def directory(here):
        (here / "file").write_text("not a folder")
        (here / "ro").mkdir(mode=0o500)
        (here / "dangling").symlink_to(here / "nowhere" / "at all")
        return {
            "a file": here / "file",
            "inside a file": here / "file" / "c",
            "unwritable": here / "ro" / "c",
            "long": here / "/".join(["d" * 250] * 20),
            "odd characters": here / " ;$`'\"\\\t*?[]{}Ґ😀 ",
            "a link to nowhere": here / "dangling",
        }[where]

    with _cache_at(tmp_path, directory):
        derive, _ = _counting()
        assert derive(3) == derive(3) == ("x", 3, 9)
        check_cache_command(*_run(["cache"]))
        check_cache_command(*_run(["cache", "--clear"]))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    switch=st.one_of(
        st.sampled_from(
            [
                "on",
                " ON ",
                "On\n",
                "TRUE",
                "yes",
                "1",
                "",
                "\t",
                "off",
                "OFF ",
                "0",
                "No",
                "maybe",
                "disabled",
                "офф",
                "2",
                "x" * 5000,
            ]
        ),
        st.text(st.characters(blacklist_characters="\x00", blacklist_categories=("Cs",)), max_size=8),
    )
)
def test_any_cache_switch(tmp_path_factory, switch):
    """Found: GYROLAB_CACHE=maybe made every derivation raise; now it is computed (and the cache not used), with a
    warning, and `cache` says what the switch may be."""
    with _cache_at(tmp_path_factory.getbasetemp(), lambda here: here / "c", switch=switch) as here:
        derive, calls = _counting()
        assert derive(5) == derive(5) == ("x", 5, 25)
        stored = list((here / "c").rglob("*.pickle")) if (here / "c").exists() else []
        on = switch.strip().lower() in ("", "on", "1", "true", "yes")
        assert len(calls) == (1 if on else 2) and bool(stored) == on
        code, out, err = _run(["cache"])
        check_cache_command(code, out, err)
        assert (code == 1) == (not on and switch.strip().lower() not in ("off", "0", "false", "no"))


# --- found by the fuzzing: the cache -----------------------------------------------------------------------------


def test_a_cache_directory_of_an_unknown_users_home(tmp_path, caplog):
    """Found: GYROLAB_CACHE_DIR=~nosuchuser/cache made every derivation raise RuntimeError ("Could not determine home
    directory."), and `python -m gyrolab cache` print a traceback."""
    with _cache_at(tmp_path, "~nosuch-gyrolab-user/cache"):
        derive, calls = _counting()
        assert derive(2) == derive(2) == ("x", 2, 4) and calls == [2, 2]
        assert "~nosuch-gyrolab-user" in caplog.text
        with pytest.raises(
            ValueError,
            match=r"^GYROLAB_CACHE_DIR '~nosuch-gyrolab-user/cache': there is no home folder of "
            r"user 'nosuch-gyrolab-user'",
        ):
            cache.cache_dir()
        code, out, err = _run(["cache"])
        check_outcome(code, out, err)
        assert code == 1 and "домашньої теки" in err


def test_a_misspelt_cache_switch_computes_with_a_warning(tmp_path, caplog):
    """Found: GYROLAB_CACHE=maybe made every derivation raise ValueError; the switch's own error stays for `cache`."""
    with _cache_at(tmp_path, tmp_path / "c", switch="maybe"):
        derive, _ = _counting()
        assert derive(2) == ("x", 2, 4)
        assert "GYROLAB_CACHE must be 'on' or 'off'" in caplog.text and "not used" in caplog.text
        with pytest.raises(ValueError, match="GYROLAB_CACHE must be 'on' or 'off'"):
            cache.cache_dir()


def test_a_cache_directory_with_a_line_break_is_listed_on_its_line(tmp_path):
    """Found: GYROLAB_CACHE_DIR with a line break (or an undecodable byte) broke `cache`'s first
    line and `cache --clear`'s one line in two; the folder is now shown quoted when it holds such a character."""
    with _cache_at(tmp_path, lambda here: here / "a\nb") as here:
        shown = repr(str(here / "a\nb"))
        derive, _ = _counting()
        derive(1)
        code, out, err = _run(["cache"])
        assert (
            code == 0
            and out.splitlines()[0]
            == f"Кеш виведень: {shown} (поточна версія коду — розділ {cache.code_digest()[:20]})"
        )
        assert len(check_cache_command(code, out, err)) == 2
        code, out, err = _run(["cache", "--clear"])
        assert code == 0 and out == f"Вилучено 1 запис з кешу виведень {shown}.\n"


# ----------------------------------------------------------------------------------------- every file written is valid


def test_every_file_the_student_edition_writes_is_valid(tmp_path, capsys):
    out = tmp_path / "для студентів"
    assert main(["student-edition", "--out", str(out)]) == 0
    check_outcome(0, *capsys.readouterr())
    manifest = json.loads((out / ".gyrolab-manifest.json").read_text(encoding="utf-8"))
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([".gyrolab-manifest.json", *manifest["files"]])
    for name in manifest["files"]:
        nb = nbformat.read(out / name, as_version=nbformat.NO_CONVERT)
        nbformat.validate(nb)
        assert nb.nbformat == 4 and all(not cell.get("outputs") for cell in nb.cells)
        assert (out / name).stat().st_size == manifest["files"][name]["bytes"]


def test_a_task_of_another_type_is_refused_by_its_type_before_any_fresh_variant_is_looked_up():
    """The key of an assignment with fresh variants looked a task up by str(task): an object whose str() raises (as
    hypothesis drew) escaped as its own error instead of a TypeError naming the type."""
    from gyrolab.teach.typed.key import AnswerKey, check_answer

    with pytest.raises(TypeError, match="a task number must be a string"):
        check_answer(_Unprintable(), "1", "f", "1")
    with pytest.raises(TypeError, match="a task number must be a string"):
        AnswerKey().task(2.12)
