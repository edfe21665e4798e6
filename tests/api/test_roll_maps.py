"""``ince_strutt`` and ``susceptibility_map`` through the REST API and the worker (issue 5).

References: the first instability tongue of the undamped Mathieu equation, delta = 1/4 +- eps/2
(Nayfeh & Mook 1979 sec. 5.2); the deep-water encounter frequency w_e = w + k U in head seas;
the ``roll_simulation`` kind for the same case (a map cell must equal the single run).
Hull: the 10 x 2 x 1 m box of tests/conftest.py, T = 0.5 m, KG = 0.5 m, kxx 0.7 m.
"""

import math

import numpy as np
import pytest

from tests.api.helpers import run_job

LOADING = {"draft_m": 0.5, "KG_m": 0.5, "kxx_m": 0.7}
G = 9.80665


def _job(client, kind, params):
    return run_job(client, kind, params, timeout_s=120.0)


def _run(client, kind, params):
    return _job(client, kind, params)["result"]


def test_ince_strutt_first_tongue_undamped(client):
    """c = 0: points inside 1/4 +- eps/2 (shrunk by eps^2 for the second-order term) are unstable,
    points outside the tongues are stable; the grid has n_eps rows of n_delta."""
    res = _run(client, "ince_strutt", {"c": 0.0, "delta_min": 0.05, "delta_max": 0.6, "eps_max": 0.4,
                                       "n_delta": 56, "n_eps": 21})
    delta, eps, u = np.array(res["delta"]), np.array(res["eps"]), np.array(res["unstable"])
    assert u.shape == (21, 56)
    D, E = np.meshgrid(delta, eps)
    inside = (np.abs(D - 0.25 + E**2 / 8) < E / 2 - E**2) & (E > 0.05)
    outside = (np.abs(D - 0.25) > E / 2 + E**2) & (D < 0.8)
    assert inside.sum() > 20 and u[inside].all()
    assert not u[outside].any()


def test_ince_strutt_ship_operating_point(client, stored_hull_id):
    """Ship on a regular head wave lambda = L = 10 m, H = 0.3 m at 1 m/s: delta = (w_phi/w_e)^2 with
    w_e = w + k U computed here (to 1e-9), h > 0 and the chart's damping from the ship's zeta."""
    ship = {"hull_id": stored_hull_id, "loading": LOADING, "speed_mps": 1.0, "heading_deg": 180,
            "wave_height_m": 0.3, "wave_length_m": 10.0, "damping": {"B1": 5.0}}
    res = _run(client, "ince_strutt", {"ship": ship, "n_delta": 20, "n_eps": 10})
    op = res["operating_point"]
    k = 2 * math.pi / 10.0
    we = math.sqrt(G * k) + k * 1.0
    assert op["omega_e_radps"] == pytest.approx(we, rel=1e-9)
    assert op["delta"] == pytest.approx((op["omega_phi_radps"] / we) ** 2, rel=1e-9)
    assert op["h"] > 0 and op["eps"] == pytest.approx(op["h"] * op["delta"], rel=1e-9)
    assert res["damping"]["zeta"] == pytest.approx(op["zeta"], rel=1e-12)


def test_susceptibility_map_matches_single_runs_and_tuning(client, stored_hull_id):
    """2 heights x 3 speeds x 2 wave lengths on the box (head seas). Every cell equals the
    steady amplitude of a ``roll_simulation`` of the same case (to 1e-3 deg: same model, a
    different code path: the map builds one table per wave and runs the speeds in a loop), and
    the cell nearest w_e = 2 w_phi rolls more than the one far from it. The job ran as four
    Celery sub-tasks."""
    probe = _run(client, "roll_decay", {"hull_id": stored_hull_id, "loading": LOADING, "damping": {"B1": 2.0},
                                        "initial_roll_deg": 2.0})
    w_phi = probe["info"]["omega_phi_radps"]
    k = 2 * math.pi / 10.0
    tuned = (2 * w_phi - math.sqrt(G * k)) / k
    speeds = sorted({0.0, round(max(tuned, 0.05), 3), round(max(tuned, 0.05) + 1.5, 3)})
    params = {"hull_id": stored_hull_id, "loading": LOADING, "damping": {"B1": 2.0}, "heading_deg": 180,
              "speeds_mps": speeds, "heights_m": [0.2, 0.4], "x_axis": "lambda_over_L", "x_values": [0.8, 1.0],
              "duration_s": 120.0, "dt_s": 0.02, "initial_roll_deg": 1.0}
    job = _job(client, "susceptibility_map", params)
    assert job["parts"] == {"done": 4, "total": 4}  # one Celery sub-task per (height, wave length)
    res = job["result"]
    amp = np.array(res["roll_amplitude_deg"], dtype=float)
    assert amp.shape == (2, len(speeds), 2)
    for ih, js in ((1, speeds.index(round(max(tuned, 0.05), 3))), (0, 0)):
        single = _run(client, "roll_simulation", {
            "hull_id": stored_hull_id, "loading": LOADING, "damping": {"B1": 2.0}, "heading_deg": 180,
            "speed_mps": speeds[js], "wave": {"type": "regular", "height_m": params["heights_m"][ih],
                                              "length_m": 10.0},
            "duration_s": 120.0, "dt_s": 0.02, "initial_roll_deg": 1.0, "output_dt_s": 0.1})
        assert amp[ih, js, 1] == pytest.approx(single["steady_roll_amplitude_deg"], abs=1e-3)
    ratio = np.array(res["omega_e_over_omega_phi"], dtype=float)[:, 1]
    near, far = int(np.argmin(np.abs(ratio - 2))), int(np.argmax(np.abs(ratio - 2)))
    assert amp[1, near, 1] > amp[1, far, 1]


def test_susceptibility_map_bad_grid_is_refused(client, stored_hull_id):
    """Unsorted speeds and a grid over 2000 points are 422s naming the field."""
    base = {"hull_id": stored_hull_id, "loading": LOADING, "heights_m": [1.0], "x_values": [1.0]}
    r = client.post("/api/v1/jobs", json={"kind": "susceptibility_map", "params": {**base, "speeds_mps": [2.0, 1.0]}})
    assert r.status_code == 422 and "params.speeds_mps" in [e["loc"] for e in r.json()["errors"]]
    big = {**base, "speeds_mps": list(np.linspace(0, 10, 40)), "heights_m": list(np.linspace(0.1, 1, 10)),
           "x_values": list(np.linspace(0.5, 2, 10))}
    r = client.post("/api/v1/jobs", json={"kind": "susceptibility_map", "params": big})
    assert r.status_code == 422 and "params.x_values" in [e["loc"] for e in r.json()["errors"]]
