"""Hull readers: offsets CSV, offsets JSON and STL, all returning a validated :class:`Hull`.

File formats are described in ``examples/README.md``.
"""

from __future__ import annotations

from ..types import Hull, HullError, Section
from .offsets_csv import read_offsets_csv
from .offsets_json import read_offsets_json
from .stl import STL_UNITS, read_stl

#: Formats accepted by :func:`read_hull`.
FORMATS = ("offsets_csv", "json", "stl")


def _in_metres(hull: Hull, units: str) -> Hull:
    """Offsets whose numbers were written in ``units``, converted to metres."""
    k = STL_UNITS[units]
    sections = tuple(Section(s.x * k, s.y * k, s.z * k) for s in hull.sections)
    metadata = dict(hull.metadata)
    metadata["warnings"] = [*metadata.get("warnings", []),
                            f"offsets read in {units} and converted to metres (x 1/{round(1 / k)})"]
    metadata["units"] = units
    return Hull(name=hull.name, sections=sections, metadata=metadata)


def read_hull(data: bytes, format: str, name: str, units: str = "m", half_hull: bool = False) -> Hull:
    """Read ``data`` in ``format`` (one of :data:`FORMATS`) into a validated Hull.

    ``units`` (m, cm or mm) is the unit of the file's numbers, for every format: offsets keep
    their column names (``x_m``…) but with ``units="cm"`` their values are read in centimetres
    and converted, with a warning in the metadata; metadata values keep their own units
    (``draft_m`` in metres). ``half_hull`` applies to STL only: offsets are half-sections.
    """
    if format not in FORMATS:
        raise HullError("format", f"unknown format {format!r}; expected one of {', '.join(FORMATS)}")
    if units not in STL_UNITS:
        raise HullError("units", f"unknown unit {units!r}; expected one of {', '.join(STL_UNITS)}")
    if format == "stl":
        return read_stl(data, name, units=units, half_hull=half_hull)
    hull = read_offsets_csv(data, name) if format == "offsets_csv" else read_offsets_json(data, name)
    return hull if units == "m" else _in_metres(hull, units)


__all__ = ["FORMATS", "STL_UNITS", "read_hull", "read_offsets_csv", "read_offsets_json", "read_stl"]
