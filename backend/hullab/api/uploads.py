"""Reading request bodies under a size limit, and parsing multipart forms from the bytes read.

Content-Length is checked first (cheap, honest clients), then the bytes actually received
(chunked or lying clients), so an oversized upload is refused before it is parsed or stored.
"""

from __future__ import annotations

import json

from starlette.datastructures import FormData
from starlette.requests import Request

from hullab.contracts.jsonsafe import JSONRefused, load_json
from hullab.services.errors import invalid

from .errors import Problem

#: Room for multipart boundaries and the small text fields around the file.
MULTIPART_OVERHEAD_BYTES = 64 * 1024


def _too_large(limit: int) -> Problem:
    return Problem(413, f"file: upload exceeds the limit of {limit} bytes", title="Upload too large")


async def read_body(request: Request, file_limit: int) -> bytes:
    limit = file_limit + MULTIPART_OVERHEAD_BYTES
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > limit:
        raise _too_large(file_limit)
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > limit:
            raise _too_large(file_limit)
        chunks.append(chunk)
    return b"".join(chunks)


async def parse_form(request: Request, body: bytes) -> FormData:
    """Parse ``body`` as the request's multipart form (the stream was already consumed)."""
    sent = False

    async def replay() -> dict:
        nonlocal sent
        if sent:
            return {"type": "http.disconnect"}
        sent = True
        return {"type": "http.request", "body": body, "more_body": False}

    return await Request(request.scope, replay).form(max_files=1, max_fields=20)


def check_file_size(data: bytes, file_limit: int) -> None:
    if len(data) > file_limit:
        raise _too_large(file_limit)


def parse_json_object(body: bytes | str, field: str = "body") -> dict:
    """``body`` (a request body, or the JSON text of form field ``field``) as a JSON object."""
    try:
        value = load_json(body)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise Problem(400 if field == "body" else 422, f"{field}: malformed JSON: {exc}",
                      title="Malformed JSON", errors=[(field, f"malformed JSON: {exc}")]) from None
    except JSONRefused as refused:
        loc = refused.loc if field == "body" else f"{field}.{refused.loc}".removesuffix(".body")
        raise invalid([(loc, refused.reason)]) from None
    if not isinstance(value, dict):
        raise Problem(422, f"{field}: must be a JSON object", errors=[(field, "must be a JSON object")])
    return value


def form_text(form: FormData, field: str, *, default: str | None = None, required: bool = True) -> str | None:
    """A multipart text field, stripped; ``default`` when missing or empty, else a 422 if
    ``required``, else None. A file part where text is expected is a 422 too."""
    value = form.get(field)
    if value is None or value == "":
        if default is not None or not required:
            return default
        raise invalid([(field, "field required")])
    if not isinstance(value, str):
        raise invalid([(field, "must be a text field")])
    return value.strip()
