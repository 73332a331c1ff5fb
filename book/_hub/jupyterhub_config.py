"""JupyterHub's configuration for a group working the workbook (README, «A whole group on a department JupyterHub»).

Start the hub with it (``jupyterhub -f book/_hub/jupyterhub_config.py``) after setting, in the hub's environment:

* ``GYROLAB_ASSIGNMENT`` — the folder ``python -m gyrolab assign`` wrote (``ЛА-31/``): before a user's server starts,
  their personal folder is copied into their home (:func:`gyrolab.teach.hub.handout.spawn_hook`; the login is the
  student's ID);
* ``GYROLAB_CACHE_DIR`` — the derivation cache warmed by ``python -m gyrolab hub warm book --cache …`` (read-only);
* ``GYROLAB_HUB_HOMES`` — only for :class:`~jupyterhub.spawner.SimpleLocalProcessSpawner` (a trial without system
  users): the folder of the users' homes, each ``<folder>/<login>``.  Without it the hub's own
  :class:`~jupyterhub.spawner.LocalProcessSpawner` runs each server as the system user of that login, in their home.

Everything else is a department's own choice (the authenticator, TLS, the address): in its own
``jupyterhub_config.py``, ``load_subconfig("<checkout>/book/_hub/jupyterhub_config.py")`` first, then its settings
(tests/hub/test_hub.py does so).  The single-user servers get the workbook's
environment: JupyterLab opens in Ukrainian (``book/_lab`` first in ``JUPYTER_CONFIG_PATH`` and ``JUPYTER_PATH``, as
``python -m gyrolab lab`` does) and the kernels read the shared cache.
"""

from __future__ import annotations

import os
import pathlib
import sys

#: The checkout this file lies in (``book/_hub`` → the root).
ROOT = pathlib.Path(__file__).resolve().parents[2]


def single_user_environment(cache=None) -> dict:
    """The variables a single-user server gets: the workbook's JupyterLab defaults first, the shared cache."""
    lab = str(ROOT / "book" / "_lab")
    env = {"JUPYTER_CONFIG_PATH": lab, "JUPYTER_PATH": lab}
    if cache:
        env.update(GYROLAB_CACHE_DIR=str(cache), GYROLAB_CACHE="on")
    return env


def configure(c, assignment=None, cache=None, homes=None) -> None:
    """Set the workbook's part of the configuration ``c`` (see the module docstring)."""
    c.JupyterHub.template_paths = [str(ROOT / "book" / "_hub" / "templates")]  # every hub page in Ukrainian
    c.Spawner.default_url = "/lab"
    c.Spawner.cmd = [sys.executable, "-m", "jupyterhub.singleuser"]  # the workbook's environment, not the PATH's
    # kernels over Unix sockets in the user's runtime folder (~/.local/share/jupyter/runtime): on one machine, many
    # kernels started at once over TCP can be given one port by two servers (benchmarks/hub-load.md).  A socket's
    # path must stay under 108 bytes: a home of up to about 40 characters (/home/<login>) leaves room for it
    c.Spawner.args = ["--KernelManager.transport=ipc"]
    c.Spawner.environment = single_user_environment(cache)
    if homes:
        c.JupyterHub.spawner_class = "jupyterhub.spawner.SimpleLocalProcessSpawner"
        c.SimpleLocalProcessSpawner.home_dir_template = str(pathlib.Path(homes) / "{username}")
    if assignment:
        from gyrolab.teach.hub.handout import spawn_hook  # deferred: only a hub reads this file

        c.Spawner.pre_spawn_hook = spawn_hook(assignment)


if "get_config" in globals():  # read by JupyterHub (traitlets gives the file get_config), not imported
    configure(
        get_config(),  # noqa: F821 -- traitlets' config-file namespace
        assignment=os.environ.get("GYROLAB_ASSIGNMENT"),
        cache=os.environ.get("GYROLAB_CACHE_DIR"),
        homes=os.environ.get("GYROLAB_HUB_HOMES"),
    )
