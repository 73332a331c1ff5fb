"""The qualitative answers of chapters 2 and 4 against the full model (gyrolab.course.confirmations, issue 15).

For every task the full model confirms: each ratio changes in the formula's direction and agrees with the formula's
ratio within the row's tolerance — twice the first term the approximation neglects (its small parameter is computed
from the situation's data, never tuned to the result) plus the measurement's resolution — and the runs keep their
invariants.  Further tests check what the full motion adds (second-order changes, the exact arctangent, the Magnus
drift ∝ S³, the sense of Euler's wobble), so that a model or a measurement that went wrong would fail them.
"""

import math
import re

import pytest

from gyrolab.core.invariants import InvariantError
from gyrolab.course.chapter4.tasks import planet_angular_rate
from gyrolab.course.confirmations import (
    INVARIANT_UK,
    MEASUREMENT_RTOL,
    Check,
    Confirmation,
    by_sign,
    direction,
    general,
    number,
)
from gyrolab.course.confirmations import chapter2 as C2
from gyrolab.course.confirmations import chapter4 as C4
from gyrolab.course.planets import get_planet
from gyrolab.present.confirmation_views import ConfirmationView, confirmation

CONFIRMED = ("2.14", "2.15", "2.16", "4.3", "4.5", "4.7", "4.10", "4.13", "4.14", "4.19", "4.20")
#: Runs of the full equations at rtol = 1e-10 keep energy and angular momenta to this relative level.
INVARIANT_TOL = 1e-8


@pytest.fixture(scope="module")
def results():
    """Every confirmation, computed once (GYROLAB_CACHE=off: afresh)."""
    ids = (*C2.CONFIRMATIONS, *C4.TASK_IDS)
    return {t: confirmation(t) for t in ids}


def test_every_qualitative_task_has_a_confirmation(results):
    assert set(results) == {"2.14", "2.15", "2.16", *(f"4.{k}" for k in range(3, 21))}
    for task_id, c in results.items():
        assert c.task_id == task_id
        if c.applicable:
            assert c.checks and c.verdict_uk.split(" — ")[0] in ("підтверджено", "уточнено")
        else:
            assert c.verdict_uk.startswith("модель не застосовна: ") and len(c.reason_uk) > 20


@pytest.mark.parametrize("task_id", CONFIRMED)
def test_direction_and_ratio_agree_with_the_formula(results, task_id):
    c = results[task_id]
    assert c.confirmed, [(k.label_uk, k.deviation, k.tolerance) for k in c.checks]
    for k in c.checks:
        if k.formula is None:
            continue
        assert 0 < k.tolerance < 0.1, k.label_uk  # a stated bound of a small parameter, never "anything goes"
        assert abs(k.deviation) <= k.tolerance, (k.label_uk, k.deviation, k.tolerance)
        if k.ratio:
            assert k.direction_model == k.direction_formula, k.label_uk


@pytest.mark.parametrize("task_id", [t for t in CONFIRMED if t not in ("4.7", "4.10", "4.14")])
def test_the_runs_keep_their_invariants(results, task_id):
    """Energy and angular momenta of every run used (the compass's precession equations have none)."""
    assert results[task_id].invariant_drift < INVARIANT_TOL


def test_compass_equilibrium_is_the_exact_arctangent(results):
    """The compass's identity: its equilibrium lies along the horizontal apparent rotation, −arctg(V/(Rω cos φ))."""
    exact = results["4.10"].check("та сама похибка за arctg")
    assert abs(exact.deviation) < 1e-9
    linear = results["4.10"].check("швидкісна похибка")
    x = math.tan(math.radians(-exact.formula))
    assert linear.deviation == pytest.approx(-(x**2) / 3, rel=0.05)  # |arctg x| < |x| by x²/3: the cubic term


# --- what the full motion adds, checked so that it could fail -----------------------------------------------------
def test_slow_rotor_shows_the_change_the_formulas_neglect(results):
    c = results["4.3"]
    inst = C4._instrument()
    g = get_planet("earth").gravity.to("m/s^2").magnitude
    Jp = inst["J_e"] + inst["m"] * inst["l"] ** 2
    H = inst["J"] * 2000 * 2 * math.pi / 60
    eps_before, eps_after = (Jp * inst["m"] * g * inst["l"] / h**2 for h in (H, H / 2))
    slow = c.check("менша частота ω₁ (повільний")
    # exactly ω₁ = mgl/H·(1 − ε + …): the ratio falls short of 2 by ≈ ε_after − ε_before, first order in ε
    assert -slow.deviation == pytest.approx(eps_after - eps_before, rel=0.2)
    fast = c.check("менша частота ω₁ (n = 30")
    assert abs(fast.deviation) < abs(slow.deviation) / 100
    for row in ("добуток ω₁ω₂ (повільний", "різниця ω₂ − ω₁ (повільний"):
        assert abs(c.check(row).deviation) < 2e-6  # exact in the linear theory; the modal runs' amplitude is 1e-3 rad


def test_rigid_ring_precesses_slower_by_the_inertia_term(results):
    """2.15: exactly J_e ω² sin β cos β − Hω cos β = M, so the ring's period is longer by (ω/λ)·cos i."""
    row = results["2.15"].check("період регресії")
    n_s, n_m = (
        2 * math.pi / p.to("s").magnitude
        for p in (get_planet("earth").orbital_period, get_planet("moon").orbital_period)
    )
    inc = math.radians(5 + 9 / 60)
    predicted = 0.75 * n_s**2 / n_m * math.cos(inc) / (2 * n_m) * math.cos(inc)
    assert row.deviation == pytest.approx(predicted, rel=0.02)


def test_precession_goes_toward_the_moment_and_against_the_spin_sense():
    r = C2.steady_precession(5e-4, 3e-4, 2000.0, 1.0, 0.05, periods=10)
    assert r["rate"] < 0 and r["toward_moment"] > 0.999
    flipped = C2.steady_precession(5e-4, 3e-4, 2000.0, 1.0, -0.05, periods=10)
    assert flipped["rate"] > 0 and flipped["toward_moment"] > 0.999


def test_euler_wobble_is_prograde_for_an_oblate_body_only():
    oblate = C2.free_wobble(1.0, 0.9, 10.0)
    prolate = C2.free_wobble(1.0, 1.2, 10.0)
    assert oblate["nu"] == pytest.approx((1.0 - 0.9) / 0.9 * 10.0, rel=1e-7)
    assert prolate["nu"] == pytest.approx((1.0 - 1.2) / 1.2 * 10.0, rel=1e-7)  # negative: against the spin


def test_moon_velocity_error_is_not_small(results):
    c = results["4.15"]
    assert c.verdict_uk.startswith("уточнено — ")
    fast = c.check("швидкісна похибка, Місяць / Земля (60")
    assert fast.tolerance == 0 and not fast.agrees and fast.direction_model == fast.direction_formula == 1
    phi, V = math.radians(60), 60 / 3.6
    x = {
        p: V
        / (
            get_planet(p).radius.to("m").magnitude
            * planet_angular_rate(get_planet(p)).to("rad/s").magnitude
            * math.cos(phi)
        )
        for p in ("earth", "moon")
    }
    assert fast.model == pytest.approx(math.atan(x["moon"]) / math.atan(x["earth"]), rel=1e-6)
    assert c.check("швидкісна похибка, Місяць / Земля (0.36").agrees


def test_magnus_drift_after_an_outer_impact_grows_as_the_cube_of_the_impulse(results):
    c = results["4.20"]
    assert c.verdict_uk.startswith("уточнено — ")
    args = (C4.DEMO_GIMBAL, 1e-4, 6e-5, 2000.0)
    small, large = (C4.gimbal_impact(*args, s, "outer", periods=12) for s in (1e-3, 2e-3))
    inner = C4.gimbal_impact(*args, 2e-3, "inner", periods=12)
    assert small["drift"] < 0 and large["drift"] < 0
    theta = 2e-3 / (1e-4 * 2000.0)
    assert large["drift"] / small["drift"] == pytest.approx(
        8.0, rel=C4.tolerance(4 * theta**2)
    )  # tan β* ≈ S/H, a = S/A
    assert abs(inner["drift"]) < 1e-6 * abs(large["drift"])


def test_drift_under_a_constant_moment_is_the_precession_law():
    rows = [C4.gimbal_step_drift(C4.DEMO_GIMBAL, 5e-4, 3e-4, w, 1e-4) for w in (3000.0, 1500.0)]
    for r in rows:
        assert r["drift"] == pytest.approx(r["drift_formula"], rel=1e-6)
    assert rows[1]["nutation"] / rows[0]["nutation"] == pytest.approx(4.0, rel=1e-3)  # the nutation ∝ L/H²


# --- the types and the view -------------------------------------------------------------------------------------------
def test_check_rules():
    assert direction(1.5) == 1 and direction(0.999, 1e-2) == 0
    with pytest.raises(ValueError, match="positive"):
        direction(-1.0)
    with pytest.raises(InvariantError, match="no note"):
        _ = Check("x", 2.0, 3.0, 0.01).verdict_uk
    assert Check("x", 2.0, 3.0, 0.01, note_uk="інакше").verdict_uk == "уточнено — інакше"
    with pytest.raises(ValueError, match="why"):
        Confirmation("4.4", "", "щось")
    assert C4.tolerance(0.7) == 0 and C4.tolerance(0.1) == pytest.approx(0.2 + MEASUREMENT_RTOL)


def test_view_writes_numbers_as_a_ukrainian_reader(results):
    view = ConfirmationView.of(*(results[t] for t in ("4.3", "4.20", "4.4")))
    text, md = repr(view), view._repr_markdown_()
    assert "⟦" not in text and "⟦" not in md
    assert "1,9999 (збільшиться)" in md and "0,50004 (зменшиться)" in md
    assert "| 4.4 |" in md and "Модель не застосовна" in text
    assert number(2.5) == "⟦2.5⟧"
    with pytest.raises(ValueError, match="no confirmation"):
        confirmation("4.1")


# --- the review's points: what the text says must follow from what was computed ---------------------------------------
ALL_TASKS = ("2.14", "2.15", "2.16", *(f"4.{k}" for k in range(3, 21)))
#: A straight apostrophe between Cyrillic letters (the reader's text uses the typographic ’).
STRAIGHT_APOSTROPHE = re.compile(r"[\u0400-\u04FF]'[\u0400-\u04FF]")


@pytest.fixture(scope="module")
def texts(results):
    """Markdown and plain text of every task's view (from the computed confirmations)."""
    views = {t: ConfirmationView.of(results[t]) for t in ALL_TASKS}
    return {t: (v._repr_markdown_(), repr(v)) for t, v in views.items()}


@pytest.mark.parametrize("task_id", ALL_TASKS)
def test_no_straight_apostrophe_in_any_view(texts, task_id):
    for text in texts[task_id]:
        assert not STRAIGHT_APOSTROPHE.search(text), STRAIGHT_APOSTROPHE.search(text)[0]


def test_the_straight_apostrophe_test_can_fail():
    assert STRAIGHT_APOSTROPHE.search("пружних в'язей") and not STRAIGHT_APOSTROPHE.search("пружних в’язей")


def test_the_drift_line_names_only_the_invariants_checked(results, texts):
    """4.13: the moment L works on β, so T is not conserved and only H and K_outer are checked —
    the text must say so."""
    c = results["4.13"]
    assert c.invariants_uk == (INVARIANT_UK["H"], INVARIANT_UK["K_outer"])
    for text in texts["4.13"]:
        line = next(x for x in text.splitlines() if "інваріанти руху" in x)
        assert "енергія" not in line and INVARIANT_UK["K_outer"] in line
    assert "енергія T − Mβ" in results["2.14"].invariants_uk  # under the constant moment, the energy with its potential
    for t in CONFIRMED:
        if math.isfinite(results[t].invariant_drift):
            assert results[t].invariants_uk, t
    with pytest.raises(ValueError, match="invariants_uk"):
        Confirmation("4.3", "модель", "щось", invariant_drift=1e-14)


def test_direction_words_follow_the_computed_sign(results, texts):
    md = {t: texts[t][1] for t in ("2.14", "2.15", "4.10")}
    ring = results["2.15"].check("період регресії")
    assert ("повільніше" in md["2.15"]) == (ring.model > ring.formula) and ("швидше" in md["2.15"]) == (
        ring.model < ring.formula
    )
    linear = results["4.10"].check("швидкісна похибка")
    assert ("% менший" in md["4.10"]) == (abs(linear.model) < abs(linear.formula))
    assert "прецесія зворотна" in md["2.14"] and "на захід" in md["2.14"]  # the Earth's precession is retrograde
    assert by_sign(-1.0, "більший", "менший") == "менший" and by_sign(2.0, "більший", "менший") == "більший"
    with pytest.raises(InvariantError):
        by_sign(0.0, "більший", "менший")
    with pytest.raises(InvariantError):
        by_sign(float("nan"), "більший", "менший")


def test_precession_direction_is_an_angle_within_its_derived_tolerance():
    """The angle to M is first order in the nutation (a cosine would be second): over a half-integer number of nutation
    periods the nutation does not cancel and the angle reaches the order of its term, yet stays within twice it."""
    whole = C2.steady_precession(5e-4, 3e-4, 2000.0, 1.0, 0.05, periods=10)
    half = C2.steady_precession(5e-4, 3e-4, 2000.0, 1.0, 0.05, periods=10.5)
    assert whole["angle"] < whole["angle_term"] / 100
    assert half["angle_term"] / 10 < half["angle"] <= 2 * half["angle_term"]
    row = C2.confirm_2_14().check("кут між зміщенням осі")
    assert row.absolute_unit_uk == "рад" and row.formula == 0 and row.deviation == row.model
    assert row.tolerance < 1e-6  # the cosine's 3·10⁻⁷ let through angles up to 8·10⁻⁴ rad
    with pytest.raises(ValueError, match="relatively"):
        Check("x", 1.0, 1.0, 0.1, absolute_unit_uk="рад")


def test_the_2_16_text_is_built_from_the_simulated_part_of_a_period(monkeypatch):
    monkeypatch.setattr(C2, "WOBBLE_PERIODS", 0.25)
    c = C2.confirm_2_16()
    assert c.confirmed and "⟦0.25|період⟧ обходу" in c.situation_uk
    assert C2.free_wobble(1.0, 0.9, 10.0, periods=0.25)["periods"] == 0.25


def test_inputs_in_the_text_are_the_values_used(results):
    sol = C2.solve_starred("2.14")
    eps = next(g.value for g in sol.given if g.symbol == "epsilon").to("deg").magnitude
    assert f"ε = {number(eps, '.4g')}°" in results["2.14"].situation_uk
    assert number(C2.observed("chandler_period")[0].magnitude, ".3g", "доба") in results["2.16"].notes_uk[-1]
    assert number(C2.observed("moon_node_period")[0].magnitude, ".4g", "рік") in results["2.15"].notes_uk[-1]
    assert f"{number(C4.SLOW_SPEED * 3.6, '.3g')} км/год" in results["4.15"].refinement_uk
    assert f"Jₑ = {number(C4.DEMO_ROTOR_J_E, '.2g')}" in results["4.13"].situation_uk
    assert (
        f"n = {number(C4.SLOW_ROTOR_RPM, '.5g')} → {number(C4.SLOW_ROTOR_RPM / 2, '.5g')}"
        in results["4.3"].check("менша частота ω₁ (повільний").label_uk
    )
    assert all(
        k.basis_uk for t in CONFIRMED for k in results[t].checks if k.formula is not None
    )  # every tolerance says where it is from


#: A number as the view writes it: digits with an optional decimal comma (superscript powers are not digits).
READER_NUMBER = re.compile(r"\d+(?:,\d+)?")


@pytest.mark.parametrize("task_id", ALL_TASKS)
def test_no_number_is_shown_finer_than_the_integration_can_repeat(texts, task_id):
    """Stored outputs are compared exactly on other machines: at most 5 significant digits (a step of 10⁻⁵ relative,
    far above the integrator's last-bit noise), and no small magnitude written as 0,000… beside ·10ⁿ."""
    for text in texts[task_id]:
        for found in READER_NUMBER.finditer(text):
            digits = found[0].replace(",", "").lstrip("0")
            assert len(digits) <= 5, (found[0], text[max(found.start() - 60, 0) : found.end() + 20])
        assert not re.search(r"(?<![\d,])0,00", text), text


def test_small_magnitudes_take_a_power_of_ten():
    assert (
        general(0.00018, 2) == "1.8e-04" and general(0.021, 2) == "0.021" and general(-0.00038201, 5) == "-3.8201e-04"
    )
    assert number(0.0054, ".2g") == "⟦5.4e-03⟧" and number(30000, ".5g") == "⟦30000⟧"
