"""Free-floating balance: the water plane that carries a weight with B and G on one vertical.

At a prescribed heel the unknowns are the plane offset ``c`` and, for free trim, the trim
angle. Newton's method on (c, trim) uses exact derivatives from the water-line chords (dV/dc = A_wp,
d(V B)/dc = A_wp F, and likewise in trim); steps are damped by halving. This is the draft-inner /
trim-outer scheme of navaltoolbox and Maxsurf, solved jointly (docs/notes/stability.md §1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .axes import cross3, heeling_axes, up_vector
from .hydrostatics import draft_for_volume, hydrostatics, plane_offset, reference_x
from .section_integrals import StationGeometry, Volume, integrate
from .errors import InputError

_MAX_TRIM = np.radians(30.0)


@dataclass(frozen=True)
class Balance:
    """A balanced floating position: heel and trim [rad], plane offset ``c`` [m], its volume."""

    heel: float
    trim: float
    c: float
    vol: Volume
    n: np.ndarray
    converged: bool
    iterations: int


def lever_moments(vol: Volume, n: np.ndarray, g: np.ndarray) -> tuple[float, float]:
    """(righting lever GZ, trimming lever) [m] of buoyancy about G for up-vector ``n``.

    GZ > 0 rights a positive (starboard-down) heel; the trimming lever vanishes in balance.
    """
    e_l, e_t = heeling_axes(n)
    m = cross3(vol.centroid - g, n)
    return float(-m @ e_l), float(m @ e_t)


def _residual(geom, volume, g, heel, trim, c, zeta, length):
    n = up_vector(heel, trim)
    vol = integrate(geom, n, c, zeta)
    _, trim_lever = lever_moments(vol, n, g)
    return np.array([vol.volume / volume - 1.0, vol.volume / volume * trim_lever / length]), vol, n


def _jacobian(geom, volume, g, heel, trim, c, zeta, length, vol, n) -> np.ndarray:
    """Exact d(residual)/d(c, trim) from the water-line chords; no extra clipping.

    The heel alone sets the water-line direction in a station, so c and trim only shift each
    line parallel to itself, by d(offset_i); the immersed area then grows by chord_i d(offset_i)
    and its moment by chord_i (x_i, chord centroid) d(offset_i).
    """
    im = vol.stations
    ct, st = np.cos(trim), np.sin(trim)
    num = c - st * geom.x + (0.0 if zeta is None else zeta)
    d_off = {"c": np.full_like(geom.x, 1.0 / ct), "trim": (-ct * ct * geom.x + num * st) / ct**2}
    dn = {"c": np.zeros(3), "trim": np.array([ct, -st * np.sin(heel), -st * np.cos(heel)])}
    moment = vol.volume * (vol.centroid - g)
    _, e_t = heeling_axes(n)
    columns = []
    for var in ("c", "trim"):
        dc = im.chord * d_off[var]
        gw = geom.weights * dc
        d_vol = gw.sum()
        d_vb = np.array([geom.weights_x @ dc, gw @ im.chord_y, gw @ im.chord_z])
        d_moment = d_vb - d_vol * g
        _, e_t2 = heeling_axes(n + 1e-7 * dn[var]) if var == "trim" else (None, e_t)
        d_e_t = (e_t2 - e_t) / 1e-7 if var == "trim" else np.zeros(3)
        d_lever = (
            cross3(d_moment, n) @ e_t
            + cross3(moment, dn[var]) @ e_t
            + cross3(moment, n) @ d_e_t
        )
        columns.append([d_vol / volume, d_lever / (volume * length)])
    return np.array(columns).T


def balance(
    geom: StationGeometry,
    volume: float,
    g: np.ndarray,
    heel: float,
    trim0: float,
    c0: float,
    *,
    free_trim: bool = True,
    zeta: np.ndarray | None = None,
    tol: float = 1e-9,
    max_iter: int = 40,
) -> Balance:
    """Balance the hull at ``heel`` [rad]: volume ``volume`` [m^3], centre of gravity ``g`` [m].

    With ``free_trim`` False the trim stays ``trim0`` and only the draft is solved.
    """
    if not free_trim:
        n = up_vector(heel, trim0)
        c, vol = draft_for_volume(geom, n, volume, c0, zeta)
        return Balance(heel, trim0, c, vol, n, True, 1)

    length = float(np.ptp(geom.x)) or 1.0
    trim, c = trim0, c0
    f, vol, n = _residual(geom, volume, g, heel, trim, c, zeta, length)
    if not np.isfinite(f[0]) or abs(f[0]) > 0.05:
        # Far from the right volume (a coarse heel step): get the draft right first.
        c, _ = draft_for_volume(geom, n, volume, c, zeta)
        f, vol, n = _residual(geom, volume, g, heel, trim, c, zeta, length)
    for it in range(1, max_iter + 1):
        if np.all(np.isfinite(f)) and np.max(np.abs(f)) < tol:
            return Balance(heel, trim, c, vol, n, True, it)
        jac = _jacobian(geom, volume, g, heel, trim, c, zeta, length, vol, n)
        try:
            step = np.linalg.solve(jac, -f)
        except np.linalg.LinAlgError:
            step = np.full(2, np.nan)
        if not np.all(np.isfinite(step)):
            break
        step[1] = np.clip(step[1], -np.radians(5.0), np.radians(5.0))
        norm0 = np.max(np.abs(f))
        for _ in range(12):  # backtracking: accept the first step that reduces the residual
            c_new, trim_new = c + step[0], float(np.clip(trim + step[1], -_MAX_TRIM, _MAX_TRIM))
            f_new, vol_new, n_new = _residual(geom, volume, g, heel, trim_new, c_new, zeta, length)
            if np.all(np.isfinite(f_new)) and np.max(np.abs(f_new)) < norm0:
                break
            step *= 0.5
        else:
            break  # no descent along the Newton direction: give up and report it
        c, trim, f, vol, n = c_new, trim_new, f_new, vol_new, n_new
    ok = bool(np.all(np.isfinite(f)) and np.max(np.abs(f)) < 1e3 * tol)
    return Balance(heel, trim, c, vol, n, ok, max_iter)


@dataclass(frozen=True)
class FloatingCondition:
    """A loading resolved on a hull: immersed volume, centre of gravity and upright balance."""

    volume: float
    g: np.ndarray
    upright: Balance
    draft_m: float
    trim_deg: float


def draft_at_reference(n: np.ndarray, c: float, x_ref: float) -> float:
    """Moulded draft [m] at ``x_ref`` of the plane ``n . p = c`` on the centre plane."""
    return float((c - n[0] * x_ref) / n[2])


def float_upright(hull, loading, geom: StationGeometry | None = None) -> FloatingCondition:
    """Resolve a :class:`~hullab.physics.loading.Loading` to its upright free-trim balance.

    ``draft_m`` fixes the volume at that even-keel draft; ``displacement_kg`` fixes it by mass.
    Without ``LCG_m`` the hull floats even keel (LCG taken at the even-keel LCB).
    """
    geom = geom or StationGeometry.from_hull(hull)
    x_ref = reference_x(hull)
    n0 = up_vector(0.0, 0.0)
    if loading.draft_m is not None:
        if loading.draft_m >= hull.depth:
            raise InputError("loading.draft_m", f"{loading.draft_m} m is not below the deck ({hull.depth:.4g} m)")
        c0 = plane_offset(n0, x_ref, loading.draft_m)
        vol0 = integrate(geom, n0, c0)
        volume = vol0.volume
        if volume <= 0:
            raise InputError("loading.draft_m", f"the hull is not immersed at {loading.draft_m} m")
    else:
        volume = loading.displacement_kg / loading.rho
        c0 = plane_offset(n0, x_ref, 0.5 * hull.depth)
        try:
            c0, vol0 = draft_for_volume(geom, n0, volume, c0)
        except ArithmeticError:
            raise InputError(
                "loading.displacement_kg", f"{loading.displacement_kg:.6g} kg does not float this hull"
            ) from None
        if draft_at_reference(n0, c0, x_ref) >= hull.depth:
            raise InputError(
                "loading.displacement_kg", f"{loading.displacement_kg:.6g} kg sinks the hull above its deck"
            )
    lcg = vol0.centroid[0] if loading.LCG_m is None else float(loading.LCG_m)
    g = np.array([lcg, float(loading.TCG_m), float(loading.KG_fluid_m)])  # with free surfaces
    if loading.LCG_m is None:
        bal = Balance(0.0, 0.0, c0, vol0, n0, True, 0)
    else:
        bal = balance(geom, volume, g, 0.0, 0.0, c0, free_trim=True)
        if not bal.converged:
            raise InputError("loading.LCG_m", f"no upright balance found for LCG {lcg:.4g} m")
    return FloatingCondition(
        volume=volume,
        g=g,
        upright=bal,
        draft_m=draft_at_reference(bal.n, bal.c, x_ref),
        trim_deg=float(np.degrees(bal.trim)),
    )


def equilibrium_hydrostatics(hull, loading):
    """Hydrostatics of the hull floating freely in ``loading`` (draft and trim solved).

    Returns ``(Hydrostatics, FloatingCondition)``: the particulars at the balanced draft and
    trim, with GM for the loading's KG.
    """
    geom = StationGeometry.from_hull(hull)
    cond = float_upright(hull, loading, geom)
    hs = hydrostatics(hull, cond.draft_m, cond.trim_deg, KG_m=loading.KG_fluid_m, rho=loading.rho,
                      geom=geom)
    return hs, cond


def lcg_for_trim(lcb_m: float, kb_m: float, kg_m: float, trim_deg: float) -> float:
    """The LCG [m, hull x] at which a hull floating upright at ``trim_deg`` (bow up +) with its
    centre of buoyancy at (``lcb_m``, ``kb_m``) is in equilibrium: G on the earth vertical
    through B, which in hull axes leans forward by the trim, LCG = LCB + (KG - KB) tan(trim)."""
    return lcb_m + (kg_m - kb_m) * float(np.tan(np.radians(trim_deg)))
