"""Hydrostatics over the API: at a draft, and floating freely for a displacement and LCG."""

import math

import pytest

from hullab.physics.constants import RHO_SEA


def test_equilibrium_for_displacement_even_keel(client_without_worker, stored_hull_id):
    """Conftest box L 10, B 2, D 1 m: 8 m^3 of sea water floats it at T = 0.4 m even keel
    (V = L B T exactly); GMt = T/2 + B^2/(12T) - KG for KG 0.5 m. Tolerance 1e-9 relative."""
    r = client_without_worker.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics",
                                  params={"displacement_kg": 8 * RHO_SEA, "KG_m": 0.5})
    assert r.status_code == 200, r.text
    h = r.json()
    assert h["draft_m"] == pytest.approx(0.4, rel=1e-9) and abs(h["trim_deg"]) < 1e-9
    assert h["gmt_m"] == pytest.approx(0.2 + 4 / 4.8 - 0.5, rel=1e-9)


def test_equilibrium_with_lcg_trims_the_box(client_without_worker, stored_hull_id):
    """LCG 0.5 m aft of midships sinks the stern (bow up, trim > 0) and puts B on G's vertical:
    small-angle theory tan(trim) = 0.5/(BM_L + KB - KG), BM_L = L^2/(12T), within 1 %."""
    r = client_without_worker.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics",
                                  params={"displacement_kg": 8 * RHO_SEA, "KG_m": 0.5, "LCG_m": 4.5})
    h = r.json()
    expected = math.degrees(math.atan(0.5 / (100 / 4.8 + 0.2 - 0.5)))
    assert h["trim_deg"] == pytest.approx(expected, rel=1e-2)
    assert h["LCG_m"] == 4.5


@pytest.mark.parametrize("params, field", [
    ({}, "draft_m"),
    ({"draft_m": 0.4, "displacement_kg": 1000.0}, "draft_m"),
    ({"displacement_kg": 1e9}, "displacement_kg"),
    ({"draft_m": 5.0}, "draft_m"),
])
def test_bad_hydrostatics_queries(client_without_worker, stored_hull_id, params, field):
    """Neither or both of draft and displacement, a displacement that sinks the hull, a draft
    above the deck: 422 problem+json naming the field."""
    r = client_without_worker.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics", params=params)
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert field in r.json()["detail"]


@pytest.mark.parametrize("KG, kxx", [(0.5, 0.7), (0.2, 0.35)])
def test_roll_period_without_added_inertia(client_without_worker, stored_hull_id, KG, kxx):
    """With kxx_m the answer adds T = 2 pi kxx / sqrt(g GMt), the roll period of the ship alone:
    the conftest box at T = 0.4 m has GMt = T/2 + B^2/(12T) - KG (analytic), so T is known in
    closed form; relative 1e-9. At KG above KM (GMt < 0) the period is null, not a number."""
    q = {"draft_m": 0.4, "KG_m": KG, "kxx_m": kxx}
    h = client_without_worker.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics", params=q).json()
    gm = 0.2 + 4 / 4.8 - KG
    assert h["kxx_m"] == kxx
    assert h["roll_period_dry_s"] == pytest.approx(2 * math.pi * kxx / math.sqrt(9.80665 * gm), rel=1e-9)
    unstable = client_without_worker.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics",
                                         params={**q, "KG_m": 1.2}).json()
    assert unstable["gmt_m"] < 0 and unstable["roll_period_dry_s"] is None
    bad = client_without_worker.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics", params={**q, "kxx_m": -1})
    assert bad.status_code == 422 and "kxx_m" in bad.text


@pytest.mark.parametrize("trim", [1.5, -2.0])
def test_lcg_for_trim_floats_the_hull_at_that_trim(client_without_worker, stored_hull_id, trim):
    """At a draft and trim the answer names the LCG that holds the trim (G on the earth vertical
    through B). Reference: the free-floating balance (a separate solver) given that LCG and the
    displacement at that draft finds the same trim again, within 1e-4 deg, and the draft within 1e-6 m."""
    url = f"/api/v1/hulls/{stored_hull_id}/hydrostatics"
    at = client_without_worker.get(url, params={"draft_m": 0.4, "trim_deg": trim, "KG_m": 0.5}).json()
    free = client_without_worker.get(url, params={"displacement_kg": at["displacement_kg"], "KG_m": 0.5,
                                                  "LCG_m": at["lcg_for_trim_m"]}).json()
    assert free["trim_deg"] == pytest.approx(trim, abs=1e-4)
    assert free["draft_m"] == pytest.approx(0.4, abs=1e-6)
