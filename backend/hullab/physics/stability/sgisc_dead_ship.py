"""Dead ship condition, Level 1 (Circ.1627 2.2.2; reference docs/references/sgisc_modes.md §4):
the IS Code 2008 Part A 2.3 weather criterion (:func:`.weather_criterion.weather_criterion`)
unchanged except that the wave steepness s(T) is the SGISC table, which extends the Code's
(0.035 at T >= 20 s) to 0.032 at 20 s ... 0.020 at >= 30 s [R] (§7 A16).

Applies to all ships except those with an extended low weather deck [1: imorules §2.2.1.1]
(for them Level 1 is not evaluated: Level 2 is not implemented). Needs the lateral windage area
A and its lever Z (from the centre of A to the centre of the underwater lateral area, or about
to half the draught); without them the level is not evaluated. The GZ curve is hullab's calm-
water free-trim curve (:func:`.gz.gz_curve`) from phi0 - phi1 to 55 deg; the flooding angle is
optional (not given: phi2 = min(50 deg, phi_c), said in the row); the deck-edge angle comes from
the GZ curve.
"""

from __future__ import annotations

import time


from ..hull.types import Hull
from ..loading import Loading
from . import sgisc_constants as K
from .sgisc_levels import FAIL, PASS, LevelResult, Row, not_evaluated
from .weather_case import weather_case

_CONSTS = ("DS_APPLICABILITY", "DS_CRITERION", "DS_P", "DS_GUST", "DS_PHI2_MAX", "DS_PHI1_FORMULA", "DS_R_FORMULA",
           "DS_C_FORMULA", "DS_X1", "DS_X2", "DS_K", "DS_S_TABLE_TO_18S", "DS_RANGES")


def level1(hull: Hull, loading: Loading, *, windage_area_m2: float | None, windage_lever_m: float | None,
           flooding_angle_deg: float | None = None, bilge_keel_area_m2: float = 0.0, sharp_bilge: bool = False,
           extended_low_weather_deck: bool = False, s_table=K.S_TABLE_SGISC, heel_step_deg: float = 1.0) -> LevelResult:
    """Dead ship Level 1 of ``hull`` in ``loading`` (``s_table`` = the IS Code's gives the Code's criterion)."""
    t0 = time.perf_counter()
    if extended_low_weather_deck:
        return not_evaluated(1, "ships with an extended low weather deck are outside Level 1 (2.2.1.1); Level 2 is "
                                "not implemented", "sgisc.ds.level1", "Level 1: weather criterion b ≥ a",
                             constants=("DS_APPLICABILITY",))
    missing = [f"dead_ship.{n}" for n, v in (("windage_area_m2", windage_area_m2),
                                              ("windage_lever_m", windage_lever_m)) if v is None]
    if missing:
        return not_evaluated(1, f"{' and '.join(missing)} not given: the wind lever l_w1 = P A Z/(g Delta) needs the "
                                "lateral windage area A and its lever Z", "sgisc.ds.level1",
                             "Level 1: weather criterion b ≥ a", constants=_CONSTS)
    res = weather_case(hull, loading, windage_area_m2=windage_area_m2, windage_lever_m=windage_lever_m,
                       flooding_angle_deg=flooding_angle_deg, bilge_keel_area_m2=bilge_keel_area_m2,
                       sharp_bilge=sharp_bilge, s_table=s_table, heel_step_deg=heel_step_deg)
    warnings = res.pop("warnings")
    consts = _CONSTS + (("DS_K_SHARP",) if sharp_bilge else ()) + (
        ("DS_S_TABLE_FROM_20S",) if res["roll_period_s"] > 18.0 else ())
    fl_note = ("phi_f not given: phi2 = min(50 deg, phi_c)" if flooding_angle_deg is None
               else f"phi2 = min(50 deg, phi_f {flooding_angle_deg:g} deg, phi_c)")
    rows = [
        Row("sgisc.ds.level1.phi0", "Level 1: heel under steady wind φ0 ≤ min(16°, 0.8 deck-edge angle)",
            res["phi0_deg"], res["phi0_limit_deg"], "deg", "<=", res["phi0_ok"], ("DS_P", "DS_PHI0_LIMITS"),
            f"l_w1 = {res['lw1_m']:.4g} m"),
        Row("sgisc.ds.level1.area", "Level 1: area b ≥ area a (SGISC s table)", res["area_b_m_rad"],
            res["area_a_m_rad"], "m rad", ">=", res["area_ok"], consts,
            f"phi1 = {res['phi1_deg']:.4g} deg (T {res['roll_period_s']:.4g} s, s {res['s']:.4g}, r {res['r']:.4g}, "
            f"X1 {res['X1']:.3g}, X2 {res['X2']:.3g}, k {res['k']:.3g}); {fl_note}"),
    ]
    passed = res["passed"]
    values = {k: v for k, v in res.items() if k not in ("breadth_m", "draft_m", "KG_m", "gm_m")}
    a, b = res["area_a_m_rad"], res["area_b_m_rad"]
    if a is None:
        reason = "GZ does not reach the wind lever" if res["phi0_deg"] is None else "GZ does not reach the gust lever"
    else:
        reason = f"b = {b:.4g} m rad, a = {a:.4g} m rad, phi0 = {res['phi0_deg']:.3g} deg"
    return LevelResult(1, PASS if passed else FAIL, reason, rows=rows, values=values, warnings=warnings,
                       elapsed_s=time.perf_counter() - t0)
