import pytest
import sympy as sp

from gyrolab.core.formula import Formula, FormulaDimensionError
from gyrolab.core.notation.numbers import reader_latex, reader_quantity_latex, significant
from gyrolab.core.units import Q_, as_quantity

m, v = sp.symbols("m v")


def test_result_unit_is_computed_and_checked():
    f = Formula("E", m * v**2 / 2, "J")
    assert f.evaluate(m=Q_(2, "kg"), v=Q_(3, "m/s")).to("J").magnitude == pytest.approx(9)
    wrong = Formula("E", m * v / 2, "J", section="1.1.3")
    with pytest.raises(FormulaDimensionError, match=r"formula E \(1\.1\.3\).*\[mass\] \* \[length\] / \[time\]"):
        wrong.evaluate(m=Q_(2, "kg"), v=Q_(3, "m/s"))


def test_missing_parameter_and_wrong_type():
    f = Formula("Q", m * v, "kg*m/s")
    with pytest.raises(ValueError, match="needs v; given: m"):
        f.evaluate(m=Q_(1, "kg"))
    with pytest.raises(TypeError, match="v must be a pint Quantity, got float"):
        f.evaluate(m=Q_(1, "kg"), v=3.0)


def test_mixed_input_units_are_converted():
    f = Formula("Q", m * v, "kg*m/s")
    assert f.evaluate(m=Q_(100, "g"), v=Q_(36, "km/h")).magnitude == pytest.approx(1.0)


def test_latex_formatting():
    assert reader_latex(significant(5.7866e33)) == r"5{,}787 \cdot 10^{33}"
    assert reader_latex(significant(9.9996e-6)) == r"1{,}000 \cdot 10^{-5}"
    assert reader_latex(significant(84.45)) == "84{,}45"
    assert reader_quantity_latex(Q_(2, "m/s")) == r"2\ \text{м}/\text{с}"
    assert reader_quantity_latex(Q_(2.5, "m/s")) == r"2{,}500\ \text{м}/\text{с}"
    assert reader_latex(significant(0.002)) == r"2{,}000 \cdot 10^{-3}"


def test_as_quantity_errors():
    with pytest.raises(TypeError, match="bare number"):
        as_quantity(3.0)
    with pytest.raises(ValueError, match="wrong dimension"):
        as_quantity("3 s", "m")
    with pytest.raises(TypeError, match="must be a number"):
        as_quantity([1], "m")
