"""Dynamic quantities of rigid bodies carried by a chain of frames (practicum, sections 1.1 and 3.1).

A :class:`BodySystem` is a :class:`~gyrolab.mechanics.rotations.RotationSequence` (the frame chain
S → T → K → P, numbered 0 … 3) with rigid bodies attached to its moving frames 1 … 3: a
rotor on P, the gimbals of a gimbal gyroscope on T and K.  Each :class:`RigidBody` has its central
principal moments of inertia about the axes of its frame, a mass, and the offset ``l`` of
its centre of mass from the pole O along one axis of its frame.  The pole (suspension
point) is fixed unless a pole velocity / acceleration is given.

Every quantity is a column of projections on any frame of the chain:

* ω — the body's angular velocity, taken from :meth:`RotationSequence.angular_velocity`;
* Q = m (v_O + ω × ρ_C) — momentum (1.1)–(1.2);
* K_O = m ρ_C × v_O + I_O ω — angular momentum about the pole (1.4), I_O by the parallel-axis theorem;
* T = ½ (v_O·Q + ω·K_O) — kinetic energy (1.10); T* = ½ ω·K_O^ω (3.17);
* Π = −m g·ρ_C — potential energy in gravity (3.18); Π* = m (w_O − g)·ρ_C.

Which axis of the initial frame is vertical is a parameter (table 2.1 lets it be ξ, η or ζ).

Examples
--------
>>> import sympy as sp
>>> from gyrolab.mechanics.rotations import EULER
>>> J_e, J = sp.symbols("J_e J", positive=True)
>>> top = BodySystem(EULER, [symmetric_body("ротор", 3, 1, J_e, J)])
>>> print(dotted(top.kinetic_energy()))
J*(\\dot{\\psi}*cos(vartheta) + \\dot{\\varphi})**2/2 + J_e*\\dot{\\psi}**2*sin(vartheta)**2/2 +
J_e*\\dot{\\vartheta}**2/2
>>> BodySystem(EULER, [RigidBody("тіло", 4, (J_e, J_e, J))])
Traceback (most recent call last):
...
gyrolab.mechanics.bodies.FrameChainError: body 'тіло' is attached to frame 4, but the chain S→T→K→P (1-2-1) has moving
frames 1 (T), 2 (K), 3 (P)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from gyrolab.mechanics.rotations import FRAME_NAMES, RotationSequence, parse_axis

__all__ = [
    "FrameChainError",
    "RigidBody",
    "BodySystem",
    "symmetric_body",
    "carry",
    "tidy",
    "collect_by_first_atom",
    "dotted",
    "cross",
]

#: Units the practicum's methodical notes (3.3) expect of each kind of quantity.
DYNAMIC_UNITS = {"momentum": "N*s", "angular_momentum": "N*m*s", "energy": "J", "moment": "N*m"}


class FrameChainError(ValueError):
    """A body is attached to a frame that the chain does not have."""


def parse_frame(frame, *, moving: bool = False) -> int:
    """Frame number 0 (S) … 3 (P) from a number or the book's letter.

    >>> parse_frame("K"), parse_frame(3)
    (2, 3)
    """
    if isinstance(frame, str) and frame.strip() in FRAME_NAMES:
        frame = FRAME_NAMES.index(frame.strip())
    allowed = (1, 2, 3) if moving else (0, 1, 2, 3)
    if isinstance(frame, bool) or frame not in allowed:
        listed = ", ".join(f"{k} ({FRAME_NAMES[k]})" for k in allowed)
        raise ValueError(f"frame must be one of {listed}, got {frame!r}")
    return frame


def cross(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    """a × b of two 3×1 columns given on the same right-handed axes."""
    return sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def time_angles(chain: RotationSequence, t) -> tuple:
    """The chain's angles as functions of time, the same objects :meth:`RotationSequence.angular_velocity` uses."""
    return tuple(sp.Function(str(a))(t) for a in chain.angles)


def carry(chain_t: RotationSequence, vector: sp.Matrix, source: int, target: int) -> sp.Matrix:
    """Projections of a vector on frame ``target`` from its projections on frame ``source`` (R_i = A^{ij} R_j)."""
    if target <= source:
        return chain_t.dcm_between(target, source) * vector
    return chain_t.dcm_between(source, target).T * vector


# --- compact forms -------------------------------------------------------------------------------
def _trig_reduced(expr, drop, keep):
    """Replace drop(x)**n (n ≥ 2) by (1 − keep(x)²)·drop(x)**(n−2) until no such power is left."""
    expr = sp.expand(expr)
    while True:
        powers = [p for p in expr.atoms(sp.Pow) if isinstance(p.base, drop) and p.exp.is_Integer and p.exp >= 2]
        if not powers:
            return expr
        expr = sp.expand(
            expr.xreplace({p: (1 - keep(p.base.args[0]) ** 2) * drop(p.base.args[0]) ** (p.exp - 2) for p in powers})
        )


def collect_by_first_atom(expr, atoms, func):
    """``sympy.collect(expr, atoms, func)`` for an expanded sum of products, without its pattern matching.

    Each term is filed under the first of ``atoms`` (in the given order) that it contains as a factor, at the
    power it has; the remaining factors go to the coefficient, and ``func`` is applied to each coefficient sum.
    This is what ``collect`` does with such input (tests compare the two), about five times faster.

    >>> x, y, a, b = sp.symbols("x y a b")
    >>> collect_by_first_atom(a * x + b * x + a * x**2 * y + b, [x, y], sp.factor_terms)
    a*x**2*y + b + x*(a + b)
    """
    groups = {}
    for term in sp.Add.make_args(expr):
        factors = sp.Mul.make_args(term)
        key, rest = sp.S.One, term
        for atom in atoms:
            hit = next((i for i, f in enumerate(factors) if f == atom or (f.is_Pow and f.base == atom)), None)
            if hit is not None:
                key, rest = factors[hit], sp.Mul(*(factors[:hit] + factors[hit + 1 :]))
                break
        groups.setdefault(key, []).append(rest)
    return sp.Add(*[key * func(sp.Add(*rests)) for key, rests in groups.items()])


def _tidy_coefficient(expr):
    """The shorter of the two normal forms modulo sin² + cos² = 1 (no sin² / no cos²), collected in the trig atoms."""
    forms = [_trig_reduced(expr, drop, keep) for drop, keep in ((sp.sin, sp.cos), (sp.cos, sp.sin))]
    if forms[1] == forms[0]:  # no sin² or cos² to trade (most coefficients): one normal form, collected once
        forms.pop()
    candidates = []
    for reduced in forms:
        atoms = sorted(reduced.atoms(sp.sin, sp.cos), key=sp.default_sort_key)
        candidates.append(collect_by_first_atom(reduced, atoms, sp.factor_terms) if atoms else sp.factor_terms(reduced))
    return min(
        candidates, key=sp.count_ops
    )  # min keeps the first (cos-form) on a tie, as the book writes A = J1 + J2 cos²β


def tidy(expr):
    """A compact, exactly equal form: a polynomial in the velocities and accelerations, each coefficient reduced.

    Targeted instead of ``simplify``: expand, collect by the derivative monomials, and reduce each coefficient
    modulo sin² + cos² = 1 (see :func:`_tidy_coefficient`).  Matrices are tidied element by element.

    >>> b = sp.Symbol("b")
    >>> tidy(sp.Symbol("J") * (sp.sin(b) ** 2 + sp.cos(b) ** 2) + sp.Symbol("A") * sp.sin(b) ** 2)
    A*sin(b)**2 + J
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(tidy)
    expr = sp.expand(expr)
    gens = sorted(expr.atoms(sp.Derivative), key=sp.default_sort_key)
    if not gens:
        return _tidy_coefficient(expr)
    return sp.Add(*[_tidy_coefficient(coeff) * monomial for monomial, coeff in _by_monomial(expr, gens).items()])


def _by_monomial(expr, gens) -> dict:
    """An expanded sum as {monomial in ``gens``: its coefficient} (what ``Poly(expr, *gens)`` gives, without
    building a polynomial domain over the coefficients' functions).

    Raises
    ------
    ValueError
        If a generator occurs other than as a factor with a positive integer power (e.g. inside sin).
    """
    gen_set = set(gens)
    groups: dict = {}
    for term in sp.Add.make_args(expr):
        monomial, rest = [], []
        for factor in sp.Mul.make_args(term):
            base, exp = factor.as_base_exp()
            if base in gen_set and exp.is_Integer and exp > 0:
                monomial.append(factor)
            elif factor.has(*gens):
                raise ValueError(f"{factor} is not a polynomial factor in {', '.join(map(str, gens))}")
            else:
                rest.append(factor)
        groups.setdefault(sp.Mul(*monomial), []).append(sp.Mul(*rest))
    return {monomial: sp.Add(*rests) for monomial, rests in groups.items()}


def dotted(expr):
    r"""For display: q(t) → q, dq/dt → \dot q, d²q/dt² → \ddot q (matrices element by element)."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(dotted)
    expr = sp.sympify(expr)
    marks = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}
    derivs = {}
    for d in expr.atoms(sp.Derivative):
        order = sum(n for _, n in d.variable_count)
        name = sp.latex(sp.Symbol(d.expr.func.__name__))
        mark = marks.get(order, marks[1])
        derivs[d] = sp.Symbol(mark + "{" + name + "}")
    expr = expr.xreplace(derivs)
    return expr.xreplace({f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef)})


# --- bodies ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RigidBody:
    """A rigid body attached to frame ``frame`` (1 = T, 2 = K, 3 = P) of a chain.

    Parameters
    ----------
    name : str
    frame : int or str
        The frame the body moves with.
    inertia : three sympy expressions
        Central principal moments of inertia about axes 1, 2, 3 of that frame.
    mass : sympy expression, optional
        Needed only when the centre of mass is offset (or the pole moves).
    offset : sympy expression, optional
        ``l``: the centre of mass lies at ``l`` along axis ``offset_axis`` of the frame from the pole O.
    offset_axis : int or axis name
    """

    name: str
    frame: int
    inertia: tuple
    mass: object = 0
    offset: object = 0
    offset_axis: int = 3

    def __post_init__(self):
        if len(self.inertia) != 3:
            raise ValueError(f"body {self.name!r}: give three principal moments of inertia, got {self.inertia!r}")
        object.__setattr__(self, "inertia", tuple(sp.sympify(j) for j in self.inertia))
        object.__setattr__(self, "mass", sp.sympify(self.mass))
        object.__setattr__(self, "offset", sp.sympify(self.offset))
        object.__setattr__(self, "offset_axis", parse_axis(self.offset_axis))
        if self.offset != 0 and self.mass == 0:
            raise ValueError(f"body {self.name!r}: an offset centre of mass needs a mass")

    @property
    def center_of_mass(self) -> sp.Matrix:
        """ρ_C on the axes of the body's own frame."""
        r = sp.zeros(3, 1)
        r[self.offset_axis - 1] = self.offset
        return r

    @property
    def inertia_about_pole(self) -> sp.Matrix:
        """I_O = I_C + m (ρ_C² E − ρ_C ρ_Cᵀ): the central moments plus m l² on the two axes across the offset."""
        r = self.center_of_mass
        return sp.diag(*self.inertia) + self.mass * ((r.T * r)[0] * sp.eye(3) - r * r.T)

    def units(self) -> dict:
        """Units of the body's parameters (only the symbols that occur)."""
        out = {}
        for expr, unit in [*((j, "kg*m^2") for j in self.inertia), (self.mass, "kg"), (self.offset, "m")]:
            if isinstance(expr, sp.Symbol):
                out[expr] = unit
        return out


def symmetric_body(name: str, frame, axis, J_e, J, mass=0, offset=0) -> RigidBody:
    """A dynamically symmetric body: axial moment ``J`` about its figure axis ``axis``, equatorial ``J_e``.

    The centre of mass, if offset, lies on the figure axis (tasks 3.2, 3.5).

    >>> symmetric_body("ротор", 3, "x", "J_e", "J").inertia
    (J, J_e, J_e)
    """
    axis = parse_axis(axis)
    inertia = [sp.sympify(J_e)] * 3
    inertia[axis - 1] = sp.sympify(J)
    return RigidBody(name, frame, tuple(inertia), mass, offset, axis)


class BodySystem:
    """Rigid bodies on the moving frames of one chain, with a pole O common to all of them.

    Parameters
    ----------
    chain : RotationSequence
    bodies : list of RigidBody
    vertical : axis of the initial frame S (1–3 or ξ, η, ζ), optional
        The vertical; ``None`` means no gravity (a balanced system, Π = 0).
    up : bool
        Whether the vertical axis points up (gravity along −vertical) or down.
    g : sympy expression
    t : sympy symbol of time
    pole_velocity, pole_acceleration : 3×1 columns on S, optional
        The pole's absolute velocity v_O and acceleration w_O (zero: a fixed suspension point).

    Raises
    ------
    FrameChainError
        A body attached to a frame the chain does not have.
    """

    def __init__(
        self,
        chain: RotationSequence,
        bodies,
        *,
        vertical=None,
        up: bool = True,
        g=None,
        t=None,
        pole_velocity=None,
        pole_acceleration=None,
    ):
        self.chain = chain
        self.bodies = tuple(bodies)
        self.t = t if t is not None else sp.Symbol("t")
        self.g = g if g is not None else sp.Symbol("g", positive=True)
        self.vertical = parse_axis(vertical) if vertical is not None else None
        self.up = up
        zero = sp.zeros(3, 1)
        self.pole_velocity = sp.Matrix(pole_velocity) if pole_velocity is not None else zero
        self.pole_acceleration = sp.Matrix(pole_acceleration) if pole_acceleration is not None else zero
        self._pieces_memo: dict = {}  # body name → its ω, ρ_C, v_O, I_O (see _pieces)
        names = [b.name for b in self.bodies]
        if len(set(names)) != len(names):
            raise ValueError(f"body names must be distinct, got {names}")
        for b in self.bodies:
            if isinstance(b.frame, bool) or b.frame not in (1, 2, 3):
                frames = ", ".join(f"{k} ({FRAME_NAMES[k]})" for k in (1, 2, 3))
                raise FrameChainError(
                    f"body {b.name!r} is attached to frame {b.frame!r}, but the chain {'→'.join(FRAME_NAMES)} "
                    f"({chain.label}) has moving frames {frames}"
                )

    # -- the chain in time ----------------------------------------------------------------------
    @cached_property
    def coordinates(self) -> tuple:
        """The generalized coordinates: the chain's angles as functions of t."""
        return time_angles(self.chain, self.t)

    @cached_property
    def chain_t(self) -> RotationSequence:
        return RotationSequence(self.chain.axes, self.coordinates)

    def body(self, name) -> RigidBody:
        """The body called ``name`` (or the body itself)."""
        if isinstance(name, RigidBody):
            return name
        for b in self.bodies:
            if b.name == name:
                return b
        raise KeyError(f"no body {name!r}; the system has: {', '.join(b.name for b in self.bodies)}")

    def _bodies(self, body):
        return self.bodies if body is None else (self.body(body),)

    def to_frame(self, vector, source, target) -> sp.Matrix:
        """Carry projections from frame ``source`` to frame ``target``."""
        return carry(self.chain_t, vector, parse_frame(source), parse_frame(target))

    # -- kinematics --------------------------------------------------------------------------------
    def omega(self, body, frame=None) -> sp.Matrix:
        """Projections on ``frame`` (the body's own by default) of the body's angular velocity."""
        b = self.body(body)
        return self.chain.angular_velocity(parse_frame(frame if frame is not None else b.frame), self.t, of=b.frame)

    def frame_omega(self, frame) -> sp.Matrix:
        """Angular velocity of frame ``frame`` on its own axes (zero for the fixed frame S)."""
        frame = parse_frame(frame)
        return sp.zeros(3, 1) if frame == 0 else self.chain.angular_velocity(frame, self.t, of=frame)

    def center_of_mass(self, body, frame=0) -> sp.Matrix:
        """ρ_C of a body relative to the pole, on ``frame``."""
        b = self.body(body)
        return self.to_frame(b.center_of_mass, b.frame, frame)

    # -- dynamic quantities (totals when body is None) ---------------------------------------------
    def natural_frame(self, body) -> int:
        """The frame on which a body's quantities are first formed: its own frame, or the frame before it when
        the body is symmetric about the rotation that carries it (then I_O has the same diagonal there, and the
        spin angle drops out of the projections: the companion axes of a symmetric rotor)."""
        b = self.body(body)
        spin = self.chain.axes[b.frame - 1]
        p, q = (k for k in (1, 2, 3) if k != spin)
        symmetric = b.inertia[p - 1] == b.inertia[q - 1] and (b.offset == 0 or b.offset_axis == spin)
        return b.frame - 1 if symmetric else b.frame

    def _pieces(self, b):
        """ω, ρ_C, v_O and I_O of one body on its natural frame (formed once per body, handed out as copies)."""
        memo = self._pieces_memo
        if b.name not in memo:
            home = self.natural_frame(b)
            rho = self.to_frame(b.center_of_mass, b.frame, home)
            v_o = self.to_frame(self.pole_velocity, 0, home)
            memo[b.name] = (*map(sp.ImmutableMatrix, (self.omega(b, home), rho, v_o, b.inertia_about_pole)), home)
        *matrices, home = memo[b.name]
        return (*(m.as_mutable() for m in matrices), home)

    def momentum(self, body=None, frame=0) -> sp.Matrix:
        """Q = m (v_O + ω × ρ_C), on ``frame``."""
        total = sp.zeros(3, 1)
        for b in self._bodies(body):
            w, rho, v_o, _, home = self._pieces(b)
            total += self.to_frame(b.mass * (v_o + cross(w, rho)), home, frame)
        return tidy(total)

    def rotational_angular_momentum(self, body=None, frame=None) -> sp.Matrix:
        """K_O^ω = I_O ω on ``frame`` (the body's own frame by default, for one body)."""
        total = sp.zeros(3, 1)
        for b in self._bodies(body):
            w, _, _, inertia, home = self._pieces(b)
            total += self.to_frame(inertia * w, home, b.frame if frame is None else frame)
        return tidy(total)

    def angular_momentum(self, body=None, frame=None) -> sp.Matrix:
        """K_O = m ρ_C × v_O + I_O ω (1.4), on ``frame``."""
        total = sp.zeros(3, 1)
        for b in self._bodies(body):
            w, rho, v_o, inertia, home = self._pieces(b)
            total += self.to_frame(inertia * w + b.mass * cross(rho, v_o), home, b.frame if frame is None else frame)
        return tidy(total)

    def _rotational_energy(self, w, inertia):
        """½ ωᵀ I_O ω; for a diagonal I_O the book's form ½ Σ J_i ω_i² with each ω_i tidied."""
        w = tidy(w)
        if inertia.is_diagonal():
            return sum((inertia[i, i] * w[i] ** 2 for i in range(3)), sp.Integer(0)) / 2
        return tidy((w.T * inertia * w)[0] / 2)

    def kinetic_energy_star(self, body=None):
        """T* = ½ ω·K_O^ω: the kinetic energy as if the pole were fixed (Gilbert's form, 3.17)."""
        total = sp.Integer(0)
        for b in self._bodies(body):
            w, _, _, inertia, _ = self._pieces(b)
            total += self._rotational_energy(w, inertia)
        return total

    def kinetic_energy(self, body=None):
        """T = ½ (v_O·Q + ω·K_O) (1.10) = ½ m v_O² + m v_O·(ω × ρ_C) + T*; equals T* when the pole is fixed."""
        total = sp.Integer(0)
        for b in self._bodies(body):
            w, rho, v_o, inertia, _ = self._pieces(b)
            translational = b.mass * (v_o.T * v_o)[0] / 2 + b.mass * (v_o.T * cross(w, rho))[0]
            total += self._rotational_energy(w, inertia) + tidy(translational)
        return total

    def gravity(self, frame=0) -> sp.Matrix:
        """The vector g on ``frame`` (zero when no vertical is given)."""
        g = sp.zeros(3, 1)
        if self.vertical is not None:
            g[self.vertical - 1] = -self.g if self.up else self.g
        return self.to_frame(g, 0, frame)

    def potential_energy(self, body=None):
        """Π = −m g·ρ_C, measured from the level of the pole."""
        total = 0
        for b in self._bodies(body):
            total += -b.mass * (self.gravity(0).T * self.center_of_mass(b, 0))[0]
        return tidy(total)

    def potential_energy_star(self, body=None):
        """Π* = m (w_O − g)·ρ_C (3.18): gravity and the inertia force of the pole's acceleration."""
        total = 0
        for b in self._bodies(body):
            total += b.mass * ((self.pole_acceleration - self.gravity(0)).T * self.center_of_mass(b, 0))[0]
        return tidy(total)

    def units(self) -> dict:
        """Units of every parameter and coordinate (for :func:`gyrolab.mechanics.lagrange.check_dimensions`)."""
        out = {self.t: "s", self.g: "m/s^2"}
        for q in self.coordinates:
            out[q] = "rad"
        for b in self.bodies:
            out.update(b.units())
        for vec, unit, order in ((self.pole_velocity, "m/s", 1), (self.pole_acceleration, "m/s^2", 2)):
            for e in map(sp.sympify, vec):
                for d in e.atoms(sp.Derivative):  # x_O''(t) given as an acceleration: x_O itself is a length
                    n = sum(k for _, k in d.variable_count)
                    out.setdefault(d.expr, f"m*s^{n - order}")
                e = e.replace(lambda x: isinstance(x, sp.Derivative), lambda x: sp.Integer(0))
                for s in e.free_symbols - {self.t}:
                    out.setdefault(s, unit)
                for f in e.atoms(sp.core.function.AppliedUndef):
                    out.setdefault(f, unit)
        return out
