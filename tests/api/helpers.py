"""Jobs through the REST API in tests: submit, run to success, and the refusal contract.

One place for what every job test checks on the way (202 Accepted on submit, a succeeded job
before its result is read, a refused request that stores nothing), so the tests state only
their physics and contract checks.
"""

from __future__ import annotations

from fastapi.testclient import TestClient

from tests.conftest import wait_for_job


def submit_job(client: TestClient, kind: str, params: dict) -> dict:
    """POST /jobs; asserts 202 Accepted and returns the submission (``job_id``, ``reused``)."""
    r = client.post("/api/v1/jobs", json={"kind": kind, "params": params})
    assert r.status_code == 202, r.text
    return r.json()


def wait_succeeded(client: TestClient, job_id: str, timeout_s: float = 20.0) -> dict:
    """Wait for the job and assert that it succeeded; returns the job document."""
    job = wait_for_job(client, job_id, timeout_s=timeout_s)
    assert job["status"] == "succeeded", job["error"]
    return job


def run_job(client: TestClient, kind: str, params: dict, timeout_s: float = 20.0) -> dict:
    """Submit a job and wait until it succeeded; returns the job document."""
    return wait_succeeded(client, submit_job(client, kind, params)["job_id"], timeout_s)


def mutated(params: dict, mutate) -> dict:
    """``params`` after ``mutate(params)`` (the bad-params tests' lambdas change them in place)."""
    mutate(params)
    return params


def assert_params_refused(client: TestClient, kind: str, params: dict, field: str) -> None:
    """Bad params: a 4xx problem+json whose detail names ``field``; no job row is stored."""
    before = client.get("/api/v1/jobs").json()
    r = client.post("/api/v1/jobs", json={"kind": kind, "params": params})
    assert 400 <= r.status_code < 500, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert field in r.json()["detail"], r.json()["detail"]
    assert client.get("/api/v1/jobs").json() == before
