"""JSON that is safe to store and to serve: NaN/Inf become ``null``, numpy becomes Python.

SQLite's JSON column would store ``NaN`` (which ``json_valid`` rejects) and Starlette refuses
to render it, so every result passes through :func:`to_jsonable` before it is stored or sent.
JSON that comes in is read by :func:`load_json` (finite numbers, bounded depth), which the
hull readers in ``physics`` share and the API reaches through this module.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import orjson

from hullab.physics.strict_json import MAX_JSON_DEPTH, JSONRefused, load_json

__all__ = ["MAX_JSON_DEPTH", "JSONRefused", "load_json", "to_jsonable", "canonical_json", "sha256_hex",
           "dumps_bytes", "loads_stored"]

#: orjson writes NaN and infinities as null, numpy natively, and datetimes in ISO 8601 as
#: :func:`to_jsonable` does; dataclasses go through :func:`to_jsonable` so that ``to_dict`` wins.
_ORJSON_OPTIONS = orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS | orjson.OPT_PASSTHROUGH_DATACLASS


def to_jsonable(value: Any) -> Any:
    """Recursively convert ``value`` to plain JSON types; non-finite floats become ``None``."""
    if value is None or isinstance(value, (bool, str, int)) and not isinstance(value, np.generic):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, np.ndarray):
        return [to_jsonable(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return to_jsonable(value.item())
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [to_jsonable(v) for v in value]
    if callable(getattr(value, "to_dict", None)):  # the object's own JSON form wins
        return to_jsonable(value.to_dict())
    if hasattr(value, "model_dump"):  # pydantic models
        return to_jsonable(value.model_dump(mode="json"))
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return to_jsonable({f.name: getattr(value, f.name) for f in dataclasses.fields(value)})
    if isinstance(value, Path):
        return str(value)
    if hasattr(value, "isoformat"):
        return value.isoformat()
    raise TypeError(f"not JSON-serialisable: {type(value).__name__}")


def canonical_json(value: Any) -> str:
    """Deterministic compact JSON (sorted keys) of :func:`to_jsonable` ``value``, for hashing."""
    return json.dumps(to_jsonable(value), sort_keys=True, separators=(",", ":"), allow_nan=False)


def sha256_hex(value: Any) -> str:
    return hashlib.sha256(canonical_json(value).encode()).hexdigest()


def dumps_bytes(value: Any) -> bytes:
    """Compact UTF-8 JSON of ``value`` with :func:`to_jsonable`'s meaning, about 20x faster (a
    147 kB job list: 0.5 ms instead of 10 ms). What orjson cannot write (integers beyond 64
    bits, odd containers) takes the slow path, so the output never differs in meaning."""
    try:
        return orjson.dumps(value, default=_orjson_default, option=_ORJSON_OPTIONS)
    except (TypeError, orjson.JSONEncodeError):
        return json.dumps(to_jsonable(value), allow_nan=False, ensure_ascii=False,
                          separators=(",", ":")).encode("utf-8")


def _orjson_default(value: Any) -> Any:
    converted = to_jsonable(value)
    if converted is value:
        raise TypeError(f"not JSON-serialisable: {type(value).__name__}")
    return converted


def loads_stored(text: str | bytes) -> Any:
    """Read JSON that hullab stored itself (the database's JSON columns): orjson, or the standard
    library for text orjson refuses (a NaN written by a release before results were cleaned)."""
    try:
        return orjson.loads(text)
    except orjson.JSONDecodeError:
        return json.loads(text)
