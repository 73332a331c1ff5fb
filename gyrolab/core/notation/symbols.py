r"""A quantity's symbol: the one spelling of each symbol of the book, in TeX, Unicode text, HTML and as a Python name.

gyrolab names a quantity in code by an ASCII name (``omega_pr``, ``alpha_dot``, ``J_e``, ``beta^*``): sympy's symbol
names, the keys of results.  What a reader sees is the book's symbol: :class:`Symbol` holds its parts — a base
letter, a subscript, a superscript, an accent (a time derivative's dot) — and writes it in every form:

* :attr:`Symbol.latex` for MathJax (``\omega_{\text{пр}}``: a subscript that is a word is upright, as ISO 80000-2
  sets descriptive subscripts);
* :attr:`Symbol.text` in Unicode (``ωₚᵣ``, ``α̇``, ``Tₘ``; a subscript Unicode cannot set small follows its base:
  ``ωпр``);
* :attr:`Symbol.html` (``ω<sub>пр</sub>``);
* :attr:`Symbol.python`, the ASCII name it came from.

:func:`symbol` finds the symbol of a Python name: :data:`SYMBOLS` first — the table of symbols, one per quantity
across the book, where the book's symbol is not what the name spells (documented in CONTRIBUTING.md, tested
against what the pages print) — then the name read by sympy's own rules (``omega_1`` → ω₁) with our spelling of a
rate (``alpha_dot`` → α̇, ``alpha_ddot`` → α̈).  :func:`symbol_names` gives sympy's ``latex`` the book's symbols
for every free symbol of an expression.

Examples
--------
>>> s = symbol("alpha_dot")
>>> s.latex, s.text, s.html, s.python
('\\dot{\\alpha}', 'α̇', 'α̇', 'alpha_dot')
>>> symbol("omega_1").text, symbol("J_e").html, symbol("beta^*").text, symbol("T_m").latex
('ω₁', 'J<sub>e</sub>', 'β*', 'T_{m}')
>>> symbol("omega_pr").latex, symbol("omega_pr").text
('\\omega_{\\text{pr}}', 'ωₚᵣ')
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

import sympy as sp

from gyrolab.core.notation.tex import SUBSCRIPT_CHARACTERS, html_text, plain_text, subscript

__all__ = ["Symbol", "SYMBOLS", "symbol", "symbol_latex", "symbol_names"]

#: The accents a symbol may carry, by the name of their TeX command.
_ACCENTS = ("dot", "ddot", "bar", "hat", "tilde")
#: A rate named as gyrolab names it, ``alpha_dot`` (α̇), ``alpha_ddot`` (α̈), ``alpha_dot^o``.
_DOTTED = re.compile(r"(?P<base>.+?)_(?P<dots>d?dot)(?:\^(?P<mark>.+))?")
#: A subscript that is a word or an abbreviation (two or more letters), set upright in TeX.
_WORD = re.compile(r"[^\W\d_]{2,}")


@dataclass(frozen=True)
class Symbol:
    r"""A symbol of the book: base letter (TeX), subscript, superscript and accent, and the Python name it answers to.

    Parameters
    ----------
    python : str
        The ASCII name gyrolab uses in code (a sympy symbol's name, a result's key).
    base : str
        The base letter in TeX (``r"\omega"``, ``"T"``, ``"J'"``).
    sub, sup : str
        The subscript and superscript as written (TeX allowed: ``"1"``, ``"пр"``, ``r"\odot"``, ``"*"``); a subscript
        of two or more letters is a word and is set upright.
    accent : str
        ``""`` or one of ``dot``, ``ddot`` (a time derivative), ``bar``, ``hat``, ``tilde``.

    >>> Symbol("T_day", "T", sub="доби").text, Symbol("x", "x", accent="bar").latex
    ('Tдоби', '\\bar{x}')
    >>> Symbol("x", "x", accent="acute")
    Traceback (most recent call last):
    ...
    ValueError: symbol x: accent 'acute' is not one of dot, ddot, bar, hat, tilde (or '' for none)
    """

    python: str
    base: str
    sub: str = ""
    sup: str = ""
    accent: str = ""

    def __post_init__(self):
        if self.accent and self.accent not in _ACCENTS:
            raise ValueError(
                f"symbol {self.python}: accent {self.accent!r} is not one of {', '.join(_ACCENTS)} (or '' for none)"
            )
        if not self.base:
            raise ValueError(f"symbol {self.python}: the base letter is empty")

    @property
    def latex(self) -> str:
        """The symbol in TeX, for MathJax."""
        tex = rf"\{self.accent}{{{self.base}}}" if self.accent else self.base
        if self.sub:
            sub = rf"\text{{{self.sub}}}" if _WORD.fullmatch(self.sub) else self.sub
            tex += f"_{{{sub}}}"
        if self.sup:
            tex += f"^{{{self.sup}}}"
        return tex

    @property
    def text(self) -> str:
        """The symbol in Unicode text: a subscript in Unicode's subscript letters where it has them all (ωₚᵣ), else
        in plain letters after the base (Tdoby); never dropped."""
        tex = rf"\{self.accent}{{{self.base}}}" if self.accent else self.base
        text = plain_text(f"${tex}$")
        if self.sub:
            sub = plain_text(f"${self.sub}$")
            text += subscript(sub) if all(c in SUBSCRIPT_CHARACTERS for c in sub) else sub
        if self.sup:
            text += plain_text(f"${{}}^{{{self.sup}}}$")
        return text

    @property
    def html(self) -> str:
        """The symbol in HTML (escaped; scripts as ``<sub>``/``<sup>``)."""
        return html_text(f"${self._plain_tex}$")

    @property
    def _plain_tex(self) -> str:
        """TeX the text converter reads: a word subscript in braces,
        not ``\\text`` (the converter sets it as letters)."""
        tex = rf"\{self.accent}{{{self.base}}}" if self.accent else self.base
        return tex + (f"_{{{self.sub}}}" if self.sub else "") + (f"^{{{self.sup}}}" if self.sup else "")


#: The book's symbol of every quantity whose Python name does not spell it by sympy's rules: one symbol per
#: quantity across the book (CONTRIBUTING.md, «The table of symbols»).
#:
#: The practicum's own symbols are kept, with its Latin subscripts (set upright, as words): ω_pr, T_pr, g_pl, R_pl,
#: ω_pl, ρ_pl, ω_Sh, M_gyr, m_bc, r_in; ϑ for the nutation angle, ε for the obliquity, ⟨β⟩ and ⟨α⟩ for the mean
#: errors (4.18), (4.22).  For a quantity the practicum does not name, a symbol a Ukrainian reader reads with the
#: words beside it: a Ukrainian subscript (T_доби, T_нут, T_вузл, ω_др), the book's own letters (J and Jₑ for the
#: Earth's moments of inertia, as for any rotor), the astronomical signs (T☉, T☾, n☉, n☾), a prime for the same
#: quantity found another way or after a change (T′_нут; g′_pl, R′_pl … on the Moon, where a "how does it change"
#: task moves an instrument from the Earth).  Two names of one quantity (``T_rot`` and ``T_day``, ``delta`` and
#: ``delta_coulomb``) get one symbol.
SYMBOLS: dict[str, Symbol] = {
    s.python: s
    for s in (
        Symbol("omega_pr", r"\omega", "pr"),  # the precession rate (the practicum's ω_pr)
        Symbol("T_pr", "T", "pr"),  # the precession's period, with the rate's subscript
        Symbol("theta_m", r"\vartheta", "m"),  # the nutation amplitude: ϑ as in the prose
        Symbol("epsilon", r"\varepsilon"),  # the obliquity of the ecliptic
        Symbol("g_pl", "g", "pl"),
        Symbol("R_pl", "R", "pl"),
        Symbol("omega_pl", r"\omega", "pl"),
        Symbol("rho_pl", r"\rho", "pl"),
        # the planet data of a "how does it change" task of chapter 4, which moves the instrument from the Earth to the
        # Moon: the Earth's as the formula writes them, the Moon's primed, as the ratio of the answers is written T′/T
        Symbol("g_pl_earth", "g", "pl"),
        Symbol("R_pl_earth", "R", "pl"),
        Symbol("omega_pl_earth", r"\omega", "pl"),
        Symbol("rho_pl_earth", r"\rho", "pl"),
        Symbol("g_pl_moon", "g", "pl", r"\prime"),
        Symbol("R_pl_moon", "R", "pl", r"\prime"),
        Symbol("omega_pl_moon", r"\omega", "pl", r"\prime"),
        Symbol("rho_pl_moon", r"\rho", "pl", r"\prime"),
        Symbol("omega_Sh", r"\omega", "Sh"),  # the Schuler frequency (4.21), and its period computed two ways
        Symbol("T_Sh", "T", "Sh"),
        Symbol("T_Sh_rho", "T", "Sh"),
        Symbol("M_gyr", "M", "gyr"),  # the gyroscopic moment (2.17)
        Symbol("m_bc", "m", "bc"),  # the mass of the whole bicycle (1.10)
        Symbol("r_in", "r", "in"),  # the radius of inertia (1.3.2)
        Symbol("T_rot", "T", "доби"),
        Symbol("T_day", "T", "доби"),  # a planet's sidereal day: its rotation period
        Symbol("T_orbit", "T", "обіг"),  # a planet's orbital period (1.2): T_o is the orbit's kinetic energy
        Symbol("J_ax", "J"),
        Symbol("J_eq", "J", "e"),  # the Earth's axial and equatorial moments of inertia (2.14, 2.16)
        Symbol("T_nut", "T", "нут"),  # the period of free nutation (2.16)
        Symbol("T_Euler", "T", "нут", r"\prime"),  # … the same from the observed dynamical flattening e
        Symbol("H_dyn", "e"),  # the dynamical flattening (J − Jₑ)/J: H is the angular momentum
        Symbol("T_node", "T", "вузл"),  # the period of the regression of the nodes (2.15)
        Symbol("T_sun", "T", r"\odot"),
        Symbol("T_moon", "T", "☾"),  # the orbital periods of the Earth and the Moon
        Symbol("n_S", "n", r"\odot"),
        Symbol("n_M", "n", "☾"),  # … and their mean motions
        Symbol("Delta_t", r"\Delta{}t"),  # a duration is one symbol, Δt
        Symbol("M_e_dt", r"M_{e}\Delta{}t"),  # the moment's impulse, the moment times the blow's duration
        Symbol("omega_dr", r"\omega", "др"),  # the largest drift rate (4.12)
        Symbol("delta_coulomb", r"\delta"),  # the dead zone under Coulomb friction: the same dead zone δ
        Symbol("beta_mean", r"\langle\beta\rangle"),
        Symbol("alpha_mean", r"\langle\alpha\rangle"),  # the mean errors
        Symbol("Delta_u", r"\langle\Delta{}u\rangle"),  # the rate gyro's mean error (4.13)
        # the formula sheet's base rates on the object's axes x_c, y_c, z_c, and the primed ω₀′ of its gyropendulum
        Symbol("u_x_c", "u", "x_{c}"),
        Symbol("u_y_c", "u", "y_{c}"),
        Symbol("u_z_c", "u", "z_{c}"),
        Symbol("omega_0'", r"\omega", "0", r"\prime"),
        # «Поза практикумом»: the damper's offset ratio, the settling time, the damping error, the ballistic
        # deviations of the first and second kind, the integrating gyro's gain and its input rate and ramp
        Symbol("epsilon_d", r"\varepsilon", "д"),
        Symbol("a_N", "a", "N"),  # the base's north acceleration (V̇_N), as V_N its north velocity
        Symbol("H_Sh", "H", "Ш"),  # the angular momentum that tunes a compass to Schuler's period (Ш: Шулер)
        Symbol("t_s", "t", "з"),
        Symbol("alpha_d", r"\alpha", "з"),
        Symbol("alpha_I", r"\alpha", r"\mathrm{I}"),
        Symbol("alpha_II", r"\alpha", "II"),
        Symbol("Delta_V", r"\Delta{}V"),
        Symbol("k_int", "k", "інт"),
        Symbol("omega_in", r"\omega", "вх"),
        Symbol("k_in", r"\omega", "вх", accent="dot"),
        # coning (5.4): its frequency and half-angle, the sampling rate and step of the attitude algorithm, the
        # rectified rate the gyro across the cone reads, and the drifts of the one- and two-sample algorithms
        Symbol("f_con", "f", "кон"),
        Symbol("Omega_con", r"\Omega", "кон"),
        Symbol("alpha_con", r"\alpha", "кон"),
        Symbol("f_samp", "f", "дискр"),
        Symbol("h_step", "h"),
        Symbol("gamma_step", r"\gamma", "h"),
        Symbol("omega_rect", r"\omega", "x"),
        Symbol("epsilon_1", r"\varepsilon", "1"),
        Symbol("epsilon_2", r"\varepsilon", "2"),
    )
}


def symbol(name: str) -> Symbol:
    r"""The book's symbol of the quantity named ``name`` in code (see the module docstring).

    >>> symbol("theta_m").text, symbol("psi").text, symbol("alpha_ddot").latex, symbol("alpha_dot^o").latex
    ('ϑₘ', 'ψ', '\\ddot{\\alpha}', '\\dot{\\alpha}^{o}')
    >>> symbol("")
    Traceback (most recent call last):
    ...
    ValueError: a symbol's name is empty
    """
    if not isinstance(name, str):
        raise TypeError(f"a symbol's name must be a string, got {type(name).__name__} {name!r:.40}")
    if not name:
        raise ValueError("a symbol's name is empty")
    if name in SYMBOLS:
        return SYMBOLS[name]
    return _typeset(name)


@functools.lru_cache(maxsize=4096)
def _typeset(name: str) -> Symbol:
    """A symbol not in :data:`SYMBOLS`, from its name (kept: sympy's ``latex`` takes ~50 µs, and a group's sheets
    and notebooks write the same few names thousands of times)."""
    found = _DOTTED.fullmatch(name)
    if found is not None:
        inner = symbol(found["base"])
        return Symbol(name, inner.base, inner.sub, found["mark"] or inner.sup, found["dots"])
    base, sub, sup = _split(sp.latex(sp.Symbol(name)))
    return Symbol(name, base, sub, sup)


def _split(tex: str) -> tuple[str, str, str]:
    """A symbol as sympy typesets its name (``\\omega_{1}``, ``T^{*}``, ``J'_{e}``) as base, subscript, superscript."""
    found = re.fullmatch(r"(?P<base>.+?)(?:_\{(?P<sub>[^{}]*)\})?(?:\^\{(?P<sup>[^{}]*)\})?", tex)
    if found is None:  # nested braces (a subscript with a script of its own): keep the whole as the base
        return tex, "", ""
    return found["base"], found["sub"] or "", found["sup"] or ""


def symbol_latex(name: str) -> str:
    r"""The book's symbol of ``name`` in TeX: ``symbol(name).latex``, or sympy's own typesetting of the name where
    :func:`symbol` keeps it whole (a name that is already TeX, ``\omega_{\text{Земля}}``).

    >>> symbol_latex("alpha_dot"), symbol_latex("omega_1"), symbol_latex("theta_m")
    ('\\dot{\\alpha}', '\\omega_{1}', '\\vartheta_{m}')
    """
    return symbol(name).latex


def symbol_names(expr) -> dict:
    r"""``symbol_names`` for sympy's ``latex``: every free symbol of ``expr`` as the book writes it.

    >>> import sympy as sp
    >>> sp.latex(
    ...     sp.Symbol("alpha_dot") * sp.Symbol("omega_pr"),
    ...     symbol_names=symbol_names(sp.Symbol("alpha_dot") * sp.Symbol("omega_pr")),
    ... )
    '\\dot{\\alpha} \\omega_{\\text{pr}}'
    """
    return {s: symbol_latex(s.name) for s in getattr(expr, "free_symbols", ()) if isinstance(s, sp.Symbol)}
