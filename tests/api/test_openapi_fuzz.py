"""Property-based fuzzing of every documented operation (schemathesis on the OpenAPI schema):
whatever the generated path, query and body, the API answers with a status below 500.

Derandomised so that CI and a developer see the same cases; the demo hulls are seeded so hull
routes see real ids as well as missing ones. ``/health`` is exempt: its 503 means "no worker"
(none runs here), which is documented behaviour, not an error.
"""

from __future__ import annotations

import schemathesis
from hypothesis import HealthCheck, settings

from hullab.api.main import create_app
from hullab.config import Settings


def _app(tmp_dir):
    return create_app(Settings(data_dir=tmp_dir, broker_url="memory://", seed_demo_hulls=True),
                      enqueue=lambda job_id: None)


schema = schemathesis.openapi.from_asgi(
    "/openapi.json", _app(__import__("tempfile").mkdtemp(prefix="hullab-fuzz-")))


@schema.parametrize()
@settings(max_examples=30, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
def test_no_operation_answers_5xx(case):
    """Reference: the API rule 'bad input gets a 4xx, never a 500'."""
    response = case.call()
    allowed_5xx = {503} if case.path.endswith("/health") else set()
    assert response.status_code < 500 or response.status_code in allowed_5xx, (
        case.method, case.path, case.query, response.text[:300])
