"""A self-check box for students: type an answer, press «Перевірити», read the verdict.

:class:`SelfCheck` is the ipywidgets front end (Ukrainian messages) of
:func:`gyrolab.teach.answer_check.check_answer`, which reads and judges what was typed (a number
with its unit, a word or a symbolic expression, with bounded cost); an exception while checking is
shown in the widget and re-raised, never swallowed.  :func:`check_answer` and
:func:`checkable_answers` are re-exported here, so that ``from gyrolab.teach.selfcheck import
self_check, check_answer`` (what the student edition's notebooks write) keeps working.

Examples
--------
>>> box = self_check("2.12", variant="1", quantity="f")
>>> box.text.value = "833 Гц"
>>> box.result.ok, box.result.message
(True, 'Правильно (з точністю відповіді книги: до 1 Гц).')
>>> check_answer("2.1", "1", "dcm[1,2]", "-sin(β)").ok
True
"""
from __future__ import annotations

import html

import ipywidgets as widgets
from IPython.display import HTML

from gyrolab.core.task import Task
from gyrolab.course.registry import get_task
from gyrolab.present.widgets import show_error
from gyrolab.teach.answer_check import (
    DEFAULT_SIGNIFICANT,
    CheckResult,
    check_answer,
    checkable_answers,
    find_answer,
)
from gyrolab.teach.answers import Answer

__all__ = ["SelfCheck", "self_check", "check_answer", "checkable_answers"]


_COLOURS = {True: "#176b1c", False: "#b00"}


def _task(task_or_id) -> Task:
    return task_or_id if isinstance(task_or_id, Task) else get_task(task_or_id)


class SelfCheck:
    """A self-check box: variant, answer, a text field, a button (or Enter) and the verdict.

    Parameters
    ----------
    task : Task or str
    variant : str, optional
        The variant shown first (the task's first by default).
    quantity : str, optional
        The answer shown first (the first checkable one by default).
    significant : int
        Passed to :func:`check_answer`.

    Examples
    --------
    >>> box = SelfCheck("2.12", variant="1", quantity="f")
    >>> box.text.value = "833 Гц"
    >>> box.check().ok, "Правильно" in box.output.outputs[0]["data"]["text/html"]
    (True, True)
    """

    def __init__(self, task, variant=None, quantity: str | None = None, *, significant: int = DEFAULT_SIGNIFICANT):
        self.task = _task(task)
        self.significant = significant
        self.result: CheckResult | None = None
        self.error: BaseException | None = None
        first = self.task.check_variant(variant if variant is not None else self.task.variants[0])
        self.variant_box = widgets.Dropdown(
            options=[(self.task.variant_labels.get(v, v), v) for v in self.task.variants], value=first, description="Варіант:"
        )
        self.quantity_box = widgets.Dropdown(description="Величина:")
        self.text = widgets.Text(description="Відповідь:", continuous_update=False)
        self.button = widgets.Button(description="Перевірити", button_style="primary")
        self.output = widgets.Output()
        self._fill_quantities(quantity)
        self.widget = widgets.VBox([self.variant_box, self.quantity_box, widgets.HBox([self.text, self.button]), self.output])
        self.variant_box.observe(self._on_variant, names="value")
        self.quantity_box.observe(self._on_quantity, names="value")
        self.button.on_click(lambda _button: self.check())
        self.text.observe(self._on_submit, names="value")  # continuous_update=False: fires on Enter

    def _fill_quantities(self, keep: str | None = None) -> None:
        answers = checkable_answers(self.task, self.variant_box.value)
        options = [(_caption(a), a.name) for a in answers]
        names = [name for _, name in options]
        value = keep if keep in names else (names[0] if names else None)
        if keep is not None and keep not in names:
            find_answer(self.task, self.variant_box.value, keep)  # raises the clear error
        self.quantity_box.options = options
        self.quantity_box.value = value
        self._placeholder()

    def _placeholder(self) -> None:
        answers = {a.name: a for a in checkable_answers(self.task, self.variant_box.value)}
        a = answers.get(self.quantity_box.value)
        if a is None:
            self.text.placeholder = ""
        elif a.kind == "number":
            self.text.placeholder = f"число й одиниця, напр. 1,25 {a.unit_text}".rstrip()
        elif a.kind == "expression":
            self.text.placeholder = "вираз, напр. sin(alpha)*cos(beta)"
        else:
            self.text.placeholder = "слово, напр. як у відповіді книги"

    def _on_variant(self, change) -> None:
        self._fill_quantities(self.quantity_box.value)
        self._clear()

    def _on_quantity(self, change) -> None:
        self._placeholder()
        self._clear()

    def _on_submit(self, change) -> None:
        if change["new"].strip():
            self.check()

    def _clear(self) -> None:
        self.result = None
        self.output.outputs = ()

    def check(self) -> CheckResult:
        """Check the typed answer and show the verdict; an exception is shown and re-raised."""
        try:
            result = check_answer(self.task, self.variant_box.value, self.quantity_box.value, self.text.value, significant=self.significant)
        except Exception as exc:
            self.error = exc
            show_error(self.output, exc)
            raise
        self.error = None
        self.result = result
        self.output.outputs = ()
        mark = "✔" if result.ok else "✘"
        self.output.append_display_data(
            HTML(f'<div class="gl-selfcheck" style="color:{_COLOURS[result.ok]}">{mark} {html.escape(result.message)}</div>')
        )
        return result

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live widget for Jupyter, plus a static note for the built book (which has no kernel)."""
        bundle = dict(self.widget._repr_mimebundle_(include=include, exclude=exclude) or {})
        bundle["text/markdown"] = (
            f"*Самоперевірка відповіді до задачі {self.task.id}: виконайте ноутбук у JupyterLab, "
            "введіть число з одиницею або вираз і натисніть «Перевірити».*"
        )
        return bundle


def _caption(answer: Answer) -> str:
    if answer.kind == "expression":
        return answer.name
    unit = f", {answer.unit_text}" if answer.unit_text else ""
    return f"{answer.label_uk} ({answer.name}{unit})"


def self_check(task_or_id, **kwargs) -> SelfCheck:
    """A :class:`SelfCheck` for a task object or a task number (``self_check("2.12")``)."""
    return SelfCheck(task_or_id, **kwargs)
