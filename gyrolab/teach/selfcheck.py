"""A self-check box for students: type an answer, press «Перевірити», read the verdict.

:class:`SelfCheck` is the ipywidgets front end (Ukrainian messages) of
:func:`gyrolab.teach.typed.judge.judge_answer` (through an :class:`~gyrolab.teach.typed.key.AnswerKey`: the
variant solved once, not on every press), which reads and judges what was typed (a number
with its unit, a word or a symbolic expression, with bounded cost); an exception while checking is
shown in the widget and re-raised, never swallowed.  ``from gyrolab.teach.selfcheck import self_check`` is the
line the student edition and the personal notebooks write; the checking itself is imported from
:mod:`gyrolab.teach.typed.judge` (nothing is re-exported here).

**A personal notebook's self-check** (``self_check("2.12", variant="3", fixed=True,
notebook="chapter2.ipynb")``, the cell ``assign`` writes) shows only the student's variant and records
what the student typed and the verdict *in the notebook itself*, for ``python -m gyrolab grade``.
JupyterLab does not save a widget's state reliably, but it does save cell outputs; so besides the
widget the box shows one more output, with a display id, whose data are the record
(:data:`gyrolab.teach.formats.practical.ANSWERS_MIME` → ``{"format": 1, "task": …, "variant": …, "answers":
{name: {"typed": …, "status": …, "attempts": …}}}``) and a Ukrainian summary as ``text/plain`` (which answers were
checked and the verdicts, never a correct value).  ``attempts`` counts the checks of each answer: every check of a
text other than the one last checked for that answer (pressing «Перевірити» again on the same text, or Enter and the
button together, is one check), kept across a kernel restart by the records and the journal; the teacher sees it in
the gradebook.  Every check updates that output; saving the
notebook keeps it in the ``.ipynb``.  When the cell runs again, the box finds the notebook it runs in — asked of the
Jupyter server (:mod:`gyrolab.teach.kernel_notebook`), so a notebook saved under another name or copied restores its
own answers, never another file's; ``notebook`` is only the last resort, for a kernel no notebook server started —
reads it (as JSON data, nothing executed: :func:`gyrolab.teach.formats.practical.read_notebook_json`) and starts
from the answers its records for this task and variant hold, judged afresh.  Each check is also written at once into
the notebook's journal (:mod:`gyrolab.teach.formats.journal`), so that checks made after the last save survive a
kernel restart.  A notebook that cannot be found restores nothing, and one that cannot be read gives a one-line
Ukrainian note in the widget saying why.  ``box.record`` and ``box.record_bundle`` are the record and the output's
data, with or without a kernel.

Two things the box does for JupyterLab: the verdict is one HTML value (replaced at once, never appended: two checks
in quick succession, a blur's and a click's, once showed two verdicts); and when its kernel restarts or is shut
down, the box of the old kernel greys out, takes no clicks and says to run the cell again (ipywidgets marks a widget
``jupyter-widgets-disconnected`` on a restart; for a shut-down kernel the box reads the toolbar's kernel status; the
box carries its own style for both).  What a saved notebook keeps of the box is :mod:`gyrolab.teach.saving`'s
business.

Examples
--------
>>> box = self_check("2.12", variant="1", quantity="f")
>>> box.text.value = "833 Гц"
>>> box.result.ok, box.result.message
(True, 'Правильно (точність — 1\xa0Гц, як у відповіді практикуму).')
>>> box.key.solution("2.12", "1") is box.key.solution("2.12", "1")  # solved once, however many presses
True

A personal notebook's self-check records what was typed (the variant is fixed: its box shows only it):

>>> box = self_check("2.12", variant="3", fixed=True, notebook="no-such-notebook.ipynb")
>>> box.variant_box.options, box.variant_box.disabled
((('3', '3'),), True)
>>> box.text.value = "833 Гц"
>>> box.record
{'format': 1, 'task': '2.12', 'variant': '3', 'answers': {'f': {'typed': '833 Гц', 'status': 'wrong', 'attempts': 1}}}
>>> box.text.value = "830 Гц"  # Enter: a second check
>>> box.check().ok, box.record["answers"]["f"]["attempts"]  # the button on the same text: no new check
(False, 2)
>>> print(box.record_bundle["text/plain"])
Самоперевірка задачі 2.12, варіант 3: перевірено відповідей — 1 з 2.
  частота нутації (f, Гц): неправильно
  амплітуда нутації (ϑₘ, ″): ще не перевірено
Збережіть блокнот, щоб відповіді залишилися в ньому.
"""

from __future__ import annotations

import html
import math
import os
from pathlib import Path

import ipywidgets as widgets
from IPython.display import display

from gyrolab.core.folders import system_message
from gyrolab.core.notation.numbers import reader_quantity
from gyrolab.present.captions import variant_label, variant_phrase, variant_value
from gyrolab.present.widgets import show_error
from gyrolab.teach.formats.journal import read_checks, write_check
from gyrolab.teach.formats.practical import (
    ANSWERS_MIME,
    FORMAT,
    MAX_ATTEMPTS,
    MAX_TYPED,
    NOTEBOOK_KEY,
    SubmissionError,
    answer_records,
    check_fresh_variant,
    notebook_identity,
    read_notebook_json,
)
from gyrolab.teach.kernel_notebook import notebook_file
from gyrolab.teach.typed.answers import task_of
from gyrolab.teach.typed.fresh import FreshVariant, extend_task, is_fresh
from gyrolab.teach.typed.judge import DEFAULT_SIGNIFICANT, CheckResult, check_significant, example_unit
from gyrolab.teach.typed.key import AnswerKey
from gyrolab.teach.typed.limits import too_long
from gyrolab.teach.typed.verdict import Verdict

__all__ = ["SelfCheck", "self_check"]


_COLOURS = {True: "#176b1c", False: "#b00"}

#: A recording box whose kernel has stopped or restarted: ipywidgets marks each of its views
#: ``jupyter-widgets-disconnected`` on a restart; a kernel shut down (the session left with no kernel) is marked by
#: nobody, so the box also reads JupyterLab's own kernel status, the ``data-status`` of the notebook toolbar's execution
#: indicator («unknown» with no kernel, «dead»).  The box then greys out, takes no clicks and says what to do.
_DEAD = (
    ".gl-selfcheck-box.jupyter-widgets-disconnected",
    ".jp-NotebookPanel:has(.jp-Notebook-ExecutionIndicator:is([data-status='unknown'], [data-status='dead']))"
    " .gl-selfcheck-box",
)
_DISCONNECTED_STYLE = f"""<style>
.gl-selfcheck-box .jupyter-widgets-disconnected::before, .gl-selfcheck-box.jupyter-widgets-disconnected::before
{{content: none; display: none;}}
{", ".join(f"{s} > *" for s in _DEAD)} {{opacity: 0.45; pointer-events: none;}}
{", ".join(f"{s}::after" for s in _DEAD)} {{content: "Ядро цієї самоперевірки зупинено або перезапущено: \\
виконайте клітинку ще раз (Shift+Enter). Збережені перевірки не зникли."; color: #8a5a00; font-weight: bold;
padding: 0.3em 0;}}
</style>"""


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
    fixed : bool
        Show only ``variant`` (a personal notebook's self-check; ``variant`` is then required) and record
        every check in an output of the cell (see the module docstring).
    hints : bool
        False: the verdict without the slip's sentence (:meth:`~gyrolab.teach.typed.judge.CheckResult.said`), where
        the teacher switched hints off (``assign --no-hints``).
    fresh : dict, optional
        The data of a fresh variant («ф7», ``assign --fresh-variants``), as the assignment record keeps them
        (``{"base": "3", "data": {…}}``, :func:`~gyrolab.teach.formats.practical.check_fresh_variant`): the personal
        notebook's cell carries them, and the box judges that variant from them, in the student's kernel.
    notebook : str or os.PathLike, optional
        With ``fixed``: the notebook file holding this cell, relative to the kernel's working folder; the
        answers its records hold for this task and variant are restored.

    Attributes
    ----------
    record : dict or None
        The answers recorded so far (``fixed`` only): ``{"format": 1, "task": …, "variant": …, "answers":
        {name: {"typed": …, "status": …}}}``.
    record_bundle : dict or None
        The data of the record's output: the record under ``ANSWERS_MIME`` and the summary as ``text/plain``.
    note : str or None
        Why the saved answers could not be read (a Ukrainian line the widget shows), or None.

    Raises
    ------
    ValueError
        For ``fixed`` without a variant, or ``notebook`` without ``fixed``.
    TypeError
        For a ``fixed`` that is no bool or a ``notebook`` that is no path.

    Examples
    --------
    >>> box = SelfCheck("2.12", variant="1", quantity="f")
    >>> box.text.value = "833 Гц"
    >>> box.check().ok, "Правильно" in box.verdict.value
    (True, True)
    >>> box.record is None
    True
    >>> SelfCheck("2.12", fixed=True)
    Traceback (most recent call last):
    ...
    ValueError: fixed=True shows one variant only: name it, e.g. self_check("2.12", variant="1", fixed=True)
    """

    def __init__(
        self,
        task,
        variant=None,
        quantity: str | None = None,
        *,
        significant: int = DEFAULT_SIGNIFICANT,
        fixed: bool = False,
        notebook: str | os.PathLike | None = None,
        hints: bool = True,
        fresh: dict | None = None,
    ):
        self.task = task_of(task)
        if fresh is not None:  # a fresh variant of one's own: the book's task with it added, from the cell's data
            if not fixed or not is_fresh(variant):
                raise ValueError(
                    "fresh= describes a fresh variant («ф7»): pass it with that variant and fixed=True, e.g. "
                    f'self_check("{self.task.id}", variant="ф7", fixed=True, fresh={{"base": …, "data": …}})'
                )
            entry = check_fresh_variant(self.task.id, variant, fresh)
            self.task = extend_task(self.task, [FreshVariant.from_record(variant, entry)])
        # each variant solved once, each typed text judged once: a press re-solves nothing
        self.key = AnswerKey(tasks=[self.task])
        if not isinstance(fixed, bool):
            raise TypeError(f"fixed must be True or False, got {type(fixed).__name__} {fixed!r:.80}")
        if fixed and variant is None:
            raise ValueError(
                f'fixed=True shows one variant only: name it, e.g. self_check("{self.task.id}", '
                f'variant="{self.task.variants[0]}", fixed=True)'
            )
        if notebook is not None and not fixed:
            raise ValueError(
                "notebook= restores the answers of one fixed variant: pass fixed=True and the variant as well"
            )
        if notebook is not None and (not isinstance(notebook, (str, os.PathLike)) or not os.fspath(notebook)):
            raise TypeError(
                "notebook must be the notebook's file name, e.g. 'chapter2.ipynb', got "
                f"{type(notebook).__name__} {notebook!r:.80}"
            )
        if not isinstance(hints, bool):
            raise TypeError(f"hints must be True or False, got {type(hints).__name__} {hints!r:.80}")
        self.significant = significant
        self.hints = hints  # False: the verdict without the slip's sentence (the teacher's switch, assign --no-hints)
        self.fixed = fixed
        self.notebook = notebook
        self._where: Path | None = None  # the notebook file found for this kernel (kernel_notebook), when found
        self._owner: dict | None = None  # its owner, as the journal keys it
        self.result: CheckResult | None = None
        self.error: BaseException | None = None
        self.note: str | None = None
        self._answers: dict[str, tuple[str, CheckResult]] | None = {} if fixed else None
        self._attempts: dict[str, int] = {}  # the checks of each recorded answer (see the module docstring)
        self._handle = None  # the record's DisplayHandle, once the box is shown in a kernel
        self._filling = False  # True while the box itself writes the text field (no check then)
        first = self.task.check_variant(variant if variant is not None else self.task.variants[0])
        shown = [first] if fixed else list(self.task.variants)
        self.variant_box = widgets.Dropdown(
            options=[(variant_value(v, variant_label(self.task, v)), v) for v in shown],
            value=first,
            description="Варіант:",
            disabled=fixed,  # «Варіант: 3», «Варіант: 4 (Земля, 90°)»: never «Варіант: варіант 3»
        )
        self.quantity_box = widgets.Dropdown(description="Величина:")
        self.text = widgets.Text(description="Відповідь:", continuous_update=False)
        self.button = widgets.Button(description="Перевірити", button_style="primary")
        # the verdict is one HTML value, replaced at once: an Output widget cleared and appended to in quick succession
        # (a blur's check, then the click's) showed two verdicts at times
        self.verdict = widgets.HTML()
        self.output = widgets.Output()  # an exception while checking, shown as the other widgets show theirs
        self._fill_quantities(quantity)
        children = [
            self.variant_box,
            self.quantity_box,
            widgets.HBox([self.text, self.button]),
            self.verdict,
            self.output,
        ]
        self.warning = widgets.HTML()  # why saved answers were not restored, or a check not written down
        if notebook is not None:
            self._restore()
            self._warn(self.note)
            self._show_saved()
        if fixed:
            children = [widgets.HTML(_DISCONNECTED_STYLE), self.warning, *children]
        self.widget = widgets.VBox(children)
        self.widget.add_class("gl-selfcheck-box")
        self.variant_box.observe(self._on_variant, names="value")
        self.quantity_box.observe(self._on_quantity, names="value")
        self.button.on_click(lambda _button: self.check())
        self.text.observe(self._on_submit, names="value")  # continuous_update=False: fires on Enter

    # ----------------------------------------------------------------- the widget

    def _fill_quantities(self, keep: str | None = None) -> None:
        answers = self.key.checkable(self.task, self.variant_box.value)
        options = [(a.caption, a.name) for a in answers]  # what the student reads: never the internal name
        names = [name for _, name in options]
        value = keep if keep in names else (names[0] if names else None)
        if keep is not None and keep not in names:
            self.key.answer(self.task, self.variant_box.value, keep)  # raises the clear error
        self.quantity_box.options = options
        self.quantity_box.value = value
        self._placeholder()

    def _placeholder(self) -> None:
        answers = {a.name: a for a in self.key.checkable(self.task, self.variant_box.value)}
        a = answers.get(self.quantity_box.value)
        if a is None:
            self.text.placeholder = ""
        elif a.kind == "number":  # in the quantity's own unit (Дж), not the printed column's (10²⁹ кг·м²/с²)
            unit = example_unit(a)
            self.text.placeholder = (
                f"число й одиниця, напр. {reader_quantity('1.25', a.quantity_unit)}" if unit else "число, напр. 0,5"
            )
        elif a.kind == "expression":
            self.text.placeholder = "вираз, напр. sin(α) cos(β)"
        else:
            self.text.placeholder = "слово, напр. як у відповіді практикуму"

    def _on_variant(self, change) -> None:
        self._fill_quantities(self.quantity_box.value)
        self._clear()

    def _on_quantity(self, change) -> None:
        self._placeholder()
        self._clear()
        if self._answers is not None:
            self._show_saved()

    def _on_submit(self, change) -> None:
        if change["new"].strip() and not self._filling:
            self.check()

    def _clear(self) -> None:
        self.result = None
        self.verdict.value = ""
        self.output.outputs = ()

    def _show(self, result: CheckResult, typed: str) -> None:
        """Show the verdict on ``typed`` (also in the verdict's ``data-typed``: what was judged, for a test)."""
        self.result = result
        self.output.outputs = ()
        mark = "✔" if result.ok else "✘"
        self.verdict.value = (
            f'<div class="gl-selfcheck" data-typed="{html.escape(typed[:MAX_TYPED])}" '
            f'style="color:{_COLOURS[result.ok]}">{mark} {html.escape(result.said(self.hints))}</div>'
        )

    def _show_saved(self) -> None:
        """A recording box: the text field and the verdict show the last check of the selected answer (or nothing)."""
        typed, result = self._answers.get(self.quantity_box.value, ("", None))
        self._filling = True
        try:
            self.text.value = typed
        finally:
            self._filling = False
        if result is not None:
            self._show(result, typed)

    def check(self) -> CheckResult:
        """Check the typed answer and show the verdict (and record it, for a fixed variant); an exception is shown
        and re-raised."""
        text = self.text.value
        try:
            if self._answers is not None and len(text) > MAX_TYPED:  # the record keeps what it can hold, judged as such
                result = CheckResult(
                    False, "unreadable", f"Не вдалося прочитати відповідь: {too_long('запис', len(text), MAX_TYPED)}."
                )
            else:
                check_significant(self.significant)
                variant = self.variant_box.value
                answer = self.key.answer(self.task, variant, self.quantity_box.value)
                result = self.key.judge(self.task, variant, answer, text, significant=self.significant)
        except Exception as exc:
            self.error = exc
            self.verdict.value = ""
            show_error(self.output, exc)
            raise
        self.error = None
        self._show(result, text)
        if self._answers is not None:
            name = self.quantity_box.value
            before = self._answers.get(name)
            if before is None or before[0] != text[:MAX_TYPED]:
                self._attempts[name] = min(self._attempts.get(name, 0) + 1, MAX_ATTEMPTS)
            self._answers[name] = (text[:MAX_TYPED], result)
            if self.notebook is not None:
                self._journal(name, text[:MAX_TYPED])
            if self._handle is not None:
                self._handle.update(self.record_bundle, raw=True)
        return result

    # ----------------------------------------------------------------- the record

    @property
    def record(self) -> dict | None:
        """The answers recorded so far (a new dict), in the order of the task's answers; None unless ``fixed``."""
        if self._answers is None:
            return None
        order = [a.name for a in self.key.checkable(self.task, self.variant_box.value)]
        answers = {
            name: {
                "typed": self._answers[name][0],
                "status": str(self._answers[name][1].status),
                "attempts": self._attempts.get(name, 1),
            }
            for name in order
            if name in self._answers
        }
        return {"format": FORMAT, "task": self.task.id, "variant": self.variant_box.value, "answers": answers}

    @property
    def record_bundle(self) -> dict | None:
        """The data of the record's output: ``{ANSWERS_MIME: record, "text/plain": summary}``; None unless ``fixed``."""
        record = self.record
        if record is None:
            return None
        return {ANSWERS_MIME: record, "text/plain": self._summary(record)}

    def _summary(self, record: dict) -> str:
        """Which answers were checked and their verdicts, in Ukrainian; no value, neither ours nor typed."""
        answers = self.key.checkable(self.task, self.variant_box.value)
        phrase = variant_phrase(record["variant"], variant_label(self.task, record["variant"]))
        total = len(answers)
        checked = sum(1 for a in answers if a.name in record["answers"])
        lines = [f"Самоперевірка задачі {self.task.id}, {phrase}: перевірено відповідей — {checked} з {total}."]
        for a in answers:
            entry = record["answers"].get(a.name)
            lines.append(f"  {a.caption}: {Verdict(entry['status']).word if entry else 'ще не перевірено'}")
        lines.append("Збережіть блокнот, щоб відповіді залишилися в ньому.")
        return "\n".join(lines)

    def _warn(self, text: str | None) -> None:
        self.warning.value = (
            "" if text is None else f'<div class="gl-selfcheck-note" style="color:#8a5a00">⚠ {html.escape(text)}</div>'
        )

    def _restore(self) -> None:
        """Start from the answers that this notebook's records of this task and variant hold, and the checks its
        journal has that are newer than the file (not saved since), judged afresh; or set :attr:`note`."""
        found = notebook_file(self.notebook)
        if found is None:
            self.note = (
                f"Файлу блокнота «{str(self.notebook)[:80]}» у робочій теці немає, а сервер Jupyter не назвав "
                "іншого: збережені відповіді не відновлено; нові перевірки збережуться разом із блокнотом, коли ви "
                "його збережете."
            )
            return
        saved, owner, why = _saved_answers(found.path, self.task.id, self.variant_box.value)
        if why is not None:
            self.note = f"Збережені відповіді з «{found.path.name[:80]}» не вдалося прочитати: {why}."
            return
        self._where, self._owner = found.path, owner
        try:
            unsaved = read_checks(found.path, owner, self.task.id, self.variant_box.value)
            saved_at = found.path.stat().st_mtime
        except (ValueError, OSError) as exc:  # a ValueError's message is the journal reader's Ukrainian one
            why = system_message(exc) if isinstance(exc, OSError) else str(exc)
            self.note = (
                f"Журнал перевірок блокнота «{found.path.name[:80]}» не прочитано ({why}): взято збережене у файлі."
            )
            unsaved, saved_at = {}, math.inf
        saved.update({name: (typed, count) for name, (typed, when, count) in unsaved.items() if when > saved_at})
        variant = self.variant_box.value
        for a in self.key.checkable(self.task, variant):
            if a.name in saved:
                typed, count = saved[a.name]
                self._attempts[a.name] = count or 1  # a record or an entry older than the count: checked once at least
                self._answers[a.name] = (
                    typed,
                    self.key.judge(self.task, variant, a, typed, significant=self.significant),
                )

    def _journal(self, name: str, typed: str) -> None:
        """Write one check into the notebook's journal at once (a restart before saving then loses nothing); when
        the folder cannot be written, say so in the widget."""
        if self._owner is None:
            return
        found = notebook_file(self.notebook)  # asked again: the notebook may have been renamed while open
        where = found.path if found is not None else self._where
        try:
            write_check(
                where, self._owner, self.task.id, self.variant_box.value, name, typed, attempts=self._attempts[name]
            )
        except OSError as exc:
            self._warn(
                f"Перевірку не вдалося записати про запас ({system_message(exc)}): збережіть блокнот (Ctrl+S), "
                "інакше після перезапуску ядра вона зникне."
            )
        else:
            self._warn(self.note)  # a write problem gone: what the box said on restoring, if anything, again

    def _display_with_record(self) -> None:
        display(self._repr_mimebundle_(), metadata={NOTEBOOK_KEY: {"role": "self-check"}}, raw=True)
        if self._handle is None:
            self._handle = display(self.record_bundle, raw=True, display_id=True)
        else:  # shown again: one more output with the same display id, updated with the others
            self._handle.display(self.record_bundle, raw=True)

    @property
    def _ipython_display_(self):
        """A recording box shows itself: the widget, then the record's output (whose display id each check updates).

        Any other box has no such method (IPython then shows :meth:`_repr_mimebundle_`, as always)."""
        if self._answers is None:
            raise AttributeError("_ipython_display_")
        return self._display_with_record

    def _repr_mimebundle_(self, include=None, exclude=None):
        """The live widget for Jupyter, plus a static note for the built book (which has no kernel)."""
        bundle = dict(self.widget._repr_mimebundle_(include=include, exclude=exclude) or {})
        if self._answers is not None:  # a personal notebook's: what a reopened notebook shows until the cell runs
            note = (
                f"Самоперевірка задачі {self.task.id}: виконайте цю клітинку (Shift+Enter), щоб перевіряти "
                "відповіді далі; що вже перевірено — нижче."
            )
            bundle["text/plain"], bundle["text/markdown"] = note, f"*{note}*"
            return bundle
        bundle["text/markdown"] = (
            f"*Самоперевірка відповіді до задачі {self.task.id}: відкрийте цей блокнот у JupyterLab, запустіть усі "
            "клітинки, введіть число з одиницею або вираз і натисніть «Перевірити».*"
        )
        return bundle


def _saved_answers(
    path: Path, task_id: str, variant: str
) -> tuple[dict[str, tuple[str, int | None]], dict | None, str | None]:
    """The typed answers the records of ``(task_id, variant)`` in the notebook at ``path`` hold, each with its count
    of checks (None in a record older than the count; a later record supersedes an earlier one, answer by answer),
    the notebook's owner (``{"student", "assignment"}``, for the journal;
    empty for a notebook that names no owner) and None; or nothing and a Ukrainian reason why the notebook could not
    be read or is not this task's."""
    try:
        nb = read_notebook_json(path, what=None)
    except IsADirectoryError:
        return {}, None, "це тека, а не файл"
    except PermissionError:
        return {}, None, "немає дозволу читати файл"
    except OSError as exc:
        return {}, None, f"помилка читання файлу ({system_message(exc)})"
    except SubmissionError as exc:
        return {}, None, str(exc)
    if not isinstance(nb.get("cells"), list):
        return {}, None, "у файлі немає клітинок блокнота"
    try:
        identity = notebook_identity(nb)
    except SubmissionError as exc:
        return {}, None, str(exc)
    if identity is not None and identity["tasks"].get(task_id) != variant:  # another student's or task's notebook
        return {}, None, f"це блокнот не задачі {task_id} з варіантом {variant}"
    records, skipped = answer_records(nb)
    saved: dict[str, tuple[str, int | None]] = {}
    ours = [r for r in records if r["task"] == task_id and r["variant"] == variant]
    for r in ours:
        saved.update((name, (entry["typed"], entry.get("attempts"))) for name, entry in r["answers"].items())
    if not ours and skipped:
        return {}, None, f"запис відповідей у блокноті пошкоджено ({len(skipped)})"
    owner = {"student": identity["student"]["id"], "assignment": identity["assignment"]} if identity else {}
    return saved, owner, None


def self_check(task_or_id, **kwargs) -> SelfCheck:
    """A :class:`SelfCheck` for a task object or a task number (``self_check("2.12")``); a personal notebook's:
    ``self_check("2.12", variant="3", fixed=True, notebook="chapter2.ipynb")``."""
    return SelfCheck(task_or_id, **kwargs)
