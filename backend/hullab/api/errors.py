"""Every error is ``application/problem+json`` (RFC 9457) whose ``detail`` names field and reason.

Bad input is 4xx, never 500; an unexpected exception is logged with its traceback and answered
with a 500 problem that contains none.
"""

from __future__ import annotations

import logging
from http import HTTPStatus

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from hullab.services.errors import TRANSLATED, ServiceError, translated

log = logging.getLogger(__name__)

PROBLEM_JSON = "application/problem+json"

#: Request parts that FastAPI puts first in ``loc``; the field path alone is what users know.
_LOC_PREFIXES = {"body", "query", "path", "header", "cookie", "form"}


#: An error never echoes more of the input than this (a 10 MB id is not sent back twice).
MAX_DETAIL_CHARS = 2000
MAX_MESSAGE_CHARS = 500


def excerpt(text: str, limit: int) -> str:
    if len(text) <= limit:
        return text
    return f"{text[:limit]}… ({len(text) - limit} more characters)"


def _bounded(entry: dict) -> dict:
    return {k: excerpt(v, MAX_MESSAGE_CHARS) if isinstance(v, str) else v for k, v in entry.items()}


#: Raise from a route to answer with a problem document (the services' error, mapped once below).
Problem = ServiceError


def problem_response(status: int, detail: str, *, title: str | None = None,
                     errors: list[tuple[str, str]] | None = None,
                     headers: dict[str, str] | None = None, entries: list[dict] | None = None) -> JSONResponse:
    """``entries`` (each {loc, msg, ...}) stand for ``errors`` when they say more than loc and msg."""
    body: dict = {"type": "about:blank", "title": title or HTTPStatus(status).phrase,
                  "status": status, "detail": excerpt(detail, MAX_DETAIL_CHARS)}
    if entries:
        body["errors"] = [_bounded(e) for e in entries[:100]]
    elif errors:
        body["errors"] = [_bounded({"loc": loc, "msg": msg}) for loc, msg in errors[:100]]
    return JSONResponse(body, status_code=status, media_type=PROBLEM_JSON, headers=headers)


def field_errors(status: int, errors: list[tuple[str, str]], title: str) -> JSONResponse:
    return problem_response(status, "; ".join(f"{loc}: {msg}" for loc, msg in errors),
                            title=title, errors=errors)


def _loc_path(loc: tuple | list) -> str:
    parts = [str(p) for p in loc]
    if parts and parts[0] in _LOC_PREFIXES:
        parts = parts[1:]
    return ".".join(parts) or "body"


async def _on_validation_error(_request: Request, exc: RequestValidationError) -> JSONResponse:
    errors = exc.errors()
    if any(e.get("type") == "json_invalid" for e in errors):
        reason = next(e for e in errors if e.get("type") == "json_invalid").get("ctx", {})
        return problem_response(400, f"malformed JSON: {reason.get('error', 'cannot be parsed')}",
                                title="Malformed JSON")
    pairs = [(_loc_path(e["loc"]), e["msg"]) for e in errors]
    return field_errors(422, pairs, "Invalid request")


async def _on_problem(_request: Request, exc: ServiceError) -> JSONResponse:
    return problem_response(exc.status, exc.detail, title=exc.title, errors=exc.errors,
                            headers=exc.headers, entries=exc.entries)


async def _on_translated(request: Request, exc: Exception) -> JSONResponse:
    return await _on_problem(request, translated(exc))


async def _on_http_exception(_request: Request, exc: StarletteHTTPException) -> JSONResponse:
    detail = exc.detail if isinstance(exc.detail, str) else HTTPStatus(exc.status_code).phrase
    return problem_response(exc.status_code, detail, headers=getattr(exc, "headers", None))


async def _on_unexpected(request: Request, exc: Exception) -> JSONResponse:
    log.exception("unhandled error on %s %s", request.method, request.url.path)
    return problem_response(500, "internal server error; the details are in the server log")


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _on_validation_error)
    app.add_exception_handler(ServiceError, _on_problem)
    for error_type in TRANSLATED:
        app.add_exception_handler(error_type, _on_translated)
    app.add_exception_handler(StarletteHTTPException, _on_http_exception)
    app.add_exception_handler(Exception, _on_unexpected)


_PROBLEM_SCHEMA = {
    "type": "object",
    "required": ["type", "title", "status", "detail"],
    "properties": {
        "type": {"type": "string"},
        "title": {"type": "string"},
        "status": {"type": "integer"},
        "detail": {"type": "string"},
        "errors": {"type": "array", "items": {
            "type": "object", "required": ["loc", "msg"],
            "properties": {"loc": {"type": "string"}, "msg": {"type": "string"}}}},
    },
}

#: For ``FastAPI(responses=...)``: documents the problem responses every route may give.
PROBLEM_RESPONSES = {
    status: {"description": HTTPStatus(status).phrase,
             "content": {PROBLEM_JSON: {"schema": _PROBLEM_SCHEMA}}}
    for status in (400, 401, 403, 404, 409, 413, 415, 422, 500, 503)
}
