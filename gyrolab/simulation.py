"""The full nonlinear motion against the approximate theory (issue #6).

The course's formulas — the precession law (2.20), the nutation frequency (2.18)/(4.1) and amplitudes
(2.19), (2.21), the gyropendulum's two frequencies (4.2)/(4.3), the gimbal gyroscope's nutation (4.4)
and Magnus drift (4.9), the pendulous gyrocompass's period (4.8) and velocity error (4.16) — are
approximations.  Here the equations they approximate are integrated numerically and the simulated
values are measured (:mod:`gyrolab.measure`) and set beside the formulas.

One seam turns symbolic equations into numbers: :func:`compile_equations` takes residuals
``r(q, q̇, q̈) = 0`` — an :class:`~gyrolab.lagrange.EquationsOfMotion` from :mod:`gyrolab.lagrange`
or a sympy column — that are linear in the highest derivative of every coordinate, solves the
"mass matrix" symbolically (sympy's LU; a 3×3 system gives a few hundred operations, and the
lambdified solution costs ~4 µs a call against ~13 µs for a numeric solve per call), lambdifies
once, and returns a :class:`CompiledSystem` that documents its state and parameter order.
:meth:`CompiledSystem.bind` gives a :class:`Model` with numbers; :func:`simulate` integrates it
with :func:`scipy.integrate.solve_ivp` (DOP853 by default; Radau where the motion has two very
different time scales, see :func:`gyropendulum_frequencies`).

Models (each compiled once, cached):

* :func:`balanced_gyroscope` — the balanced symmetric gyroscope (task 3.4), rotations α about ξ,
  β about η₁, γ (spin) about ζ₂, a moment ``M_y`` about the inner Résal axis;
* :func:`gyropendulum` — the heavy symmetric gyroscope on a fixed base (task 3.5), in the
  oscillation angles δ₁, δ₂, φ (table 2.2, variant 6; no singularity at the vertical) or in
  Euler's angles ψ, ϑ, φ;
* :func:`gimbal_model` — the gimbal gyroscope on a fixed base (task 3.6);
* :func:`pendulous_gyrocompass` — the *nonlinear precession equations* of the pendulous
  gyrocompass (no nutation): H·(ė + Ω×e) = M with the pendulum's gravity moment, on a
  rotating planet, the base moving with V_N, V_E at a fixed latitude; no damping.

Examples
--------
>>> model = balanced_gyroscope().bind(J=5e-4, J_e=3e-4)
>>> model.state_names
('alpha', 'beta', 'gamma', 'alpha_dot', 'beta_dot', 'gamma_dot')
>>> model.parameter_names
('J', 'J_e', 'M_y')
>>> run = simulate(model, model.initial_state(alpha_dot=0.1, gamma_dot=100.0), (0.0, 0.5))
>>> bool(run.max_relative_drift() < 1e-9)
True
>>> balanced_gyroscope().bind(J=5e-4, J_e=-3e-4)
Traceback (most recent call last):
...
gyrolab.simulation.ParameterValueError: balanced gyroscope: J_e = -0.0003 must be positive (a moment of inertia, a mass, a length …)
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from . import measure
from .cache import disk_cached
from .bodies import OFFSET, BodySystem, cross, gimbal_gyroscope, symmetric_top, tidy
from .chapter2 import impulse_nutation_amplitude, nutation_frequency, precession_rate, step_nutation_amplitude
from .lagrange import Load, LagrangeModel, generalized_forces, gimbal_loads, lagrange_equations
from .rotations import EULER, GIMBAL, RotationSequence
from .units import Q_, unit_text

__all__ = [
    "textbook_comparison_view",
    "SimulationInputError",
    "ToleranceError",
    "TimeSpanError",
    "MissingParameterError",
    "ParameterValueError",
    "EquationFormError",
    "IntegrationError",
    "CompiledSystem",
    "Model",
    "Trajectory",
    "compile_equations",
    "simulate",
    "simulate_segments",
    "DEFAULT_RTOL",
    "DEFAULT_ATOL",
    "OSCILLATION_ANGLES",
    "balanced_gyroscope",
    "gyropendulum",
    "gimbal_model",
    "pendulous_gyrocompass",
    "impulse_nutation",
    "step_nutation",
    "gyropendulum_frequencies",
    "gimbal_nutation",
    "gyrocompass_motion",
    "gimbal_formulas",
    "jacobian",
    "linear_modes",
    "equilibrium",
    "check_tolerances",
    "check_time_span",
    "ComparisonRow",
    "Comparison",
    "textbook_comparison",
    "benchmark",
]

#: Tolerances used unless a caller passes others (relative; absolute for states of order one).
DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-12
#: solve_ivp silently raises a smaller rtol to this (with a warning); we refuse it instead.
MIN_RTOL = 100 * np.finfo(float).eps

#: Table 2.2, variant 6 (η, ζ₁, ξ₂) with the book's names of the oscillation angles: δ₁, δ₂, then the spin φ.
OSCILLATION_ANGLES = RotationSequence((2, 3, 1), sp.symbols("delta_1 delta_2 varphi"))


# --- errors ---------------------------------------------------------------------------------------
class SimulationInputError(ValueError):
    """Bad input to a simulation."""


class ToleranceError(SimulationInputError):
    """A tolerance that cannot be met (rtol ≤ 0 or below what double precision resolves, atol < 0)."""


class TimeSpanError(SimulationInputError):
    """A time span of zero length or with non-finite ends."""


class MissingParameterError(SimulationInputError):
    """A parameter of the equations without a value."""


class ParameterValueError(SimulationInputError):
    """A parameter value that is not allowed (a non-positive inertia, an unknown name, a non-finite number)."""


class EquationFormError(ValueError):
    """Equations that the seam cannot turn into a first-order system."""


class IntegrationError(RuntimeError):
    """solve_ivp failed, or the solution left the finite numbers."""


# --- the symbolic → numeric seam -------------------------------------------------------------------
def _name(q) -> str:
    return q.func.__name__ if isinstance(q, sp.core.function.AppliedUndef) else str(q)


def _order(residuals, q, t) -> int:
    orders = [sum(n for _, n in d.variable_count) for r in residuals for d in r.atoms(sp.Derivative) if d.expr == q]
    present = any(r.has(q) for r in residuals)
    if not present:
        raise EquationFormError(f"the coordinate {_name(q)} does not occur in the equations")
    order = max(orders, default=0)
    if order not in (1, 2):
        raise EquationFormError(f"the coordinate {_name(q)} occurs with highest derivative of order {order}; only orders 1 and 2 are supported")
    return order


def _to_symbols(exprs, coordinates, t):
    """Replace q̈ → q_ddot, q̇ → q_dot, q(t) → q (symbols), highest derivatives first."""
    second = {q.diff(t, 2): sp.Symbol(f"{_name(q)}_ddot") for q in coordinates}
    first = {q.diff(t): sp.Symbol(f"{_name(q)}_dot") for q in coordinates}
    plain = {q: sp.Symbol(_name(q)) for q in coordinates}
    return [sp.sympify(e).xreplace(second).xreplace(first).xreplace(plain) for e in exprs]


@dataclass(frozen=True)
class CompiledSystem:
    """A first-order system ``dy/dt = f(t, y; p)`` compiled from second- (or first-) order equations.

    Attributes
    ----------
    name : str
    coordinates : tuple of str
        The generalized coordinates, in the order of the equations.
    orders : tuple of int
        The highest derivative of each coordinate in the equations (1 or 2).
    state_names : tuple of str
        The state vector ``y``: every coordinate, then ``<q>_dot`` for each second-order coordinate.
    parameter_names : tuple of str
        The parameters ``p`` in the order :meth:`Model.parameters` holds them (sorted by name).
    positive : tuple of str
        Parameters whose symbols are positive (inertias, masses, lengths): values must be > 0.
    defaults : dict
        Parameters that may be left out (loads default to 0).
    output_names : tuple of str
        Functions of the state that :meth:`Model.outputs` evaluates (energy, momenta, the main axis).
    invariant_names : tuple of str
        The outputs conserved by the equations (see each model for the conditions).
    """

    name: str
    coordinates: tuple
    orders: tuple
    state_names: tuple
    parameter_names: tuple
    positive: tuple
    defaults: dict
    output_names: tuple
    invariant_names: tuple
    checks: tuple = field(default=(), compare=False)
    _rhs: object = field(default=None, repr=False, compare=False)
    _outputs: object = field(default=None, repr=False, compare=False)

    def bind(self, **values) -> "Model":
        """The system with numeric parameter values (SI units), checked.

        Raises
        ------
        MissingParameterError
            A parameter without a value and without a default.
        ParameterValueError
            An unknown parameter, a non-finite value, a non-positive value of a positive parameter, or a
            failed physical check (e.g. J ≤ 2 J_e for a symmetric rotor).
        """
        unknown = sorted(set(values) - set(self.parameter_names))
        if unknown:
            raise ParameterValueError(f"{self.name}: unknown parameter(s) {', '.join(unknown)}; the parameters are {', '.join(self.parameter_names)}")
        merged = {**self.defaults, **values}
        missing = [p for p in self.parameter_names if p not in merged]
        if missing:
            raise MissingParameterError(f"{self.name}: no value for {', '.join(missing)}; the parameters are {', '.join(self.parameter_names)}")
        numbers = {}
        for p in self.parameter_names:
            v = merged[p]
            if hasattr(v, "magnitude"):
                raise ParameterValueError(f"{self.name}: give {p} as a plain number in SI units, got the quantity {v}")
            x = float(v)
            if not math.isfinite(x):
                raise ParameterValueError(f"{self.name}: {p} = {x} is not a finite number")
            if p in self.positive and x <= 0:
                raise ParameterValueError(f"{self.name}: {p} = {x:g} must be positive (a moment of inertia, a mass, a length …)")
            numbers[p] = x
        for text, test in self.checks:
            if not test(numbers):
                raise ParameterValueError(f"{self.name}: {text} fails for " + ", ".join(f"{k} = {v:g}" for k, v in numbers.items()))
        return Model(self, tuple(numbers[p] for p in self.parameter_names))


def compile_equations(equations, coordinates=None, *, t=None, outputs=None, invariants=(), defaults=None,
                      checks=(), name: str = "") -> CompiledSystem:
    """Turn residuals ``r(q, q̇, q̈) = 0`` into a compiled first-order system (the one symbolic → numeric seam).

    Parameters
    ----------
    equations : EquationsOfMotion or sympy column / list
        Residuals (lhs − rhs).  For an ``EquationsOfMotion`` its coordinates are its labels.
    coordinates : sequence of q(t), optional
        The generalized coordinates as functions of ``t`` (required for a plain column).
    t : sympy symbol, optional
        Time; taken from the coordinates' argument by default.
    outputs : dict name → expression in q, q̇, optional
        Functions of the state to evaluate along a trajectory.
    invariants : names of outputs that the equations conserve.
    defaults : dict name → value for parameters that may be omitted.
    checks : pairs (description, test on the dict of parameter values).

    Every coordinate must occur with its highest derivative (1 or 2) entering linearly; the matrix of
    those coefficients is inverted symbolically (LU) once.

    Raises
    ------
    EquationFormError
        Wrong number of equations, a coordinate missing, higher derivatives, equations nonlinear in the
        highest derivatives, or a singular coefficient matrix.

    Examples
    --------
    >>> t = sp.Symbol("t"); x = sp.Function("x")(t); w = sp.Symbol("w", positive=True)
    >>> osc = compile_equations(sp.Matrix([x.diff(t, 2) + w**2 * x]), [x], outputs={"E": x.diff(t)**2 + w**2 * x**2}, invariants=("E",), name="oscillator")
    >>> osc.state_names, osc.parameter_names
    (('x', 'x_dot'), ('w',))
    >>> run = simulate(osc.bind(w=2.0), [1.0, 0.0], (0.0, math.pi))
    >>> round(float(run["x"][-1]), 9)
    1.0
    >>> compile_equations(sp.Matrix([x.diff(t, 2) ** 2 + x]), [x])
    Traceback (most recent call last):
    ...
    gyrolab.simulation.EquationFormError: the equations are not linear in the highest derivatives x_ddot
    """
    if hasattr(equations, "residuals") and hasattr(equations, "labels"):
        residuals = list(equations.residuals)
        coordinates = tuple(equations.labels) if coordinates is None else tuple(coordinates)
    else:
        residuals = list(sp.Matrix(equations))
        if coordinates is None:
            raise EquationFormError("give the coordinates q(t) of a plain column of residuals")
        coordinates = tuple(coordinates)
    if len(residuals) != len(coordinates):
        raise EquationFormError(f"{len(residuals)} equations for {len(coordinates)} coordinates ({', '.join(map(_name, coordinates))})")
    if t is None:
        t = coordinates[0].args[0]
    orders = tuple(_order(residuals, q, t) for q in coordinates)
    names = tuple(_name(q) for q in coordinates)
    r = sp.Matrix(_to_symbols(residuals, coordinates, t))
    highest = sp.Matrix([sp.Symbol(f"{n}_ddot" if k == 2 else f"{n}_dot") for n, k in zip(names, orders)])
    mass = r.jacobian(highest)
    if mass.free_symbols & set(highest):
        raise EquationFormError(f"the equations are not linear in the highest derivatives {', '.join(map(str, highest))}")
    force = r.xreplace({h: 0 for h in highest})
    if sp.expand(mass.det()) == 0:
        raise EquationFormError(f"the coefficient matrix of {', '.join(map(str, highest))} is singular")
    solved = mass.LUsolve(-force)
    state = [sp.Symbol(n) for n in names] + [sp.Symbol(f"{n}_dot") for n, k in zip(names, orders) if k == 2]
    solved_list = list(solved)
    derivative = [sp.Symbol(f"{n}_dot") if k == 2 else solved_list[i] for i, (n, k) in enumerate(zip(names, orders))]
    derivative += [solved_list[i] for i, k in enumerate(orders) if k == 2]
    outputs = dict(outputs or {})
    out_exprs = _to_symbols(outputs.values(), coordinates, t)
    free = set().union(*(e.free_symbols for e in (*derivative, *out_exprs)))
    params = sorted(free - set(state) - {t}, key=lambda s: s.name)
    by_name = {}
    for s in params:
        if s.name in by_name or s.name in {str(x) for x in state}:
            raise EquationFormError(f"two different symbols are called {s.name!r} (check their assumptions)")
        by_name[s.name] = s
    stray = [str(s) for s in free if str(s).endswith("_ddot")]
    if stray:
        raise EquationFormError(f"an output depends on accelerations: {', '.join(stray)}")
    missing_inv = set(invariants) - set(outputs)
    if missing_inv:
        raise EquationFormError(f"invariants {', '.join(sorted(missing_inv))} are not outputs")
    rhs = sp.lambdify((t, state, params), derivative, modules="numpy", cse=True)
    out = sp.lambdify((state, params), out_exprs, modules="numpy", cse=True) if outputs else None
    return CompiledSystem(
        name=name or "system",
        coordinates=names,
        orders=orders,
        state_names=tuple(str(s) for s in state),
        parameter_names=tuple(s.name for s in params),
        positive=tuple(s.name for s in params if s.is_positive),
        defaults=dict(defaults or {}),
        output_names=tuple(outputs),
        invariant_names=tuple(invariants),
        checks=tuple(checks),
        _rhs=rhs,
        _outputs=out,
    )


@dataclass(frozen=True)
class Model:
    """A :class:`CompiledSystem` with parameter values (SI, in :attr:`parameter_names` order)."""

    system: CompiledSystem
    parameters: tuple

    @property
    def name(self) -> str:
        return self.system.name

    @property
    def state_names(self) -> tuple:
        return self.system.state_names

    @property
    def parameter_names(self) -> tuple:
        return self.system.parameter_names

    def parameter(self, name: str) -> float:
        return self.parameters[self.parameter_names.index(name)]

    def with_parameters(self, **changes) -> "Model":
        """The same system with some parameters changed (checked again)."""
        return self.system.bind(**{**dict(zip(self.parameter_names, self.parameters)), **changes})

    def rhs(self, t, y) -> np.ndarray:
        """dy/dt at time ``t`` and state ``y`` (ordered as :attr:`state_names`)."""
        return np.array(self.system._rhs(t, y, self.parameters), dtype=float)

    def initial_state(self, **values) -> np.ndarray:
        """A state vector from values by state name; states not named are 0.

        >>> balanced_gyroscope().bind(J=5e-4, J_e=3e-4).initial_state(gamma_dot=10.0)
        array([ 0.,  0.,  0.,  0.,  0., 10.])
        """
        unknown = sorted(set(values) - set(self.state_names))
        if unknown:
            raise SimulationInputError(f"{self.name}: unknown state(s) {', '.join(unknown)}; the state is {', '.join(self.state_names)}")
        return np.array([float(values.get(n, 0.0)) for n in self.state_names])

    def outputs(self, y) -> dict:
        """Every output (energy, momenta, main-axis direction …) at states ``y`` (shape (n,) or (n, N))."""
        if self.system._outputs is None:
            return {}
        y = np.asarray(y, dtype=float)
        values = self.system._outputs(y, self.parameters)
        shape = y.shape[1:]
        return {k: np.broadcast_to(np.asarray(v, dtype=float), shape).copy() for k, v in zip(self.system.output_names, values)}

    def invariants(self, y) -> dict:
        """The conserved outputs at states ``y``."""
        out = self.outputs(y)
        return {k: out[k] for k in self.system.invariant_names}


@dataclass
class Trajectory:
    """A simulated motion: times ``t``, states ``y`` (rows in ``model.state_names`` order) and how it was made."""

    model: Model
    t: np.ndarray
    y: np.ndarray
    method: str
    rtol: float
    atol: object
    nfev: int

    def __getitem__(self, name: str) -> np.ndarray:
        if name in self.model.state_names:
            return self.y[self.model.state_names.index(name)]
        outputs = self.model.outputs(self.y)
        if name in outputs:
            return outputs[name]
        raise KeyError(f"{name!r} is neither a state ({', '.join(self.model.state_names)}) nor an output ({', '.join(self.model.system.output_names)})")

    def invariants(self) -> dict:
        return self.model.invariants(self.y)

    def relative_drift(self) -> dict:
        """For every invariant, max |I(t) − I(0)| / max(|I(0)|, scale) over the run.

        The scale guards quantities that are zero at the start: it is the largest |I| of all invariants of
        the same kind (energies by the largest energy, momenta by the largest momentum).
        """
        inv = self.invariants()
        out = {}
        for k, v in inv.items():
            ref = max(abs(v[0]), *(abs(w[0]) for n, w in inv.items() if _kind(n) == _kind(k)))
            out[k] = float(np.max(np.abs(v - v[0])) / ref) if ref > 0 else float(np.max(np.abs(v - v[0])))
        return out

    def max_relative_drift(self) -> float:
        d = self.relative_drift()
        return max(d.values()) if d else 0.0


def _kind(name: str) -> str:
    return "energy" if name.startswith("energy") else "momentum"


def check_tolerances(rtol, atol, n: int):
    """Tolerances as solve_ivp takes them, or :class:`ToleranceError` naming the value.

    >>> check_tolerances(0.0, 1e-12, 2)
    Traceback (most recent call last):
    ...
    gyrolab.simulation.ToleranceError: rtol = 0 cannot be met: it must be at least 2.2e-14 (100 machine epsilons); solve_ivp would silently raise it to that
    """
    r = np.asarray(rtol, dtype=float)
    if r.ndim != 0:
        raise ToleranceError(f"rtol must be one number, got {rtol!r}")
    if not math.isfinite(float(r)) or r < MIN_RTOL:
        raise ToleranceError(f"rtol = {float(r):g} cannot be met: it must be at least {MIN_RTOL:.2g} (100 machine epsilons); "
                             "solve_ivp would silently raise it to that")
    a = np.asarray(atol, dtype=float)
    if a.ndim not in (0, 1) or (a.ndim == 1 and a.shape != (n,)):
        raise ToleranceError(f"atol must be one number or one per state ({n}), got shape {a.shape}")
    if np.any(~np.isfinite(a)) or np.any(a < 0):
        raise ToleranceError(f"atol = {atol!r} must be finite and ≥ 0")
    return float(r), (float(a) if a.ndim == 0 else a)


def check_time_span(t_span) -> tuple:
    """(t0, t1) as floats; :class:`TimeSpanError` for a zero-length or non-finite span."""
    try:
        t0, t1 = (float(x) for x in t_span)
    except (TypeError, ValueError):
        raise TimeSpanError(f"the time span must be two numbers (t_start, t_end), got {t_span!r}") from None
    if not (math.isfinite(t0) and math.isfinite(t1)):
        raise TimeSpanError(f"the time span ({t0}, {t1}) must be finite")
    if t1 == t0:
        raise TimeSpanError(f"the time span ({t0}, {t1}) has zero length")
    return t0, t1


def simulate(model: Model, y0, t_span, *, n_points: int = 2001, t_eval=None, method: str = "DOP853",
             rtol: float = DEFAULT_RTOL, atol=DEFAULT_ATOL, max_step: float = np.inf) -> Trajectory:
    """Integrate ``model`` from ``y0`` over ``t_span`` with :func:`scipy.integrate.solve_ivp`.

    Parameters
    ----------
    model : Model
    y0 : initial state, ordered as ``model.state_names``
    t_span : (t_start, t_end), seconds
    n_points : int
        Samples on a uniform grid (dense output of the integrator) when ``t_eval`` is not given.
    method : "DOP853" (explicit, 8th order) or "Radau" (implicit; for two very different time scales)
    rtol, atol : tolerances passed to solve_ivp (atol: one number or one per state)

    Raises
    ------
    ToleranceError, TimeSpanError, SimulationInputError
        Bad tolerances, span or initial state.
    IntegrationError
        solve_ivp reports failure, or the state leaves the finite numbers.
    """
    t0, t1 = check_time_span(t_span)
    y0 = np.asarray(y0, dtype=float)
    n = len(model.state_names)
    if y0.shape != (n,):
        raise SimulationInputError(f"{model.name}: the initial state needs {n} values ({', '.join(model.state_names)}), got shape {y0.shape}")
    if not np.all(np.isfinite(y0)):
        raise SimulationInputError(f"{model.name}: the initial state {y0} is not finite")
    rtol, atol = check_tolerances(rtol, atol, n)
    if t_eval is None:
        t_eval = np.linspace(t0, t1, int(n_points))
    sol = solve_ivp(model.rhs, (t0, t1), y0, method=method, t_eval=t_eval, rtol=rtol, atol=atol, max_step=max_step)
    if sol.status != 0:
        raise IntegrationError(f"{model.name}: solve_ivp ({method}) failed: {sol.message}")
    if not np.all(np.isfinite(sol.y)):
        raise IntegrationError(f"{model.name}: the solution is not finite (a singular configuration?)")
    return Trajectory(model, sol.t, sol.y, method, rtol, atol, int(sol.nfev))


def simulate_segments(segments, y0, t0: float = 0.0, **options) -> Trajectory:
    """Integrate piecewise: ``segments`` = [(model, t_end), …], each continuing from the previous end state.

    For loads that switch (a rectangular moment pulse): the integrator never steps across the switch.
    ``n_points`` is split among the segments in proportion to their lengths.  Returns the joined trajectory
    (with the last segment's model; the joint sample is kept once).
    """
    n_total = options.pop("n_points", 2001)
    t_end = segments[-1][1]
    ts, ys, nfev, y, start = [], [], 0, np.asarray(y0, dtype=float), t0
    for k, (model, stop) in enumerate(segments):
        n = max(int(round(n_total * (stop - start) / (t_end - t0))), 3)
        run = simulate(model, y, (start, stop), n_points=n, **options)
        ts.append(run.t if k == 0 else run.t[1:])
        ys.append(run.y if k == 0 else run.y[:, 1:])
        nfev += run.nfev
        y, start = run.y[:, -1], stop
    return Trajectory(segments[-1][0], np.concatenate(ts), np.concatenate(ys, axis=1), run.method, run.rtol, run.atol, nfev)


# --- models -----------------------------------------------------------------------------------------
def _momenta(system: BodySystem, kinetic) -> dict:
    """∂T/∂q̇ for every coordinate (the generalized momenta)."""
    return {q: kinetic.diff(q.diff(system.t)) for q in system.coordinates}


def _main_axis(system: BodySystem, axis: int) -> dict:
    """Projections on the fixed axes of the unit vector of the last frame's axis ``axis`` (the main axis)."""
    e = system.chain_t.dcm[:, axis - 1]
    return {f"e_{k}": e[i] for i, k in enumerate(("xi", "eta", "zeta"))}


def _rotor_check():
    return ("a symmetric rotor needs J ≤ 2·J_e (J = J_e1 + J_e2 − …: the triangle inequality of the principal moments)",
            lambda p: p["J"] <= 2 * p["J_e"] * (1 + 1e-12))


@lru_cache(maxsize=None)
def balanced_gyroscope() -> CompiledSystem:
    """The balanced symmetric gyroscope (task 3.4), rotations α about ξ, β about η₁, spin γ about ζ₂ (the main axis).

    A constant moment ``M_y`` (default 0) acts about the inner Résal axis y₂ (the axis of β): its generalized
    forces are Q = (0, M_y, 0), i.e. it has the potential −M_y·β.  Invariants: ``energy`` = T − M_y·β, the
    proper angular momentum ``H`` = J(γ̇ + α̇ sin β) = ∂T/∂γ̇, and ``K_xi``, the angular momentum about the
    fixed axis ξ = ∂T/∂α̇ (M_y is perpendicular to ξ).  With M_y = 0, ``K_eta`` and ``K_zeta`` are conserved
    too (outputs, not listed as invariants).
    """
    eom, outputs = _balanced_gyroscope_equations()
    return compile_equations(eom, outputs=outputs, invariants=("energy", "H", "K_xi"), defaults={"M_y": 0.0},
                             checks=(_rotor_check(),), name="balanced gyroscope")


@disk_cached
def _balanced_gyroscope_equations():
    """The derivation behind :func:`balanced_gyroscope`: its equations of motion and outputs (kept on disk)."""
    system = symmetric_top(GIMBAL)
    M_y = sp.Symbol("M_y")
    loads = [Load("тіло", (0, M_y, 0), 2)]
    forces = generalized_forces(system, loads)
    alpha, beta, gamma = system.coordinates
    if [forces[q] for q in system.coordinates] != [0, M_y, 0]:
        raise AssertionError(f"the moment about y₂ should give Q = (0, M_y, 0), got {forces}")
    eom = lagrange_equations(LagrangeModel.from_system(system, forces))
    T = system.kinetic_energy()
    p = _momenta(system, T)
    K = system.angular_momentum(frame=0)
    return eom, {"energy": T - M_y * beta, "H": p[gamma], "K_xi": K[0], "K_eta": K[1], "K_zeta": K[2], **_main_axis(system, 3)}


@lru_cache(maxsize=None)
def gyropendulum(centre_below: bool = True, angles: str = "oscillation") -> CompiledSystem:
    """The heavy symmetric gyroscope on a fixed base (task 3.5): centre of mass at ``l`` along the figure axis.

    Parameters
    ----------
    centre_below : bool
        A gyropendulum (centre of mass below the support) or a top (above).
    angles : {"oscillation", "euler"}
        δ₁ about η, δ₂ about ζ₁, spin φ about ξ₂ (:data:`OSCILLATION_ANGLES`; the figure axis is the vertical ξ at
        δ = 0, no singularity there) — or Euler's ψ about the vertical ξ, ϑ about η₁, φ about ξ₂ (singular at ϑ = 0).

    Parameters of the equations: J, J_e (central), m, l, g.  Invariants: ``energy`` = T + Π, ``H`` = ∂T/∂φ̇
    (the momentum about the figure axis), ``K_vertical`` (about the fixed vertical ξ).
    """
    if angles not in ("oscillation", "euler"):
        raise ValueError(f"angles must be 'oscillation' or 'euler', got {angles!r}")
    eom, outputs = _gyropendulum_equations(bool(centre_below), angles)
    kind = "gyropendulum" if centre_below else "heavy top"
    return compile_equations(eom, outputs=outputs, invariants=("energy", "H", "K_vertical"), checks=(_rotor_check(),),
                             name=f"{kind} ({angles} angles)")


@disk_cached
def _gyropendulum_equations(centre_below: bool, angles: str):
    """The derivation behind :func:`gyropendulum`: its equations of motion and outputs (kept on disk)."""
    chain = OSCILLATION_ANGLES if angles == "oscillation" else EULER
    system = symmetric_top(chain, offset=OFFSET, vertical=1, up=not centre_below)
    eom = lagrange_equations(LagrangeModel.from_system(system, {q: 0 for q in system.coordinates}))
    T, Pi = system.kinetic_energy(), system.potential_energy()
    p = _momenta(system, T)
    K = system.angular_momentum(frame=0)
    return eom, {"energy": T + Pi, "H": p[system.coordinates[2]], "K_vertical": K[0], **_main_axis(system, 1)}


@lru_cache(maxsize=None)
def gimbal_model() -> CompiledSystem:
    """The gimbal gyroscope on a fixed base (task 3.6): α outer gimbal, β inner gimbal, γ rotor.

    Parameters: the gimbals' J_2X, J_1X, J_1Y, J_1Z, the rotor's J, J_e, and the moments N, L, R, M_st of
    :func:`~gyrolab.lagrange.gimbal_loads` (default 0).  Invariants (all moments zero): ``energy`` = T,
    ``H`` = ∂T/∂γ̇ = J(γ̇ + α̇ sin β), ``K_outer`` = ∂T/∂α̇ (the angular momentum about the outer axis).
    """
    eom, outputs = _gimbal_equations()
    defaults = {"N": 0.0, "L": 0.0, "R": 0.0, "M_st": 0.0}
    return compile_equations(eom, outputs=outputs, invariants=("energy", "H", "K_outer"), defaults=defaults,
                             checks=(_rotor_check(),), name="gimbal gyroscope")


@disk_cached
def _gimbal_equations():
    """The derivation behind :func:`gimbal_model`: its equations of motion and outputs (kept on disk)."""
    system = gimbal_gyroscope()
    eom = lagrange_equations(LagrangeModel.from_system(system, loads=gimbal_loads()))
    T = system.kinetic_energy()
    p = _momenta(system, T)
    alpha, beta, gamma = system.coordinates
    return eom, {"energy": T, "H": p[gamma], "K_outer": p[alpha], **_main_axis(system, 3)}


@lru_cache(maxsize=None)
def pendulous_gyrocompass() -> CompiledSystem:
    """The pendulous gyrocompass by the precession law, nonlinear: H·(ė + Ω×e) = M (no nutation, no damping).

    Local axes E, N, Up; the main axis e = (cos β sin α, cos β cos α, sin β): α its azimuth from North (positive
    to the East), β the elevation of its north end.  The axes turn with
    Ω = (−V_N/R, ω cos φ + V_E/R, ω sin φ + V_E tg φ/R) — the planet's rotation and the base's motion over a sphere
    of radius R at a latitude φ held fixed.  The pendulum: the centre of mass is ``l`` below the support along
    the housing's axis perpendicular to e in the vertical plane of e, so gravity gives M = m l d × g.  The
    equations are the projections of H(ė + Ω×e) − M on ∂e/∂α (divided by cos β) and on ∂e/∂β.

    Parameters: H, m, g_pl, l, omega_pl, R_pl (positive), varphi, V_N, V_E (V default 0).
    """
    equations, coordinates, outputs = _gyrocompass_equations()
    return compile_equations(equations, coordinates, outputs=outputs, defaults={"V_N": 0.0, "V_E": 0.0},
                             name="pendulous gyrocompass (precession equations)")


@disk_cached
def _gyrocompass_equations():
    """The derivation behind :func:`pendulous_gyrocompass`: the two precession equations (kept on disk)."""
    t = sp.Symbol("t")
    alpha, beta = sp.Function("alpha")(t), sp.Function("beta")(t)
    H, m, g, l, w, R = sp.symbols("H m g_pl l omega_pl R_pl", positive=True)
    phi, V_N, V_E = sp.symbols("varphi V_N V_E", real=True)
    e = sp.Matrix([sp.cos(beta) * sp.sin(alpha), sp.cos(beta) * sp.cos(alpha), sp.sin(beta)])
    up = sp.Matrix([0, 0, 1])
    down_axis = -(up - sp.sin(beta) * e) / sp.cos(beta)  # the housing's "down", ⟂ e, in the vertical plane of e
    moment = cross(l * down_axis, -m * g * up)
    omega = sp.Matrix([-V_N / R, w * sp.cos(phi) + V_E / R, w * sp.sin(phi) + V_E * sp.tan(phi) / R])
    e_alpha, e_beta = e.diff(alpha), e.diff(beta)
    residual = H * (e_alpha * alpha.diff(t) + e_beta * beta.diff(t) + cross(omega, e)) - moment
    equations = sp.Matrix([tidy(sp.expand((e_alpha.T * residual)[0] / sp.cos(beta))), tidy(sp.expand((e_beta.T * residual)[0]))])
    return equations, (alpha, beta), {"e_east": e[0], "e_north": e[1], "e_up": e[2]}


# --- scenarios: simulate, measure, and set beside the formula ---------------------------------------
def _relative(simulated, formula) -> float:
    return float(simulated / formula - 1.0)


def _rotor_model(J: float, J_e: float, M_y: float = 0.0) -> Model:
    return balanced_gyroscope().bind(J=J, J_e=J_e, M_y=M_y)


def impulse_nutation(J: float, J_e: float, spin: float, impulse: float, *, duration: float = 0.0, periods: float = 10.0,
                     samples_per_period: int = 64, rtol: float = DEFAULT_RTOL) -> dict:
    """The balanced gyroscope spinning at ``spin`` (rad/s, about ζ₂) after an impulse of moment ``impulse`` (N·m·s).

    The impulse acts about the inner Résal axis y₂ (the fixed η at the start).  ``duration`` = 0: instantaneous —
    the initial angular-rate kick β̇(0) = S/J_e.  ``duration`` = Δt > 0: the rectangular moment pulse M_y = S/Δt
    during Δt, integrated piecewise (the integrator never steps across the switch).  The formulas assume
    Δt ≪ 2π/λ; the pulse shows what a finite Δt does.

    Measured after the impulse: the nutation frequency ``lambda`` (zero crossings of β̇) and the amplitude
    ``theta_m`` = arcsin of half the range of e_ξ (the main axis circles the angular momentum, which lies in the
    ηζ plane, so e_ξ swings between ±sin θ).  Beside them: (2.18) λ = H/J_e and (2.19) ϑ_m = S/H through
    :mod:`gyrolab.chapter2`, and their relative errors.  For the kick the exact values are λ = √(H² + S²)/J_e and
    θ = arctg(S/H): both errors are of order (S/H)² ∝ 1/H².

    Examples
    --------
    >>> r = impulse_nutation(5e-4, 3e-4, 200.0, 0.01)
    >>> round(r["lambda_error"], 4), round(r["theta_m_error"], 4)
    (0.005, -0.0033)
    """
    H = J * spin
    qH = Q_(H, "N*m*s")
    lam_formula = nutation_frequency.evaluate(H=qH, J_e=Q_(J_e, "kg*m^2")).to("rad/s").magnitude
    theta_formula = impulse_nutation_amplitude.evaluate(M_e_dt=Q_(impulse, "N*m*s"), H=qH).to("rad").magnitude
    period = 2 * math.pi / lam_formula
    t_end = duration + periods * period
    n_points = int(samples_per_period * t_end / period) + 1
    atol = rtol * _state_scale(theta_formula, lam_formula, spin, t_end)
    free = _rotor_model(J, J_e)
    if duration > 0:
        pulse = _rotor_model(J, J_e, M_y=impulse / duration)
        run = simulate_segments([(pulse, duration), (free, t_end)], free.initial_state(gamma_dot=spin), n_points=n_points,
                                rtol=rtol, atol=atol)
    else:
        y0 = free.initial_state(beta_dot=impulse / J_e, gamma_dot=spin)
        run = simulate(free, y0, (0.0, t_end), n_points=n_points, rtol=rtol, atol=atol)
    after = run.t >= duration
    lam = measure.frequency_from_crossings(run.t[after], run["beta_dot"][after])
    theta = float(np.arcsin(min(measure.amplitude(run["e_xi"][after], detrend=None), 1.0)))
    return {
        "lambda": lam, "lambda_formula": lam_formula, "lambda_error": _relative(lam, lam_formula),
        "theta_m": theta, "theta_m_formula": theta_formula, "theta_m_error": _relative(theta, theta_formula),
        "H": H, "drift": run.relative_drift(), "run": run,
    }


def _spin_state(spin: float) -> np.ndarray:
    y = np.zeros(6)
    y[5] = spin
    return y


def _state_scale(angle: float, rate: float, spin: float, t_end: float) -> np.ndarray:
    """Typical sizes of (α, β, γ, α̇, β̇, γ̇): atol = rtol·scale keeps tiny nutations resolved."""
    a = max(abs(angle), 1e-300)
    return np.array([a, a, max(abs(spin) * t_end, 1.0), a * rate, a * rate, max(abs(spin), 1.0)])


def _deviation(run: Trajectory) -> np.ndarray:
    """The angle between the main axis and its initial direction, along the run."""
    e = np.vstack([run["e_xi"], run["e_eta"], run["e_zeta"]])
    e0 = e[:, :1]
    return 2 * np.arcsin(np.clip(np.linalg.norm(e - e0, axis=0) / 2, 0, 1))  # accurate for tiny angles too


def step_nutation(J: float, J_e: float, spin: float, moment: float, *, periods: float = 10.0, samples_per_period: int = 64,
                  rtol: float = DEFAULT_RTOL) -> dict:
    """The balanced gyroscope, spinning at ``spin``, under a moment ``moment`` (N·m) suddenly applied at t = 0.

    The moment acts about the inner Résal axis y₂, M_y = −moment·sign(spin): the main axis precesses along +α
    for either sense of the spin.  Measured: the mean precession rate (a fit of α with the nutation harmonics), the nutation
    frequency (zero crossings of β̇) and amplitude (half the range of β); formulas (2.20), (2.18), (2.21).
    """
    H = J * abs(spin)
    qH, qJe, qM = Q_(H, "N*m*s"), Q_(J_e, "kg*m^2"), Q_(abs(moment), "N*m")
    w_formula = precession_rate.evaluate(M=qM, H=qH).to("rad/s").magnitude
    lam_formula = nutation_frequency.evaluate(H=qH, J_e=qJe).to("rad/s").magnitude
    theta_formula = step_nutation_amplitude.evaluate(M=qM, J_e=qJe, H=qH).to("rad").magnitude
    period = 2 * math.pi / lam_formula
    t_end = periods * period
    model = _rotor_model(J, J_e, M_y=-moment * math.copysign(1.0, spin))
    scale = _state_scale(max(theta_formula, w_formula * t_end), lam_formula, spin, t_end)
    run = simulate(model, model.initial_state(gamma_dot=spin), (0.0, t_end), n_points=int(samples_per_period * periods) + 1,
                   rtol=rtol, atol=rtol * scale)
    lam = measure.frequency_from_crossings(run.t, run["beta_dot"])
    rate = measure.mean_rate(run.t, run["alpha"], omega=lam, harmonics=2)
    theta = measure.amplitude(run["beta"], detrend=None)
    return {
        "omega_pr": rate, "omega_pr_formula": w_formula, "omega_pr_error": _relative(abs(rate), w_formula),
        "lambda": lam, "lambda_formula": lam_formula, "lambda_error": _relative(lam, lam_formula),
        "theta_m": theta, "theta_m_formula": theta_formula, "theta_m_error": _relative(theta, theta_formula),
        "H": H, "drift": run.relative_drift(), "run": run,
    }


# --- linear modes from the full equations ---------------------------------------------------------------
def jacobian(model: Model, y, t: float = 0.0) -> np.ndarray:
    """∂f/∂y of the model's right-hand side at state ``y``, by central differences (steps scaled to each state)."""
    y = np.asarray(y, dtype=float)
    n = len(y)
    out = np.empty((n, n))
    for k in range(n):
        h = 1e-6 * max(abs(y[k]), 1e-3)
        up, down = y.copy(), y.copy()
        up[k] += h
        down[k] -= h
        out[:, k] = (model.rhs(t, up) - model.rhs(t, down)) / (2 * h)
    return out


def linear_modes(model: Model, y_eq) -> list:
    """The oscillatory modes of the equations linearised at the equilibrium ``y_eq``: [(ω, eigenvector), …], ω > 0 ascending.

    Each conjugate pair of eigenvalues ±iω of the Jacobian gives one mode (the eigenvector of +iω).
    """
    values, vectors = np.linalg.eig(jacobian(model, y_eq))
    modes = [(float(v.imag), vectors[:, k]) for k, v in enumerate(values) if v.imag > 1e-9 * max(1.0, np.max(np.abs(values)))]
    return sorted(modes, key=lambda m: m[0])


def equilibrium(model: Model, guess, *, rate_scale: float = 1.0, t: float = 0.0) -> np.ndarray:
    """A state where the right-hand side vanishes (scipy's hybrid root finder, then Newton steps with :func:`jacobian`).

    Raises :class:`IntegrationError` when |f| does not fall below 1e-12·``rate_scale``.
    """
    from scipy.optimize import fsolve

    y = fsolve(lambda x: model.rhs(t, x), np.asarray(guess, dtype=float), xtol=1e-12)
    for _ in range(3):
        y = y - np.linalg.solve(jacobian(model, y, t), model.rhs(t, y))
    residual = float(np.max(np.abs(model.rhs(t, y))))
    if not residual <= 1e-12 * rate_scale:
        raise IntegrationError(f"{model.name}: no equilibrium found near {guess} (|f| = {residual:.3g})")
    return y


def _modal_state(y_eq, vector, coordinates: int, amplitude: float) -> np.ndarray:
    """y_eq + a real state on the mode ``vector`` whose largest coordinate deviation is ``amplitude``."""
    real = np.real(vector * np.exp(-1j * np.angle(vector[np.argmax(np.abs(vector[:coordinates]))])))
    return np.asarray(y_eq, dtype=float) + amplitude * real / np.max(np.abs(real[:coordinates]))


# --- the gyropendulum's two frequencies -------------------------------------------------------------------
#: Tolerance of the frequency measurements: below the ~1e-7 to which a finite-amplitude run defines a linear frequency.
FREQUENCY_RTOL = 1e-8


def gyropendulum_frequencies(J: float, J_e: float, m: float, l: float, g: float, spin: float, *, amplitude: float = 1e-3,
                             fast_periods: float = 10.0, slow_periods: float = 3.0, samples_per_period: int = 64,
                             rtol: float = FREQUENCY_RTOL) -> dict:
    """Both natural frequencies of a gyropendulum, simulated, beside the exact linear roots and (4.2)/(4.3).

    The equilibrium — the figure axis down the vertical, spinning at ``spin`` — is linearised numerically
    (:func:`linear_modes`: the Jacobian of the full equations); each mode is then excited alone with a largest
    angle ``amplitude`` and the full nonlinear equations are integrated: the fast (nutation) mode with DOP853
    over ``fast_periods``, the slow (precession) mode with Radau over ``slow_periods`` — its step is not bound
    by the fast period (L-stable), and the modal start leaves the fast mode unexcited.  Each frequency is measured
    from the zero crossings of δ₁.

    ``rtol`` is :data:`FREQUENCY_RTOL` by default: a frequency read from zero crossings of a finite-amplitude run
    agrees with the exact linear root only to ~1e-7 (the amplitude's own effect), and 1e-8 gives the same
    frequencies as 1e-10 to that level at a quarter of the cost (the slow mode's Radau steps dominate).

    Returns ``omega_1``, ``omega_2`` (simulated), ``omega_1_exact``, ``omega_2_exact`` (the exact roots of the
    linearised equations, :func:`~gyrolab.sensing.exact_gyropendulum_frequencies`), ``omega_1_formula``,
    ``omega_2_formula`` ((4.2), (4.3)), ``omega_*_linear`` (the Jacobian's), the invariants' drift of both runs.
    """
    from . import sensing as S

    H = J * spin
    values = {"H": Q_(H, "N*m*s"), "m": Q_(m, "kg"), "g_pl": Q_(g, "m/s^2"), "l": Q_(l, "m")}
    values[S.J_ep.name] = S.suspension_inertia.evaluate(J_e=Q_(J_e, "kg*m^2"), m=values["m"], l=values["l"])
    exact = [f.evaluate(**{p.name: values[p.name] for p in f.parameters}).to("rad/s").magnitude for f in S.exact_gyropendulum_frequencies()]
    formula = [f.evaluate(**{p.name: values[p.name] for p in f.parameters}).to("rad/s").magnitude
               for f in (S.gyropendulum_slow_frequency, S.gyropendulum_fast_frequency)]
    model = gyropendulum().bind(J=J, J_e=J_e, m=m, l=l, g=g)
    y_eq = model.initial_state(varphi_dot=spin)
    modes = linear_modes(model, y_eq)
    if len(modes) != 2:
        raise IntegrationError(f"expected two oscillatory modes of the gyropendulum, found {len(modes)}")
    out = {"omega_1_exact": exact[0], "omega_2_exact": exact[1], "omega_1_formula": formula[0], "omega_2_formula": formula[1],
           "omega_1_linear": modes[0][0], "omega_2_linear": modes[1][0], "H": H, "drift": {}}
    for key, (w, vector), periods, method in (("omega_1", modes[0], slow_periods, "Radau"), ("omega_2", modes[1], fast_periods, "DOP853")):
        t_end = periods * 2 * math.pi / w
        scale = np.array([amplitude, amplitude, max(spin * t_end, 1.0), amplitude * modes[1][0], amplitude * modes[1][0], max(spin, 1.0)])
        run = simulate(model, _modal_state(y_eq, vector, 3, amplitude), (0.0, t_end), method=method, rtol=rtol, atol=rtol * scale,
                       n_points=int(samples_per_period * periods) + 1)
        out[key] = measure.frequency_from_crossings(run.t, run["delta_1"], detrend="mean")
        out[f"{key}_error"] = _relative(out[key], out[f"{key}_formula"])
        out[f"{key}_error_exact"] = _relative(out[key], out[f"{key}_exact"])
        out["drift"][key] = run.relative_drift()
        out[f"run_{key}"] = run
    return out


# --- the gimbal gyroscope: nutation (4.4) and Magnus drift (4.9) ----------------------------------------------
def gimbal_formulas(inertias: dict, J: float, J_e: float, H: float, beta_mean: float, a: float) -> dict:
    """(4.4) with the corrected J₂ and with the printed J₂, and (4.9), through :mod:`gyrolab.sensing`."""
    from . import sensing as S

    kg = lambda x: Q_(x, "kg*m^2")  # noqa: E731
    q = {k: kg(v) for k, v in inertias.items()}
    beta = Q_(beta_mean, "rad")
    J1 = S.gimbal_J1.evaluate(J_2X=q["J_2X"], J_1Z=q["J_1Z"])
    J3 = S.gimbal_J3.evaluate(J_1Y=q["J_1Y"], J_e=kg(J_e))
    out = {}
    for key, J2 in (("lambda", S.gimbal_J2.evaluate(J_1X=q["J_1X"], J_e=kg(J_e), J_1Z=q["J_1Z"])),
                    ("lambda_printed_J2", S.gimbal_J2_printed.evaluate(J_1X=q["J_1X"], J_1Y=q["J_1Y"], J_e=kg(J_e)))):
        A = S.gimbal_A.evaluate(J_1=J1, J_2=J2, **{"beta^*": beta})
        out[key] = S.gimbal_nutation_frequency.evaluate(H=Q_(H, "N*m*s"), A=A, J_3=J3, **{"beta^*": beta}).to("rad/s").magnitude
    out["drift"] = S.magnus_drift.evaluate(J_1=J1, a=Q_(a, "rad/s"), H=Q_(H, "N*m*s"), **{"beta^*": beta}).to("rad/s").magnitude
    return out


def gimbal_nutation(inertias: dict, J: float, J_e: float, spin: float, beta0: float, kick: float, *, periods: float = 20.0,
                    samples_per_period: int = 64, rtol: float = DEFAULT_RTOL) -> dict:
    """The gimbal gyroscope at β = ``beta0`` given a rate ``kick`` (rad/s) about the outer axis; its nutation and drift.

    ``inertias``: J_2X, J_1X, J_1Y, J_1Z (kg·m²).  The rotor's rate is set so that H = J·``spin``.  Measured over
    ``periods`` nutation periods: the frequency λ (zero crossings of β), the mean angle β* (the level of β), the
    amplitude a of the oscillation of α̇ (first harmonic of a fit) and the mean drift ⟨α̇⟩ (a fit of α with the
    nutation harmonics).  Beside them (4.4) at the measured β* — with the J₂ from the kinetic energy and with the
    printed J₂ — and (4.9) at the measured β*, a.
    """
    model = gimbal_model().bind(J=J, J_e=J_e, **inertias)
    H = J * spin
    first = gimbal_formulas(inertias, J, J_e, H, beta0, kick)
    t_end = periods * 2 * math.pi / first["lambda"]
    y0 = model.initial_state(beta=beta0, alpha_dot=kick, gamma_dot=spin - kick * math.sin(beta0))
    amp = max(abs(kick) / first["lambda"], 1e-300)
    scale = np.array([amp, amp, max(spin * t_end, 1.0), abs(kick) or 1.0, abs(kick) or 1.0, max(spin, 1.0)])
    run = simulate(model, y0, (0.0, t_end), rtol=rtol, atol=rtol * scale, n_points=int(samples_per_period * periods) + 1)
    lam = measure.frequency_from_crossings(run.t, run["beta"], detrend="mean")
    beta_mean = measure.mean_level(run.t, run["beta"], omega=lam, harmonics=3)
    a = measure.sine_fit(run.t, run["alpha_dot"], lam, harmonics=3)["amplitude"]
    drift = measure.mean_rate(run.t, run["alpha"], omega=lam, harmonics=3)
    f = gimbal_formulas(inertias, J, J_e, H, beta_mean, a)
    return {
        "lambda": lam, "lambda_formula": f["lambda"], "lambda_error": _relative(lam, f["lambda"]),
        "lambda_printed_J2": f["lambda_printed_J2"], "lambda_printed_J2_error": _relative(lam, f["lambda_printed_J2"]),
        "beta_mean": beta_mean, "a": a, "drift": drift, "drift_formula": f["drift"], "drift_error": _relative(drift, f["drift"]),
        "H": H, "invariant_drift": run.relative_drift(), "run": run,
    }


# --- the pendulous gyrocompass: period (4.8) and velocity error (4.16) ------------------------------------------
def gyrocompass_motion(H: float, m: float, l: float, g: float, omega: float, latitude: float, R: float, *, V_N: float = 0.0,
                       offset: float = math.radians(1.0), periods: float = 5.0, samples_per_period: int = 64,
                       rtol: float = DEFAULT_RTOL) -> dict:
    """The pendulous gyrocompass started ``offset`` (rad) east of its equilibrium; its period and mean heading.

    The equilibrium (α*, β*) is found from the nonlinear equations (α* ≠ 0 when the base moves north with
    ``V_N``), the oscillation about it is integrated, and the frequency (zero crossings of α) and the mean
    heading ⟨α⟩ are measured.  Beside them: (4.8) ω₀ ≈ √(m g l ω cos φ / H), the Jacobian's linear frequency
    √((mgl/H + ω cos φ)·ω cos φ) (the term ω cos φ that (4.8) neglects), and (4.16) β* = −V_N/(R ω cos φ)
    (the book calls the heading error β*).  ``latitude`` in rad, ``omega`` the planet's rate, SI units.
    """
    from . import sensing as S

    model = pendulous_gyrocompass().bind(H=H, m=m, g_pl=g, l=l, omega_pl=omega, R_pl=R, varphi=latitude, V_N=V_N)
    y_eq = equilibrium(model, np.zeros(2), rate_scale=omega)
    modes = linear_modes(model, y_eq)
    w_linear = modes[0][0]
    phi = Q_(latitude, "rad")
    w_formula = S.pendulous_compass_frequency.evaluate(m=Q_(m, "kg"), g_pl=Q_(g, "m/s^2"), l=Q_(l, "m"), omega_pl=Q_(omega, "rad/s"),
                                                       varphi=phi, H=Q_(H, "N*m*s")).to("rad/s").magnitude
    error_formula = S.compass_velocity_error.evaluate(V_N=Q_(V_N, "m/s"), R_pl=Q_(R, "m"), omega_pl=Q_(omega, "rad/s"),
                                                      varphi_g=phi).to("rad").magnitude
    t_end = periods * 2 * math.pi / w_linear
    y0 = y_eq + np.array([offset, 0.0])
    run = simulate(model, y0, (0.0, t_end), rtol=rtol, atol=rtol * np.array([abs(offset), abs(offset)]),
                   n_points=int(samples_per_period * periods) + 1)
    w = measure.frequency_from_crossings(run.t, run["alpha"], detrend="mean")
    heading = measure.mean_level(run.t, run["alpha"], omega=w, harmonics=3)
    return {
        "omega_0": w, "omega_0_formula": w_formula, "omega_0_linear": w_linear, "omega_0_error": _relative(w, w_formula),
        "period": 2 * math.pi / w, "period_formula": 2 * math.pi / w_formula,
        "heading": heading, "heading_equilibrium": float(y_eq[0]), "tilt_equilibrium": float(y_eq[1]),
        "heading_formula": error_formula, "heading_error": _relative(heading, error_formula) if error_formula else float("nan"),
        "run": run,
    }


# --- the textbook's variants ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class ComparisonRow:
    """One quantity of a textbook variant: simulated, by the approximate formula, as printed (all in ``unit``)."""

    quantity: str
    label_uk: str
    unit: str
    simulated: float
    formula: float
    printed: float | None = None
    other: dict = field(default_factory=dict)
    note_uk: str = ""

    @property
    def relative_error(self) -> float:
        """(simulated − formula)/formula."""
        return self.simulated / self.formula - 1.0


@dataclass(frozen=True)
class Comparison:
    """The simulated values of one textbook variant beside the formulas and the printed answers."""

    task_id: str
    variant: str
    rows: tuple

    def row(self, quantity: str) -> ComparisonRow:
        for r in self.rows:
            if r.quantity == quantity:
                return r
        raise KeyError(f"no quantity {quantity!r}; have {', '.join(r.quantity for r in self.rows)}")

    def _repr_markdown_(self) -> str:
        head = "| величина | моделювання | формула | відносна різниця | у книзі | інше | примітка |\n|---|---|---|---|---|---|---|\n"
        lines = []
        for r in self.rows:
            printed = "—" if r.printed is None else f"{r.printed:.4g}"
            other = "; ".join(f"{k}: {v:.6g}" for k, v in r.other.items()) or "—"
            lines.append(f"| {r.label_uk}, {unit_text(r.unit)} | {r.simulated:.6g} | {r.formula:.6g} | {r.relative_error:.2e} | {printed} | {other} | {r.note_uk} |")
        return f"**Задача {self.task_id}, варіант {self.variant}: повні рівняння проти наближених формул**\n\n" + head + "\n".join(lines)


def _printed(task, variant: str, quantity: str):
    entry = task.printed_answers().get(str(variant), {}).get(quantity)
    return None if entry is None else float(entry[0].value)


def _given(solution, symbol: str):
    for g in solution.given:
        if g.symbol == symbol:
            return g.value
    raise KeyError(f"task {solution.task_id} has no given {symbol!r}")


def _si(q, unit: str) -> float:
    return float(q.to(unit).magnitude)


@disk_cached
def textbook_comparison(task_id: str, variant) -> Comparison:
    """Simulate a variant of task 2.12, 2.13 or 4.1 and set the measured values beside the formulas and the book.

    * 2.12: the kick (Δt → 0, the formulas' assumption) and the rectangular pulse of the given Δt;
    * 2.13: the suddenly applied moment;
    * 4.1: both frequencies (the printed answers are errata: π was dropped converting rpm to rad/s).

    Examples
    --------
    >>> c = textbook_comparison("2.13", "1")
    >>> abs(c.row("omega_pr").relative_error) < 1e-6, c.row("omega_pr").printed
    (True, 262.0)
    """
    from .tasks import get_task

    task = get_task(task_id)
    variant = task.check_variant(variant) if hasattr(task, "check_variant") else str(variant)
    sol = task.solve(variant)
    res = sol.results
    J, J_e = _si(_given(sol, "J"), "kg*m^2"), _si(_given(sol, "J_e"), "kg*m^2")
    spin = _si(res["Omega"], "rad/s")
    hz = 1 / (2 * math.pi)
    arcsec = 180 / math.pi * 3600
    if task_id == "2.12":
        S_ = _si(res["M_e_dt"], "N*m*s")
        dt = _si(_given(sol, "Delta_t"), "s")
        kick = impulse_nutation(J, J_e, spin, S_)
        pulse = impulse_nutation(J, J_e, spin, S_, duration=dt)
        lam_dt = kick["lambda_formula"] * dt
        rows = (
            ComparisonRow("f", "частота нутації f = λ/2π", "Hz", kick["lambda"] * hz, _si(res["f"], "Hz"), _printed(task, variant, "f"),
                          {"імпульс тривалістю Δt": pulse["lambda"] * hz}),
            ComparisonRow("theta_m", "амплітуда нутації ϑ_m", "arcsec", kick["theta_m"] * arcsec, _si(res["theta_m"], "arcsec"),
                          _printed(task, variant, "theta_m"), {"імпульс тривалістю Δt": pulse["theta_m"] * arcsec},
                          f"λΔt = {lam_dt:.3g}: формула (2.19) вимагає λΔt ≪ 1; прямокутний імпульс дає ϑ_m·|sin(λΔt/2)/(λΔt/2)|"),
        )
    elif task_id == "2.13":
        M = _si(_given(sol, "M"), "N*m")
        r = step_nutation(J, J_e, spin, M)
        rows = (
            ComparisonRow("f", "частота нутації f = λ/2π", "Hz", r["lambda"] * hz, _si(res["f"], "Hz"), _printed(task, variant, "f")),
            ComparisonRow("theta_m", "амплітуда нутації ϑ_m", "arcsec", r["theta_m"] * arcsec, _si(res["theta_m"], "arcsec"),
                          _printed(task, variant, "theta_m")),
            ComparisonRow("omega_pr", "кутова швидкість прецесії", "deg/h", abs(r["omega_pr"]) * 180 / math.pi * 3600,
                          _si(res["omega_pr"], "deg/h"), _printed(task, variant, "omega_pr")),
        )
    elif task_id == "4.1":
        m, l, g = _si(_given(sol, "m"), "kg"), _si(_given(sol, "l"), "m"), _si(_given(sol, "g_pl"), "m/s^2")
        r = gyropendulum_frequencies(J, J_e, m, l, g, spin)
        lost = "π загублено при переведенні об/хв у рад/с, тобто в H (похибка у відповідях)"
        rows = tuple(
            ComparisonRow(k, label, "rad/s", r[k], _si(res[k], "rad/s"), _printed(task, variant, k), {"точний корінь лінійних рівнянь": r[f"{k}_exact"]},
                          f"надруковане в π разів {how}: {lost}")
            for k, label, how in (("omega_1", "менша частота ω₁ (4.2)", "більше"), ("omega_2", "більша частота ω₂ (4.3)", "менше"))
        )
    else:
        raise ValueError(f"textbook comparisons exist for tasks 2.12, 2.13 and 4.1, got {task_id!r}")
    return Comparison(task_id, variant, rows)


# --- timings -------------------------------------------------------------------------------------------------------
def benchmark(repeat: int = 5) -> dict:
    """Timings in seconds: compiling the balanced gyroscope (first call, from the derivation), one simulation over
    10 nutation periods (target ≤ 0.5 s), and a redraw of :func:`gyrolab.simulation_plots.apex_trace_figure` with
    rendering to PNG (target ≤ 0.3 s, the median).  Medians of ``repeat`` runs."""
    import statistics

    from .figures import png_of
    from .simulation_plots import apex_trace_figure

    balanced_gyroscope.cache_clear()
    start = time.perf_counter()
    balanced_gyroscope()
    compile_s = time.perf_counter() - start
    sims, draws = [], []
    for k in range(repeat):
        start = time.perf_counter()
        impulse_nutation(5e-4, 3e-4, 3141.6 * (1 + 0.01 * k), 1e-4, periods=10)
        sims.append(time.perf_counter() - start)
    for k in range(repeat):
        start = time.perf_counter()
        png_of(apex_trace_figure(3000 + 500 * k, 0.01, 0.5))  # as the slider draws it
        draws.append(time.perf_counter() - start)
    return {"compile_s": compile_s, "simulation_10_periods_s": statistics.median(sims), "redraw_s": statistics.median(draws),
            "targets": {"simulation_10_periods_s": 0.5, "redraw_s": 0.3}}


def textbook_comparison_view(task, solution) -> Comparison:
    """Renderer for a variant picker of tasks 2.12, 2.13 and 4.1: :func:`textbook_comparison` of the chosen variant."""
    return textbook_comparison(task.id, solution.variant)
