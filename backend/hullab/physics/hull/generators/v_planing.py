"""The hard-chine V planing hull."""

from __future__ import annotations

import math

import numpy as np

from ..types import Hull, Section
from .common import _dedupe, _err, _hull, _positive, _stations


def v_planing(length_m: float = 0.64, chine_beam_m: float = 0.18, deadrise_deg: float = 20.0,
              depth_m: float = 0.10, keel_half_width_m: float = 0.0, flare_deg: float = 0.0,
              bow_length_frac: float = 0.4, draft_m: float | None = None, n_stations: int = 21,
              chine_height_m: float | None = None, transom_beam_m: float | None = None,
              name: str = "v_planing") -> Hull:
    """Hard-chine V hull (constant deadrise aft body) with a tapering bow.

    Full section (at the start of the bow, x_b = L (1 - bow_length_frac), and, without a
    transom taper, everywhere aft of it): keel (0, 0), flat-keel edge (k, 0) if the flat-keel
    half-width k > 0, chine (b/2, z_c) with z_c = (b/2 - k) tan(beta) for the constant
    deadrise beta, then a straight topside flared ``flare_deg`` outward from vertical to the
    deck edge at z = D. The keel is always on the baseline (z = 0).

    Chine height: without ``chine_height_m`` it follows from beta, b and k
    (``keel_half_width_m``). With ``chine_height_m`` h_c the chine is put at that height by
    *deriving the flat keel*: k = b/2 - h_c / tan(beta) (deadrise and chine beam kept, keel on
    the baseline). So h_c can be at most the pure-V height (b/2) tan(beta) (k = 0) and must be
    below the deck; a flat bottom (beta = 0) has its chine on the baseline and takes no
    chine height. ``keel_half_width_m`` must then be left at 0 or agree with the derived k.
    Violations raise ``HullError("parameters.chine_height_m", ...)``.

    Transom taper: with ``transom_beam_m`` b_t (0 < 2k < b_t <= b) the chine half-breadth
    varies linearly from b_t/2 at the transom (x = 0) to b/2 at x_b: the aft body is
    monohedral (deadrise beta and flat keel k unchanged at every station, so the chine is a
    straight line in plan and profile, z_c(x) = (b(x)/2 - k) tan(beta), lower at a narrower
    transom), and the topside keeps its flare up to the deck at D. ``chine_height_m`` is the
    height at the full-beam section x_b (and of the bow). Without a parallel aft body
    (``bow_length_frac`` = 1) the transom beam must equal the chine beam.

    Bow: forward of x_b all half-breadths of the full section are scaled by f(s) = 1 - s^2,
    s = (x - x_b)/(L - x_b), which keeps the waterlines tangent to the aft body and closes
    them at a sharp stem at x = L (zero breadth). Heights are unchanged, so the local deadrise
    grows towards the bow (tan beta / f), as on real planing hulls; there is no forefoot rise.
    ``draft_m`` (metadata only) defaults to the chine height of the full section.
    """
    _positive(length_m=length_m, chine_beam_m=chine_beam_m, depth_m=depth_m)
    if not (0.0 <= deadrise_deg < 80.0):
        raise _err("deadrise_deg", f"must be from 0 to 80 deg, got {deadrise_deg!r}")
    if not (0.0 <= keel_half_width_m < chine_beam_m / 2):
        raise _err("keel_half_width_m", f"must be from 0 to half the chine beam "
                                        f"({chine_beam_m / 2:g} m), got {keel_half_width_m!r}")
    if not (-45.0 < flare_deg < 60.0):
        raise _err("flare_deg", f"must be between -45 and 60 deg, got {flare_deg!r}")
    if not (0.0 < bow_length_frac <= 1.0):
        raise _err("bow_length_frac", f"must be in (0, 1], got {bow_length_frac!r}")
    half_b = chine_beam_m / 2
    tan_b = math.tan(math.radians(deadrise_deg))
    if chine_height_m is None:
        k = keel_half_width_m
        z_chine = (half_b - k) * tan_b
        if z_chine >= depth_m:
            raise _err("deadrise_deg", f"chine height (b/2 - k) tan(beta) = {z_chine:.4g} m is not "
                                       f"below the depth {depth_m:g} m; reduce the deadrise or chine "
                                       "beam, widen the flat keel, or give chine_height_m")
    else:
        if not (isinstance(chine_height_m, (int, float)) and math.isfinite(chine_height_m)
                and chine_height_m > 0):
            raise _err("chine_height_m", f"must be a positive number of metres, got {chine_height_m!r}")
        if deadrise_deg == 0.0:
            raise _err("chine_height_m", "a flat bottom (deadrise 0) has its chine on the baseline; "
                                         "leave chine_height_m empty or give a deadrise")
        if chine_height_m >= depth_m:
            raise _err("chine_height_m", f"{chine_height_m:g} m must be below the depth {depth_m:g} m")
        z_v = half_b * tan_b
        if chine_height_m > z_v * (1.0 + 1e-12):
            raise _err("chine_height_m",
                       f"{chine_height_m:g} m is above the pure-V chine height (b/2) tan(beta) = "
                       f"{z_v:.4g} m for chine beam {chine_beam_m:g} m and deadrise "
                       f"{deadrise_deg:g} deg (the keel stays on the baseline); lower it, or "
                       "increase the deadrise or the chine beam")
        z_chine = float(chine_height_m)
        k = max(0.0, half_b - z_chine / tan_b)
        if keel_half_width_m > 0 and abs(keel_half_width_m - k) > 1e-9 * max(half_b, 1.0):
            raise _err("chine_height_m",
                       f"chine height {z_chine:g} m needs a flat keel of half-width {k:.6g} m "
                       f"with deadrise {deadrise_deg:g} deg and chine beam {chine_beam_m:g} m, "
                       f"but keel_half_width_m = {keel_half_width_m:g} m; give only one of them")
    x_b = length_m * (1.0 - bow_length_frac)
    if transom_beam_m is None:
        half_t = half_b
    else:
        if not (isinstance(transom_beam_m, (int, float)) and math.isfinite(transom_beam_m)):
            raise _err("transom_beam_m", f"must be a number of metres, got {transom_beam_m!r}")
        if not (2 * k < transom_beam_m <= chine_beam_m * (1.0 + 1e-12)):
            raise _err("transom_beam_m",
                       f"{transom_beam_m:g} m must be wider than the flat keel ({2 * k:.4g} m) and "
                       f"not wider than the chine beam {chine_beam_m:g} m")
        half_t = min(half_b, 0.5 * transom_beam_m)
        if x_b <= 0.0 and half_t < half_b:
            raise _err("transom_beam_m", "bow_length_frac = 1 leaves no aft body to taper: the "
                                         "transom beam must equal the chine beam")
    tan_f = math.tan(math.radians(flare_deg))

    def full_section(hb: float) -> tuple[np.ndarray, np.ndarray, float, float]:
        zc = (hb - k) * tan_b if chine_height_m is None or hb < half_b else z_chine
        yd = hb + (depth_m - zc) * tan_f
        if k > 0:
            return np.array([0.0, k, hb, yd]), np.array([0.0, 0.0, zc, depth_m]), zc, yd
        return np.array([0.0, hb, yd]), np.array([0.0, zc, depth_m]), zc, yd

    y0, z0, _, y_deck = full_section(half_b)
    if y_deck <= 0:
        raise _err("flare_deg", f"tumblehome closes the deck (deck half-breadth {y_deck:.4g} m)")
    _, _, z_chine_t, y_deck_t = full_section(half_t)
    if y_deck_t <= 0:
        raise _err("flare_deg", f"tumblehome closes the deck at the transom "
                                f"(deck half-breadth {y_deck_t:.4g} m)")
    draft = z_chine if draft_m is None else draft_m
    if draft_m is not None:
        _positive(draft_m=draft_m)
    if not (0 < draft < depth_m):
        raise _err("draft_m", f"draft {draft:g} m must be above the keel and below the depth {depth_m:g} m")
    xs = _stations(length_m, n_stations)
    secs = []
    for x in xs:
        if x <= x_b:
            hb = half_b if x_b <= 0 else half_t + (half_b - half_t) * x / x_b
            y, z, _, _ = full_section(hb) if hb < half_b else (y0, z0, 0, 0)
            secs.append(Section(float(x), y.copy(), z.copy()))
            continue
        s = (x - x_b) / (length_m - x_b)
        f = max(0.0, 1.0 - s * s)
        y, z = _dedupe(y0 * f, z0.copy())
        secs.append(Section(float(x), y, z))
    params = dict(length_m=length_m, chine_beam_m=chine_beam_m, deadrise_deg=deadrise_deg,
                  depth_m=depth_m, keel_half_width_m=k, flare_deg=flare_deg,
                  bow_length_frac=bow_length_frac, draft_m=draft, n_stations=int(n_stations),
                  chine_height_m=chine_height_m, transom_beam_m=transom_beam_m)
    notes = ["transom at x = 0, sharp stem at x = L",
             "bow half-breadths scaled by 1 - s^2; keel on the baseline throughout"]
    if chine_height_m is not None:
        notes.append(f"chine height {z_chine:g} m given: flat-keel half-width derived, k = {k:.6g} m")
    if half_t < half_b:
        notes.append(f"chine beam tapers linearly from {2 * half_t:g} m at the transom to "
                     f"{chine_beam_m:g} m at x = {x_b:.4g} m (constant deadrise and flat keel)")
    hull = _hull("v_planing", name, secs, params, draft, notes)
    pt = hull.metadata["particulars"]
    pt["chine_height_m"] = z_chine
    pt["keel_half_width_m"] = k
    pt["transom_chine_beam_m"] = 2 * half_t
    pt["transom_chine_height_m"] = z_chine_t
    return hull
