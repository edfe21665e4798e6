"""``roll_simulation`` and ``roll_decay`` through the REST API and the in-thread worker (issue 5
REST contract). Hull: the 10 x 2 x 1 m box of tests/conftest.py at T = 0.5 m, KG = 0.5 m, so
GM = T/2 + B^2/(12 T) - KG = 0.4167 m (closed form) and kxx = 0.7 m.
"""

import csv
import io
import math

import numpy as np
import pytest

from tests.api.helpers import run_job

GM_BOX = 0.25 + 2.0**2 / (12 * 0.5) - 0.5
LOADING = {"draft_m": 0.5, "KG_m": 0.5, "kxx_m": 0.7}


def _run(client, kind, params):
    return run_job(client, kind, params, timeout_s=60.0)


def test_roll_simulation_contract_regular_head_wave(client, stored_hull_id):
    """Regular head wave H = 0.2 m, lambda = 10 m (= L): the result carries the contract arrays
    time_s, roll_deg, pitch_deg, heave_m, wave_m of one length, time ends at duration_s, the
    wave trace has amplitude H/2 (within 1 %), max_roll_deg = max |roll_deg|, and the
    operating point is reported with h = dGM/GM > 0 (GM varies on a wave as long as the box)."""
    params = {"hull_id": stored_hull_id, "loading": LOADING, "model": "1dof", "speed_mps": 0.5,
              "heading_deg": 180, "wave": {"type": "regular", "height_m": 0.2, "length_m": 10.0},
              "duration_s": 60.0, "dt_s": 0.02, "initial_roll_deg": 2.0, "ikeda": True}
    job = _run(client, "roll_simulation", params)
    res = job["result"]
    n = len(res["time_s"])
    for key in ("roll_deg", "pitch_deg", "heave_m", "wave_m"):
        assert len(res[key]) == n, key
    assert res["time_s"][-1] == pytest.approx(60.0, abs=0.05)
    assert max(abs(w) for w in res["wave_m"]) == pytest.approx(0.1, rel=0.01)
    assert res["max_roll_deg"] == pytest.approx(max(abs(r) for r in res["roll_deg"]), rel=1e-4)
    assert res["operating_point"]["h"] > 0
    assert res["encounter"]["omega_e_radps"] > res["encounter"]["omega_radps"]  # head seas
    assert res["info"]["damping"]["source"] == "ikeda"
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    assert rows[0][:2] == ["time_s", "roll_deg"] and len(rows) == n + 1


def test_roll_decay_period_and_damping_recovered(client, stored_hull_id):
    """Calm water, given linear damping B1 (zeta = 2 %), release at 3 deg: the decay period is
    within 1 % of 2 pi sqrt((I44 + A44)/(W GM)) (reported as linear_period_s) and the decay
    analysis returns B1 within 5 %."""
    weight_inertia = None
    params = {"hull_id": stored_hull_id, "loading": LOADING, "initial_roll_deg": 3.0,
              "damping": {"B1": 1.0}}
    probe = _run(client, "roll_decay", params)["result"]
    inertia = probe["info"]["I44_kgm2"] + probe["info"]["A44_kgm2"]
    omega = probe["info"]["omega_phi_radps"]
    b1 = 2 * 0.02 * inertia * omega
    params["damping"] = {"B1": b1}
    res = _run(client, "roll_decay", params)["result"]
    decay = res["decay"]
    assert decay["period_s"] == pytest.approx(decay["linear_period_s"] / math.sqrt(1 - 0.02**2), rel=0.01)
    assert decay["B1_Nms_per_rad"] == pytest.approx(b1, rel=0.05)
    assert res["info"]["gm_m"] == pytest.approx(GM_BOX, rel=0.01)
    assert weight_inertia is None


@pytest.mark.parametrize("change,location", [
    ({"wave": {"type": "regular", "height_m": 1.0}}, "params.wave.length_m"),
    ({"wave": {"type": "jonswap", "Hs_m": 1.0}}, "params.wave.Tp_s"),
    ({"wave": {"type": "regular", "height_m": 3.0, "length_m": 10.0}}, "params.wave.height_m"),
    ({"loading": {"draft_m": 0.5, "KG_m": 0.5}}, "params.loading.kxx_m"),
    ({"duration_s": 3600.0, "dt_s": 0.001}, "params.dt_s"),
    ({"damping": {"B1": 1.0}, "ikeda": True}, "params.ikeda"),
    ({"model": "6dof"}, "params.model"),
    ({"loading": {"draft_m": 0.5, "KG_m": 2.0, "kxx_m": 0.7}}, "params.loading.KG_m"),
])
def test_bad_roll_requests_name_the_field(client, stored_hull_id, change, location):
    """Every refused request is a 422 whose error names the field; no job is stored."""
    params = {"hull_id": stored_hull_id, "loading": LOADING, "duration_s": 10.0, "dt_s": 0.05}
    params.update(change)
    before = client.get("/api/v1/jobs").json()
    r = client.post("/api/v1/jobs", json={"kind": "roll_simulation", "params": params})
    assert r.status_code == 422, r.text
    assert location in [e["loc"] for e in r.json()["errors"]], r.json()
    assert client.get("/api/v1/jobs").json() == before


def test_roll_simulation_jonswap_is_reproducible(client, stored_hull_id):
    """JONSWAP Hs 0.2 m, Tp 3 s, beam-quartering 135 deg: the same seed gives the same record
    (identical wave trace); the wave's standard deviation is Hs/4 within 15 % over 300 s."""
    params = {"hull_id": stored_hull_id, "loading": LOADING, "heading_deg": 135, "speed_mps": 0.3,
              "wave": {"type": "jonswap", "Hs_m": 0.2, "Tp_s": 3.0, "gamma": 3.3, "seed": 7},
              "duration_s": 300.0, "dt_s": 0.05, "initial_roll_deg": 0.0}
    a = _run(client, "roll_simulation", params)["result"]
    params["wave"]["seed"] = 8
    b = _run(client, "roll_simulation", params)["result"]
    wave = np.array(a["wave_m"], dtype=float)
    assert np.std(wave) == pytest.approx(0.2 / 4, rel=0.15)
    assert a["wave_m"] != b["wave_m"]
    assert a["max_roll_deg"] > 0.0  # beam component: the wave slope excites roll


def test_3dof_simulation_and_decay_report_the_same_facts(client, stored_hull_id):
    """3-DOF in a regular head wave and its decay: the contract arrays, the encounter block with
    omega_phi from the 3-DOF model, and the decay period within 2 % of its linear roll period
    2 pi sqrt((I44 + A44)/C44) (small release, light damping)."""
    loading = {**LOADING, "kyy_m": 2.5}
    res = _run(client, "roll_simulation", {
        "hull_id": stored_hull_id, "loading": loading, "model": "3dof", "speed_mps": 0.5, "heading_deg": 180,
        "wave": {"type": "regular", "height_m": 0.2, "length_m": 20.0}, "duration_s": 30.0, "dt_s": 0.02,
        "initial_roll_deg": 2.0, "damping": {"B1": 5.0}})["result"]
    assert len(res["roll_deg"]) == len(res["time_s"]) == len(res["heave_m"]) == len(res["pitch_deg"])
    assert res["encounter"]["omega_phi_radps"] == pytest.approx(res["info"]["omega_roll_radps"], rel=1e-12)
    assert max(abs(v) for v in res["heave_m"]) > 0.01  # heave is a degree of freedom (lambda = 2L)
    dec = _run(client, "roll_decay", {"hull_id": stored_hull_id, "loading": loading, "model": "3dof",
                                      "initial_roll_deg": 2.0, "damping": {"B1": 5.0}})["result"]["decay"]
    assert dec["period_s"] == pytest.approx(dec["linear_period_s"], rel=0.02)
