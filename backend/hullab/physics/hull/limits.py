"""How big a hull hullab accepts. Every analysis walks every station and point, and a stored
hull is sent whole to the dashboard, so an unbounded upload (a 10^6-row offsets CSV) slows
every later request. The limits are far above any real lines plan: the demo containership has
51 stations of 25 points; STL files are sliced into at most 1 000 stations of 1 000 points.
"""

from __future__ import annotations

from .types import HullError

MAX_STATIONS = 1000
MAX_POINTS_PER_STATION = 1000
MAX_POINTS = 100_000
MAX_STL_TRIANGLES = 2_000_000


def check_point_count(n: int, where: str) -> None:
    """Raise at ``where`` (the row or path of the first point over) once ``n`` passes the limit."""
    if n > MAX_POINTS:
        raise HullError(where, f"more than {MAX_POINTS} offset points: the limit is {MAX_POINTS} "
                               "(hullab.physics.hull.limits.MAX_POINTS)")


def check_station_counts(n_stations: int, points_per_station: list[int], where: str) -> None:
    if n_stations > MAX_STATIONS:
        raise HullError(where, f"{n_stations} stations: the limit is {MAX_STATIONS} "
                               "(hullab.physics.hull.limits.MAX_STATIONS)")
    for i, n in enumerate(points_per_station):
        if n > MAX_POINTS_PER_STATION:
            raise HullError(f"{where}, station {i}", f"{n} points: the limit is {MAX_POINTS_PER_STATION} "
                                                     "per station (hullab.physics.hull.limits.MAX_POINTS_PER_STATION)")


def check_triangles(n: int) -> None:
    if n > MAX_STL_TRIANGLES:
        raise HullError("file", f"{n} triangles: the limit is {MAX_STL_TRIANGLES} "
                                "(hullab.physics.hull.limits.MAX_STL_TRIANGLES)")
