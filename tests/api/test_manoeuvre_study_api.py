"""A manoeuvre study through the REST API (issue 15): a free-running zig-zag record with a hidden
rudder offset becomes a study, the diagnosis names the offset and adding it lowers the error.

Reference: tests/physics/test_validation_manoeuvre.py (the same truth simulator and model, where
the offset ranks first fitted within 1 %); here the contract end to end: the synth job's CSV header
(time_s, heading_deg and the optional columns), iteration 0's fields, the diagnosis job and the
recommendation posted as it is.
"""

from __future__ import annotations

import math

import pytest

from hullab.physics.hull.library import demo_hulls
from tests.conftest import store_hull, wait_for_job

COND = {"loading": {"draft_m": 20.8, "KG_m": 18.76}, "speed_mps": 7.97, "manoeuvre_type": "zigzag",
        "rudder_deg": 10, "heading_change_deg": 10}
HIDDEN = {"manoeuvre.rudder_offset": {"delta0_deg": 1.0}}


@pytest.fixture
def kvlcc2_id(database) -> int:
    return store_hull(database, next(h for h in demo_hulls() if h.name.startswith("KVLCC2")), "test:library")


def test_zigzag_study_finds_the_rudder_offset(client, kvlcc2_id):
    """Checks: the synth CSV's header; iteration 0 fits psi_start_deg only; the diagnosis ranks
    manoeuvre.rudder_offset first (missing_effect) with delta0 within 5 % of 1 deg and recommends
    adding it; iteration 1's RMSE is below half of iteration 0's, and its track (model beside the
    record's x_m, y_m, one point per time) ends nearer the record's than iteration 0's."""
    r = client.post("/api/v1/synth", json={"hull_id": kvlcc2_id, "kind": "manoeuvre", "conditions": COND,
                                          "hidden": HIDDEN, "noise_std": 0.2, "seed": 1})
    assert r.status_code == 202, r.text
    synth = wait_for_job(client, r.json()["job_id"], 120)
    assert synth["status"] == "succeeded", synth["error"]
    csv_text = client.get(f"/api/v1/jobs/{synth['job_id']}/result.csv").text
    assert csv_text.splitlines()[0].split(",")[:2] == ["time_s", "heading_deg"]
    assert "rudder_deg" in csv_text.splitlines()[0]

    r = client.post("/api/v1/studies", json={"hull_id": kvlcc2_id, "kind": "manoeuvre", "conditions": COND,
                                            "measurements_csv": csv_text})
    assert r.status_code == 201, r.text
    study_id = r.json()["id"]
    assert wait_for_job(client, r.json()["job_id"], 120)["status"] == "succeeded"
    it0 = client.get(f"/api/v1/studies/{study_id}").json()["iterations"][0]
    assert set(it0["parameters"]) == {"psi_start_deg"}

    r = client.post(f"/api/v1/studies/{study_id}/diagnose")
    assert r.status_code == 202, r.text
    diagnosis = wait_for_job(client, r.json()["job_id"], 300)
    assert diagnosis["status"] == "succeeded", diagnosis["error"]
    result = diagnosis["result"]
    assert result["verdict"] == "missing_effect"
    assert result["candidates"][0]["effect"] == "manoeuvre.rudder_offset"
    assert result["candidates"][0]["fitted"]["delta0_deg"] == pytest.approx(1.0, rel=0.05)
    assert result["recommendation"]["add"] == ["manoeuvre.rudder_offset"]
    r = client.post(f"/api/v1/studies/{study_id}/iterations", json=result["recommendation"])
    assert r.status_code == 202, r.text
    assert wait_for_job(client, r.json()["job_id"], 120)["status"] == "succeeded"
    its = client.get(f"/api/v1/studies/{study_id}").json()["iterations"]
    assert its[1]["metrics"]["rmse"] < 0.5 * its[0]["metrics"]["rmse"]
    ends = []
    for it in its:
        (track,) = it["tracks"]
        n = len(track["time_s"])
        assert all(len(track[k]) == n for k in ("model_x_m", "model_y_m", "measured_x_m", "measured_y_m"))
        ends.append(math.hypot(track["model_x_m"][-1] - track["measured_x_m"][-1],
                               track["model_y_m"][-1] - track["measured_y_m"][-1]))
    assert ends[1] < ends[0]
