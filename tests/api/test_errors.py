"""Every bad input gets a 4xx problem+json naming the field, and nothing is stored."""

from __future__ import annotations

import pytest

from tests.conftest import TEST_UPLOAD_LIMIT

PROBLEM = "application/problem+json"


def assert_problem(r, status: int, *needles: str) -> dict:
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == PROBLEM
    body = r.json()
    assert {"type", "title", "status", "detail"} <= set(body) and body["status"] == status
    assert "Traceback" not in body["detail"]
    for needle in needles:
        assert needle in body["detail"], body
    return body


@pytest.fixture
def rejected(client, count_hulls):
    """Call as ``rejected(response, status, *needles)``: asserts the problem and no new hull."""
    before = count_hulls()

    def check(r, status, *needles):
        body = assert_problem(r, status, *needles)
        assert count_hulls() == before, "a rejected request stored a hull"
        return body
    return check


def test_malformed_json_is_400(client, rejected):
    for path in ("/api/v1/hulls", "/api/v1/jobs"):
        r = client.post(path, content=b'{"generator": ', headers={"content-type": "application/json"})
        rejected(r, 400, "malformed JSON")


def test_unknown_generator_names_generator(client, rejected):
    r = client.post("/api/v1/hulls", json={"generator": "zeppelin", "name": "z"})
    body = rejected(r, 422, "generator", "box")
    assert body["errors"][0]["loc"] == "generator"


def test_bad_generator_parameter_names_it(client, rejected):
    r = client.post("/api/v1/hulls", json={"generator": "box", "name": "b",
                                           "parameters": {"length_m": -1}})
    body = rejected(r, 422, "parameters.length_m")
    assert body["errors"][0]["loc"] == "parameters.length_m"


def test_generator_request_without_name(client, rejected):
    rejected(client.post("/api/v1/hulls", json={"generator": "box"}), 422, "name")


def test_csv_with_nan_cell_names_line_and_column(client, rejected):
    data = b"x_m,y_m,z_m\n0,0,0\n0,1,0\n0,nan,1\n5,0,0\n5,1,0\n5,1,1\n"
    r = client.post("/api/v1/hulls", files={"file": ("bad.csv", data, "text/csv")},
                    data={"format": "offsets_csv"})
    body = rejected(r, 422, "line 4", "y_m")
    assert body["errors"][0]["msg"]


def test_upload_over_the_size_limit_is_413(client, rejected):
    big = b"x" * (TEST_UPLOAD_LIMIT + 1)
    r = client.post("/api/v1/hulls", files={"file": ("big.csv", big, "text/csv")},
                    data={"format": "offsets_csv"})
    rejected(r, 413, "limit")


def test_declared_content_length_over_the_limit_is_413_before_reading(client, rejected):
    r = client.post("/api/v1/hulls", content=b"tiny",
                    headers={"content-type": "multipart/form-data; boundary=x",
                             "content-length": str(100 * TEST_UPLOAD_LIMIT)})
    rejected(r, 413, "limit")


def test_upload_form_field_errors(client, rejected):
    csv_file = {"file": ("a.csv", b"x_m,y_m,z_m\n", "text/csv")}
    rejected(client.post("/api/v1/hulls", files=csv_file, data={"format": "dwg"}), 422, "format")
    rejected(client.post("/api/v1/hulls", files=csv_file, data={"format": "stl", "units": "ft"}),
             422, "units")
    rejected(client.post("/api/v1/hulls", files=csv_file,
                         data={"format": "stl", "half_hull": "maybe"}), 422, "half_hull")
    rejected(client.post("/api/v1/hulls", data={"format": "offsets_csv"},
                         files={"other": ("a", b"1", "text/plain")}), 422, "file")
    rejected(client.post("/api/v1/hulls", files={"file": ("e.csv", b"", "text/csv")},
                         data={"format": "offsets_csv"}), 422, "file")


def test_garbage_stl_is_4xx_not_500(client, rejected):
    r = client.post("/api/v1/hulls", files={"file": ("x.stl", b"\x00\x01garbage" * 10, "model/stl")},
                    data={"format": "stl"})
    assert 400 <= r.status_code < 500
    rejected(r, r.status_code)


def test_unsupported_content_type_is_415(client, rejected):
    rejected(client.post("/api/v1/hulls", content=b"a=b",
                         headers={"content-type": "text/plain"}), 415)


def test_unknown_hull_is_404(client, rejected):
    rejected(client.get("/api/v1/hulls/9999"), 404, "9999")
    rejected(client.delete("/api/v1/hulls/9999"), 404)
    rejected(client.get("/api/v1/hulls/9999/hydrostatics", params={"draft_m": 1}), 404)


def test_unknown_job_and_route_are_404(client, rejected):
    rejected(client.get("/api/v1/jobs/no-such-job"), 404, "no-such-job")
    rejected(client.get("/api/v1/no-such-route"), 404)


def test_unknown_job_kind_names_kind_and_lists_valid_ones(client, rejected):
    body = rejected(client.post("/api/v1/jobs", json={"kind": "nope", "params": {}}), 422,
                    "kind", "sleep_test")
    assert body["errors"][0]["loc"] == "kind"


def test_bad_job_params_name_the_field_path(client, rejected):
    body = rejected(client.post("/api/v1/jobs", json={"kind": "sleep_test",
                                                      "params": {"steps": "many"}}),
                    422, "params.steps")
    assert body["errors"][0]["loc"] == "params.steps"
    rejected(client.post("/api/v1/jobs", json={"params": {}}), 422, "kind")


def test_job_on_missing_hull_names_params_hull_id(client, rejected):
    rejected(client.post("/api/v1/jobs", json={"kind": "sleep_test", "params": {"hull_id": 4242}}),
             422, "params.hull_id", "4242")
    assert client.get("/api/v1/jobs").json()["jobs"] == []  # no job row either


def test_gz_missing_loading_field_names_its_path(client, stored_hull_id, rejected):
    r = client.post("/api/v1/jobs", json={"kind": "gz", "params": {
        "hull_id": stored_hull_id, "loading": {"draft_m": 0.5}}})
    rejected(r, 422, "params.loading.KG_m")


def test_hydrostatics_query_errors(client, stored_hull_id, rejected):
    base = f"/api/v1/hulls/{stored_hull_id}/hydrostatics"
    rejected(client.get(base), 422, "draft_m")
    rejected(client.get(base, params={"draft_m": "nan"}), 422, "draft_m")
    rejected(client.get(base, params={"draft_m": -1}), 422, "draft_m")
    rejected(client.get(base, params={"draft_m": 0.5, "water": "oil"}), 422, "water")
    rejected(client.get(f"{base}/table", params={"draft_min_m": 0.5, "draft_max_m": 0.2}),
             422, "draft_max_m")


def test_queue_unavailable_is_503_and_marks_the_job_failed(settings, stored_hull_id):
    from fastapi.testclient import TestClient

    from hullab.api.main import create_app

    def broken_broker(_job_id):
        raise ConnectionError("broker down")

    client = TestClient(create_app(settings, enqueue=broken_broker))
    r = client.post("/api/v1/jobs", json={"kind": "sleep_test", "params": {}})
    assert_problem(r, 503, "queue")
    [job] = client.get("/api/v1/jobs").json()["jobs"]
    assert job["status"] == "failed" and job["error"] == "job queue unavailable"


def test_unexpected_exception_is_a_500_problem_without_traceback(settings):
    from fastapi.testclient import TestClient

    from hullab.api.main import create_app

    app = create_app(settings, enqueue=lambda job_id: None)

    @app.get("/api/v1/boom")
    def boom():
        raise RuntimeError("secret internals")

    app.router.routes.insert(0, app.router.routes.pop())  # ahead of the "/" static mount

    r = TestClient(app, raise_server_exceptions=False).get("/api/v1/boom")
    body = assert_problem(r, 500)
    assert "secret" not in body["detail"]
