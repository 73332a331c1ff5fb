"""The full nonlinear motion against the approximate formulas (gyrolab.mechanics.seam, issue #6)."""

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

import gyrolab
from gyrolab import get_task
from gyrolab.course import experiments as E
from gyrolab.mechanics import models as M
from gyrolab.mechanics import seam as S
from gyrolab.present import simulation_plots as P
from gyrolab.present.simulation_views import SimulationComparisonView

ROTOR = dict(J=5e-4, J_e=3e-4)
GIMBALS = dict(J_2X=4e-5, J_1X=2e-5, J_1Y=3e-5, J_1Z=1.5e-5)
#: Invariants must stay constant to this relative tolerance over a run at rtol = 1e-10.
INVARIANT_TOL = 1e-8


# --- the seam --------------------------------------------------------------------------------------
def test_state_and_parameter_order_are_documented():
    bg = M.balanced_gyroscope()
    assert bg.state_names == ("alpha", "beta", "gamma", "alpha_dot", "beta_dot", "gamma_dot")
    assert bg.parameter_names == ("J", "J_e", "M_y")
    assert M.gyropendulum().state_names[:3] == ("delta_1", "delta_2", "varphi")
    assert M.gyropendulum(angles="euler").state_names[:3] == ("psi", "vartheta", "varphi")
    assert M.gimbal_model().parameter_names == ("J", "J_1X", "J_1Y", "J_1Z", "J_2X", "J_e", "L", "M_st", "N", "R")
    gc = M.pendulous_gyrocompass()
    assert gc.state_names == ("alpha", "beta") and gc.orders == (1, 1)


def test_first_order_and_mixed_coordinates():
    t = sp.Symbol("t")
    x, y = sp.Function("x")(t), sp.Function("y")(t)
    k = sp.Symbol("k", positive=True)
    cs = S.compile_equations(sp.Matrix([x.diff(t, 2) + k * x, y.diff(t) - x]), [x, y])
    assert cs.state_names == ("x", "y", "x_dot") and cs.orders == (2, 1)
    run = S.simulate(cs.bind(k=4.0), [1.0, 0.0, 0.0], (0.0, 1.0))
    assert run["y"][-1] == pytest.approx(math.sin(2.0) / 2, rel=1e-9)  # y = ∫cos 2t dt


@pytest.mark.parametrize(
    "build, match",
    [
        (lambda x, t: [x.diff(t, 2) ** 2 + x], "not linear"),
        (lambda x, t: [sp.Integer(1)], "does not occur"),
        (lambda x, t: [x.diff(t, 3) + x], "order 3"),
        (lambda x, t: [0 * x.diff(t, 2) + x.diff(t) * x.diff(t, 2) - x.diff(t) * x.diff(t, 2) + x], "order 0"),
    ],
)
def test_equations_the_seam_rejects(build, match):
    t = sp.Symbol("t")
    x = sp.Function("x")(t)
    with pytest.raises(S.EquationFormError, match=match):
        S.compile_equations(sp.Matrix(build(x, t)), [x])


def test_float_functions_give_numpys_bits():
    """The right-hand side runs on Python floats with math.sin/cos (seam._FLOAT_FUNCTIONS): exactly numpy's values."""
    x = np.random.default_rng(24).uniform(-1.0, 1.0, 20_000) * np.logspace(-8, 5, 20_000)
    for name, scalar in S._FLOAT_FUNCTIONS.items():
        assert np.array_equal(getattr(np, name)(x), [scalar(v) for v in x.tolist()]), name


@pytest.mark.parametrize(
    "model, y0, t_end",
    [
        (M.balanced_gyroscope().bind(**ROTOR, M_y=-1.0), dict(alpha_dot=5.0, beta_dot=-3.0, gamma_dot=200.0), 0.2),
        (
            M.gyropendulum().bind(**ROTOR, m=0.5, l=0.02, g=9.8062),
            dict(delta_1=0.3, delta_2=-0.2, delta_1_dot=1.0, varphi_dot=150.0),
            1.0,
        ),
        (
            M.gimbal_model().bind(J=1e-4, J_e=6e-5, **GIMBALS),
            dict(beta=0.5, alpha_dot=20.0, beta_dot=-10.0, gamma_dot=2000.0),
            0.02,
        ),
        (
            M.pendulous_gyrocompass().bind(
                H=0.1, m=1.0, g_pl=9.8, l=1e-3, omega_pl=7.29e-5, R_pl=6.371e6, varphi=0.8, V_N=10.0
            ),
            dict(alpha=0.1, beta=0.01),
            3000.0,
        ),
    ],
    ids=["balanced", "gyropendulum", "gimbal", "gyrocompass"],
)
def test_runs_on_floats_are_the_runs_on_numpy_bit_for_bit(model, y0, t_end):
    on_numpy = S.Model(dataclasses.replace(model.system, _rhs_floats=None), model.parameters)
    fast, slow = (S.simulate(m, model.initial_state(**y0), (0.0, t_end)) for m in (model, on_numpy))
    assert fast.nfev == slow.nfev and np.array_equal(fast.t, slow.t) and np.array_equal(fast.y, slow.y)


def test_a_state_that_floats_refuse_is_evaluated_by_numpy():
    """1/x at x = 0: ZeroDivisionError on floats, numpy's infinity (and its warning) as before."""
    t = sp.Symbol("t")
    x = sp.Function("x")(t)
    model = S.compile_equations(sp.Matrix([x.diff(t, 2) - 1 / x]), [x]).bind()
    with pytest.warns(RuntimeWarning, match="divide by zero"):
        rate = model.rhs(0.0, np.array([0.0, 1.0]))
    assert rate[0] == 1.0 and np.isinf(rate[1])


# --- bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "values, error, match",
    [
        (dict(J=5e-4, J_e=0.0), S.ParameterValueError, "J_e = 0 must be positive"),
        (dict(J=-5e-4, J_e=3e-4), S.ParameterValueError, "J = -0.0005 must be positive"),
        (dict(J=7e-4, J_e=3e-4), S.ParameterValueError, "J ≤ 2·J_e"),
        (dict(J=5e-4), S.MissingParameterError, "no value for J_e"),
        (dict(J=5e-4, J_e=3e-4, H=1.0), S.ParameterValueError, "unknown parameter"),
        (dict(J=5e-4, J_e=float("nan")), S.ParameterValueError, "not a finite number"),
    ],
)
def test_bad_parameters(values, error, match):
    with pytest.raises(error, match=match):
        M.balanced_gyroscope().bind(**values)


@pytest.mark.parametrize(
    "rtol, match", [(0.0, "rtol = 0 cannot be met"), (-1e-6, "rtol = -1e-06"), (1e-20, "rtol = 1e-20")]
)
def test_tolerance_that_cannot_be_met(rtol, match):
    model = M.balanced_gyroscope().bind(**ROTOR)
    with pytest.raises(S.ToleranceError, match=match):
        S.simulate(model, model.initial_state(gamma_dot=10.0), (0.0, 1.0), rtol=rtol)


def test_bad_atol_span_and_state():
    model = M.balanced_gyroscope().bind(**ROTOR)
    y0 = model.initial_state(gamma_dot=10.0)
    with pytest.raises(S.ToleranceError, match="atol"):
        S.simulate(model, y0, (0.0, 1.0), atol=-1e-12)
    with pytest.raises(S.ToleranceError, match="one per state"):
        S.simulate(model, y0, (0.0, 1.0), atol=[1e-12, 1e-12])
    with pytest.raises(S.TimeSpanError, match="zero length"):
        S.simulate(model, y0, (2.0, 2.0))
    with pytest.raises(S.TimeSpanError, match="finite"):
        S.simulate(model, y0, (0.0, math.inf))
    with pytest.raises(S.SimulationInputError, match="needs 6 values"):
        S.simulate(model, y0[:3], (0.0, 1.0))
    with pytest.raises(S.SimulationInputError, match="unknown state"):
        model.initial_state(omega=1.0)


# --- invariants -----------------------------------------------------------------------------------
def _check_invariants(run, tol=INVARIANT_TOL):
    drift = run.relative_drift()
    assert drift and max(drift.values()) < tol, drift


def test_invariants_of_the_balanced_gyroscope():
    free = M.balanced_gyroscope().bind(**ROTOR)
    run = S.simulate(free, free.initial_state(alpha_dot=5.0, beta_dot=-3.0, gamma_dot=200.0), (0.0, 0.2))
    _check_invariants(run)
    for k in ("K_eta", "K_zeta"):  # free: every component of K is conserved
        assert np.ptp(run[k]) < INVARIANT_TOL * abs(run["K_zeta"][0])
    forced = free.with_parameters(M_y=-1.0)
    run = S.simulate(forced, forced.initial_state(gamma_dot=200.0), (0.0, 0.2))
    _check_invariants(run)
    assert np.ptp(run["K_eta"]) > 1e-4  # under the moment K_η changes: the invariants are not trivially constant


def test_invariants_of_the_heavy_top_and_gyropendulum():
    for angles, below, y in (
        ("oscillation", True, dict(delta_1=0.3, delta_2=-0.2, delta_1_dot=1.0, varphi_dot=150.0)),
        ("euler", False, dict(vartheta=0.6, psi_dot=0.5, varphi_dot=150.0)),
    ):
        model = M.gyropendulum(below, angles).bind(**ROTOR, m=0.5, l=0.02, g=9.8062)
        _check_invariants(S.simulate(model, model.initial_state(**y), (0.0, 2.0)))


def test_invariants_of_the_gimbal_gyroscope():
    model = M.gimbal_model().bind(J=1e-4, J_e=6e-5, **GIMBALS)
    run = S.simulate(
        model, model.initial_state(beta=0.5, alpha_dot=20.0, beta_dot=-10.0, gamma_dot=2000.0), (0.0, 0.05)
    )
    _check_invariants(run)


# --- balanced gyroscope: (2.18)–(2.21) -----------------------------------------------------------------
def test_impulse_nutation_against_the_exact_solution():
    """Kick S: the axis cones about K = √(H² + S²) at K/J_e with half-angle arctg(S/H) — exact for the free top."""
    errors = []
    for spin in (100.0, 200.0, 400.0):
        r = E.impulse_nutation(**ROTOR, spin=spin, impulse=0.01)
        theta = 0.01 / (ROTOR["J"] * spin)
        assert r["lambda_error"] == pytest.approx(math.sqrt(1 + theta**2) - 1, rel=1e-5)
        assert r["theta_m_error"] == pytest.approx(math.atan(theta) / theta - 1, rel=1e-2)
        _check_invariants(r["run"])
        errors.append(r["lambda_error"])
    ratios = [errors[k] / errors[k + 1] for k in range(2)]
    assert all(3.8 < q < 4.1 for q in ratios), ratios  # ∝ 1/H²


def test_step_moment_precession_and_nutation():
    rows = [E.step_nutation(**ROTOR, spin=spin, moment=1.0) for spin in (100.0, 200.0, 400.0)]
    for key in ("omega_pr_error", "lambda_error", "theta_m_error"):
        e = [abs(r[key]) for r in rows]
        assert e[0] > 8 * e[1] > 64 * e[2], (key, e)  # ∝ ϑ_m² ∝ 1/H⁴
    assert abs(rows[-1]["omega_pr_error"]) < 1e-4
    assert rows[0]["omega_pr"] > 0
    for r in rows:
        _check_invariants(r["run"])


def test_finite_impulse_reduces_the_amplitude_by_sinc():
    """A rectangular pulse of length Δt leaves ϑ_m·|sin(λΔt/2)/(λΔt/2)| (linear theory), not ϑ_m."""
    spin, S_ = 3000.0, 1e-4
    lam = ROTOR["J"] * spin / ROTOR["J_e"]
    for dt in (0.2 / lam, 2.0 / lam, 5.0 / lam):
        r = E.impulse_nutation(**ROTOR, spin=spin, impulse=S_, duration=dt)
        x = lam * dt / 2
        assert r["theta_m"] / r["theta_m_formula"] == pytest.approx(abs(math.sin(x) / x), rel=1e-3)


# --- gyropendulum: (4.2), (4.3) ------------------------------------------------------------------
def test_gyropendulum_frequencies():
    errs = []
    for spin in (40.0, 80.0, 160.0):
        r = E.gyropendulum_frequencies(**ROTOR, m=0.5, l=0.02, g=9.8062, spin=spin)
        assert r["omega_1"] == pytest.approx(r["omega_1_exact"], rel=1e-6)  # linear theory: tight
        assert r["omega_2"] == pytest.approx(r["omega_2_exact"], rel=1e-6)
        assert r["omega_1_linear"] == pytest.approx(r["omega_1_exact"], rel=1e-8)
        errs.append((abs(r["omega_1_error"]), abs(r["omega_2_error"])))
    for k in range(2):
        assert errs[0][k] > 3 * errs[1][k] > 9 * errs[2][k], errs  # (4.2), (4.3): error ∝ J'_e mgl/H²


def test_textbook_4_1_printed_answers_drop_pi():
    c = E.textbook_comparison("4.1", "1")
    for q in ("omega_1", "omega_2"):
        row = c.row(q)
        assert row.simulated == pytest.approx(row.other["точний корінь лінійних рівнянь"], rel=1e-6)
        assert abs(row.relative_error) < 1e-4
    # H = JΩ lost its π (rpm → rad/s): ω₁ = mgl/H printed π times larger, ω₂ = H/J'_e π times smaller
    assert c.row("omega_1").printed == pytest.approx(math.pi * c.row("omega_1").formula, rel=2e-2)
    assert c.row("omega_2").printed * math.pi == pytest.approx(c.row("omega_2").formula, rel=2e-2)


# --- gimbal gyroscope: (4.4), (4.9) -----------------------------------------------------------------
def test_gimbal_nutation_confirms_the_corrected_J2_and_magnus_drift():
    rows = [E.gimbal_nutation(GIMBALS, 1e-4, 6e-5, 2000.0, 0.5, a, periods=12) for a in (40.0, 20.0, 10.0)]
    for r in rows:
        assert abs(r["lambda_error"]) < 1e-4
        assert abs(r["lambda_printed_J2_error"]) > 0.2  # the printed J₂ of (4.4) gives a wrong frequency
        assert abs(r["drift_error"]) < 2e-3
        assert r["drift"] < 0
    e = [abs(r["drift_error"]) for r in rows]
    assert e[0] > e[1] > e[2]


# --- gyrocompass: (4.8), (4.16) ---------------------------------------------------------------------------
def test_gyrocompass_period_and_velocity_error():
    args = dict(m=0.5, l=0.02, g=9.8062, omega=7.292e-5, latitude=math.radians(45), R=6.378e6)
    rows = [E.gyrocompass_motion(H, **args, periods=3) for H in (1.0, 10.0, 100.0)]
    for r in rows:
        assert r["omega_0"] == pytest.approx(r["omega_0_linear"], rel=1e-4)
    e = [r["omega_0_error"] for r in rows]
    assert 0 < e[0] < e[1] < e[2]  # (4.8) drops ω cos φ beside mgl/H: worse for a larger H
    moving = E.gyrocompass_motion(1.0, **args, V_N=10.0, periods=3)
    assert moving["heading"] == pytest.approx(moving["heading_formula"], rel=1e-3)
    assert moving["heading"] == pytest.approx(moving["heading_equilibrium"], rel=1e-6)


# --- textbook variants 2.12, 2.13 --------------------------------------------------------------------------
def test_textbook_2_13_agrees_with_formulas_and_print():
    c = E.textbook_comparison("2.13", "1")
    for q in ("f", "theta_m", "omega_pr"):
        assert abs(c.row(q).relative_error) < 1e-6
    assert c.row("omega_pr").printed == 262.0


def test_textbook_2_12_finite_impulse():
    c = E.textbook_comparison("2.12", "1")
    row = c.row("theta_m")
    assert abs(row.relative_error) < 1e-6  # the kick: (2.19) holds
    ratio = row.other["імпульс тривалістю Δt"] / row.formula
    assert 0.1 < ratio < 0.3  # Δt = 1 ms ≈ a nutation period: (2.19) does not apply
    assert "λΔt" in SimulationComparisonView(get_task("2.12"), get_task("2.12").solve("1"))._repr_markdown_()


# --- plots and timing --------------------------------------------------------------------------------------
def test_simulated_apex_matches_the_approximate_trace():
    fig = P.apex_traces(30000, 1e-4, 1e-3)
    for ax in fig.axes:
        approx, simulated = (np.asarray(line.get_xydata()) for line in ax.lines[:2])
        size = np.ptp(approx, axis=0).max()
        assert np.ptp(simulated, axis=0).max() == pytest.approx(size, rel=1e-3)
        assert abs(simulated[:, 1].mean() - approx[:, 1].mean()) < 1e-2 * size


def test_picker_renderers():
    for task_id in ("2.12", "2.13"):
        task = gyrolab.get_task(task_id)
        fig = P.nutation_comparison(task, task.solve("2"))
        assert fig.axes[0].get_title(loc="left").startswith(f"задача {task_id}")


@pytest.mark.parametrize("kind", [k for k, rtol in P.SWEEP_RTOL.items() if rtol != S.DEFAULT_RTOL])
def test_sweep_tolerance_does_not_move_the_plotted_errors(kind):
    """Each sweep's looser rtol changes no plotted formula error by more than 1e-3 of itself against the default."""
    sweep = P.SWEEPS[kind]
    loose, strict = sweep(points=3, rtol=P.SWEEP_RTOL[kind]), sweep(points=3, rtol=S.DEFAULT_RTOL)
    for label, errors in strict["errors"].items():
        assert np.asarray(loose["errors"][label]) == pytest.approx(np.asarray(errors), rel=1e-3), label
