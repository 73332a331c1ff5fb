"""The kernel of the workbook's JupyterLab (``kernel.json`` beside this file, found through ``JUPYTER_PATH``, which
``python -m gyrolab lab`` sets): ipykernel's own, whose help links -- JupyterLab lists them in its Help menu --
are named in Ukrainian.  The addresses stay ipykernel's.

IPython's configuration loader runs this file with ``get_config`` defined; imported as a module (the test suite's
doctest collection) it sets nothing."""

from ipykernel.ipkernel import IPythonKernel


def ukrainian_help_links() -> list[dict]:
    """ipykernel's help links, «Python Reference» named «Довідка Python» (a link of another form as it is).

    >>> ukrainian_help_links()[0]["text"]
    'Довідка Python'
    """
    return [
        {**link, "text": f"Довідка {link['text'].removesuffix(' Reference')}"}
        if link["text"].endswith(" Reference")
        else link
        for link in IPythonKernel.class_traits()["help_links"].make_dynamic_default()
    ]


if "get_config" in globals():  # loaded by IPython as a configuration file
    get_config().IPythonKernel.help_links = ukrainian_help_links()  # noqa: F821
