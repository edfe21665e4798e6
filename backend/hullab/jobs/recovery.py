"""Recovery of work a dead worker left behind, and cancellation.

The job table is the source of truth, whatever the broker: a job or part still ``running``
whose lease (:mod:`.lease`) has not beaten for :func:`~.lease.stale_after_s` belongs to a run
that died (SIGKILL, out of memory, a server stopped mid-job). :func:`recover` puts it back in
the queue and publishes it again, or, after :data:`~.lease.MAX_ATTEMPTS` runs that all died,
fails it with a reason. A combine whose run died is handed to a redelivery of its part. Each
step is a conditional UPDATE, so two recoverers running at once (workers, the API at start)
act once. Workers call it with every heartbeat; the API once at startup.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

from sqlalchemy import select, update
from sqlalchemy.orm import Session, sessionmaker

from hullab.db.base import utcnow
from hullab.db.models import Job, JobPart, JobStatus, PartStatus

from .lease import MAX_ATTEMPTS, stale_before
from .service import COMBINING_PREFIX, died_too_often

log = logging.getLogger(__name__)

CANCELLED = "cancelled on request"


def _orphaned(model):
    return (model.status == JobStatus.running.value) & (
        model.heartbeat_at.is_(None) | (model.heartbeat_at < stale_before()))


def recover(sessions: sessionmaker, enqueue_job: Callable[[str], object],
            enqueue_part: Callable[[str, int], object]) -> dict[str, int]:
    """Requeue or fail every orphaned job and part; returns counts by what was done."""
    counts = {"requeued": 0, "failed": 0, "parts_requeued": 0, "parts_failed": 0, "combines": 0}
    for job_id, attempts in _rows(sessions, select(Job.id, Job.attempts).where(Job.parts_total.is_(None),
                                                                                 _orphaned(Job))):
        if attempts >= MAX_ATTEMPTS:
            if _update(sessions, update(Job).where(Job.id == job_id, Job.parts_total.is_(None), _orphaned(Job))
                       .values(status=JobStatus.failed.value, error=died_too_often(attempts), message="failed",
                               claim=None, finished_at=utcnow())):
                counts["failed"] += 1
                log.warning("job %s failed: its worker died in each of %d runs", job_id, attempts)
        elif _update(sessions, update(Job).where(Job.id == job_id, Job.parts_total.is_(None), _orphaned(Job))
                     .values(status=JobStatus.queued.value, claim=None, progress=0.0,
                             message=f"requeued: the worker running it stopped (run {attempts} of {MAX_ATTEMPTS})")):
            counts["requeued"] += 1
            log.warning("job %s requeued: its worker stopped during run %d", job_id, attempts)
            _publish(enqueue_job, job_id)

    running_parents = select(Job.id).where(Job.status == JobStatus.running.value, Job.parts_total.is_not(None))
    for job_id, index, attempts, total in _rows(sessions, select(
            JobPart.job_id, JobPart.index, JobPart.attempts, Job.parts_total).join(Job, Job.id == JobPart.job_id)
            .where(JobPart.job_id.in_(running_parents), _orphaned(JobPart))):
        where = [JobPart.job_id == job_id, JobPart.index == index, _orphaned(JobPart)]
        if attempts >= MAX_ATTEMPTS:
            if _update(sessions, update(JobPart).where(*where).values(
                    status=PartStatus.failed.value, error=died_too_often(attempts), claim=None, finished_at=utcnow())):
                _update(sessions, update(Job).where(Job.id == job_id, Job.status == JobStatus.running.value)
                        .values(status=JobStatus.failed.value, message="failed", finished_at=utcnow(),
                                error=f"part {index + 1} of {total}: {died_too_often(attempts)}"))
                counts["parts_failed"] += 1
        elif _update(sessions, update(JobPart).where(*where).values(status=PartStatus.queued.value, claim=None)):
            counts["parts_requeued"] += 1
            log.warning("part %d of job %s requeued: its worker stopped", index, job_id)
            _publish(lambda j: enqueue_part(j, index), job_id)

    # A combine whose run died: the claiming part has succeeded and its lease went stale.
    for job_id, message in _rows(sessions, select(Job.id, Job.message).where(
            Job.status == JobStatus.running.value, Job.parts_total.is_not(None),
            Job.message.startswith(COMBINING_PREFIX, autoescape=True))):
        index = _claiming_part(message)
        stale = _rows(sessions, select(JobPart.index).where(
            JobPart.job_id == job_id, JobPart.index == index, JobPart.status == PartStatus.succeeded.value,
            JobPart.heartbeat_at.is_(None) | (JobPart.heartbeat_at < stale_before())))
        if index is not None and stale:
            counts["combines"] += 1
            _publish(lambda j: enqueue_part(j, index), job_id)
    return counts


def cancel(session: Session, job_id: str) -> bool:
    """Fail a queued or running job as cancelled; its run (if any) loses its lease and stops at
    its next progress report, storing nothing. False if the job had already finished."""
    now = utcnow()
    done = session.execute(update(Job).where(
        Job.id == job_id, Job.status.in_([JobStatus.queued.value, JobStatus.running.value]))
        .values(status=JobStatus.failed.value, error=CANCELLED, message="cancelled", claim=None, finished_at=now)
        .execution_options(synchronize_session=False)).rowcount > 0
    if done:
        session.execute(update(JobPart).where(
            JobPart.job_id == job_id, JobPart.status.in_([PartStatus.queued.value, PartStatus.running.value]))
            .values(status=PartStatus.skipped.value, claim=None, finished_at=now)
            .execution_options(synchronize_session=False))
    session.commit()
    return done


def _claiming_part(message: str) -> int | None:
    """The part index named by a combining message: "... (part 3 finished last)" -> 2."""
    try:
        return int(message.rsplit("(part ", 1)[1].split(" ", 1)[0]) - 1
    except (IndexError, ValueError):
        return None


def _rows(sessions: sessionmaker, statement) -> list:
    with sessions() as session:
        rows = list(session.execute(statement).all())
        session.commit()
    return rows


def _update(sessions: sessionmaker, statement) -> bool:
    with sessions() as session:
        changed = session.execute(statement.execution_options(synchronize_session=False)).rowcount
        session.commit()
    return changed > 0


def _publish(send: Callable[[str], object], job_id: str) -> None:
    try:
        send(job_id)
    except Exception:  # the row stays queued; the broker's redelivery or the next recovery sends it
        log.exception("could not publish recovered job %s", job_id)
