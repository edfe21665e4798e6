"""Cancelling a running job from the dashboard (issue 12, POST /api/v1/jobs/{id}/cancel): the
progress card of a followed job has a Cancel button; pressed, the job ends failed "cancelled
on request", the card says so, and the worker is free for the next job within seconds.

Reference: the cancel contract of hullab/jobs/recovery.py (the run loses its lease and stops at
its next progress report, storing nothing).
"""

from __future__ import annotations

import time

import httpx
import pytest

from .conftest import assert_no_js_errors

pytestmark = pytest.mark.browser


def test_a_long_roll_simulation_is_cancelled_from_its_progress_card(page, base_url):
    hulls = httpx.get(f"{base_url}/api/v1/hulls", timeout=30).json()["hulls"]
    barge = next(h for h in hulls if h["name"].startswith("Box barge"))
    params = {"hull_id": barge["id"], "loading": {"draft_m": 1.5, "KG_m": 2.0, "kxx_m": 2.1, "kyy_m": 5.0},
              "model": "3dof", "duration_s": 3990.0, "dt_s": 0.01, "initial_roll_deg": 5.0, "output_dt_s": 1.0,
              "wave": {"type": "regular", "height_m": 1.0, "length_m": 40.0}}
    r = httpx.post(f"{base_url}/api/v1/jobs", json={"kind": "roll_simulation", "params": params}, timeout=30)
    assert r.status_code == 202, r.text
    job_id = r.json()["job_id"]
    page.goto(f"/#/hulls/{barge['id']}/roll/{job_id}")
    button = page.locator(".progress-card .job-cancel:visible").first
    button.wait_for(state="visible", timeout=60_000)
    deadline = time.monotonic() + 60
    while httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()["status"] != "running":
        assert time.monotonic() < deadline, "the simulation never started"
        time.sleep(0.2)
    button.click()
    page.wait_for_function("() => Array.from(document.querySelectorAll('.progress-card')).some("
                           "c => c.dataset.status === 'failed' && c.textContent.includes('cancelled'))",
                           timeout=30_000)
    job = httpx.get(f"{base_url}/api/v1/jobs/{job_id}", timeout=30).json()
    assert (job["status"], job["error"], job["result"]) == ("failed", "cancelled on request", None)
    assert page.locator(".progress-card .job-cancel:visible").count() == 0

    # the worker dropped the run: a small job after it finishes promptly
    quick = httpx.post(f"{base_url}/api/v1/jobs", json={"kind": "kn", "params": {
        "hull_id": barge["id"], "drafts_m": [1.234], "heels_deg": [10]}}, timeout=30).json()
    deadline = time.monotonic() + 30
    while httpx.get(f"{base_url}/api/v1/jobs/{quick['job_id']}", timeout=30).json()["status"] != "succeeded":
        assert time.monotonic() < deadline, "the worker is still busy with the cancelled simulation"
        time.sleep(0.2)
    assert_no_js_errors(page)
