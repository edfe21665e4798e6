"""``GET /api/v1/health``: is the database reachable, and has a worker beaten recently?"""

from __future__ import annotations

from fastapi import APIRouter, Response

from hullab.services import health as service

from ..deps import DatabaseDep

router = APIRouter(tags=["health"])


@router.get("/health", responses={503: {"description": "database or worker not ready"}})
def health(database: DatabaseDep, response: Response) -> dict:
    """``status`` is ``ok`` (200) when the database answers and a worker beat within the last
    15 s; otherwise ``degraded`` with 503, so ``curl -f`` and load balancers wait for both."""
    out = service.status(database)
    if out["status"] != "ok":
        response.status_code = 503
    return out
