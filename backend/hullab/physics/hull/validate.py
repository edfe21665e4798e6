"""Validation of hull sections: every reader and generator passes its stations through here.

Rules (a :class:`~hullab.physics.hull.types.Section` is a port half-section, keel to deck):

* at least 3 stations, no two at the same ``x``, at least one with breadth;
* each station has at least 2 points, all finite, half-breadths ``y >= 0``;
* heights never go back down from keel to deck (``z[k+1] >= z[k]``): equal heights are
  allowed, because a flat bottom or a flat deck is a run of points at one height;
* no two consecutive points are equal. Readers merge exact repeats silently (an offsets
  table often repeats a knuckle point) *before* validating, so here a repeat is an error:
  the invariant "no zero-length segment" then holds for all validated hulls;
* the closed full section (port half, deck line, starboard mirror, keel line) does not cross
  itself.

Why the self-intersection test is structural rather than a general segment test: with ``z``
non-decreasing and ``y >= 0``, two segments of the port half can only meet inside a run of
points at one height, so the polygon crosses itself exactly when such a run doubles back
(its ``y`` not strictly monotone), when the bottom run at the lowest height runs inward
(the closing keel line ``-y0 -> y0`` then overlaps it), or when the top run runs outward
(the deck line overlaps it). Points on the centre plane (``y = 0``) where the mirror touches
are allowed: they give zero-width slivers or pinches that add nothing to any area integral
(stem sections, all-zero end sections of a Wigley hull, a bulb whose neck closes).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from .limits import check_station_counts
from .types import HullError, Section

#: ``locate(station, point, field)`` -> location text of a HullError. ``station`` is the
#: index in the given sequence (``None`` for the whole hull), ``point`` the index in the
#: station (``None`` for the whole station), ``field`` ``"x_m"``, ``"y_m"``, ``"z_m"`` or None.
Locator = Callable[[int | None, int | None, str | None], str]


def json_locator(station: int | None, point: int | None, field: str | None) -> str:
    """Default locations as JSON paths of :meth:`Hull.to_dict`: ``stations[3].z_m[2]``."""
    if station is None:
        return "stations"
    loc = f"stations[{station}]"
    if field is not None:
        loc += f".{field}"
        if point is not None and field != "x_m":
            loc += f"[{point}]"
    elif point is not None:
        loc += f" point {point}"
    return loc


def _tol(values: np.ndarray) -> float:
    """Absolute tolerance for "equal" coordinates: 1e-9 of the section's size (at least 1e-12)."""
    scale = float(np.max(np.abs(values))) if values.size else 0.0
    return max(1e-12, 1e-9 * scale)


def validate_section(section: Section, index: int = 0, locate: Locator = json_locator) -> None:
    """Check one station; raise :class:`HullError` naming the station/point and the reason."""
    x, y, z = section.x, np.asarray(section.y, dtype=float), np.asarray(section.z, dtype=float)
    if not np.isfinite(x):
        raise HullError(locate(index, None, "x_m"), f"station position is not finite: {x}")
    if y.ndim != 1 or z.ndim != 1 or y.shape != z.shape:
        raise HullError(locate(index, None, None),
                        f"y_m and z_m must be 1-D of equal length, got {y.shape} and {z.shape}")
    if y.size < 2:
        raise HullError(locate(index, None, None),
                        f"station at x = {x:g} m has {y.size} point(s); at least 2 are needed")
    for name, v in (("y_m", y), ("z_m", z)):
        bad = np.flatnonzero(~np.isfinite(v))
        if bad.size:
            k = int(bad[0])
            raise HullError(locate(index, k, name), "NaN" if np.isnan(v[k]) else f"not finite: {v[k]}")
    neg = np.flatnonzero(y < 0)
    if neg.size:
        k = int(neg[0])
        raise HullError(locate(index, k, "y_m"), f"negative half-breadth {y[k]:g} m")
    tz, ty = _tol(z), _tol(y)
    dz, dy = np.diff(z), np.diff(y)
    down = np.flatnonzero(dz < -tz)
    if down.size:
        k = int(down[0]) + 1
        raise HullError(locate(index, k, "z_m"),
                        f"points out of order: z goes down from {z[k - 1]:g} m to {z[k]:g} m "
                        "(points must run from keel to deck, z never decreasing)")
    flat = np.abs(dz) <= tz
    dup = np.flatnonzero(flat & (np.abs(dy) <= ty))
    if dup.size:
        k = int(dup[0]) + 1
        raise HullError(locate(index, k, None),
                        f"point {k} repeats point {k - 1} (y = {y[k]:g} m, z = {z[k]:g} m)")
    if np.all(flat):
        raise HullError(locate(index, None, None),
                        f"all points at the same height z = {z[0]:g} m: a section needs height")
    # Runs of points at one height (maximal blocks of consecutive flat segments).
    k = 0
    n_seg = dz.size
    while k < n_seg:
        if not flat[k]:
            k += 1
            continue
        a = k
        while k < n_seg and flat[k]:
            k += 1
        b = k  # points a..b are at one height
        sign = np.sign(dy[a:b])
        if np.any(sign != sign[0]):
            j = a + int(np.flatnonzero(sign != sign[0])[0])  # the turning point
            raise HullError(locate(index, j, "y_m"),
                            f"self-intersecting section: at z = {z[a]:g} m the points double back "
                            f"(y {y[j - 1]:g} -> {y[j]:g} -> {y[j + 1]:g} m)")
        if a == 0 and sign[0] < 0:
            raise HullError(locate(index, 1, "y_m"),
                            f"self-intersecting section: bottom points at z = {z[0]:g} m run "
                            "inward, so the closing keel line overlaps them; list a flat bottom "
                            "from the centre plane outward")
        if b == y.size - 1 and sign[0] > 0:
            raise HullError(locate(index, b, "y_m"),
                            f"self-intersecting section: deck points at z = {z[b]:g} m run "
                            "outward, so the closing deck line overlaps them; list a flat deck "
                            "from the deck edge inward")


def validate_sections(sections: Sequence[Section], locate: Locator = json_locator) -> None:
    """Check a hull's stations (in the given order); raise :class:`HullError` on the first fault.

    Parameters
    ----------
    sections : the stations, any order (a :class:`Hull` sorts them by ``x``).
    locate : formats error locations; readers pass one that names their own rows/paths
        (``"line 7, column z_m"``). Default: JSON paths (``"stations[3].z_m[2]"``).
    """
    sections = list(sections)
    if len(sections) < 3:
        raise HullError(locate(None, None, None),
                        f"a hull needs at least 3 stations, got {len(sections)}")
    check_station_counts(len(sections), [len(s.y) for s in sections], locate(None, None, None))
    for i, s in enumerate(sections):
        validate_section(s, i, locate)
    xs = np.array([s.x for s in sections], dtype=float)
    tx = _tol(xs)
    order = np.argsort(xs, kind="stable")
    gaps = np.diff(xs[order])
    same = np.flatnonzero(gaps <= tx)
    if same.size:
        i, j = sorted((int(order[same[0]]), int(order[same[0] + 1])))
        raise HullError(locate(j, None, "x_m"),
                        f"duplicate station x = {xs[j]:g} m (same as {locate(i, None, None)})")
    if all(float(np.max(s.y)) <= 0.0 for s in sections):
        raise HullError(locate(None, None, None), "hull has no breadth: every half-breadth is zero")
