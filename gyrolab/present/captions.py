r"""What a reader calls an answer: its Ukrainian caption, in plain text and in HTML.

A caption is what a student or a teacher reads for one answer of a solved variant — in the self-check's
dropdown, the answer key, a CSV header, the command line — and never an internal name (``theta_m``,
``dcm[1,2]``, ``omega[3][1]``).  :func:`caption` writes it from three parts:

* **the words**: the quantity's Ukrainian label (which may hold simple inline TeX, ``$T_c$``); for an element
  of a symbolic result, words made by :func:`element_label` from the solution's own structure: the matrix and
  its row and column axes, the frame a vector is projected on and that frame's axis names, the body;
* **the symbol**, typeset from TeX (the left-hand side of the formula that gave the result,
  :func:`result_symbol`);
* **the unit**, as the book's Ukrainian SI names write it (``Дж``, ``кг·м²/с``).

``words (symbol, unit)``: «період маятника L = 1 м (Tₘ, с)», «елемент (1, 2) матриці напрямних косинусів
(a₁₂ = cos(ξ, y))», «проєкція кутової швидкості ω на вісь ξ₂».

The TeX of the words and the symbol becomes Unicode text or HTML by :mod:`gyrolab.core.notation.tex`.

Examples
--------
>>> caption("амплітуда нутації", r"\theta_{m}", "″")
'амплітуда нутації (θₘ, ″)'
>>> caption("довжина маятника з періодом $T_c$", "L_{c}", "км", html=True)
'довжина маятника з періодом T<sub>c</sub> (L<sub>c</sub>, км)'
"""

from __future__ import annotations

import html as _html
import re
from typing import Mapping

from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.core.notation.tex import html_text, plain_text
from gyrolab.core.task import Solution, Task
from gyrolab.mechanics.rotations import AXIS_NAMES, GIMBAL_AXIS_NAMES

__all__ = [
    "caption",
    "element_label",
    "result_symbol",
    "variant_label",
    "variant_value",
    "variant_phrase",
    "variant_title",
    "variant_names",
]


def caption(label: str, symbol: str = "", unit: str = "", *, html: bool = False) -> str:
    r"""An answer's caption: ``words (symbol, unit)``, each part only where there is one.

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

    >>> caption("момент інерції планети", "J", "кг·м²"), caption("напрям моменту")
    ('момент інерції планети (J, кг·м²)', 'напрям моменту')
    >>> caption("менша частота ω₁ (4.2)", r"\omega_{1}", "с⁻¹"), caption(
    ...     "застійна зона (кулонове тертя)", r"{\delta}'/{\delta}"
    ... )
    ('менша частота ω₁ (4.2), с⁻¹', 'застійна зона (кулонове тертя), δ′/δ')
    """
    render = html_text if html else plain_text
    words = render(label)
    parts = [render(f"${symbol}$")] if symbol else []
    if parts and parts[0] and parts[0] in words:  # «менша частота ω₁ (4.2)» names its symbol already
        parts = []
    if unit:
        parts.append(_html.escape(unit, quote=False) if html else unit)
    parts = [p for p in parts if p]
    if not parts:
        return words
    # words that end in a remark in brackets take the rest after a comma: never «(кулонове тертя) (δ′/δ)»
    return f"{words}, {', '.join(parts)}" if words.endswith(")") else f"{words} ({', '.join(parts)})"


# --------------------------------------------------------------------- the symbol of a result


def result_symbol(solution: Solution, name: str) -> str:
    r"""The TeX of the symbol of result ``name``: the left-hand side of the formula that gave it (``""`` if none did).

    >>> from gyrolab import get_task
    >>> result_symbol(get_task("2.12").solve("1"), "theta_m"), result_symbol(get_task("4.4").solve("1"), "T_0")
    ('\\vartheta_{m}', "{T}'/{T}")
    """
    for step in reversed(solution.steps):
        if step.formula.symbol == name:
            return step.formula.lhs_latex or symbol_latex(
                step.formula.symbol
            )  # the book's symbol (the table of symbols)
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
_GIMBAL_BODIES = {
    "outer": ("зовнішньої рамки на її осі", 1),
    "inner": ("внутрішньої рамки на її осі", 2),
    "rotor": ("ротора на осі внутрішньої рамки", 2),
}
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
        from 1), as :func:`gyrolab.teach.typed.answers.symbolic_answers` walks them.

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
        ((_, i, j),) = steps
        words = f"елемент ({i}, {j}) матриці напрямних косинусів"
        if key == "dcm_spherical":
            words += " за теоремою косинусів сферичного трикутника"
        return words, rf"a_{{{i}{j}}} = \cos({names[0][i - 1]}, {names[3][j - 1]})"
    if key == "inertia_about_pole" and shape == ("cell",):
        ((_, i, j),) = steps
        axes = (
            _axis(AXIS_NAMES[_BODY][i - 1])
            if i == j
            else f"{_axis(AXIS_NAMES[_BODY][i - 1])} і {_axis(AXIS_NAMES[_BODY][j - 1])}"
        )
        return (
            f"елемент ({i}, {j}) матриці моментів інерції відносно точки підвісу "
            f"({'вісь' if i == j else 'осі'} {axes})",
            "",
        )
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


# --------------------------------------------------------------------- the name of a variant


def variant_label(task: Task, variant: str) -> str:
    """The task's own name of a variant (``"варіант 7"``, ``"4: Земля, n = 60 000 об/хв"``, ``"Марс"``), as a reader
    reads it: its TeX and subscripts in Unicode (:func:`gyrolab.core.notation.tex.plain_text`).

    >>> from gyrolab import get_task
    >>> variant_label(get_task("1.1"), "mars"), variant_label(get_task("2.12"), "7")
    ('Марс', 'варіант 7')
    """
    return plain_text(task.variant_labels.get(variant, variant))


#: A label that starts with its variant's number («4: Земля, 90°») or a fresh variant's id («ф7: J = …»).
_NUMBERED = re.compile(r"(?P<number>ф?\d+): (?P<rest>.+)", re.DOTALL)


def variant_value(variant: str, label: str) -> str:
    """A variant after «Варіант:», from its id and its label: ``7``, ``4 (Земля, n = 60 000 об/хв)``, ``Марс``,
    ``єдиний`` — never «Варіант: варіант 7» nor «Варіант: 4: Земля…».

    >>> [
    ...     variant_value(v, l)
    ...     for v, l in (("7", "варіант 7"), ("4", "4: Земля, 90°"), ("mars", "Марс"), ("1", "єдиний варіант"))
    ... ]
    ['7', '4 (Земля, 90°)', 'Марс', 'єдиний']
    """
    if label == f"варіант {variant}":
        return variant
    if label == "єдиний варіант":
        return "єдиний"
    found = _NUMBERED.fullmatch(label)
    if found and found["number"] == variant:
        return f"{variant} ({found['rest']})"
    return label


def variant_phrase(variant: str, label: str) -> str:
    """A variant inside a sentence: «варіант 7», «варіант 4 (Земля, 90°)», «варіант «Марс»», «єдиний варіант».

    >>> [
    ...     variant_phrase(v, l)
    ...     for v, l in (("7", "варіант 7"), ("4", "4: Земля, 90°"), ("mars", "Марс"), ("1", "єдиний варіант"))
    ... ]
    ['варіант 7', 'варіант 4 (Земля, 90°)', 'варіант «Марс»', 'єдиний варіант']
    """
    value = variant_value(variant, label)
    if value == "єдиний":
        return "єдиний варіант"
    numbered = variant.isdigit() or (variant[:1] == "ф" and variant[1:].isdigit())  # «ф7»: a fresh variant
    return f"варіант {value}" if value.startswith(variant) and numbered else f"варіант «{value}»"


def variant_title(task: Task, variant: str) -> str:
    """A variant after a task's number in a title: «варіант 7», «варіант 2 (Місяць, n = 30 000 об/хв)», a name as it
    is («суцільна куля»).

    >>> from gyrolab import get_task
    >>> (
    ...     variant_title(get_task("2.12"), "7"),
    ...     variant_title(get_task("4.1"), "2"),
    ...     variant_title(get_task("1.3"), "solid_ball"),
    ... )
    ('варіант 7', 'варіант 2 (Місяць, n = 30 000 об/хв)', 'суцільна куля')
    """
    value = variant_value(variant, variant_label(task, variant))
    return f"варіант {value}" if value == variant or value.startswith(f"{variant} (") else value


#: What a symbolic solution was given, where its task's variants have no :class:`~gyrolab.core.task.Given` data
#: (task 2.7: a point's coordinates in the body frame and the axis of the body's rotation): key → the words before
#: the value.
_SYMBOLIC_GIVEN = {"r": "r = ", "axis": "ω ∥ "}


def _given_texts(solution: Solution) -> dict:
    """A solution's given data as a reader reads them, ``key → text``: ``{"T": "T = 6 с", …}``."""
    texts = {g.symbol: g.text() for g in solution.given}
    if texts:
        return texts
    for key, words in _SYMBOLIC_GIVEN.items():
        value = solution.symbolic.get(key)
        if value is None:
            continue
        if hasattr(value, "tolist"):  # a column of coordinates (a sympy Matrix)
            value = "(" + ", ".join(expression_text(x) for row in value.tolist() for x in row) + ")"
        texts[key] = words + (value if isinstance(value, str) else expression_text(value))
    return texts


def variant_names(task: Task, solve=None) -> dict:
    """Each variant of ``task`` as its switch names it: its number and what distinguishes it from the others, every
    name unique in the task.

    A variant's :func:`variant_value` stands where it is unique and says more than the bare number; otherwise the
    given data that differ between the variants it could be taken for are added — between all the variants for a
    bare number («2» → «2 (m = 2,5 т, …, T = 1 хв)»), between the ones of the same name for a name shared
    («Місяць, 90°» twice: the moment that differs).  ``solve(variant)`` gives a variant's solution
    (``task.solve`` by default).

    >>> from gyrolab import get_task
    >>> variant_names(get_task("2.8"))["2"]
    '2 (m = 2,5\xa0т, r = 0,6\xa0м, n = 3000\xa0об/хв, l = 2\xa0м, T = 1\xa0хв)'
    >>> variant_names(get_task("1.1"))["mars"], variant_names(get_task("2.14"))
    ('Марс', {'1': 'єдиний'})
    >>> variant_names(get_task("2.10"))["6"]
    '6 (Місяць, 90°; H = 0,4\xa0Н·м·с)'

    Raises
    ------
    ValueError
        If two variants stay alike even with their data (two rows of a table that are the same).
    """
    solve = solve or task.solve
    base = {v: variant_value(v, variant_label(task, v)) for v in task.variants}
    alike: dict = {}  # variants by their names without their numbers («Місяць, 90°»)
    for v in task.variants:
        label = variant_label(task, v)
        found = _NUMBERED.fullmatch(label)
        alike.setdefault(found["rest"] if found and found["number"] == v else base[v], []).append(v)
    rest = {v: key for key, group in alike.items() for v in group}
    plain = [v for v, name in base.items() if name == v]
    unclear = set(plain) | {v for group in alike.values() if len(group) > 1 for v in group}
    if not unclear:
        return base
    texts = {v: _given_texts(solve(v)) for v in task.variants}

    def differing(v, among):
        keys = list(dict.fromkeys(k for u in among for k in texts[u]))
        return [texts[v][k] for k in keys if k in texts[v] and len({texts[u].get(k) for u in among}) > 1]

    names = dict(base)
    for v in task.variants:
        if v not in unclear:
            continue
        data = differing(v, task.variants if v in plain else alike[rest[v]])
        if data:
            names[v] = f"{v} ({', '.join(data)})" if v in plain else f"{base[v][:-1]}; {', '.join(data)})"
    seen: dict = {}  # what each name says beside the variant's number: that must tell the variants apart
    for v, name in names.items():
        said = name[len(v) + 2 : -1] if name.startswith(f"{v} (") and name.endswith(")") else "" if name == v else name
        if said in seen:
            raise ValueError(
                f"task {task.id}: variants {seen[said]!r} and {v!r} are both named {said!r} beside their numbers"
            )
        seen[said] = v
    return names
