"""The students' self-check: numbers with units, words, symbolic expressions (gyrolab.teach.typed.judge), the widget
(gyrolab.teach.selfcheck).  Hostile input (too long, too large, too costly) is in test_selfcheck_hostile.py."""

import pytest
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from gyrolab import all_tasks, get_task
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.units import magnitude_in, ureg
from gyrolab.teach.selfcheck import SelfCheck
from gyrolab.teach.typed.answers import plain_symbols
from gyrolab.teach.typed.expressions import parse_student_expression
from gyrolab.teach.typed.key import check_answer, checkable_answers, find_answer
from gyrolab.teach.typed.limits import AnswerFormatError
from gyrolab.teach.typed.numbers import parse_student_number


def status(*args):
    return check_answer(*args).status


# --------------------------------------------------------------------- numbers


@pytest.mark.parametrize(
    "text",
    [
        "833 Гц",
        "833Гц",
        "833 Hz",
        "833 1/с",
        "833 с⁻¹",
        "833 c^-1",
        "0,833 кГц",
        "0.833 kHz",
        "8,33·10^2 Гц",
        "8.33×10² Гц",
        "8.33e2 Гц",
        "8,33Е2 Гц",
        "833.3 Гц",
        "833,33 Гц",
        "  833   Гц  ",
    ],
)
def test_right_value_in_any_unit_and_spelling(text):
    assert check_answer("2.12", "1", "f", text).ok, check_answer("2.12", "1", "f", text)


@pytest.mark.parametrize(
    "task, variant, quantity, text",
    [
        ("2.8", "1", "F", "15503 Н"),
        ("2.8", "1", "F", "15 503 Н"),
        ("2.8", "1", "F", "15,503 кН"),
        ("2.8", "1", "F", "0,015503 МН"),
        ("2.10", "1", "M", "7,29·10^-5 Н·м"),
        ("2.10", "1", "M", "7.29e-5 Дж"),  # the same dimension
        ("2.10", "1", "M", "7,29 10⁻⁵ Н·м"),  # the book's scaled unit
        ("2.10", "1", "M", "72,9 мкН·м"),
        ("1.1", "earth", "J", "7,935·10^37 кг·м²"),
        ("1.1", "earth", "J", "7.935e37 kg*m^2"),
        ("1.1", "earth", "T_c", "84,5 хв"),
        ("1.1", "earth", "T_c", "5070 с"),
        ("2.13", "1", "omega_pr", "263 °/год"),
        ("2.13", "1", "omega_pr", "1.2732e-3 рад/с"),
        ("2.16", "1", "T_nut", "159 діб"),  # no printed answer: 3 significant digits
        ("2.16", "1", "T_nut", "0,435 р."),
    ],
)
def test_right_answers(task, variant, quantity, text):
    r = check_answer(task, variant, quantity, text)
    assert r.ok and r.status == "right" and r.message.startswith("Правильно"), r


@pytest.mark.parametrize(
    "task, variant, quantity, text, expected",
    [
        ("2.12", "1", "f", "834 Гц", "wrong"),
        ("2.12", "1", "f", "-833 Гц", "wrong"),
        ("2.12", "1", "f", "8330 Гц", "wrong"),
        ("2.12", "1", "f", "833 м", "wrong_unit"),
        ("2.12", "1", "f", "833 с", "wrong_unit"),
        ("2.12", "1", "f", "833 рад/с", "wrong_unit"),  # a frequency is not an angular velocity
        ("2.12", "1", "f", "833", "no_unit"),
        ("2.12", "1", "f", "вісімсот", "unreadable"),
        ("2.12", "1", "f", "833 фунтів", "unreadable"),
        ("2.12", "1", "f", "", "unreadable"),
        ("2.12", "1", "f", "0,8 кГц", "imprecise"),
        ("2.8", "1", "F", "15,5 кН", "imprecise"),
        ("2.10", "1", "M", "7,29·10^-5 Н", "wrong_unit"),
        ("2.10", "1", "M", "7,29·10^-4 Н·м", "wrong"),
        ("2.16", "1", "T_nut", "158 діб", "wrong"),
        ("2.16", "1", "T_nut", "0,4 р.", "imprecise"),
    ],
)
def test_wrong_answers(task, variant, quantity, text, expected):
    r = check_answer(task, variant, quantity, text)
    assert not r.ok and r.status == expected, r
    assert r.message and not r.message.startswith("Правильно")


def test_messages_say_why():
    assert "одиницю" in check_answer("2.12", "1", "f", "833").message
    assert "«м»" in check_answer("2.12", "1", "f", "833 м").message
    assert "множник 10¹" in check_answer("2.12", "1", "f", "8330 Гц").message  # a power as a superscript (Ty13)
    assert "знак" in check_answer("2.12", "1", "f", "-833 Гц").message
    assert "2π" in check_answer("2.12", "1", "f", "5236 Гц").message
    assert "5 значущих цифр" in check_answer("2.8", "1", "F", "15,5 кН").message
    assert "3 значущі цифри" in check_answer("2.16", "1", "T_nut", "0,4 р.").message


def test_book_erratum_is_not_accepted_and_is_named():
    """1.1 earth T_m: the book prints 2.007 (double rounding); ours is 2.006.  The message says it is the book's
    misprint but not which one nor why: «A-2.12-4-theta_m: множник 10²» would give the right value away."""
    assert check_answer("1.1", "earth", "T_m", "2.006 с").ok
    r = check_answer("1.1", "earth", "T_m", "2.007 с")
    assert r.status == "book_erratum" and "помилка" in r.message
    assert "A-1.1" not in r.message and "округлення" not in r.message
    assert "10²" not in check_answer("2.12", "4", "theta_m", "8,2 ″").message
    r = check_answer("2.12", "1", "theta_m", "1,31 ″")  # a factor 10⁴ in the book
    assert r.status == "book_erratum"
    assert check_answer("2.12", "1", "theta_m", "1,31e-4 ″").ok


def test_exact_value_needs_no_extra_digits():
    assert check_answer("1.5", "bicycle", "K_C", "1 кг·м²/с").ok


def every_numeric_answer():
    for task in all_tasks():
        for variant in task.variants:
            for a in checkable_answers(task, variant):
                if a.kind == "number":
                    yield task.id, variant, a


NUMERIC = list(every_numeric_answer())


@pytest.mark.parametrize("task_id, variant, answer", NUMERIC, ids=[f"{t}-{v}-{a.name}" for t, v, a in NUMERIC])
def test_our_answer_typed_back_is_right(task_id, variant, answer):
    """Every numeric answer of every variant: ours as the key shows it, and ours in SI base units."""
    shown = f"{answer.ours_text} {answer.unit_text}".strip()
    assert check_answer(task_id, variant, answer.name, shown).ok, shown
    base = answer.ours.to_base_units()
    si = f"{base.magnitude:.12e} {base.units:~}".replace(" ** ", "^").strip()
    assert check_answer(task_id, variant, answer.name, si).ok, si


@settings(max_examples=100, deadline=None)
@given(
    i=st.integers(min_value=0, max_value=len(NUMERIC) - 1),
    factor=st.floats(min_value=1.0005, max_value=50),
    smaller=st.booleans(),
)
def test_a_value_beyond_the_precision_is_wrong(i, factor, smaller):
    """Off by more than the last digit of the reference (the key's text, at 4 digits where nothing is printed):
    wrong."""
    task_id, variant, answer = NUMERIC[i]
    reference = PrintedNumber.parse(answer.ours_text)
    value = magnitude_in(answer.ours, answer.unit) * (1 / factor if smaller else factor)
    assume(abs(value - reference.value) > 0.6 * reference.ulp)
    text = f"{value:.8e} {answer.unit_text}"
    r = check_answer(task_id, variant, answer.name, text, significant=4)
    assert r.status in ("wrong", "book_erratum"), (text, r)


def test_parse_student_number_keeps_the_precision():
    s = parse_student_number("4 334,6 Н")
    assert s.number == PrintedNumber.parse("4334.6") and s.unit == ureg.Quantity(1, "newton")
    assert parse_student_number("1,31е-4 ″").number.ulp == pytest.approx(1e-6)
    with pytest.raises(AnswerFormatError):
        parse_student_number("Н")


# --------------------------------------------------------------------- words


def test_direction_words():
    assert check_answer("2.10", "1", "direction", "Гориз.").ok
    assert check_answer("2.10", "1", "direction", "гориз.").ok
    assert check_answer("2.10", "1", "direction", "горизонтально").ok
    assert check_answer("2.10", "1", "direction", "горизонт.").ok
    assert check_answer("2.10", "1", "direction", "вертикально").status == "wrong"
    assert check_answer("2.10", "1", "direction", "  ").status == "unreadable"


def test_free_text_and_unknown_answers_raise():
    with pytest.raises(ValueError, match="free text"):
        check_answer("2.14", "1", "direction", "уздовж лінії рівнодення")
    with pytest.raises(ValueError, match="task 2.12 has no answer 'g'; answers: f, theta_m"):
        check_answer("2.12", "1", "g", "1")
    with pytest.raises(ValueError, match="unknown task"):
        check_answer("9.9", "1", "f", "1")
    with pytest.raises(ValueError, match="has no variant"):
        check_answer("2.12", "99", "f", "1")
    with pytest.raises(TypeError):
        check_answer("2.12", "1", "f", 833)


# --------------------------------------------------------------------- expressions


@pytest.mark.parametrize(
    "task, variant, quantity, text",
    [
        ("2.1", "1", "dcm[1,2]", "-sin(beta)"),
        ("2.1", "1", "dcm[1,2]", "-sin(β)"),
        ("2.1", "1", "dcm[1, 2]", "- sin( β )"),
        ("2.1", "1", "dcm[2,2]", "cos(alpha)*cos(beta)*(sin(gamma)^2 + cos(gamma)^2)"),
        ("2.1", "1", "dcm[2,2]", "(cos(alpha+beta) + cos(alpha-beta))/2"),
        ("2.1", "1", "dcm[1,1]", "cos β cos(γ)".replace("cos β", "cos(β)")),
        ("2.1", "1", "dcm[1,1]", "2cos(β)cos(γ)/2"),
        ("2.1", "1", "dcm[1,1]", "0.5*(cos(beta-gamma)+cos(beta+gamma))"),
        ("2.2", "1", "omega[3][2]", "γ̇ - α̇·sin(β)"),
        ("2.2", "1", "omega[3][2]", "gamma_dot - alpha_dot*sin(beta)"),
        ("2.3", "1", "dcm[1,1]", "cos(φ)·cos(ϑ)"),
        ("2.3", "1", "dcm[1,1]", "cos(phi)*cos(theta)"),
        ("2.3", "1", "dcm[1,1]", "cos(varphi)*cos(vartheta)"),
        ("2.7", "2", "r[1]", "b*sin(λ*t)"),
        ("2.7", "2", "r[1]", "b*sin(lambda*t)"),
        ("2.7", "2", "r[1]", "b*sin(lam*t)"),
        ("2.7", "1", "velocity[2]", "0"),
        # as mathematics (and the key) writes it: functions without parentheses, the book's symbols, a decimal comma
        ("2.1", "1", "dcm[1,2]", "-sin beta"),
        ("2.1", "1", "dcm[1,2]", "−sin β"),
        ("2.1", "1", "dcm[1,1]", "cos β cos γ"),
        ("2.1", "1", "dcm[1,1]", "0,5(cos(β − γ) + cos(β + γ))"),
        ("2.2", "1", "omega[3][2]", "−α̇ sin β + γ̇"),
        ("2.3", "1", "dcm[1,1]", "cos φ cos ϑ"),
        ("2.7", "2", "r[1]", "b sin λt"),
    ],
)
def test_equivalent_expressions_are_right(task, variant, quantity, text):
    r = check_answer(task, variant, quantity, text)
    assert r.ok, r


@pytest.mark.parametrize(
    "task, variant, quantity, text, expected",
    [
        ("2.1", "1", "dcm[1,2]", "sin(beta)", "wrong"),
        ("2.1", "1", "dcm[1,2]", "-cos(beta)", "wrong"),
        ("2.1", "1", "dcm[1,2]", "-sin(beta) + sin(alpha)^2 + cos(alpha)^2", "wrong"),
        ("2.1", "1", "dcm[1,2]", "-sin(x)", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "-sin(beta", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "-0,5*sin(beta)", "wrong"),  # U16: the decimal comma is read, as in a number
        ("2.1", "1", "dcm[1,2]", "-sin β²", "unreadable"),  # sin(β²) or (sin β)²: ambiguous, refused
        ("2.1", "1", "dcm[1,2]", "sin(α, β)", "unreadable"),  # a comma between arguments: no function takes two
        ("2.1", "1", "dcm[1,2]", "__import__('os').system('echo pwned')", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "sin.__globals__", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "(lambda: 1)()", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "beta == beta", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "[beta]", "unreadable"),
        ("2.1", "1", "dcm[1,2]", "1j", "unreadable"),
        ("2.2", "1", "omega[3][2]", "gamma_dot - alpha_dot*cos(beta)", "wrong"),
    ],
)
def test_wrong_or_unreadable_expressions(task, variant, quantity, text, expected):
    r = check_answer(task, variant, quantity, text)
    assert not r.ok and r.status == expected, r


def test_opposite_sign_is_named():
    assert "знак" in check_answer("2.1", "1", "dcm[1,2]", "sin(beta)").message


def test_no_name_outside_the_vocabulary_reaches_the_parser(monkeypatch):
    """Unknown names are refused before anything is built from the text; the message lists the task's symbols."""
    import gyrolab.teach.typed.expressions as te

    calls = []
    monkeypatch.setattr(te, "_ExpressionParser", lambda *a, **k: calls.append(a))
    with pytest.raises(AnswerFormatError, match=r"невідоме ім’я «os»; у цій задачі є α, β, γ"):
        parse_student_expression("os", sp.symbols("alpha beta gamma"))
    assert calls == []


def test_the_selfcheck_module_offers_what_notebooks_import_and_re_exports_nothing():
    """The student edition writes ``from gyrolab.teach.selfcheck import self_check``; the judge is imported from its own
    module (gyrolab.teach.typed.judge), never re-exported by the widget's."""
    import gyrolab.teach.selfcheck as sc

    assert callable(sc.self_check) and sc.SelfCheck is SelfCheck
    assert sc.__all__ == ["SelfCheck", "self_check"]


def test_the_answer_module_does_not_need_ipywidgets():
    """Reading and judging a typed answer works without a widget library (a script, a grader)."""
    import pathlib
    import subprocess
    import sys

    code = (
        "import sys; sys.modules['ipywidgets'] = None\n"
        "from gyrolab.teach.typed.key import check_answer\n"
        "assert check_answer('2.12', '1', 'f', '833 Гц').ok\n"
        "assert 'ipywidgets' not in [m for m in sys.modules if sys.modules[m] is not None]\n"
    )
    root = pathlib.Path(__file__).resolve().parent.parent
    proc = subprocess.run(
        [sys.executable, "-c", code], cwd=root, capture_output=True, text=True, timeout=120, check=False
    )
    assert proc.returncode == 0, proc.stderr[-2000:]


def _read_as_sympy_did(text, symbols):
    """What the self-check read before it had a parser of its own: sympy's parse_expr with implicit multiplication."""
    from sympy.parsing.sympy_parser import (
        convert_xor,
        implicit_multiplication,
        parse_expr,
        standard_transformations,
    )

    from gyrolab.teach.typed import expressions as te
    from gyrolab.teach.typed.limits import tokens_of

    vocabulary = te._vocabulary(symbols)
    source = te._spell_out(text).strip()
    te._check_tokens(tokens_of(source), vocabulary)
    glob = {"__builtins__": {}, "Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, "Symbol": sp.Symbol}
    transformations = standard_transformations + (implicit_multiplication, convert_xor)
    return sp.nsimplify(
        parse_expr(source, local_dict=dict(vocabulary), global_dict=glob, transformations=transformations),
        rational=True,
    )


def _small_expressions():
    # sympy's parser is unbounded: no towers here, and exponents up to 3 (nested powers of numbers stay small).
    # No decimals: sympy evaluated sin(0.5) or 2**0.5 in floating point (and nsimplify guessed a fraction); we are
    # exact.
    leaves = st.sampled_from(["alpha", "β", "gamma", "2", "3", "12", "pi", "(β)", "1/2"])
    exponents = st.sampled_from(["2", "3", "-1", "(1/2)", "(-2)", "+2", "(2/3)"])

    def extend(inner):
        return st.one_of(
            st.tuples(inner, st.sampled_from(["+", "-", "*", "/", " ", "", "·"]), inner).map("".join),
            st.tuples(st.sampled_from(["-", "+", "--"]), inner).map("".join),
            st.tuples(inner, st.sampled_from(["^", "**"]), exponents).map(lambda t: f"({t[0]}){t[1]}{t[2]}"),
            st.tuples(st.sampled_from(["sin", "cos", "tan", "tg", "ctg", "sqrt", "exp", "ln", ""]), inner).map(
                lambda t: f"{t[0]}({t[1]})"
            ),
        )

    return st.recursive(leaves, extend, max_leaves=7)


@settings(max_examples=150, deadline=None)
@given(text=_small_expressions())
def test_the_parser_reads_what_sympy_read(text):
    """The bounded parser has sympy's precedence and implicit multiplication: same expression, or both refuse.

    Differences by design: a division by zero is refused (sympy gave zoo), and what is beyond the limits."""
    from gyrolab.teach.typed.limits import AnswerLimitError

    symbols = sp.symbols("alpha beta gamma")
    try:
        before = _read_as_sympy_did(text, symbols)
    except Exception:  # sympy's parser refused it: unreadable then
        before = None
    try:
        now = parse_student_expression(text, symbols)
    except AnswerLimitError:
        return
    except AnswerFormatError:
        now = None
    if before is None or not isinstance(before, sp.Expr) or before.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        assert now is None, (text, before, now)
    else:
        assert now is not None and (now == before or sp.simplify(now - before) == 0), (text, before, now)


SYMBOLIC = [
    (t.id, v, a)
    for t in all_tasks()
    if t.id in ("2.1", "2.2", "2.3", "2.4", "2.5", "2.6", "2.7")
    for v in t.variants[:3]
    for a in checkable_answers(t, v)
    if a.kind == "expression"
]


@pytest.mark.parametrize("task_id, variant, answer", SYMBOLIC, ids=[f"{t}-{v}-{a.name}" for t, v, a in SYMBOLIC])
def test_every_symbolic_answer_round_trips(task_id, variant, answer):
    """Ours typed back — as the key writes it (Unicode mathematics) and as a keyboard spells it — is right; ours times
    sin²+cos² is right; minus ours (when not zero) is wrong."""
    text = answer.ours_text
    assert check_answer(task_id, variant, answer.name, text).ok, text
    assert check_answer(task_id, variant, answer.name, sp.sstr(answer.ours)).ok, sp.sstr(answer.ours)
    symbols = sorted(
        s.name for a in checkable_answers(task_id, variant) if a.kind == "expression" for s in a.ours.free_symbols
    )
    x = symbols[0]
    assert check_answer(task_id, variant, answer.name, f"({text})*(sin({x})^2 + cos({x})^2)").ok
    if answer.ours != 0:
        assert check_answer(task_id, variant, answer.name, f"-({text})").status == "wrong"


def test_symbolic_names_follow_the_solution():
    """dcm[i,j] is the book's a_ij: row i, column j of Solution.symbolic['dcm'] (numbered from 1)."""
    s = get_task("2.5").solve("2")
    a = find_answer("2.5", "2", "dcm[2,3]")
    assert a.ours == s.symbolic["dcm"][1, 2]
    w = find_answer("2.4", "1", "omega[3][1]")
    assert w.ours == plain_symbols(get_task("2.4").solve("1").symbolic["omega"][3][0])


# --------------------------------------------------------------------- the widget


def shown(box):
    """What the box shows under the field: the verdict, or an error."""
    return box.verdict.value + "".join(o["data"]["text/html"] for o in box.output.outputs)


def test_widget_button_and_enter():
    box = SelfCheck("2.12", variant="1", quantity="f")
    assert [v for _, v in box.quantity_box.options] == ["f", "theta_m"]
    box.text.value = "834 Гц"  # Enter (continuous_update=False) checks
    assert box.result.status == "wrong" and "Неправильно" in shown(box) and "✘" in shown(box)
    box.text.value = "833 Гц"
    box.button.click()
    assert box.result.ok and "Правильно" in shown(box) and "✔" in shown(box)
    assert "Гц" in box.text.placeholder


def test_widget_changing_variant_or_answer_clears_the_verdict():
    box = SelfCheck(get_task("2.1"), variant="1", quantity="dcm[1,2]")
    box.text.value = "-sin(beta)"
    assert box.result.ok
    box.variant_box.value = "2"
    assert box.result is None and shown(box) == "" and box.quantity_box.value == "dcm[1,2]"
    box.quantity_box.value = "dcm[3,3]"
    assert box.result is None
    assert [v for _, v in box.variant_box.options] == list(get_task("2.1").variants)


def test_widget_shows_and_reraises_exceptions(monkeypatch):
    box = SelfCheck("2.12", variant="1")

    def broken(*args, **kwargs):
        raise RuntimeError("checker broke")

    monkeypatch.setattr(box.key, "judge", broken)
    with pytest.raises(RuntimeError, match="checker broke"):
        box.text.value = "x"  # Enter
    assert isinstance(box.error, RuntimeError) and "checker broke" in shown(box) and "Помилка" in shown(box)
    box.output.outputs = ()
    box.error = None
    # the button's handler re-raises too; ipywidgets' dispatcher then reports it (a traceback in a kernel, a log record
    # here)
    box.button.click()
    assert isinstance(box.error, RuntimeError) and "checker broke" in shown(box)
    (handler,) = box.button._click_handlers.callbacks
    with pytest.raises(RuntimeError, match="checker broke"):
        handler(box.button)
    with pytest.raises(RuntimeError, match="checker broke"):
        box.check()
    assert isinstance(box.error, RuntimeError) and "checker broke" in shown(box) and "Помилка" in shown(box)
    monkeypatch.undo()
    box.text.value = "833 Гц"
    box.check()
    assert box.error is None and box.result.ok


def test_widget_rejects_a_bad_start():
    with pytest.raises(ValueError, match="has no variant"):
        SelfCheck("2.12", variant="99")
    with pytest.raises(ValueError, match="no answer 'g'"):
        SelfCheck("2.12", variant="1", quantity="g")


def test_widget_mimebundle_has_the_widget_and_a_static_note():
    bundle = SelfCheck("2.12")._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert "JupyterLab" in bundle["text/markdown"] and "2.12" in bundle["text/markdown"]
