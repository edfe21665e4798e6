"""The ``gz`` job through the REST API and the in-thread Celery worker (issue 2 contract)."""

import csv
import io

import numpy as np
import pytest

from tests.api.helpers import assert_params_refused, mutated, run_job, submit_job
from tests.conftest import wait_for_job


def gz_params(hull_id, **extra):
    params = {"hull_id": hull_id, "loading": {"draft_m": 0.5, "KG_m": 0.5}, "heel_step_deg": 2.0}
    params.update(extra)
    return params


def test_gz_job_result_matches_box_closed_form(client, stored_hull_id):
    """Box barge B = 2 m, D = 1 m, T = 0.5 m, KG = 0.5 m (tests/conftest.py): wall-sided while
    tan(phi) <= 2T/B = 0.5, so GZ = sin(phi)(GM + BM tan^2/2) with BM = B^2/(12T) and
    GM = T/2 + BM - KG (docs/notes/stability.md §4), within 1e-6 m; result arrays, derived values, criteria rows,
    units and equilibrium as the REST contract lists them."""
    job = run_job(client, "gz", gz_params(stored_hull_id))
    res = job["result"]
    heel = np.array(res["heel_deg"])
    gz = np.array(res["gz_m"], dtype=float)
    assert heel[0] == 0 and heel[-1] == 90 and len(heel) == 46
    phi = np.radians(heel)
    bm = 2.0**2 / (12 * 0.5)
    gm = 0.25 + bm - 0.5
    wall = np.tan(phi) <= 0.5
    np.testing.assert_allclose(gz[wall], np.sin(phi[wall]) * (gm + 0.5 * bm * np.tan(phi[wall]) ** 2), atol=1e-6)
    assert res["equilibrium"]["GM_m"] == pytest.approx(gm, rel=1e-9)
    assert res["derived"]["gm_initial_slope_m"] == pytest.approx(gm, rel=1e-3)
    assert len(res["trim_deg"]) == len(heel)
    ids = {row["id"] for row in res["criteria"]}
    assert "is2008.2.2.1.area_0_30" in ids and "hsc2000.annex8.gm0" in ids
    assert res["criteria_summary"]["verdict"] in ("pass", "fail", "incomplete")
    assert res["units"]["gz_m"] == "m"


def test_gz_job_wave_overlay_and_csv(client, stored_hull_id):
    """With a wave the result overlays calm, crest and trough; the CSV has one row per heel and
    each curve's GZ, KN, trim and draft under its own name (no bare ``gz_m`` left to guess which
    condition it is), equal to the JSON's. The crest-amidships curve is the primary one."""
    params = gz_params(stored_hull_id, heel_max_deg=40, heel_step_deg=5,
                       wave={"length_m": 10.0, "height_m": 0.5})
    job = run_job(client, "gz", params)
    res = job["result"]
    assert set(res["overlay"]) == {"calm", "crest", "trough"}
    assert res["gz_m"] == res["overlay"]["crest"]["gz_m"]
    assert res["overlay"]["calm"]["gz_m"] != res["overlay"]["crest"]["gz_m"]
    text = client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0][:2] == ["heel_deg", "gz_calm_m"] and "gz_m" not in rows[0]
    assert {"gz_crest_m", "gz_trough_m", "trim_crest_deg", "draft_trough_m"} <= set(rows[0])
    assert len(rows) == 1 + len(res["heel_deg"])
    for name in ("calm", "crest", "trough"):
        col = rows[0].index(f"gz_{name}_m")
        got = [float(r[col]) if r[col] else None for r in rows[1:]]
        assert got == pytest.approx(res["overlay"][name]["gz_m"], rel=1e-12)


def test_identical_gz_request_reuses_result(client, stored_hull_id):
    """Identical parameters reuse the stored result: same job id, reused = true, no new run."""
    params = gz_params(stored_hull_id, heel_max_deg=30, heel_step_deg=10)
    first = submit_job(client, "gz", params)
    wait_for_job(client, first["job_id"])
    again = submit_job(client, "gz", params)
    assert again["reused"] is True and again["job_id"] == first["job_id"]


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda p: p["loading"].pop("KG_m"), "params.loading.KG_m"),
        (lambda p: p["loading"].update(displacement_kg=1000.0), "params.loading"),
        (lambda p: p.update(heels_deg=[0, 20, 10]), "params"),
        (lambda p: p.update(trim="sideways"), "params.trim"),
        (lambda p: p.update(wave={"length_m": -1, "height_m": 1}), "params.wave.length_m"),
        (lambda p: p.update(wave={"length_m": 10, "height_m": 1}, attitude={"sinkage_m": 0, "trim_deg": 0}), "params"),
        (lambda p: p.update(hull_id=999999), "params.hull_id"),
        (lambda p: p["loading"].update(draft_m=1.5), "params.loading.draft_m"),
        (lambda p: p.update(loading={"displacement_kg": 1e9, "KG_m": 0.5}), "params.loading.displacement_kg"),
    ],
    ids=["no-KG", "draft-and-displacement", "heels-unsorted", "bad-trim", "negative-wave",
         "wave-and-attitude", "no-hull", "draft-above-deck", "too-heavy"],
)
def test_bad_gz_params_are_4xx_naming_the_field(client, stored_hull_id, mutate, field):
    """Bad params: a 4xx problem+json whose detail names the field; no job row is stored."""
    assert_params_refused(client, "gz", mutated(gz_params(stored_hull_id), mutate), field)


def test_kn_cross_curves_job(client, stored_hull_id):
    """Kind ``kn``: KN of the conftest box (B 2 m, D 1 m) at T = 0.4, 0.5 m and 5, 10 deg is
    the wall-sided box formula with KG = 0 (tan(phi) <= 2T/B), within 1e-6 m; CSV one row per draft."""
    params = {"hull_id": stored_hull_id, "drafts_m": [0.4, 0.5], "heels_deg": [5.0, 10.0]}
    job = run_job(client, "kn", params)
    kn = np.array(job["result"]["kn_m"])
    for i, t in enumerate([0.4, 0.5]):
        bm = 4.0 / (12 * t)
        phi = np.radians([5.0, 10.0])
        np.testing.assert_allclose(kn[i], np.sin(phi) * (t / 2 + bm + 0.5 * bm * np.tan(phi) ** 2), atol=1e-6)
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    assert rows[0] == ["draft_m", "displacement_kg", "kn_5deg_m", "kn_10deg_m"] and len(rows) == 3


def test_nan_kg_is_refused(client, stored_hull_id):
    """A NaN literal in the JSON body (Python's json accepts it) is a 422 naming the field."""
    body = '{"kind": "gz", "params": {"hull_id": %d, "loading": {"draft_m": 0.5, "KG_m": NaN}}}' % stored_hull_id
    r = client.post("/api/v1/jobs", content=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 422, r.text
    assert "params.loading.KG_m" in r.json()["detail"] and "finite" in r.json()["detail"]


def test_kn_drafts_above_deck_are_refused(client, stored_hull_id):
    """A KN draft above the deck (1 m) is a 422 naming params.drafts_m, checked at submit."""
    r = client.post("/api/v1/jobs", json={"kind": "kn", "params": {"hull_id": stored_hull_id, "drafts_m": [0.5, 2.0]}})
    assert r.status_code == 422 and "params.drafts_m" in r.json()["detail"]


def test_gz_weather_criterion_is_evaluated_with_the_windage(client, stored_hull_id):
    """IS Code 2.3 with ``weather`` (tests/physics/test_weather_case.py checks the numbers against
    the wall-sided box in closed form): both rows evaluated, the area row's required/attained/margin
    are the result's areas a, b and b - a exactly, the phi0 row is an at-most row with margin
    limit - phi0; the curve assessed reaches to windward; B/d = 4 on this box is warned as outside
    the roll formula's range. A windage the box cannot hold fails 2.3.1.2 with no phi0."""
    res = run_job(client, "gz", gz_params(stored_hull_id, weather={"windage_area_m2": 3.0, "windage_lever_m": 0.8}))["result"]
    rows = {r["id"]: r for r in res["criteria"]}
    w = res["weather"]
    area, phi0 = rows["is2008.2.3.weather"], rows["is2008.2.3.1.2.phi0"]
    assert (area["required"], area["attained"]) == (w["area_a_m_rad"], w["area_b_m_rad"])
    assert area["margin"] == pytest.approx(w["area_b_m_rad"] - w["area_a_m_rad"], abs=1e-15)
    assert area["passed"] is w["area_ok"] and area["sense"] == "at_least"
    assert phi0["sense"] == "at_most" and phi0["attained"] == w["phi0_deg"] and phi0["required"] == w["phi0_limit_deg"]
    assert phi0["margin"] == pytest.approx(w["phi0_limit_deg"] - w["phi0_deg"], abs=1e-12)
    assert all(r["passed"] is not None for r in res["criteria"] if r["code"].startswith("IMO 2008"))
    assert min(w["heel_deg"]) <= w["phi_r_deg"] < 0
    assert any("B/d" in m for m in res["warnings"])
    heavy = run_job(client, "gz", gz_params(stored_hull_id, weather={"windage_area_m2": 5000.0, "windage_lever_m": 5.0}))
    bad = {r["id"]: r for r in heavy["result"]["criteria"]}["is2008.2.3.1.2.phi0"]
    assert bad["passed"] is False and bad["attained"] is None
    assert heavy["result"]["criteria_summary"]["verdict"] == "fail"


@pytest.mark.parametrize("mutate, field", [
    (lambda p: p.update(weather={"windage_area_m2": -1.0, "windage_lever_m": 1.0}), "params.weather.windage_area_m2"),
    (lambda p: p.update(weather={"windage_area_m2": 1.0}), "params.weather.windage_lever_m"),
    (lambda p: p.update(weather={"windage_area_m2": 1.0, "windage_lever_m": 1.0, "wind_mps": 26}), "params.weather.wind_mps"),
])
def test_bad_weather_params_are_422_naming_the_field(client, stored_hull_id, mutate, field):
    """A negative windage, a missing lever, an unknown field: a 4xx naming it; no job stored."""
    assert_params_refused(client, "gz", mutated(gz_params(stored_hull_id), mutate), field)
