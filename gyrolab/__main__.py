"""``python -m gyrolab``: see :mod:`gyrolab.teach.cli`."""
import sys

from gyrolab.teach.cli import main

if __name__ == "__main__":
    sys.exit(main())
