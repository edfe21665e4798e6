"""Intact-stability criteria on the derived quantities of a GZ curve.

* IMO 2008 IS Code (res. MSC.267(85)), Part A 2.2, general criteria for all ships.
* HSC Code 2000, Annex 8, monohull craft, intact condition.

Each function takes the dict of :func:`hullab.physics.stability.derived.derived_quantities`
(areas in m·rad, angles in deg, levers in m) and returns one row per criterion::

    {id, code, paragraph, title, required, attained, unit, margin, passed, note, source_note}

``margin = attained − required`` (every criterion here is "≥", so margin ≥ 0 passes);
``passed`` is None when the criterion cannot be evaluated (the ``note`` says why). The weather
criterion needs windage area and lever, which a GZ curve does not carry: it is listed with
``passed = None`` so a report never looks complete without it.

Sources of the constants (see each row's ``source_note``):

* IS Code 2.2.1–2.2.4: 0.055 / 0.090 / 0.030 m·rad, 0.20 m at ≥ 30°, θmax ≥ 25°, GM0 ≥ 0.15 m.
  Wording of 2.2.1 with its paragraph number quoted in amir5200fx/Tonb (ISC08_RightLevCrit.cxx,
  "2.2.1 … p. 19/277" of the Code); the same constants in marinegyaan.com (IS Code summary),
  shipcalculators.com ("IS Code 2008 Part A §2.2") and NavalToolbox rules/is_code_2008_general.rhai;
  imorules.com IS Code Part B 2.3.2.1 refers to "the angle of flooding φf (as defined in part A,
  2.2)". Numbers 2.2.2–2.2.4 follow the order of the Code text as quoted there, not seen numbered.
* HSC 2000 Annex 8: constants match the French transposition (arrêté du 23 novembre 1987,
  division 242, art. 242-5.02 II a–e, in etalab/lois-non-codifiees-et-reglements-francais) and
  NavalToolbox rules/hsc_2000_monohull_intact.rhai; the IMO text itself was not found.
"""

from __future__ import annotations

from typing import Any

IS2008 = "IMO 2008 IS Code (MSC.267(85)) Part A"
HSC2000 = "HSC Code 2000 Annex 8 (monohull, intact)"

_IS_SOURCE = (
    "constants verified in secondary sources (Tonb ISC08_RightLevCrit quoting 2.2.1; marinegyaan.com; "
    "shipcalculators.com; NavalToolbox is_code_2008_general.rhai); not checked against the IMO PDF"
)
_HSC_SOURCE = (
    "not verified against the IMO text: constants match arrêté du 23/11/1987 art. 242-5.02 II "
    "(French transposition) and NavalToolbox hsc_2000_monohull_intact.rhai; paragraph numbers unverified"
)

#: Relative round-off allowance on a "≥" comparison: attained is a numerical integral, and a
#: design sitting exactly on a threshold must not fail on the 16th digit.
_REL_TOL = 1e-9


def is_code_2008_general(derived: dict[str, Any], *, gm0_m: float | None,
                         weather: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """IMO 2008 IS Code Part A 2.2 general criteria and 2.3 weather (not evaluated without ``weather``).

    Parameters
    ----------
    derived : dict
        Output of :func:`~hullab.physics.stability.derived.derived_quantities`.
    gm0_m : float or None, m
        Initial metacentric height corrected for free surface (2.2.4). None: row not evaluable.
    weather : dict or None
        Output of :func:`~hullab.physics.stability.weather_case.weather_case` (the windage given);
        None: the 2.3 row is listed as not evaluated.

    Returns
    -------
    list of dict
        Rows in Code order: 2.2.1 (three areas), 2.2.2, 2.2.3, 2.2.4, 2.3.
    """
    lim = derived.get("angle_limit_40_deg", 40.0)
    lim_txt = "40°" if lim >= 40.0 else f"φf = {lim:g}°"
    return [
        _row("is2008.2.2.1.area_0_30", IS2008, "2.2.1", "Area under GZ 0°–30°",
             0.055, derived.get("area_0_30_m_rad"), "m·rad", _IS_SOURCE),
        _row("is2008.2.2.1.area_0_40", IS2008, "2.2.1", f"Area under GZ 0°–{lim_txt}",
             0.090, derived.get("area_0_40_m_rad"), "m·rad", _IS_SOURCE, _flooding_note(lim)),
        *_shared_rows(derived, gm0_m, IS2008, _IS_SOURCE, 25.0,
                      {k: (f"is2008.{c}.{k}", c) for k, c in
                       (("area_30_40", "2.2.1"), ("gz_30", "2.2.2"), ("angle_gz_max", "2.2.3"), ("gm0", "2.2.4"))}),
        *(_weather_rows(weather) if weather is not None else [_not_evaluated(
            "is2008.2.3.weather", IS2008, "2.3", "Severe wind and rolling criterion (weather)", _IS_SOURCE)]),
    ]


_WEATHER_SOURCE = (
    "IS Code 2008 Part A 2.3 (P 504 Pa, l_w2 = 1.5 l_w1, phi2 = min(50 deg, phi_f, phi_c), the phi1 formula and "
    "its X1, X2, k, s tables) as in docs/references/sgisc_modes.md section 4 [verified against two codes]; the "
    "clause structure .1-.4 read in A.749(18) 3.2.2.1, the 16 deg / 0.8 deck-edge limit of .2 recalled"
)


def _weather_rows(w: dict[str, Any]) -> list[dict[str, Any]]:
    """2.3.1.2 (phi0 at most min(16 deg, 0.8 deck-edge angle)) and 2.3.1.4 (area b at least area a). A ship
    that never reaches the wind or the gust lever fails the row it cannot meet."""
    phi0, limit = w.get("phi0_deg"), w["phi0_limit_deg"]
    edge = w.get("deck_edge_angle_deg")
    phi0_row = {
        "id": "is2008.2.3.1.2.phi0", "code": IS2008, "paragraph": "2.3.1.2",
        "title": "Heel under the steady wind φ0 (at most 16° and 0.8 × the deck-edge angle)",
        "required": float(limit), "attained": None if phi0 is None else float(phi0), "unit": "deg",
        "margin": None if phi0 is None else float(limit) - float(phi0), "passed": bool(w["phi0_ok"]),
        "sense": "at_most", "source_note": _WEATHER_SOURCE,
        "note": (f"l_w1 = P A Z/(g Δ) = {w['lw1_m']:.4g} m; deck-edge angle "
                 + ("not found on the curve" if edge is None else f"{edge:.3g}°")
                 + ("" if phi0 is not None else "; GZ never reaches l_w1: the ship does not hold the steady wind")),
    }
    a, b = w.get("area_a_m_rad"), w.get("area_b_m_rad")
    phi2 = w.get("phi2_deg")
    area_row = {
        "id": "is2008.2.3.weather", "code": IS2008, "paragraph": "2.3.1.4",
        "title": "Severe wind and rolling: area b ≥ area a", "required": None if a is None else float(a),
        "attained": None if b is None else float(b), "unit": "m·rad",
        "margin": None if a is None else float(b) - float(a), "passed": bool(w["area_ok"]), "sense": "at_least",
        "source_note": _WEATHER_SOURCE,
        "note": (f"φ1 = {w['phi1_deg']:.4g}° to windward (T {w['roll_period_s']:.4g} s, s {w['s']:.4g}, r {w['r']:.4g}, "
                 f"X1 {w['X1']:.3g}, X2 {w['X2']:.3g}, k {w['k']:.3g}); l_w2 = {w['lw2_m']:.4g} m"
                 + ("" if phi2 is None else f"; φ2 = {phi2:.3g}°")
                 + ("" if a is not None else "; GZ never reaches l_w2: the ship does not hold the gust")),
    }
    return [phi0_row, area_row]


def hsc_code_monohull(derived: dict[str, Any], *, gm0_m: float | None) -> list[dict[str, Any]]:
    """HSC Code 2000 Annex 8 intact criteria for monohull craft (+ weather, not evaluated).

    Area up to θ = θmax (the heel of GZmax) clamped to [15°, 30°]:
    required 0.07 m·rad at 15°, 0.055 m·rad at 30°, 0.055 + 0.001·(30° − θmax) in between
    (continuous: 0.070 at θmax = 15°). Then A(30°–40° or φf) ≥ 0.03 m·rad, GZ ≥ 0.20 m at ≥ 30°,
    θmax ≥ 15°, GM0 ≥ 0.15 m. Every row carries ``source_note`` = not verified against IMO text.
    """
    return [
        _hsc_area_row(derived),
        *_shared_rows(derived, gm0_m, HSC2000, _HSC_SOURCE, 15.0,
                      {k: (f"hsc2000.annex8.{k}", f"Annex 8, intact ({c})") for k, c in
                       (("area_30_40", "b"), ("gz_30", "c"), ("angle_gz_max", "d"), ("gm0", "e"))}),
        _not_evaluated("hsc2000.annex8.weather", HSC2000, "Annex 8, weather", "Weather criterion (P = 500·(Vw/26)² Pa)", _HSC_SOURCE,
                       "not implemented (the HSC Code's own wind and rolling procedure); not evaluated"),
    ]


def criteria_summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Counts and verdict: "fail" if any row failed, else "incomplete" if any is None, else "pass"."""
    n_pass = sum(1 for r in rows if r["passed"] is True)
    n_fail = sum(1 for r in rows if r["passed"] is False)
    n_none = sum(1 for r in rows if r["passed"] is None)
    verdict = "fail" if n_fail else ("incomplete" if n_none else "pass")
    return {"n_pass": n_pass, "n_fail": n_fail, "n_not_evaluable": n_none, "verdict": verdict}


# --------------------------------------------------------------------------- rows


def _shared_rows(derived: dict[str, Any], gm0_m: float | None, code: str, source: str, min_angle_gz_max_deg: float,
                 clauses: dict[str, tuple[str, str]]) -> list[dict[str, Any]]:
    """The rows both codes share: area 30°–40° (or φf) ≥ 0.030 m·rad, GZ ≥ 0.20 m at ≥ 30°, the
    angle of maximum GZ (the IS Code at least 25°, preferably 30°; the HSC Code 15°), GM0 ≥ 0.15 m.
    ``clauses``: (row id, paragraph) of each."""
    lim = derived.get("angle_limit_40_deg", 40.0)
    lim_txt = "40°" if lim >= 40.0 else f"φf = {lim:g}°"
    angle = derived.get("angle_gz_max_deg")

    def row(key: str, *rest) -> dict[str, Any]:
        rid, paragraph = clauses[key]
        return _row(rid, code, paragraph, *rest)

    return [
        row("area_30_40", f"Area under GZ 30°–{lim_txt}",
            0.030, derived.get("area_30_40_m_rad"), "m·rad", source, _flooding_note(lim)),
        row("gz_30", "GZ at an angle of heel ≥ 30°",
            0.20, derived.get("gz_max_beyond_30_m"), "m", source,
            _at_angle_note(derived.get("angle_gz_max_beyond_30_deg"))),
        row("angle_gz_max", "Angle of maximum GZ",
            min_angle_gz_max_deg, angle, "deg", source, _preferably_30_note(angle) if code == IS2008 else None),
        row("gm0", "Initial metacentric height GM0 (free-surface corrected)",
            0.15, gm0_m, "m", source, None if gm0_m is not None else "GM0 not given"),
    ]


def hsc_area_requirement(angle_gz_max_deg: float) -> tuple[float, float]:
    """(upper heel [deg], required area [m·rad]) of the HSC Annex 8 area criterion.

    θ = clamp(θmax, 15°, 30°); A_req = 0.055 + 0.001·(30 − θ): 0.070 at 15°, 0.055 at 30°.
    Below 15° the Code defines no area (θmax ≥ 15° fails anyway); 0–15° ≥ 0.07 is used.
    """
    theta = min(max(float(angle_gz_max_deg), 15.0), 30.0)
    return theta, 0.055 + 0.001 * (30.0 - theta)


def _hsc_area_row(derived: dict[str, Any]) -> dict[str, Any]:
    """Area up to θmax row; picks the derived area whose upper limit is the clamped θmax."""
    theta_max = derived.get("angle_gz_max_deg")
    rid, para = "hsc2000.annex8.area_0_thetamax", "Annex 8, intact (a)"
    if theta_max is None:
        return _row(rid, HSC2000, para, "Area under GZ up to θmax", None, None, "m·rad", _HSC_SOURCE,
                    "angle of GZmax unknown")
    theta, required = hsc_area_requirement(theta_max)
    if theta_max <= 15.0:
        attained, note = derived.get("area_0_15_m_rad"), f"θmax = {theta_max:.2f}° ≤ 15°: area to 15°"
    elif theta_max >= 30.0:
        attained, note = derived.get("area_0_30_m_rad"), f"θmax = {theta_max:.2f}° ≥ 30°: area to 30°"
    else:
        attained = derived.get("area_0_gz_max_m_rad")
        note = f"θmax = {theta_max:.2f}°: required 0.055 + 0.001·(30 − θmax)"
    return _row(rid, HSC2000, para, f"Area under GZ 0°–{theta:.2f}°", required, attained, "m·rad",
                _HSC_SOURCE, note)


def _row(
    rid: str, code: str, paragraph: str, title: str, required: float | None, attained: float | None,
    unit: str, source_note: str, note: str | None = None,
) -> dict[str, Any]:
    """One "attained ≥ required" criterion row; passed None when attained is unknown."""
    if attained is None or required is None:
        passed, margin = None, None
        note = note or "not evaluable: the GZ curve does not cover the required range"
    else:
        attained, margin = float(attained), float(attained) - float(required)
        passed = bool(margin >= -_REL_TOL * abs(float(required)))
    return {
        "id": rid, "code": code, "paragraph": paragraph, "title": title,
        "required": None if required is None else float(required), "attained": attained,
        "unit": unit, "margin": margin, "passed": passed, "sense": "at_least", "note": note or "",
        "source_note": source_note,
    }


def _not_evaluated(rid: str, code: str, paragraph: str, title: str, source_note: str,
                   note: str = "requires the windage area and lever (give weather); not evaluated") -> dict[str, Any]:
    """A criterion this module cannot evaluate (weather): passed None, so the verdict stays incomplete."""
    return {
        "id": rid, "code": code, "paragraph": paragraph, "title": title, "required": None,
        "attained": None, "unit": "", "margin": None, "passed": None,
        "sense": "at_least", "note": note, "source_note": source_note,
    }


def _flooding_note(limit_deg: float) -> str | None:
    return None if limit_deg >= 40.0 else f"upper limit is the flooding angle φf = {limit_deg:g}° < 40°"


def _at_angle_note(angle_deg: float | None) -> str | None:
    return None if angle_deg is None else f"largest GZ at φ ≥ 30° occurs at {angle_deg:.2f}°"


def _preferably_30_note(angle_deg: float | None) -> str | None:
    # A.749(18) 3.1.2.3 added "preferably exceeding 30°"; informative only.
    if angle_deg is not None and 25.0 <= angle_deg < 30.0:
        return "meets 25° but not the 'preferably > 30°' of A.749(18)"
    return None
