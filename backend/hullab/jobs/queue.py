"""Celery configuration shared by the API (which only sends) and the worker (which consumes).

Results live in the job table, so Celery needs no result backend. Tasks are acknowledged late
so that a worker killed mid-job leaves the message for another worker; the job service makes
re-execution harmless.
"""

from __future__ import annotations

from typing import Any

from celery import Celery

from hullab.config import Settings, seconds_from_env

RUN_JOB_TASK = "hullab.run_job"
#: One part of a fanned-out job; sent by workers (a job's fan-out) and by recovery.
RUN_PART_TASK = "hullab.run_part"
#: Seconds after which a broker hands a delivered but unacknowledged message out again (its
#: worker died holding it); ``HULLAB_VISIBILITY_TIMEOUT_S``. A duplicate of a live run is
#: harmless: the job's lease turns it away.
VISIBILITY_ENV = "HULLAB_VISIBILITY_TIMEOUT_S"
DEFAULT_VISIBILITY_TIMEOUT_S = 60.0


def visibility_timeout_s() -> float:
    return seconds_from_env(VISIBILITY_ENV, DEFAULT_VISIBILITY_TIMEOUT_S)
SQLA_PREFIX = "sqla+"


def celery_config(settings: Settings) -> dict[str, Any]:
    config: dict[str, Any] = {
        "broker_url": settings.broker_url,
        "task_acks_late": True,
        "task_reject_on_worker_lost": False,
        "worker_prefetch_multiplier": 1,
        "task_ignore_result": True,
        "task_serializer": "json",
        "accept_content": ["json"],
        "broker_connection_retry_on_startup": True,
        # The worker's tasks find the job database here (no global settings object needed).
        "hullab_database_url": settings.database_url,
    }
    if settings.broker_url.startswith(SQLA_PREFIX):
        # Same kombu transport, faster polling and SQLite tuned for two processes; an explicit
        # transport class needs the bare SQLAlchemy URL.
        config["broker_url"] = settings.broker_url[len(SQLA_PREFIX):]
        config["broker_transport"] = "hullab.jobs.sqla_transport:Transport"  # redelivers by itself
    else:
        config["broker_transport_options"] = {"visibility_timeout": settings.visibility_timeout_s}
    return config


def create_sender(settings: Settings) -> Celery:
    """A Celery app that only publishes ``hullab.run_job`` by name (no worker code imported)."""
    app = Celery("hullab-api", set_as_current=False)
    app.conf.update(celery_config(settings))
    return app


def enqueue_job(app: Celery, job_id: str) -> str:
    """Publish the job; the Celery task id is the job id, so the row knows it before sending."""
    app.send_task(RUN_JOB_TASK, args=[job_id], task_id=job_id)
    return job_id


def part_task_id(job_id: str, index: int) -> str:
    return f"{job_id}:{index}"


def enqueue_part(app: Celery, job_id: str, index: int) -> None:
    app.send_task(RUN_PART_TASK, args=[job_id, index], task_id=part_task_id(job_id, index))
