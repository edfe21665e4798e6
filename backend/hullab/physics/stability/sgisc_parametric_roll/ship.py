"""The ship as the criteria see it: particulars resolved from the hull and loading, and GM on a
wave from the balanced upright hull (the package docstring gives the method)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ...axes import up_vector
from ...constants import G
from ...equilibrium import Balance, FloatingCondition, balance, float_upright
from ...errors import InputError
from ...hull.types import Hull
from ...hydrostatics import hydrostatics, perpendiculars, plane_offset, reference_x
from ...loading import Loading
from ...section_integrals import StationGeometry, clip_stations, integrate
from ...waves import RegularWave
from .formulas import _crest_fractions, _nonnegative, _positive, r_pr


@dataclass(frozen=True)
class Particulars:
    """What the criteria need of the ship in its loading condition (SI; ``sources`` says which
    were given and which derived)."""

    length_m: float
    breadth_m: float
    depth_m: float
    draft_m: float
    trim_deg: float
    full_load_draft_m: float
    midship_coefficient: float
    volume_m3: float
    waterplane_area_m2: float
    gm_m: float
    KG_m: float
    LCG_m: float
    bilge_keel_area_m2: float
    sharp_bilge: bool
    speed_mps: float
    froude_number: float
    sources: dict

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


@dataclass
class _Ship:
    hull: Hull
    loading: Loading
    geom: StationGeometry
    cond: FloatingCondition
    x_ref: float
    p: Particulars
    warnings: list[str]


def _resolve(hull: Hull, loading: Loading, *, speed_mps, bilge_keel_area_m2, sharp_bilge, length_m,
             breadth_m, depth_m, full_load_draft_m, midship_coefficient) -> _Ship:
    if not isinstance(hull, Hull):
        raise InputError("hull", f"expected a Hull, got {type(hull).__name__}")
    if not isinstance(loading, Loading):
        raise InputError("loading", f"expected a Loading, got {type(loading).__name__}")
    _nonnegative("speed_mps", speed_mps)
    _nonnegative("bilge_keel_area_m2", bilge_keel_area_m2)
    if not isinstance(sharp_bilge, (bool, np.bool_)):
        raise InputError("sharp_bilge", f"must be True or False, got {sharp_bilge!r}")
    for name, v in (("length_m", length_m), ("breadth_m", breadth_m), ("depth_m", depth_m),
                    ("full_load_draft_m", full_load_draft_m)):
        if v is not None:
            _positive(name, v)
    if midship_coefficient is not None and not (
            isinstance(midship_coefficient, (int, float)) and math.isfinite(midship_coefficient)
            and 0 < midship_coefficient <= 1):
        raise InputError("midship_coefficient", f"must lie in (0, 1], got {midship_coefficient!r}")

    warnings: list[str] = []
    sources = {}
    geom = StationGeometry.from_hull(hull)
    cond = float_upright(hull, loading, geom)
    x_ref = reference_x(hull)
    x_ap, x_fp = perpendiculars(hull)
    L = float(length_m) if length_m is not None else float(x_fp - x_ap)
    sources["length_m"] = ("given" if length_m is not None
                           else "length between perpendiculars (the Circ.'s L is the load-line length)")
    B = float(breadth_m) if breadth_m is not None else 2.0 * hull.max_half_breadth
    sources["breadth_m"] = "given" if breadth_m is not None else "largest moulded breadth of the stations"
    D = float(depth_m) if depth_m is not None else hull.depth
    sources["depth_m"] = "given" if depth_m is not None else "highest deck point of the stations (hull.depth)"
    d = cond.draft_m
    if not d < D:
        raise InputError("depth_m", f"the depth {D:.4g} m must exceed the draft {d:.4g} m")
    if full_load_draft_m is None:
        d_full = d
        sources["full_load_draft_m"] = "assumed equal to the loading's draft"
        warnings.append("full_load_draft_m not given: d_full (fully loaded departure draft, used for d_L and C_m) "
                        "taken as the loading's draft")
    else:
        d_full = float(full_load_draft_m)
        sources["full_load_draft_m"] = "given"
        if not d_full < hull.depth:
            raise InputError("full_load_draft_m", f"{d_full:.4g} m is not below the deck ({hull.depth:.4g} m)")
    if midship_coefficient is None:
        cm = hydrostatics(hull, d_full, 0.0, rho=loading.rho, geom=geom).cm
        sources["midship_coefficient"] = "hydrostatic C_m at d_full, even keel"
    else:
        cm = float(midship_coefficient)
        sources["midship_coefficient"] = "given"
    hs = hydrostatics(hull, d, cond.trim_deg, rho=loading.rho, geom=geom)
    gm = _gm_from_balance(geom, cond.upright, None, cond.g, cond.volume)
    if not gm > 0:
        raise InputError("loading.KG_m", f"calm-water GM = {gm:.4g} m is not positive; the criteria need GM > 0")
    if abs(cond.trim_deg) > 0.5:
        warnings.append(f"the loading floats {cond.trim_deg:+.2f} deg out of trim: d is the draft at the reference "
                        "station; d_H and d_L keep this trim")
    p = Particulars(
        length_m=L, breadth_m=B, depth_m=float(D), draft_m=float(d), trim_deg=float(cond.trim_deg),
        full_load_draft_m=float(d_full), midship_coefficient=float(cm), volume_m3=float(cond.volume),
        waterplane_area_m2=float(hs.waterplane_area_m2), gm_m=float(gm), KG_m=float(cond.g[2]),
        LCG_m=float(cond.g[0]), bilge_keel_area_m2=float(bilge_keel_area_m2), sharp_bilge=bool(sharp_bilge),
        speed_mps=float(speed_mps), froude_number=float(speed_mps) / math.sqrt(G * L), sources=sources)
    return _Ship(hull, loading, geom, cond, x_ref, p, warnings)


def _ship_and_rpr(hull: Hull, loading: Loading, crest_positions, **inputs):
    """The resolved ship (:func:`_resolve` of ``inputs``), its warnings, (R_PR, A_k) and the
    crest positions (:func:`._crest_fractions`)."""
    fractions = _crest_fractions(crest_positions)
    ship = _resolve(hull, loading, **inputs)
    p = ship.p
    return ship, fractions, list(ship.warnings), r_pr(p.midship_coefficient, p.bilge_keel_area_m2, p.length_m, p.breadth_m,
                                           p.sharp_bilge)


def _gm_from_balance(geom: StationGeometry, bal: Balance, zeta, g: np.ndarray, volume: float) -> float:
    """GM [m] of the upright balanced hull: (B - G) . n + I_T/V (module docstring)."""
    im = clip_stations(geom, bal.n, bal.c, zeta, details=True)
    w = geom.weights
    chord = im.chord / im.scale
    area = float(w @ chord)
    if not area > 0:
        return float("nan")
    y_bar = float(w @ (chord * im.s_c)) / area
    i_t = float(w @ im.chord_s2) / im.scale - area * y_bar**2
    return float((bal.vol.centroid - g) @ bal.n) + i_t / volume


def _waterplane_inertia(ship: _Ship, draft_m: float) -> tuple[float, float, float]:
    """(I_T [m^4], waterplane area [m^2], draft used [m]) of the plane at ``draft_m`` with the loading's trim."""
    D = ship.p.depth_m
    used = min(draft_m, D * (1.0 - 1e-9))  # a plane exactly at the deck line has no chord
    n = up_vector(0.0, math.radians(ship.p.trim_deg))
    c = plane_offset(n, ship.x_ref, used)
    im = clip_stations(ship.geom, n, c, None, details=True)
    w = ship.geom.weights
    chord = im.chord / im.scale
    area = float(w @ chord)
    y_bar = float(w @ (chord * im.s_c)) / area if area > 0 else 0.0
    return float(w @ im.chord_s2) / im.scale - area * y_bar**2, area, used


def _volume_to_depth(ship: _Ship) -> float:
    """V_D [m^3]: immersed volume with the waterline at the depth D, even keel."""
    n = up_vector(0.0, 0.0)
    return float(integrate(ship.geom, n, plane_offset(n, ship.x_ref, ship.p.depth_m)).volume)


def _gm_series(ship: _Ship, height_m: float, wave_length_m: float, fractions) -> tuple[list[dict], list[str]]:
    """GM [m] with the ship balanced on the wave for each crest offset (fractions of the wave length)."""
    rows, warn = [], []
    start = ship.cond.upright
    for f in fractions:
        x_c = ship.p.LCG_m + f * wave_length_m
        zeta = RegularWave(wave_length_m, height_m, x_c).elevation(ship.geom.x) if height_m > 0 else None
        bal = None
        for s0 in (start, ship.cond.upright):
            try:
                bal = balance(ship.geom, ship.cond.volume, ship.cond.g, 0.0, s0.trim, s0.c, free_trim=True,
                              zeta=zeta)
            except ArithmeticError:
                bal = None
            if bal is not None and bal.converged:
                break
        if bal is None or not bal.converged:
            rows.append({"crest_x_m": x_c, "crest_offset_wave_lengths": f, "gm_m": None, "trim_deg": None,
                         "converged": False})
            warn.append(f"no balance on the wave H {height_m:.3g} m, lambda {wave_length_m:.4g} m, crest at "
                        f"x = {x_c:.4g} m")
            continue
        start = bal
        gm = _gm_from_balance(ship.geom, bal, zeta, ship.cond.g, ship.cond.volume)
        rows.append({"crest_x_m": x_c, "crest_offset_wave_lengths": f, "gm_m": gm,
                     "trim_deg": math.degrees(bal.trim), "converged": True})
    return rows, warn


def _stats(rows: list[dict]) -> tuple[float, float, float, float, bool]:
    """(mean, min, max, half range) of the GM column; NaNs if any balance failed."""
    gms = [r["gm_m"] for r in rows]
    if any(v is None or not math.isfinite(v) for v in gms):
        return (math.nan,) * 4 + (False,)
    a = np.array(gms)
    return float(a.mean()), float(a.min()), float(a.max()), 0.5 * float(a.max() - a.min()), True


def _clean(v):
    """JSON-able copy: numpy scalars to Python, NaN/inf to None, recursively."""
    if isinstance(v, dict):
        return {k: _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return float(v) if math.isfinite(v) else None
    return v
