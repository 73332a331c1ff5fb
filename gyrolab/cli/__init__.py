"""The command line, ``python -m gyrolab``, in Ukrainian: the course's tasks and formulas, the cache, and the
teacher's tools.

* :mod:`.commands` — the commands (``list``, ``solve``, ``formula``, ``cache``, ``assign``, ``student-edition``,
  ``grade``), their help and their output;
* :mod:`.argparse_uk` — argparse's own words from a gettext catalogue (``locale/uk/LC_MESSAGES/argparse.po``);
* :mod:`.lab` — ``lab``: JupyterLab on a student's folder with the workbook's settings, and the server extension
  that fills the Ukrainian language pack's gaps (``locale/uk/LC_MESSAGES/jupyterlab.po``).

May import: gyrolab.teach, gyrolab.present, gyrolab.course, gyrolab.mechanics and gyrolab.core (the top layer).
"""
