"""Chapter 3: composing the equations of motion — tasks 3.1–3.6 as tasks of the spine, with their views.

The mechanics is in :mod:`gyrolab.bodies` (dynamic quantities of bodies on a frame chain) and
:mod:`gyrolab.lagrange` (Lagrange, Gilbert, the moment law, Euler–Ishlinsky, dimension checks);
this module gives each task its variants, a solver returning a :class:`~gyrolab.task.Solution`
with symbolic results, and a Markdown view for the notebook.  Solutions are cached: a
derivation is done once per variant, not on every redraw, and kept on disk between sessions
(:mod:`gyrolab.cache`).

Examples
--------
>>> from gyrolab import get_task
>>> s = get_task("3.4").solve("3")
>>> s.labels["agree"]
'так'
>>> get_task("3.5").variant_labels["2"]
'кути Ейлера ψ, ϑ, φ (послідовність ξ → η1 → ξ2), вертикаль ξ'
"""
from __future__ import annotations

from functools import partial

import sympy as sp

from .cache import disk_cached
from .display import CachedView
from .rotation_views import sequence_latex
from .rotations import AXIS_NAMES, FRAME_NAMES, GIMBAL_AXIS_NAMES
from .task import Solution, Task, symbolic_solver

__all__ = ["TASKS", "BodyQuantitiesView", "EquationsView"]

_FRAME_TITLES = {0: "нерухомі осі", 1: "осі першої проміжної системи", 2: "супутні осі", 3: "осі тіла"}


def _sequence_labels() -> dict:
    """The labels of task 2.1's variants (the sequences of table 2.2), which tasks 3.1–3.4 reuse."""
    from .rotation_views import TASKS as rotation_tasks

    return dict(next(t for t in rotation_tasks if t.id == "2.1").variant_labels)


@disk_cached  # in memory, Task.solve keeps each variant's solution
def _solve_bodies(task_id: str, variant: str) -> Solution:
    from . import bodies

    if task_id == "3.1":
        r = bodies.task_3_1(int(variant))
        symbolic = {"sequence": r["system"].chain, "Q": r["Q"], "K": r["K"], "T": r["T"]}
    elif task_id == "3.2":
        r = bodies.task_3_2(int(variant), vertical=1)
        chain = r["system"].chain
        # Π for the other vertical axes of table 2.1: only the potential energy changes
        potential = {v: bodies.symmetric_top(chain, offset=bodies.OFFSET, vertical=v, up=True).potential_energy() for v in (2, 3)}
        symbolic = {
            "sequence": chain, "Q": r["Q"], "K": r["K"], "T": r["T"],
            "Pi": {1: r["Pi"], **potential}, "inertia_about_pole": r["inertia_about_pole"],
        }
    else:
        r = bodies.task_3_3()
        symbolic = {"sequence": r["system"].chain, "K": {"outer": r["K2"], "inner": r["K1"], "rotor": r["K"]}, "T": r["T"]}
    return Solution(task_id, variant, (), (), {}, {}, symbolic)


@disk_cached  # in memory, Task.solve keeps each variant's solution
def _solve_equations(task_id: str, variant: str) -> Solution:
    from . import lagrange

    if task_id == "3.4":
        r = lagrange.task_3_4(int(variant))
        methods = {"fixed": r["fixed"], "companion": r["companion"], "rotor": r["rotor"], "lagrange": r["lagrange"]}
    elif task_id == "3.5":
        sequence, angles = _GYROPENDULUM_VARIANTS[variant][:2]
        r = lagrange.task_3_5(sequence, vertical=1, up=True, angles=sp.symbols(angles))
        r["agree"] = {"Жильбер = закон моментів": r["agree"]}
        methods = {"gilbert": r["gilbert"], "moment_law": r["moment_law"], "spin_form": r["spin_form"]}
    else:
        r = lagrange.task_3_6()
        methods = {"euler_ishlinsky": r["euler_ishlinsky"], "moment_law": r["moment_law"], "lagrange": r["lagrange"], "reduced": r["reduced"]}
    agree = all(r["agree"].values())
    symbolic = {"sequence": r["system"].chain, "methods": methods, "agree": r["agree"]}
    if "inertias" in r:
        symbolic["inertias"] = r["inertias"]
    return Solution(task_id, variant, (), (), {}, {"agree": "так" if agree else "ні"}, symbolic)


#: Task 3.5: two ways of setting the angles (the formula sheet's two forms), each with ξ vertical.
_GYROPENDULUM_VARIANTS = {
    "1": (6, "delta_1 delta_2 varphi", "кути осциляції δ₁, δ₂, φ"),
    "2": (3, "psi vartheta varphi", "кути Ейлера ψ, ϑ, φ"),
}


def _method_title(key: str) -> str:
    return {
        "fixed": "закон моментів у нерухомих осях ξηζ", "companion": "закон моментів у супутніх осях ξ₂η₂ζ₂",
        "rotor": "закон моментів в осях ротора xyz", "lagrange": "рівняння Лагранжа другого роду",
        "gilbert": "рівняння Жильбера", "moment_law": "закон моментів", "spin_form": "через власний кінетичний момент H",
        "euler_ishlinsky": "метод Ейлера–Ішлинського", "reduced": "через J₁, J₂, J₃ (4.4) і H",
    }[key]


def _vector_latex(vector, names) -> str:
    from .bodies import dotted

    rows = r" \\ ".join(f"{n} &: {sp.latex(dotted(e))}" for n, e in zip(names, vector))
    return rf"\begin{{aligned}} {rows} \end{{aligned}}"


class BodyQuantitiesView(CachedView):
    """Tasks 3.1–3.3: momentum and angular momentum projections, kinetic (and potential) energy."""

    def _markdown(self) -> str:
        from .bodies import dotted

        s = self.solution.symbolic
        gimbal = self.task.id == "3.3"
        names = GIMBAL_AXIS_NAMES if gimbal else AXIS_NAMES
        frames = ("c", "2", "1", "r") if gimbal else FRAME_NAMES
        lines = [f"**Задача {self.task.id}, {self.task.variant_labels[self.solution.variant]}**", "",
                 f"$$ {sequence_latex(s['sequence'], names, frames)} $$", ""]
        if gimbal:
            for key, frame, what in (("outer", 1, "зовнішньої рамки на її осі"), ("inner", 2, "внутрішньої рамки на її осі"), ("rotor", 2, "ротора на осі внутрішньої рамки")):
                lines += [f"Кінетичний момент {what}:", "", f"$$ {_vector_latex(s['K'][key], names[frame])} $$", ""]
        else:
            for frame, vector in s["K"].items():
                lines += [f"Кінетичний момент (відносно точки підвісу), {_FRAME_TITLES[frame]}:", "", f"$$ {_vector_latex(vector, names[frame])} $$", ""]
            if any(e != 0 for v in s["Q"].values() for e in v):
                for frame, vector in s["Q"].items():
                    lines += [f"Імпульс, {_FRAME_TITLES[frame]}:", "", f"$$ {_vector_latex(vector, names[frame])} $$", ""]
            else:
                lines += ["Імпульс дорівнює нулю: центр мас нерухомий (він у точці підвісу).", ""]
        lines += ["Кінетична енергія:", "", f"$$ T = {sp.latex(dotted(s['T']))} $$", ""]
        if "Pi" in s:
            lines += [r"Потенціальна енергія (вісь $l$ — вісь фігури; вертикаль — за таблицею 2.1, вгору):", ""]
            for v, pi in s["Pi"].items():
                lines += [f"$$ \\Pi_{{{names[0][v - 1]}}} = {sp.latex(dotted(pi))} $$"]
            lines.append("")
        return "\n".join(lines)

    def _text(self) -> str:
        from .bodies import dotted

        s = self.solution.symbolic
        return f"Задача {self.task.id}, варіант {self.solution.variant}: T = {sp.sstr(dotted(s['T']))}"


class EquationsView(CachedView):
    """Tasks 3.4–3.6: the equations by each method (derivations collapsed except the first), and whether they agree."""

    def __init__(self, task: Task, solution: Solution, derivations: bool = True):
        super().__init__(task, solution)
        self.derivations = derivations

    def _options(self) -> tuple:
        return (self.derivations,)

    def _markdown(self) -> str:
        s = self.solution.symbolic
        gimbal = self.task.id == "3.6"
        names, frames = (GIMBAL_AXIS_NAMES, ("c", "2", "1", "r")) if gimbal else (AXIS_NAMES, FRAME_NAMES)
        lines = [f"**Задача {self.task.id}, {self.task.variant_labels[self.solution.variant]}**", "",
                 f"$$ {sequence_latex(s['sequence'], names, frames)} $$", ""]
        for key, eom in s["methods"].items():
            lines += [f"***{_method_title(key).capitalize()}***", ""]
            if self.derivations:
                lines.append(eom._repr_markdown_())
            else:
                lines.append(eom._repr_markdown_().split("**" + eom.method + ": система рівнянь**")[-1])
            lines.append("")
        lines += ["*Порівняння способів:*", ""]
        lines += [f"- {name}: {'збігаються' if ok else 'НЕ збігаються'}" for name, ok in s["agree"].items()]
        lines.append("- розмірність кожного члена кожного рівняння перевірено системою одиниць: Н·м")
        return "\n".join(lines)

    def _text(self) -> str:
        s = self.solution.symbolic
        return f"Задача {self.task.id}, варіант {self.solution.variant}: " + ", ".join(f"{k}: {v}" for k, v in s["agree"].items())


def _task(task_id, title_uk, variants, labels, solver, quantities) -> Task:
    return Task(id=task_id, title_uk=title_uk, variants=variants, variant_labels=labels, solver=solver, quantities=quantities)


_TWELVE = tuple(str(v) for v in range(1, 13))


def _tasks() -> tuple[Task, ...]:
    labels = _sequence_labels()
    single = {"1": "карданів підвіс задачі 2.5"}
    pendulum = {v: f"{name} (послідовність {labels[str(seq)].split(': ')[1]}), вертикаль ξ" for v, (seq, _, name) in _GYROPENDULUM_VARIANTS.items()}
    bodies_q = ()  # symbolic results only: Solution.symbolic holds K, Q, T (and Π)
    eq_q = ()  # the equations are symbolic results; labels["agree"] records our own cross-check
    return (
        _task("3.1", "Зрівноважене симетричне тіло: імпульс, кінетичний момент, енергія", _TWELVE, labels, symbolic_solver("3.1", partial(_solve_bodies, "3.1")), bodies_q),
        _task("3.2", "Тіло зі зміщеним центром мас: кінетичний момент, T і Π", _TWELVE, labels, symbolic_solver("3.2", partial(_solve_bodies, "3.2")), bodies_q),
        _task("3.3", "Гіроскоп у кардановому підвісі: кінетичні моменти і T", ("1",), single, symbolic_solver("3.3", partial(_solve_bodies, "3.3")), bodies_q),
        _task("3.4", "Рівняння зрівноваженого симетричного гіроскопа чотирма способами", _TWELVE, labels, symbolic_solver("3.4", partial(_solve_equations, "3.4")), eq_q),
        _task("3.5", "Рівняння гіромаятника: Жильбер і закон моментів", tuple(_GYROPENDULUM_VARIANTS), pendulum, symbolic_solver("3.5", partial(_solve_equations, "3.5")), eq_q),
        _task("3.6", "Рівняння гіроскопа в кардановому підвісі трьома способами", ("1",), single, symbolic_solver("3.6", partial(_solve_equations, "3.6")), eq_q),
    )


TASKS = _tasks()


# --- text errata found while deriving chapter 3's equations -------------------------------------------
from .errata import register_text_check  # noqa: E402


@register_text_check("T-sheet-GM-oscillation")
def _check_sheet_gyropendulum_oscillation() -> str:
    from .formula_sheet import comparison

    c = comparison("ГМ, кути осциляції")
    assert c.verdict == "differs" and c.checks["differ"] == [2] and not c.checks["sign_conventions_matching"], c
    assert c.checks["power_ours"] == 0 and c.checks["power_sheet"] != 0, c.checks
    return (
        f"аркуш − наше (рівняння 2) = {sp.sstr(c.checks['difference'][0])}; потужність гіроскопічних членів: "
        f"за аркушем {sp.sstr(c.checks['power_sheet'])}, у нас {c.checks['power_ours']}; жодна зміна знаків δ₁, δ₂, H не дає рівнянь аркуша"
    )
