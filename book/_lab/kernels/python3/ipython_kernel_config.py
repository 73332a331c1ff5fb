"""The kernel of the workbook's JupyterLab (``kernel.json`` beside this file, found through ``JUPYTER_PATH``, which
``python -m gyrolab lab`` sets): ipykernel's own, whose help links -- JupyterLab lists them in its Help menu --
are named in Ukrainian.  The addresses stay ipykernel's."""

from ipykernel.ipkernel import IPythonKernel

c = get_config()  # noqa: F821  (IPython's configuration loader defines it)
c.IPythonKernel.help_links = [
    {**link, "text": f"Довідка {link['text'].removesuffix(' Reference')}"}
    if link["text"].endswith(" Reference")
    else link
    for link in IPythonKernel.class_traits()["help_links"].make_dynamic_default()
]
