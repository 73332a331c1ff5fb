"""Rotation kinematics in the book's notation (practicum, section 2.1).

Conventions (written down once, tested in ``tests/test_rotations.py``):

* Axes are numbered 1, 2, 3 (ξ, η, ζ of the initial frame; x, y, z of the final one).
* A sequence of three rotations is written as the book writes it: the axis of the
  first rotation is an axis of the initial frame S, the second is an axis of the
  first intermediate frame T, the third an axis of the second intermediate frame K;
  the final frame is P.  ``RotationSequence((1, 2, 1))`` is the Euler sequence of
  the practicum (ψ about 1_S, ϑ about 2_T, φ about 1_K).
* ``A^{SP}`` has the axes of S as rows and the axes of P as columns:
  ``a_ij = cos(i_S, j_P)`` and ``R_S = A^{SP} R_P``.  Composition (2.9):
  ``A^{SP} = A^{ST} A^{TK} A^{KP}``.
* A positive angle turns the frame counter-clockwise when seen from the tip of the
  rotation axis (right-hand rule).
* ``sympy.physics.mechanics``: ``P.dcm(S)`` is the transpose of ``A^{SP}``.

Examples
--------
>>> import sympy as sp
>>> a = sp.Symbol("alpha")
>>> elementary_dcm(1, a)
Matrix([
[1,          0,           0],
[0, cos(alpha), -sin(alpha)],
[0, sin(alpha),  cos(alpha)]])
>>> RotationSequence((1, 1, 2))
Traceback (most recent call last):
...
ValueError: rotations 1 and 2 are both about axis 1: consecutive rotations must be about different axes (got sequence
1-1-2)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property, lru_cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import ring

__all__ = [
    "FRAME_NAMES",
    "elementary_dcm",
    "RotationSequence",
    "EULER",
    "KRYLOV",
    "GIMBAL",
    "parse_axis",
    "is_orthogonal",
    "trig_zero",
    "matrix_trig_zero",
    "trig_zeros",
    "SphericalPicture",
    "AXIS_NAMES",
    "GIMBAL_AXIS_NAMES",
]

#: Axis names of the initial frame (ξ η ζ) and the numbers they stand for.
AXES = {"ξ": 1, "η": 2, "ζ": 3, "xi": 1, "eta": 2, "zeta": 3, "x": 1, "y": 2, "z": 3, "1": 1, "2": 2, "3": 3}
#: Frames of a three-rotation chain in the book's letters.
FRAME_NAMES = ("S", "T", "K", "P")


def parse_axis(axis) -> int:
    """Axis number 1–3 from a number or a name (``"ξ"``, ``"eta"``, ``"z"``, ``"ζ1"`` …).

    A trailing frame index (``ζ1`` = ζ of the first intermediate frame) is accepted and ignored here;
    :class:`RotationSequence.from_names` checks it.

    >>> parse_axis("η"), parse_axis(3), parse_axis("zeta2")
    (2, 3, 3)
    """
    if isinstance(axis, bool):
        raise TypeError(f"axis must be 1, 2, 3 or a name, got {axis!r}")
    if isinstance(axis, int):
        if axis in (1, 2, 3):
            return axis
        raise ValueError(f"axis number must be 1, 2 or 3, got {axis}")
    if not isinstance(axis, str):
        raise TypeError(f"axis must be 1, 2, 3 or a name, got {type(axis).__name__} {axis!r}")
    name = axis.strip().rstrip("0123456789₀₁₂") if len(axis.strip()) > 1 else axis.strip()
    if name in AXES:
        return AXES[name]
    raise ValueError(f"unknown axis {axis!r}; allowed: 1, 2, 3 or ξ, η, ζ (xi, eta, zeta; x, y, z)")


def elementary_dcm(axis: int, angle) -> sp.Matrix:
    """``A^{F,F'}`` of one rotation by ``angle`` about ``axis`` (columns: the new axes in the old frame)."""
    axis = parse_axis(axis)
    c, s = sp.cos(angle), sp.sin(angle)
    if axis == 1:
        return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 2:
        return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _trig_ring(exprs):
    """Map expressions in sines and cosines to elements of one polynomial ring over QQ.

    Each sin θ, cos θ becomes a generator s, c; every other atom (symbols, derivatives) a generator too.
    Returns the ring elements, the relations s² + c² − 1 (a Gröbner basis under lex order with the
    s's first: their leading monomials s² are pairwise coprime), or ``None`` when an expression is not
    polynomial in those generators.
    """
    exprs = [sp.expand(sp.expand_trig(sp.sympify(e))) for e in exprs]
    args = sorted({f.args[0] for e in exprs for f in e.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    s_vars = sp.symbols(f"_s0:{len(args)}")
    c_vars = sp.symbols(f"_c0:{len(args)}")
    mapping = {}
    for a, s_, c_ in zip(args, s_vars, c_vars):
        mapping[sp.sin(a)] = s_
        mapping[sp.cos(a)] = c_
    exprs = [e.xreplace(mapping) for e in exprs]
    # every other atom becomes a generator too: symbols, angle functions α(t) and their derivatives
    others = set()
    for e in exprs:
        others |= e.free_symbols | e.atoms(sp.Derivative) | e.atoms(sp.core.function.AppliedUndef)
    others -= {*s_vars, *c_vars}
    gens = [*s_vars, *c_vars, *sorted(others, key=sp.default_sort_key)]
    if not gens:
        return [sp.nsimplify(e) for e in exprs], None, []
    R, *g = ring(gens, QQ, order="lex")
    try:
        elements = [R(e) for e in exprs]
    except Exception:  # not a polynomial in these generators (e.g. a division by an angle's sine)
        return None, None, []
    relations = [g[i] ** 2 + g[len(args) + i] ** 2 - 1 for i in range(len(args))]
    return elements, R, relations


def _ring_is_zero(p, relations) -> bool:
    if not relations:
        return p == 0
    return p.rem(relations) == 0


def trig_zero(expr) -> bool:
    """Exact test that a polynomial in sines and cosines of some angles is identically zero.

    Each sin θ, cos θ becomes a variable s, c of a polynomial ring; the polynomial is reduced modulo
    s² + c² − 1 for every angle (a Gröbner basis), and the remainder must vanish. Much faster than
    ``simplify`` and never wrong for such expressions; anything else falls back to ``simplify``.

    >>> a = sp.Symbol("a")
    >>> trig_zero(sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1), trig_zero(sp.sin(a) - sp.cos(a))
    (True, False)
    """
    return matrix_trig_zero(sp.Matrix([expr]))


def trig_zeros(matrix) -> list[bool]:
    """For every element of a matrix (row by row), whether it is identically zero (one ring for all)."""
    elements = list(sp.Matrix(matrix))
    ring_elements, R, relations = _trig_ring(elements)
    if ring_elements is None:
        return [sp.simplify(e) == 0 for e in elements]
    if R is None:
        return [e == 0 for e in ring_elements]
    return [_ring_is_zero(p, relations) for p in ring_elements]


def matrix_trig_zero(matrix) -> bool:
    """:func:`trig_zero` for every element of a matrix."""
    return all(trig_zeros(matrix))


def is_orthogonal(A: sp.Matrix) -> bool:
    """(2.6)–(2.8): A·Aᵀ = E and det A = +1, checked exactly.

    The products are formed in a polynomial ring (fast), not by expanding sympy expressions.
    """
    ring_elements, R, relations = _trig_ring(list(A))
    if ring_elements is None or R is None:
        return sp.simplify(A * A.T - sp.eye(3)).is_zero_matrix and sp.simplify(A.det() - 1) == 0
    a = [ring_elements[3 * i : 3 * i + 3] for i in range(3)]
    one = R(1)
    for i in range(3):
        for j in range(3):
            gram = sum((a[i][k] * a[j][k] for k in range(3)), R(0)) - (one if i == j else R(0))
            if not _ring_is_zero(gram, relations):
                return False
    det = (
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    )
    return _ring_is_zero(det - one, relations)


def _in_plane(n: int) -> tuple[int, int]:
    """The two axes perpendicular to axis n, ordered so that (n, p, q) is right-handed."""
    return {1: (2, 3), 2: (3, 1), 3: (1, 2)}[n]


@dataclass(frozen=True)
class RotationSequence:
    """Three successive rotations about ``axes`` (first about an axis of S, second of T, third of K).

    Parameters
    ----------
    axes : tuple of three axis numbers or names
    angles : tuple of three sympy symbols (or expressions); α, β, γ by default.

    Raises
    ------
    ValueError
        If two consecutive rotations are about the same axis, or an axis is unknown.
    """

    axes: tuple
    angles: tuple = field(default=None)

    def __post_init__(self):
        if not isinstance(self.axes, (tuple, list)) or len(self.axes) != 3:
            raise ValueError(f"a sequence needs exactly three rotation axes, got {self.axes!r}")
        axes = tuple(parse_axis(a) for a in self.axes)
        for k in range(2):
            if axes[k] == axes[k + 1]:
                raise ValueError(
                    f"rotations {k + 1} and {k + 2} are both about axis {axes[k]}: consecutive rotations "
                    f"must be about different axes (got sequence {'-'.join(map(str, axes))})"
                )
        object.__setattr__(self, "axes", axes)
        angles = self.angles if self.angles is not None else sp.symbols("alpha beta gamma")
        if len(angles) != 3:
            raise ValueError(f"a sequence needs three angles, got {angles!r}")
        object.__setattr__(self, "angles", tuple(angles))

    @classmethod
    def from_names(cls, first: str, second: str, third: str, angles=None) -> "RotationSequence":
        """From the book's names: ``from_names("ξ", "ζ1", "η2")`` — the subscript names the frame.

        Raises
        ------
        ValueError
            If a rotation is named about an axis of the wrong frame (``"ζ2"`` as the second rotation).
        """
        for k, name in enumerate((first, second, third)):
            digits = "".join(ch for ch in str(name) if ch.isdigit())
            if digits and int(digits) != k:
                raise ValueError(
                    f"rotation {k + 1} is about an axis of frame {FRAME_NAMES[k]} "
                    f"({'no subscript' if k == 0 else 'subscript ' + str(k)}), got {name!r}"
                )
        return cls((first, second, third), angles)

    @property
    def label(self) -> str:
        return "-".join(map(str, self.axes))

    def frame_dcms(self) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
        """``A^{ST}``, ``A^{TK}``, ``A^{KP}``."""
        return tuple(elementary_dcm(a, q) for a, q in zip(self.axes, self.angles))

    @cached_property
    def dcm(self) -> sp.Matrix:
        """``A^{SP}`` by the matrix method (2.9)."""
        a, b, c = self.frame_dcms()
        return (a * b * c).applyfunc(sp.expand)

    def dcm_between(self, i: int, j: int) -> sp.Matrix:
        """``A^{F_i F_j}`` for frames numbered 0 (S) … 3 (P), ``i < j``."""
        if not 0 <= i <= j <= 3:
            raise ValueError(f"frames are numbered 0 (S) to 3 (P) with i ≤ j, got {i}, {j}")
        return _dcm_between(self.axes, self.angles, i, j).as_mutable()

    @cached_property
    def dcm_spherical(self) -> sp.Matrix:
        """``A^{SP}`` by the spherical law of cosines (2.10), element by element (see :class:`SphericalPicture`)."""
        picture = SphericalPicture(self)
        return sp.Matrix(3, 3, lambda i, j: sp.expand(picture.cosine((0, i + 1), (3, j + 1))))

    def angular_velocity(self, frame: int = 3, t=None, of: int = 3) -> sp.Matrix:
        """Projections on the axes of frame ``frame`` (0 = S … 3 = P) of the angular velocity of frame ``of``
        (3 = P by default; 1 = T, 2 = K for an intermediate frame, e.g. a gimbal) relative to S.

        ω = α̇·n₁ + β̇·n₂ + γ̇·n₃ where n_k is the k-th rotation axis; each term is known in its own
        frame and carried to ``frame`` by the direction cosine matrices.  The angles become functions
        of time ``t`` (a sympy symbol, ``t`` by default).
        """
        if frame not in (0, 1, 2, 3):
            raise ValueError(f"frame must be 0 (S), 1 (T), 2 (K) or 3 (P), got {frame!r}")
        if of not in (1, 2, 3):
            raise ValueError(f"the moving frame must be 1 (T), 2 (K) or 3 (P), got {of!r}")
        t = t if t is not None else sp.Symbol("t")
        return _angular_velocity(self.axes, self.angles, frame, t, of).as_mutable()


# Derivations shared by every caller of a sequence: computed once per (axes, angles, …) and handed out as
# mutable copies, so a caller that edits its matrix cannot change anyone else's.
@lru_cache(maxsize=4096)  # bounded: pictures pass numeric angles, a new key per redraw
def _dcm_between(axes: tuple, angles: tuple, i: int, j: int) -> sp.ImmutableMatrix:
    m = sp.eye(3)
    for axis, angle in zip(axes[i:j], angles[i:j]):
        m = m * elementary_dcm(axis, angle)
    return sp.ImmutableMatrix(m)


@lru_cache(maxsize=1024)
def _angular_velocity(axes: tuple, angles: tuple, frame: int, t, of: int) -> sp.ImmutableMatrix:
    q = tuple(sp.Function(str(a))(t) for a in angles)
    omega = sp.zeros(3, 1)
    for k, (axis, angle) in enumerate(zip(axes[:of], q[:of])):
        # n_k is axis `axis` of frame k+1 (and of frame k); carry it directly to `frame`
        e = sp.zeros(3, 1)
        e[axis - 1] = sp.diff(angle, t)
        home = k + 1
        carried = _dcm_between(axes, q, frame, home) * e if frame <= home else _dcm_between(axes, q, home, frame).T * e
        omega += carried
    return sp.ImmutableMatrix(omega.applyfunc(sp.expand))


class SphericalPicture:
    """The picture of a rotation sequence on the unit sphere, and the book's procedure for a cosine.

    Every axis of every frame is a point on the sphere.  Rotation k turns the frame about its axis
    n_k, so the axes perpendicular to n_k of the frames before and after lie on one great circle
    (the rotation plane), at *longitudes* 0, π/2 (old axes) and θ_k, θ_k + π/2 (new axes).

    ``cosine(P, Q)`` follows section 2.3.1: if both points lie on one rotation plane the arc between
    them is read off directly; otherwise a spherical triangle P–X–Q is sought whose sides P–X and
    X–Q lie on rotation planes, and the law of cosines (2.10) gives
    ``cos PQ = cos b cos c + sin b sin c cos A``, where the dihedral angle A at X is the angle between
    the two planes, i.e. between their poles, itself found the same way (π/2 for consecutive
    rotations, a function of the second angle for the first and third).  Signed arcs make the
    formula hold in every quadrant.  No direction cosine matrix is multiplied.
    """

    def __init__(self, sequence: RotationSequence, names=None):
        self.sequence = sequence
        self.names = names or AXIS_NAMES
        # points: frozenset of (frame, axis) labels that are the same direction
        self._label_to_point: dict = {}
        for frame in range(4):
            for axis in (1, 2, 3):
                self._label_to_point[(frame, axis)] = {(frame, axis)}
        for k, axis in enumerate(sequence.axes):  # rotation k+1 keeps its axis: (k, axis) == (k+1, axis)
            self._merge((k, axis), (k + 1, axis))
        # circles: pole point, longitudes of the points on it
        self.circles = []
        for k, (axis, angle) in enumerate(zip(sequence.axes, sequence.angles)):
            p, q = _in_plane(axis)
            longitudes = {
                self.point((k, p)): sp.Integer(0),
                self.point((k, q)): sp.pi / 2,
                self.point((k + 1, p)): angle,
                self.point((k + 1, q)): angle + sp.pi / 2,
            }
            self.circles.append((self.point((k, axis)), longitudes))

    def _merge(self, a, b):
        merged = self._label_to_point[a] | self._label_to_point[b]
        for label in merged:
            self._label_to_point[label] = merged

    def point(self, label) -> frozenset:
        return frozenset(self._label_to_point[label])

    def _same_frame(self, p, q) -> bool:
        frames_p = {f for f, _ in p}
        return any((f, a) in q for f in frames_p for a in (1, 2, 3))

    def name(self, point) -> str:
        """The book's name of an axis point: the name in the earliest frame that has it (ξ, η₁, z …)."""
        frame, axis = min(point)
        return self.names[frame][axis - 1]

    def cosine(self, a, b) -> sp.Expr:
        """cos of the arc between two axes, each given as ``(frame, axis)`` or a point."""
        return self.explain(a, b)["cos"]

    @lru_cache(maxsize=None)
    def explain(self, a, b, depth: int = 2) -> dict:
        """How the cosine between two axes is found: ``kind`` is ``same``, ``frame`` (two axes of one frame),
        ``plane`` (both on one rotation plane) or ``triangle`` (law of cosines with vertex ``x``, sides ``b``,
        ``c`` and dihedral angle ``A`` given by its cosine ``cos_A``)."""
        p = a if isinstance(a, frozenset) else self.point(a)
        q = b if isinstance(b, frozenset) else self.point(b)
        if p == q:
            return {"kind": "same", "cos": sp.Integer(1), "p": p, "q": q}
        if self._same_frame(p, q):
            return {"kind": "frame", "cos": sp.Integer(0), "p": p, "q": q}
        for k, (_, lon) in enumerate(self.circles):  # both on one rotation plane: the arc is read off
            if p in lon and q in lon:
                arc = lon[q] - lon[p]
                return {"kind": "plane", "cos": sp.cos(arc), "arc": arc, "plane": k + 1, "p": p, "q": q}
        if depth > 0:
            for k, (pole_k, lon_k) in enumerate(self.circles):
                if p not in lon_k:
                    continue
                for m, (pole_m, lon_m) in enumerate(self.circles):
                    if m == k or q not in lon_m:
                        continue
                    for x in set(lon_k) & set(lon_m):  # third vertex on both planes
                        b_side, c_side = lon_k[p] - lon_k[x], lon_m[q] - lon_m[x]
                        cos_A = self.explain(pole_k, pole_m, depth - 1)["cos"]
                        value = sp.cos(b_side) * sp.cos(c_side) + sp.sin(b_side) * sp.sin(c_side) * cos_A
                        return {
                            "kind": "triangle",
                            "cos": value,
                            "p": p,
                            "q": q,
                            "x": x,
                            "b": b_side,
                            "c": c_side,
                            "cos_A": cos_A,
                            "planes": (k + 1, m + 1),
                        }
        raise LookupError(f"no spherical triangle found for {self.name(p)} and {self.name(q)}")


#: Axis names of the gimbal chain of task 2.5: base x_c y_c z_c, outer gimbal x₂y₂z₂, inner gimbal x₁y₁z₁, rotor xyz.
GIMBAL_AXIS_NAMES = (("x_c", "y_c", "z_c"), ("x_2", "y_2", "z_2"), ("x_1", "y_1", "z_1"), ("x", "y", "z"))
#: Axis names per frame: S = ξηζ, T = ξ₁η₁ζ₁, K = ξ₂η₂ζ₂, P = xyz.
AXIS_NAMES = (
    ("\\xi", "\\eta", "\\zeta"),
    ("\\xi_1", "\\eta_1", "\\zeta_1"),
    ("\\xi_2", "\\eta_2", "\\zeta_2"),
    ("x", "y", "z"),
)


#: The practicum's Euler sequence (figure 2.2, matrix (2.19)): ψ about 1_S, ϑ about 2_T, φ about 1_K.
EULER = RotationSequence((1, 2, 1), sp.symbols("psi vartheta varphi"))
#: The practicum's Krylov sequence (figure 2.3, matrix (2.20)): ψ about 1_S, ϑ about 2_T, φ about 3_K.
KRYLOV = RotationSequence((1, 2, 3), sp.symbols("psi vartheta varphi"))

#: Task 2.5: the gimbal gyroscope. Outer gimbal (x₂y₂z₂) turns by α about the outer axis, inner gimbal
#: (x₁y₁z₁) by β about the inner axis, rotor (xyz) by γ about the main axis. Figure 2.5 is not in the
#: seed's text; the axes follow the notation of (4.4): J_2X is the outer gimbal's moment about the outer
#: axis X, J_1Y the inner gimbal's about the inner axis Y, J_1Z about the main axis Z — so the chain is
#: X of the base, Y of the outer gimbal, Z of the inner gimbal.
GIMBAL = RotationSequence((1, 2, 3), sp.symbols("alpha beta gamma"))
