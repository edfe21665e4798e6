"""A new analysis added by the README's recipe (issue 11): physics function -> contract -> thin
kind; it is listed with both schemas, published in the OpenAPI document, runs as a job and its
result is checked against its model.

Reference: the wall-sided box of tests/conftest.py (L 10 m, B 2 m): displacement rho L B T and
KM_T = T/2 + B^2/(12 T), exact to 1e-9 (hydrostatics integrates the stations exactly).
"""

from __future__ import annotations

import pytest
from pydantic import BaseModel, Field

from hullab.contracts.base import STRICT, HullId
from hullab.contracts.results.base import Floats, ResultModel
from hullab.jobs.registry import JobContext, JobKind, register
from hullab.physics.constants import RHO_SEA
from hullab.physics.hydrostatics import hydrostatics
from tests.conftest import wait_for_job


# 1. the physics function (SI in and out)
def draft_table(hull, drafts_m: list[float]) -> dict[str, list[float]]:
    """Upright displacement [kg] and KM_T [m] at each draft [m], in sea water."""
    rows = [hydrostatics(hull, t) for t in drafts_m]
    return {"draft_m": list(drafts_m), "displacement_kg": [r.displacement_kg for r in rows],
            "kmt_m": [r.kmt_m for r in rows]}


# 2. its contract
class DraftTableParams(BaseModel):
    model_config = STRICT
    hull_id: HullId
    drafts_m: list[float] = Field(min_length=1, max_length=50, description="even-keel drafts [m]")


class DraftTableResult(ResultModel):
    draft_m: Floats = Field(description="[m]")
    displacement_kg: Floats = Field(description="[kg], sea water")
    kmt_m: Floats = Field(description="transverse metacentre above the baseline [m]")
    units: dict[str, str]


# 3. the thin kind
def run(p: DraftTableParams, ctx: JobContext) -> dict:
    return {**draft_table(ctx.hull(p.hull_id), p.drafts_m),
            "units": {"draft_m": "m", "displacement_kg": "kg", "kmt_m": "m"}}


register(JobKind(name="recipe_draft_table", title="Draft table (README recipe)", params_model=DraftTableParams,
                 result_model=DraftTableResult, run=run))


def test_recipe_kind_is_published_and_runs(client, stored_hull_id):
    kinds = {k["name"]: k for k in client.get("/api/v1/kinds").json()["kinds"]}
    assert kinds["recipe_draft_table"]["result_model"] == "DraftTableResult"
    assert "drafts_m" in kinds["recipe_draft_table"]["params_schema"]["properties"]
    assert "DraftTableResult" in client.get("/openapi.json").json()["components"]["schemas"]
    job_id = client.post("/api/v1/jobs", json={"kind": "recipe_draft_table",
                                               "params": {"hull_id": stored_hull_id, "drafts_m": [0.4, 0.5]}}
                         ).json()["job_id"]
    job = wait_for_job(client, job_id)
    assert job["status"] == "succeeded", job["error"]
    res = job["result"]
    for t, disp, km in zip(res["draft_m"], res["displacement_kg"], res["kmt_m"]):
        assert disp == pytest.approx(RHO_SEA * 10.0 * 2.0 * t, rel=1e-9)
        assert km == pytest.approx(t / 2 + 2.0**2 / (12 * t), rel=1e-9)
    bad = client.post("/api/v1/jobs", json={"kind": "recipe_draft_table",
                                            "params": {"hull_id": stored_hull_id, "drafts_m": []}})
    assert bad.status_code == 422 and "params.drafts_m" in bad.json()["detail"]
