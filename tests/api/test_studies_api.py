"""Validation studies through the REST API (issue 6), with the in-thread Celery worker.

The round trip is the user's request end to end on roll decay: a synthetic measurement with a
hidden effect (POST /synth, truth simulator of hullab.workbench.synth) becomes a study,
iteration 0 (the base model) is fitted, the diagnosis fans out into one Celery part per
candidate and names the hidden effect, adding it lowers the RMSE, and undo removes it again.
Hull: the library's box barge 20 x 6 x 3 m at 1.5 m draft, KG 2.0 m (GM 0.75 m), kxx 2.1 m.
"""

from __future__ import annotations

import json

import pytest

from hullab.physics.hull.library import box_barge
from hullab.workbench.catalog import EFFECTS, effects_for
from hullab.workbench.synth import synthesize, to_csv
from tests.conftest import store_hull, wait_for_job

BARGE = {"loading": {"draft_m": 1.5, "KG_m": 2.0, "kxx_m": 2.1}}
HIDDEN = {"roll.quadratic_damping": {"b2": 0.3}}
PROBLEM = "application/problem+json"


@pytest.fixture
def barge_id(database) -> int:
    return store_hull(database, box_barge(), "test:library")


@pytest.fixture(scope="module")
def barge_csv() -> str:
    """The same synthetic decay the API's synth job makes (in-process, for the quicker tests)."""
    return to_csv(synthesize(box_barge(), "roll_decay", BARGE, HIDDEN, noise_relative=0.01, seed=1))


def _problem(r, status: int, loc: str | None = None, needle: str = "") -> dict:
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == PROBLEM
    body = r.json()
    if loc is not None:
        assert body["errors"][0]["loc"] == loc, body
    assert needle in body["detail"], body
    return body


def _create(client, hull_id: int, csv_text: str, conditions=BARGE) -> dict:
    r = client.post("/api/v1/studies", json={"hull_id": hull_id, "kind": "roll_decay", "conditions": conditions,
                                            "measurements_csv": csv_text})
    assert r.status_code == 201, r.text
    return r.json()


def test_round_trip_hidden_quadratic_damping(client, barge_id):
    """Reference: issue 6 acceptance ("compare, see where it fails, learn which effect is missing,
    add it, watch the error fall") with roll.quadratic_damping (b2 = 0.3) hidden and 1 % noise.
    Checks: the synth CSV has the canonical header; iteration 0 succeeds with the contract
    fields; the diagnosis ran as Celery parts (parts done = total = candidates tested = the 5
    roll effects applicable at zero speed) with verdict missing_effect and the hidden effect
    first, fitted b2 within 15 %; the added iteration's RMSE is below 0.7 x iteration 0's (the
    truth's quadratic decay is then modelled; the rest is noise); undo deletes it. Fails if the
    fan-out falls back to the in-process path, if combine rebuilds the fits wrongly (another
    ranking than the physics test's), or if the study view does not read its jobs."""
    r = client.post("/api/v1/synth", json={"hull_id": barge_id, "kind": "roll_decay", "conditions": BARGE,
                                          "hidden": HIDDEN, "noise_relative": 0.01, "seed": 1})
    assert r.status_code == 202, r.text
    synth = wait_for_job(client, r.json()["job_id"], 60)
    assert synth["status"] == "succeeded", synth["error"]
    csv_text = client.get(f"/api/v1/jobs/{synth['job_id']}/result.csv").text
    assert csv_text.splitlines()[0] == "time_s,roll_deg" and len(csv_text.splitlines()) > 100

    created = _create(client, barge_id, csv_text)
    study_id = created["id"]
    assert created["iterations"][0]["index"] == 0 and created["iterations"][0]["effects"] == []
    it0_job = wait_for_job(client, created["job_id"], 60)
    assert it0_job["status"] == "succeeded", it0_job["error"]
    study = client.get(f"/api/v1/studies/{study_id}").json()
    assert study["measurement"]["time_s"][:2] == [0.0, pytest.approx(float(csv_text.splitlines()[2].split(",")[0]))]
    it0 = study["iterations"][0]
    assert it0["status"] == "succeeded" and set(it0["parameters"]) == {"b1", "phi_start_deg", "rate_start_degps"}
    assert {"rmse", "nrmse", "max_error", "bias", "r2", "period_error_percent"} <= set(it0["metrics"])
    assert it0["regimes"]["bands"] and len(it0["curves"]["x"]) == len(it0["curves"]["residual"])

    r = client.post(f"/api/v1/studies/{study_id}/diagnose")
    assert r.status_code == 202, r.text
    diagnosis = wait_for_job(client, r.json()["job_id"], 90)
    assert diagnosis["status"] == "succeeded", diagnosis["error"]
    result = diagnosis["result"]
    expected = [e.id for e in effects_for("roll_decay") if e.id != "roll.speed_lift_damping"]
    assert sorted(c["effect"] for c in result["candidates"]) == sorted(expected)
    assert diagnosis["parts"] == {"done": len(expected), "total": len(expected)}
    assert result["parts"] == len(expected)
    assert result["verdict"] == "missing_effect"
    best = result["candidates"][0]
    assert best["effect"] == "roll.quadratic_damping"
    assert best["fitted"]["b2"] == pytest.approx(0.3, rel=0.15)
    assert {"score", "explanation", "signature"} <= set(best) and best["signature"]["residual"]
    study = client.get(f"/api/v1/studies/{study_id}").json()
    assert [(d["iteration_index"], d["status"]) for d in study["diagnoses"]] == [(0, "succeeded")]
    assert study["diagnoses"][0]["result"]["verdict"] == "missing_effect"

    # The recommendation is posted as it is.
    assert result["recommendation"] == {"add": ["roll.quadratic_damping"], "remove": []}
    r = client.post(f"/api/v1/studies/{study_id}/iterations", json=result["recommendation"])
    assert r.status_code == 202, r.text
    assert r.json()["index"] == 1 and r.json()["effects"] == ["roll.quadratic_damping"]
    it1_job = wait_for_job(client, r.json()["job_id"], 60)
    assert it1_job["status"] == "succeeded", it1_job["error"]
    assert it1_job["params"]["start"]["b1"] == pytest.approx(it0["parameters"]["b1"])
    study = client.get(f"/api/v1/studies/{study_id}").json()
    it1 = study["iterations"][1]
    assert it1["index"] == 1 and it1["effects"] == ["roll.quadratic_damping"] and "b2" in it1["parameters"]
    assert it1["metrics"]["rmse"] < 0.7 * it0["metrics"]["rmse"], (it0["metrics"]["rmse"], it1["metrics"]["rmse"])
    assert client.get(f"/api/v1/jobs/{it1['job_id']}/result.csv").text.startswith(
        "time_s,measured_roll_deg,model_roll_deg,residual_roll_deg")

    # Diagnosing iteration 1 scores removals and replacements too, and knows the study's history.
    r = client.post(f"/api/v1/studies/{study_id}/diagnose")
    again = wait_for_job(client, r.json()["job_id"], 120)
    assert again["status"] == "succeeded", again["error"]
    assert again["params"]["history"] == [[]]
    kinds = {m["move"] for m in again["result"]["moves"]}
    assert {"add", "remove", "replace"} <= kinds
    assert again["parts"]["total"] == again["result"]["parts"] == sum(m["move"] != "joint"
                                                                       for m in again["result"]["moves"])

    listed = client.get("/api/v1/studies").json()["studies"]
    assert listed[0]["id"] == study_id and listed[0]["latest"]["index"] == 1

    r = client.delete(f"/api/v1/studies/{study_id}/iterations/1")
    assert r.status_code == 204
    study = client.get(f"/api/v1/studies/{study_id}").json()
    assert [i["index"] for i in study["iterations"]] == [0] and len(study["diagnoses"]) == 1


def test_multipart_upload_creates_a_study(client_without_worker, barge_id, barge_csv):
    """A multipart form (hull_id, kind, conditions as JSON text, the file measurements_csv) is
    accepted like the JSON body; the study is named after the file and holds the columns."""
    r = client_without_worker.post(
        "/api/v1/studies", files={"measurements_csv": ("barge_decay.csv", barge_csv.encode(), "text/csv")},
        data={"hull_id": str(barge_id), "kind": "roll_decay", "conditions": json.dumps(BARGE)})
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["name"] == "barge_decay" and body["job_id"] and body["conditions"] == BARGE
    study = client_without_worker.get(f"/api/v1/studies/{body['id']}").json()
    assert len(study["measurement"]["roll_deg"]) == len(barge_csv.splitlines()) - 1
    assert study["measurement_summary"]["n"] == len(barge_csv.splitlines()) - 1
    assert study["iterations"][0]["status"] == "queued"


def test_effects_endpoint_lists_the_catalog(client_without_worker):
    """Reference: catalog.EFFECTS. Every id is listed with its parameters (name, unit, bounds) and
    kinds; ?kind= keeps those that apply; an unknown kind is a 422 naming it."""
    effects = client_without_worker.get("/api/v1/effects").json()["effects"]
    assert [e["id"] for e in effects] == list(EFFECTS)
    for entry in effects:
        catalog = EFFECTS[entry["id"]]
        assert [p["name"] for p in entry["parameters"]] == [p.name for p in catalog.parameters]
        assert all({"unit", "lower", "upper", "initial"} <= set(p) for p in entry["parameters"])
        assert entry["kinds"] and entry["title"] and entry["signature"]
    roll = client_without_worker.get("/api/v1/effects", params={"kind": "roll_decay"}).json()["effects"]
    assert [e["id"] for e in roll] == [e.id for e in effects_for("roll_decay")]
    _problem(client_without_worker.get("/api/v1/effects", params={"kind": "towing"}), 422, "kind")


def test_conditions_endpoint_documents_every_key(client_without_worker):
    """GET /studies/conditions documents the roll-decay keys (loading with KG_m required and
    kxx_m), the synthetic generator's extra keys and the CSV columns of every kind."""
    doc = client_without_worker.get("/api/v1/studies/conditions").json()
    roll = doc["kinds"]["roll_decay"]
    assert roll["available"] and "loading" in roll["conditions"]
    assert roll["conditions"]["loading"]["keys"]["KG_m"]["required"]
    assert "initial_roll_deg" in roll["synth_conditions"]
    assert roll["measurement_columns"]["required"] == ["time_s", "roll_deg"]
    assert doc["kinds"]["rao"]["measurement_columns"]["required"] == ["omega_radps", "rao"]


def test_diagnose_is_409_until_the_iteration_succeeded(client_without_worker, barge_id, barge_csv):
    """No worker: iteration 0 stays queued, so a diagnosis has nothing to start from (409 with
    the reason); the request stores no diagnosis."""
    study = _create(client_without_worker, barge_id, barge_csv)
    body = _problem(client_without_worker.post(f"/api/v1/studies/{study['id']}/diagnose"), 409,
                    needle="iteration 0 is still queued")
    assert "succeeded" in body["detail"]
    assert client_without_worker.get(f"/api/v1/studies/{study['id']}").json()["diagnoses"] == []


def test_iteration_requests_name_the_bad_effect(client_without_worker, barge_id, barge_csv):
    """add/remove errors name add.N / remove.N: unknown id, an effect of another kind, one not
    applicable to this study (lift damping at zero speed, found by the kind model), removing an
    absent one, adding one twice, an empty request. None creates an iteration."""
    study_id = _create(client_without_worker, barge_id, barge_csv)["id"]
    post = client_without_worker.post
    url = f"/api/v1/studies/{study_id}/iterations"
    _problem(post(url, json={"add": ["roll.quadratic_damping", "roll.magic"]}), 422, "add.1", "unknown effect")
    _problem(post(url, json={"add": ["gz.kg_shift"]}), 422, "add.0", "does not apply to roll_decay")
    _problem(post(url, json={"add": ["roll.speed_lift_damping"]}), 422, "add.0", "forward speed")
    _problem(post(url, json={"remove": ["roll.cubic_damping"]}), 422, "remove.0", "not in iteration 0")
    _problem(post(url, json={"add": ["roll.heel_bias", "roll.heel_bias"]}), 422, "add.1", "twice")
    _problem(post(url, json={}), 422, "add")
    _problem(post(url, json={"add": "roll.heel_bias"}), 422, "add")
    assert len(client_without_worker.get(f"/api/v1/studies/{study_id}").json()["iterations"]) == 1
    r = post(url, json={"add": ["roll.heel_bias", "roll.quadratic_damping"]})
    assert r.status_code == 202 and r.json()["effects"] == ["roll.quadratic_damping", "roll.heel_bias"]
    r = post(url, json={"add": ["roll.cubic_damping"], "remove": ["roll.heel_bias"]})
    assert r.status_code == 202
    assert (r.json()["index"], r.json()["effects"]) == (2, ["roll.quadratic_damping", "roll.cubic_damping"])


def test_undo_rules(client_without_worker, barge_id, barge_csv):
    """Only the latest iteration can be undone (409 otherwise), never iteration 0 (409); an
    absent index is 404."""
    study_id = _create(client_without_worker, barge_id, barge_csv)["id"]
    for effect in ("roll.heel_bias", "roll.quadratic_damping"):
        assert client_without_worker.post(f"/api/v1/studies/{study_id}/iterations",
                                          json={"add": [effect]}).status_code == 202
    delete = client_without_worker.delete
    _problem(delete(f"/api/v1/studies/{study_id}/iterations/0"), 409, needle="base model")
    _problem(delete(f"/api/v1/studies/{study_id}/iterations/1"), 409, needle="latest iteration (2)")
    _problem(delete(f"/api/v1/studies/{study_id}/iterations/7"), 404)
    assert delete(f"/api/v1/studies/{study_id}/iterations/2").status_code == 204
    assert delete(f"/api/v1/studies/{study_id}/iterations/1").status_code == 204
    assert [i["index"] for i in client_without_worker.get(f"/api/v1/studies/{study_id}").json()["iterations"]] == [0]


def test_unknown_study_or_hull_is_404(client_without_worker, barge_id):
    """Every study route answers 404 problem+json for a study that does not exist; POST /studies
    and POST /synth for a hull that does not exist."""
    c = client_without_worker
    for r in (c.get("/api/v1/studies/999"), c.delete("/api/v1/studies/999"), c.post("/api/v1/studies/999/diagnose"),
              c.post("/api/v1/studies/999/iterations", json={"add": ["roll.heel_bias"]}),
              c.delete("/api/v1/studies/999/iterations/1")):
        _problem(r, 404, needle="study 999")
    _problem(c.post("/api/v1/synth", json={"hull_id": 999, "kind": "roll_decay", "conditions": BARGE}), 404,
             "hull_id")


def test_delete_study_and_hull_cascade(client_without_worker, barge_id, barge_csv):
    """DELETE /studies/{id} removes it (then 404); deleting the hull removes its studies
    (ON DELETE CASCADE)."""
    c = client_without_worker
    first, second = _create(c, barge_id, barge_csv)["id"], _create(c, barge_id, barge_csv)["id"]
    assert c.delete(f"/api/v1/studies/{first}").status_code == 204
    _problem(c.get(f"/api/v1/studies/{first}"), 404)
    assert c.delete(f"/api/v1/hulls/{barge_id}").status_code == 204
    _problem(c.get(f"/api/v1/studies/{second}"), 404)
    assert c.get("/api/v1/studies").json()["studies"] == []


def test_synth_request_errors_name_the_field(client_without_worker, barge_id):
    """Hidden effects and conditions are checked at the request: unknown effect, a parameter out
    of its catalog bounds, an effect of another kind, an unknown condition key; noise bounds."""
    c = client_without_worker

    def synth(**changes):
        return c.post("/api/v1/synth", json={"hull_id": barge_id, "kind": "roll_decay", "conditions": BARGE,
                                             **changes})
    _problem(synth(hidden={"roll.magic": {}}), 422, "hidden.roll.magic", "unknown effect")
    _problem(synth(hidden={"roll.quadratic_damping": {"b2": 50}}), 422, "hidden.roll.quadratic_damping.b2")
    _problem(synth(hidden={"gz.kg_shift": {"dkg_m": 0.1}}), 422, "hidden.gz.kg_shift")
    _problem(synth(conditions={**BARGE, "duration": 10}), 422, "conditions.duration")
    _problem(synth(noise_relative=2.0), 422, "noise_relative")
    r = synth(conditions={**BARGE, "initial_roll_deg": 10.0, "duration_s": 30.0}, hidden=HIDDEN, seed=4)
    assert r.status_code == 202, r.text


class _Context:
    """A JobContext without a database: the hull in memory, progress ignored."""

    def __init__(self, hull):
        self._hull = hull

    def hull(self, hull_id):
        return self._hull

    def progress(self, fraction, message=""):
        return None


def test_fanned_out_diagnosis_equals_the_in_process_one(barge_csv):
    """Reference: the in-process path (``run``: one process fits every candidate). The fan-out
    (``split`` -> ``run_part`` per candidate, results through JSON -> ``combine``) must rank the
    same candidates in the same order with the same scores (to 1e-9 relative) and the same
    verdict. Fails if the part summaries lose something rank needs (residual, correlation,
    bounds) or if combine's re-evaluated current fit scores differently from the real fit."""
    from hullab.contracts.jsonsafe import to_jsonable
    from hullab.jobs.kinds.study import (DiagnoseParams, combine_study_diagnose, run_study_diagnose,
                                         run_study_diagnose_part, split_study_diagnose)
    from hullab.workbench.measurements import parse_measurement_csv

    columns = parse_measurement_csv("roll_decay", barge_csv).to_columns()
    p = DiagnoseParams(hull_id=1, kind="roll_decay", conditions=BARGE, measurement=columns)
    ctx = _Context(box_barge())
    whole = run_study_diagnose(p, ctx)
    payloads = json.loads(json.dumps(to_jsonable(split_study_diagnose(p, ctx))))
    parts = [json.loads(json.dumps(to_jsonable(run_study_diagnose_part(p, pl, ctx)))) for pl in payloads]
    fanned = combine_study_diagnose(p, parts, ctx)
    assert fanned["verdict"] == whole["verdict"] == "missing_effect"
    assert [c["effect"] for c in fanned["candidates"]] == [c["effect"] for c in whole["candidates"]]
    for a, b in zip(fanned["candidates"], whole["candidates"]):
        assert a["score"] == pytest.approx(b["score"], rel=1e-9, abs=1e-9)
        assert a["rejected"] == b["rejected"] and a["fitted"] == pytest.approx(b["fitted"])
        assert a["signature"]["correction"] == pytest.approx(b["signature"]["correction"], abs=1e-9)


# ---- multi-record studies (issue 10, part 3) ------------------------------------------------------

def _craft_id(database) -> int:
    from tests.physics.test_validation_resistance import FULL

    return store_hull(database, FULL, "test:generator")


def _resistance_records() -> list[dict]:
    """Appendage drag (2 m^2) hidden in runs of the 12 m craft at 6 000 and 12 000 kg (0.1 % noise):
    the case of test_validation_records that only the two records together separate."""
    from tests.physics.test_validation_resistance import FULL, WIDE

    out = []
    for i, disp in enumerate((6000.0, 12000.0)):
        loading = {"KG_m": 1.0, "displacement_kg": disp, "LCG_m": 4.2}
        m = synthesize(FULL, "resistance", {"loading": loading, **WIDE},
                       {"resistance.appendage_drag": {"app_area_m2": 2.0}}, noise_relative=0.001, seed=10 + i)
        out.append({"label": f"{disp / 1000:g} t", "conditions": {"loading": loading}, "measurements_csv": to_csv(m)})
    return out


def test_a_study_of_two_records_through_the_api(client, database):
    """Reference: issue 10 part 3 ("records [{label, conditions, measurements_csv}] in place of the
    single conditions + measurements_csv ... GET /studies/{id} lists the records ... metrics and plots
    per record"); physics as test_validation_records' two-displacement case. Checks: 201 with both
    records listed (label, conditions, samples); iteration 0 carries per-record metrics with the
    labels and curves tagged by record; the diagnosis recommends appendage drag, which the records
    alone cannot separate from roughness; the recommendation posts as it is and lowers each record's
    RMSE; the list entry names the records. Fails if the records are flattened into one record (the
    displacements then differ in nothing), or if any layer drops a record."""
    craft = _craft_id(database)
    records = _resistance_records()
    r = client.post("/api/v1/studies", json={"hull_id": craft, "kind": "resistance", "records": records})
    assert r.status_code == 201, r.text
    created = r.json()
    assert [(x["label"], x["conditions"]["loading"]["displacement_kg"]) for x in created["records"]] == \
        [("6 t", 6000.0), ("12 t", 12000.0)]
    assert [x["measurement_summary"]["n"] for x in created["records"]] == [24, 24]
    assert created["measurement_summary"]["n"] == 48 and "(2 records)" in created["name"]
    it0 = wait_for_job(client, created["job_id"], 120)
    assert it0["status"] == "succeeded", it0["error"]
    study = client.get(f"/api/v1/studies/{created['id']}").json()
    assert [len(x["measurement"]["speed_mps"]) for x in study["records"]] == [24, 24]
    view0 = study["iterations"][0]
    assert [m["label"] for m in view0["metrics"]["records"]] == ["6 t", "12 t"]
    assert view0["curves"]["record_labels"] == ["6 t", "12 t"] and set(view0["curves"]["record"]) == {0, 1}

    r = client.post(f"/api/v1/studies/{created['id']}/diagnose")
    diagnosis = wait_for_job(client, r.json()["job_id"], 180)
    assert diagnosis["status"] == "succeeded", diagnosis["error"]
    assert diagnosis["result"]["recommendation"] == {"add": ["resistance.appendage_drag"], "remove": []}
    r = client.post(f"/api/v1/studies/{created['id']}/iterations", json=diagnosis["result"]["recommendation"])
    assert r.status_code == 202, r.text
    assert wait_for_job(client, r.json()["job_id"], 120)["status"] == "succeeded"
    view1 = client.get(f"/api/v1/studies/{created['id']}", params={"measurement": False}).json()["iterations"][1]
    for before, after in zip(view0["metrics"]["records"], view1["metrics"]["records"]):
        assert after["rmse"] < 0.5 * before["rmse"], (before, after)
    listed = next(s for s in client.get("/api/v1/studies").json()["studies"] if s["id"] == created["id"])
    assert listed["record_labels"] == ["6 t", "12 t"]


def test_multi_record_requests_name_the_record_and_store_nothing(client_without_worker, database):
    """Bad multi-record requests are 422s naming the record and field (records.N.…): a bad CSV cell
    (with its line), an unknown conditions key, a repeated label, both forms at once, neither
    form, too many records; no study is stored by any of them."""
    craft = _craft_id(database)
    good = _resistance_records()
    client = client_without_worker

    def post(records=None, **extra):
        body = {"hull_id": craft, "kind": "resistance", **extra}
        if records is not None:
            body["records"] = records
        return client.post("/api/v1/studies", json=body)

    bad_csv = [good[0], {**good[1], "measurements_csv": good[1]["measurements_csv"].replace("\n", "\nabc,1\n", 1)}]
    body = _problem(post(bad_csv), 422, "records.1.measurements_csv")
    assert body["errors"][0]["line"] == 2
    _problem(post([good[0], {**good[1], "conditions": {"loading": good[1]["conditions"]["loading"], "wind": 1}}]),
             422, "records.1.conditions.wind")
    _problem(post([good[0], {**good[1], "label": good[0]["label"]}]), 422, "records.1.label", "twice")
    _problem(post(good, conditions={}), 422, "conditions", "inside each record")
    _problem(post(), 422, "conditions", "or give records")
    _problem(post(good * 7), 422, "records")
    _problem(post([{**good[0], "conditions": {"loading": {"KG_m": 1.0, "LCG_m": 4.2}}}, good[1]]), 422,
             "records.0.conditions.loading.draft_m")
    assert client.get("/api/v1/studies").json()["studies"] == []


# ---- regular-wave runs -> a RAO record (issue 10, part 4) ----------------------------------------

def _run_csv(omega, zeta, roll_amp_deg, lag_deg=30.0, duration=100.0, dt=0.1, seed=0) -> str:
    """A roll run written from a formula: probe zeta cos(w t), roll A cos(w t - lag), both under a
    15 s ramp, the roll with a decaying free response and 1 % noise."""
    import math

    import numpy as np

    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration, dt)
    ramp = np.clip(t / 15.0, 0, 1)
    wave = zeta * ramp * np.cos(omega * t) + 0.01 * zeta * rng.standard_normal(t.size)
    roll = (roll_amp_deg * ramp * np.cos(omega * t - math.radians(lag_deg))
            + 0.4 * roll_amp_deg * np.exp(-0.05 * t) * np.sin(0.8 * omega * t)
            + 0.01 * roll_amp_deg * rng.standard_normal(t.size))
    return "time_s,wave_m,roll_deg\n" + "\n".join(f"{a:.3f},{b:.6f},{c:.6f}" for a, b, c in zip(t, wave, roll))


def test_regular_wave_runs_become_a_rao_study(client_without_worker, barge_id):
    """Reference: issue 10 part 4 ("several runs make one RAO record ... wave amplitude measured from
    the wave probe ... errors name the run and the column"); the physics as test_regular_waves.
    Four roll runs (one a repeat at 0.8 rad/s with a smaller wave) give four points sorted by
    frequency whose RAO is roll / (k zeta_a) within 2 % of the formula's, each with its probe
    amplitude and window; the CSV creates a rao study as it is. A moved window is used as given.
    Errors: a bad cell names runs.1.csv with line and column, a window outside the record names
    runs.0.window_s; nothing is stored."""
    import math

    client = client_without_worker
    runs = [{"label": "w 1.0", "csv": _run_csv(1.0, 0.05, 4.0)},
            {"label": "w 0.8", "csv": _run_csv(0.8, 0.05, 6.0, seed=1)},
            {"label": "w 0.8 repeat", "csv": _run_csv(0.8, 0.03, 3.6, seed=2)},
            {"label": "w 1.3", "csv": _run_csv(1.3, 0.04, 1.5, seed=3)}]
    r = client.post("/api/v1/tank/regular-waves", json={"mode": "roll", "runs": runs})
    assert r.status_code == 200, r.text
    out = r.json()
    truth = {"w 1.0": (1.0, 0.05, 4.0), "w 0.8": (0.8, 0.05, 6.0), "w 0.8 repeat": (0.8, 0.03, 3.6),
             "w 1.3": (1.3, 0.04, 1.5)}
    for p in out["points"]:
        w, zeta, amp = truth[p["label"]]
        assert p["omega_radps"] == pytest.approx(w, rel=2e-3)
        assert p["wave_amplitude_m"] == pytest.approx(zeta, rel=0.01)
        assert p["rao"] == pytest.approx(math.radians(amp) / (w * w / 9.80665 * zeta), rel=0.02)
        assert p["phase_deg"] == pytest.approx(30.0, abs=1.5) and p["window_s"][0] >= 100 / 3 - 0.1
    assert len(out["curves"]) == 4 and len(out["curves"][0]["time_s"]) <= 1500
    lines = out["measurements_csv"].splitlines()
    assert lines[1] == "omega_radps,rao,wave_amplitude_m" and len(lines) == 6
    omegas = [float(line.split(",")[0]) for line in lines[2:]]
    assert omegas == sorted(omegas)

    moved = client.post("/api/v1/tank/regular-waves", json={
        "mode": "roll", "curves": False, "runs": [{**runs[0], "window_s": [60.0, 95.0]}]}).json()
    assert moved["points"][0]["window_s"][0] >= 60.0 and moved["points"][0]["window_s"][1] <= 95.0
    assert "curves" not in moved

    study = client.post("/api/v1/studies", json={
        "hull_id": barge_id, "kind": "rao", "measurements_csv": out["measurements_csv"],
        "conditions": {"mode": "roll", "loading": {"draft_m": 1.5, "KG_m": 2.0, "kxx_m": 2.1}}})
    assert study.status_code == 201, study.text
    assert study.json()["measurement_summary"]["columns"] == ["omega_radps", "rao", "wave_amplitude_m"]

    bad = [runs[0], {**runs[1], "csv": runs[1]["csv"].replace("\n", "\n0.01,abc,1\n", 1)}]
    body = _problem(client.post("/api/v1/tank/regular-waves", json={"mode": "roll", "runs": bad}), 422, "runs.1.csv")
    assert body["errors"][0]["line"] == 2 and body["errors"][0]["column"] == "wave_m"
    _problem(client.post("/api/v1/tank/regular-waves", json={
        "mode": "roll", "runs": [{**runs[0], "window_s": [500.0, 600.0]}]}), 422, "runs.0.window_s")
    _problem(client.post("/api/v1/tank/regular-waves", json={"mode": "heave", "runs": runs[:1]}), 422, "runs.0.csv",
             "heave_m")
    _problem(client.post("/api/v1/tank/regular-waves", json={"mode": "roll", "runs": []}), 422, "runs")
    assert [s["kind"] for s in client.get("/api/v1/studies").json()["studies"]] == ["rao"]


def test_roll_study_iterations_carry_gm_and_the_dry_roll_period(client, stored_hull_id):
    """A roll-decay study's iteration gives particulars {GM_m, dry_roll_period_s} for the header:
    on the conftest box (B 2 m, T 0.5 m, KG 0.4 m) GM = T/2 + B^2/(12 T) - KG = 0.5167 m
    (rel 1e-6) and T = 2 pi kxx / sqrt(g GM) (I44 = m kxx^2, the dry period; rel 1e-9)."""
    import math

    from tests.conftest import wait_for_job

    loading = {"draft_m": 0.5, "KG_m": 0.4, "kxx_m": 0.7}
    synth = client.post("/api/v1/synth", json={"hull_id": stored_hull_id, "kind": "roll_decay",
                                               "conditions": {"loading": loading, "duration_s": 30.0}, "seed": 2})
    assert synth.status_code == 202, synth.text
    csv_text = wait_for_job(client, synth.json()["job_id"], timeout_s=60)["result"]["csv"]
    study = client.post("/api/v1/studies", json={"hull_id": stored_hull_id, "kind": "roll_decay",
                                                 "conditions": {"loading": loading}, "measurements_csv": csv_text})
    assert study.status_code == 201, study.text
    wait_for_job(client, study.json()["job_id"], timeout_s=120)
    p = client.get(f"/api/v1/studies/{study.json()['id']}").json()["iterations"][0]["particulars"]
    assert p["GM_m"] == pytest.approx(0.25 + 4.0 / 6.0 - 0.4, rel=1e-6)
    assert p["dry_roll_period_s"] == pytest.approx(2 * math.pi * 0.7 / math.sqrt(9.80665 * p["GM_m"]), rel=1e-9)


# ---- effects measured apart (issue 10, part 5) -----------------------------------------------------

def test_an_effect_measured_apart_through_the_api(client, database):
    """Reference: test_validation_measured_apart (air drag and spray hidden on the V-hull model, 1 %
    noise). The conditions document lists measured_effects for every kind; a study with the air drag
    measured apart is 201, its iteration 0 reports the held value with its unit, and its diagnosis
    recommends the spray alone (missing_effect, not a tie); a study without it gets a tie whose
    measure_apart names the air drag. A bad measured value is a 422 naming
    conditions.measured_effects.resistance.air_drag.cda_m2, and nothing is stored."""
    from hullab.physics.hull.library import v_hull

    docs = client.get("/api/v1/studies/conditions").json()["kinds"]
    assert all("measured_effects" in docs[k]["conditions"] for k in docs if docs[k]["available"])
    hull_id = store_hull(database, v_hull("III"), "test:library")
    cond = {"loading": {"KG_m": 0.05, "displacement_kg": 1.9, "water": "fresh"}}
    hidden = {"resistance.air_drag": {"cda_m2": 0.02}, "resistance.whisker_spray": {"spray_scale": 1.0}}
    csv_text = to_csv(synthesize(v_hull("III"), "resistance", {**cond, "n_speeds": 20}, hidden,
                                 noise_relative=0.01, seed=1))

    def study(conditions):
        r = client.post("/api/v1/studies", json={"hull_id": hull_id, "kind": "resistance",
                                                "conditions": conditions, "measurements_csv": csv_text})
        assert r.status_code == 201, r.text
        assert wait_for_job(client, r.json()["job_id"], 60)["status"] == "succeeded"
        job = wait_for_job(client, client.post(f"/api/v1/studies/{r.json()['id']}/diagnose").json()["job_id"], 120)
        assert job["status"] == "succeeded", job["error"]
        return client.get(f"/api/v1/studies/{r.json()['id']}").json(), job["result"]

    _, tied = study(cond)
    assert tied["verdict"] == "missing_effect_not_separable" and "resistance.air_drag" in tied["measure_apart"]
    held = {**cond, "measured_effects": {"resistance.air_drag": {"cda_m2": 0.0206}}}
    view, diagnosis = study(held)
    assert view["iterations"][0]["measured_apart"][0]["values"] == {"cda_m2": 0.0206}
    assert view["iterations"][0]["measured_apart"][0]["units"] == {"cda_m2": "m^2"}
    assert diagnosis["recommendation"]["add"] == ["resistance.whisker_spray"]

    before = client.get("/api/v1/studies").json()["studies"]
    r = client.post("/api/v1/studies", json={"hull_id": hull_id, "kind": "resistance", "measurements_csv": csv_text,
                                            "conditions": {**cond, "measured_effects": {
                                                "resistance.air_drag": {"cda_m2": -1.0}}}})
    _problem(r, 422, "conditions.measured_effects.resistance.air_drag.cda_m2", "within")
    assert client.get("/api/v1/studies").json()["studies"] == before
