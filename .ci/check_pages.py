"""Check that every page listed in _toc.yml was built into _build/html; print a one-line count."""

import pathlib
import sys

from gyrolab.present.booktoc import toc_pages

root = pathlib.Path(__file__).resolve().parent.parent
pages = toc_pages(root)
missing = [p for p in pages if not (root / "_build" / "html" / f"{p}.html").is_file()]
if missing:
    sys.exit(f"pages of _toc.yml missing from the built HTML: {', '.join(missing)}")
print(f"{len(pages)} of {len(pages)} pages of _toc.yml built")
