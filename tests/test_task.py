"""The task spine's shared solutions: solved once per variant, and read-only because they are shared."""
import dataclasses

import pytest
import sympy as sp

from gyrolab import get_task
from gyrolab.core.units import Q_


def test_a_variant_is_solved_once_and_a_copy_of_the_task_solves_afresh():
    task = get_task("2.12")
    assert task.solve("1") is task.solve("1") is task.solve(1)
    copy = dataclasses.replace(task)
    assert copy.solve("1") is not task.solve("1") and copy.solve("1") == task.solve("1")


def test_solving_with_overrides_is_not_remembered():
    task = get_task("1.1")
    own = task.solve("earth")
    changed = task.solve("earth", {"L": Q_(4, "m")})  # four times the pendulum: twice the period
    assert changed is not own and task.solve("earth") is own
    assert changed.results["T_m"].to("s").m == pytest.approx(2 * own.results["T_m"].to("s").m)


@pytest.mark.parametrize("task_id, variant", [("1.1", "earth"), ("2.12", "1"), ("2.1", "3"), ("3.4", "1")])
def test_a_shared_solution_cannot_be_changed_in_place_but_a_copy_can(task_id, variant):
    s = get_task(task_id).solve(variant)
    for part in (s.results, s.labels, s.symbolic):
        with pytest.raises(TypeError, match="shared and read-only"):
            part["x"] = 1
        with pytest.raises(TypeError, match="shared and read-only"):
            part.update(x=1)
    mine = dict(s.symbolic)
    mine["x"] = 1  # a copy is the student's own
    assert "x" not in s.symbolic
    for value in s.symbolic.values():
        assert not isinstance(value, sp.MutableDenseMatrix)
        if isinstance(value, dict):
            with pytest.raises(TypeError, match="shared and read-only"):
                value["x"] = 1
