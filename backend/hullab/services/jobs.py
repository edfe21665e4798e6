"""Jobs as use cases: submit (or reuse the stored identical one), read, list, results as JSON or
CSV, and the registered kinds with their params and result schemas."""

from __future__ import annotations

from typing import Any, Callable

from sqlalchemy.orm import Session

from hullab.db.models import Job, JobStatus, as_utc
from hullab.jobs import recovery, service
from hullab.jobs.registry import load_kinds, result_to_csv

from . import access
from .errors import ServiceError


def view(job: Job, *, with_result: bool = True) -> dict[str, Any]:
    out = {
        "job_id": job.id, "kind": job.kind, "status": job.status, "progress": job.progress,
        "message": job.message, "params": job.params, "error": job.error,
        "created_at": as_utc(job.created_at), "started_at": as_utc(job.started_at),
        "finished_at": as_utc(job.finished_at),
        # fanned-out jobs (e.g. susceptibility_map): Celery sub-tasks done / total, else null
        "parts": {"done": job.parts_done, "total": job.parts_total} if job.parts_total else None,
    }
    if with_result:
        out["result"] = job.result
    return out


def get(session: Session, job_id: str) -> Job:
    job = service.get_job(session, job_id)
    if job is None or not access.visible(job):
        raise ServiceError(404, f"job {job_id} does not exist", title="Job not found")
    return job


def succeeded(session: Session, job_id: str) -> Job:
    job = get(session, job_id)
    if job.status != JobStatus.succeeded.value:
        raise ServiceError(409, f"job {job_id} is {job.status}; its result exists only once it succeeded",
                           title="Result not available")
    return job


NO_WORKER = ("no worker is running: the job waits in the queue and starts when a worker does "
             "(GET /api/v1/health says when one is alive)")


def submit(session: Session, kind: str, params: dict, enqueue: Callable[[str], object],
           worker_alive: bool = True) -> dict:
    """Queue a job, or return the stored identical one (``reused``: true) without recomputing.
    While no worker is alive the job is still accepted (202), with ``warning`` saying so."""
    submission = submit_owned(session, kind, params, enqueue)
    out = {"job_id": submission.job.id, "status": submission.job.status, "reused": submission.reused,
           "worker": "ok" if worker_alive else "unavailable"}
    if not worker_alive and submission.job.status == JobStatus.queued.value:
        out["warning"] = NO_WORKER
    return out


def submit_owned(session: Session, kind: str, params: object, enqueue: Callable[[str], object]) -> service.Submission:
    """``service.submit`` for the current caller: the job is theirs, it may use only hulls they
    can read, and it reuses only their own (or, in open mode, unowned) results."""
    return service.submit(session, kind, params, enqueue, owner=access.owner_id(), can_read=access.visible)


def cancel(session: Session, job_id: str) -> dict:
    """Cancel a queued or running job (it ends ``failed``, error "cancelled on request"); 409 if
    it had already finished."""
    job = get(session, job_id)
    access.check_writable(job, f"job {job_id}")
    if not recovery.cancel(session, job_id):
        raise ServiceError(409, f"job {job_id} already {job.status}; only a queued or running job can be cancelled",
                           title="Job already finished")
    session.expire_all()
    return view(get(session, job_id), with_result=False)


def list_recent(session: Session, kind: str | None, limit: int) -> dict:
    jobs = service.list_jobs(session, kind, limit, where=access.visible_clause(Job))
    return {"jobs": [view(j, with_result=False) for j in jobs]}


def result_csv(job: Job) -> str:
    return result_to_csv(job.kind, job.result or {})


_KINDS_DOCUMENT: dict[tuple, dict] = {}


def kinds() -> dict:
    """Registered job kinds with the JSON Schema of their params and of their result; built once
    per set of registered kinds (building the schemas took ~60 ms a request)."""
    registered = sorted(load_kinds().values(), key=lambda k: k.name)
    key = tuple((k.name, id(k)) for k in registered)
    if key not in _KINDS_DOCUMENT:
        _KINDS_DOCUMENT.clear()
        _KINDS_DOCUMENT[key] = {"kinds": [
            {"name": k.name, "title": k.title, "params_schema": k.params_model.model_json_schema(),
             "result_schema": k.result_model.model_json_schema() if k.result_model is not None else None,
             "result_model": k.result_model.__name__ if k.result_model is not None else None}
            for k in registered]}
    return _KINDS_DOCUMENT[key]


def result_models() -> list:
    """Every kind's result model (for the OpenAPI document)."""
    return [k.result_model for k in load_kinds().values() if k.result_model is not None]
