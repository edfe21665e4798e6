"""Box and the mathematical hulls: Wigley (parabolic) and Wigley I (Journee's)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..types import Hull, Section
from .common import _err, _hull, _positive, _stations


def box(length_m: float, breadth_m: float, depth_m: float, n_stations: int = 21,
        draft_m: float | None = None, name: str = "box") -> Hull:
    """Rectangular barge: every station the rectangle keel (0,0), bilge (B/2,0), deck (B/2,D).

    ``draft_m`` (design draft, default D/2) only goes into metadata. The keel-centre point and
    the bilge share z = 0: a flat bottom is a valid run of equal heights.
    Reference values: V = L B T, KB = T/2, BMt = B^2/(12 T) (docs/notes/stability.md section 4).
    """
    _positive(length_m=length_m, breadth_m=breadth_m, depth_m=depth_m)
    draft = 0.5 * depth_m if draft_m is None else draft_m
    _positive(draft_m=draft)
    if draft >= depth_m:
        raise _err("draft_m", f"draft {draft:g} m must be below the depth {depth_m:g} m")
    xs = _stations(length_m, n_stations)
    y = np.array([0.0, breadth_m / 2, breadth_m / 2])
    z = np.array([0.0, 0.0, depth_m])
    secs = [Section(float(x), y.copy(), z.copy()) for x in xs]
    params = dict(length_m=length_m, breadth_m=breadth_m, depth_m=depth_m,
                  n_stations=int(n_stations), draft_m=draft)
    return _hull("box", name, secs, params, draft, [])


def _zeta_grid(draft: float, depth: float, points: int) -> tuple[np.ndarray, np.ndarray]:
    """Heights: ``points - 1`` equally spaced from keel to the waterline, then the deck."""
    if not (isinstance(points, (int, np.integer)) and points >= 4):
        raise _err("points", f"must be an integer >= 4, got {points!r}")
    z = np.append(np.linspace(0.0, draft, int(points) - 1), depth)
    zeta = np.clip((draft - z) / draft, 0.0, 1.0)  # depth below the waterline / T; 0 above it
    return z, zeta


def _mathematical_hull(kind: str, eta: Callable[[np.ndarray, np.ndarray], np.ndarray],
                       length_m: float, breadth_m: float, draft_m: float, depth_m: float,
                       n_stations: int, points: int, name: str, notes: list[str]) -> Hull:
    _positive(length_m=length_m, breadth_m=breadth_m, draft_m=draft_m, depth_m=depth_m)
    if draft_m >= depth_m:
        raise _err("draft_m", f"draft {draft_m:g} m must be below the depth {depth_m:g} m")
    xs = _stations(length_m, n_stations)
    z, zeta = _zeta_grid(draft_m, depth_m, points)
    secs = []
    for x in xs:
        xi = (x - 0.5 * length_m) / (0.5 * length_m)
        y = 0.5 * breadth_m * np.clip(eta(np.full_like(zeta, xi), zeta), 0.0, None)
        y[np.abs(y) < 1e-15 * breadth_m] = 0.0
        secs.append(Section(float(x), y, z.copy()))
    params = dict(length_m=length_m, breadth_m=breadth_m, draft_m=draft_m, depth_m=depth_m,
                  n_stations=int(n_stations), points=int(points))
    return _hull(kind, name, secs, params, draft_m, notes)


_WALL_NOTE = ("above the design waterline the hull is wall-sided at the waterline half-breadth "
              "(the formula is defined only below it)")
_END_NOTE = ("end stations at x = 0 and x = L have zero breadth (valid degenerate sections of zero "
             "area), so trapezoid integrals over the stations need no end correction")


def wigley(length_m: float = 4.0, breadth_m: float = 0.4, draft_m: float = 0.25,
           depth_m: float = 0.4, n_stations: int = 41, points: int = 31, name: str = "wigley") -> Hull:
    """Wigley parabolic hull: y = B/2 (1 - xi^2)(1 - zeta^2), xi = (x - L/2)/(L/2), zeta = (T - z)/T.

    ``zeta`` is the depth below the design waterline over T (the classical formula measures z
    down from the waterline; written with z up from the baseline it is (T - z)/T). Above the
    waterline the sides are vertical at the waterline half-breadth. End stations have zero
    breadth. Analytic: V = 4/9 L B T, Cm = Cp = Cwp = 2/3, KB = 5T/8, BMt = 3B^2/(35T)
    (docs/notes/stability.md section 4).
    """
    return _mathematical_hull(
        "wigley", lambda xi, ze: (1 - xi**2) * (1 - ze**2),
        length_m, breadth_m, draft_m, depth_m, n_stations, points, name, [_WALL_NOTE, _END_NOTE])


def _wigley1_eta(xi: np.ndarray, ze: np.ndarray) -> np.ndarray:
    return (1 - ze**2) * (1 - xi**2) * (1 + 0.2 * xi**2) + ze**2 * (1 - ze**8) * (1 - xi**2) ** 4


def wigley1(length_m: float = 3.0, breadth_m: float = 0.3, draft_m: float = 0.1875,
            depth_m: float = 0.25, n_stations: int = 41, points: int = 31,
            name: str = "wigley I") -> Hull:
    """Journee's Wigley I: y = B/2 [(1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + zeta^2 (1 - zeta^8)(1 - xi^2)^4].

    xi = (x - L/2)/(L/2), zeta = (T - z)/T (depth below the waterline over T). Reference:
    J.M.J. Journee (1992), "Experiments and calculations on four Wigley hullforms", TU Delft
    Ship Hydromechanics Laboratory report 909: the family eta = (1 - zeta^2)(1 - xi^2)
    (1 + c1 xi^2 + c2 xi^4) + c3 zeta^2 (1 - zeta^8)(1 - xi^2)^4 with Wigley I (c1, c2, c3) =
    (0.2, 0, 1), L = 3 m, B = 0.3 m, T = 0.1875 m, Cb = 0.561 (formula as coded in
    weymouth/NumericalShipHydro; integrating it gives Cm = 2/3 + 1/3 - 1/11 = 0.909 and
    Cb = 0.561, the report's values). Depth 0.25 m is our assumption (not part of the formula);
    above the waterline the sides are vertical.
    """
    return _mathematical_hull(
        "wigley1", _wigley1_eta, length_m, breadth_m, draft_m, depth_m, n_stations, points,
        name, [_WALL_NOTE, _END_NOTE, "Journee (1992) TU Delft report 909, Wigley I",
               "depth_m is assumed (the published form is defined up to the waterline)"])
