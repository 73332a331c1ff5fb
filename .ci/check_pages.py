"""Check that every page listed in _toc.yml was built into _build/html; print a one-line count."""
import pathlib
import sys

import yaml

root = pathlib.Path(__file__).resolve().parent.parent
toc = yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8"))


def files(entry):
    if "file" in entry:
        yield entry["file"]
    for key in ("chapters", "sections", "parts"):
        for child in entry.get(key, []):
            yield from files(child)


pages = [toc["root"], *files(toc)]
missing = [p for p in pages if not (root / "_build" / "html" / f"{p}.html").is_file()]
if missing:
    sys.exit(f"pages of _toc.yml missing from the built HTML: {', '.join(missing)}")
print(f"{len(pages)} of {len(pages)} pages of _toc.yml built")
