"""Offsets as JSON, in either of two layouts.

1. Stations (exactly the layout of :meth:`Hull.to_dict`)::

       {"name": "box", "metadata": {...},
        "stations": [{"x_m": 0.0, "y_m": [0.0, 1.0, 1.0], "z_m": [0.0, 0.0, 1.0]}, ...]}

2. Points, one object per point, as the rows of the long CSV
   (:mod:`.offsets_csv`): ``[{"x_m": 0.0, "y_m": 0.0, "z_m": 0.0}, ...]``, grouped into
   stations by equal, contiguous ``x_m``, keel to deck.

Units are metres, axes those of :mod:`hullab.physics.axes`. Unknown keys are errors (a typo
such as ``"y"`` for ``"y_m"`` must not pass silently). Errors name the JSON path, e.g.
``stations[3].y_m[2]`` or ``[17].z_m``. ``NaN``/``Infinity`` literals, overflowing numbers and
deep nesting are refused (:mod:`hullab.physics.strict_json`); ``metadata`` is checked by
:mod:`..metadata`. Exact consecutive repeats are merged, as in the CSV.
"""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np

from ...strict_json import JSONRefused, load_json
from ..limits import check_point_count
from ..metadata import validate_metadata
from ..types import Hull, HullError, Section
from ..validate import validate_sections
from .offsets_csv import COLUMNS, Point, decode_text, validated_sections

STATION_KEYS = ("x_m", "y_m", "z_m")
TOP_KEYS = ("name", "metadata", "stations")


def _number(v: Any, path: str, half_breadth: bool = False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise HullError(path, f"not a number: {v!r}")
    f = float(v)
    if math.isnan(f):
        raise HullError(path, "NaN")
    if math.isinf(f):
        raise HullError(path, f"not finite: {f}")
    if half_breadth and f < 0:
        raise HullError(path, f"negative half-breadth {f:g} m")
    return f


def _unknown_keys(obj: dict, allowed: tuple[str, ...], path: str) -> None:
    extra = [k for k in obj if k not in allowed]
    if extra:
        raise HullError(path or "json", f"unknown key(s) {', '.join(map(repr, extra))}; "
                                        f"expected {', '.join(allowed)}")


def _object_with(obj: Any, keys, path: str) -> None:
    """``obj`` is an object holding exactly ``keys``."""
    if not isinstance(obj, dict):
        raise HullError(path, f"must be an object with x_m, y_m, z_m, got {type(obj).__name__}")
    _unknown_keys(obj, keys, path)
    for k in keys:
        if k not in obj:
            raise HullError(path, f"missing key {k!r}")


def _from_stations(doc: dict) -> list[Section]:
    stations = doc["stations"]
    if not isinstance(stations, list):
        raise HullError("stations", f"must be a list, got {type(stations).__name__}")
    out: list[Section] = []
    n_points = 0
    for i, st in enumerate(stations):
        p = f"stations[{i}]"
        _object_with(st, STATION_KEYS, p)
        n_points += len(st["y_m"]) if isinstance(st["y_m"], list) else 0
        check_point_count(n_points, p)
        x = _number(st["x_m"], f"{p}.x_m")
        cols = {}
        for k in ("y_m", "z_m"):
            vals = st[k]
            if not isinstance(vals, list):
                raise HullError(f"{p}.{k}", f"must be a list of numbers, got {type(vals).__name__}")
            cols[k] = [_number(v, f"{p}.{k}[{j}]", half_breadth=(k == "y_m"))
                       for j, v in enumerate(vals)]
        if len(cols["y_m"]) != len(cols["z_m"]):
            raise HullError(p, f"y_m has {len(cols['y_m'])} values but z_m has {len(cols['z_m'])}")
        ys, zs = [], []
        for y, z in zip(cols["y_m"], cols["z_m"]):
            if not (ys and y == ys[-1] and z == zs[-1]):  # merge exact repeats, as the CSV does
                ys.append(y)
                zs.append(z)
        out.append(Section(x, np.array(ys), np.array(zs)))
    return out


def read_offsets_json(data: bytes | str, name: str) -> Hull:
    """Read JSON offsets (stations layout or list of points) into a validated Hull."""
    text = decode_text(data)
    try:
        doc = load_json(text, brackets=True)
    except json.JSONDecodeError as exc:
        raise HullError("json", f"line {exc.lineno}, column {exc.colno}: {exc.msg}") from None
    except JSONRefused as refused:
        raise HullError(refused.loc, refused.reason) from None
    metadata: dict = {}
    if isinstance(doc, dict):
        _unknown_keys(doc, TOP_KEYS, "")
        if "stations" not in doc:
            raise HullError("stations", "missing: expected {\"stations\": [...]} or a list of points")
        sections = _from_stations(doc)
        if "metadata" in doc:
            if not isinstance(doc["metadata"], dict):
                raise HullError("metadata", "must be an object")
            metadata = dict(doc["metadata"])
            validate_metadata(metadata)
        json_name = doc.get("name")
        if json_name is not None and not isinstance(json_name, str):
            raise HullError("name", f"must be a string, got {json_name!r}")
        validate_sections(sections)
    elif isinstance(doc, list):
        check_point_count(len(doc), f"[{len(doc) - 1}]")
        points: list[Point] = []
        for i, pt in enumerate(doc):
            p = f"[{i}]"
            _object_with(pt, COLUMNS, p)
            x, y, z = (_number(pt[k], f"{p}.{k}", half_breadth=(k == "y_m")) for k in COLUMNS)
            points.append((x, y, z, i))
        if not points:
            raise HullError("json", "empty list: no points")

        def where(tag: object, column: str | None) -> str:
            return f"[{tag}]" + (f".{column}" if column else "")

        sections = validated_sections(points, where, lambda a, b: f"[{a}]-[{b}]", "json")
        json_name = None
    else:
        raise HullError("json", f"expected an object with \"stations\" or a list of points, "
                                f"got {type(doc).__name__}")
    metadata.setdefault("draft_m", None)
    metadata.setdefault("warnings", [])
    metadata["source_format"] = "json"
    return Hull(name=name or json_name or "hull", sections=tuple(sections), metadata=metadata)
