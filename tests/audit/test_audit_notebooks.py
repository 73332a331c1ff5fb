"""The stored outputs and Markdown cells of book/*.ipynb hold no reader-text defect."""

from strict import check
from surfaces import notebook_surface


def test_the_notebooks_as_jupyterlab_shows_them():
    check("notebooks", notebook_surface())
