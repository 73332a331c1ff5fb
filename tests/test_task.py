"""The task spine: every call solves afresh, so a solution is its caller's own; overrides replace given data."""

import pytest

from gyrolab import get_task
from gyrolab.core.units import Q_


@pytest.mark.parametrize("task_id, variant", [("1.1", "earth"), ("2.12", "1"), ("2.1", "3"), ("3.4", "1")])
def test_each_solve_is_the_callers_own(task_id, variant):
    task = get_task(task_id)
    first = task.solve(variant)
    first.results["x"] = 1  # a student's experiment changes only their own copy
    first.symbolic["x"] = 1
    again = task.solve(variant)
    assert again is not first and "x" not in again.results and "x" not in again.symbolic
    assert again.labels == first.labels and set(again.symbolic) == set(first.symbolic) - {"x"}


def test_solving_with_overrides_changes_only_that_solution():
    task = get_task("1.1")
    own = task.solve("earth")
    changed = task.solve("earth", {"L": Q_(4, "m")})  # four times the pendulum: twice the period
    assert changed.results["T_m"].to("s").m == pytest.approx(2 * own.results["T_m"].to("s").m)
    assert task.solve("earth").results["T_m"] == own.results["T_m"]


def test_a_variant_may_be_named_by_its_label_or_number():
    task = get_task("2.12")
    assert task.solve(1).variant == task.solve("1").variant == "1"
    assert get_task("1.1").solve("Земля").variant == "earth"
