"""What JupyterLab saves of a personal notebook's self-check: the record and a note, never a widget without a kernel.

A saved widget output (``application/vnd.jupyter.widget-view+json``) names a widget model that lives in the kernel;
a reopened notebook has no such model, so JupyterLab shows «Error displaying widget: model not found» in every
self-check cell until it runs again.  :func:`drop_self_check_widgets` is a Jupyter server *pre-save hook*
(``ContentsManager.pre_save_hook``, set in ``book/_lab/jupyter_server_config.json``): before a notebook is written,
the widget view is taken out of the self-check's own outputs (those whose metadata say ``{"gyrolab": {"role":
"self-check"}}``), which keep their Markdown note («виконайте цю клітинку…»); the record output beside it (what
``grade`` reads) and every other output are saved as they are.  The notebook open in JupyterLab is not touched:
only the file.

Examples
--------
>>> widget = {"output_type": "display_data", "metadata": {"gyrolab": {"role": "self-check"}},
...           "data": {"application/vnd.jupyter.widget-view+json": {"model_id": "m1"}, "text/markdown": "*…*"}}
>>> model = {"type": "notebook", "content": {"cells": [{"cell_type": "code", "outputs": [widget]}]}}
>>> drop_self_check_widgets(model=model, path="chapter2.ipynb")
>>> model["content"]["cells"][0]["outputs"][0]["data"]
{'text/markdown': '*…*'}
"""

from __future__ import annotations

from gyrolab.teach.formats.practical import NOTEBOOK_KEY

__all__ = ["WIDGET_VIEW", "drop_self_check_widgets"]

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def drop_self_check_widgets(model: dict, **kwargs) -> None:
    """Take the widget view out of every self-check output of the notebook ``model`` about to be saved (see above).

    Called by the Jupyter server as ``hook(model=…, path=…, contents_manager=…)``; anything but a notebook, and a
    notebook of another shape, is left as it is.
    """
    if not isinstance(model, dict) or model.get("type") != "notebook" or not isinstance(model.get("content"), dict):
        return
    for cell in model["content"].get("cells") or []:
        for output in cell.get("outputs") or [] if isinstance(cell, dict) else []:
            if not isinstance(output, dict) or not isinstance(output.get("data"), dict):
                continue
            mark = output.get("metadata") or {}
            role = (mark.get(NOTEBOOK_KEY) or {}).get("role") if isinstance(mark, dict) else None
            if role == "self-check" and len(output["data"]) > 1:
                output["data"].pop(WIDGET_VIEW, None)
