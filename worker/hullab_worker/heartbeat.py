"""Worker liveness, written to the database (the SQLite broker has no remote control to ping).

On ``worker_ready`` a daemon thread upserts this worker's row every few seconds; on
``worker_shutdown`` the row is deleted. The API's health check reads the newest row. Each beat
also recovers what dead workers left running (:func:`hullab.jobs.recovery.recover`).
"""

from __future__ import annotations

import logging
import os
import socket
import threading

from celery import Celery, signals

from hullab.db.base import utcnow
from hullab.db.models import WorkerHeartbeat
from hullab.db.session import database_for
from hullab.jobs.queue import enqueue_job, enqueue_part
from hullab.jobs.recovery import recover

log = logging.getLogger(__name__)

HEARTBEAT_INTERVAL_S = 5.0


def worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def beat_once(database_url: str, name: str) -> None:
    with database_for(database_url).session() as session:
        row = session.get(WorkerHeartbeat, name)
        if row is None:
            session.add(WorkerHeartbeat(hostname=name, pid=os.getpid(), last_seen=utcnow()))
        else:
            row.last_seen = utcnow()
        session.commit()


def forget(database_url: str, name: str) -> None:
    with database_for(database_url).session() as session:
        row = session.get(WorkerHeartbeat, name)
        if row is not None:
            session.delete(row)
            session.commit()


def install(app: Celery) -> None:
    stop = threading.Event()
    name = worker_name()

    def loop(database_url: str) -> None:
        while not stop.is_set():
            try:
                beat_once(database_url, name)
                recover(database_for(database_url).sessionmaker, lambda job_id: enqueue_job(app, job_id),
                        lambda job_id, index: enqueue_part(app, job_id, index))
            except Exception:  # a missed beat is not worth killing the worker for
                log.warning("heartbeat failed", exc_info=True)
            stop.wait(HEARTBEAT_INTERVAL_S)

    def _started(sender=None, **_kwargs) -> None:
        if getattr(sender, "app", None) is not app:
            return
        threading.Thread(target=loop, args=(app.conf["hullab_database_url"],),
                         name="hullab-heartbeat", daemon=True).start()

    def _stopping(sender=None, **_kwargs) -> None:
        if getattr(sender, "app", None) is not app or stop.is_set():
            return
        stop.set()
        try:
            forget(app.conf["hullab_database_url"], name)
        except Exception:
            log.warning("could not remove heartbeat row", exc_info=True)

    signals.worker_ready.connect(_started, weak=False)
    signals.worker_shutdown.connect(_stopping, weak=False)
