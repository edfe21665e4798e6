"""``GET /api/v1/health``: is the database reachable, and has a worker beaten recently?"""

from __future__ import annotations

import threading
import time

from fastapi import APIRouter, Request, Response

from hullab.services import health as service

from ..deps import DatabaseDep

router = APIRouter(tags=["health"])


@router.get("/health", responses={503: {"description": "database or worker not ready"}})
def health(database: DatabaseDep, request: Request, response: Response) -> dict:
    """``status`` is ``ok`` (200) when the database and the broker answer and a worker beat
    within the last 15 s; otherwise ``degraded`` with 503, so ``curl -f`` and load balancers
    wait for all three. ``api``, ``database``, ``broker``, ``worker`` give each part's state,
    ``workers`` each worker's last beat and ``live_workers`` how many beat recently."""
    out = service.status(database, broker_check=_broker_check(request))
    if out["status"] != "ok":
        response.status_code = 503
    return out


BROKER_CHECK_EVERY_S = 5.0


def _broker_check(request: Request):
    """Connect to the broker (2 s at most), at most every 5 s and by one request at a time (the
    dashboard polls health; under load 50 requests at once each opened a broker connection);
    None when the app sends no messages itself (tests with an in-process queue)."""
    state = request.app.state
    sender = getattr(state, "celery_sender", None)
    if sender is None:
        return None
    if not hasattr(state, "broker_check_lock"):
        state.broker_check_lock = threading.Lock()
    lock = state.broker_check_lock

    def check() -> None:
        last_at, last_error = getattr(state, "broker_checked", (-1e9, None))
        if time.monotonic() - last_at >= BROKER_CHECK_EVERY_S and lock.acquire(blocking=last_at < 0):
            try:  # the first check of all waits for its answer; later ones use the last while one runs
                with sender.connection_for_write() as connection:
                    connection.ensure_connection(max_retries=0, timeout=2)
                last_error = None
            except Exception as exc:
                last_error = exc
            finally:
                state.broker_checked = (time.monotonic(), last_error)
                lock.release()
        last_error = getattr(state, "broker_checked", (0, last_error))[1]
        if last_error is not None:
            raise last_error

    return check

