"""The ``resistance`` job through the REST API and the in-thread Celery worker (issue 3 contract)."""

import csv
import io
import math

import pytest
from hullab.db.hulls import add_hull
from hullab.physics.hull.library import V_HULLS, v_hull

from tests.api import helpers
from tests.api.helpers import assert_params_refused

G = 9.80665
LB_TO_N = 4.4482216152605

#: Savitsky (1964) worked example, Table 1 general case, in SI (docs/notes/resistance.md §2 A).
SAVITSKY_1964 = {
    "displacement_kg": 27215.5,  # 60,000 lb
    "lcg_m": 8.8392,  # 29 ft forward of the transom
    "vcg_m": 0.6096,  # 2 ft above the keel
    "chine_beam_m": 4.2672,  # 14 ft
    "deadrise_deg": 10.0,
    "thrust_angle_deg": 4.0,
    "thrust_offset_m": 0.1524,  # 0.5 ft
}
V_40KN = 20.5778


def savitsky_params(**extra):
    return {"speeds_mps": [15.0, V_40KN, 25.0], **SAVITSKY_1964, **extra}


def submit(client, params):
    return helpers.submit_job(client, "resistance", params)


def run_job(client, params) -> dict:
    return helpers.run_job(client, "resistance", params)


@pytest.fixture
def v_hull_ids(database) -> dict[str, int]:
    """Seed 002 V-hulls Model I and III (demo library) stored in the test database."""
    with database.session() as session:
        ids = {m: add_hull(session, v_hull(m), source="test:v_hull").id for m in ("I", "III")}
        session.commit()
        return ids


def model_loading(**extra):
    """Seed 002 Table 1: 1.90 kg in fresh water; KG is not published, 0.05 m is assumed."""
    return {"displacement_kg": 1.90, "KG_m": 0.05, "water": "fresh", **extra}


def test_savitsky_1964_worked_example_direct_inputs(client):
    """Savitsky (1964) Table 1 (docs/notes/resistance.md §2 A): at 40 kn the running trim is
    about 2.3 deg and the resistance D = 9,095 lb = 40,456 N; held here to 5 % (trim to
    0.15 deg: the paper's chart reads and its density ambiguity; the physics tests hold 3 %).
    The result carries every per-speed array of the contract, a regime and warnings per speed,
    and echoes the craft and options used."""
    job = run_job(client, savitsky_params())
    res = job["result"]
    n = 3
    for key in ("speed_mps", "trim_deg", "lambda", "resistance_N", "effective_power_W",
                "delivered_power_W", "porpoising_margin_deg", "regime", "warnings"):
        assert len(res[key]) == n, key
    assert res["speed_mps"] == [15.0, V_40KN, 25.0]
    assert res["trim_deg"][1] == pytest.approx(2.3, abs=0.15)
    assert res["resistance_N"][1] == pytest.approx(9095 * LB_TO_N, rel=0.05)
    assert res["effective_power_W"][1] == pytest.approx(res["resistance_N"][1] * V_40KN, rel=1e-6)
    assert res["delivered_power_W"][1] == pytest.approx(res["effective_power_W"][1] / 0.7, rel=1e-6)
    assert all(isinstance(r, str) and r for r in res["regime"])
    assert all(isinstance(w, list) for w in res["warnings"])
    craft = res["craft"]
    for key, value in SAVITSKY_1964.items():
        assert craft[key] == pytest.approx(value), key
    assert craft["source"] == "direct" and craft["derived_from_hull"] == []
    assert res["options"]["friction_line"] == "ittc1957" and res["options"]["efficiency"] == 0.7
    assert res["options"]["roughness_allowance"] == 0.0004 and res["options"]["water"] == "sea"
    assert res["units"]["resistance_N"] == "N"
    assert len(res["cases"]) == 1 and res["cases"][0]["resistance_N"] == res["resistance_N"]


def test_csv_has_one_row_per_speed_and_identical_request_is_reused(client):
    """CSV: a header and one row per speed (no case column for one craft). Identical params
    reuse the stored result (same job id, reused = true)."""
    params = savitsky_params()
    first = submit(client, params)
    job = helpers.wait_succeeded(client, first["job_id"])
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    header = rows[0]
    assert header[0] == "speed_mps" and "resistance_N" in header and "regime" in header
    assert "case" not in header and len(rows) == 1 + 3
    i = header.index("resistance_N")
    assert float(rows[2][i]) == pytest.approx(job["result"]["resistance_N"][1], rel=1e-9)
    again = submit(client, params)
    assert again["reused"] is True and again["job_id"] == first["job_id"]


def test_speeds_in_knots_and_switches(client):
    """40 kn in knots is the 20.5778 m/s case; whisker spray and a rougher hull add drag;
    an appendage adds 1/2 rho V^2 C_D A; delivered power follows the efficiency."""
    base = run_job(client, {"speeds_kn": [40.0], **SAVITSKY_1964})["result"]
    assert base["speed_mps"][0] == pytest.approx(V_40KN, rel=1e-5)
    assert base["resistance_N"][0] == pytest.approx(9095 * LB_TO_N, rel=0.05)
    more = run_job(client, {"speeds_kn": [40.0], **SAVITSKY_1964, "whisker_spray": True,
                            "roughness_allowance": 0.0008, "efficiency": 0.5,
                            "appendages": [{"name": "rudder", "drag_area_m2": 0.05}],
                            "friction_line": "schoenherr"})["result"]
    assert more["resistance_N"][0] > base["resistance_N"][0]
    assert more["delivered_power_W"][0] == pytest.approx(more["effective_power_W"][0] / 0.5, rel=1e-6)
    assert more["craft"]["appendages"] == [{"drag_area_m2": 0.05, "name": "rudder"}]
    assert more["options"]["whisker_spray"] is True and more["options"]["friction_line"] == "schoenherr"


def test_hull_based_case_on_a_seed002_v_hull(client, v_hull_ids):
    """Model I (seed 002) from the stored hull, 1.90 kg, KG 0.05 m (assumed): the craft is
    derived (deadrise 55 deg, chine beam 139.5 mm, LWL 0.642 m), the speeds follow the length
    Froude numbers, and Fr 1.0 has a finite resistance; every speed has a regime. Savitsky
    throughout (preplaning off), as seed 002 does for Fr 0.5-1."""
    params = {"hull_id": v_hull_ids["I"], "loading": model_loading(),
              "froude_numbers": [0.5, 0.75, 1.0], "water": "fresh", "preplaning": False}
    res = run_job(client, params)["result"]
    craft = res["craft"]
    assert craft["source"] == "hull" and craft["hull_id"] == v_hull_ids["I"]
    assert craft["deadrise_deg"] == 55.0 and craft["chine_beam_m"] == pytest.approx(0.139488)
    assert craft["displacement_kg"] == 1.90 and craft["vcg_m"] == pytest.approx(0.05)
    assert craft["length_m"] == pytest.approx(V_HULLS["I"]["LWL"], rel=1e-6)
    assert craft["derived_from_hull"] and 0 < craft["lcg_m"] < V_HULLS["I"]["LWL"]
    assert res["speed_mps"][2] == pytest.approx(math.sqrt(G * V_HULLS["I"]["LWL"]), rel=1e-9)
    assert res["resistance_N"][2] is not None and math.isfinite(res["resistance_N"][2])
    assert res["resistance_N"][2] > 0
    assert len(res["regime"]) == 3 and all(isinstance(r, str) and r for r in res["regime"])
    assert res["label"] == "V-hull Model I (reconstructed)"
    assert any(w for w in res["warnings"])  # deadrise 55 deg is outside Savitsky's range


def test_several_cases_in_one_job(client, v_hull_ids):
    """Cases: two stored V-hulls and a direct craft at the same Froude numbers. The top-level
    arrays are the first case's; each case has its own speeds (its own LWL); top-level
    appendages are defaults for every case; the CSV has a case column, one row per speed and
    case."""
    params = {
        "froude_numbers": [0.75, 1.0], "water": "fresh", "preplaning": False,
        "appendages": [{"name": "fin", "drag_area_m2": 1e-5}],
        "cases": [
            {"label": "Model I", "hull_id": v_hull_ids["I"], "loading": model_loading()},
            {"label": "Model III", "hull_id": v_hull_ids["III"], "loading": model_loading()},
            {"label": "prismatic 20 deg", "displacement_kg": 1.9, "lcg_m": 0.28, "vcg_m": 0.05,
             "chine_beam_m": 0.15, "deadrise_deg": 20.0, "length_m": 0.64, "appendages": []},
        ],
    }
    job = run_job(client, params)
    res = job["result"]
    assert [c["label"] for c in res["cases"]] == ["Model I", "Model III", "prismatic 20 deg"]
    assert res["label"] == "Model I" and res["resistance_N"] == res["cases"][0]["resistance_N"]
    assert res["speed_mps"] == res["cases"][0]["speed_mps"]
    s3 = res["cases"][1]["speed_mps"]
    assert s3[1] == pytest.approx(math.sqrt(G * V_HULLS["III"]["LWL"]), rel=1e-9)
    assert res["cases"][1]["craft"]["deadrise_deg"] == 40.0
    assert res["cases"][0]["craft"]["appendages"] == [{"drag_area_m2": 1e-5, "name": "fin"}]
    assert res["cases"][2]["craft"]["appendages"] == []  # the case overrides the default
    for case in res["cases"]:
        assert len(case["resistance_N"]) == 2 and len(case["regime"]) == 2
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    assert rows[0][:2] == ["case", "speed_mps"] and len(rows) == 1 + 3 * 2
    assert [r[0] for r in rows[1:]] == ["Model I"] * 2 + ["Model III"] * 2 + ["prismatic 20 deg"] * 2


def _drop(*keys):
    def mutate(p, ids):
        for k in keys:
            p.pop(k)
    return mutate


def _hull_based(**loading):
    def mutate(p, ids):
        for k in SAVITSKY_1964:
            p.pop(k)
        p.update(hull_id=ids["I"], loading=model_loading(**loading), speeds_mps=[2.5])
    return mutate


def _cases(mutate_cases):
    def mutate(p, ids):
        for k in SAVITSKY_1964:
            p.pop(k)
        p["cases"] = [{"label": "a", **SAVITSKY_1964}, {"label": "b", **SAVITSKY_1964}]
        mutate_cases(p, ids)
    return mutate


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda p, ids: p.update(speeds_mps=[20.0, -1.0]), "params.speeds_mps.1"),
        (lambda p, ids: p.update(speeds_mps=[20.0, 0.0]), "params.speeds_mps.1"),
        (lambda p, ids: p.update(speeds_mps=[]), "params.speeds_mps"),
        (_drop("speeds_mps"), "params.speeds_mps"),
        (lambda p, ids: p.update(speeds_kn=[40.0]), "params.speeds_kn"),
        (lambda p, ids: p.update(froude_numbers=[1.0], speeds_mps=None), "params.length_m"),
        (_drop("chine_beam_m"), "params.chine_beam_m"),
        (_drop("displacement_kg"), "params.displacement_kg"),
        (_drop(*SAVITSKY_1964), "params.hull_id"),
        (lambda p, ids: p.update(deadrise_deg=90.0), "params.deadrise_deg"),
        (lambda p, ids: p.update(deadrise_deg=-1.0), "params.deadrise_deg"),
        (lambda p, ids: p.update(displacement_kg=0.0), "params.displacement_kg"),
        (lambda p, ids: p.update(chine_beam_m=-4.0), "params.chine_beam_m"),
        (lambda p, ids: p.update(lcg_m=0.0), "params.lcg_m"),
        (lambda p, ids: p.update(thrust_angle_deg=60.0), "params.thrust_angle_deg"),
        (lambda p, ids: p.update(hull_id=ids["I"]), "params.loading"),
        (lambda p, ids: p.update(hull_id=ids["I"], loading=model_loading()), "params.displacement_kg"),
        (_hull_based(), None),  # the valid hull-based base case
        (lambda p, ids: (_hull_based()(p, ids), p.pop("hull_id")), "params.hull_id"),
        (lambda p, ids: (_hull_based()(p, ids), p.update(hull_id=999999)), "params.hull_id"),
        (lambda p, ids: (_hull_based()(p, ids), p["loading"].pop("KG_m")), "params.loading.KG_m"),
        (_hull_based(displacement_kg=1000.0), "params.loading.displacement_kg"),
        (_hull_based(LCG_m=-0.1), "params.loading.LCG_m"),
        (_hull_based(KG_m=-0.02), "params.loading.KG_m"),
        (lambda p, ids: p.update(water="brackish"), "params.water"),
        (lambda p, ids: p.update(friction_line="hughes"), "params.friction_line"),
        (lambda p, ids: p.update(efficiency=1.5), "params.efficiency"),
        (lambda p, ids: p.update(roughness_allowance=0.02), "params.roughness_allowance"),
        (lambda p, ids: p.update(hull_roughness_um=-5.0), "params.hull_roughness_um"),
        (lambda p, ids: p.update(appendages=[{"drag_area_m2": -1.0}]), "params.appendages.0.drag_area_m2"),
        (lambda p, ids: p.update(frontal_area_m2=-1.0), "params.frontal_area_m2"),
        (lambda p, ids: p.update(beam=4.0), "params.beam"),
        (_cases(lambda p, ids: p["cases"][1].pop("deadrise_deg")), "params.cases.1.deadrise_deg"),
        (_cases(lambda p, ids: p["cases"][1].update(deadrise_deg=95.0)), "params.cases.1.deadrise_deg"),
        (_cases(lambda p, ids: p.update(chine_beam_m=4.0)), "params.chine_beam_m"),
        (_cases(lambda p, ids: p["cases"][1].update(label="a")), "params.cases.1.label"),
        (_cases(lambda p, ids: p["cases"][1].update(hull_id=ids["I"])), "params.cases.1.loading"),
        (_cases(lambda p, ids: p.update(cases=[])), "params.cases"),
        (_cases(lambda p, ids: p.update(cases=[{"hull_id": ids["I"], "loading": model_loading(displacement_kg=1e3)}])),
         "params.cases.0.loading.displacement_kg"),
    ],
    ids=["negative-speed", "zero-speed", "empty-speeds", "no-speeds", "two-speed-inputs",
         "froude-without-length", "no-beam", "no-displacement", "no-craft", "deadrise-90",
         "negative-deadrise", "zero-displacement", "negative-beam", "lcg-at-transom",
         "thrust-angle", "hull-without-loading", "hull-and-direct", "hull-ok", "loading-without-hull",
         "no-such-hull", "no-KG", "too-heavy", "lcg-aft-of-transom", "kg-below-keel", "bad-water",
         "bad-friction-line", "bad-efficiency", "bad-roughness", "bad-hull-roughness",
         "negative-appendage", "negative-frontal-area", "unknown-field", "case-no-deadrise",
         "case-deadrise-95", "cases-and-top-level-craft", "duplicate-label", "case-hull-without-loading",
         "no-cases", "case-too-heavy"],
)
def test_bad_resistance_params_are_4xx_naming_the_field(client, v_hull_ids, mutate, field):
    """Bad params: a 4xx problem+json whose detail names the field; no job row is stored."""
    params = savitsky_params()
    mutate(params, v_hull_ids)
    params = {k: v for k, v in params.items() if v is not None}
    if field is None:  # the hull-based base of the cases below is itself accepted
        submit(client, params)
        return
    assert_params_refused(client, "resistance", params, field)


def test_nan_speed_is_refused(client):
    """A NaN literal (Python's json accepts it) is a 422 naming params.speeds_mps.0."""
    body = ('{"kind": "resistance", "params": {"speeds_mps": [NaN], "displacement_kg": 1000, '
            '"lcg_m": 3, "vcg_m": 0.5, "chine_beam_m": 2, "deadrise_deg": 15}}')
    r = client.post("/api/v1/jobs", content=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 422 and "params.speeds_mps.0" in r.json()["detail"]


def test_unknown_hull_in_a_case_is_refused(client, v_hull_ids):
    """A case naming a hull that does not exist is a 4xx naming params.cases.1.hull_id; nothing
    is stored."""
    params = {"speeds_mps": [2.0], "cases": [
        {"hull_id": v_hull_ids["I"], "loading": model_loading()},
        {"hull_id": 999999, "loading": model_loading()}]}
    before = client.get("/api/v1/jobs").json()
    r = client.post("/api/v1/jobs", json={"kind": "resistance", "params": params})
    assert 400 <= r.status_code < 500 and "hull 999999 does not exist" in r.json()["detail"]
    assert "params.cases.1.hull_id" in r.json()["detail"]
    assert client.get("/api/v1/jobs").json() == before


def test_water_follows_the_loading(client, v_hull_ids):
    """Without a top-level water the sweep takes the loading's (fresh for the seed 002 models):
    the options echo says fresh and rho = 999.10 kg/m^3; a top-level water that contradicts the
    loading's is a 422 naming params.loading.water."""
    loading = {**model_loading(), "water": "fresh"}
    params = {"speeds_mps": [2.0], "hull_id": v_hull_ids["I"], "loading": loading}
    job = run_job(client, params)
    assert job["result"]["options"]["water"] == "fresh"
    r = client.post("/api/v1/jobs", json={"kind": "resistance", "params": {**params, "water": "sea"}})
    assert r.status_code == 422 and "params.loading.water" in r.json()["detail"]
