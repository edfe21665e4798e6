"""What an uploaded hull's ``metadata`` may hold: bounded in size and shape, and typed where
hullab reads it (a ``KG_m`` of ``"abc"`` would be stored and break every later read).

Free keys carry a user's notes (strings, numbers, lists, small objects). The keys below are read
by the hydrostatics, the forms or the resistance model, so their types are checked.
"""

from __future__ import annotations

import math
from typing import Any

from .types import HullError

MAX_DEPTH = 6
MAX_NODES = 5000
MAX_STRING_CHARS = 4000
MAX_KEY_CHARS = 100

#: key -> (lower bound, strict): a finite number above (strict) or from the bound, or null.
NUMBERS = {"draft_m": (0.0, True), "lpp_m": (0.0, True), "KG_m": (None, False), "x_ref_m": (None, False)}
#: key -> the JSON type its value must have.
SHAPES = {"warnings": list, "loading_conditions": list, "particulars": dict, "parameters": dict,
          "notes": list, "generator": str, "source_format": str, "source": str}


def _scan(value: Any, path: str) -> None:
    """Sizes and finiteness of the whole tree, iteratively."""
    stack, nodes = [(value, 1, path)], 0
    while stack:
        node, depth, here = stack.pop()
        nodes += 1
        if nodes > MAX_NODES:
            raise HullError("metadata", f"more than {MAX_NODES} values")
        if isinstance(node, str):
            if len(node) > MAX_STRING_CHARS:
                raise HullError(here, f"text longer than {MAX_STRING_CHARS} characters")
        elif isinstance(node, float):
            if not math.isfinite(node):
                raise HullError(here, f"not a finite number: {node}")
        elif isinstance(node, (dict, list)):
            if depth > MAX_DEPTH:
                raise HullError(here, f"nested deeper than {MAX_DEPTH} levels")
            items = node.items() if isinstance(node, dict) else enumerate(node)
            for key, child in items:
                if isinstance(key, str) and len(key) > MAX_KEY_CHARS:
                    raise HullError(here, f"a key longer than {MAX_KEY_CHARS} characters")
                stack.append((child, depth + 1, f"{here}.{key}"))
        elif not (node is None or isinstance(node, (bool, int))):
            raise HullError(here, f"not a JSON value: {type(node).__name__}")


def _number(value: Any, path: str, bound: float | None, strict: bool) -> None:
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise HullError(path, f"must be a finite number [m] or null, got {str(value)[:40]!r}")
    if bound is not None and (value <= bound if strict else value < bound):
        raise HullError(path, f"must be {'>' if strict else '>='} {bound:g} m, got {value:g}")


def validate_metadata(metadata: dict) -> None:
    """Raise :class:`HullError` naming ``metadata.<key>…`` for the first value out of bounds."""
    _scan(metadata, "metadata")
    for key, (bound, strict) in NUMBERS.items():
        if key in metadata:
            _number(metadata[key], f"metadata.{key}", bound, strict)
    for key, kind in SHAPES.items():
        if metadata.get(key) is not None and not isinstance(metadata[key], kind):
            raise HullError(f"metadata.{key}", f"must be {'an object' if kind is dict else 'a list' if kind is list else 'text'}")
    for i, item in enumerate(metadata.get("loading_conditions") or []):
        if not isinstance(item, dict):
            raise HullError(f"metadata.loading_conditions.{i}", "must be an object")
    for name, value in (metadata.get("parameters") or {}).items():
        if isinstance(value, bool) or not (value is None or isinstance(value, (int, float))):
            raise HullError(f"metadata.parameters.{name}", "must be a number or null (a generator's parameter)")
