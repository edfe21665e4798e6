"""Offsets in long CSV format: one row per point, columns ``x_m,y_m,z_m``.

Layout (see ``examples/README.md``)::

    x_m,y_m,z_m          <- header: exactly these three columns, any order
    0.0,0.0,0.0          <- station x = 0: keel ...
    0.0,1.0,0.0
    0.0,1.0,1.0          <- ... to deck
    5.0,0.0,0.0          <- next station
    ...

* ``x_m`` station position [m] forward of the origin (aft perpendicular), ``y_m`` half-breadth
  to port [m] (>= 0), ``z_m`` height above the baseline [m] (axes of :mod:`hullab.physics.axes`).
* Rows with equal ``x_m`` form one station; they must be contiguous and run keel -> deck.
* Blank lines and lines starting with ``#`` are skipped; line numbers in errors are physical
  lines of the file (header = line 1 when the file has no leading comments).
* A point repeated on the next row (a knuckle written twice) is merged silently.

The long layout follows akira215/pyHydrostatics (research notes, stability.md section 2).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Callable, Sequence

import numpy as np

from ..limits import check_point_count
from ..types import Hull, HullError, Section
from ..validate import validate_sections

COLUMNS = ("x_m", "y_m", "z_m")

#: A parsed point: (x, y, z, tag), where ``tag`` lets a reader name the point's source
#: (a CSV line number, a JSON index) in error messages.
Point = tuple[float, float, float, object]


def decode_text(data: bytes | str) -> str:
    """Bytes as UTF-8 text (a byte-order mark is dropped); HullError if not UTF-8."""
    if isinstance(data, str):
        return data
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise HullError("file", f"not UTF-8 text (byte {exc.start})") from None


def build_sections(points: Sequence[Point],
                   where: Callable[[object, str | None], str]) -> tuple[list[Section], list[list[object]]]:
    """Group points into stations by equal ``x`` (contiguous runs) and merge exact repeats.

    ``where(tag, column)`` names a point's location. Returns the sections and, for each, the
    tags of its kept points (so later validation errors can name the source rows).
    """
    sections: list[Section] = []
    tags: list[list[object]] = []
    seen: dict[float, tuple[object, object]] = {}
    i = 0
    while i < len(points):
        x = points[i][0]
        if x in seen:
            first, last = seen[x]
            raise HullError(where(points[i][3], "x_m"),
                            f"station x = {x:g} m already appeared ({where(first, None)} to "
                            f"{where(last, None)}); rows of a station must be contiguous")
        j = i
        ys: list[float] = []
        zs: list[float] = []
        ts: list[object] = []
        while j < len(points) and points[j][0] == x:
            _, y, z, tag = points[j]
            if not (ys and y == ys[-1] and z == zs[-1]):  # merge an exact repeat silently
                ys.append(y)
                zs.append(z)
                ts.append(tag)
            j += 1
        seen[x] = (points[i][3], points[j - 1][3])
        sections.append(Section(x, np.array(ys), np.array(zs)))
        tags.append(ts)
        i = j
    return sections, tags


def point_locator(sections: Sequence[Section], tags: list[list[object]],
                  where: Callable[[object, str | None], str], span: Callable[[object, object], str],
                  root: str) -> Callable[[int | None, int | None, str | None], str]:
    """``locate(station, point, field)`` for :func:`validate_sections`, naming the source rows:
    ``where(tag, column)`` names one point, ``span(first, last)`` a whole station."""
    def locate(station: int | None, point: int | None, field: str | None) -> str:
        if station is None:
            return root
        ts = tags[station]
        if point is None:
            if field == "x_m":
                return where(ts[0], "x_m")
            return f"{span(ts[0], ts[-1])} (station x = {sections[station].x:g} m)"
        return where(ts[point], field)
    return locate


def validated_sections(points: Sequence[Point], where: Callable[[object, str | None], str],
                       span: Callable[[object, object], str], root: str) -> list[Section]:
    """Stations from points, validated with every error naming the source rows (see
    :func:`point_locator`)."""
    sections, tags = build_sections(points, where)
    validate_sections(sections, point_locator(sections, tags, where, span, root))
    return sections


def _parse_number(text: str, line: int, column: str) -> float:
    loc = f"line {line}, column {column}"
    s = text.strip()
    if not s:
        raise HullError(loc, "empty value")
    try:
        v = float(s)
    except ValueError:
        raise HullError(loc, f"not a number: {s!r}") from None
    if math.isnan(v):
        raise HullError(loc, "NaN")
    if math.isinf(v):
        raise HullError(loc, f"not finite: {s!r}")
    if column == "y_m" and v < 0:
        raise HullError(loc, f"negative half-breadth {v:g} m")
    return v


def read_offsets_csv(data: bytes | str, name: str) -> Hull:
    """Read long-format offsets (``x_m,y_m,z_m``, one row per point) into a validated Hull.

    Raises :class:`HullError` whose location names the CSV line (1-based, physical lines)
    and the column, e.g. ``"line 7, column y_m"`` / ``"not a number: 'abc'"``.
    """
    text = decode_text(data)
    reader = csv.reader(io.StringIO(text))
    header: list[str] | None = None
    index: dict[str, int] = {}
    points: list[Point] = []
    for row in reader:
        line = reader.line_num
        if not row or all(not c.strip() for c in row) or row[0].lstrip().startswith("#"):
            continue
        if header is None:
            header = [c.strip() for c in row]
            loc = f"line {line} (header)"
            dups = sorted({c for c in header if header.count(c) > 1})
            if dups:
                raise HullError(loc, f"duplicate column(s) {', '.join(map(repr, dups))}")
            unknown = [c for c in header if c not in COLUMNS]
            if unknown:
                raise HullError(loc, f"unknown column(s) {', '.join(map(repr, unknown))}; "
                                     "expected exactly x_m, y_m, z_m")
            missing = [c for c in COLUMNS if c not in header]
            if missing:
                raise HullError(loc, f"missing column(s) {', '.join(map(repr, missing))}; "
                                     "expected exactly x_m, y_m, z_m")
            index = {c: header.index(c) for c in COLUMNS}
            continue
        if len(row) != len(header):
            raise HullError(f"line {line}", f"expected {len(header)} values, got {len(row)}")
        x, y, z = (_parse_number(row[index[c]], line, c) for c in COLUMNS)
        check_point_count(len(points) + 1, f"line {line}")
        points.append((x, y, z, line))
    if header is None:
        raise HullError("file", "empty: no header line x_m,y_m,z_m")
    if not points:
        raise HullError("file", "no data rows after the header")

    def where(tag: object, column: str | None) -> str:
        return f"line {tag}" + (f", column {column}" if column else "")

    sections = validated_sections(points, where, lambda a, b: f"lines {a}-{b}", "file")
    return Hull(name=name or "hull", sections=tuple(sections),
                metadata={"source_format": "offsets_csv", "draft_m": None, "warnings": []})
