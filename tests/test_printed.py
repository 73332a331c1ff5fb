import pytest
from hypothesis import given
from hypothesis import strategies as st

from gyrolab.core.printed import PrintedNumber, parse_printed


@pytest.mark.parametrize(
    "text, value, ulp",
    [
        ("3.255", 3.255, 1e-3),
        ("7.955e-4", 7.955e-4, 1e-7),
        ("100", 100.0, 1.0),
        ("0,0735", 0.0735, 1e-4),
        ("71 492", 71492.0, 1.0),
        ("1.62e2", 162.0, 1.0),
    ],
)
def test_parse(text, value, ulp):
    p = PrintedNumber.parse(text)
    assert p.value == pytest.approx(value)
    assert p.ulp == pytest.approx(ulp)


def test_agrees_is_half_a_unit_of_the_last_digit():
    p = PrintedNumber.parse("2.007")
    assert p.agrees(2.0065) and p.agrees(2.0074999)
    assert not p.agrees(2.00645) and not p.agrees(2.0076)
    assert not p.agrees(float("nan"))


@pytest.mark.parametrize("bad", ["", "abc", "1.2.3", "1e", "--1"])
def test_parse_rejects_non_numbers(bad):
    with pytest.raises(ValueError, match="not a printed number"):
        PrintedNumber.parse(bad)


def test_parse_rejects_non_strings():
    with pytest.raises(TypeError, match="must be a string"):
        PrintedNumber.parse(3.2)


@given(
    st.floats(min_value=1e-12, max_value=1e12, allow_nan=False),
    st.sampled_from(["1.234", "0.05", "12", "4.220e3", "9.865e-6", "1.2e-3"]),
)
def test_format_like_always_agrees_with_the_value_it_formats(x, template):
    """Our value formatted like a printed number, read back, is within half its last digit."""
    printed = PrintedNumber.parse(template)
    text = printed.format_like(x)
    back = PrintedNumber.parse(text)
    assert back.agrees(x)
    assert back.significant >= min(printed.significant, 1)


def test_format_like_keeps_significant_digits_of_small_values():
    assert PrintedNumber.parse("0.1215").format_like(0.0607702) == "6.077e-2"
    assert PrintedNumber.parse("3.169e5").format_like(316900.4) == "3.169e5"


def test_parse_printed_decimal_comma():
    assert parse_printed("4 334,6") == pytest.approx(4334.6)
