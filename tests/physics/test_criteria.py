"""Intact-stability criteria (hullab.physics.stability.criteria) on curves built to sit at a threshold.

References: IMO 2008 IS Code Part A 2.2.1–2.2.4 (0.055/0.090/0.030 m·rad, 0.20 m at ≥ 30°,
θmax ≥ 25°, GM0 ≥ 0.15 m) and HSC Code 2000 Annex 8 monohull (0.07 m·rad to 15° … 0.055 m·rad to
30°, 0.055 + 0.001·(30 − θmax) between, 0.03 m·rad 30–40°, 0.20 m, θmax ≥ 15°, GM0 ≥ 0.15 m).
Each threshold test scales an analytic curve to 1 % above and 1 % below the required value, so a
wrong constant (or a wrong limit) flips one of the two. The 1 % gap is ≫ the interpolation error
(< 1e-6 relative at 1° steps, see test_gz_derived.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hullab.physics.stability.criteria import (
    criteria_summary,
    hsc_area_requirement,
    hsc_code_monohull,
    is_code_2008_general,
)
from hullab.physics.stability.derived import derived_quantities

PHI = np.arange(0.0, 180.0 + 1e-9, 1.0)
SIDES = [(1.01, True), (0.99, False)]


def _sine_peak(theta_max_deg: float, k: float) -> np.ndarray:
    """GZ = k·sin(90°·φ/θmax): maximum k at θmax, vanishing at 2θmax (negative beyond)."""
    return k * np.sin(np.radians(90.0 * PHI / theta_max_deg))


def _unit_area(theta_max_deg: float, a: float, b: float) -> float:
    """Exact ∫_a^b sin(90°·φ/θmax) dφ [m·rad per metre of k], a, b in deg."""
    w = math.pi / (2.0 * theta_max_deg)  # rad of argument per degree of heel
    return (math.cos(w * a) - math.cos(w * b)) / w * math.pi / 180.0


def _row(rows, rid):
    (row,) = [r for r in rows if r["id"] == rid]
    return row


def _is_rows(gz, gm0=0.5, **kw):
    return is_code_2008_general(derived_quantities(PHI, gz, **kw), gm0_m=gm0)


def _hsc_rows(gz, gm0=0.5, **kw):
    return hsc_code_monohull(derived_quantities(PHI, gz, **kw), gm0_m=gm0)


@pytest.mark.parametrize("factor, passes", SIDES)
@pytest.mark.parametrize(
    "rid, required, a, b",
    [
        ("is2008.2.2.1.area_0_30", 0.055, 0.0, 30.0),
        ("is2008.2.2.1.area_0_40", 0.090, 0.0, 40.0),
        ("is2008.2.2.1.area_30_40", 0.030, 30.0, 40.0),
    ],
)
def test_is2008_areas_at_threshold(rid, required, a, b, factor, passes) -> None:
    """IS Code 2.2.1 areas: k·sin(90φ/50°) scaled to required·(1 ± 1 %) over [a, b]; exact area analytic."""
    k = factor * required / _unit_area(50.0, a, b)
    row = _row(_is_rows(_sine_peak(50.0, k)), rid)
    assert row["passed"] is passes
    assert row["required"] == required and row["unit"] == "m·rad" and row["paragraph"] == "2.2.1"
    assert row["attained"] == pytest.approx(factor * required, rel=1e-6)
    assert row["margin"] == pytest.approx(row["attained"] - required, abs=1e-15)


@pytest.mark.parametrize("factor, passes", SIDES)
def test_is2008_gz_beyond_30_at_threshold(factor, passes) -> None:
    """IS Code 2.2.2: curve peaking at 50° with GZmax = 0.20·(1 ± 1 %) m; attained rtol 1e-6."""
    row = _row(_is_rows(_sine_peak(50.0, 0.20 * factor)), "is2008.2.2.2.gz_30")
    assert row["passed"] is passes and row["paragraph"] == "2.2.2"
    assert row["attained"] == pytest.approx(0.20 * factor, rel=1e-6)


def test_is2008_gz_beyond_30_uses_heels_above_30() -> None:
    """IS Code 2.2.2 counts GZ at φ ≥ 30° only: a curve peaking at 20° (0.27 m) with GZ(30°) = 0.19 m fails (rtol 1e-6)."""
    phi = np.arange(0.0, 60.1, 1.0)  # one hump only: vanishing at 40°, negative to 60°
    k = 0.19 / math.sin(math.radians(135.0))  # GZ(30°) = k·sin135° = 0.19 m, GZmax = 0.269 m at 20°
    d = derived_quantities(phi, k * np.sin(np.radians(4.5 * phi)))
    row = _row(is_code_2008_general(d, gm0_m=0.5), "is2008.2.2.2.gz_30")
    assert row["passed"] is False
    assert row["attained"] == pytest.approx(0.19, rel=1e-6)


@pytest.mark.parametrize("theta, passes", [(25.25, True), (24.75, False)])
def test_is2008_angle_of_max_at_threshold(theta, passes) -> None:
    """IS Code 2.2.3: GZmax at 25° ± 1 % (peak between samples); angle abs tolerance 1e-2°."""
    row = _row(_is_rows(_sine_peak(theta, 0.5)), "is2008.2.2.3.angle_gz_max")
    assert row["passed"] is passes and row["unit"] == "deg"
    assert row["attained"] == pytest.approx(theta, abs=1e-2)


@pytest.mark.parametrize("factor, passes", SIDES)
def test_is2008_gm0_at_threshold(factor, passes) -> None:
    """IS Code 2.2.4: GM0 = 0.15·(1 ± 1 %) m passed in; the curve is irrelevant to this row."""
    row = _row(_is_rows(_sine_peak(50.0, 0.5), gm0=0.15 * factor), "is2008.2.2.4.gm0")
    assert row["passed"] is passes and row["attained"] == 0.15 * factor and row["paragraph"] == "2.2.4"


def test_is2008_gm0_missing_and_weather_not_evaluated() -> None:
    """GM0 None: row not evaluable with a note; without the windage the weather row (2.3) is passed=None
    with its note."""
    rows = _is_rows(_sine_peak(50.0, 0.5), gm0=None)
    gm = _row(rows, "is2008.2.2.4.gm0")
    assert gm["passed"] is None and gm["margin"] is None and gm["note"]
    weather = _row(rows, "is2008.2.3.weather")
    assert weather["passed"] is None
    assert weather["note"] == "requires the windage area and lever (give weather); not evaluated"


def test_is2008_good_ship_summary_incomplete_only_for_weather() -> None:
    """A curve passing every 2.2 criterion: 6 pass, 0 fail, 1 not evaluable (weather) → "incomplete"."""
    rows = _is_rows(_sine_peak(45.0, 0.6), gm0=0.8)
    assert [r["id"] for r in rows] == [
        "is2008.2.2.1.area_0_30", "is2008.2.2.1.area_0_40", "is2008.2.2.1.area_30_40",
        "is2008.2.2.2.gz_30", "is2008.2.2.3.angle_gz_max", "is2008.2.2.4.gm0", "is2008.2.3.weather",
    ]
    for r in rows:
        assert set(r) == {"id", "code", "paragraph", "title", "required", "attained", "unit",
                          "margin", "passed", "sense", "note", "source_note"}
    assert criteria_summary(rows) == {"n_pass": 6, "n_fail": 0, "n_not_evaluable": 1, "verdict": "incomplete"}
    assert criteria_summary(rows[:-1])["verdict"] == "pass"


def test_is2008_flooding_angle_changes_limits() -> None:
    """φf = 35° < 40°: 0–φf and 30–φf areas are used (rows say so). k·sinφ exact areas, rtol 1e-8.

    With k = 0.5 m: A(0–35°) = 0.0904 ≥ 0.090 passes, A(30–35°) = 0.0239 < 0.030 fails —
    whereas to 40° it would pass (0.0502), so the limit really moves.
    """
    k = 0.5
    gz = k * np.sin(np.radians(PHI))
    rows = _is_rows(gz, flooding_angle_deg=35.0)
    c = lambda x: math.cos(math.radians(x))  # noqa: E731
    a040, a3040 = _row(rows, "is2008.2.2.1.area_0_40"), _row(rows, "is2008.2.2.1.area_30_40")
    assert a040["attained"] == pytest.approx(k * (1 - c(35)), rel=1e-8) and a040["passed"] is True
    assert a3040["attained"] == pytest.approx(k * (c(30) - c(35)), rel=1e-8) and a3040["passed"] is False
    assert "35" in a040["title"] and "φf" in a3040["note"]
    assert _row(_is_rows(gz), "is2008.2.2.1.area_30_40")["passed"] is True


def test_is2008_flooding_below_30_fails_30_40() -> None:
    """φf = 25° ≤ 30°: the 30–φf area is empty (0 m·rad) and 2.2.1 (0.030) fails."""
    row = _row(_is_rows(0.5 * np.sin(np.radians(PHI)), flooding_angle_deg=25.0), "is2008.2.2.1.area_30_40")
    assert row["attained"] == 0.0 and row["passed"] is False


def test_negative_gm_fails_gm_and_areas() -> None:
    """Wall-sided curve with GM = −0.05 m, BM = 1 m to 60°: GM0 row fails (−0.05 from the curve's slope)."""
    phi = np.arange(0.0, 60.1, 1.0)
    r = np.radians(phi)
    d = derived_quantities(phi, np.sin(r) * (-0.05 + 0.5 * np.tan(r) ** 2))
    rows = is_code_2008_general(d, gm0_m=d["gm_m"])
    assert _row(rows, "is2008.2.2.4.gm0")["passed"] is False
    assert _row(rows, "is2008.2.2.4.gm0")["attained"] == pytest.approx(-0.05, rel=1e-4)
    assert criteria_summary(rows)["verdict"] == "fail"


def test_short_curve_not_evaluable() -> None:
    """Curve to 35° only: 0–40° and 30–40° rows are not evaluable (None, note), verdict not "pass"."""
    phi = np.arange(0.0, 35.1, 1.0)
    d = derived_quantities(phi, 0.8 * np.sin(np.radians(phi)))
    rows = is_code_2008_general(d, gm0_m=0.8)
    assert _row(rows, "is2008.2.2.1.area_0_40")["passed"] is None
    assert _row(rows, "is2008.2.2.1.area_0_40")["note"]
    assert criteria_summary(rows)["verdict"] == "incomplete"


# ----------------------------------------------------------------------------- HSC 2000 Annex 8


@pytest.mark.parametrize(
    "theta, expected",
    [(10.0, (15.0, 0.070)), (15.0, (15.0, 0.070)), (20.0, (20.0, 0.065)), (25.0, (25.0, 0.060)),
     (30.0, (30.0, 0.055)), (45.0, (30.0, 0.055))],
)
def test_hsc_area_requirement_rule(theta, expected) -> None:
    """HSC Annex 8: 0.07 m·rad to 15°, 0.055 to 30°, 0.055 + 0.001(30 − θmax) between (hand values, 1e-12)."""
    upper, req = hsc_area_requirement(theta)
    assert upper == expected[0] and req == pytest.approx(expected[1], abs=1e-12)


@pytest.mark.parametrize("factor, passes", SIDES)
@pytest.mark.parametrize("theta_max, upper, required", [(15.0, 15.0, 0.070), (22.0, 22.0, 0.063), (40.0, 30.0, 0.055)])
def test_hsc_area_to_theta_max_at_threshold(theta_max, upper, required, factor, passes) -> None:
    """HSC Annex 8 area to θmax, for θmax = 15°, 22° (interpolated 0.063) and 40° (area to 30°):
    curve k·sin(90φ/θmax) scaled to required·(1 ± 1 %) over 0–upper; exact analytic area."""
    k = factor * required / _unit_area(theta_max, 0.0, upper)
    row = _row(_hsc_rows(_sine_peak(theta_max, k)), "hsc2000.annex8.area_0_thetamax")
    assert row["required"] == pytest.approx(required, abs=1e-12)
    assert row["attained"] == pytest.approx(factor * required, rel=1e-5)
    assert row["passed"] is passes
    assert "not verified against the IMO text" in row["source_note"]


@pytest.mark.parametrize("factor, passes", SIDES)
def test_hsc_30_40_and_gz_at_threshold(factor, passes) -> None:
    """HSC Annex 8: A(30–40°) ≥ 0.03 m·rad and GZ ≥ 0.20 m at ≥ 30°, each at ±1 % (analytic curve)."""
    k = factor * 0.030 / _unit_area(50.0, 30.0, 40.0)
    assert _row(_hsc_rows(_sine_peak(50.0, k)), "hsc2000.annex8.area_30_40")["passed"] is passes
    assert _row(_hsc_rows(_sine_peak(50.0, 0.20 * factor)), "hsc2000.annex8.gz_30")["passed"] is passes


@pytest.mark.parametrize("theta, passes", [(15.15, True), (14.85, False)])
def test_hsc_angle_of_max_at_threshold(theta, passes) -> None:
    """HSC Annex 8: angle of GZmax ≥ 15° (not 25° as in the IS Code), at 15° ± 1 %."""
    rows = _hsc_rows(_sine_peak(theta, 0.5))
    assert _row(rows, "hsc2000.annex8.angle_gz_max")["passed"] is passes


@pytest.mark.parametrize("factor, passes", SIDES)
def test_hsc_gm0_and_weather(factor, passes) -> None:
    """HSC Annex 8: GM0 ≥ 0.15 m at ±1 %; weather row listed, passed None, every row flagged unverified."""
    rows = _hsc_rows(_sine_peak(40.0, 0.5), gm0=0.15 * factor)
    assert _row(rows, "hsc2000.annex8.gm0")["passed"] is passes
    weather = _row(rows, "hsc2000.annex8.weather")
    assert weather["passed"] is None and weather["note"].startswith("not implemented")
    assert all("not verified against the IMO text" in r["source_note"] for r in rows)


def test_summary_counts() -> None:
    """criteria_summary: any fail → "fail"; no fail but a None → "incomplete"; all pass → "pass"."""
    mk = lambda p: {"passed": p}  # noqa: E731
    assert criteria_summary([mk(True), mk(False), mk(None)]) == {
        "n_pass": 1, "n_fail": 1, "n_not_evaluable": 1, "verdict": "fail"}
    assert criteria_summary([mk(True), mk(None)])["verdict"] == "incomplete"
    assert criteria_summary([mk(True), mk(True)])["verdict"] == "pass"
