"""The round-bilge ship: superelliptic sections scaled to a sectional-area curve."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq, fsolve

from ..types import Hull, Section
from .common import _err, _hull, _positive, _stations

_N_MIN, _N_MAX = 0.35, 60.0  # superellipse exponents: hollow (n < 1) ... nearly a rectangle


def _superellipse(n: float, points: int) -> tuple[np.ndarray, np.ndarray]:
    """Unit quadrant keel (0,0) -> waterline (1,1) of u^n + (1 - v)^n = 1 in (u, v) = (y/b, z/T)."""
    t = np.linspace(0.0, 0.5 * np.pi, points)
    u = np.sin(t) ** (2.0 / n)
    v = 1.0 - np.cos(t) ** (2.0 / n)
    u[-1], v[-1] = 1.0, 1.0
    return u, v


def _quadrant_fraction(n: float, points: int) -> float:
    """Area of the discrete unit quadrant polygon (closed via (0,1)) over the unit square."""
    u, v = _superellipse(n, points)
    py, pz = np.append(u, 0.0), np.append(v, 1.0)
    return 0.5 * float(np.sum(py * np.roll(pz, -1) - np.roll(py, -1) * pz))


def _exponent_for(c: float, points: int) -> float:
    ln = brentq(lambda ln: _quadrant_fraction(math.exp(ln), points) - c,
                math.log(_N_MIN), math.log(_N_MAX), xtol=1e-13)
    return math.exp(ln)


def _sac(xi: np.ndarray, pa: float, pf: float) -> np.ndarray:
    p = np.where(xi < 0, pa, pf)
    return 1.0 - np.abs(xi) ** p


def round_bilge(length_m: float = 100.0, breadth_m: float = 16.0, draft_m: float = 6.0,
                depth_m: float = 10.0, Cb: float = 0.6, Cm: float = 0.95, Cwp: float | None = None,
                lcb_frac: float = 0.0, n_stations: int = 21, points: int = 25,
                flare_deg: float = 0.0, flare_aft_deg: float | None = None,
                name: str = "round_bilge") -> Hull:
    """Smooth round-bilge hull from principal particulars (L, B, T, D, Cb, Cm; optional Cwp, LCB).

    Construction (our own parametric form, documented so results can be judged):

    * Sectional-area curve A(x)/A_m = 1 - |xi|^p, xi = (x - L/2)/(L/2), with exponents p_aft,
      p_fwd solved so that Cp = Cb/Cm and LCB = L/2 + lcb_frac L *on the discrete stations by
      the trapezoid rule* (what hydrostatics integrates), not only in the continuous limit.
    * Waterline half-breadth b(x) = B/2 (1 - |xi|^q), q solved for Cwp (trapezoid). Without
      Cwp the waterline follows the area curve (q = p): all sections are then similar.
    * Each section below the waterline is a superellipse quadrant (y/b)^n + ((T - z)/T)^n = 1
      from keel (0, 0) to waterline (b, T): n = 2 is elliptic, n -> infinity a box with a
      sharp bilge, n = 1 a V, n < 1 a hollow section. n is solved per station so that the
      *polygon* area equals Cm B T A(x)/A_m exactly; at midship this gives Cm.
    * Above the waterline (flare, ``flare_deg`` / ``flare_aft_deg``): the side is a straight
      line from the waterline point (b, T) sloping outward at the local flare angle
      phi(x) = phi_end |xi| from vertical (zero at midship, growing linearly to ``flare_deg``
      at the forward end and ``flare_aft_deg`` at the aft end; default: the same as forward),
      capped at the moulded half-breadth B/2, so the breadth never exceeds B:
      y(z) = min(B/2, b + (z - T) tan phi). Where the cap is reached below the deck a knuckle
      point (B/2, z_k) is added. The flare makes a knuckle at the design waterline and changes
      nothing below it (the particulars at T are those without flare); it widens the
      waterplane at deeper drafts, as a containership's bow flare and wide stern do. With the
      default 0 the side is vertical up to the deck at D (tangent-continuous for n > 1).
      The zero-breadth end stations flare too (a V above T).
    * A station is inserted at midship if the spacing misses it; the end stations have zero
      breadth below the waterline.

    Cross-checks: draft < depth, Cb <= Cm, Cp = Cb/Cm in [0.5, 0.95], Cwp >= Cp (a section
    cannot exceed its bounding rectangle), every section coefficient reachable, flare angles
    from 0 to 60 deg.
    """
    _positive(length_m=length_m, breadth_m=breadth_m, draft_m=draft_m, depth_m=depth_m)
    if draft_m >= depth_m:
        raise _err("draft_m", f"draft {draft_m:g} m must be below the depth {depth_m:g} m")
    if not (0.0 < Cm < 1.0):
        raise _err("Cm", f"must be between 0 and 1, got {Cm!r}")
    if not (0.0 < Cb <= Cm):
        raise _err("Cb", f"Cb = {Cb!r} must be positive and not above Cm = {Cm:g}")
    cp = Cb / Cm
    if not (0.5 <= cp <= 0.95):
        raise _err("Cb", f"prismatic coefficient Cp = Cb/Cm = {cp:.4f} must be from 0.5 to 0.95")
    if Cwp is not None and not (cp <= Cwp < 1.0):
        raise _err("Cwp", f"Cwp = {Cwp!r} must be from Cp = Cb/Cm = {cp:.4f} up to 1 "
                          "(a section cannot exceed its bounding rectangle)")
    if not (-0.1 <= lcb_frac <= 0.1):
        raise _err("lcb_frac", f"must be from -0.1 to 0.1 (fraction of L from midship), got {lcb_frac!r}")
    if not (isinstance(points, (int, np.integer)) and points >= 5):
        raise _err("points", f"must be an integer >= 5, got {points!r}")
    flare_aft = flare_deg if flare_aft_deg is None else flare_aft_deg
    for nm, v in (("flare_deg", flare_deg), ("flare_aft_deg", flare_aft)):
        if not (isinstance(v, (int, float)) and 0.0 <= v <= 60.0):
            raise _err(nm, f"must be from 0 to 60 deg (outward from vertical), got {v!r}")
    xs = np.union1d(_stations(length_m, n_stations), [0.5 * length_m])
    xi = (xs - 0.5 * length_m) / (0.5 * length_m)

    def sac_eqs(lnp: np.ndarray) -> np.ndarray:
        w = _sac(xi, math.exp(lnp[0]), math.exp(lnp[1]))
        cpd = np.trapezoid(w, xi) / 2.0
        lcb = np.trapezoid(w * xi, xi) / np.trapezoid(w, xi) / 2.0  # fraction of L from midship
        return np.array([cpd - cp, lcb - lcb_frac])

    p0 = math.log(cp / (1.0 - cp))
    sol, info, ok, msg = fsolve(sac_eqs, [p0, p0], full_output=True, xtol=1e-13)
    if ok != 1 or np.max(np.abs(sac_eqs(sol))) > 1e-9:
        raise _err("lcb_frac", f"cannot reach Cp = {cp:.4f} with LCB at {lcb_frac:+g} L from "
                               f"midship on {len(xs)} stations ({msg.strip()})")
    pa, pf = math.exp(sol[0]), math.exp(sol[1])
    w_a = np.clip(_sac(xi, pa, pf), 0.0, None)
    if Cwp is None:
        w_wl = w_a.copy()
        q = None
    else:
        def cwp_eq(lnq: float) -> float:
            return float(np.trapezoid(1.0 - np.abs(xi) ** math.exp(lnq), xi) / 2.0 - Cwp)
        try:
            q = math.exp(brentq(cwp_eq, math.log(0.05), math.log(500.0), xtol=1e-13))
        except ValueError:
            raise _err("Cwp", f"cannot reach Cwp = {Cwp:g} on {len(xs)} stations") from None
        w_wl = np.clip(1.0 - np.abs(xi) ** q, 0.0, None)
    c_lo, c_hi = _quadrant_fraction(_N_MIN, points), _quadrant_fraction(_N_MAX, points)
    half_beam = 0.5 * breadth_m
    phis = np.radians(np.abs(xi) * np.where(xi < 0, flare_aft, flare_deg))

    def topside(b: float, phi: float) -> tuple[list[float], list[float]]:
        """Points above the waterline point (b, T): straight flare capped at B/2, to the deck."""
        t = math.tan(phi)
        y_deck = b + (depth_m - draft_m) * t
        if y_deck <= half_beam:
            return [y_deck], [depth_m]
        z_k = draft_m + (half_beam - b) / t
        if z_k <= draft_m * (1.0 + 1e-12):  # already at B/2 at the waterline: vertical side
            return [half_beam], [depth_m]
        return [half_beam, half_beam], [z_k, depth_m]

    secs = []
    exps = []
    for x, wa, ww, phi in zip(xs, w_a, w_wl, phis):
        b = half_beam * ww
        if b <= 1e-12 * breadth_m or wa <= 0.0:
            u, v = _superellipse(2.0, points)
            ty, tz = topside(0.0, phi)
            secs.append(Section(float(x), np.append(np.zeros(points), ty),
                                np.append(v * draft_m, tz)))
            exps.append(None)
            continue
        c = Cm * wa / ww
        if not (c_lo <= c <= c_hi):
            raise _err("Cwp" if Cwp is not None else "Cm",
                       f"the section at x = {x:.4g} m would need a section coefficient {c:.3f}, "
                       f"outside the reachable {c_lo:.3f} ... {c_hi:.3f}; bring Cwp closer to Cp")
        n = _exponent_for(c, points)
        u, v = _superellipse(n, points)
        ty, tz = topside(b, phi)
        secs.append(Section(float(x), np.append(b * u, ty), np.append(draft_m * v, tz)))
        exps.append(n)
    params = dict(length_m=length_m, breadth_m=breadth_m, draft_m=draft_m, depth_m=depth_m,
                  Cb=Cb, Cm=Cm, Cwp=Cwp, lcb_frac=lcb_frac, n_stations=int(n_stations),
                  points=int(points), flare_deg=flare_deg, flare_aft_deg=flare_aft_deg)
    above = ("vertical sides above the waterline" if flare_deg == 0 and flare_aft == 0 else
             f"sides above the waterline flared phi = phi_end |xi| (forward end {flare_deg:g} deg, "
             f"aft end {flare_aft:g} deg), capped at B/2")
    hull = _hull("round_bilge", name, secs, params, draft_m,
                 ["sectional-area curve 1 - |xi|^p (p aft/fwd), waterline 1 - |xi|^q, "
                  f"superelliptic sections, {above}"])
    hull.metadata["shape"] = {"p_aft": pa, "p_fwd": pf, "q_waterline": q,
                              "midship_exponent": exps[int(np.argmin(np.abs(xi)))],
                              "flare_fwd_deg": flare_deg, "flare_aft_deg": flare_aft}
    return hull
