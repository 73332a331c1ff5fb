"""An argument parser that speaks Ukrainian: argparse's own words from a gettext catalogue.

argparse writes its usage line, its help («positional arguments», «show this help message and exit») and its
errors («the following arguments are required», «invalid choice») through gettext: every such string goes through
``argparse._`` (``gettext.gettext``) or ``argparse.ngettext`` when it is written.  That is the hook argparse offers
for a translation, and the one used here, rather than overriding the dozen private methods that compose those
strings:

* the catalogue is ``locale/uk/LC_MESSAGES/argparse.po`` beside this module — argparse's msgids (CPython 3.11) with
  their Ukrainian forms, a text file; :func:`translations` reads it with Babel and compiles it in memory into a
  :class:`gettext.GNUTranslations` (no ``.mo`` file is made or kept), with the plural rule of the Ukrainian locale;
* :class:`UkrainianArgumentParser` is an :class:`argparse.ArgumentParser` whose public entry points — building
  (``__init__``: the group titles, the help option), :meth:`~argparse.ArgumentParser.parse_known_args` (every usage
  error, ``--help``), :meth:`~argparse.ArgumentParser.format_usage`, :meth:`~argparse.ArgumentParser.format_help`
  and :meth:`~argparse.ArgumentParser.error` — run with argparse's ``_`` and ``ngettext`` set to the catalogue's
  (:func:`ukrainian`), and restored after.  Subcommands' parsers are of the same class.

Nothing else changes: the language is the parser's, not the process's (no locale, no environment variable, no
global text domain); outside those calls argparse is as it was.  While one runs, another thread's argparse would
read Ukrainian too (the switch is of argparse's module globals, under a lock).  A Python whose argparse writes a
message the catalogue lacks would show it in English: ``tests/test_teach_language.py`` extracts every message of the
running argparse (Babel's Python extractor) and fails on one without a translation.

Examples
--------
>>> import io
>>> parser = UkrainianArgumentParser(prog="приклад")
>>> _ = parser.add_argument("--n", required=True)
>>> print(parser.format_usage(), end="")
використання: приклад [-h] --n N
>>> "показати цю довідку" in parser.format_help()
True
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import gettext
import io
import threading
from pathlib import Path

from babel.messages.mofile import write_mo
from babel.messages.pofile import read_po

from gyrolab.core.notation.locale import LOCALE

__all__ = ["UkrainianArgumentParser"]

#: argparse's messages in Ukrainian: a gettext catalogue (text), compiled in memory when first needed.
CATALOGUE = Path(__file__).with_name("locale") / LOCALE / "LC_MESSAGES" / "argparse.po"

_LOCK = threading.RLock()


@functools.lru_cache(maxsize=None)
def translations() -> gettext.GNUTranslations:
    """The catalogue (:data:`CATALOGUE`) as gettext translations: read by Babel, compiled in memory.

    >>> t = translations()
    >>> t.gettext("options"), t.ngettext("expected %s argument", "expected %s arguments", 5) % 5
    ('параметри', 'після параметра потрібно 5 значень')
    """
    with open(CATALOGUE, "rb") as f:
        catalog = read_po(f, locale=LOCALE)
    compiled = io.BytesIO()
    write_mo(compiled, catalog)
    compiled.seek(0)
    return gettext.GNUTranslations(compiled)


@contextlib.contextmanager
def ukrainian():
    """Within the block, argparse writes its messages from the Ukrainian catalogue (see the module docstring).

    >>> import argparse
    >>> with ukrainian():
    ...     argparse._("usage: ")
    'використання: '
    >>> argparse._("usage: ")
    'usage: '
    """
    catalogue = translations()
    with _LOCK:
        saved = argparse._, argparse.ngettext
        argparse._, argparse.ngettext = catalogue.gettext, catalogue.ngettext
        try:
            yield
        finally:
            argparse._, argparse.ngettext = saved


class UkrainianArgumentParser(argparse.ArgumentParser):
    """:class:`argparse.ArgumentParser` whose usage, help and errors are Ukrainian (see the module docstring).

    >>> parser = UkrainianArgumentParser(prog="приклад", exit_on_error=False)
    >>> _ = parser.add_argument("number", type=int)
    >>> parser.parse_args([])
    Traceback (most recent call last):
    ...
    SystemExit: 2
    """

    def __init__(self, *args, **kwargs):
        with ukrainian():
            super().__init__(*args, **kwargs)

    def parse_args(self, args=None, namespace=None):
        with ukrainian():  # «unrecognized arguments» is written here, not in parse_known_args
            return super().parse_args(args, namespace)

    def parse_known_args(self, args=None, namespace=None):
        with ukrainian():
            return super().parse_known_args(args, namespace)

    def format_usage(self) -> str:
        with ukrainian():
            return super().format_usage()

    def format_help(self) -> str:
        with ukrainian():
            return super().format_help()

    def error(self, message: str):
        with ukrainian():
            super().error(message)
