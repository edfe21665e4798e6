"""The error a use case raises: an HTTP-like status, a detail that names field and reason, and
the field locations; the API answers it as a problem document (RFC 9457). ``entries`` are the
document's ``errors`` when they carry more than a location and a reason (a CSV's line and column,
a tank run's label)."""

from __future__ import annotations

from http import HTTPStatus

from hullab.jobs.service import JobInputError, QueueUnavailable
from hullab.physics.hull.types import HullError


class ServiceError(Exception):
    def __init__(self, status: int, detail: str, *, title: str | None = None,
                 errors: list[tuple[str, str]] | None = None, headers: dict[str, str] | None = None,
                 entries: list[dict] | None = None):
        super().__init__(detail)
        self.status = status
        self.detail = detail
        self.title = title or HTTPStatus(status).phrase
        self.errors = errors if errors is not None or entries is None else [(e["loc"], e["msg"]) for e in entries]
        self.headers = headers
        self.entries = entries


def invalid(errors: list[tuple[str, str]], title: str = "Invalid request") -> ServiceError:
    """A 422 listing every ``(location, reason)``."""
    return ServiceError(422, "; ".join(f"{loc}: {msg}" for loc, msg in errors), title=title, errors=errors)


def refused(entries: list[dict], title: str) -> ServiceError:
    """A 422 whose entries ({loc, msg, ...}) each name a location, a reason and what else locates it."""
    return ServiceError(422, "; ".join(f"{e['loc']}: {e['msg']}" for e in entries), title=title, entries=entries)


def validation_errors(exc) -> list[tuple[str, str]]:
    """A pydantic ValidationError's (location, reason) pairs, the location dotted ("body" for the root)."""
    return [(".".join(map(str, e["loc"])) or "body", e["msg"]) for e in exc.errors()]


#: The lower layers' refusals that reach the API as they are; :func:`translated` maps each.
TRANSLATED = (JobInputError, QueueUnavailable, HullError)


def translated(exc: Exception) -> ServiceError:
    """A job request refused (422 naming ``params.<field>``), a hull refused (422 naming its
    location), the broker unavailable (503)."""
    if isinstance(exc, JobInputError):
        return invalid(exc.errors, exc.title)
    if isinstance(exc, HullError):
        return invalid([(exc.location, exc.reason)], "Invalid hull")
    if isinstance(exc, QueueUnavailable):
        return ServiceError(503, "the job queue (broker) is unavailable; try again later")
    raise TypeError(f"no translation for {type(exc).__name__}")
