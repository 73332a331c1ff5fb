"""The one notation (gyrolab.core.notation): numbers, counted nouns, symbols and formulas as a reader reads them."""

from __future__ import annotations

import re
from decimal import Decimal

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from gyrolab.core.notation import expressions, numbers, symbols, words
from gyrolab.course.formulas import course_formulas

#: What Python or sympy writes and mathematics does not (a star between factors is multiplication; β* is a symbol).
CODE_SYNTAX = re.compile(
    r"\*\*|(?<=[\w)])\*(?=[\w(])|\bsqrt\(|Derivative\(|\bEq\(|\bI\b|\btan\b|\batan\b|_|(?<![\w)])-(?=\d)|\(t\)"
)


def _hand_rule(n: int) -> str:
    """The Ukrainian rule as a grammar states it, written independently of CLDR."""
    if n % 10 == 1 and n % 100 != 11:
        return "one"
    if n % 10 in (2, 3, 4) and n % 100 not in (12, 13, 14):
        return "few"
    return "many"


@given(st.integers(min_value=0, max_value=10**7))
def test_babels_plural_rule_is_the_grammars(n):
    assert words.plural_category(n) == _hand_rule(n)
    assert words.plural_category(numbers.reader_number(str(n))) == _hand_rule(n)  # as written: 25 772, grouped


@given(st.integers(min_value=0, max_value=10**5), st.integers(min_value=0, max_value=999))
def test_a_number_written_with_a_fraction_takes_the_genitive_singular(whole, fraction):
    assert words.plural_category(f"{whole},{fraction}") == "other"
    assert words.agreeing(f"{whole},{fraction}", "раз") == "раза"


@pytest.mark.parametrize(
    "number, phrase, expected",
    [
        (54, "надрукована відповідь", "54 надруковані відповіді"),
        (18, "надрукована відповідь", "18 надрукованих відповідей"),
        (21, "надрукована відповідь", "21 надрукована відповідь"),
        (2, "варіант", "2 варіанти"),
        (24, "варіант", "24 варіанти"),
        (12, "варіант", "12 варіантів"),
        (25772, "рік", "25\u00a0772 роки"),
        ("18,613", "рік", "18,613 року"),
        (433, "доба", "433 доби"),
        ("27,32", "доба", "27,32 доби"),
        (5, "доба", "5 діб"),
        ("1,5", "раз", "1,5 раза"),
        (3, "раз", "3 рази"),
        (3, "студент", "3 студенти"),
        (2, "проблема", "2 проблеми"),
        (1, "збігається", "1 збігається"),
        (8, "збігається", "8 збігаються"),
    ],
)
def test_counted_nouns_agree(number, phrase, expected):
    assert words.counted(number, phrase) == expected


def test_an_unknown_phrase_is_refused_not_guessed():
    with pytest.raises(ValueError, match="no forms of 'студентка' are known"):
        words.agreeing(2, "студентка")
    with pytest.raises(TypeError, match="not the float 2.5"):
        words.plural_category(2.5)
    with pytest.raises(ValueError, match="not a number as written"):
        words.plural_category("два")


def test_every_phrase_has_four_forms_and_is_keyed_by_its_form_for_one():
    for key, forms in words.PHRASES.items():
        assert len(forms) == 4 and forms[0] == key, key


def test_capitalized_keeps_proper_names():
    assert words.capitalized("рівняння Лагранжа другого роду") == "Рівняння Лагранжа другого роду"
    assert "рівняння Лагранжа".capitalize() == "Рівняння лагранжа"  # why str.capitalize is not used


def test_numbers_use_the_minus_sign_and_one_rule_for_powers_of_ten():
    assert numbers.reader_number("-2.02e-11") == "−2,02·10⁻¹¹"
    assert numbers.reader_text(-0.5, ".3g") == "−0,5"
    low, high = numbers.PLAIN_RANGE
    for x in (low, 0.5, 84.45, 25776.0, high * 0.9999):
        assert "e" not in numbers.significant(x), x
    for x in (low * 0.999, 2.5e-7, high, 5.787e33):
        assert "e" in numbers.significant(x), x
    # the g formats of reader_text follow the same rule (Python's own g would write 2.578e+04)
    assert numbers.reader_text(25776.0, ".4g") == numbers.reader_number(numbers.significant(25776.0))


@pytest.mark.parametrize("name", sorted(symbols.SYMBOLS))
def test_every_symbol_of_the_table_has_every_form(name):
    s = symbols.symbol(name)
    assert s.python == name
    assert s.latex and s.text and s.html
    assert "_" not in s.text and "\\" not in s.text and "$" not in s.text
    assert "_" not in re.sub(r"<[^>]+>", "", s.html)


def test_a_word_subscript_is_upright_and_never_dropped():
    assert symbols.symbol("omega_pr").latex == r"\omega_{\text{pr}}"
    assert symbols.symbol("T_fall").text == "Tfall"  # not «T»: nothing of a name outside the table is lost in text
    assert symbols.Symbol("T_d", "T", sub="доби").html == "T<sub>доби</sub>"


def _course_relations():
    for f in course_formulas():
        yield f"({f.ref}) {f.symbol}", sp.Eq(f.lhs, f.expr, evaluate=False), f


@pytest.mark.parametrize(
    "where, relation, formula", list(_course_relations()), ids=lambda v: v if isinstance(v, str) else ""
)
def test_every_course_formula_reads_as_mathematics(where, relation, formula):
    text = expressions.expression_text(relation)
    assert CODE_SYNTAX.findall(text) == [], (where, text)
    for s in formula.parameters:  # nothing of the formula is lost
        assert symbols.symbol(s.name).text in text, (where, s.name, text)
    tex = expressions.expression_latex(formula.expr)
    assert r"\tan" not in tex and "." not in re.sub(r"\\[a-zA-Z]+", "", tex).replace("...", ""), (where, tex)


@pytest.mark.parametrize("function", [sp.asin, sp.acos, sp.atan, sp.acot, sp.tan, sp.cot, sp.log])
def test_every_trigonometric_function_is_typeset_by_its_ukrainian_name(function):
    """sympy writes ``\\operatorname{acos}`` and ``\\log``, which a reader would see as «acos», «log»; the book writes
    arccos, arctg, ln."""
    x = sp.Symbol("x")
    tex = expressions.expression_latex(function(x / 2) ** 2 + function(x))
    names = set(re.findall(r"\\(?:operatorname\{)?([a-z]+)", tex)) - {"left", "right", "frac"}
    assert len(names) == 1 and names <= {"arcsin", "arccos", "arctg", "arcctg", "tg", "ctg", "ln"}, tex


def test_the_syntax_check_finds_what_sympy_writes():
    f = next(f for f in course_formulas() if f.number == "4.9")
    planted = sp.sstr(sp.Eq(f.lhs, f.expr, evaluate=False))  # what the CLI printed before: «Eq(alpha_dot, -J_1*a**2*…)»
    assert set(CODE_SYNTAX.findall(planted)) >= {"*", "**", "_", "Eq("}
    assert expressions.expression_text(sp.Eq(f.lhs, f.expr)) == "α̇ = −J₁a² tg β*/(2H cos β*)"


def test_time_derivatives_read_with_dots():
    t = sp.Symbol("t")
    d1, d2, H = sp.Function("delta_1")(t), sp.Function("delta_2")(t), sp.Function("H")(t)
    assert expressions.expression_text(2 * H * sp.cos(d2) * d1.diff(t)) == "2H δ̇₁ cos δ₂"
    assert expressions.expression_text(d1.diff(t, 2)) == "δ̈₁"
    assert (
        expressions.expression_text(
            sp.Matrix([sp.Function("K")(t), -sp.Function("K")(t) * sp.cos(sp.Function("beta_K")(t)), 1])
        )
        == "(K, −K cos βK, 1)"
    )


def test_decimal_floats_in_formulas_are_written_as_a_reader_writes_them():
    x = sp.Symbol("x")
    assert expressions.expression_text(sp.Float(0.5) * x) == "0,5x"
    assert expressions.expression_latex(sp.Float(0.5) * x) == "0{,}5 x"
    assert Decimal("2.0")  # a reminder that «2,0» is a fraction for the plural rule:
    assert words.agreeing("2,0", "доба") == "доби" and words.agreeing("5,0", "доба") == "доби"
