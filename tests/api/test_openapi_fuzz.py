"""Property-based fuzzing of every documented operation (schemathesis on the OpenAPI schema),
with issue 12's four checks: whatever the generated path, query and body, the API answers with
no server error, a status code its schema documents, a content type it documents, and a body
that conforms to the documented schema.

Derandomised so that CI and a developer see the same cases; the demo hulls are seeded so hull
routes see real ids as well as missing ones; a throw-away database. ``/health`` is exempt from
the server-error check only: its 503 means "no worker" (none runs here), which it documents.
"""

from __future__ import annotations

import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis.checks import (content_type_conformance, not_a_server_error, response_schema_conformance,
                                 status_code_conformance)

from hullab.api.main import create_app
from hullab.config import Settings


def _app(tmp_dir):
    return create_app(Settings(data_dir=tmp_dir, broker_url="memory://", seed_demo_hulls=True),
                      enqueue=lambda job_id: None)


schema = schemathesis.openapi.from_asgi(
    "/openapi.json", _app(__import__("tempfile").mkdtemp(prefix="hullab-fuzz-")))


@schema.parametrize()
@settings(max_examples=30, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
def test_every_operation_conforms_and_never_answers_5xx(case):
    """Reference: the API rule 'bad input gets a 4xx, never a 500', and the OpenAPI document as
    the contract (status codes, content types, response schemas)."""
    conformance = [status_code_conformance, content_type_conformance, response_schema_conformance]
    checks = conformance if case.path.endswith("/health") else [not_a_server_error, *conformance]
    case.call_and_validate(checks=checks)
