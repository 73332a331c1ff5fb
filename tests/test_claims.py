"""The claims of the prose about how things move (issue 27, item 1): each sentence's words are on its page, and the
full model (or the animation the reader watches) agrees with them; a planted motion that contradicts the words fails.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import nbformat
import numpy as np
import pytest
import sympy as sp

import gyrolab.course.claims.beyond as cb
import gyrolab.course.claims.chapter2 as c2
import gyrolab.course.claims.chapter4 as c4
import gyrolab.course.claims.errata as ce
import gyrolab.present.claims as pc
from gyrolab.core.claim import Claim
from gyrolab.core.errata import text_errata
from gyrolab.core.invariants import InvariantError
from gyrolab.core.units import Q_
from gyrolab.course.claims import CLAIMS as MODEL_CLAIMS
from gyrolab.course.confirmations.chapter4 import confirm_4_20
from gyrolab.course.formulas import course_formulas
from gyrolab.present.claims import CLAIMS as ANIMATION_CLAIMS

BOOK = Path(__file__).resolve().parents[1] / "book"
CLAIMS = MODEL_CLAIMS + ANIMATION_CLAIMS
BY_ID = {c.id: c for c in CLAIMS}
#: Sentences the reviews proved false (issue 27), or undecidable by gyrolab: they must not come back.
FORMER_FALSE = {
    "chapter2": [
        "рушає не туди, куди штовхнули, а під прямим кутом до імпульсу",
        "вісь так само йде під прямим кутом до моменту",
        "Прецесійна теорія відкидає лише швидкі нутаційні коливання",
        "зникає щоразу, коли Місяць чи Сонце перетинає площину екватора",
    ],
    "chapter4": [
        "Кути рамок — частки градуса",
        "нахил змінює знак, і все повторюється",
        "дрібні петлі з вістрями",
        "Найбільша похибка — на курсі точно на північ, бо",
        "заспокоюється лише за кілька годин",
    ],
}


def _prose(page: str) -> str:
    """What the page says in prose: its Markdown cells; for the errata page, its text errata's cards as printed."""
    if page == "errata":
        parts = [f"{t.where} {t.printed} {t.corrected} {t.cause} {t.evidence}" for t in text_errata()]
    else:
        parts = [
            c.source for c in nbformat.read(BOOK / f"{page}.ipynb", as_version=4).cells if c.cell_type == "markdown"
        ]
    return re.sub(r"\s+", " ", " ".join(parts))


def test_claims_have_unique_ids():
    assert len(BY_ID) == len(CLAIMS)


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_a_claims_words_are_on_its_page_once(claim):
    assert _prose(claim.page).count(re.sub(r"\s+", " ", claim.words)) == 1, claim.words


@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.id)
def test_the_model_agrees_with_the_claim(claim):
    assert claim.verify()


@pytest.mark.parametrize("page", sorted(FORMER_FALSE))
def test_the_sentences_proved_false_are_gone(page):
    prose = _prose(page)
    assert [words for words in FORMER_FALSE[page] if words in prose] == []


def test_a_check_that_returns_no_evidence_is_refused():
    with pytest.raises(InvariantError, match="no evidence"):
        Claim("empty", "chapter2", "слова", lambda: "").verify()


# --- planted contradictions: a measurement doctored against the words, and the claim refuses it --------------------
def _doctored(real, **changes):
    """A measurement function returning ``real``'s dict with some entries changed (a value, or a function of the dict
    and the call's arguments)."""

    def fake(*args, **kwargs):
        out = dict(real(*args, **kwargs))
        for key, value in changes.items():
            out[key] = value(out, *args, **kwargs) if callable(value) else value
        return out

    return fake


_REAL_BODY_RATES = cb._body_rates


def _scaled_z(t, y, z):
    """The coning body's rates with the z one 10 % larger: unequal amplitudes."""
    return t, y, 1.1 * z


def _within_the_curve(out, *args, **kwargs):
    """The compass's swing clipped to α₀e^{−ζω₀t}: a motion that never leaves the curve."""
    f, t = out["formulas"], np.array(out["t"])
    dev = np.array(out["alpha"]) - out["alpha_eq"]
    curve = abs(dev[0]) * np.exp(-f["zeta"] * f["omega_0"] * t)
    return tuple(out["alpha_eq"] + np.sign(dev) * np.minimum(np.abs(dev), curve))


def _row(formula, model, **more):
    return SimpleNamespace(formula=formula, model=model, agrees=False, tolerance=0.0, **more)


def _confirmation(*rows, notes=()):
    return lambda: SimpleNamespace(checks=rows, check=lambda label: rows[0], notes_uk=notes)


def _sideways(run):
    """The apex leaving at right angles to the push (ξ and η swapped) — what the old sentence said."""
    return c2.__dict__["_real_apex"](run)[[1, 0, 2]]


#: The players as the page shows them (cached), kept before a test replaces them.
_REAL_PLAYER = pc._player


def _animation(kind, **changes):
    """The real player ``kind`` with some of its frames' arrays or numbers changed (functions of the player)."""
    real = _REAL_PLAYER(kind)
    fields = {"x": real.x, "y": real.y, "times": real.times, "playback_s": real.playback_s}
    fields.update({k: v(real) for k, v in changes.items()})
    trajectory = SimpleNamespace(t=fields["times"])
    return SimpleNamespace(trajectory=trajectory, scene=real.scene, **fields)


def _players(**doctored):
    real = _REAL_PLAYER

    def fake(kind):
        return doctored[kind]() if kind in doctored else real(kind)

    return fake


def _planet(name_changes):
    real = c2.get_planet

    def fake(name, *args):
        p = real(name, *args)
        return replace(p, **name_changes[name](p)) if name in name_changes else p

    return fake


def _given(values):
    return SimpleNamespace(given=[SimpleNamespace(symbol=k, value=v) for k, v in values.items()], results={})


#: claim id → (module, attribute, its contradicting replacement): each makes the motion contradict the words.
PLANTED = {
    # chapter 2: the runs of the full model, doctored
    "2-impulse-apex": (c2, "_apex", _sideways),
    "2-step-apex": (c2, "_apex", _sideways),
    "2-toward-moment": (c2, "_apex", _sideways),
    "2-cycloid-speed": (c2, "_apex", lambda run: 1.5 * c2.__dict__["_real_apex"](run)),
    "2-circle-about-momentum": (c2, "_apex", _sideways),
    "2-cone-centre": (c2, "_apex", _sideways),
    "2-precession-rate-correction": (
        c2,
        "steady_precession",
        _doctored(c2.steady_precession, rate=lambda r, *a, **k: r["rate_formula"]),
    ),
    "2-law-drops-term": (
        c2,
        "steady_precession",
        _doctored(c2.steady_precession, rate=lambda r, *a, **k: r["rate_formula"]),
    ),
    "2-retrograde": (c2, "steady_precession", _doctored(c2.steady_precession, rate=lambda r, *a, **k: -r["rate"])),
    "2-magnus-drift": (c2, "impact", _doctored(c4.impact, drift=0.0)),
    "2-tidal-moment-shares": (c2, "_tidal_share", lambda dec: c2.__dict__["_real_share"](dec + 0.1)),
    "2-pulse-lengths": (c2, "_pulse_periods", lambda: [0.1, 7.0]),
    "2-free-wobble-amplitude": (
        c2,
        "free_wobble",
        _doctored(c2.free_wobble, nu=lambda r, *a, wobble=1e-6, **k: r["nu"] * (1 + wobble)),
    ),
    "2-wobble-rate": (c2, "free_wobble", _doctored(c2.free_wobble, nu=lambda r, *a, **k: r["nu"] * 1.01)),
    "2-pole-sense": (c2, "free_wobble", _doctored(c2.free_wobble, nu=lambda r, *a, **k: abs(r["nu"]))),
    "2-neglect-equatorial": (c2, "_step_run", _doctored(c2._step_run, theta_m=3e-4)),
    "2-nutation-small": (c2, "_step_run", _doctored(c2._step_run, theta_m=lambda r, *a, **k: 2 * r["theta_m"])),
    "2-cycloid-geometry": (c2, "_step_run", _doctored(c2._step_run, omega_pr=lambda r, *a, **k: 2 * r["omega_pr"])),
    "2-slow-rotor-diverges": (
        c2,
        "_step_run",
        _doctored(c2._step_run, omega_pr_error=0.0, lambda_error=0.0, theta_m_error=0.0),
    ),
    "2-cone-frequency": (
        c2,
        "_impulse_run",
        _doctored(c2._impulse_run, **{"lambda": lambda r, *a, **k: r["H"] / 3e-4}),
    ),
    "2-approximation-order": (
        c2,
        "_impulse_run",
        _doctored(c2._impulse_run, lambda_error=lambda r, S=0.01, *a, **k: S / r["H"] / 2),
    ),
    "2-errors-fall-squared": (
        c2,
        "_impulse_run",
        _doctored(c2._impulse_run, lambda_error=lambda r, S=0.01, *a, **k: S / r["H"] / 2),
    ),
    "2-finite-pulse": (c2, "_impulse_run", _doctored(c2._impulse_run, theta_m=lambda r, S=0.01, *a, **k: S / r["H"])),
    "2-tidal-line": (
        c2,
        "_averaged_tidal_moment",
        lambda: (lambda M, rest: (M + rest[3] * rest[2], rest))(*c2.__dict__["_real_tidal"]()),
    ),
    "2-tidal-direction": (
        c2,
        "_averaged_tidal_moment",
        lambda: (lambda M, rest: (-M, rest))(*c2.__dict__["_real_tidal"]()),
    ),
    "2-moon-twice-sun": (c2, "get_planet", _planet({"moon": lambda p: {"mass": p.mass / 10}})),
    "2-node-period-shorter": (c2, "confirm_2_15", _confirmation(_row(19.0, 19.1))),
    "2-ring-slower": (c2, "confirm_2_15", _confirmation(_row(17.9, 17.8))),
    "2-correction-small": (c2, "confirm_2_15", _confirmation(_row(17.9, 17.9 * 1.03))),
    "2-node-small-ratio": (c2, "confirm_2_15", _confirmation(_row(17.9, 18.6))),
    "2-chandler-three-times": (c2, "confirm_2_16", _confirmation(_row(304.0, 304.0))),
    "2-rest-of-lengthening": (c2, "confirm_2_16", _confirmation(_row(433.0, 433.0))),
    "2-axis-to-moment": (c2, "confirm_2_14", _confirmation(_row(0.0, 0.1))),
    "2-flattening-twice": (
        c2,
        "solve_starred",
        lambda task: _given(
            {"J_ax": Q_(8.02e37, "kg*m^2"), "J_eq": Q_(8.02e37 * (1 - 0.0032738), "kg*m^2"), "H_dyn": Q_(0.0032738, "")}
        ),
    ),
    # chapter 4: the Jacobian's roots, the gimbal's impacts, the confirmations, doctored
    "4-frequency-gap": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_2=lambda r, *a: 10 * r["omega_1"]),
    ),
    "4-frequency-limits": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_1=lambda r, *a: r["mgl"] / r["H"] * (1 + 10 * r["epsilon"])),
    ),
    "4-roots-order": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_1=lambda r, *a: r["mgl"] / r["H"] * (1 + 10 * r["epsilon"])),
    ),
    "4-frequency-product": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_1=lambda r, *a: r["omega_1"] * 1.01),
    ),
    "4-spin-halved": (c4, "_gyropendulum_roots", _doctored(c4._gyropendulum_roots, omega_1=0.06)),
    "4-product-difference": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_2=lambda r, *a: r["omega_2"] * (1 + 1e-6 * a[0])),
    ),
    "4-small-parameter": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_1=lambda r, factor=1.0, *a: 0.0624 / factor),
    ),
    "4-ratio-two-over": (
        c4,
        "_gyropendulum_roots",
        _doctored(c4._gyropendulum_roots, omega_2=lambda r, *a: r["H"] / 4e-4),
    ),
    "4-top-stability": (
        c4,
        "_top_characteristic",
        lambda: (lambda poly, s: (poly.subs(s[3], -s[3]), s))(*c4.__dict__["_real_top"]()),
    ),
    "4-formulas-cross": (
        c4,
        "sensing",
        SimpleNamespace(
            gyropendulum_slow_frequency=c4.sensing.gyropendulum_fast_frequency,
            gyropendulum_fast_frequency=c4.sensing.gyropendulum_slow_frequency,
        ),
    ),
    "4-variants-fast": (c4, "_variant_ratios", lambda: [50.0, 6e5]),
    "4-printed-J2": (c4, "proof", lambda erratum: "надруковане J₂ дає дійсну частоту"),
    "4-corrected-J2": (c4, "gimbal_nutation", _doctored(c4.gimbal_nutation, lambda_error=0.05)),
    "4-magnus-a-squared": (c4, "impact", _doctored(c4.impact, drift=lambda r, S, *a: r["drift"] * 2e-3 / S)),
    "4-magnus-second-order": (c4, "impact", _doctored(c4.impact, drift=lambda r, S, *a: r["drift"] * (2e-3 / S) ** 2)),
    "4-magnus-cubic": (c4, "impact", _doctored(c4.impact, drift=lambda r, S, *a: r["drift"] * 2e-3 / S)),
    "4-inner-no-drift": (
        c4,
        "impact",
        _doctored(c4.impact, drift=lambda r, S, axis, *a: r["drift"] if axis == "outer" else -8.6e-10),
    ),
    "4-impact-shift": (c4, "impact", _doctored(c4.impact, beta_mean=lambda r, *a: 2 * r["beta_mean"])),
    "4-impact-amplitudes": (
        c4,
        "impact",
        _doctored(c4.impact, alpha_amplitude=lambda r, *a: 1.1 * r["alpha_amplitude"]),
    ),
    "4-inner-stronger": (
        c4,
        "impact",
        _doctored(
            c4.impact,
            beta_amplitude=lambda r, *a: r["beta_amplitude"] / 2,
            alpha_amplitude=lambda r, *a: r["alpha_amplitude"] * 2,
        ),
    ),
    "4-compass-condition": (
        c4,
        "_compass_frequency",
        lambda H: math.sqrt(0.5 * 9.8062 * 0.02 / H * 7.292e-5 * math.cos(math.pi / 4)),
    ),
    "4-compass-periods": (c4, "confirm_4_7", _confirmation(_row(12.70, 12.69))),
    "4-linear-overstates": (c4, "confirm_4_10", _confirmation(_row(-4.09, -4.10))),
    "4-moon-error": (c4, "confirm_4_15", _confirmation(_row(100.6, 90.0), _row(-413.0, -30.0))),
    "4-rim-frequency": (c4, "confirm_4_19", _confirmation(_row(1.02, 0.98))),
    "4-step-drift": (c4, "_step_run", _doctored(c4._step_run, nutation=1e-4)),
    "4-velocity-error-course": (c4, "minimize_scalar", lambda *a, **k: SimpleNamespace(x=0.0)),
    "4-moon-ship-speed": (c4, "get_planet", _planet({"moon": lambda p: {"radius": p.radius * 100}})),
    "4-vibration-quarter": (
        c4,
        "_rate_gyro_reading",
        lambda H, c, u1, u2: c4.__dict__["_real_reading"](H, c, u1 * 2**0.5, u2 * 2**0.5) / 2**0.5,
    ),
    "2-perpendicular-rates": (c2, "_SHIP_CASES", {"2.8": (np.eye(3)[0], (np.eye(3)[0],))}),
    "2-moment-horizontal": (c2, "_moment_to_hold", lambda H, lat: np.array([0.0, math.cos(lat), math.sin(lat)])),
    "2-moment-east": (c2, "_moment_to_hold", lambda H, lat: np.cross([0.0, 0.0, math.sin(lat)], H)),
    "4-cusps-from-rest": (c4, "_gyropendulum_trace", lambda rate: (0.5, 1.0, 1.0)),
    "4-error-grows-with-latitude": (c4, "_north_error", lambda latitude: 0.07),
    "4-rim-doubles": (c4, "_rims", lambda: (c4.__dict__["_real_rims"]()[0],) * 2),
    "4-rim-second-order": (
        c4,
        "_rims",
        lambda: tuple({**r, "lambda_error": c4.RIM_IMPULSE / r["H"]} for r in c4.__dict__["_real_rims"]()),
    ),
    "4-reference-not-schuler": (c4, "confirm_4_7", _confirmation(_row(5068.0, 5068.0))),
    "4-pi-missing": (
        c4,
        "_answers_4_1",
        lambda: [(p1, p1.value, p2, p2.value) for p1, _, p2, _ in c4.__dict__["_real_answers"]()],
    ),
    "2-grey-line": (pc, "formula_error", lambda kind: SimpleNamespace(axes=[SimpleNamespace(lines=[], texts=[])])),
    # the errata page: a proof that no longer computes what the card says
    "E-kinetic-energy": (
        ce,
        "_proof",
        lambda e: "Σ m v² = 61,596934, vO·Q + ω·KO = 30,798467, половина суми = 15,399233",
    ),
    "E-uniform-ball": (ce, "_proof", lambda e: "для Землі 2√(πγρ/3)/√(g/R) = 0,565"),
    # the players, doctored frames
    "4-gimbal-angles": (pc, "_player", _players(gimbal=lambda: _animation("gimbal", x=lambda a: 10 * a.x))),
    "4-compass-tilt": (pc, "_player", _players(compass=lambda: _animation("compass", y=lambda a: a.y - 2e-3))),
    "4-gyropendulum-cusps": (
        pc,
        "_player",
        _players(
            gyropendulum=lambda: _animation("gyropendulum", x=lambda a: a.x + 0.05 * np.cos(np.arange(len(a.x)) / 3))
        ),
    ),
    "2-rotor-players-slowed": (
        pc,
        "_player",
        _players(impulse=lambda: _animation("impulse", playback_s=lambda a: 1e-3)),
    ),
    "2-rotor-small-angles": (pc, "_player", _players(step=lambda: _animation("step", x=lambda a: 3 * a.x))),
    "4-gimbal-outer-drifts": (
        pc,
        "_player",
        _players(
            gimbal=lambda: _animation("gimbal", x=lambda a: a.x - np.polyval(np.polyfit(a.times, a.x, 1), a.times))
        ),
    ),
    "4-gyropendulum-circles": (
        pc,
        "_player",
        _players(
            gyropendulum=lambda: _animation(
                "gyropendulum",
                x=lambda a: a.x * np.linspace(1, 0.1, len(a.x)),
                y=lambda a: a.y * np.linspace(1, 0.1, len(a.y)),
            )
        ),
    ),
    "4-compass-rises": (pc, "_player", _players(compass=lambda: _animation("compass", y=lambda a: 2 * a.y[0] - a.y))),
    "4-compass-returns": (pc, "_player", _players(compass=lambda: _animation("compass", x=lambda a: -a.x))),
    "4-compass-over-an-hour": (
        pc,
        "_player",
        _players(compass=lambda: _animation("compass", times=lambda a: a.times / 2)),
    ),
    "4-compass-sped-up": (
        pc,
        "_player",
        _players(compass=lambda: _animation("compass", playback_s=lambda a: a.playback_s * 10)),
    ),
    "4-compass-tilt-smaller": (pc, "_player", _players(compass=lambda: _animation("compass", y=lambda a: 100 * a.y))),
}


def _step(out):
    return out["alpha_new"] - out["alpha_start"]


#: «Поза практикумом» (chapter 5) and chapter 4's Schuler sentence: the runs of the settling compass, the manoeuvre
#: and the floated gyro, doctored against the words.
PLANTED.update(
    {
        "5-spiral": (cb, "_settling", _doctored(cb._settling, factors=(1.0, 1.0, 1.0))),
        "5-factor-constant": (cb, "_settling", _doctored(cb._settling, factors=(3.0, 2.0, 1.5))),
        "5-settling-envelope": (
            cb,
            "_settling",
            _doctored(cb._settling, settling=lambda out, *a, **k: 1.01 * out["formulas"]["settling"]),
        ),
        "5-settles-in-hours": (cb, "_settling", _doctored(cb._settling, settling=2.5 * 3600.0)),
        "5-extremes-on-envelope": (
            cb,
            "_settling",
            _doctored(
                cb._settling, formulas=lambda out, *a, **k: {**out["formulas"], "zeta": 1.2 * out["formulas"]["zeta"]}
            ),
        ),
        "5-outside-between": (cb, "_settling", _doctored(cb._settling, alpha=_within_the_curve)),
        "5-later-other-zeta": (cb, "_OTHER_EPSILONS", (0.03,)),
        "5-integrating-ramp-lag": (
            cb,
            "_ramp",
            _doctored(cb._ramp, theta=lambda out, *a, **k: tuple(0.5 * x for x in out["theta"])),
        ),
        "5-period-near-schuler": (
            cb,
            "_settling",
            _doctored(cb._settling, period=lambda out, *a, **k: 1.002 * out["period"]),
        ),
        "5-damping-error": (cb, "_latitudes", lambda: tuple((lat, -m, f) for lat, m, f in c2.__dict__["_real_lat"]())),
        "5-schuler-straight": (cb, "_manoeuvre", _doctored(cb._manoeuvre, largest=lambda out, *a: 0.3 * _step(out))),
        "5-turn-equals-shift": (cb, "_manoeuvre", _doctored(cb._manoeuvre, largest=lambda out, *a: 0.3 * _step(out))),
        "5-coning-body-rates": (cb, "_body_rates", lambda: _scaled_z(*_REAL_BODY_RATES())),
        "5-coning-step-powers": (
            cb,
            "_coning",
            _doctored(cb._coning, drift_two=lambda out, *a, **k: out["drift_one"] / 100),
        ),
        "4-schuler-no-first-kind": (
            cb,
            "_manoeuvre",
            _doctored(cb._manoeuvre, largest=lambda out, *a: 0.3 * _step(out)),
        ),
        "5-reference-overshoots": (
            cb,
            "_manoeuvre",
            _doctored(cb._manoeuvre, largest=lambda out, *a: -0.9 * _step(out)),
        ),
        "5-damper-second-kind": (cb, "_manoeuvre", _doctored(cb._manoeuvre, largest=0.0)),
        "5-integrating-lag": (
            cb,
            "_integrating",
            _doctored(cb._integrating, theta=lambda out, *a: tuple(1.01 * x for x in out["theta"])),
        ),
        "5-rate-gyro-settles": (cb, "_integrating", _doctored(cb._integrating, theta=lambda out, *a: out["t"])),
        # coning: a body that turns on average, an algorithm drifting against the reading, a correction that saves
        # a tenth, a drift growing as the angle and not its square
        "5-coning-reading": (cb, "_coning", _doctored(cb._coning, returns=1e-3)),
        "5-coning-one-sample": (cb, "_coning", _doctored(cb._coning, drift_one=lambda out, *a, **k: -out["drift_one"])),
        "5-coning-two-sample": (
            cb,
            "_coning",
            _doctored(cb._coning, drift_two=lambda out, *a, **k: out["drift_one"] / 10),
        ),
        "5-coning-square": (
            cb,
            "_coning",
            _doctored(cb._coning, drift_one=lambda out, *a, **k: out["drift_one"] / (2 if k else 1)),
        ),
    }
)

#: 4.17: a pendulum whose dead zone does not depend on gravity (friction held by no weight).
PLANTED["4-constant-friction"] = (c4, "_dead_zone", lambda moment, m, g, l: moment / (m * l))

#: Errata cards checked by the words their proof computes: a proof that computes nothing plants the contradiction.
PLANTED.update({c.id: (ce, "_proof", lambda e: "") for c in ce.CLAIMS if c.id not in PLANTED})

#: A drift law linear in the components (n_Xm + n_Zm), not their product.
_LINEAR_LAW = sp.symbols("n_Xm n_Zm")

#: Symbolic checks with a planted defect as an argument: the opposite law, another geometry.
PLANTED_ARGUMENTS = {
    "2-law-direction": (c2._law_direction, {"law": -1}),
    "2-gyroscopic-moment": (c2._gyroscopic_moment, {"turning": -1}),
    "4-product-at-45": (c4._product_at_45, {"components": (lambda t: t**0, lambda t: t)}),
    "4-static-elastic-unbalance": (
        c4._static_elastic_unbalance,
        {"deflection_z": lambda m, g_Z, c_Z: m * g_Z / (2 * c_Z)},
    ),
    "4-schuler-density": (c4._schuler_density_only, {"outside": False}),
    "4-displacement-not-along-force": (c4._displacement_not_along_force, {"isotropic": True}),
    "4-coulomb-friction": (c4._friction_cases, {"coulomb": False}),
    "4-only-drift-angle-grows": (
        c4._only_the_drift_angle_grows,
        {"formulas": (*c4.sensing.MOTION_PARAMETERS, *(f for f in course_formulas() if f.symbol == "theta"))},
    ),
    "4-each-component-doubles": (
        c4._each_component_doubles,
        {"formula": SimpleNamespace(parameters=_LINEAR_LAW, expr=sum(_LINEAR_LAW))},
    ),
}

#: Checks that read a formula's symbols: a formula that has the symbol the words say it lacks.
PLANTED_FORMULAS = {
    "4-overload-no-planet": ("elastic_drift_overload", "gyropendulum_south_error"),
    "4-east-no-rotation": ("gyropendulum_east_error", "gyropendulum_south_error"),
    "4-south-no-north-speed": ("gyropendulum_south_error", "gyropendulum_east_error"),
}


def test_every_claim_has_a_planted_contradiction():
    planted = set(PLANTED) | set(PLANTED_ARGUMENTS) | set(PLANTED_FORMULAS)
    assert sorted(set(BY_ID) - planted) == []
    assert sorted(planted - set(BY_ID)) == []


@pytest.fixture
def originals(monkeypatch):
    """The real functions the planted ones wrap, kept under other names before a test replaces them."""
    monkeypatch.setitem(c2.__dict__, "_real_apex", c2._apex)
    monkeypatch.setitem(c2.__dict__, "_real_share", c2._tidal_share)
    monkeypatch.setitem(c2.__dict__, "_real_tidal", c2._averaged_tidal_moment)
    monkeypatch.setitem(c4.__dict__, "_real_top", c4._top_characteristic)
    monkeypatch.setitem(c4.__dict__, "_real_reading", c4._rate_gyro_reading)
    monkeypatch.setitem(c4.__dict__, "_real_rims", c4._rims)
    monkeypatch.setitem(c4.__dict__, "_real_answers", c4._answers_4_1)
    monkeypatch.setitem(c2.__dict__, "_real_lat", cb._latitudes)


@pytest.mark.parametrize("claim_id", sorted(PLANTED))
def test_a_motion_against_the_words_fails_its_claim(claim_id, monkeypatch, originals):
    module, name, fake = PLANTED[claim_id]
    monkeypatch.setattr(module, name, fake)
    with pytest.raises(InvariantError, match=re.escape(f"claim {claim_id} ")):
        BY_ID[claim_id].verify()


@pytest.mark.parametrize("claim_id", sorted(PLANTED_ARGUMENTS))
def test_a_planted_law_fails_its_symbolic_check(claim_id):
    check, planted = PLANTED_ARGUMENTS[claim_id]
    assert BY_ID[claim_id].check is check
    with pytest.raises(InvariantError):
        check(**planted)


@pytest.mark.parametrize("claim_id", sorted(PLANTED_FORMULAS))
def test_a_formula_with_the_symbol_fails_its_check(claim_id, monkeypatch):
    name, planted = PLANTED_FORMULAS[claim_id]
    monkeypatch.setattr(c4.sensing, name, getattr(c4.sensing, planted))
    with pytest.raises(InvariantError, match=re.escape(f"claim {claim_id} ")):
        BY_ID[claim_id].verify()


def test_the_inner_impact_drift_is_noise_not_physics():
    """4.20*: the residual drift after an inner impact falls with the integrator's tolerance (a physical S⁵ drift,
    as one review computed, would not)."""
    loose, tight = (abs(c4.impact(2e-3, "inner", rtol)["drift"]) for rtol in (1e-8, 1e-12))
    assert tight < loose / 10


def test_the_4_20_confirmation_says_the_inner_drift_is_exactly_zero():
    """4.20*'s refinement: no bound «менше за мільйонну частку» that a finer fit could break, but the symmetry that
    makes the drift vanish, and the measured residual relative to the outer impact's drift."""
    text = confirm_4_20().refinement_uk
    assert "дрейфу немає зовсім" in text and "непарна функція β" in text
    assert "10⁻⁸ дрейфу після зовнішнього удару" in text and "мільйонну" not in text
