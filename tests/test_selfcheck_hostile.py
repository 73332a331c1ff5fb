"""Careless and hostile input to the self-check: everything typed is read and judged with bounded cost.

Each hostile input is refused (or judged) within a second of its own CPU time (another process's load does not count)
with the readers' own error, never a hang, a gigabyte or a stray exception.  Before the readers bounded their input,
most of these ran for minutes (``10**10**10``, ``sin(α)**100000``, 5000 nested parentheses, a 10 MB string) or gave a
wrong verdict (``1e999999 Гц`` was "almost right"); so they run in a worker process with a memory cap, and the test
process kills the worker if one of them takes more than a few seconds: a regression fails, it cannot
hang the suite.  Then property tests: any text of bounded length, random or built from the grammar,
gets a verdict within a second and nothing but the readers' own error.
"""

import contextlib
import faulthandler
import json
import os
import pathlib
import queue
import signal
import subprocess
import sys
import threading
import time

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gyrolab.teach.typed import expressions as typed_expressions
from gyrolab.teach.typed import limits as typed_limits
from gyrolab.teach.typed.expressions import parse_student_expression
from gyrolab.teach.typed.judge import CheckResult
from gyrolab.teach.typed.key import check_answer
from gyrolab.teach.typed.limits import AnswerFormatError, AnswerLimitError
from gyrolab.teach.typed.numbers import parse_student_number, parse_student_unit

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXPR = ("2.1", "1", "dcm[1,2]")  # -sin(β)
NUMBER = ("2.12", "1", "f")  # 833 Гц
WORD = ("2.10", "1", "direction")  # Гориз.
PER_CASE = 5.0  # seconds before the worker is killed (a refusal takes milliseconds)
MEMORY = 2 * 2**30  # the worker's address space

# (id, what is called, the answer or the parser, the text, the status, a fragment of the message)
HOSTILE = [
    # exponent towers
    ("tower 9**9**9**9", "check", EXPR, "9**9**9**9", "unreadable", "степінь у показнику степеня не дозволено"),
    ("tower 10**10**10", "check", EXPR, "10**10**10", "unreadable", "степінь у показнику степеня не дозволено"),
    ("tower 10^10^10", "check", EXPR, "10^10^10", "unreadable", "«10^10^10»"),
    ("tower 2**2**2**2**2", "check", EXPR, "2**2**2**2**2", "unreadable", "степінь у показнику степеня не дозволено"),
    ("tower in a unit", "check", NUMBER, "1 10**10**10 Гц", "unreadable", "степінь у показнику степеня не дозволено"),
    ("tower on a unit", "check", NUMBER, "833 Гц**9**9**9", "unreadable", "степінь у показнику степеня не дозволено"),
    (
        "caret tower on a unit",
        "check",
        NUMBER,
        "833 Гц^10^10",
        "unreadable",
        "степінь у показнику степеня не дозволено",
    ),
    ("power of a power in a unit", "check", NUMBER, "833 (10**300)**300 Гц", "unreadable", "степінь степеня в одиниці"),
    ("unit parser, tower", "unit", None, "Гц**10**10**10", "AnswerLimitError", "степінь у показнику степеня"),
    ("expression parser, tower", "expression", None, "10**10**10", "AnswerLimitError", "степінь у показнику степеня"),
    ("number parser, tower", "number", None, "1 10**10**10 Гц", "AnswerLimitError", "степінь у показнику степеня"),
    # large exponents and what they expand into
    ("sin(α)**100000", "check", EXPR, "sin(α)**100000", "unreadable", "показник степеня 100000 завеликий"),
    ("(α+β)**50", "check", EXPR, "(α+β)**50", "unreadable", "показник степеня 50 завеликий"),
    ("trig sum**40", "check", EXPR, "(sin(α)+cos(β)+sin(γ))**40", "unreadable", "показник степеня 40 завеликий"),
    (
        "nested powers",
        "check",
        EXPR,
        "((((β**10)**10)**10)**10)**10",
        "unreadable",
        "степінь многочлена — 100, дозволено щонайбільше 16",
    ),
    (
        "expansion too large",
        "check",
        EXPR,
        "(sin(α)+cos(α)+sin(β)+cos(β)+sin(γ)+cos(γ))^8",
        "unreadable",
        "дозволено щонайбільше 400",
    ),
    (
        "sqrt of a large power",
        "check",
        EXPR,
        "sqrt((" + "+".join(f"sin(α)^{k}" for k in range(1, 13)) + ")^12)",
        "unreadable",
        "дозволено щонайбільше 16",
    ),
    (
        "multiple angle",
        "check",
        EXPR,
        "sin(100000*β)",
        "unreadable",
        "кратність кута в «sin(100\u00a0000β)» завелика (100000",
    ),
    ("angle π/257", "check", EXPR, "sin(β + pi/257)", "unreadable", "знаменник при π (257"),
    (
        "function inside sin",
        "check",
        EXPR,
        "sin(cos(12*β))",
        "unreadable",
        "в аргументі sin не може бути інших функцій",
    ),
    (
        "roots of big numbers",
        "check",
        EXPR,
        "*".join(f"sqrt({10**29 + 2 * k + 1})" for k in range(40)),
        "unreadable",
        "у числі під коренем забагато цифр (30",
    ),
    ("many roots", "check", EXPR, "*".join(f"sqrt({k})" for k in range(2, 40)), "unreadable", "забагато коренів"),
    ("exp tower", "judged", EXPR, "exp(exp(exp(exp(10))))", "wrong", "Неправильно"),
    # huge literals
    ("1e999999", "check", EXPR, "1e999999", "unreadable", "порядок числа «1e999999» поза межами"),
    ("1500 nines", "check", EXPR, "9" * 1500, "unreadable", "забагато цифр (1500, дозволено щонайбільше 30)"),
    ("10⁹⁹⁹⁹⁹⁹", "check", EXPR, "10⁹⁹⁹⁹⁹⁹", "unreadable", "показник степеня (999999) завеликий"),
    ("1e300**12", "check", EXPR, "(1e300*sin(α))**12", "unreadable", "числа у виразі надто великі"),
    ("number 1e999999", "check", NUMBER, "1e999999 Гц", "unreadable", "поза межами"),
    ("number ·10⁹⁹⁹⁹⁹⁹⁹⁹", "check", NUMBER, "833·10⁹⁹⁹⁹⁹⁹⁹⁹ Гц", "unreadable", "поза межами"),
    ("number 10⁹⁹⁹⁹⁹⁹", "check", NUMBER, "10⁹⁹⁹⁹⁹⁹ Гц", "unreadable", "поза межами"),
    ("number beyond a double", "check", NUMBER, "9" * 25 + "e300 Гц", "unreadable", "поза межами"),
    (
        "number of 150 digits",
        "check",
        NUMBER,
        "9" * 150 + " Гц",
        "unreadable",
        "забагато цифр (150, дозволено щонайбільше 30)",
    ),
    ("exponent of 150 digits", "check", NUMBER, "833e" + "9" * 150 + " Гц", "unreadable", "поза межами"),
    ("unit power м⁹⁹⁹⁹⁹⁹⁹⁹⁹", "check", NUMBER, "833 м⁹⁹⁹⁹⁹⁹⁹⁹⁹", "unreadable", "завеликий (дозволено щонайбільше 12)"),
    ("unit scale 10**400", "check", NUMBER, "833 10**400 Гц", "unreadable", "показник степеня 400"),
    ("unit inf", "check", NUMBER, "833 inf·Гц", "unreadable", "не вдалося прочитати одиницю"),
    # nesting and length
    (
        "5000 nested parentheses",
        "check",
        EXPR,
        "(" * 5000 + "β" + ")" * 5000,
        "unreadable",
        "задовгий (10\u00a0001 символ,",
    ),
    (
        "150 nested parentheses",
        "check",
        EXPR,
        "(" * 150 + "β" + ")" * 150,
        "unreadable",
        "глибина 150, дозволено щонайбільше 12",
    ),
    ("nested parentheses in a unit", "check", NUMBER, "833 " + "(" * 40 + "Гц" + ")" * 40, "unreadable", "глибина 40"),
    (
        "10 MB expression",
        "check",
        EXPR,
        "1+" * 5_000_000 + "1",
        "unreadable",
        "вираз задовгий (10\u00a0000\u00a0001 символ, дозволено щонайбільше 2000)",
    ),
    ("too many tokens", "check", EXPR, "+".join(["sin(α)*cos(β)"] * 62), "unreadable", "дозволено щонайбільше 500"),
    ("3000 Greek letters", "check", EXPR, "α" * 3000, "unreadable", "задовгий"),
    (
        "10 MB number",
        "check",
        NUMBER,
        "1" * 10_000_000,
        "unreadable",
        "запис числа задовгий (10\u00a0000\u00a0000 символів, дозволено щонайбільше 200)",
    ),
    ("a million units", "check", NUMBER, "833 " + "Гц·" * 1_000_000, "unreadable", "задовгий"),
    ("10 MB word", "check", WORD, "г" * 10_000_000, "unreadable", "задовгий (10\u00a0000\u00a0000 символів"),
]

_WORKER = r"""
import json, resource, sys, time
resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
from gyrolab.teach.typed import judge as answer_check
from gyrolab.teach.typed.answers import task_of
from gyrolab.teach.typed.expressions import parse_student_expression
from gyrolab.teach.typed.key import check_answer
from gyrolab.teach.typed.limits import AnswerFormatError
from gyrolab.teach.typed.numbers import parse_student_number, parse_student_unit
SYMBOLS = sorted(answer_check._task_symbols(task_of("2.1"), "1"), key=str)
CALLS = {
    "number": parse_student_number,
    "unit": parse_student_unit,
    "expression": lambda text: parse_student_expression(text, SYMBOLS),
}
print(json.dumps("ready"), flush=True)
for line in sys.stdin:
    case = json.loads(line)
    t = time.perf_counter()
    try:
        if case["call"] in ("check", "judged"):
            r = check_answer(*case["answer"], case["text"])
            out = {"status": r.status, "message": r.message}
        else:
            CALLS[case["call"]](case["text"])
            out = {"status": "accepted", "message": ""}
    except AnswerFormatError as exc:
        out = {"status": type(exc).__name__, "message": str(exc)}
    except BaseException as exc:
        out = {"status": "raised " + type(exc).__name__, "message": str(exc)[:300]}
    out["seconds"] = time.perf_counter() - t
    print(json.dumps(out), flush=True)
""".replace("MEMORY", str(MEMORY))


def _start_worker():
    env = dict(os.environ, PYTHONPATH=str(ROOT), OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    proc = subprocess.Popen(
        [sys.executable, "-c", _WORKER],
        cwd=ROOT,
        env=env,
        text=True,
        encoding="utf-8",
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
    )
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(line) for line in proc.stdout] + [lines.put(None)], daemon=True).start()
    return proc, lines


def _run_isolated(cases):
    """Each case in a worker process; one that takes longer than PER_CASE seconds is killed
    (and a new worker started)."""
    results, pending = {}, list(cases)
    while pending:
        proc, lines = _start_worker()
        try:
            ready = lines.get(timeout=300)
            if ready is None:
                pytest.fail("the worker process did not start")
            while pending:
                case = pending.pop(0)
                proc.stdin.write(
                    json.dumps({k: case[k] for k in ("call", "answer", "text")}, ensure_ascii=False) + "\n"
                )
                proc.stdin.flush()
                try:
                    line = lines.get(timeout=PER_CASE)
                except queue.Empty:
                    results[case["id"]] = {"status": f"killed after {PER_CASE} s", "message": "", "seconds": PER_CASE}
                    break
                results[case["id"]] = (
                    json.loads(line) if line else {"status": "worker died", "message": "", "seconds": 0}
                )
                if line is None:
                    break
        finally:
            proc.kill()
            proc.wait()
    return results


@pytest.fixture(scope="module")
def verdicts():
    cases = [{"id": i, "call": call, "answer": answer, "text": text} for i, call, answer, text, _, _ in HOSTILE]
    return _run_isolated(cases)


@pytest.mark.parametrize("case", HOSTILE, ids=[c[0] for c in HOSTILE])
def test_hostile_input_is_refused_quickly_with_a_clear_message(verdicts, case):
    name, _, _, _, status, fragment = case
    got = verdicts[name]
    assert got["status"] == status, got
    assert got["seconds"] < 1.0, got
    assert fragment in got["message"], got


# --------------------------------------------------------------------- the limits: generous, and exact at the edge


def test_limits_are_named_in_the_messages():
    assert (
        str(typed_limits.too_long("вираз", 12000, 2000))
        == "вираз задовгий (12\u00a0000 символів, дозволено щонайбільше 2000)"
    )
    r = check_answer(*EXPR, "-sin(β)" + " " * 3000)
    assert r.status == "unreadable" and "3007 символів, дозволено щонайбільше 2000" in r.message


@pytest.mark.parametrize(
    "accepted, refused",
    [
        (
            "-sin(β)" + " " * (typed_expressions.MAX_EXPRESSION_LENGTH - 7),
            "-sin(β)" + " " * (typed_expressions.MAX_EXPRESSION_LENGTH - 6),
        ),
        ("-sin(β)*(β/β)^12", "-sin(β)*(β/β)^13"),
        ("-sin(β)*(sin(α)^2+cos(α)^2)^7*γ/γ", "-sin(β)*(sin(α)^2+cos(α)^2)^7*γ^2/γ^2"),
        ("-" + "(" * 11 + "sin(β)" + ")" * 11, "-" + "(" * 12 + "sin(β)" + ")" * 12),
        ("-sin(β)*cos(12α)^0", "-sin(β)*cos(13α)^0"),
        ("-sin(β) + 0." + "0" * 29, "-sin(β) + 0." + "0" * 30),
        ("-sin(β) + 0e-300", "-sin(β) + 0e-301"),
        ("-sin(β)*" + "*".join(["sqrt(2)"] * 12) + "/64", "-sin(β)*" + "*".join(["sqrt(2)"] * 14) + "/128"),
        ("-sin(β) + sqrt(999999999999) - sqrt(999999999999)", "-sin(β) + sqrt(1000000000000) - sqrt(1000000000000)"),
    ],
    ids=[
        "length",
        "power",
        "degree",
        "nesting",
        "angle multiple",
        "digits",
        "decimal exponent",
        "roots",
        "root digits",
    ],
)
def test_at_the_limit_right_one_beyond_unreadable(accepted, refused):
    assert check_answer(*EXPR, accepted).status == "right", check_answer(*EXPR, accepted)
    r = check_answer(*EXPR, refused)
    assert r.status == "unreadable" and "дозволено" in r.message, r


@pytest.mark.parametrize(
    "accepted, refused",
    [
        ("833 с^-12 с^11", "833 с^-13 с^12"),
        ("833·10^-300 10^300 Гц", "833·10^-301 10^301 Гц"),
        ("8,33·10^2 Гц", "8,33·10^2 Гц**(2**2)"),
    ],
    ids=["unit power", "scale", "unit tower"],
)
def test_number_at_the_limit_right_one_beyond_unreadable(accepted, refused):
    assert check_answer(*NUMBER, accepted).ok, check_answer(*NUMBER, accepted)
    r = check_answer(*NUMBER, refused)
    assert r.status == "unreadable" and ("дозволено" in r.message or "не дозволено" in r.message), r


@pytest.mark.parametrize(
    "text, status",
    [
        ("(sin(α)+cos(α)+sin(β))^8*(cos(β)+sin(γ))^7", "wrong"),  # 360 terms, degree 15: the most costly kind accepted
        ("(sin(α)+cos(α)+sin(β)+cos(β)+sin(γ))^6", "wrong"),
        ("(sin(α)+sin(β)+sin(γ))^12*(sin(α)+sin(β))^3", "wrong"),
        ("-sin(β)*((sin(α)+cos(α))^2 - 2*sin(α)*cos(α))^7", "right"),  # exact at the edge: (sin²+cos²)^7 = 1
        ("+".join(f"1/(sin({a})+cos({b}))" for a, b in ["αβ", "βγ", "γα", "αγ", "βα", "γβ"]), "wrong"),
        ("(" + "+".join(f"exp(α/{k})" for k in range(1, 12)) + ")^3", "wrong"),
        (
            "-sin(β)*(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7))^2/(17+2*(sqrt(6)+sqrt(10)+sqrt(14)+sqrt(15)+sqrt(21)+sqrt(35)))",
            "right",
        ),
        ("-tan(β)*cos(β)", "right"),
        ("-sin(β)*(sqrt(3)+1)*(sqrt(3)-1)/2", "right"),  # √3·√3 = 3 before √3 becomes an unknown
    ],
)
def test_the_most_costly_accepted_answers_are_judged_exactly_within_a_second(text, status):
    t = time.process_time()  # the judge's own CPU time: other processes on the machine do not count
    r = check_answer(*EXPR, text)
    elapsed = time.process_time() - t
    assert r.status == status, r
    assert elapsed < 1.0, f"{elapsed:.2f} s"


def test_a_denominator_that_is_identically_zero_is_unreadable():
    r = check_answer(*EXPR, "-sin(β)/(sin(α)^2+cos(α)^2-1)")
    assert r.status == "unreadable" and "знаменник тотожно дорівнює нулю" in r.message
    assert "ділення на нуль" in check_answer(*EXPR, "-sin(β)/0").message


def test_every_real_answer_is_far_within_the_limits():
    """The answers of the course, as the key shows them: at most 19 terms and degree 7 once expanded."""
    from gyrolab import all_tasks
    from gyrolab.teach.typed.key import checkable_answers

    for task in all_tasks():
        if not any(a.kind == "expression" for a in checkable_answers(task, task.variants[0])):
            continue  # a task of numbers and words
        for variant in task.variants:
            for a in checkable_answers(task, variant):
                if a.kind == "expression":
                    assert len(a.ours_text) <= typed_expressions.MAX_EXPRESSION_LENGTH // 5
                    cost = typed_expressions._cost_of(a.ours)
                    assert (
                        cost.terms * 10 <= typed_expressions.MAX_TERMS and cost.deg * 2 <= typed_expressions.MAX_DEGREE
                    ), (a, cost)


# --------------------------------------------------------------------- properties: any text, a verdict in time

ANSWERS = [
    EXPR,
    NUMBER,
    WORD,
    ("2.10", "1", "M"),
    ("2.2", "1", "omega[3][2]"),
    ("2.5", "2", "dcm[2,3]"),
    ("2.7", "2", "r[1]"),
]


@pytest.fixture(scope="module", autouse=True)
def solved():
    """The variants solved before any timing (a first check solves its task: the timing is of the check)."""
    for answer in ANSWERS:
        check_answer(*answer, "0")


@contextlib.contextmanager
def watchdog(seconds):
    """A safety net for the in-process property tests: a TimeoutError after ``seconds`` instead of a hang; and,
    should the time go in one C call (a big integer power, where no signal handler runs), the test process ends
    with a traceback after 6 × ``seconds`` rather than hang a shared machine."""

    def expire(signum, frame):
        raise TimeoutError(f"no verdict after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    faulthandler.dump_traceback_later(6 * seconds, exit=True)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def judged_in_time(answer, text):
    with watchdog(10):
        t = time.process_time()  # the judge's own CPU time; the watchdog bounds the wall time
        r = check_answer(*answer, text)
        elapsed = time.process_time() - t
    assert isinstance(r, CheckResult) and r.message, r
    assert elapsed < 1.0, f"{text!r}: {elapsed:.2f} s"
    return r


PIECES = [
    "0",
    "1",
    "2",
    "7",
    "9",
    "12",
    "13",
    "99",
    "833",
    "0,5",
    "4.2",
    ".5",
    "1e5",
    "1e-5",
    "1e300",
    "1e999",
    "9" * 40,
    "10",
    "+",
    "-",
    "−",
    "*",
    "**",
    "/",
    "^",
    "·",
    "×",
    " ",
    "(",
    ")",
    "((",
    "))",
    ",",
    ".",
    "e",
    "E",
    "е",
    "²",
    "³",
    "⁻¹",
    "⁹⁹",
    "⁻",
    "′",
    "″",
    "°",
    "'",
    '"',
    "α",
    "β",
    "γ",
    "α̇",
    "λ",
    "φ",
    "ϑ",
    "π",
    "alpha",
    "beta",
    "gamma",
    "alpha_dot",
    "gamma_dot",
    "lambda",
    "t",
    "b",
    "x",
    "sin",
    "cos",
    "tan",
    "tg",
    "cot",
    "ctg",
    "sqrt",
    "exp",
    "ln",
    "pi",
    "sin(",
    "cos(",
    "sqrt(",
    "Гц",
    "кГц",
    "с",
    "с⁻¹",
    "1/с",
    "м",
    "км",
    "кг",
    "кг·м²",
    "Н",
    "кН",
    "Н·м",
    "Дж",
    "рад",
    "рад/с",
    "об/хв",
    "год",
    "діб",
    "Hz",
    "kHz",
    "s",
    "m",
    "N",
    "degC",
    "dB",
    "inf",
    "nan",
    "Гориз.",
    "гориз",
    "вертик.",
]
grammar_text = st.lists(st.sampled_from(PIECES) | st.integers(0, 10**40).map(str), max_size=40).map("".join)


def expression_tree(leaves):
    """Expressions built from the grammar: sums, products, quotients, powers (towers too), functions, parentheses."""
    exponent = st.integers(-30, 30).map(str) | st.sampled_from(
        ["(1/2)", "0.5", "(-1)", "1e9", "9**9", "(2^2)", "β", "sin(α)"]
    )

    def extend(inner):
        return st.one_of(
            st.tuples(inner, st.sampled_from(["+", "-", "*", "/", "", " ", "·"]), inner).map("".join),
            st.tuples(inner, st.sampled_from(["^", "**"]), exponent).map(lambda t: f"({t[0]}){t[1]}{t[2]}"),
            st.tuples(st.sampled_from(["sin", "cos", "tan", "ctg", "sqrt", "exp", "ln", ""]), inner).map(
                lambda t: f"{t[0]}({t[1]})"
            ),
            st.tuples(st.integers(-20, 20), inner).map(lambda t: f"{t[0]}*({t[1]})"),
        )

    return st.recursive(leaves, extend, max_leaves=24)


symbolic_text = expression_tree(
    st.sampled_from(
        ["α", "β", "γ", "alpha", "beta_dot", "gamma", "1", "2", "0.5", "pi", "12α", "π/3", "1e300", "9" * 30]
    )
)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])  # CPU seconds bounded inside
@given(answer=st.sampled_from(ANSWERS), text=st.text(max_size=300))
def test_any_text_gets_a_verdict_within_a_second(answer, text):
    judged_in_time(answer, text)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])  # CPU seconds bounded inside
@given(answer=st.sampled_from(ANSWERS), text=grammar_text)
def test_any_text_from_the_grammar_gets_a_verdict_within_a_second(answer, text):
    judged_in_time(answer, text)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])  # CPU seconds bounded inside
@given(answer=st.sampled_from([EXPR, ("2.2", "1", "omega[3][2]"), ("2.5", "2", "dcm[2,3]")]), text=symbolic_text)
def test_any_expression_gets_a_verdict_within_a_second(answer, text):
    judged_in_time(answer, text)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])  # CPU seconds bounded inside
@given(text=grammar_text | st.text(max_size=200) | symbolic_text)
def test_the_readers_raise_nothing_but_their_own_error(text):
    symbols = sp.symbols("alpha beta gamma")
    for read in (parse_student_number, parse_student_unit, lambda s: parse_student_expression(s, symbols)):
        with watchdog(10):
            t = time.process_time()
            try:
                read(text)
            except AnswerFormatError:
                pass
            assert time.process_time() - t < 1.0


def test_limit_errors_are_format_errors():
    """A caller that catches AnswerFormatError (the widget's verdict "unreadable") catches the limits too."""
    assert issubclass(AnswerLimitError, AnswerFormatError)
    with pytest.raises(AnswerLimitError, match="дозволено щонайбільше 2000"):
        parse_student_expression("β" * 2001, sp.symbols("beta"))


def test_the_required_digits_are_bounded_and_a_long_answer_name_is_not_echoed():
    with pytest.raises(ValueError, match="significant must be a whole number from 1 to 15, got 10000"):
        check_answer("2.16", "1", "T_nut", "159 діб", significant=10000)
    with pytest.raises(ValueError) as caught:
        check_answer("2.16", "1", "x" * 100_000, "159 діб")
    assert len(str(caught.value)) < 400
