"""What a hull report shows: the newest succeeded job of each analysis on the hull, as the caller
may see it."""

from __future__ import annotations

from sqlalchemy import select
from sqlalchemy.orm import Session

from hullab.db.models import Job, JobStatus

from .. import access
from ..jobs import view as job_view


def latest_jobs(session: Session, hull_id: int, kinds: list[str]) -> dict[str, dict]:
    out = {}
    for kind in kinds:
        job = session.scalars(select(Job).where(Job.kind == kind, Job.status == JobStatus.succeeded.value,
                                                Job.params["hull_id"].as_integer() == hull_id,
                                                access.visible_clause(Job))
                              .order_by(Job.finished_at.desc()).limit(1)).first()
        if job is not None:
            out[kind] = job_view(job)
    return out
