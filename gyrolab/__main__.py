"""``python -m gyrolab``: see :mod:`gyrolab.cli.commands`."""

import sys

from gyrolab.cli.commands import main

if __name__ == "__main__":
    sys.exit(main())
