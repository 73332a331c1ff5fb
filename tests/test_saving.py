"""The Jupyter server's pre-save hook (gyrolab.teach.saving): a saved self-check keeps its note and its record, not a
widget view that a reopened notebook cannot show («Error displaying widget: model not found»)."""

import json
import pathlib

from jupyter_server.services.contents.filemanager import FileContentsManager

from gyrolab.teach.formats.practical import ANSWERS_MIME, answer_records
from gyrolab.teach.saving import WIDGET_VIEW, drop_self_check_widgets

LAB = pathlib.Path(__file__).resolve().parents[1] / "book" / "_lab"


def notebook_model():
    widget = {
        "output_type": "display_data",
        "metadata": {"gyrolab": {"role": "self-check"}},
        "data": {WIDGET_VIEW: {"model_id": "m1", "version_major": 2}, "text/markdown": "*note*", "text/plain": "note"},
    }
    other_widget = {
        "output_type": "display_data",
        "metadata": {},
        "data": {WIDGET_VIEW: {"model_id": "m2"}, "text/plain": "x"},
    }
    record = {"format": 1, "task": "2.12", "variant": "3", "answers": {"f": {"typed": "1 Гц", "status": "wrong"}}}
    recorded = {"output_type": "display_data", "metadata": {}, "data": {ANSWERS_MIME: record, "text/plain": "…"}}
    cells = [
        {
            "cell_type": "code",
            "id": "a",
            "metadata": {},
            "source": "self_check(…)",
            "execution_count": 1,
            "outputs": [widget, recorded],
        },
        {
            "cell_type": "code",
            "id": "b",
            "metadata": {},
            "source": "w",
            "execution_count": 2,
            "outputs": [other_widget],
        },
        {"cell_type": "markdown", "id": "c", "metadata": {}, "source": "text"},
    ]
    return {
        "type": "notebook",
        "format": "json",
        "content": {"nbformat": 4, "nbformat_minor": 5, "metadata": {}, "cells": cells},
    }


def test_the_workbooks_lab_saves_through_the_hook(tmp_path):
    """The server configuration the lab starts with names the hook; a save through Jupyter's own contents manager
    writes the self-check without its widget view, the record and every other output as they were."""
    config = json.loads((LAB / "jupyter_server_config.json").read_text(encoding="utf-8"))
    manager = FileContentsManager(root_dir=str(tmp_path), pre_save_hook=config["ContentsManager"]["pre_save_hook"])
    manager.save(notebook_model(), "chapter2.ipynb")
    saved = json.loads((tmp_path / "chapter2.ipynb").read_text(encoding="utf-8"))
    first, second = saved["cells"][0]["outputs"], saved["cells"][1]["outputs"]
    assert first[0]["data"] == {"text/markdown": ["*note*"], "text/plain": ["note"]}  # as nbformat writes text
    assert WIDGET_VIEW in second[0]["data"]  # not a self-check's: left as it was
    records, skipped = answer_records(saved)
    assert [r["answers"] for r in records] == [{"f": {"typed": "1 Гц", "status": "wrong"}}] and not skipped


def test_anything_but_a_notebook_is_left_alone():
    for model in (
        {"type": "file", "content": "text"},
        {"type": "notebook", "content": None},
        None,
        {"type": "notebook", "content": {"cells": [1, {"outputs": [None, {"data": 3}]}]}},
    ):
        before = json.dumps(model)
        drop_self_check_widgets(model=model, path="x")
        assert json.dumps(model) == before
