"""The checker must fail when it should: a planted mismatch, a stale erratum, a wrong hypothesis."""

import dataclasses

import pytest

from gyrolab import get_task
from gyrolab.core import errata as errata_mod
from gyrolab.core.check import AnswerMismatch, compare_task, verify_all, verify_task
from gyrolab.core.errata import Erratum, answer_errata
from gyrolab.course.registry import all_tasks
from gyrolab.present.views import ComparisonTable


def test_all_tasks_verify_every_printed_answer():
    """Every printed cell of every answer table is compared (the counts are those of the seed's tables)."""
    results = verify_all(all_tasks())
    counts = {task_id: len(rows) for task_id, rows in results.items() if rows}
    assert counts == {
        "1.1": 54,
        "1.2": 27,
        "1.3": 2,
        "1.4": 2,
        "1.5": 2,
        "2.8": 9,
        "2.9": 9,
        "2.10": 18,
        "2.11": 18,
        "2.12": 18,
        "2.13": 27,
        "4.1": 18,
        "4.2": 18,
        "5.1": 24,  # «Поза практикумом»: our own answers, as data
        "5.2": 12,
        "5.3": 18,
        "5.4": 18,
    }


def _with_printed(task, variant, quantity, text, monkeypatch):
    answers = task.printed_answers()
    printed, unit = answers[variant][quantity]
    answers[variant][quantity] = (dataclasses.replace(printed.parse(text)), unit)
    monkeypatch.setattr(type(task), "printed_answers", lambda self: answers if self.id == task.id else {})


def test_planted_mismatch_fails(monkeypatch):
    task = get_task("1.1")
    _with_printed(task, "mars", "T_m", "3.265", monkeypatch)
    with pytest.raises(AnswerMismatch, match="task 1.1 mars T_m: printed 3.265, ours 3.255 .* MISMATCH"):
        verify_task(task)
    with pytest.raises(AnswerMismatch):
        ComparisonTable(task)


def _replace_errata(monkeypatch, new):
    monkeypatch.setattr(errata_mod, "answer_errata", lambda: tuple(new))
    import gyrolab.core.check as check_mod

    monkeypatch.setattr(check_mod, "answer_errata", lambda: tuple(new))


def test_erratum_that_no_longer_reproduces_fails(monkeypatch):
    """If the book's value were right after all, the erratum would be stale."""
    task = get_task("1.1")
    _with_printed(task, "earth", "T", "2.110", monkeypatch)
    with pytest.raises(AnswerMismatch, match="STALE ERRATUM: the answer table prints 2.110, the erratum says 4.220"):
        verify_task(task)


def test_erratum_whose_hypothesis_fails_is_stale(monkeypatch):
    new = [dataclasses.replace(e, hypothesis="factor 3") if e.id == "A-1.1-earth-T" else e for e in answer_errata()]
    _replace_errata(monkeypatch, new)
    with pytest.raises(AnswerMismatch, match="hypothesis 'factor 3' gives 6.330, not the printed 4.220"):
        verify_task(get_task("1.1"))


def test_erratum_recording_a_different_value_is_stale(monkeypatch):
    new = [dataclasses.replace(e, ours="2.111") if e.id == "A-1.1-earth-T" else e for e in answer_errata()]
    _replace_errata(monkeypatch, new)
    with pytest.raises(AnswerMismatch, match="our value is now 2.110, the erratum records 2.111"):
        verify_task(get_task("1.1"))


def test_erratum_for_an_agreeing_value_is_stale(monkeypatch):
    extra = Erratum("X", "1.1", "mars", "T_m", "3.255", "3.255", "c", "e", "typo")
    _replace_errata(monkeypatch, list(answer_errata()) + [extra])
    with pytest.raises(AnswerMismatch, match="now agrees with the book"):
        verify_task(get_task("1.1"))


def test_erratum_for_a_nonexistent_answer_fails(monkeypatch):
    extra = Erratum("X", "1.3", "solid_ball", "H", "1", "2", "c", "e", "typo")
    _replace_errata(monkeypatch, list(answer_errata()) + [extra])
    with pytest.raises(AnswerMismatch, match="has no printed answer"):
        compare_task(get_task("1.3"))
    other = Erratum("Y", "1.3", "hollow_ball", "T", "1", "2", "c", "e", "typo")
    _replace_errata(monkeypatch, list(answer_errata()) + [other])
    with pytest.raises(AnswerMismatch, match="which has no printed answers"):
        compare_task(get_task("1.3"))


def test_unknown_hypothesis_kind_is_an_error(monkeypatch):
    new = [dataclasses.replace(e, hypothesis="magic 2") if e.id == "A-1.1-earth-T" else e for e in answer_errata()]
    _replace_errata(monkeypatch, new)
    with pytest.raises(ValueError, match="unknown hypothesis 'magic 2'"):
        verify_task(get_task("1.1"))


def test_override_hypothesis_recomputes(monkeypatch):
    """g = 9.8 m/s² reproduces the Earth's printed 2.007 s too (mentioned in the evidence)."""
    new = [
        dataclasses.replace(e, hypothesis="override g=9.8 m/s^2") if e.id == "A-1.1-earth-T_m" else e
        for e in answer_errata()
    ]
    _replace_errata(monkeypatch, new)
    verify_task(get_task("1.1"))
