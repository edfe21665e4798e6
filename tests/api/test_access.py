"""Issue 12, "access control": workspaces with API tokens, every request scoped to its
workspace, demo hulls read-only for everyone, and in every mode cross-origin writes refused,
the Host header checked and CORS off unless configured.

Reference: the issue's attack run (any client deleted any hull; a page on another origin created
hulls with plain form POSTs; the Host header was not checked) and its Deliver list.
"""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import text

from hullab.api.main import create_app
from hullab.cli import main as cli_main
from hullab.config import Settings
from hullab.services import access

from tests.api.test_studies_api import BARGE, barge_csv  # noqa: F401  (fixture)

BOX = {"generator": "box", "name": "box", "parameters": {"length_m": 10, "breadth_m": 2, "depth_m": 1}}


def _app(tmp_path, **settings):
    base = {"data_dir": tmp_path / "data", "broker_url": "memory://", "seed_demo_hulls": True}
    return create_app(Settings(**{**base, **settings}), enqueue=lambda job_id: None)


@pytest.fixture
def locked(tmp_path):
    """An app with HULLAB_REQUIRE_AUTH and two workspaces: (client, headers A, headers B)."""
    app = _app(tmp_path, require_auth=True)
    with app.state.database.session() as session:
        tokens = [access.create_token(session, name) for name in ("alpha", "beta")]
    client = TestClient(app)
    yield client, *({"Authorization": f"Bearer {t}"} for t in tokens)
    client.close()


def test_without_a_valid_token_every_api_request_is_401(locked):
    client, a, _ = locked
    for path in ("/api/v1/hulls", "/api/v1/jobs", "/api/v1/studies", "/api/v1/kinds"):
        r = client.get(path)
        assert r.status_code == 401 and r.headers["www-authenticate"] == "Bearer", path
        assert "hullab token create" in r.json()["detail"]
    bad = client.get("/api/v1/hulls", headers={"Authorization": "Bearer hlb_not-a-token"})
    assert bad.status_code == 401 and "invalid_token" in bad.headers["www-authenticate"]
    assert client.get("/api/v1/health").status_code in (200, 503)  # public: for the operator
    assert client.get("/").status_code == 200  # the dashboard itself loads, then asks for a token
    assert client.get("/api/v1/hulls", headers=a).status_code == 200


def test_a_workspace_sees_only_its_own_hulls_and_the_demo_ones(locked):
    client, a, b = locked
    created = client.post("/api/v1/hulls", json=BOX, headers=a)
    assert created.status_code == 201, created.text
    hull_id = created.json()["id"]
    mine = {h["id"] for h in client.get("/api/v1/hulls", headers=a).json()["hulls"]}
    theirs = {h["id"]: h for h in client.get("/api/v1/hulls", headers=b).json()["hulls"]}
    assert hull_id in mine and hull_id not in theirs
    assert theirs and all(h["source"] == "library:demo" for h in theirs.values())
    for method in ("get", "delete"):
        r = getattr(client, method)(f"/api/v1/hulls/{hull_id}", headers=b)
        assert r.status_code == 404, (method, r.text)  # another workspace's id: as if it did not exist
    demo = next(iter(theirs))
    for headers in (a, b):
        r = client.delete(f"/api/v1/hulls/{demo}", headers=headers)
        assert r.status_code == 403 and "demo" in r.json()["detail"]
    assert client.delete(f"/api/v1/hulls/{hull_id}", headers=a).status_code == 204


def test_jobs_are_scoped_and_never_reused_across_workspaces(locked):
    client, a, b = locked
    hull_id = client.post("/api/v1/hulls", json=BOX, headers=a).json()["id"]
    params = {"hull_id": hull_id, "drafts_m": [0.5]}
    job = client.post("/api/v1/jobs", json={"kind": "kn", "params": params}, headers=a)
    assert job.status_code == 202, job.text
    job_id = job.json()["job_id"]
    assert client.get(f"/api/v1/jobs/{job_id}", headers=b).status_code == 404
    assert client.post(f"/api/v1/jobs/{job_id}/cancel", headers=b).status_code == 404
    assert job_id not in {j["job_id"] for j in client.get("/api/v1/jobs", headers=b).json()["jobs"]}
    other = client.post("/api/v1/jobs", json={"kind": "kn", "params": params}, headers=b)
    assert other.status_code == 422 and "params.hull_id" in other.json()["detail"]  # not their hull
    demo = next(h for h in client.get("/api/v1/hulls", headers=a).json()["hulls"] if h["name"].startswith("Box barge"))
    on_demo = {"kind": "kn", "params": {"hull_id": demo["id"], "drafts_m": [1.0]}}
    first = client.post("/api/v1/jobs", json=on_demo, headers=a).json()
    with client.app.state.database.engine.begin() as connection:  # as if a worker had finished it
        connection.execute(text("UPDATE jobs SET status = 'succeeded', result = '{}' WHERE id = :id"),
                           {"id": first["job_id"]})
    assert client.post("/api/v1/jobs", json=on_demo, headers=a).json()["reused"] is True
    second = client.post("/api/v1/jobs", json=on_demo, headers=b).json()
    assert second["reused"] is False and second["job_id"] != first["job_id"]  # never another's result


def test_studies_are_scoped_and_the_shared_demo_studies_read_only(locked, barge_csv):  # noqa: F811
    client, a, b = locked
    hull_id = client.post("/api/v1/hulls", json=BOX, headers=a).json()["id"]
    body = {"hull_id": hull_id, "kind": "roll_decay", "conditions": {"loading": {"draft_m": 0.5, "KG_m": 0.4, "kxx_m": 0.6}},
            "measurements_csv": barge_csv}
    created = client.post("/api/v1/studies", json=body, headers=a)
    assert created.status_code == 201, created.text
    study_id = created.json()["id"]
    assert client.get(f"/api/v1/studies/{study_id}", headers=b).status_code == 404
    assert client.delete(f"/api/v1/studies/{study_id}", headers=b).status_code == 404
    listed_b = client.get("/api/v1/studies", headers=b).json()["studies"]
    assert study_id not in {s["id"] for s in listed_b}
    demo_studies = [s for s in listed_b if s["id"] != study_id]
    assert demo_studies, "the demo studies are shared"
    r = client.post(f"/api/v1/studies/{demo_studies[0]['id']}/iterations", json={"add": []}, headers=b)
    assert r.status_code == 403 and "read-only" in r.json()["detail"]


def test_a_token_from_the_cli_opens_the_api(tmp_path, capsys):
    """``hullab token create --workspace NAME --data-dir D``: the token is the last line printed,
    and it is accepted by a server on that data directory."""
    assert cli_main(["token", "create", "--workspace", "gamma", "--data-dir", str(tmp_path / "data")]) == 0
    token = capsys.readouterr().out.strip().splitlines()[-1]
    client = TestClient(_app(tmp_path, require_auth=True))
    assert client.get("/api/v1/hulls", headers={"Authorization": f"Bearer {token}"}).status_code == 200
    assert cli_main(["token", "create", "--workspace", " ", "--data-dir", str(tmp_path / "data")]) == 2


def test_writes_from_another_origin_are_refused_in_every_mode(tmp_path):
    """A plain HTML form on evil.example posting to the API (CSRF): 403 and nothing stored; the
    same request from the dashboard's own origin, or from curl (no Origin), is accepted."""
    client = TestClient(_app(tmp_path, seed_demo_hulls=False))
    before = client.get("/api/v1/hulls").json()["hulls"]
    for headers in ({"Origin": "http://evil.example"}, {"Sec-Fetch-Site": "cross-site"}):
        r = client.post("/api/v1/hulls", json=BOX, headers=headers)
        assert r.status_code == 403, r.text
    form = client.post("/api/v1/hulls", data={"generator": "box"}, headers={"Origin": "http://evil.example"})
    assert form.status_code == 403
    assert client.get("/api/v1/hulls").json()["hulls"] == before
    assert client.post("/api/v1/hulls", json=BOX, headers={"Origin": "http://testserver"}).status_code == 201
    assert client.post("/api/v1/hulls", json=BOX).status_code == 201
    assert "access-control-allow-origin" not in client.get("/api/v1/hulls", headers={"Origin": "http://evil.example"}).headers


def test_a_configured_cors_origin_may_call_the_api(tmp_path):
    client = TestClient(_app(tmp_path, seed_demo_hulls=False, cors_origins="https://lab.example"))
    r = client.post("/api/v1/hulls", json=BOX, headers={"Origin": "https://lab.example"})
    assert r.status_code == 201 and r.headers["access-control-allow-origin"] == "https://lab.example"
    assert client.post("/api/v1/hulls", json=BOX, headers={"Origin": "https://other.example"}).status_code == 403


@pytest.mark.parametrize("host, status", [("evil.example", 400), ("evil.example:8000", 400),
                                          ("127.0.0.1:8000", 200), ("localhost", 200), ("[::1]:8000", 200)])
def test_the_host_header_is_checked_against_dns_rebinding(tmp_path, host, status):
    client = TestClient(_app(tmp_path, seed_demo_hulls=False, allowed_hosts="localhost,127.0.0.1,::1"))
    r = client.get("/api/v1/hulls", headers={"Host": host})
    assert r.status_code == status, r.text
    if status == 400:
        assert "HULLAB_ALLOWED_HOSTS" in r.json()["detail"]
