"""Views of chapter 2's kinematics: the DCM two ways, angular velocities, the gimbal chain, a moving point.

Each view takes a task and one variant's solution (:mod:`gyrolab.course.chapter2`) and typesets it as Markdown
with LaTeX for the notebook and the built book, and as plain text (its ``repr``) for nbval and the CLI.

Examples
--------
>>> from gyrolab.mechanics.rotations import KRYLOV
>>> from gyrolab.course.chapter2.formulas import book_krylov_matrix
>>> MatrixComparison("Крилов", KRYLOV.dcm, book_krylov_matrix(), "(2.20)").differing
[(1, 2), (2, 1), (2, 2), (3, 1), (3, 2)]
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.notation.expressions import expression_latex, expression_text
from gyrolab.core.notation.tex import plain_text, subscript
from gyrolab.course.chapter2.derivations import GIMBAL_FRAMES, methods_agree
from gyrolab.course.registry import get_task
from gyrolab.mechanics.rotations import (
    AXIS_NAMES,
    FRAME_NAMES,
    GIMBAL,
    GIMBAL_AXIS_NAMES,
    RotationSequence,
    SphericalPicture,
    trig_zeros,
)
from gyrolab.present.base import MarkdownView, TaskView, markdown_table
from gyrolab.present.rendering import Rendering

__all__ = [
    "sequence_latex",
    "spherical_cosine",
    "dcm_checks_table",
    "DcmView",
    "AngularVelocityView",
    "GimbalRatesView",
    "MatrixComparison",
    "PointKinematicsView",
    "PointKinematicsTable",
]


def sequence_latex(seq: RotationSequence, names=AXIS_NAMES, frames=FRAME_NAMES) -> str:
    """The book's arrow notation: S →(α, ξ) T →(β, ζ₁) K →(γ, η₂) P."""
    parts = [frames[0]]
    for k, (axis, angle) in enumerate(zip(seq.axes, seq.angles)):
        parts.append(rf"\xrightarrow[{names[k][axis - 1]}]{{{sp.latex(angle)}}} {frames[k + 1]}")
    return " ".join(parts)


def dcm_table_latex(A: sp.Matrix, rows: int = 0, cols: int = 3, names=AXIS_NAMES, frames=FRAME_NAMES) -> str:
    """A DCM as the book's table: the rows labelled by the axes of frame ``rows``, the columns by ``cols``."""
    head = " & ".join(names[cols])
    body = r" \\ ".join(
        names[rows][i] + " & " + " & ".join(expression_latex(A[i, j]) for j in range(3)) for i in range(3)
    )
    return rf"\begin{{array}}{{c|ccc}} A^{{{frames[rows]}{frames[cols]}}} & {head} \\ \hline {body} \end{{array}}"


class DcmView(TaskView):
    """Task 2.1 for one sequence: the elementary matrices, their product,
    and the spherical method element by element."""

    def _markdown(self) -> str:
        seq = self.solution.symbolic["sequence"]
        picture = self.solution.symbolic["picture"]
        A = self.solution.symbolic["dcm"]
        names = self.solution.symbolic.get("names", AXIS_NAMES)
        frames = self.solution.symbolic.get("frames", FRAME_NAMES)
        lines = [
            f"**Задача {self.solution.task_id}, варіант {self.solution.variant}: послідовність {seq.label}**",
            "",
            f"$$ {sequence_latex(seq, names, frames)} $$",
            "",
        ]
        lines += ["*Матричний спосіб* (2.9): матриці окремих поворотів і їх добуток", ""]
        for k, E in enumerate(seq.frame_dcms()):
            lines.append(f"$$ {dcm_table_latex(E, k, k + 1, names, frames)} $$")
        lines += ["", f"$$ {dcm_table_latex(A, names=names, frames=frames)} $$", ""]
        lines += ["*Спосіб сферичного трикутника* (2.10): кожен косинус окремо", ""]
        for i in range(3):
            for j in range(3):
                lines.append(f"- {spherical_line(picture, (0, i + 1), (3, j + 1))}")
        lines += ["", _dcm_verdict(self.solution.labels)]
        return "\n".join(lines)

    def _text(self) -> str:
        seq = self.solution.symbolic["sequence"]
        frames = self.solution.symbolic.get("frames", FRAME_NAMES)
        dcm = plain_text(f"$A^{{{frames[0]}{frames[3]}}}$")
        return (
            f"Задача {self.solution.task_id}, варіант {self.solution.variant}, послідовність {seq.label}: "
            f"{dcm} = {expression_text(self.solution.symbolic['dcm'])}. {_dcm_verdict(self.solution.labels, text=True)}"
        )


def _dcm_verdict(labels, text: bool = False) -> str:
    """What tasks 2.1, 2.3 and 2.5 found, as a sentence (never a «так»/«ні» report): Markdown, or plain ``text``."""
    agree, orthogonal = labels["methods_agree"] == "так", labels["orthogonal"] == "так"
    if agree and orthogonal:
        conditions = "A·Aᵀ = E, det A = 1" if text else r"$A A^T = E$, $\det A = 1$"
        return (
            f"Обидва способи дають ту саму матрицю, і вона задовольняє умови ортогональності (2.6)–(2.8): {conditions}."
        )
    first = "Обидва способи дають ту саму матрицю." if agree else "СПОСОБИ ДАЮТЬ РІЗНІ МАТРИЦІ."
    second = (
        "Вона задовольняє умови ортогональності (2.6)–(2.8)."
        if orthogonal
        else "МАТРИЦЯ НЕ ЗАДОВОЛЬНЯЄ УМОВ ОРТОГОНАЛЬНОСТІ (2.6)–(2.8)."
    )
    return f"{first} {second}"


def _dotted(expr):
    """α(t) → α and dα/dt → α̇, for display."""
    derivs = {d: sp.Symbol(rf"\dot{{{sp.latex(sp.Symbol(d.expr.func.__name__))}}}") for d in expr.atoms(sp.Derivative)}
    expr = expr.xreplace(derivs)
    funcs = {f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef)}
    return expr.xreplace(funcs)


class AngularVelocityView(TaskView):
    """Task 2.2 for one sequence: ω projected on S, on the second intermediate frame K and on P."""

    def _markdown(self) -> str:
        seq = self.solution.symbolic["sequence"]
        lines = [
            f"**Задача {self.solution.task_id}, варіант {self.solution.variant}: послідовність {seq.label}**",
            "",
            f"$$ {sequence_latex(seq)} $$",
            "",
        ]
        for frame, omega in self.solution.symbolic["omega"].items():
            names = AXIS_NAMES[frame]
            comps = r" \\ ".join(rf"\omega_{{{names[i]}}} &= {expression_latex(_dotted(omega[i]))}" for i in range(3))
            lines += [
                f"На осі системи {FRAME_NAMES[frame]}:",
                "",
                rf"$$ \begin{{aligned}} {comps} \end{{aligned}} $$",
                "",
            ]
        return "\n".join(lines)

    def _text(self) -> str:
        om = self.solution.symbolic["omega"]
        return (
            f"Задача {self.solution.task_id}, варіант {self.solution.variant}: кутова швидкість на осі системи "
            f"{FRAME_NAMES[3]} ω = {expression_text(sp.Matrix(om[3]))}"
        )


class GimbalRatesView(TaskView):
    """Task 2.6: the angular velocities of the outer gimbal, the inner gimbal and the rotor."""

    def _markdown(self) -> str:
        lines = [
            "**Задача 2.6: кутові швидкості в кардановому підвісі** (основа нерухома)",
            "",
            f"$$ {sequence_latex(GIMBAL, GIMBAL_AXIS_NAMES, GIMBAL_FRAMES)} $$",
            "",
        ]
        for title, (omega, frame) in self.solution.symbolic["rates"].items():
            names = GIMBAL_AXIS_NAMES[frame]
            comps = r" \\ ".join(rf"\omega_{{{names[i]}}} &= {expression_latex(_dotted(omega[i]))}" for i in range(3))
            lines += [f"Кутова швидкість {title}:", "", rf"$$ \begin{{aligned}} {comps} \end{{aligned}} $$", ""]
        return "\n".join(lines)

    def _text(self) -> str:
        return "; ".join(
            f"кутова швидкість {t}: {expression_text(sp.Matrix(w))}"
            for t, (w, _) in self.solution.symbolic["rates"].items()
        )


class MatrixComparison(MarkdownView):
    """Our DCM beside a printed one, with the elements that differ marked."""

    def __init__(self, title: str, ours: sp.Matrix, printed: sp.Matrix, printed_label: str):
        self.title, self.ours, self.printed, self.printed_label = title, ours, printed, printed_label
        self.differing = [(i // 3 + 1, i % 3 + 1) for i, zero in enumerate(trig_zeros(ours - printed)) if not zero]

    def _markdown(self) -> str:
        verdict = (
            "збігаються"
            if not self.differing
            else "різняться в елементах " + ", ".join(f"$a_{{{i}{j}}}$" for i, j in self.differing)
        )
        return "\n".join(
            [
                f"**{self.title}**: наша матриця і надрукована {self.printed_label} {verdict}.",
                "",
                f"$$ {dcm_table_latex(self.ours)} $$",
                "",
                f"$$ {dcm_table_latex(self.printed).replace('A^{SP}', 'A^{SP}_{' + self.printed_label + '}')} $$",
            ]
        )

    def _text(self) -> str:
        verdict = (
            "збігаються"
            if not self.differing
            else "різняться в елементах " + ", ".join(f"a{subscript(i)}{subscript(j)}" for i, j in self.differing)
        )
        return f"{self.title}: наша матриця і надрукована {self.printed_label} {verdict}"


class PointKinematicsTable(TaskView):
    """All variants of task 2.7: r, v and w in the body axes (the rule (2.11)); the static book's listing."""

    def __init__(self, task):
        super().__init__(task, None)

    @property
    def solutions(self) -> list:
        return [self.task.solve(v) for v in self.task.variants]

    def _markdown(self) -> str:
        vec = lambda m: ",\\ ".join(expression_latex(e) for e in m)  # noqa: E731
        rows = [
            [
                s.variant,
                f"$\\omega\\,\\mathbf{{{s.symbolic['axis']}}}^0$",
                *(f"$({vec(s.symbolic[key])})$" for key in ("r", "velocity", "acceleration")),
            ]
            for s in self.solutions
        ]
        return markdown_table(
            ["варіант", "$\\boldsymbol\\omega$", "$\\mathbf r$", "$\\mathbf v$", "$\\mathbf w$"], rows, escape=False
        )

    def _text(self) -> str:
        return "\n".join(
            f"варіант {s.variant}: v = {expression_text(sp.Matrix(s.symbolic['velocity']))}" for s in self.solutions
        )


class PointKinematicsView(TaskView):
    """Task 2.7 for one variant: the point's motion, the formulas, and the projections with their parts."""

    def _markdown(self) -> str:
        s = self.solution.symbolic
        vec = lambda m: r"\begin{pmatrix}" + r" \\ ".join(expression_latex(sp.factor(e)) for e in m) + r"\end{pmatrix}"  # noqa: E731
        lines = [
            f"**Задача 2.7, варіант {self.solution.variant}**: "
            f"$\\mathbf r = {vec(s['r'])}$, $\\boldsymbol\\omega = \\omega\\,\\mathbf{{{s['axis']}}}^0$ (стала)",
            "",
            r"$$ \mathbf v = \underbrace{\tfrac{\tilde d\mathbf r}{dt}}_{\text{відносна}} + "
            r"\underbrace{\boldsymbol\omega\times\mathbf r}_{\text{переносна}} = "
            + vec(s["v_rel"])
            + " + "
            + vec(s["v_tr"])
            + " = "
            + vec(s["velocity"])
            + " $$",
            "",
            r"$$ \mathbf w = \underbrace{\tfrac{\tilde d^2\mathbf r}{dt^2}}_{\text{відносне}} + "
            r"\underbrace{\boldsymbol\omega\times(\boldsymbol\omega\times\mathbf r)}_{\text{переносне}} + "
            r"\underbrace{2\boldsymbol\omega\times\tfrac{\tilde d\mathbf r}{dt}}_{\text{коріолісове}} = "
            + vec(s["acceleration"])
            + " $$",
            "",
            _point_verdict(methods_agree(self.solution.variant), self.solution.labels["parts_add_up"] == "так"),
        ]
        return "\n".join(lines)

    def _text(self) -> str:
        s = self.solution.symbolic
        return (
            f"Задача 2.7, варіант {self.solution.variant}: v = {expression_text(sp.Matrix(s['velocity']))}, "
            f"w = {expression_text(sp.Matrix(s['acceleration']))}"
        )


def _point_verdict(direct: bool, parts: bool) -> str:
    """What task 2.7 found, as a sentence."""
    if direct and parts:
        return (
            "Пряме диференціювання в нерухомій системі (п. 2.3.2) дає той самий результат, а три частини "
            "прискорення в сумі дають повне."
        )
    return " ".join(
        (
            "Пряме диференціювання в нерухомій системі (п. 2.3.2) дає той самий результат."
            if direct
            else "ПРЯМЕ ДИФЕРЕНЦІЮВАННЯ (п. 2.3.2) ДАЄ ІНШИЙ РЕЗУЛЬТАТ.",
            "Три частини прискорення в сумі дають повне."
            if parts
            else "ТРИ ЧАСТИНИ ПРИСКОРЕННЯ НЕ ДАЮТЬ У СУМІ ПОВНОГО.",
        )
    )


def spherical_steps(picture: SphericalPicture, a, b) -> tuple[str, list[str], str]:
    """How the spherical method finds cos(a, b), in parts: the cosine's name, the formulas of its steps (the triangle,
    its sides and angle, the law of cosines with the cosine found; or the one equation of an axis met twice or of two
    axes in one plane) and a remark in words ("" or «та сама вісь» …), each formula LaTeX
    (:meth:`~gyrolab.mechanics.rotations.SphericalPicture.explain` gives the parts)."""
    e = picture.explain(a, b)
    P = picture.names[a[0]][a[1] - 1] if isinstance(a, tuple) else picture.name(e["p"])
    Q = picture.names[b[0]][b[1] - 1] if isinstance(b, tuple) else picture.name(e["q"])
    head = rf"\cos({P},{Q})"
    if e["kind"] == "same":
        return head, [rf"{head} = 1"], "та сама вісь"
    if e["kind"] == "frame":
        return head, [rf"{head} = 0"], "дві осі однієї системи"
    if e["kind"] == "plane":
        cosine = rf"{head} = \cos\left({expression_latex(e['arc'])}\right) = {expression_latex(sp.expand(e['cos']))}"
        return head, [cosine], f"обидві в площині повороту {e['plane']}"
    X = picture.name(e["x"])
    return (
        head,
        [
            rf"\triangle\, {P}\!-\!{X}\!-\!{Q}",
            rf"b = {expression_latex(e['b'])}",
            rf"c = {expression_latex(e['c'])}",
            rf"\cos A = {expression_latex(e['cos_A'])}",
            rf"\cos b\cos c + \sin b \sin c \cos A = {expression_latex(sp.expand(e['cos']))}",
        ],
        "",
    )


def spherical_explanation(picture: SphericalPicture, a, b) -> str:
    """How the spherical method finds cos(a, b), in one line of LaTeX with Ukrainian words (a display formula:
    :func:`spherical_steps` gives its parts)."""
    head, steps, remark = spherical_steps(picture, a, b)
    if remark:
        return rf"{steps[0]} \quad\text{{({remark})}}"
    return rf"{head}:\ {steps[0]},\ {steps[1]},\ {steps[2]},\ {steps[3]};\ {steps[4]}"


def spherical_line(picture: SphericalPicture, a, b) -> str:
    """How the spherical method finds cos(a, b), as a line of Markdown in three inline formulas (the triangle; its
    sides and angle; the law of cosines with the cosine found), so that the line wraps between them on a phone and on
    paper instead of scrolling or shrinking as one formula would (sheet 35 of the printed book set them at 3-4 pt)."""
    head, steps, remark = spherical_steps(picture, a, b)
    if remark:
        return f"${steps[0]}$ ({remark})"
    triangle, b_side, c_side, angle, law = steps
    return rf"${head}:\ {triangle}$, ${b_side},\ {c_side},\ {angle}$; ${law}$"


def spherical_cosine(picture: SphericalPicture, a, b) -> Rendering:
    """How the spherical method finds cos(a, b), typeset: what a notebook shows (:func:`spherical_explanation`
    gives the LaTeX); its plain text, for nbval and the command line, is the cosine found.

    >>> from gyrolab.mechanics.rotations import EULER
    >>> spherical_cosine(SphericalPicture(EULER), (0, 3), (3, 3))
    спосіб сферичного трикутника: cos(ζ, z) = −sin ψ sin φ + cos ψ cos φ cos ϑ
    """
    e = picture.explain(a, b)
    P = picture.names[a[0]][a[1] - 1] if isinstance(a, tuple) else picture.name(e["p"])
    Q = picture.names[b[0]][b[1] - 1] if isinstance(b, tuple) else picture.name(e["q"])
    axes = ", ".join(plain_text(f"${name}$") for name in (P, Q))
    return Rendering(
        {
            "text/markdown": f"$$\n{spherical_explanation(picture, a, b)}\n$$",
            "text/plain": f"спосіб сферичного трикутника: cos({axes}) = {expression_text(sp.expand(e['cos']))}",
        }
    )


def dcm_checks_table(task_id: str) -> str:
    """Tasks 2.1 and 2.3: each variant's sequence and whether the two methods agree and the matrix is orthogonal.

    >>> print(dcm_checks_table("2.3").splitlines()[1])
          1          1-3-2                 так           так
    """
    task = get_task(task_id)
    lines = ["варіант  послідовність  способи збігаються  ортогональна"]
    for v in task.variants:
        s = task.solve(v)
        lines.append(
            f"{v:>7}  {s.symbolic['sequence'].label:>13}  {s.labels['methods_agree']:>18}  {s.labels['orthogonal']:>12}"
        )
    return "\n".join(lines)
