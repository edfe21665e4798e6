"""The ``msi`` job through the REST API and the in-thread Celery worker (issue 4 contract), on a
ship-scale Wigley I (Journee's form scaled 20x: L 60 m, B 6 m, T 3.75 m, sea water) in head
seas at 5 m/s, JONSWAP Hs 3 m, Tp 8 s."""

import csv
import io

import numpy as np
import pytest
from hullab.physics.hull.generators import wigley1
from hullab.physics.seakeeping.motion_sickness import msi_ohanlon_mccauley

from tests.api.helpers import assert_params_refused, run_job, submit_job, wait_succeeded
from tests.conftest import store_hull

L = 60.0
LOADING = {"draft_m": 3.75, "KG_m": 2.4, "kxx_m": 2.1, "kyy_m": 15.0}
SEA = {"spectrum": "jonswap", "Hs_m": 3.0, "Tp_s": 8.0, "gamma": 3.3}
CG = {"x_m": 30.0, "y_m": 0.0, "z_m": 2.4, "label": "CG"}
BOW = {"x_m": 55.0, "y_m": 0.0, "z_m": 5.0, "label": "bow"}


@pytest.fixture
def ship_id(database) -> int:
    hull = wigley1(length_m=L, breadth_m=6.0, draft_m=3.75, depth_m=5.0, n_stations=21, points=11,
                   name="Wigley I x20")
    return store_hull(database, hull, "test:wigley1x20")


def msi_params(hull_id, **extra):
    params = {"hull_id": hull_id, "loading": dict(LOADING), "speed_mps": 5.0, "heading_deg": 180.0,
              "sea": dict(SEA), "points": [dict(CG), dict(BOW)]}
    params.update(extra)
    return params


def run_msi(client, params) -> dict:
    return run_job(client, "msi", params, timeout_s=60)


def test_cg_against_bow_and_spectral_bookkeeping(client, ship_id):
    """Pitch adds to heave away from G: the bow's RMS and mean absolute vertical acceleration
    and its MSI exceed those at G (head seas, 5 m/s). Bookkeeping, to quadrature precision
    (rel 1e-9 unless stated): int acceleration_spectrum d omega = RMS^2 (m4); mean absolute =
    sqrt(2/pi) RMS (Gaussian); MSI = O'Hanlon & McCauley at (mean abs, mean encounter
    frequency) as Lloyd writes it; int wave spectrum = Hs^2/16 within 2 % (DNV gamma
    normalisation 0.7 %, grid 0.3-6 omega_p); the mean encounter frequency definition is
    stated; the point at G moves with heave alone (vertical RAO = |heave RAO| of the rao job
    on the same grid, within 1e-3: the rao job interpolates its sectional table, msi solves directly)."""
    res = run_msi(client, msi_params(ship_id))["result"]
    cg, bow = res["points"]
    assert (cg["label"], bow["label"]) == ("CG", "bow") and bow["x_m"] == 55.0 and bow["z_m"] == 5.0
    assert bow["rms_vertical_acceleration_mps2"] > 1.5 * cg["rms_vertical_acceleration_mps2"] > 0
    assert bow["msi_percent"] > cg["msi_percent"] >= 0
    omega = np.array(res["omega_radps"])
    for pt in (cg, bow):
        rms = pt["rms_vertical_acceleration_mps2"]
        assert np.trapezoid(pt["acceleration_spectrum"], omega) == pytest.approx(rms**2, rel=1e-9)
        assert pt["mean_abs_vertical_acceleration_mps2"] == pytest.approx(np.sqrt(2 / np.pi) * rms, rel=1e-12)
        expected = msi_ohanlon_mccauley(pt["mean_abs_vertical_acceleration_mps2"],
                                        pt["mean_encounter_frequency_radps"])
        assert pt["msi_percent"] == pytest.approx(float(expected), rel=1e-9)
        assert len(pt["regular_msi_percent"]) == len(omega) == len(pt["acceleration_spectrum"])
        assert 0.5 < pt["mean_encounter_frequency_radps"] < 2.0
    assert np.trapezoid(res["wave_spectrum_m2s"], omega) == pytest.approx(3.0**2 / 16, rel=0.02)
    assert "sqrt(m4/m2)" in res["msi_frequency"]["definition"]
    assert res["sea"]["Hs_m"] == 3.0 and res["sea"]["Tp_s"] == 8.0
    rao = run_job(client, "rao", {
        "hull_id": ship_id, "loading": LOADING, "speeds_mps": [5.0], "headings_deg": [180.0],
        "omegas_radps": omega.tolist()}, timeout_s=60)["result"]
    np.testing.assert_allclose(cg["vertical_rao"], rao["responses"][0]["heave"], rtol=0, atol=1e-3)


def test_msi_increases_with_hs_and_accelerations_scale_linearly(client, ship_id):
    """Linear responses: at fixed Tp and gamma the RMS acceleration scales with Hs exactly (rel
    1e-9) and the mean encounter frequency does not change; so MSI at the bow increases
    strictly with Hs (2, 3, 4 m)."""
    results = [run_msi(client, msi_params(ship_id, sea={**SEA, "Hs_m": hs}))["result"]
               for hs in (2.0, 3.0, 4.0)]
    bows = [r["points"][1] for r in results]
    assert bows[0]["msi_percent"] < bows[1]["msi_percent"] < bows[2]["msi_percent"]
    rms = [b["rms_vertical_acceleration_mps2"] for b in bows]
    freq = [b["mean_encounter_frequency_radps"] for b in bows]
    assert rms[2] == pytest.approx(2 * rms[0], rel=1e-9) and freq[2] == pytest.approx(freq[0], rel=1e-9)


def test_iso2631_boundary_at_2_and_8_hours(client, ship_id):
    """ISO 2631-3 (1985) 10 % MSI boundary (MSS ISOmsi.m): 0.5 sqrt(2/t) m/s^2 for 0.1-0.315 Hz,
    so 0.5 m/s^2 at 2 h and 0.25 m/s^2 at 8 h at the points' mean encounter frequency (here
    0.1-0.315 Hz), exact; the curve for the plot starts at 0.1 Hz with that value and rises as
    f^1.67 above 0.315 Hz. 8 h uses McCauley's exposure model (and says so)."""
    res = run_msi(client, msi_params(ship_id))["result"]
    for pt in res["points"]:
        assert 0.1 <= pt["mean_encounter_frequency_hz"] < 0.315
        assert pt["iso2631_boundary_mps2"] == pytest.approx(0.5, rel=1e-12)
        assert pt["exceeds_iso2631"] == (pt["mean_abs_vertical_acceleration_mps2"] > 0.5)
    curve = res["iso2631_boundary"]
    assert curve["frequency_hz"][0] == pytest.approx(0.1) and curve["acceleration_mps2"][0] == pytest.approx(0.5)
    assert curve["acceleration_mps2"][-1] == pytest.approx(0.5 * 6.8837 * 0.63**1.67, rel=1e-9)
    long = run_msi(client, msi_params(ship_id, exposure_h=8.0))["result"]
    assert long["points"][1]["iso2631_boundary_mps2"] == pytest.approx(0.25, rel=1e-12)
    assert long["points"][1]["msi_model"] == "mccauley"
    assert any("exceeds the 2 h" in w for w in long["points"][1]["warnings"])


def test_regular_wave_msi_curve(client, ship_id):
    """Seed 002 Figs. 8/11/14: MSI per regular wave of amplitude zeta_a (default 0.05 m, 10 cm
    height). Acceleration amplitude = omega_e^2 |s3| zeta_a and MSI = O'Hanlon & McCauley at
    (2/pi) of it (a sinusoid's mean absolute value), rel 1e-9; doubling zeta_a doubles the
    acceleration and raises the curve where it is not zero."""
    res = run_msi(client, msi_params(ship_id))["result"]
    assert res["regular_wave_amplitude_m"] == 0.05
    we = np.abs(res["omega_e_radps"])
    bow = res["points"][1]
    acc = np.array(bow["regular_acceleration_amplitude_mps2"])
    np.testing.assert_allclose(acc, we**2 * np.array(bow["vertical_rao"]) * 0.05, rtol=1e-9)
    np.testing.assert_allclose(bow["regular_msi_percent"], msi_ohanlon_mccauley(2 / np.pi * acc, we),
                               rtol=1e-9, atol=1e-300)
    big = run_msi(client, msi_params(ship_id, regular_wave_amplitude_m=0.1))["result"]["points"][1]
    np.testing.assert_allclose(big["regular_acceleration_amplitude_mps2"], 2 * acc, rtol=1e-9)
    m0, m1 = np.array(bow["regular_msi_percent"]), np.array(big["regular_msi_percent"])
    assert np.all(m1[m0 > 1e-9] > m0[m0 > 1e-9]) and m0.max() > 0


def test_deck_grid_heat_map_and_csv(client, ship_id):
    """Grid {x, y, msi_percent[ny][nx]}: in head seas without roll the rows (y) are equal, MSI
    grows from amidships to the bow, and the cell at (55, 0) equals the point 'bow' (rel 1e-12).
    CSV: one row per point. Identical params reuse the stored result."""
    grid = {"x_min": 5.0, "x_max": 55.0, "nx": 6, "y_min": -2.0, "y_max": 2.0, "ny": 3, "z_m": 5.0}
    params = msi_params(ship_id, grid=grid)
    first = submit_job(client, "msi", params)
    job = wait_succeeded(client, first["job_id"], timeout_s=60)
    res = job["result"]
    g = res["grid"]
    assert g["x"] == pytest.approx([5, 15, 25, 35, 45, 55]) and g["y"] == pytest.approx([-2, 0, 2])
    msi = np.array(g["msi_percent"])
    assert msi.shape == (3, 6)
    np.testing.assert_allclose(msi[0], msi[2], rtol=1e-12)
    assert msi[1, 5] > msi[1, 3] and msi[1, 5] == pytest.approx(res["points"][1]["msi_percent"], rel=1e-12)
    rows = list(csv.reader(io.StringIO(client.get(f"/api/v1/jobs/{job['job_id']}/result.csv").text)))
    assert rows[0][:4] == ["label", "x_m", "y_m", "z_m"] and "msi_percent" in rows[0] and len(rows) == 3
    assert rows[2][0] == "bow"
    again = submit_job(client, "msi", params)
    assert again["reused"] is True and again["job_id"] == first["job_id"]


def test_off_centre_point_in_oblique_seas_says_what_roll_did(client, ship_id):
    """Bow quartering seas (135 deg), a point 2.5 m to port: roll enters s3 = heave + y roll -
    x pitch, so the side point moves differently from the centre-plane one; a centre-plane point
    never needs roll."""
    pts = [{"x_m": 30.0, "y_m": 2.5, "z_m": 5.0}, {"x_m": 30.0, "y_m": 0.0, "z_m": 5.0}]
    res = run_msi(client, msi_params(ship_id, heading_deg=135.0, points=pts))["result"]
    side, centre = res["points"]
    a_side, a_centre = side["rms_vertical_acceleration_mps2"], centre["rms_vertical_acceleration_mps2"]
    assert a_side != pytest.approx(a_centre, rel=1e-6)
    assert not any("roll" in w for w in centre["warnings"])


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda p: p["sea"].update(Hs_m=-1.0), "params.sea.Hs_m"),
        (lambda p: p["sea"].update(Hs_m=0.0), "params.sea.Hs_m"),
        (lambda p: p["sea"].pop("Hs_m"), "params.sea.Hs_m"),
        (lambda p: p["sea"].pop("Tp_s"), "params.sea.Tp_s"),
        (lambda p: p["sea"].update(Tz_s=6.0), "params.sea.Tz_s"),
        (lambda p: p["sea"].update(Tp_s=-8.0), "params.sea.Tp_s"),
        (lambda p: p["sea"].update(gamma=0.5), "params.sea.gamma"),
        (lambda p: p["sea"].update(spectrum="pm"), "params.sea.gamma"),
        (lambda p: p["sea"].update(spectrum="neumann"), "params.sea.spectrum"),
        (lambda p: p["sea"].update(height=1.0), "params.sea.height"),
        (lambda p: p.pop("sea"), "params.sea"),
        (lambda p: p.update(points=[]), "params.points"),
        (lambda p: p.update(points=[{"y_m": 1.0}]), "params.points.0.x_m"),
        (lambda p: p["loading"].pop("kyy_m"), "params.loading.kyy_m"),
        (lambda p: p.update(exposure_h=0.0), "params.exposure_h"),
        (lambda p: p.update(exposure_h=4.0, msi_model="lloyd"), "params.msi_model"),
        (lambda p: p.update(heading_deg=361.0), "params.heading_deg"),
        (lambda p: p.update(speed_mps=-1.0), "params.speed_mps"),
        (lambda p: p.update(regular_wave_amplitude_m=0.0), "params.regular_wave_amplitude_m"),
        (lambda p: p.update(omegas_radps=[0.5, 1.0, 0.0]), "params.omegas_radps.2"),
        (lambda p: p.update(omegas_radps=[0.5, 1.0, 1.5]), "params.omegas_radps"),
        (lambda p: p.update(grid={"x_min": 50, "x_max": 10, "nx": 5, "y_min": 0, "y_max": 1, "ny": 2}),
         "params.grid.x_max"),
        (lambda p: p.update(msi_frequency="median"), "params.msi_frequency"),
        (lambda p: p.update(hull_id=999999), "params.hull_id"),
        (lambda p: p["loading"].update(displacement_kg=1e9, draft_m=None), "params.loading.displacement_kg"),
    ],
    ids=["negative-Hs", "zero-Hs", "no-Hs", "no-period", "two-periods", "negative-Tp", "gamma-below-1",
         "gamma-for-pm", "unknown-spectrum", "unknown-sea-field", "no-sea", "no-points", "point-no-x",
         "no-kyy", "zero-exposure", "lloyd-at-4h", "heading-361", "negative-speed", "zero-regular-amplitude",
         "zero-omega", "too-few-omegas", "grid-reversed", "bad-frequency-choice", "no-hull", "too-heavy"],
)
def test_bad_msi_params_are_4xx_naming_the_field(client, ship_id, mutate, field):
    """Bad params: a 4xx problem+json whose detail names the field; no job row is stored."""
    params = msi_params(ship_id)
    mutate(params)
    params["loading"] = {k: v for k, v in params.get("loading", {}).items() if v is not None}
    assert_params_refused(client, "msi", params, field)
