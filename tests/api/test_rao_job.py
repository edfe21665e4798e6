"""The ``rao`` job through the REST API and the in-thread Celery worker (issue 4 contract), on
Wigley I (Journee 1992: L 3 m, B 0.3 m, T 0.1875 m, fresh water; kyy = 0.25 L)."""

import csv
import io

import numpy as np
import pytest
from hullab.jobs.kinds import rao as rao_kind
from hullab.physics.seakeeping import roll as roll_module
from hullab.physics.hull.generators import wigley1

from tests.api.helpers import assert_params_refused, mutated, run_job, submit_job, wait_succeeded
from tests.conftest import store_hull

G = 9.80665
L = 3.0
#: KG 0.12 m gives GM_T = +0.023 m (Journee's 0.17 m makes this reconstruction roll-unstable).
LOADING = {"draft_m": 0.1875, "KG_m": 0.12, "kxx_m": 0.105, "kyy_m": 0.75, "water": "fresh"}


def omegas_for(lam_over_l):
    return np.sqrt(2 * np.pi * G / (np.asarray(lam_over_l, dtype=float) * L)).tolist()


@pytest.fixture
def wigley_id(database) -> int:
    return store_hull(database, wigley1(n_stations=21, points=11), "test:wigley1")


def rao_params(hull_id, **extra):
    params = {"hull_id": hull_id, "loading": dict(LOADING), "speeds_mps": [0.0],
              "headings_deg": [180.0], "omegas_radps": sorted(omegas_for([20.0, 2.0, 1.0, 0.5]))}
    params.update(extra)
    return params


def run_rao(client, params) -> dict:
    return run_job(client, "rao", params, timeout_s=60)


def test_long_wave_limits_speeds_headings_and_contract_keys(client, wigley_id):
    """Issue 4 long-wave limits: at lambda = 20 L in head seas heave -> 1 (m/m) and pitch -> 1
    per wave slope, at rest and at Fn 0.2, within 3 % (as tests/physics/test_strip_theory.py);
    heave in phase with the crest at G (|phase| < 3 deg) and pitch, bow-down +, lagging 90 deg
    (a bow-down pitch follows the slope of the head-sea wave), within 3 deg. Beam seas: no pitch
    (< 1e-6) at rest (at speed the STF speed coupling gives some). omega_e = omega + k U in head
    seas (exact). One response per (speed, heading) with every contract key; roll is null with
    the warning while the roll module is missing, else in long beam waves at rest roll follows
    the wave slope with the quasi-static amplification 1/(1 - (omega/omega_phi)^2) within 5 %
    and head seas give no roll (< 1e-6)."""
    u = 0.2 * np.sqrt(G * L)
    res = run_rao(client, rao_params(wigley_id, speeds_mps=[0.0, u], headings_deg=[180.0, 90.0]))["result"]
    omega = np.array(res["omega_radps"])
    assert res["engine"] == "strip" and len(res["responses"]) == 4
    assert [(r["speed_mps"], r["heading_deg"]) for r in res["responses"]] == [
        (0.0, 180.0), (0.0, 90.0), (u, 180.0), (u, 90.0)]
    i_long = int(np.argmin(omega))
    for r in res["responses"]:
        for key in ("omega_e_radps", "heave", "pitch", "roll", "heave_phase_deg", "pitch_phase_deg",
                    "roll_phase_deg", "warnings"):
            assert key in r, key
        assert len(r["heave"]) == len(omega) == len(r["omega_e_radps"])
        if r["heading_deg"] == 180.0:
            assert r["heave"][i_long] == pytest.approx(1.0, abs=0.03)
            assert r["pitch"][i_long] == pytest.approx(1.0, abs=0.03)
            assert abs(r["heave_phase_deg"][i_long]) < 3.0
            assert r["pitch_phase_deg"][i_long] == pytest.approx(-90.0, abs=3.0)
            np.testing.assert_allclose(r["omega_e_radps"], omega + omega**2 / G * r["speed_mps"], rtol=1e-12)
        elif r["speed_mps"] == 0.0:  # fore-aft symmetric hull at rest: no pitch in beam seas
            assert max(r["pitch"]) < 1e-6
        assert len(r["roll"]) == len(omega) and r["roll_natural_frequency_radps"] > 0
        if r["heading_deg"] == 90.0 and r["speed_mps"] == 0.0:  # long beam waves: quasi-static
            ratio = omega[i_long] / r["roll_natural_frequency_radps"]
            assert r["roll"][i_long] == pytest.approx(1.0 / (1.0 - ratio**2), rel=0.05)
        if r["heading_deg"] == 180.0:
            assert max(r["roll"]) < 1e-6
    assert res["units"]["heave"] == "m/m" and "wave slope" in res["units"]["pitch"]
    assert "bow down" in res["conventions"]["pitch"] and "centre of gravity" in res["conventions"]["phase_reference"]
    np.testing.assert_allclose(res["wave_length_m"], 2 * np.pi * G / omega**2, rtol=1e-12)


def test_csv_rows_omega_range_and_identical_request_reused(client, wigley_id):
    """CSV: a header and one row per (speed, heading, omega), in the result's order, values as
    in the JSON. ``omega_range`` {min, max, n} is linspace(min, max, n). Identical params reuse
    the stored result (same job id, reused = true)."""
    params = rao_params(wigley_id, omegas_radps=None, omega_range={"min": 1.0, "max": 8.0, "n": 5},
                        speeds_mps=[0.0, 1.0], headings_deg=[180.0, 135.0, 90.0])
    params.pop("omegas_radps")
    first = submit_job(client, "rao", params)
    job = wait_succeeded(client, first["job_id"], timeout_s=60)
    res = job["result"]
    assert res["omega_radps"] == pytest.approx(np.linspace(1.0, 8.0, 5).tolist(), rel=1e-12)
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    header = rows[0]
    assert header[:3] == ["speed_mps", "heading_deg", "omega_radps"]
    assert {"omega_e_radps", "heave", "heave_phase_deg", "pitch", "pitch_phase_deg", "roll",
            "roll_phase_deg"} <= set(header)
    assert len(rows) == 1 + 2 * 3 * 5
    row = rows[1 + 3 * 5 + 5 + 2]  # speed 1.0, heading 135, third frequency
    assert float(row[0]) == 1.0 and float(row[1]) == 135.0 and float(row[2]) == pytest.approx(4.5)
    r = res["responses"][4]
    assert float(row[header.index("heave")]) == pytest.approx(r["heave"][2], rel=1e-12)
    assert float(row[header.index("pitch_phase_deg")]) == pytest.approx(r["pitch_phase_deg"][2], rel=1e-12)
    again = submit_job(client, "rao", params)
    assert again["reused"] is True and again["job_id"] == first["job_id"]


def test_roll_module_is_used_when_present(client, wigley_id, monkeypatch):
    """``hullab.physics.seakeeping.roll.roll_rao``'s complex roll (per wave slope) becomes ``roll``
    and ``roll_phase_deg``, with wave_amplitude_m and bilge keels passed on (a stand-in function
    here: the wiring, not the physics)."""
    seen = {}

    class Out:
        def __init__(self, omega):
            self.roll = 0.5j * np.ones_like(omega)
            self.warnings = ["stand-in roll"]

    def fake_roll_rao(hull, loading, omegas, speed, heading, *, wave_amplitude_m=None, bilge_keels=None,
                      table=None):
        seen.update(kxx=loading.kxx_m, amp=wave_amplitude_m, bk=bilge_keels, heading=heading)
        return Out(np.asarray(omegas))

    monkeypatch.setattr(roll_module, "roll_rao", fake_roll_rao)
    params = rao_params(wigley_id, headings_deg=[90.0], wave_amplitude_m=0.02,
                        bilge_keels={"length_m": 0.9, "height_m": 0.01})
    r = run_rao(client, params)["result"]["responses"][0]
    assert r["roll"] == pytest.approx([0.5] * 4) and r["roll_phase_deg"] == pytest.approx([90.0] * 4)
    assert "stand-in roll" in r["warnings"]
    assert seen["kxx"] == 0.105 and seen["amp"] == 0.02 and seen["heading"] == 90.0
    bk = seen["bk"]
    assert (bk["length_m"] if isinstance(bk, dict) else bk.length_m) == 0.9


def test_bem_engine_close_to_strip_at_zero_speed(client, wigley_id):
    """Engine bem against strip at Fn 0 on Wigley I, lambda/L 0.75-20: amplitudes within 0.10
    on the RAO scale whose long-wave value is 1 (tests/physics/test_strip_theory.py), and the
    phases at lambda/L 2 and 20 within 10 deg -- Capytaine's exp(-i omega t) phases about the
    hull origin are converted to exp(i omega_e t) about G. Headings are given unsorted (180,
    135): each response carries its own heading's values (Capytaine sorts directions)."""
    w = sorted(omegas_for([20.0, 2.0, 1.0, 0.75]))
    base = rao_params(wigley_id, omegas_radps=w, headings_deg=[180.0, 135.0])
    strip = run_rao(client, base)["result"]["responses"]
    bem = run_rao(client, {**base, "engine": "bem"}, )["result"]
    assert bem["engine"] == "bem"
    for s, b in zip(strip, bem["responses"]):
        assert s["heading_deg"] == b["heading_deg"]
        np.testing.assert_allclose(b["heave"], s["heave"], atol=0.10)
        np.testing.assert_allclose(b["pitch"], s["pitch"], atol=0.10)
        for mode in ("heave", "pitch"):
            d = (np.array(b[f"{mode}_phase_deg"][:2]) - np.array(s[f"{mode}_phase_deg"][:2]) + 180) % 360 - 180
            assert np.all(np.abs(d) < 10.0), (mode, s["heading_deg"], d)
        assert b["roll"] is not None and any("inviscid" in x for x in b["warnings"])


def test_unstable_roll_leaves_heave_and_pitch(client, wigley_id):
    """KG 0.17 m (GM_T < 0): the job succeeds with heave and pitch; roll is null and a warning
    says why (the roll model refuses a negative GM)."""
    params = rao_params(wigley_id, headings_deg=[90.0])
    params["loading"]["KG_m"] = 0.17
    r = run_rao(client, params)["result"]["responses"][0]
    assert r["roll"] is None and len(r["heave"]) == 4
    assert any(w.startswith("roll RAO not") for w in r["warnings"])


def test_bem_without_capytaine_is_refused(client, wigley_id, monkeypatch):
    """engine bem where Capytaine is not installed: a 422 naming params.engine with the install
    hint, nothing stored."""
    monkeypatch.setattr(rao_kind, "bem_available", lambda: False)
    before = client.get("/api/v1/jobs").json()
    r = client.post("/api/v1/jobs", json={"kind": "rao", "params": rao_params(wigley_id, engine="bem")})
    assert r.status_code == 422, r.text
    assert "params.engine" in r.json()["detail"] and "pip install 'hullab[bem]'" in r.json()["detail"]
    assert client.get("/api/v1/jobs").json() == before


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda p: p["loading"].pop("kyy_m"), "params.loading.kyy_m"),
        (lambda p: p["loading"].pop("kxx_m"), "params.loading.kxx_m"),
        (lambda p: p["loading"].pop("KG_m"), "params.loading.KG_m"),
        (lambda p: p.update(omegas_radps=[1.0, 0.0]), "params.omegas_radps.1"),
        (lambda p: p.update(omegas_radps=[-1.0]), "params.omegas_radps.0"),
        (lambda p: p.update(omegas_radps=[2.0, 1.0]), "params.omegas_radps"),
        (lambda p: p.update(omegas_radps=[]), "params.omegas_radps"),
        (lambda p: p.pop("omegas_radps"), "params.omegas_radps"),
        (lambda p: p.update(omega_range={"min": 1, "max": 5, "n": 10}), "params.omega_range"),
        (lambda p: (p.pop("omegas_radps"), p.update(omega_range={"min": 5, "max": 1, "n": 10})),
         "params.omega_range.max"),
        (lambda p: (p.pop("omegas_radps"), p.update(omega_range={"min": 0, "max": 1, "n": 10})),
         "params.omega_range.min"),
        (lambda p: p.update(headings_deg=[400.0]), "params.headings_deg.0"),
        (lambda p: p.update(headings_deg=[180.0, -10.0]), "params.headings_deg.1"),
        (lambda p: p.update(headings_deg=[180.0, 180.0]), "params.headings_deg"),
        (lambda p: p.update(speeds_mps=[-1.0]), "params.speeds_mps.0"),
        (lambda p: p.update(engine="bem", speeds_mps=[0.0, 2.0]), "params.speeds_mps"),
        (lambda p: p.update(engine="panel"), "params.engine"),
        (lambda p: p.update(wave_amplitude_m=0.0), "params.wave_amplitude_m"),
        (lambda p: p.update(bilge_keels={"length_m": 1.0}), "params.bilge_keels.height_m"),
        (lambda p: p.update(hull_id=999999), "params.hull_id"),
        (lambda p: p["loading"].update(draft_m=0.3), "params.loading.draft_m"),
        (lambda p: p.update(heading_deg=180.0), "params.heading_deg"),
    ],
    ids=["no-kyy", "no-kxx", "no-KG", "zero-omega", "negative-omega", "omegas-unsorted", "no-omegas-list",
         "no-omegas", "omegas-and-range", "range-reversed", "range-zero", "heading-400", "heading-negative",
         "heading-repeated", "negative-speed", "bem-at-speed", "bad-engine", "zero-amplitude",
         "bilge-keel-incomplete", "no-hull", "draft-above-deck", "unknown-field"],
)
def test_bad_rao_params_are_4xx_naming_the_field(client, wigley_id, mutate, field):
    """Bad params: a 4xx problem+json whose detail names the field; no job row is stored."""
    assert_params_refused(client, "rao", mutated(rao_params(wigley_id), mutate), field)


def test_nan_omega_is_refused(client, wigley_id):
    """A NaN literal (Python's json accepts it) is a 422 naming params.omegas_radps.0."""
    body = ('{"kind": "rao", "params": {"hull_id": %d, "loading": {"draft_m": 0.1875, "KG_m": 0.17, '
            '"kxx_m": 0.1, "kyy_m": 0.75}, "omegas_radps": [NaN]}}' % wigley_id)
    r = client.post("/api/v1/jobs", content=body, headers={"Content-Type": "application/json"})
    assert r.status_code == 422 and "params.omegas_radps.0" in r.json()["detail"]
