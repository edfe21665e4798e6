"""Jobs API with a real (in-thread) Celery worker: submit, progress, result JSON/CSV, reuse."""

from __future__ import annotations

import csv
import io

from hullab.db.models import HullRecord

from tests.conftest import box_hull, wait_for_job


def submit(client, **params):
    r = client.post("/api/v1/jobs", json={"kind": "sleep_test", "params": params})
    assert r.status_code == 202, r.text
    return r.json()


def test_job_runs_to_success_and_serves_json_and_csv(client, stored_hull_id):
    submitted = submit(client, hull_id=stored_hull_id, steps=4)
    assert submitted["status"] == "queued" and submitted["reused"] is False
    job = wait_for_job(client, submitted["job_id"])
    assert job["status"] == "succeeded", job
    assert job["progress"] == 1.0 and job["error"] is None
    assert job["result"]["hull_length_m"] == 10.0
    assert job["params"]["hull_id"] == stored_hull_id
    assert job["started_at"] and job["finished_at"]

    as_json = client.get(f"/api/v1/jobs/{job['job_id']}/result.json")
    assert as_json.status_code == 200 and as_json.json() == job["result"]
    as_csv = client.get(f"/api/v1/jobs/{job['job_id']}/result.csv")
    assert as_csv.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(as_csv.text)))
    assert [r["square"] for r in rows] == ["0.0", "1.0", "4.0", "9.0"]


def test_identical_params_reuse_the_stored_result(client, stored_hull_id):
    first = submit(client, hull_id=stored_hull_id)
    wait_for_job(client, first["job_id"])
    again = submit(client, hull_id=stored_hull_id)
    assert {k: again[k] for k in ("job_id", "status", "reused")} == \
        {"job_id": first["job_id"], "status": "succeeded", "reused": True}
    assert "warning" not in again  # a reused result waits for no worker
    other = submit(client, hull_id=stored_hull_id, tag="different")
    assert other["reused"] is False and other["job_id"] != first["job_id"]


def test_changed_hull_geometry_is_not_reused(client, database, stored_hull_id):
    """Same id, new content (e.g. deleted and re-created): the hull's content hash differs."""
    first = submit(client, hull_id=stored_hull_id)
    wait_for_job(client, first["job_id"])
    with database.session() as session:
        record = session.get(HullRecord, stored_hull_id)
        longer = box_hull(length=12.0)
        from hullab.db.hulls import hull_geometry
        from hullab.contracts.jsonsafe import sha256_hex
        record.geometry = hull_geometry(longer)
        record.content_hash = sha256_hex(record.geometry)
        session.commit()
    again = submit(client, hull_id=stored_hull_id)
    assert again["reused"] is False
    assert wait_for_job(client, again["job_id"])["result"]["hull_length_m"] == 12.0


def test_failing_job_reports_message_without_traceback(client):
    job = wait_for_job(client, submit(client, fail=True)["job_id"])
    assert job["status"] == "failed"
    assert job["error"] == "fail: asked to fail"
    assert "Traceback" not in job["error"]
    r = client.get(f"/api/v1/jobs/{job['job_id']}/result.json")
    assert r.status_code == 409 and r.headers["content-type"] == "application/problem+json"
    # a failed job is not reused: resubmitting tries again
    assert submit(client, fail=True)["reused"] is False


def test_nan_in_a_result_is_stored_and_served_as_null(client):
    job = wait_for_job(client, submit(client, emit_nan=True, steps=2)["job_id"])
    assert job["result"]["maybe_nan"] == [None, None]
    assert "NaN" not in client.get(f"/api/v1/jobs/{job['job_id']}").text
    assert "NaN" not in client.get(f"/api/v1/jobs/{job['job_id']}/result.json").text


def test_progress_is_observed_between_zero_and_one(client):
    job_id = submit(client, steps=10, delay_s=0.1)["job_id"]
    seen = set()
    while (job := client.get(f"/api/v1/jobs/{job_id}").json())["status"] not in ("succeeded", "failed"):
        seen.add(job["progress"])
    assert job["status"] == "succeeded"
    assert any(0.0 < p < 1.0 for p in seen), seen


def test_result_of_a_queued_job_is_409(client_without_worker):
    job_id = submit(client_without_worker, steps=1)["job_id"]
    job = client_without_worker.get(f"/api/v1/jobs/{job_id}").json()
    assert job["status"] == "queued" and job["result"] is None
    r = client_without_worker.get(f"/api/v1/jobs/{job_id}/result.csv")
    assert r.status_code == 409


def test_list_jobs_and_kinds(client):
    a = submit(client, tag="a")["job_id"]
    b = submit(client, tag="b")["job_id"]
    listed = client.get("/api/v1/jobs", params={"kind": "sleep_test", "limit": 10}).json()["jobs"]
    assert {a, b} <= {j["job_id"] for j in listed}
    assert "result" not in listed[0]
    assert client.get("/api/v1/jobs", params={"kind": "nothing"}).json()["jobs"] == []
    kinds = {k["name"]: k for k in client.get("/api/v1/kinds").json()["kinds"]}
    assert "steps" in kinds["sleep_test"]["params_schema"]["properties"]


def test_health_reports_database_and_worker(client, database):
    response = client.get("/api/v1/health")
    health = response.json()
    assert response.status_code == 503  # not ready until a worker beats
    assert health["database"] == "ok" and health["worker"] == "unavailable"
    assert health["status"] == "degraded"
    # the in-thread test worker sends no worker_ready signal; beat on its behalf
    from hullab_worker.heartbeat import beat_once
    beat_once(database.url, "test-worker")
    health = client.get("/api/v1/health").json()
    assert (health["status"], health["database"], health["worker"]) == ("ok", "ok", "ok")
    assert health["worker_last_seen"]


def test_a_running_job_is_cancelled_and_a_finished_one_is_409(client):
    """POST /jobs/{id}/cancel (issue 12): a running 10 s job ends failed with "cancelled on
    request" at once and stores no result, even once its worker has stopped; cancelling again is
    409; an unknown id is 404."""
    import time

    job_id = submit(client, steps=200, delay_s=0.05, tag="cancel-me")["job_id"]
    deadline = time.monotonic() + 20
    while client.get(f"/api/v1/jobs/{job_id}").json()["status"] != "running" and time.monotonic() < deadline:
        time.sleep(0.05)
    r = client.post(f"/api/v1/jobs/{job_id}/cancel")
    assert r.status_code == 200, r.text
    assert (r.json()["status"], r.json()["error"]) == ("failed", "cancelled on request")
    time.sleep(2.5)  # the worker's lease notices at its next beat and drops the run
    job = client.get(f"/api/v1/jobs/{job_id}").json()
    assert (job["status"], job["result"]) == ("failed", None)
    again = client.post(f"/api/v1/jobs/{job_id}/cancel")
    assert again.status_code == 409 and "already failed" in again.json()["detail"]
    assert client.post("/api/v1/jobs/no-such-job/cancel").status_code == 404
    assert client.post(f"/api/v1/jobs/{'x' * 100}/cancel").status_code == 422


def test_a_job_submitted_while_no_worker_is_alive_says_so(client):
    """No worker heartbeat in the database (the in-thread test worker writes none): the job is
    accepted (202) with worker "unavailable" and a warning that it waits in the queue."""
    submitted = submit(client, tag="no-worker")
    assert submitted["worker"] == "unavailable"
    assert "no worker is running" in submitted["warning"]
