"""The judge on what students type (issue 25, item 4): each case the review found, as the student typed it."""

from __future__ import annotations

import re
import time

import pytest

from gyrolab.teach.typed.key import AnswerKey, check_answer

# (task, variant, answer, typed, verdict, a phrase of the message)
CASES = [
    # degrees, minutes and seconds: the parts added with the sign of the first, not multiplied
    ("4.10", "1", "beta^*", "-4° 6′ 24″", "right", "Правильно"),
    ("4.10", "1", "beta^*", "−4°6'24\"", "right", "Правильно"),
    ("4.10", "1", "beta^*", "-4 ° 6 ′ 24 ″", "right", "Правильно"),
    ("4.10", "1", "beta^*", "4° 6′ 24″", "wrong", "Перевірте знак"),
    ("4.10", "1", "beta^*", "-4° 75′", "unreadable", "менше 60"),
    ("4.10", "1", "beta^*", "-4° 6′ 24″ Гц", "unreadable", "пишіть підряд"),
    ("4.10", "1", "beta^*", "-4,1° 6", "unreadable", "пишіть підряд"),
    # two primes, two apostrophes, Word's ” are seconds; º (the ordinal indicator) a degree
    ("4.10", "1", "beta^*", "-4° 6' 24''", "right", "Правильно"),
    ("4.10", "1", "beta^*", "-4° 6′ 24′′", "right", "Правильно"),
    ("4.10", "1", "beta^*", "-4° 6′ 24”", "right", "Правильно"),
    ("4.10", "1", "beta^*", "-4,11º", "right", "Правильно"),
    ("4.10", "1", "beta^*", "-14784''", "right", "Правильно"),
    # a hedge is never right, and a word is judged whole
    ("2.10", "1", "direction", "горизонтально або вертикально", "wrong", "одна відповідь"),
    ("2.11", "1", "direction", "горизонтальний чи вертикальний", "wrong", "одна відповідь"),
    ("2.10", "1", "direction", "гориз/верт", "wrong", "одна відповідь"),
    ("2.10", "1", "direction", "горизонтальний вертикальний", "wrong", "одна відповідь"),
    ("2.10", "1", "direction", "горизонтальновертикально", "wrong", "Неправильно"),
    ("2.10", "1", "direction", "горизонтально", "right", "Правильно"),
    ("2.10", "1", "direction", "Гориз.", "right", "Правильно"),
    # Гц is never an angular rate, nor рад/с a frequency: the ω = 2πf hint
    ("4.1", "1", "omega_1", "0,0624 Гц", "wrong_unit", "ω = 2πf"),
    ("4.1", "1", "omega_2", "2618 Гц", "wrong_unit", "ω = 2πf"),
    ("4.9", "1", "omega_dr", "6,3e-8 Гц", "wrong_unit", "ω = 2πf"),
    ("2.12", "1", "f", "5234 рад/с", "wrong_unit", "ω = 2πf"),
    ("2.12", "1", "f", "50000 об/хв", "wrong_unit", "ω = 2πf"),
    # identities proved: double angles
    ("2.1", "1", "dcm[1,2]", "-2sin(β/2)cos(β/2)", "right", "тотожно"),
    ("2.1", "1", "dcm[1,2]", "2sin(β/2)cos(β/2)", "wrong", "знак"),
    ("2.1", "1", "dcm[1,2]", "-2tg(β/2)/(1+tg(β/2)^2)", "right", "тотожно"),
    ("2.1", "1", "dcm[1,2]", "-sin(β/2)", "wrong", "не дорівнює"),
    # a number without a unit where one is needed
    ("4.10", "1", "beta^*", "-4,11", "no_unit", "Вкажіть одиницю"),
    ("2.16", "1", "T_nut", "159", "no_unit", "Вкажіть одиницю"),
    # precision counted in the student's own unit
    ("2.16", "1", "T_nut", "1,37·10^7 с", "right", "Правильно"),
    ("2.16", "1", "T_nut", "1,4·10^7 с", "imprecise", "щонайменше 3 значущі цифри"),
    ("4.1", "1", "omega_1", "0,596 об/хв", "right", "Правильно"),
    ("1.1", "earth", "T_c", "1,41 год", "right", "Правильно"),
    ("4.10", "1", "beta^*", "-246′", "right", "Правильно"),
    # fractions as numbers; the decimal comma in expressions
    ("4.2", "1", "omega_1", "1/2", "right", "Правильно"),
    ("1.3", "solid_ball", "T", "7/100 Дж", "right", "Правильно"),
    ("1.3", "solid_ball", "T", "7/10 Дж", "wrong", "порядку величини"),
    ("2.1", "1", "dcm[1,2]", "-0,5 sin(β)·2", "right", "тотожно"),
    # powers without ^, unit words and letter cases students use, Word's multiplication dots
    ("1.1", "earth", "J", "7,935·10^37 кг*м2", "right", "Правильно"),
    ("1.1", "earth", "J", "7,935·10^37 kg m2", "right", "Правильно"),
    ("2.12", "1", "f", "833 с-1", "right", "Правильно"),
    ("2.10", "1", "M", "7,29 1e-5 Н·м", "right", "Правильно"),  # a scale in e-notation is no power
    ("2.12", "1", "f", "833 гц", "right", "Правильно"),
    ("2.12", "1", "f", "833 ГЦ", "right", "Правильно"),
    ("2.16", "1", "T_nut", "1,37·10^7 сек", "right", "Правильно"),
    ("2.16", "1", "T_nut", "159 днів", "right", "Правильно"),
    ("2.16", "1", "T_nut", "0,435 року", "right", "Правильно"),
    ("1.1", "earth", "T_c", "84,5 хвилин", "right", "Правильно"),
    ("1.1", "earth", "T_c", "5067 сек", "right", "Правильно"),
    ("1.1", "earth", "T_c", "84,5 мин", "right", "Правильно"),
    ("1.1", "earth", "T_c", "1,41 година", "right", "Правильно"),
    ("1.1", "earth", "L_c", "6378 КМ", "right", "Правильно"),
    ("4.9", "1", "omega_dr", "0,0227 град/ч", "right", "Правильно"),
    ("4.9", "1", "omega_dr", "0,0227 градусів/год", "right", "Правильно"),
    ("2.10", "1", "M", "7,29⋅10^-5 Н∙м", "right", "Правильно"),
    ("2.10", "1", "M", "7,29•10^-5 Н•м", "right", "Правильно"),
    ("2.1", "1", "dcm[1,2]", "−1⋅sin(β)∙1•1", "right", "тотожно"),
    # a whole number ending in zeros is judged as its power of ten is
    ("4.1", "1", "omega_2", "2620 рад/с", "imprecise", "щонайменше 4 значущі цифри"),
    ("4.1", "1", "omega_2", "2,62e3 рад/с", "imprecise", "щонайменше 4 значущі цифри"),
    # a message names what the student typed, never a space it made up
    ("2.1", "1", "dcm[1,2]", "β°", "unreadable", "символ «°»"),
]


@pytest.mark.parametrize("task, variant, quantity, typed, verdict, says", CASES)
def test_the_judge_reads_what_students_type(task, variant, quantity, typed, verdict, says):
    r = check_answer(task, variant, quantity, typed)
    assert r.status == verdict and says in r.message, r


def test_a_space_the_student_did_not_type_is_never_named():
    assert "« »" not in check_answer("2.1", "1", "dcm[1,2]", "β°").message
    assert "« »" not in check_answer("2.1", "1", "dcm[1,2]", "β  ?").message


@pytest.mark.parametrize(
    "typed",
    ["833 Гц", "833 hertz", "833 Н·м", "833 m**(1/2)", "833 second -1", "833 newton * meter", "0,0624 Гц", "833 dB"],
)
def test_no_message_names_a_unit_in_pints_english(typed):
    for task, variant, quantity in [("2.12", "1", "f"), ("4.1", "1", "omega_1"), ("1.3", "solid_ball", "T")]:
        message = check_answer(task, variant, quantity, typed).message
        own = re.sub(r"«[^»]*»", "", message)  # what the student typed, echoed, may be English
        assert not re.search(r"hertz|second|meter|newton|joule|kilogram|dimensionless|\*\*", own), message
        assert "кг·м²·с⁻²" not in message  # energy is Дж


def test_the_slowest_identity_stays_within_the_cost_limit():
    """Double and half angles are proved within the bounded cost: each within the house's bound for one typed answer
    (under 1 s of the judge's own CPU, as tests/test_selfcheck_hostile.py holds every costly answer; ~0,3 s here on an
    idle machine, 0,39 s once under the suite's two workers). The response target (≤ 100 ms) is a benchmark's
    business, benchmarks/selfcheck.py, not a timed test."""
    hard = [
        ("2.1", "1", "dcm[1,2]", "-2sin(β/2)cos(β/2)"),
        ("2.1", "1", "dcm[1,2]", "-4sin(β/4)cos(β/4)cos(β/2)"),
        ("2.1", "1", "dcm[1,2]", "-sin(β/12)*(sin(β/12)^2 + cos(β/12)^2)"),
        ("2.1", "1", "dcm[1,1]", "(cos(β/2)^2 - sin(β/2)^2)(cos(γ/2)^2 - sin(γ/2)^2)"),
        ("2.3", "4", "dcm[3,2]", "2sin(ψ/2)cos(ψ/2)sin(ϑ/2)^2 - 8sin(φ/4)cos(φ/4)cos(ψ)sin(ϑ)cos(φ/2)"),
        ("2.7", "5", "w_tr[3]", "-b*omega^2*(-sin(lambda*t/2)^2 + cos(lambda*t/2)^2)"),
    ]
    key = AnswerKey()
    worst = 0.0
    for task, variant, quantity, typed in hard:
        answer = key.answer(task, variant, quantity)
        key.solution(task, variant)
        start = time.process_time()
        r = key.judge(task, variant, answer, typed)
        worst = max(worst, time.process_time() - start)
        assert r.status in ("right", "wrong", "unreadable"), r
    assert worst < 1.0, worst
    assert check_answer("2.1", "1", "dcm[1,2]", "-sin(β/13)").status == "unreadable"  # beyond the limit
