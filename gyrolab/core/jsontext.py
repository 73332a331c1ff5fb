"""JSON text in the indented layout gyrolab writes its files in: what ``json.dumps(obj, indent=1,
ensure_ascii=False)`` writes (nbformat's layout with ``sort_keys``), byte for byte, without its cost.

``json.dumps`` encodes with its C encoder only without ``indent``; with one it falls back to the pure-Python
encoder, a generator per container.  Assigning a large group writes tens of thousands of notebooks and a manifest
listing each file, so :func:`dumps_indented` walks the value once, appending to one list, with the C function that
escapes strings (``json.encoder.encode_basestring``).  A value it does not know (a key that is not a string, an
object that is not JSON) goes to ``json.dumps`` itself, so the text and the error are always json's own
(tests/test_jsontext.py compares the two over arbitrary values).

Examples
--------
>>> print(dumps_indented({"b": [1, 2.5, None], "a": "ї\\n"}, sort_keys=True))
{
 "a": "ї\\n",
 "b": [
  1,
  2.5,
  null
 ]
}
"""

from __future__ import annotations

import json
from json.encoder import encode_basestring

__all__ = ["dumps_indented"]


class _Unknown(Exception):
    """A value :func:`_encode` leaves to ``json.dumps``."""


def _float(x: float) -> str:
    if x != x:
        return "NaN"
    if x in (float("inf"), float("-inf")):
        return "Infinity" if x > 0 else "-Infinity"
    return float.__repr__(x)


def _encode(value, pad: str, out: list, sort_keys: bool) -> None:
    if isinstance(value, str):
        out.append(encode_basestring(value))
    elif value is None:
        out.append("null")
    elif value is True:
        out.append("true")
    elif value is False:
        out.append("false")
    elif isinstance(value, int):
        out.append(int.__repr__(value))
    elif isinstance(value, float):
        out.append(_float(value))
    elif isinstance(value, dict):
        if not value:
            out.append("{}")
        elif any(not isinstance(k, str) for k in value):
            raise _Unknown
        else:
            keys = sorted(value) if sort_keys else value
            _items(out, pad, "{}", [(encode_basestring(k) + ": ", value[k]) for k in keys], sort_keys)
    elif isinstance(value, (list, tuple)):
        if not value:
            out.append("[]")
        elif all(type(v) is str for v in value):  # a source's lines: the usual list, joined at once
            inner = pad + " "
            out.append("[\n" + inner + (",\n" + inner).join(map(encode_basestring, value)) + "\n" + pad + "]")
        else:
            _items(out, pad, "[]", [("", v) for v in value], sort_keys)
    else:
        raise _Unknown


def _items(out: list, pad: str, brackets: str, items: list, sort_keys: bool) -> None:
    """A container's ``(head, value)`` items, one a line, indented one space more than ``pad``."""
    inner = pad + " "
    out.append(brackets[0] + "\n" + inner)
    for n, (head, v) in enumerate(items):
        if n:
            out.append(",\n" + inner)
        if type(v) is str:  # the usual values, written here rather than through a call
            out.append(head + encode_basestring(v))
        elif type(v) is int:
            out.append(head + int.__repr__(v))
        else:
            out.append(head)
            _encode(v, inner, out, sort_keys)
    out.append("\n" + pad + brackets[1])


def dumps_indented(value, *, sort_keys: bool = False) -> str:
    """``json.dumps(value, indent=1, ensure_ascii=False, sort_keys=sort_keys)``, the same text."""
    out: list[str] = []
    try:
        _encode(value, "", out, sort_keys)
    except _Unknown:
        return json.dumps(value, indent=1, ensure_ascii=False, sort_keys=sort_keys)
    return "".join(out)
