"""``sgisc_parametric_roll`` through the REST API (issue 5 "criteria job").

References: a wall-sided box has a draft-independent waterplane inertia, so level 1's
dGM1 = (I_H - I_L)/(2V) is exactly 0 and the box is not vulnerable at level 1; the seed 001
containership at its design draft (GM 1.926 m, flared ends) is vulnerable at level 1 and fails
level 2's first check C1 > R_PR1 = 0.06 (hullab.physics.stability.sgisc_parametric_roll tests).
"""

import pytest

from hullab.physics.hull.library import containership
from tests.api.helpers import run_job
from tests.conftest import store_hull


def _run(client, params):
    return run_job(client, "sgisc_parametric_roll", params, timeout_s=120.0)["result"]


def test_box_is_not_vulnerable_at_level_1(client, stored_hull_id):
    """dGM1 = 0 for the wall-sided box (1e-9 m): verdict decided at level 1, one passing row."""
    res = _run(client, {"hull_id": stored_hull_id, "loading": {"draft_m": 0.5, "KG_m": 0.5, "kxx_m": 0.7},
                        "speed_mps": 2.0})
    assert res["verdict"] == "not vulnerable" and res["level_decided"] == 1
    assert res["level1"]["delta_gm1_m"] == pytest.approx(0.0, abs=1e-9)
    assert res["rows"][0]["id"] == "sgisc.pr.level1" and res["rows"][0]["pass"] is True
    assert "MSC.1/Circ.1627" in res["standard"]


def test_containership_fails_c1(client, database):
    """Seed 001 containership, design draft, 12 m/s, the published roll period 19.05 s: level 1
    vulnerable, C1 > 0.06 (fails), C2 skipped and reported as not evaluated."""
    hull_id = store_hull(database, containership(), "test:library")
    res = _run(client, {"hull_id": hull_id, "speed_mps": 12.0, "roll_period_s": 19.05, "c2": "skip",
                        "loading": {"draft_m": 10.3, "KG_m": 13.678, "LCG_m": 130.287, "kxx_m": 11.4}})
    rows = {r["id"]: r for r in res["rows"]}
    assert rows["sgisc.pr.level1"]["pass"] is False
    assert rows["sgisc.pr.level2.c1"]["pass"] is False and rows["sgisc.pr.level2.c1"]["value"] > 0.06
    assert rows["sgisc.pr.level2.c2"]["pass"] is None
    assert len(res["level2"]["c1"]["rows"]) == 16


def test_sgisc_needs_a_service_speed(client, stored_hull_id):
    """No speed -> 422 naming params.speed_mps."""
    r = client.post("/api/v1/jobs", json={"kind": "sgisc_parametric_roll", "params": {
        "hull_id": stored_hull_id, "loading": {"draft_m": 0.5, "KG_m": 0.5, "kxx_m": 0.7}}})
    assert r.status_code == 422 and "params.speed_mps" in [e["loc"] for e in r.json()["errors"]]


def test_kxx_is_needed_only_for_the_second_check(client, stored_hull_id):
    """Without kxx: level 1 and C1 run when c2 is 'skip'; asking for C2 is a 422 naming
    params.loading.kxx_m (the 1-DOF simulation needs the roll inertia)."""
    base = {"hull_id": stored_hull_id, "loading": {"draft_m": 0.5, "KG_m": 0.5}, "speed_mps": 2.0}
    res = _run(client, {**base, "c2": "skip"})
    assert res["verdict"] == "not vulnerable"
    r = client.post("/api/v1/jobs", json={"kind": "sgisc_parametric_roll", "params": base})
    assert r.status_code == 422 and "params.loading.kxx_m" in [e["loc"] for e in r.json()["errors"]]
