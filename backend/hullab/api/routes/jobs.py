"""Jobs: submit (202), poll, download results as JSON or CSV; list the job kinds."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Path, Query, Request, Response
from pydantic import BaseModel, Field

from hullab.services import health
from hullab.services import jobs as service

from ..deps import DatabaseDep, SessionDep
from ..responses import SafeJSONResponse

router = APIRouter(tags=["jobs"])

JobId = Annotated[str, Path(max_length=64, description="the job's id (a UUID)")]


class SubmitJobRequest(BaseModel):
    kind: str = Field(description="one of GET /api/v1/kinds")
    params: dict[str, Any] = Field(default_factory=dict)


@router.post("/jobs", status_code=202)
def submit_job(body: SubmitJobRequest, request: Request, session: SessionDep, database: DatabaseDep) -> dict:
    """Queue a job, or return the stored identical one (``reused``: true) without recomputing.
    Accepted also while no worker is alive: then ``worker`` is ``unavailable`` and ``warning``
    says that the job waits in the queue until a worker starts."""
    alive = health.worker_alive(database)
    return service.submit(session, body.kind, body.params, request.app.state.enqueue, worker_alive=alive)


@router.post("/jobs/{job_id}/cancel")
def cancel_job(job_id: JobId, session: SessionDep) -> dict:
    """Cancel a queued or running job: it ends ``failed`` with error "cancelled on request", its
    worker stops at its next progress report and stores nothing. 409 if it already finished."""
    return service.cancel(session, job_id)


@router.get("/jobs")
def list_jobs(session: SessionDep, kind: str | None = None,
              limit: Annotated[int, Query(ge=1, le=500)] = 50) -> dict:
    return service.list_recent(session, kind, limit)


@router.get("/jobs/{job_id}")
def get_job(job_id: JobId, session: SessionDep) -> dict:
    return service.view(service.get(session, job_id))


@router.get("/jobs/{job_id}/result.json")
def get_job_result_json(job_id: JobId, session: SessionDep) -> Response:
    job = service.succeeded(session, job_id)
    return SafeJSONResponse(job.result or {}, headers={
        "Content-Disposition": f'attachment; filename="{job.kind}_{job.id}.json"'})


@router.get("/jobs/{job_id}/result.csv")
def get_job_result_csv(job_id: JobId, session: SessionDep) -> Response:
    job = service.succeeded(session, job_id)
    return Response(service.result_csv(job), media_type="text/csv; charset=utf-8",
                    headers={"Content-Disposition": f'attachment; filename="{job.kind}_{job.id}.csv"'})


@router.get("/kinds")
def list_kinds() -> dict:
    """Registered job kinds with the JSON Schema of their params and of their result (the
    result's is also in the OpenAPI document, under the kind's result model name)."""
    return service.kinds()
