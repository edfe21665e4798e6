"""The Celery tasks: run a job by id, and run one part of a fanned-out job by (job id, index).

All the work is in :mod:`hullab.jobs.service`.
"""

from __future__ import annotations

import logging

from celery import Celery, Task, signals
from kombu.transport.sqlalchemy import Channel

from hullab.db.session import database_for
from hullab.jobs import service
from hullab.jobs.queue import RUN_JOB_TASK, RUN_PART_TASK, enqueue_part

log = logging.getLogger(__name__)


def run_job(task: Task, job_id: str) -> str:
    # The app's config names the job database, so one process can serve several apps (tests).
    database = database_for(task.app.conf["hullab_database_url"])

    return service.execute(job_id, database.sessionmaker,
                           enqueue_part=lambda parent_id, index: enqueue_part(task.app, parent_id, index))


def run_part(task: Task, job_id: str, index: int) -> str:
    database = database_for(task.app.conf["hullab_database_url"])
    return service.execute_part(job_id, int(index), database.sessionmaker)


def _fresh_broker_engines_in_child(**_kwargs) -> None:
    """A prefork child publishes part tasks; with the embedded SQLite broker kombu keeps its
    engines in a class-level dict, which a child forked after the parent connected would share.
    Drop the inherited pooled connections (without closing the parent's) so the child opens its
    own, as :mod:`hullab.db.session` does for the job database."""
    engines = list(getattr(Channel, "_engines", {}).values())
    for engine, _session_factory in engines:
        try:
            engine.dispose(close=False)
        except Exception:  # never stop a child from starting over this
            log.warning("could not reset an inherited broker engine", exc_info=True)


def register_tasks(app: Celery) -> None:
    app.task(name=RUN_JOB_TASK, bind=True)(run_job)
    app.task(name=RUN_PART_TASK, bind=True)(run_part)
    signals.worker_process_init.connect(_fresh_broker_engines_in_child, weak=False,
                                        dispatch_uid="hullab-fresh-broker-engines")
