"""The derivations of chapter 1 (sections 1.1 and 1.3), each a :class:`~gyrolab.core.derivation.Derivation` whose steps
sympy checks: the momentum (1.1)–(1.2), the rotational part of the angular momentum (1.5)–(1.9), the kinetic energy
(1.10) of a rigid body, and the period of a low satellite (1.3.4).

Examples
--------
>>> derive_low_orbit_period().title
'Період низького супутника (1.3.4)'
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation
from gyrolab.course.chapter1.formulas import R, g, gamma, low_orbit_period, low_orbit_period_from_density, rho

__all__ = ["derive_low_orbit_period", "derive_momentum", "derive_inertia_matrix", "derive_kinetic_energy"]


@disk_cached
def derive_low_orbit_period():
    """1.3.4: from the balance of gravity and the centripetal force to T_c = 2π√(R/g) and T_c = √(3π/(γρ))."""
    ms, Vs, Rs, gs, ws, Ts, Ms, rhos, gams = sp.symbols("m V_c R g omega_c T_c M rho gamma", positive=True)
    d = Derivation("Період низького супутника (1.3.4)")
    balance = sp.Eq(ms * gs, ms * Vs**2 / Rs)
    d.step(r"сила тяжіння врівноважує відцентрову силу на коловій орбіті радіуса $R$", balance)
    with_T = balance.subs(Vs, ws * Rs).subs(ws, 2 * sp.pi / Ts)
    d.step(r"$V_c = \omega_c R$, $\omega_c = 2\pi/T_c$", with_T)
    T_squared = sp.cancel(with_T.rhs * Ts**2 / with_T.lhs)
    T_solution = sp.sqrt(T_squared)
    d.step(r"множимо обидві частини на $T_c^2/(mg)$ і добуваємо корінь", sp.Eq(Ts, T_solution))
    d.step(
        r"перевірка: цей $T_c$ задовольняє рівняння рівноваги",
        sp.Eq(with_T.lhs, with_T.rhs.subs(Ts, T_solution), evaluate=False),
        check=True,
    )
    d.step(
        "збігається з формулою (1.3.4), за якою gyrolab обчислює період у задачі 1.1",
        sp.Eq(T_solution, low_orbit_period.expr.subs({R: Rs, g: gs}), evaluate=False),
        check=True,
    )
    via_density = sp.simplify(T_solution.subs(gs, gams * Ms / Rs**2).subs(Ms, rhos * sp.Rational(4, 3) * sp.pi * Rs**3))
    d.step(r"$g = \gamma M/R^2$, $M = 4\pi\rho R^3/3$, і радіус скорочується", sp.Eq(Ts, via_density))
    d.step(
        "збігається з формулою через густину, за якою gyrolab перевіряє (1.3.4)",
        sp.Eq(via_density, low_orbit_period_from_density.expr.subs({rho: rhos, gamma: gams}), evaluate=False),
        check=True,
    )
    Ls = sp.Symbol("L_c", positive=True)
    L_solution = sp.simplify(gs * (T_solution / (2 * sp.pi)) ** 2)
    d.step(
        r"маятник з тим самим періодом: з $2\pi\sqrt{L_c/g} = T_c$ маємо $L_c = g\,(T_c/2\pi)^2$, тобто $L_c = R$",
        sp.Eq(Ls, L_solution),
    )
    d.step(
        r"перевірка: маятник довжиною $L_c$ має період $T_c$",
        sp.Eq(2 * sp.pi * sp.sqrt(L_solution / gs), T_solution, evaluate=False),
        check=True,
    )
    return d


def _symbolic_points(n: int):
    masses = sp.symbols(f"m_1:{n + 1}", positive=True)
    rhos = [sp.Matrix(sp.symbols(f"x_{i} y_{i} z_{i}")) for i in range(1, n + 1)]
    v_o = sp.Matrix(sp.symbols("v_Ox v_Oy v_Oz"))
    w = sp.Matrix(sp.symbols("omega_x omega_y omega_z"))
    return masses, rhos, v_o, w


@disk_cached
def derive_momentum(n: int = 3):
    """(1.1)–(1.2): the momentum of n points of a rigid body equals m·(v_O + ω × ρ_C), checked by sympy."""
    masses, rhos, v_o, w = _symbolic_points(n)
    m = sum(masses)
    rho_c = sum((mi * r for mi, r in zip(masses, rhos)), sp.zeros(3, 1)) / m
    d = Derivation(f"Імпульс тіла з {n} точок (1.1)–(1.2)")
    q_sum = sum((mi * (v_o + w.cross(r)) for mi, r in zip(masses, rhos)), sp.zeros(3, 1))
    d.step(
        r"сума імпульсів точок; швидкість кожної $\mathbf{v}_i = \mathbf{v}_O + "
        r"\boldsymbol{\omega}\times\boldsymbol{\rho}_i$",
        sp.Eq(
            sp.Symbol(r"\mathbf{Q}"),
            sp.Symbol(r"\sum_i m_i (\mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_i)"),
        ),
    )
    d.step(
        r"та сама сума дорівнює $m(\mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_C)$, де "
        r"$\boldsymbol{\rho}_C = \sum_i m_i\boldsymbol{\rho}_i / m$ (перевірено покомпонентно)",
        sp.Eq(sp.Symbol(r"\mathbf{Q}"), sp.Symbol(r"m(\mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_C)")),
        check=sp.Eq(q_sum, m * (v_o + w.cross(rho_c))),
    )
    return d


@disk_cached
def derive_inertia_matrix():
    """(1.5)–(1.9): ρ × (ω × ρ) = (ρ²E − ρρᵀ)ω, whence the axial moments (1.6) and products of inertia (1.7)."""
    x, y, z = sp.symbols("x y z")
    rho = sp.Matrix([x, y, z])
    w = sp.Matrix(sp.symbols("omega_x omega_y omega_z"))
    inertia_density = (rho.dot(rho)) * sp.eye(3) - rho * rho.T
    d = Derivation("Обертальна частина моменту імпульсу (1.5)–(1.9)")
    d.step(
        r"подвійний векторний добуток $\boldsymbol{\rho}\times(\boldsymbol{\omega}\times\boldsymbol{\rho})$ "
        r"для одного елемента маси $dm$",
        sp.Eq(rho.cross(w.cross(rho)), inertia_density * w),
        check=True,
    )
    d.step(
        "матриця під інтегралом: на діагоналі — осьові моменти (1.6), поза нею — відцентрові моменти (1.7) "
        "зі знаком «мінус»",
        inertia_density,
    )
    d.step(
        r"матриця симетрична, отже $I_{OP} = I_{OP}^{T}$ для будь-якого тіла",
        sp.Eq(sp.Symbol("I_{OP}"), sp.Symbol("I_{OP}^{T}")),
        check=sp.Eq(inertia_density, inertia_density.T, evaluate=False),
    )
    return d


@disk_cached
def derive_kinetic_energy(n: int = 2):
    """(1.10): ½ Σ m_i v_i² = ½ (v_O·Q + ω·K_O) for a rigid body, checked by sympy for n points."""
    masses, rhos, v_o, w = _symbolic_points(n)
    vs = [v_o + w.cross(r) for r in rhos]
    T_direct = sum(mi * v.dot(v) for mi, v in zip(masses, vs)) / 2
    Q = sum((mi * v for mi, v in zip(masses, vs)), sp.zeros(3, 1))
    K = sum((mi * r.cross(v) for mi, r, v in zip(masses, rhos, vs)), sp.zeros(3, 1))
    d = Derivation(f"Кінетична енергія тіла з {n} точок (1.10)")
    d.step(
        r"означення: половина суми $m_i v_i^2$, де $\mathbf{v}_i = \mathbf{v}_O + "
        r"\boldsymbol{\omega}\times\boldsymbol{\rho}_i$",
        sp.Eq(sp.Symbol("T"), sp.Symbol(r"\frac{1}{2}\sum_i m_i \mathbf{v}_i\cdot\mathbf{v}_i")),
    )
    d.step(
        r"$\mathbf{v}_i\cdot\mathbf{v}_i = \mathbf{v}_i\cdot\mathbf{v}_O + "
        r"\mathbf{v}_i\cdot(\boldsymbol{\omega}\times\boldsymbol{\rho}_i)$, а "
        r"$\mathbf{v}_i\cdot(\boldsymbol{\omega}\times\boldsymbol{\rho}_i) = "
        r"\boldsymbol{\omega}\cdot(\boldsymbol{\rho}_i\times\mathbf{v}_i)$; підсумовуючи, дістаємо (1.10) "
        r"(перевірено в координатах)",
        sp.Eq(
            sp.Symbol("T"),
            sp.Symbol(r"\frac{1}{2}\left(\mathbf{v}_O\cdot\mathbf{Q} + \boldsymbol{\omega}\cdot\mathbf{K}_O\right)"),
        ),
        check=sp.Eq(T_direct, (v_o.dot(Q) + w.dot(K)) / 2),
    )
    return d
