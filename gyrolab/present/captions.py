r"""What a reader calls an answer: its Ukrainian caption, in plain text and in HTML.

A caption is what a student or a teacher reads for one answer of a solved variant — in the self-check's
dropdown, the answer key, a CSV header, the command line — and never an internal name (``theta_m``,
``dcm[1,2]``, ``omega[3][1]``).  :func:`caption` writes it from three parts:

* **the words**: the quantity's Ukrainian label (which may hold simple inline TeX, ``$T_c$``); for an element
  of a symbolic result, words made by :func:`element_label` from the solution's own structure: the matrix and
  its row and column axes, the frame a vector is projected on and that frame's axis names, the body;
* **the symbol**, typeset from TeX (the left-hand side of the formula that gave the result,
  :func:`result_symbol`);
* **the unit**, as the book's Ukrainian SI names write it (``Дж``, ``кг·м²·с⁻¹``).

``words (symbol, unit)``: «період маятника L = 1 м (Tₘ, с)», «елемент (1, 2) матриці напрямних косинусів
(a₁₂ = cos(ξ, y))», «проєкція кутової швидкості ω на вісь ξ₂».

**From TeX to text** (:func:`plain_text`, :func:`html_text`): the inline TeX of a label (``$…$``) and a symbol
become Unicode — Greek letters, ``\cdot`` as ·, a prime as ′, ``\dot`` and a subscript ``dot`` (our name for
a time derivative, ``alpha_dot``) as a dot above.  A subscript or superscript is set in Unicode's sub- and
superscript letters where Unicode has every character of it (``T_m`` → Tₘ, ``\omega_{pr}`` → ωₚᵣ, ``R^2`` → R²);
otherwise it follows its base in plain letters (``T_c`` → Tc, ``K_C`` → KC).  A subscript of three or more
lowercase Latin letters (``T_{node}``, ``\beta_{mean}``, ``\delta_{coulomb}``) is a word of our code, not the
book's notation, and is left out.  In HTML a subscript is ``<sub>`` (T<sub>c</sub>) and the text is escaped.
A plain ``n_m`` outside ``$…$`` in a label is read as a subscript too.  An unknown command is written by its
name, without the backslash.

Examples
--------
>>> plain_text("довжина маятника з періодом $T_c$"), html_text("довжина маятника з періодом $T_c$")
('довжина маятника з періодом Tc', 'довжина маятника з періодом T<sub>c</sub>')
>>> plain_text(r"$\theta_m$, $\omega_{pr}$, ${\omega_{1}}'/{\omega_{1}}$, $\beta^{*}$, $\alpha_{dot}$, $T_{node}$")
'θₘ, ωₚᵣ, ω₁′/ω₁, β*, α̇, T'
>>> caption("амплітуда нутації", r"\theta_{m}", "″")
'амплітуда нутації (θₘ, ″)'
>>> caption("довжина маятника з періодом $T_c$", "L_{c}", "км", html=True)
'довжина маятника з періодом T<sub>c</sub> (L<sub>c</sub>, км)'
"""
from __future__ import annotations

import html as _html
import re
from typing import Mapping

import sympy as sp

from gyrolab.core.task import Solution
from gyrolab.mechanics.rotations import AXIS_NAMES, GIMBAL_AXIS_NAMES

__all__ = ["caption", "plain_text", "html_text", "element_label", "result_symbol", "FORBIDDEN"]

#: Characters no caption holds: TeX's and our internal names' punctuation.
FORBIDDEN = frozenset("_[]$\\")

# --------------------------------------------------------------------- TeX to text

_GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "varepsilon": "ε", "zeta": "ζ", "eta": "η",
    "theta": "θ", "vartheta": "ϑ", "iota": "ι", "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ", "pi": "π",
    "rho": "ρ", "sigma": "σ", "tau": "τ", "upsilon": "υ", "phi": "φ", "varphi": "φ", "chi": "χ", "psi": "ψ", "omega": "ω",
    "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ", "Lambda": "Λ", "Xi": "Ξ", "Pi": "Π", "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ",
    "Omega": "Ω",
}
_SIGNS = {
    "cdot": "·", "times": "×", "pm": "±", "mp": "∓", "approx": "≈", "ne": "≠", "neq": "≠", "le": "≤", "leq": "≤",
    "ge": "≥", "geq": "≥", "infty": "∞", "odot": "☉", "circ": "°", "prime": "′", "to": "→", "rightarrow": "→",
    "partial": "∂", "nabla": "∇", "ldots": "…", "dots": "…", "cdots": "⋯", "langle": "⟨", "rangle": "⟩", "vert": "|",
    "gg": "≫", "ll": "≪", "perp": "⊥", "parallel": "∥", "sim": "∼", "equiv": "≡",
}
#: Relations, set with a space on either side (TeX's relation spacing): «a ≫ b», «H ⊥ ω».
_RELATIONS = {"approx", "ne", "neq", "le", "leq", "ge", "geq", "to", "rightarrow", "gg", "ll", "perp", "parallel", "sim",
              "equiv"}
#: Functions set upright with a space on either side: «HU cos φ», never «HUcosφ».
_FUNCTIONS = {"sin", "cos", "tan", "tg", "cot", "ctg", "arcsin", "arccos", "arctan", "arctg", "sinh", "cosh", "tanh",
              "exp", "ln", "log", "lg", "max", "min", "sgn"}
_SPACES = {",": " ", ";": " ", ":": " ", " ": " ", "quad": " ", "qquad": " ", "!": "", "\\": " "}
_FONTS = {"mathbf", "boldsymbol", "bm", "mathrm", "mathit", "mathsf", "text", "textrm", "operatorname", "mathcal"}
_ACCENTS = {"dot": "\u0307", "ddot": "\u0308", "bar": "\u0304", "tilde": "\u0303", "hat": "\u0302", "vec": "\u20d7"}
_FRACTIONS = {"frac", "tfrac", "dfrac"}
_DELIMITER_SIZES = {"left", "right", "big", "Big", "bigg", "Bigg"}

_SUB = dict(zip("0123456789+-−=()aehijklmnoprstuvxəβγρφχ", "₀₁₂₃₄₅₆₇₈₉₊₋₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓₔᵦᵧᵨᵩᵪ"))
_SUP = dict(zip("0123456789+-−=()abcdefghijklmnoprstuvwxyz", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁻⁼⁽⁾ᵃᵇᶜᵈᵉᶠᵍʰⁱʲᵏˡᵐⁿᵒᵖʳˢᵗᵘᵛʷˣʸᶻ"))
_SUB_TABLE, _SUP_TABLE = str.maketrans(_SUB), str.maketrans(_SUP)
#: A subscript that is a word of our code (three or more lowercase Latin letters), not the book's notation.
_CODE_WORD = re.compile(r"[a-z]{3,}")
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|.", re.DOTALL)


class _Parser:
    """Simple TeX (what our labels and symbols hold) as a tree: strings, ``("group", …)``, ``("script", …)`` …"""

    def __init__(self, tex: str):
        self.tokens = _TOKEN.findall(tex)
        self.pos = 0

    def sequence(self, closing: bool = False) -> list:
        nodes = []
        while self.pos < len(self.tokens):
            if self.tokens[self.pos] == "}":
                self.pos += 1
                if closing:
                    return nodes
                continue  # an unmatched brace is dropped
            nodes.append(self.scripted())
        return nodes

    def scripted(self):
        token = self.tokens[self.pos]
        base = "" if token in ("_", "^", "'") else self.atom()
        sub, sup, primes = None, None, 0
        while self.pos < len(self.tokens) and self.tokens[self.pos] in ("_", "^", "'"):
            op = self.tokens[self.pos]
            self.pos += 1
            if op == "'":
                primes += 1
            elif self.pos < len(self.tokens):
                arg = self.atom()
                if op == "_":
                    sub = arg
                else:
                    sup = arg
        if sub is None and sup is None and not primes:
            return base
        return ("script", base, sub, sup, primes)

    def atom(self):
        if self.pos >= len(self.tokens):
            return ""
        token = self.tokens[self.pos]
        self.pos += 1
        if token == "{":
            return ("group", self.sequence(closing=True))
        if not token.startswith("\\") or len(token) == 1:
            return token
        name = token[1:]
        if name in _SIGNS:  # as in TeX, the spaces after a sign's name end it and are not set: «\times H» → «×H»
            while self.pos < len(self.tokens) and self.tokens[self.pos] == " ":
                self.pos += 1
        if name in _GREEK:
            return _GREEK[name]
        if name in _RELATIONS:
            return f" {_SIGNS[name]} "
        if name in _SIGNS:
            return _SIGNS[name]
        if name in _SPACES:
            return _SPACES[name]
        if name in _FONTS:
            return ("group", [self.atom()])
        if name in _ACCENTS:
            return ("accent", _ACCENTS[name], self.atom())
        if name in _FRACTIONS:
            return ("frac", self.atom(), self.atom())
        if name == "sqrt":
            return ("sqrt", self.atom())
        if name in _DELIMITER_SIZES:
            return ""
        if len(name) == 1 and not name.isalpha():  # \{ \} \% \# \&: the character itself
            return name if name not in FORBIDDEN else " "
        if name in _FUNCTIONS:
            return f" {name} "
        return name  # any command we do not know: its name


def _render(node, html: bool) -> str:
    if isinstance(node, str):
        return _html.escape(node, quote=False) if html else node
    kind = node[0]
    if kind == "group":
        return "".join(_render(n, html) for n in node[1])
    if kind == "accent":
        return _accented(_render(node[2], html), node[1])
    if kind == "frac":
        num, den = (_render(n, html) for n in node[1:])
        return f"{_wrapped(num)}/{_wrapped(den)}"
    if kind == "sqrt":
        return "√" + _wrapped(_render(node[1], html))
    _, base, sub, sup, primes = node
    text = _render(base, html)
    text = text.rstrip()  # a function, « cos »: its scripts go on the name, «cos²β»
    if sub is not None:
        plain = _render(sub, False)
        if plain in ("dot", "ddot"):  # alpha_dot: our name of a time derivative
            text = _accented(text, _ACCENTS[plain])
        elif _CODE_WORD.fullmatch(plain):
            pass
        elif html:
            text += f"<sub>{_render(sub, True)}</sub>"
        else:
            text += plain.translate(_SUB_TABLE) if plain and all(c in _SUB for c in plain) else plain
    text += "′" * primes
    if sup is not None:
        plain = _render(sup, False)
        if html:
            text += f"<sup>{_render(sup, True)}</sup>"
        else:
            text += plain.translate(_SUP_TABLE) if plain and all(c in _SUP for c in plain) else plain
    return text  # «cos²β»: a function's scripts close it up


def _accented(text: str, mark: str) -> str:
    """``text`` with a combining ``mark`` on its first character (an HTML entity counts as one)."""
    end = text.index(";") + 1 if text.startswith("&") and ";" in text else 1
    return text[:end] + mark + text[end:]


def _wrapped(text: str) -> str:
    """A numerator, denominator or radicand: in parentheses unless it is one term."""
    return f"({text})" if re.search(r"[\s+\-−·/]", text) else text


def _math(tex: str, html: bool) -> str:
    text = re.sub(r" {2,}", " ", _render(("group", _Parser(tex).sequence()), html))
    text = re.sub(rf"\b({'|'.join(sorted(_FUNCTIONS))}) \(", r"\1(", text)  # «cos(ξ, y)», «sin (2πt)» is not written
    return text.replace("( ", "(").strip()


_INLINE = re.compile(r"\$([^$]*)\$")
_BARE_SUBSCRIPT = re.compile(r"(?<![\w\\])([^\W\d_])_(\{[^{}]*\}|[^\W_]+)")


def _text(text: str, html: bool) -> str:
    out, last = [], 0
    for m in _INLINE.finditer(text):
        out.append(_prose(text[last:m.start()], html))
        out.append(_math(m.group(1), html))
        last = m.end()
    out.append(_prose(text[last:], html))
    return "".join(out)


def _prose(text: str, html: bool) -> str:
    """Text outside ``$…$``: escaped for HTML, a bare ``n_m`` set as a subscript."""
    out, last = [], 0
    for m in _BARE_SUBSCRIPT.finditer(text):
        out.append(_html.escape(text[last:m.start()], quote=False) if html else text[last:m.start()])
        out.append(_math(f"{m.group(1)}_{m.group(2)}", html))
        last = m.end()
    tail = text[last:]
    out.append(_html.escape(tail, quote=False) if html else tail)
    return "".join(out)


def plain_text(text: str) -> str:
    r"""A label with inline TeX (``$…$``) as plain Unicode text (see the module docstring).

    >>> plain_text(r"частка в $J_C = \kappa m R^2$, $r_{in} = kR$; при n_m = 1")
    'частка в JC = κ m R², rᵢₙ = kR; при nₘ = 1'
    >>> plain_text(r"$T = \tfrac43 T_\odot^2/(T_☾\cos i)$, $T_{доби}\,J_e/(J - J_e)$")
    'T = 4/3 T☉²/(T☾ cos i), Tдоби Jₑ/(J - Jₑ)'
    >>> plain_text(r"$|U\times H| = HU \sin\varphi$, $\cos^2\beta$, $\cos(\xi, y)$, $H \perp \omega$, $a \gg b$")
    '|U×H| = HU sin φ, cos²β, cos(ξ, y), H ⊥ ω, a ≫ b'
    """
    if not isinstance(text, str):
        raise TypeError(f"a label must be a string, got {type(text).__name__} {text!r:.80}")
    return _text(text, html=False)


def html_text(text: str) -> str:
    r"""A label with inline TeX as HTML: escaped text, subscripts and superscripts as ``<sub>``/``<sup>``.

    >>> html_text(r"<b> $\omega_{pr}$, $\beta^{*}$")
    '&lt;b&gt; ω<sub>pr</sub>, β<sup>*</sup>'
    """
    if not isinstance(text, str):
        raise TypeError(f"a label must be a string, got {type(text).__name__} {text!r:.80}")
    return _text(text, html=True)


def caption(label: str, symbol: str = "", unit: str = "", *, html: bool = False) -> str:
    """An answer's caption: ``words (symbol, unit)``, each part only where there is one.

    Parameters
    ----------
    label : str
        The Ukrainian words, with inline TeX allowed (``"довжина маятника з періодом $T_c$"``).
    symbol : str
        The quantity's symbol in TeX, without dollars (``r"\\theta_{m}"``), or ``""``.
    unit : str
        The unit as plain text (``"Дж"``), or ``""``.
    html : bool
        HTML (escaped, ``<sub>``) instead of plain text.

    >>> caption("момент інерції планети", "J", "кг·м²"), caption("напрямок моменту")
    ('момент інерції планети (J, кг·м²)', 'напрямок моменту')
    """
    render = html_text if html else plain_text
    parts = [render(f"${symbol}$")] if symbol else []
    if unit:
        parts.append(_html.escape(unit, quote=False) if html else unit)
    parts = [p for p in parts if p]
    words = render(label)
    return f"{words} ({', '.join(parts)})" if parts else words


# --------------------------------------------------------------------- the symbol of a result


def result_symbol(solution: Solution, name: str) -> str:
    r"""The TeX of the symbol of result ``name``: the left-hand side of the formula that gave it (``""`` if none did).

    >>> from gyrolab import get_task
    >>> result_symbol(get_task("2.12").solve("1"), "theta_m"), result_symbol(get_task("4.4").solve("1"), "T_0")
    ('\\theta_{m}', "{T}'/{T}")
    """
    for step in reversed(solution.steps):
        if step.formula.symbol == name:
            return step.formula.lhs_latex or sp.latex(step.formula.lhs)
    return ""


# --------------------------------------------------------------------- the words of a symbolic element

#: The vectors of ``Solution.symbolic`` by key: what each is (genitive, after «проєкція») and its symbol (TeX, or "").
_VECTORS = {
    "omega": ("кутової швидкості", r"\omega"),
    "Q": ("імпульсу", "Q"),
    "K": ("кінетичного моменту", "K"),
    "velocity": ("абсолютної швидкості точки", ""),
    "acceleration": ("абсолютного прискорення точки", ""),
    "v_rel": ("відносної швидкості точки", ""),
    "v_tr": ("переносної швидкості точки", ""),
    "w_rel": ("відносного прискорення точки", ""),
    "w_tr": ("переносного прискорення точки", ""),
    "w_cor": ("коріолісового прискорення точки", ""),
}
#: The scalars by key: what each is and its symbol.
_SCALARS = {"T": ("кінетична енергія", "T"), "Pi": ("потенціальна енергія", r"\Pi")}
#: The gimbal's bodies by the key task 3.3 gives their angular momenta: the body (genitive) and the frame whose axes
#: the projections are on (the solution does not carry it; ``present.equations_views`` shows the same).
_GIMBAL_BODIES = {"outer": ("зовнішньої рамки на її осі", 1), "inner": ("внутрішньої рамки на її осі", 2),
                  "rotor": ("ротора на осі внутрішньої рамки", 2)}
#: Task 3.6's coefficients of the kinetic energy T = ½ A(β) α̇² + ½ J₃ β̇² + H²/2J, A(β) = J₁ + J₂ cos²β, by key.
_INERTIAS = {
    "A": ("зведений момент інерції відносно зовнішньої осі", "A"),
    "J1": ("стала частина зведеного моменту інерції A", "J_1"),
    "J2": (r"множник при $\cos^2\beta$ у зведеному моменті інерції A", "J_2"),
    "J3": ("зведений момент інерції відносно внутрішньої осі", "J_3"),
}
#: The body frame's axes (P: x, y, z), on which task 2.7's point and task 3.2's inertia matrix are written.
_BODY = 3


def _axis(name: str) -> str:
    return plain_text(f"${name}$")


def element_label(symbolic: Mapping, chain: tuple) -> tuple[str, str] | None:
    r"""Plain Ukrainian words and the TeX symbol of one element of a solution's symbolic results, or None.

    Parameters
    ----------
    symbolic : mapping
        ``Solution.symbolic``.
    chain : tuple
        Where the element is: the top-level key, then a step per level — ``("key", k)`` of a dictionary,
        ``("item", k)`` of a tuple, ``("component", k)`` of a vector, ``("cell", i, j)`` of a matrix (numbered
        from 1), as :func:`gyrolab.teach.answers.symbolic_answers` walks them.

    Returns
    -------
    tuple of (str, str) or None
        None for a result this vocabulary does not know (the caller names it by its place).

    Examples
    --------
    >>> from gyrolab import get_task
    >>> s = get_task("2.2").solve("1").symbolic
    >>> element_label(s, ("omega", ("key", 2), ("component", 1)))
    ('проєкція кутової швидкості ω на вісь ξ₂', '')
    >>> element_label(get_task("2.1").solve("1").symbolic, ("dcm", ("cell", 1, 2)))
    ('елемент (1, 2) матриці напрямних косинусів', 'a_{12} = \\cos(\\xi, y)')
    """
    key, steps = chain[0], chain[1:]
    shape = tuple(s[0] for s in steps)
    names = symbolic.get("names", AXIS_NAMES)
    if key in ("dcm", "dcm_spherical") and shape == ("cell",):
        (_, i, j), = steps
        words = f"елемент ({i}, {j}) матриці напрямних косинусів"
        if key == "dcm_spherical":
            words += " за теоремою косинусів сферичного трикутника"
        return words, rf"a_{{{i}{j}}} = \cos({names[0][i - 1]}, {names[3][j - 1]})"
    if key == "inertia_about_pole" and shape == ("cell",):
        (_, i, j), = steps
        axes = _axis(AXIS_NAMES[_BODY][i - 1]) if i == j else f"{_axis(AXIS_NAMES[_BODY][i - 1])} і {_axis(AXIS_NAMES[_BODY][j - 1])}"
        return f"елемент ({i}, {j}) матриці моментів інерції відносно точки підвісу ({'вісь' if i == j else 'осі'} {axes})", ""
    if key == "rates" and shape == ("key", "component"):
        (_, title), (_, k) = steps
        frames = [v for v in symbolic["rates"][title] if isinstance(v, int)]
        if len(frames) != 1:
            return None
        axes = symbolic.get("names", GIMBAL_AXIS_NAMES)
        return f"кутова швидкість {title}, проєкція на вісь {_axis(axes[frames[0]][k - 1])}", ""
    if key == "K" and shape == ("key", "component") and steps[0][1] in _GIMBAL_BODIES:
        (_, body), (_, k) = steps
        title, frame = _GIMBAL_BODIES[body]
        return f"кінетичний момент {title}, проєкція на вісь {_axis(GIMBAL_AXIS_NAMES[frame][k - 1])}", ""
    if key == "r" and shape == ("component",):
        return f"координата {_axis(AXIS_NAMES[_BODY][steps[0][1] - 1])} точки", ""
    if key in _VECTORS:
        what, symbol = _VECTORS[key]
        what = f"{what} {_axis(symbol)}" if symbol else what
        if shape == ("component",):
            return f"проєкція {what} на вісь {_axis(AXIS_NAMES[_BODY][steps[0][1] - 1])}", ""
        if shape == ("key", "component") and steps[0][1] in (0, 1, 2, 3):
            (_, frame), (_, k) = steps
            return f"проєкція {what} на вісь {_axis(names[frame][k - 1])}", ""
        return None
    if key in _SCALARS:
        what, symbol = _SCALARS[key]
        if shape == ():
            return what, symbol
        if key == "Pi" and shape == ("key",) and steps[0][1] in (1, 2, 3):
            return f"{what}, вертикальна вісь {_axis(AXIS_NAMES[0][steps[0][1] - 1])}", symbol
        return None
    if key == "inertias" and shape == ("key",) and steps[0][1] in _INERTIAS:
        words, symbol = _INERTIAS[steps[0][1]]
        return plain_text(words), symbol
    return None
