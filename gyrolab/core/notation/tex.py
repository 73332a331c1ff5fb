r"""Simple TeX as a reader reads it: Unicode text and HTML — the one TeX-to-text converter of gyrolab.

What our labels, captions and symbols hold is short inline TeX (``$…$``); a reader of plain text (the command line,
a CSV header, the self-check's dropdown, the key) and of HTML (a table header) sees it as Unicode mathematics:
Greek letters, ``\cdot`` as ·, a prime as ′, ``\dot`` (and a subscript ``dot``, our name for a time derivative,
``alpha_dot``) as a dot above, functions upright and Ukrainian (``\tan`` → tg, ``\cot`` → ctg).  A subscript or
superscript is set in Unicode's sub- and superscript letters where Unicode has every character of it (``T_m`` →
Tₘ, ``R^2`` → R²); otherwise it follows its base in plain letters (``T_c`` → Tc, ``\omega_{пр}`` → ωпр).  A
subscript of three or more lowercase Latin letters (``T_{node}``) is a word of our code, not the book's notation,
and is left out.  In HTML a subscript is ``<sub>`` and the text is escaped.  A plain ``n_m`` outside ``$…$`` is read
as a subscript too.  An unknown command is written by its name, without the backslash.

:func:`superscript` and :func:`subscript` write digits and signs as Unicode scripts (powers of ten, indices).

Examples
--------
>>> plain_text("довжина маятника з періодом $T_c$"), html_text("довжина маятника з періодом $T_c$")
('довжина маятника з періодом Tc', 'довжина маятника з періодом T<sub>c</sub>')
>>> plain_text(r"$\theta_m$, $\omega_{pr}$, ${\omega_{1}}'/{\omega_{1}}$, $\beta^{*}$, $\alpha_{dot}$, $T_{node}$")
'θₘ, ωₚᵣ, ω₁′/ω₁, β*, α̇, T'
>>> plain_text(r"$\alpha = \tan\beta$"), "10" + superscript(-11), "a" + subscript(12)
('α = tg β', '10⁻¹¹', 'a₁₂')
"""

from __future__ import annotations

import html as _html
import re

__all__ = ["plain_text", "html_text", "superscript", "subscript", "SUBSCRIPT_CHARACTERS"]

#: Characters no reader text holds: TeX's and our internal names' punctuation.
FORBIDDEN = frozenset("_[]$\\")


#: The Greek letters by their TeX names.
GREEK = {
    "alpha": "α",
    "beta": "β",
    "gamma": "γ",
    "delta": "δ",
    "epsilon": "ε",
    "varepsilon": "ε",
    "zeta": "ζ",
    "eta": "η",
    "theta": "θ",
    "vartheta": "ϑ",
    "iota": "ι",
    "kappa": "κ",
    "lambda": "λ",
    "mu": "μ",
    "nu": "ν",
    "xi": "ξ",
    "pi": "π",
    "rho": "ρ",
    "sigma": "σ",
    "tau": "τ",
    "upsilon": "υ",
    "phi": "φ",
    "varphi": "φ",
    "chi": "χ",
    "psi": "ψ",
    "omega": "ω",
    "Gamma": "Γ",
    "Delta": "Δ",
    "Theta": "Θ",
    "Lambda": "Λ",
    "Xi": "Ξ",
    "Pi": "Π",
    "Sigma": "Σ",
    "Phi": "Φ",
    "Psi": "Ψ",
    "Omega": "Ω",
}
_SIGNS = {
    "cdot": "·",
    "times": "×",
    "pm": "±",
    "mp": "∓",
    "approx": "≈",
    "ne": "≠",
    "neq": "≠",
    "le": "≤",
    "leq": "≤",
    "ge": "≥",
    "geq": "≥",
    "infty": "∞",
    "odot": "☉",
    "circ": "°",
    "prime": "′",
    "to": "→",
    "rightarrow": "→",
    "partial": "∂",
    "nabla": "∇",
    "ldots": "…",
    "dots": "…",
    "cdots": "⋯",
    "langle": "⟨",
    "rangle": "⟩",
    "vert": "|",
    "gg": "≫",
    "ll": "≪",
    "perp": "⊥",
    "parallel": "∥",
    "sim": "∼",
    "equiv": "≡",
}
#: Relations, set with a space on either side (TeX's relation spacing): «a ≫ b», «H ⊥ ω».
_RELATIONS = {
    "approx",
    "ne",
    "neq",
    "le",
    "leq",
    "ge",
    "geq",
    "to",
    "rightarrow",
    "gg",
    "ll",
    "perp",
    "parallel",
    "sim",
    "equiv",
}
#: Functions set upright with a space on either side: «HU cos φ», never «HUcosφ».
_FUNCTIONS = {
    "sin",
    "cos",
    "tan",
    "tg",
    "cot",
    "ctg",
    "arcsin",
    "arccos",
    "arctan",
    "arctg",
    "sinh",
    "cosh",
    "tanh",
    "exp",
    "ln",
    "log",
    "lg",
    "max",
    "min",
    "sgn",
}
#: How a function's name is written in Ukrainian mathematics where it differs from TeX's.
_FUNCTION_NAMES_UK = {"tan": "tg", "cot": "ctg", "arctan": "arctg", "arccot": "arcctg"}
_SPACES = {",": " ", ";": " ", ":": " ", " ": " ", "quad": " ", "qquad": " ", "!": "", "\\": " "}
_FONTS = {"mathbf", "boldsymbol", "bm", "mathrm", "mathit", "mathsf", "text", "textrm", "operatorname", "mathcal"}
_ACCENTS = {"dot": "\u0307", "ddot": "\u0308", "bar": "\u0304", "tilde": "\u0303", "hat": "\u0302", "vec": "\u20d7"}
_FRACTIONS = {"frac", "tfrac", "dfrac"}
_DELIMITER_SIZES = {"left", "right", "big", "Big", "bigg", "Bigg"}

_SUB = dict(zip("0123456789+-−=()aehijklmnoprstuvxəβγρφχ", "₀₁₂₃₄₅₆₇₈₉₊₋₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓₔᵦᵧᵨᵩᵪ"))
_SUP = dict(
    zip(
        "0123456789+-−=()abcdefghijklmnoprstuvwxyzABDEGHIJKLMNOPRTUW",
        "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁻⁼⁽⁾ᵃᵇᶜᵈᵉᶠᵍʰⁱʲᵏˡᵐⁿᵒᵖʳˢᵗᵘᵛʷˣʸᶻᴬᴮᴰᴱᴳᴴᴵᴶᴷᴸᴹᴺᴼᴾᴿᵀᵁᵂ",
    )
)  # Aᵀ: a transpose
_SUB_TABLE, _SUP_TABLE = str.maketrans(_SUB), str.maketrans(_SUP)
#: The characters Unicode has as subscripts (a subscript made only of them is set small: T_m → Tₘ).
SUBSCRIPT_CHARACTERS = frozenset(_SUB)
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
        if token == "-":  # in mathematics a hyphen is the minus sign
            return "−"
        if not token.startswith("\\") or len(token) == 1:
            return token
        name = token[1:]
        if name in _SIGNS:  # as in TeX, the spaces after a sign's name end it and are not set: «\times H» → «×H»
            while self.pos < len(self.tokens) and self.tokens[self.pos] == " ":
                self.pos += 1
        if name in GREEK:
            return GREEK[name]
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
            return f" {_FUNCTION_NAMES_UK.get(name, name)} "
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
#: A bare symbol outside ``$…$`` with a subscript and/or a superscript: ``v_C``, ``K_OP^ω``, ``A^SP``, ``ω^P``.
_BARE_SUBSCRIPT = re.compile(r"(?<![\w\\])([^\W\d_])(?:_(\{[^{}]*\}|[^\W_^]+))?(?:\^(\{[^{}]*\}|[^\W_^]+))?(?<=[^\W_])")


def _text(text: str, html: bool) -> str:
    out, last = [], 0
    for m in _INLINE.finditer(text):
        out.append(_prose(text[last : m.start()], html))
        out.append(_math(m.group(1), html))
        last = m.end()
    out.append(_prose(text[last:], html))
    return "".join(out)


def _prose(text: str, html: bool) -> str:
    """Text outside ``$…$``: escaped for HTML, a bare ``n_m`` (``K_O^ω``, ``A^SP``) set with its scripts."""
    out, last = [], 0
    for m in _BARE_SUBSCRIPT.finditer(text):
        if m.group(2) is None and m.group(3) is None:
            continue
        out.append(_html.escape(text[last : m.start()], quote=False) if html else text[last : m.start()])
        braced = lambda script: script if script.startswith("{") else "{" + script + "}"  # noqa: E731 (TeX takes one token)
        tex = (
            m.group(1)
            + (f"_{braced(m.group(2))}" if m.group(2) else "")
            + (f"^{braced(m.group(3))}" if m.group(3) else "")
        )
        out.append(_math(tex, html))
        last = m.end()
    tail = text[last:]
    out.append(_html.escape(tail, quote=False) if html else tail)
    return "".join(out)


def plain_text(text: str) -> str:
    r"""A label with inline TeX (``$…$``) as plain Unicode text (see the module docstring).

    >>> plain_text(r"частка в $J_C = \kappa m R^2$, $r_{in} = kR$; при n_m = 1")
    'частка в JC = κ m R², rᵢₙ = kR; при nₘ = 1'
    >>> plain_text("K_OP^ω = I_OP·Ω_P, g_pl, A^SP")  # bare scripts outside $…$ too, each a whole group
    'KOPω = IOP·ΩP, gₚₗ, ASP'
    >>> plain_text(r"$T = \tfrac43 T_\odot^2/(T_☾\cos i)$, $T_{доби}\,J_e/(J - J_e)$")
    'T = 4/3 T☉²/(T☾ cos i), Tдоби Jₑ/(J − Jₑ)'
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


def superscript(text) -> str:
    """Digits, signs and the letters Unicode has as superscripts: ``superscript(-11)`` → ``'⁻¹¹'`` (a hyphen or a
    minus sign alike becomes ⁻).

    >>> "10" + superscript(-11), "м" + superscript("2")
    ('10⁻¹¹', 'м²')
    """
    return str(text).translate(_SUP_TABLE)


def subscript(text) -> str:
    """Digits, signs and the letters Unicode has as subscripts: ``subscript(12)`` → ``'₁₂'``.

    >>> "a" + subscript(12), "T" + subscript("m")
    ('a₁₂', 'Tₘ')
    """
    return str(text).translate(_SUB_TABLE)
