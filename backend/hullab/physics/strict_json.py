"""JSON as hullab accepts it: finite numbers only, and a bounded nesting depth.

Python's ``json`` reads ``NaN``, ``Infinity`` and ``1e400`` (as inf) and recurses once per
nesting level, so a 5 000-deep array is a ``RecursionError`` and a 500-deep one reaches the
routes and the database. Every JSON text hullab reads goes through :func:`load_json`, which
names the path of the first refused value (``params.speeds_mps.0``), as a field error does.
"""

from __future__ import annotations

import json
import math
from typing import Any

#: No request of the API nests deeper than ~8 (records → conditions → measured_effects → …).
MAX_JSON_DEPTH = 32


class JSONRefused(ValueError):
    """A JSON text that parses but is not accepted: ``loc`` (a dotted path) and ``reason``."""

    def __init__(self, loc: str, reason: str):
        super().__init__(f"{loc}: {reason}")
        self.loc, self.reason = loc, reason


class _NotFinite:
    """Stands for a NaN, an Infinity or an overflowing number until its path is known."""

    def __init__(self, text: str):
        self.text = text[:40]


def _number(text: str) -> float | _NotFinite:
    value = float(text)
    return value if math.isfinite(value) else _NotFinite(text)


def _child_path(path: str, key: Any, is_list: bool, brackets: bool) -> str:
    if is_list and brackets:
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else str(key)


def _first_refused(value: Any, limit: int, brackets: bool) -> JSONRefused | None:
    """The first value nested deeper than ``limit`` or not finite (iterative: no recursion)."""
    stack: list[tuple[Any, int, str]] = [(value, 1, "")]
    while stack:
        node, depth, path = stack.pop()
        if isinstance(node, _NotFinite):
            return JSONRefused(path or "body", f"{node.text} is not a finite JSON number (RFC 8259); "
                                               "send a number, null, or leave the field out")
        if not isinstance(node, (dict, list)):
            continue
        if depth > limit:
            shown = path if len(path) <= 120 else path[:120] + "…"
            return JSONRefused(shown or "body", f"nested deeper than {limit} levels")
        items = list(node.items() if isinstance(node, dict) else enumerate(node))
        for key, child in reversed(items):  # depth-first, in document order
            stack.append((child, depth + 1, _child_path(path, key, isinstance(node, list), brackets)))
    return None


def load_json(text: str | bytes, *, max_depth: int = MAX_JSON_DEPTH, brackets: bool = False) -> Any:
    """Parse ``text``; :class:`JSONRefused` for NaN/Infinity, overflowing numbers and nesting
    deeper than ``max_depth``; ``json.JSONDecodeError``/``UnicodeDecodeError`` as ``json`` raises.
    Paths are dotted (``params.drafts_m.1``, as the API's field errors), or with ``brackets``
    JSON paths (``stations[3].y_m[2]``, as the hull readers name them)."""
    try:
        value = json.loads(text, parse_constant=_NotFinite, parse_float=_number)
    except RecursionError:
        raise JSONRefused("body", f"nested deeper than {max_depth} levels") from None
    refused = _first_refused(value, max_depth, brackets)
    if refused is not None:
        raise refused
    return value
