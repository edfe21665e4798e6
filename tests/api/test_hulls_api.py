"""Hull library API: create (generator, CSV, JSON), list, show, delete, hydrostatics, generators.

References: a box barge L x B x T has volume L*B*T exactly (to the integrator's round-off),
KB = T/2 and BMt = B^2/(12 T); tolerances are relative 1e-9 for the volume, 1e-6 otherwise.
"""

from __future__ import annotations

import csv
import io
import json

import pytest

from tests.conftest import box_hull


def box_csv(length=10.0, half_breadth=1.0, depth=1.0, n=5) -> bytes:
    rows = ["x_m,y_m,z_m"]
    for i in range(n):
        x = length * i / (n - 1)
        rows += [f"{x},0,0", f"{x},{half_breadth},0", f"{x},{half_breadth},{depth}"]
    return ("\n".join(rows) + "\n").encode()


def test_generate_box_returns_201_with_particulars(client):
    r = client.post("/api/v1/hulls", json={"generator": "box", "name": "barge",
                                           "parameters": {"length_m": 20, "breadth_m": 4,
                                                          "depth_m": 2, "draft_m": 1}})
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["name"] == "barge" and body["source"] == "generator:box"
    p = body["particulars"]
    assert p["length_m"] == pytest.approx(20) and p["breadth_m"] == pytest.approx(4)
    assert p["depth_m"] == pytest.approx(2) and p["draft_m"] == pytest.approx(1)
    assert p["n_stations"] >= 3
    assert body["created_at"]


def test_upload_offsets_csv_then_list_show_delete(client):
    files = {"file": ("barge.csv", box_csv(), "text/csv")}
    r = client.post("/api/v1/hulls", files=files, data={"format": "offsets_csv"})
    assert r.status_code == 201, r.text
    created = r.json()
    assert created["name"] == "barge" and created["source"] == "upload:offsets_csv"
    assert created["particulars"]["n_stations"] == 5

    listed = client.get("/api/v1/hulls").json()["hulls"]
    assert [h["id"] for h in listed] == [created["id"]]

    detail = client.get(f"/api/v1/hulls/{created['id']}").json()
    assert len(detail["sections"]) == 5
    assert detail["sections"][0]["y_m"] == [0.0, 1.0, 1.0]
    assert detail["hydrostatics"] is None  # an uploaded CSV has no design draft

    assert client.delete(f"/api/v1/hulls/{created['id']}").status_code == 204
    assert client.get(f"/api/v1/hulls/{created['id']}").status_code == 404
    assert client.get("/api/v1/hulls").json()["hulls"] == []


def test_upload_json_uses_given_name(client):
    data = json.dumps(box_hull().to_dict()).encode()
    r = client.post("/api/v1/hulls", files={"file": ("x.json", data, "application/json")},
                    data={"format": "json", "name": "from json", "units": "m", "half_hull": "false"})
    assert r.status_code == 201, r.text
    assert r.json()["name"] == "from json"


def test_hull_detail_includes_hydrostatics_at_design_draft(client, stored_hull_id):
    detail = client.get(f"/api/v1/hulls/{stored_hull_id}").json()
    hs = detail["hydrostatics"]
    assert hs["volume_m3"] == pytest.approx(10.0 * 2.0 * 0.5, rel=1e-9)


def test_hydrostatics_of_box_barge(client, stored_hull_id):
    r = client.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics",
                   params={"draft_m": 0.4, "KG_m": 0.5, "water": "fresh"})
    assert r.status_code == 200, r.text
    hs = r.json()
    assert hs["volume_m3"] == pytest.approx(10 * 2 * 0.4, rel=1e-9)
    assert hs["kb_m"] == pytest.approx(0.2, rel=1e-6)
    assert hs["bmt_m"] == pytest.approx(2.0**2 / (12 * 0.4), rel=1e-6)
    assert hs["displacement_kg"] == pytest.approx(8.0 * 999.10, rel=1e-6)


def test_hydrostatic_table_json_and_csv_agree(client, stored_hull_id):
    query = {"draft_min_m": 0.1, "draft_max_m": 0.9, "n": 5}
    table = client.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics/table", params=query).json()
    columns = table["columns"]
    assert columns["draft_m"] == pytest.approx([0.1, 0.3, 0.5, 0.7, 0.9])
    assert columns["volume_m3"] == pytest.approx([20 * t for t in columns["draft_m"]], rel=1e-9)

    r = client.get(f"/api/v1/hulls/{stored_hull_id}/hydrostatics/table",
                   params={**query, "format": "csv"})
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 5
    assert float(rows[2]["volume_m3"]) == pytest.approx(columns["volume_m3"][2])


def test_generators_lists_every_kind_with_parameter_specs(client):
    generators = {g["kind"]: g for g in client.get("/api/v1/generators").json()["generators"]}
    assert {"box", "wigley", "wigley1", "v_planing", "round_bilge"} <= set(generators)
    param = generators["box"]["params"][0]
    assert {"name", "unit", "default", "min", "max", "description"} <= set(param)


def test_demo_hulls_are_seeded_once(tmp_path):
    """First start seeds the library's demo hulls; they are read-only (DELETE is 403, issue 12:
    a fuzz run deleted them); a restart does not seed them a second time."""
    from fastapi.testclient import TestClient

    from hullab.api.main import create_app
    from hullab.config import Settings

    settings = Settings(data_dir=tmp_path, broker_url="memory://", seed_demo_hulls=True)
    client = TestClient(create_app(settings, enqueue=lambda job_id: None))
    hulls = client.get("/api/v1/hulls").json()["hulls"]
    assert hulls and all(h["source"] == "library:demo" for h in hulls)
    for hull in hulls:
        r = client.delete(f"/api/v1/hulls/{hull['id']}")
        assert r.status_code == 403 and "read-only" in r.json()["detail"]
    client = TestClient(create_app(settings, enqueue=lambda job_id: None))
    assert client.get("/api/v1/hulls").json()["hulls"] == hulls


def test_frontend_and_plotly_are_served(client):
    r = client.get("/static/plotly.min.js", headers={"accept-encoding": "gzip"})
    assert r.status_code == 200 and r.headers["content-encoding"] == "gzip"
    assert "plotly" in r.text[:2000].lower()
    index = client.get("/")
    if index.status_code == 200:  # the frontend is written by a colleague
        assert "<html" in index.text.lower()


@pytest.mark.parametrize("units, scale", [("m", 1.0), ("cm", 0.01), ("mm", 0.001)])
def test_offsets_upload_in_each_offered_unit(client, units, scale):
    """A 10 x 2 x 1 box as offsets (CSV and JSON) with its numbers written in m, cm and mm: the
    stored hull is 10 x 2 x 1 m each time (rel 1e-12). The README offers units m|cm|mm for every
    format; cm was refused for offsets."""
    k = 1.0 / scale
    rows = [(x, y, z) for x in (0.0, 5.0, 10.0) for y, z in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0))]
    csv_text = "x_m,y_m,z_m\n" + "".join(f"{x * k:g},{y * k:g},{z * k:g}\n" for x, y, z in rows)
    json_text = json.dumps([{"x_m": x * k, "y_m": y * k, "z_m": z * k} for x, y, z in rows])
    for fmt, text in (("offsets_csv", csv_text), ("json", json_text)):
        r = client.post("/api/v1/hulls", files={"file": ("box", text.encode())},
                        data={"format": fmt, "units": units})
        assert r.status_code == 201, r.text
        p = r.json()["particulars"]
        assert (p["length_m"], p["breadth_m"], p["depth_m"]) == pytest.approx((10.0, 2.0, 1.0), rel=1e-12)


@pytest.mark.parametrize("units, scale", [("m", 1.0), ("cm", 0.01), ("mm", 0.001)])
def test_stl_upload_in_each_offered_unit(client, units, scale):
    """examples/box_hull.stl uploaded as metres, centimetres and millimetres (the upload form's
    three choices): length and breadth scale by 1, 0.01 and 0.001 exactly (rel 1e-9)."""
    from pathlib import Path

    stl = (Path(__file__).resolve().parents[2] / "examples" / "box_hull.stl").read_bytes()
    r = client.post("/api/v1/hulls", files={"file": ("box.stl", stl)},
                    data={"format": "stl", "name": f"box {units}", "units": units})
    assert r.status_code == 201, r.text
    ref = client.post("/api/v1/hulls", files={"file": ("box.stl", stl)},
                      data={"format": "stl", "name": "box ref", "units": "m"}).json()
    got, want = r.json()["particulars"], ref["particulars"]
    assert got["length_m"] == pytest.approx(want["length_m"] * scale, rel=1e-9)
    assert got["breadth_m"] == pytest.approx(want["breadth_m"] * scale, rel=1e-9)
