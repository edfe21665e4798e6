"""Is the database reachable, and has a worker beaten recently?"""

from __future__ import annotations

import logging
from collections.abc import Callable
from datetime import timedelta

from sqlalchemy import func, select, text

from hullab.db.base import utcnow
from hullab.db.models import WorkerHeartbeat, as_utc
from hullab.db.session import Database

log = logging.getLogger(__name__)

#: Three missed beats (at 5 s) and the worker counts as gone.
WORKER_STALE_AFTER = timedelta(seconds=15)


def worker_alive(database: Database) -> bool:
    """Has a worker beaten within the last 15 s? (False when the database does not answer.)"""
    try:
        with database.session(read_only=True) as session:  # no write lock: this runs with every submission
            last_beat = as_utc(session.scalar(select(func.max(WorkerHeartbeat.last_seen))))
    except Exception:
        return False
    return last_beat is not None and utcnow() - last_beat < WORKER_STALE_AFTER


def _workers(session) -> list[dict]:
    now = utcnow()
    rows = session.execute(select(WorkerHeartbeat.hostname, WorkerHeartbeat.pid, WorkerHeartbeat.last_seen)
                           .order_by(WorkerHeartbeat.last_seen.desc()).limit(50)).all()
    return [{"name": name, "pid": pid, "last_seen": as_utc(seen).isoformat(),
             "alive": now - as_utc(seen) < WORKER_STALE_AFTER} for name, pid, seen in rows]


def status(database: Database, broker_check: Callable[[], None] | None = None) -> dict:
    """``status`` ``ok`` when the database answers and a worker beat within the last 15 s, else
    ``degraded``; each part's state (api, database, broker, worker), the live workers and the
    last beat. ``broker_check`` raises if the broker cannot be reached (None: not checked)."""
    try:
        with database.session(read_only=True) as session:
            session.execute(text("SELECT 1"))
            last_beat = as_utc(session.scalar(select(func.max(WorkerHeartbeat.last_seen))))
            workers = _workers(session)
        database_state = "ok"
    except Exception:
        log.warning("health: database check failed", exc_info=True)
        database_state, last_beat, workers = "unavailable", None, []
    broker_state = "not checked"
    if broker_check is not None:
        try:
            broker_check()
            broker_state = "ok"
        except Exception as exc:
            log.warning("health: broker check failed: %s", exc)
            broker_state = "unavailable"
    worker_state = "ok" if last_beat is not None and utcnow() - last_beat < WORKER_STALE_AFTER else "unavailable"
    ready = database_state == worker_state == "ok" and broker_state != "unavailable"
    return {"status": "ok" if ready else "degraded", "api": "ok", "database": database_state,
            "broker": broker_state, "worker": worker_state,
            "worker_last_seen": last_beat.isoformat() if last_beat else None,
            "live_workers": sum(w["alive"] for w in workers), "workers": workers}
