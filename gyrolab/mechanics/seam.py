"""The one symbolic → numeric seam: equations of motion compiled once, integrated with scipy.

:func:`compile_equations` takes residuals ``r(q, q̇, q̈) = 0`` — an
:class:`~gyrolab.mechanics.lagrange.EquationsOfMotion` or a sympy column — that are linear in the highest
derivative of every coordinate, solves the "mass matrix" symbolically (sympy's LU; a 3×3 system gives a few
hundred operations, and the lambdified solution costs ~4 µs a call against ~13 µs for a numeric solve per
call), lambdifies once, and returns a :class:`CompiledSystem` that documents its state and parameter order.
:meth:`CompiledSystem.bind` gives a :class:`Model` with numbers; :func:`simulate` integrates it with
:func:`scipy.integrate.solve_ivp` (DOP853 by default; Radau where the motion has two very different time
scales).  :func:`linear_modes` and :func:`equilibrium` read the linearised motion off the same right-hand side.

The practicum's models are in :mod:`gyrolab.mechanics.models`; the experiments that set their motion beside
the book's formulas are in :mod:`gyrolab.course.experiments`.

Examples
--------
>>> t = sp.Symbol("t"); x = sp.Function("x")(t); w = sp.Symbol("w", positive=True)
>>> equation, energy = sp.Matrix([x.diff(t, 2) + w**2 * x]), x.diff(t) ** 2 + w**2 * x**2
>>> osc = compile_equations(equation, [x], outputs={"E": energy}, invariants=("E",), name="oscillator")
>>> model = osc.bind(w=2.0)
>>> model.state_names, model.parameter_names
(('x', 'x_dot'), ('w',))
>>> run = simulate(model, model.initial_state(x=1.0), (0.0, 3.0))
>>> bool(run.max_relative_drift() < 1e-9)
True
>>> osc.bind(w=-2.0)
Traceback (most recent call last):
...
gyrolab.mechanics.seam.ParameterValueError: oscillator: w = -2 must be positive (a moment of inertia, a mass, a length
…)
"""

from __future__ import annotations

import math
import types
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

__all__ = [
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
    "linear_modes",
    "equilibrium",
    "modal_state",
]

#: Tolerances used unless a caller passes others (relative; absolute for states of order one).
DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-12
#: solve_ivp silently raises a smaller rtol to this (with a warning); we refuse it instead.
MIN_RTOL = 100 * np.finfo(float).eps


#: What the right-hand side's generated code calls on Python floats instead of numpy's ufuncs (its other names,
#: tan among them, stay numpy's).  solve_ivp calls the right-hand side once a state, some 10⁵ times in a notebook:
#: on one number a ufunc call and a numpy scalar for every product are most of its cost.  ``math.sin`` and
#: ``math.cos`` give numpy's float64 results bit for bit (tests/test_seam.py compares them, and a run each
#: way), and +, −, ×, / and ** on floats are the same IEEE operations as on numpy's scalars.
_FLOAT_FUNCTIONS = {"sin": math.sin, "cos": math.cos}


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
        raise EquationFormError(
            f"the coordinate {_name(q)} occurs with highest derivative of order {order}; only orders 1 and 2 "
            "are supported"
        )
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
    _rhs_floats: object = field(default=None, repr=False, compare=False)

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
            raise ParameterValueError(
                f"{self.name}: unknown parameter(s) {', '.join(unknown)}; the parameters are "
                f"{', '.join(self.parameter_names)}"
            )
        merged = {**self.defaults, **values}
        missing = [p for p in self.parameter_names if p not in merged]
        if missing:
            raise MissingParameterError(
                f"{self.name}: no value for {', '.join(missing)}; the parameters are {', '.join(self.parameter_names)}"
            )
        numbers = {}
        for p in self.parameter_names:
            v = merged[p]
            if hasattr(v, "magnitude"):
                raise ParameterValueError(f"{self.name}: give {p} as a plain number in SI units, got the quantity {v}")
            x = float(v)
            if not math.isfinite(x):
                raise ParameterValueError(f"{self.name}: {p} = {x} is not a finite number")
            if p in self.positive and x <= 0:
                raise ParameterValueError(
                    f"{self.name}: {p} = {x:g} must be positive (a moment of inertia, a mass, a length …)"
                )
            numbers[p] = x
        for text, test in self.checks:
            if not test(numbers):
                raise ParameterValueError(
                    f"{self.name}: {text} fails for " + ", ".join(f"{k} = {v:g}" for k, v in numbers.items())
                )
        return Model(self, tuple(numbers[p] for p in self.parameter_names))


def compile_equations(
    equations, coordinates=None, *, t=None, outputs=None, invariants=(), defaults=None, checks=(), name: str = ""
) -> CompiledSystem:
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
    >>> equation, energy = sp.Matrix([x.diff(t, 2) + w**2 * x]), x.diff(t) ** 2 + w**2 * x**2
    >>> osc = compile_equations(equation, [x], outputs={"E": energy}, invariants=("E",), name="oscillator")
    >>> osc.state_names, osc.parameter_names
    (('x', 'x_dot'), ('w',))
    >>> run = simulate(osc.bind(w=2.0), [1.0, 0.0], (0.0, math.pi))
    >>> round(float(run["x"][-1]), 9)
    1.0
    >>> compile_equations(sp.Matrix([x.diff(t, 2) ** 2 + x]), [x])
    Traceback (most recent call last):
    ...
    gyrolab.mechanics.seam.EquationFormError: the equations are not linear in the highest derivatives x_ddot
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
        raise EquationFormError(
            f"{len(residuals)} equations for {len(coordinates)} coordinates ({', '.join(map(_name, coordinates))})"
        )
    if t is None:
        t = coordinates[0].args[0]
    orders = tuple(_order(residuals, q, t) for q in coordinates)
    names = tuple(_name(q) for q in coordinates)
    r = sp.Matrix(_to_symbols(residuals, coordinates, t))
    highest = sp.Matrix([sp.Symbol(f"{n}_ddot" if k == 2 else f"{n}_dot") for n, k in zip(names, orders)])
    mass = r.jacobian(highest)
    if mass.free_symbols & set(highest):
        raise EquationFormError(
            f"the equations are not linear in the highest derivatives {', '.join(map(str, highest))}"
        )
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
    rhs_floats = types.FunctionType(rhs.__code__, {**rhs.__globals__, **_FLOAT_FUNCTIONS}, rhs.__name__)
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
        _rhs_floats=rhs_floats,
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
        """dy/dt at time ``t`` and state ``y`` (ordered as :attr:`state_names`).

        A state vector is evaluated on Python floats (:data:`_FLOAT_FUNCTIONS`): the same numbers as numpy's, at
        less than half the cost a call; anything else, or a state where floats raise (a division by zero, an
        overflow, sin of an infinity), by numpy, with its infinities, NaNs and warnings.
        """
        if isinstance(y, np.ndarray) and y.ndim == 1 and y.dtype == np.float64 and self.system._rhs_floats is not None:
            try:
                return np.array(self.system._rhs_floats(t, y.tolist(), self.parameters), dtype=float)
            except (ArithmeticError, ValueError):
                pass
        return np.array(self.system._rhs(t, y, self.parameters), dtype=float)

    def initial_state(self, **values) -> np.ndarray:
        """A state vector from values by state name; states not named are 0.

        >>> from gyrolab.mechanics.models import balanced_gyroscope
        >>> balanced_gyroscope().bind(J=5e-4, J_e=3e-4).initial_state(gamma_dot=10.0)
        array([ 0.,  0.,  0.,  0.,  0., 10.])
        """
        unknown = sorted(set(values) - set(self.state_names))
        if unknown:
            raise SimulationInputError(
                f"{self.name}: unknown state(s) {', '.join(unknown)}; the state is {', '.join(self.state_names)}"
            )
        return np.array([float(values.get(n, 0.0)) for n in self.state_names])

    def outputs(self, y) -> dict:
        """Every output (energy, momenta, main-axis direction …) at states ``y`` (shape (n,) or (n, N))."""
        if self.system._outputs is None:
            return {}
        y = np.asarray(y, dtype=float)
        values = self.system._outputs(y, self.parameters)
        shape = y.shape[1:]
        return {
            k: np.broadcast_to(np.asarray(v, dtype=float), shape).copy()
            for k, v in zip(self.system.output_names, values)
        }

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
        raise KeyError(
            f"{name!r} is neither a state ({', '.join(self.model.state_names)}) nor an output "
            f"({', '.join(self.model.system.output_names)})"
        )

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
    gyrolab.mechanics.seam.ToleranceError: rtol = 0 cannot be met: it must be at least 2.2e-14 (100 machine epsilons);
    solve_ivp would silently raise it to that
    """
    r = np.asarray(rtol, dtype=float)
    if r.ndim != 0:
        raise ToleranceError(f"rtol must be one number, got {rtol!r}")
    if not math.isfinite(float(r)) or r < MIN_RTOL:
        raise ToleranceError(
            f"rtol = {float(r):g} cannot be met: it must be at least {MIN_RTOL:.2g} (100 machine epsilons); "
            "solve_ivp would silently raise it to that"
        )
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


def simulate(
    model: Model,
    y0,
    t_span,
    *,
    n_points: int = 2001,
    t_eval=None,
    method: str = "DOP853",
    rtol: float = DEFAULT_RTOL,
    atol=DEFAULT_ATOL,
    max_step: float = np.inf,
) -> Trajectory:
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
        raise SimulationInputError(
            f"{model.name}: the initial state needs {n} values ({', '.join(model.state_names)}), got shape {y0.shape}"
        )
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
    return Trajectory(
        segments[-1][0], np.concatenate(ts), np.concatenate(ys, axis=1), run.method, run.rtol, run.atol, nfev
    )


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
    """The oscillatory modes of the equations linearised at the equilibrium ``y_eq``: [(ω, eigenvector), …],
    ω > 0 ascending.

    Each conjugate pair of eigenvalues ±iω of the Jacobian gives one mode (the eigenvector of +iω).
    """
    values, vectors = np.linalg.eig(jacobian(model, y_eq))
    modes = [
        (float(v.imag), vectors[:, k]) for k, v in enumerate(values) if v.imag > 1e-9 * max(1.0, np.max(np.abs(values)))
    ]
    return sorted(modes, key=lambda m: m[0])


def equilibrium(model: Model, guess, *, rate_scale: float = 1.0, t: float = 0.0) -> np.ndarray:
    """A state where the right-hand side vanishes (scipy's hybrid root finder, then Newton steps with :func:`jacobian`).

    Raises :class:`IntegrationError` when |f| does not fall below 1e-12·``rate_scale``.
    """
    y = fsolve(lambda x: model.rhs(t, x), np.asarray(guess, dtype=float), xtol=1e-12)
    for _ in range(3):
        y = y - np.linalg.solve(jacobian(model, y, t), model.rhs(t, y))
    residual = float(np.max(np.abs(model.rhs(t, y))))
    if not residual <= 1e-12 * rate_scale:
        raise IntegrationError(f"{model.name}: no equilibrium found near {guess} (|f| = {residual:.3g})")
    return y


def modal_state(y_eq, vector, coordinates: int, amplitude: float) -> np.ndarray:
    """y_eq + a real state on the mode ``vector`` whose largest coordinate deviation is ``amplitude``."""
    real = np.real(vector * np.exp(-1j * np.angle(vector[np.argmax(np.abs(vector[:coordinates]))])))
    return np.asarray(y_eq, dtype=float) + amplitude * real / np.max(np.abs(real[:coordinates]))
