"""The weather criterion (IS Code 2008 Part A 2.3, :mod:`.weather_criterion`) of a hull in a
loading: the ship's particulars at its upright balance and the GZ curve to windward.

Shared by the ``gz`` job (the Code's s table, on the calm curve it has already computed) and by
the SGISC dead ship Level 1 (its own s table). A curve given only from 0 deg is extended to
windward, to phi0 - phi1 with 2 deg to spare, by :func:`.gz.gz_curve` at the negative heels.
"""

from __future__ import annotations

import math

import numpy as np

from ..hull.types import Hull
from ..hydrostatics import hydrostatics
from ..loading import Loading
from . import sgisc_constants as K
from .gz import gz_curve
from .sgisc_ship import resolve_ship
from .weather_criterion import roll_amplitude_deg, weather_criterion

#: Heels to windward beyond phi0 - phi1 [deg] (phi0 >= 0, so phi1 + this covers it).
WINDWARD_SPARE_DEG = 2.0


def weather_case(hull: Hull, loading: Loading, *, windage_area_m2: float, windage_lever_m: float,
                 heel_deg=None, gz_m=None, deck_edge_angle_deg: float | None = None,
                 flooding_angle_deg: float | None = None, bilge_keel_area_m2: float = 0.0,
                 sharp_bilge: bool = False, s_table=K.S_TABLE_IS_CODE, heel_step_deg: float = 1.0,
                 trim: str = "free", heel_max_deg: float = 55.0) -> dict:
    """The weather criterion's every value (:func:`.weather_criterion.weather_criterion`) plus the
    particulars it used and the curve (``heel_deg``, ``gz_m``) it was assessed on.

    ``heel_deg``/``gz_m``: a curve already computed (any heels, non-finite GZ left out); heels to
    windward that it lacks are computed at ``heel_step_deg``. None: the curve from windward to
    ``heel_max_deg`` is computed here."""
    ship = resolve_ship(hull, loading, speed_mps=0.0)
    p = ship.p
    hs = hydrostatics(hull, p.draft_m, p.trim_deg, rho=loading.rho, geom=ship.geom)
    common = dict(breadth_m=p.breadth_m, draft_m=p.draft_m, KG_m=p.KG_m, gm_m=p.gm_m, waterline_length_m=hs.lwl_m,
                  block_coefficient=hs.cb, bilge_keel_area_m2=bilge_keel_area_m2, sharp_bilge=sharp_bilge)
    phi1 = roll_amplitude_deg(**common, s_table=s_table)["phi1_deg"]
    lo = -heel_step_deg * math.ceil((phi1 + WINDWARD_SPARE_DEG) / heel_step_deg)
    warnings = list(ship.warnings)
    heel = np.asarray([] if heel_deg is None else heel_deg, dtype=float)
    gz = np.asarray([] if gz_m is None else gz_m, dtype=float)
    # the heels the given curve lacks: to windward of its first, or the whole range without one
    top = min(float(heel.min()) if heel.size else math.inf, heel_max_deg + heel_step_deg)
    extra = np.arange(lo, top - 1e-9, heel_step_deg)
    if extra.size:
        curve = gz_curve(hull, loading, extra, trim=trim)
        heel, gz = np.concatenate([extra, heel]), np.concatenate([curve.gz_m, gz])
        warnings += curve.warnings
        if deck_edge_angle_deg is None:
            deck_edge_angle_deg = curve.deck_edge_angle_deg
    order = np.argsort(heel)
    heel, gz = heel[order], gz[order]
    ok = np.isfinite(gz)
    if not ok.all():
        warnings.append(f"no balance at {int((~ok).sum())} heels: they are left out of the weather criterion's curve")
    heel, gz = heel[ok], gz[ok]
    displacement = loading.rho * p.volume_m3
    res = weather_criterion(heel, gz, displacement_kg=displacement, windage_area_m2=float(windage_area_m2),
                            windage_lever_m=float(windage_lever_m), flooding_angle_deg=flooding_angle_deg,
                            deck_edge_angle_deg=deck_edge_angle_deg, s_table=s_table, **common)
    res = {k: float(v) if isinstance(v, np.floating) else v for k, v in res.items()}
    res["warnings"] = warnings + res["warnings"]
    return {**res, "displacement_kg": displacement, "windage_area_m2": float(windage_area_m2),
            "windage_lever_m": float(windage_lever_m), "block_coefficient": hs.cb, "waterline_length_m": hs.lwl_m,
            "breadth_m": p.breadth_m, "draft_m": p.draft_m, "KG_m": p.KG_m, "gm_m": p.gm_m,
            "heel_deg": [float(v) for v in heel], "gz_m": [float(v) for v in gz]}
