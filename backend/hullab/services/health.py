"""Is the database reachable, and has a worker beaten recently?"""

from __future__ import annotations

import logging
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
        with database.session() as session:
            last_beat = as_utc(session.scalar(select(func.max(WorkerHeartbeat.last_seen))))
    except Exception:
        return False
    return last_beat is not None and utcnow() - last_beat < WORKER_STALE_AFTER


def status(database: Database) -> dict:
    """``status`` ``ok`` when the database answers and a worker beat within the last 15 s, else
    ``degraded``; each part's state and the last beat."""
    try:
        with database.session() as session:
            session.execute(text("SELECT 1"))
            last_beat = as_utc(session.scalar(select(func.max(WorkerHeartbeat.last_seen))))
        database_state = "ok"
    except Exception:
        log.warning("health: database check failed", exc_info=True)
        database_state, last_beat = "unavailable", None
    worker_state = "ok" if last_beat is not None and utcnow() - last_beat < WORKER_STALE_AFTER else "unavailable"
    ready = database_state == worker_state == "ok"
    return {"status": "ok" if ready else "degraded", "database": database_state, "worker": worker_state,
            "worker_last_seen": last_beat.isoformat() if last_beat else None}
