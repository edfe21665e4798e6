"""Validation workbench on parametric roll (issue 6): hidden effects are found and the error falls.

The "measurements" come from hullab.workbench.synth.parametric_roll, a truth simulator
written apart from the diagnosed model (scipy DOP853 in SI units; the linear GM variation from
the GZ slope on the wave, not the model's waterplane-inertia GM; 10-crest Fourier series and
cubic splines, not the model's 16-crest spline or 2-deg RestoringTable; the wave phase from the
formula, not demodulated from wave_m; a list as a heeling moment) with Gaussian noise on the roll.
The model (kinds/parametric_roll/) is a fixed-step RK4 compared through the log-compressed
roll envelope, since the phase of parametric roll cannot be reproduced.

Records: the seed 001 containership (design loading, head seas, lambda = L = 275 m, H = 3 m,
speed tuned to w_e = 2 w0 with the dry inertia, as the roll/one_dof tests tune it), and its
scantling loading (GM 0.275 m) in following seas, H = 1 m. The wave train passes after a few
hundred seconds and the record ends with the free decay: without it the linear damping cannot be
told from the GM variation (see test_record_in_waves_throughout...). The effects other than the
parametric excitation act on a roll that has grown, so they are diagnosed on the iteration that
already has the parametric excitation.

Criteria: the hidden effect ranks first with verdict missing_effect, its fitted magnitude is
within 10 % of the hidden one, and adding it at least halves the model error, the RMS of the
model's envelope minus the noise-free truth's envelope (both M + A, no noise floor); the
pure-noise controls give no_significant_missing_effect.
"""

import math
import time

import numpy as np
import pytest

from hullab.physics.constants import G
from hullab.physics.hull.library import containership
from hullab.physics.loading import Loading
from hullab.physics.roll.ikeda import roll_geometry
from hullab.workbench.iteration import run_iteration
from hullab.workbench.kinds import model_for
from hullab.workbench.kinds.parametric_roll import _EnvelopeOperator, _rice_mean
from hullab.workbench.synth import synthesize
from tests.physics.validation_helpers import diagnosed

PE = "roll.parametric_excitation"
LAMBDA = 275.0
DESIGN_LOADING = {"draft_m": 10.3, "KG_m": 13.678, "LCG_m": 130.287, "kxx_m": 11.4}
SCANTLING_LOADING = {"draft_m": 12.5, "KG_m": 14.996, "LCG_m": 130.287, "kxx_m": 11.1}


@pytest.fixture(scope="module")
def hull():
    return containership()


def _tuned_speed(hull, loading: dict, heading_deg: float, ratio: float = 2.0, a44: float = 0.0) -> float:
    """Speed [m/s] at which w_e = ratio x w_phi, w_phi = sqrt(W GM / (I44 (1 + a44))) (dry
    inertia, as the synthetic truth), on a lambda = 275 m wave (deep water)."""
    geom = roll_geometry(hull, Loading(**loading))
    w_phi = math.sqrt(G * geom.gm_m / (loading["kxx_m"] ** 2 * (1 + a44)))
    k = 2 * math.pi / LAMBDA
    return abs(ratio * w_phi - math.sqrt(G * k)) / (k * abs(math.cos(math.radians(heading_deg))))


def _tuned_condition(hull, loading: dict, heading_deg: float, wave_height_m: float, duration_s: float,
                     wave_duration_s: float, sample_dt_s: float, over: dict) -> dict:
    """Conditions at the speed tuned to w_e = 2 w_phi on the lambda = 275 m wave, roll 1 deg at
    the start, 3 % linear damping; ``over`` replaces any entry."""
    return {"loading": loading, "speed_mps": _tuned_speed(hull, loading, heading_deg), "heading_deg": heading_deg,
            "wave_height_m": wave_height_m, "wave_length_m": LAMBDA, "initial_roll_deg": 1.0,
            "linear_damping_ratio": 0.03, "duration_s": duration_s, "wave_duration_s": wave_duration_s,
            "sample_dt_s": sample_dt_s} | over


def _design(hull, **over) -> dict:
    return _tuned_condition(hull, DESIGN_LOADING, heading_deg=180.0, wave_height_m=3.0, duration_s=800.0,
                            wave_duration_s=300.0, sample_dt_s=0.5, over=over)


def _scantling(hull, **over) -> dict:
    return _tuned_condition(hull, SCANTLING_LOADING, heading_deg=0.0, wave_height_m=1.0, duration_s=1500.0,
                            wave_duration_s=600.0, sample_dt_s=1.0, over=over)


def _diagnose(hull, conditions, measurement, effects=()):
    return diagnosed("parametric_roll", hull, conditions, measurement, effects)


def _envelope_error(prep, prediction, truth) -> float:
    """RMS [deg] of the envelope M + A of the model's roll minus that of the noise-free truth, on
    the fitting grid."""
    y_true = np.interp(prep.measurement.x, truth.x, truth.y)
    em, am = prep.env.parts(np.asarray(prediction, dtype=float))
    et, at = prep.env.parts(y_true)
    return float(np.sqrt(np.mean((em + am - et - at) ** 2)))


def _summary(d):
    return [(c["effect"], round(c["score"] or 0, 1), c["rejected"]) for c in d["candidates"]]


@pytest.mark.parametrize("hidden,magnitude,with_pe", [
    (PE, {"gm_scale": 0.6}, None),
    ("roll.quadratic_damping", {"b2": 0.3}, 1.0),
    ("roll.cubic_damping", {"b3": 2.0}, 1.0),
    ("roll.nonlinear_restoring", {}, 1.0),
    ("roll.heel_bias", {"phi0_deg": 1.5}, 0.6),
])
def test_hidden_effect_is_ranked_first_and_error_halves(hull, hidden, magnitude, with_pe):
    """Design loading, head seas, 1 % noise. The parametric excitation alone is diagnosed from
    the base; every other effect is hidden together with it (gm_scale ``with_pe``) and diagnosed
    from the iteration that has it (the added inertia: see the next test). Tolerances: fitted
    magnitude within 10 %, envelope error vs the noise-free truth at least halved."""
    hidden_all = {hidden: magnitude}
    effects = ()
    if with_pe is not None:
        hidden_all[PE] = {"gm_scale": with_pe}
        effects = (PE,)
    cond = _design(hull)
    m = synthesize(hull, "parametric_roll", cond, hidden_all, noise_relative=0.01, seed=3)
    truth = synthesize(hull, "parametric_roll", cond, hidden_all, noise_relative=0.0)
    model, prep, current, ev0, d = _diagnose(hull, cond, m, effects)
    assert ev0["compares"] == "envelope"
    assert d["verdict"] == "missing_effect", _summary(d)
    best = d["candidates"][0]
    assert best["effect"] == hidden, _summary(d)
    for name, value in magnitude.items():
        assert best["fitted"][name] == pytest.approx(value, rel=0.10)
    fit1, _ = run_iteration(model, prep, effects + (hidden,), start=current.values)
    assert _envelope_error(prep, fit1.prediction, truth) <= 0.5 * _envelope_error(prep, current.prediction, truth)


def test_added_inertia_is_found_beside_the_gm_variation(hull):
    """The added inertia moves the roll frequency, which a phase-free envelope does not see; it
    acts only through the tuning w_e/w_phi, i.e. through the growth rate, as the GM variation
    and the linear damping do, so its parameter is strongly correlated with theirs. Hidden
    a44 = 0.15 with gm_scale 0.6, the speed tuned to the wet roll frequency: with the GM
    variation in the model, the evidence on the effective sample size still recommends the
    added inertia, fitted within 15 % of 0.15 (correlation is reported, not a reason to refuse
    an effect the data support)."""
    cond = _design(hull, speed_mps=_tuned_speed(hull, DESIGN_LOADING, 180.0, a44=0.15))
    hidden = {PE: {"gm_scale": 0.6}, "roll.added_inertia": {"a44": 0.15}}
    m = synthesize(hull, "parametric_roll", cond, hidden, noise_relative=0.01, seed=3)
    *_, d = _diagnose(hull, cond, m, (PE,))
    assert d["recommendation"] == {"add": ["roll.added_inertia"], "remove": []}, _summary(d)
    assert d["recommended_move"]["fitted"]["a44"] == pytest.approx(0.15, rel=0.15)


@pytest.mark.parametrize("which,b2", [("design", 0.3), ("scantling", 1.0)])
def test_two_hidden_effects_are_found_in_two_iterations(hull, which, b2):
    """Parametric excitation (gm_scale 1) and quadratic damping hidden together, on the design
    loading in head seas and on the scantling loading (GM 0.275 m) in following seas: the first
    diagnosis finds the parametric excitation (only it can make the roll grow), the second the
    quadratic damping (the saturation); both magnitudes within 5 % at the end, and the envelope
    error vs the noise-free truth below 2 % of the largest envelope (from > 10 % at the base)."""
    cond = _design(hull) if which == "design" else _scantling(hull)
    hidden = {PE: {"gm_scale": 1.0}, "roll.quadratic_damping": {"b2": b2}}
    m = synthesize(hull, "parametric_roll", cond, hidden, noise_relative=0.01, seed=5)
    truth = synthesize(hull, "parametric_roll", cond, hidden, noise_relative=0.0)
    found, effects = [], ()
    for _ in range(2):
        model, prep, current, ev, d = _diagnose(hull, cond, m, effects)
        assert d["verdict"] == "missing_effect", _summary(d)
        found.append(d["candidates"][0]["effect"])
        effects = effects + (found[-1],)
        if len(found) == 1:
            base_error = _envelope_error(prep, current.prediction, truth)
    assert found == [PE, "roll.quadratic_damping"]
    final, _ = run_iteration(model, prep, effects, start=current.values)
    assert final.values["gm_scale"] == pytest.approx(1.0, rel=0.05)
    assert final.values["b2"] == pytest.approx(b2, rel=0.05)
    top = float(np.max(prep.observed_envelope))
    assert base_error > 0.10 * top
    assert _envelope_error(prep, final.prediction, truth) < 0.02 * top


@pytest.mark.parametrize("which,over,noise,seed", [
    ("design", {"speed_mps": 17.0, "initial_roll_deg": 5.0}, 0.02, 11),
    ("design", {"speed_mps": 17.0, "initial_roll_deg": 5.0}, 0.005, 12),
    ("scantling", {"speed_mps": 2.0, "initial_roll_deg": 3.0}, 0.02, 13),
])
def test_pure_noise_gives_no_significant_missing_effect(hull, which, over, noise, seed):
    """Truth = the base physics (calm linear restoring, linear damping) + noise: a roll decaying
    in waves away from the parametric resonance (w_e/w0 = 2.26 in head seas, 0.67 at the
    scantling loading in following seas), two loadings and two noise levels: no candidate may be
    significant."""
    cond = (_design(hull) if which == "design" else _scantling(hull)) | over
    m = synthesize(hull, "parametric_roll", cond, {}, noise_relative=noise, seed=seed)
    *_, d = _diagnose(hull, cond, m)
    assert d["verdict"] == "no_significant_missing_effect", _summary(d)


def test_complete_model_leaves_no_significant_effect(hull):
    """Only the parametric excitation hidden (scantling loading, following seas): once it is in
    the model nothing else is significant (the remaining residual is noise and the model's
    own discretisation)."""
    cond = _scantling(hull)
    hidden = {PE: {"gm_scale": 0.6}}
    m = synthesize(hull, "parametric_roll", cond, hidden, noise_relative=0.01, seed=7)
    *_, current, _, d = _diagnose(hull, cond, m, (PE,))
    assert current.values["gm_scale"] == pytest.approx(0.6, rel=0.05)
    assert d["verdict"] == "no_significant_missing_effect", _summary(d)


def test_record_in_waves_throughout_cannot_separate_gm_variation_from_damping(hull):
    """Physics limit: while the wave acts, the growth rate depends on (GM variation - damping)
    only (damped Mathieu: sigma = w (h/4 - zeta) at tuning), so a record without a decay in calm
    water cannot calibrate b1 apart from gm_scale. The diagnosis must not pretend otherwise: the
    parametric candidate explains the residual but is rejected (it runs along the b1-gm_scale
    valley to a bound, or is flagged unidentifiable)."""
    cond = _design(hull, duration_s=500.0, wave_duration_s=2000.0)
    m = synthesize(hull, "parametric_roll", cond, {PE: {"gm_scale": 0.6}}, noise_relative=0.01, seed=3)
    *_, d = _diagnose(hull, cond, m)
    row = next(c for c in d["candidates"] if c["effect"] == PE)
    assert row["explained_share"] > 0.9
    assert row["rejected"], row


def test_beam_seas_have_no_parametric_candidate(hull):
    """In beam seas the wave has no length along the hull, so GZ does not vary along it: the
    parametric excitation is not a candidate and asking for it names the reason."""
    cond = _design(hull, heading_deg=90.0, speed_mps=0.0, initial_roll_deg=3.0, duration_s=300.0)
    m = synthesize(hull, "parametric_roll", cond, {}, noise_relative=0.01, seed=1)
    model = model_for("parametric_roll")
    prep = model.prepare(hull, cond, m)
    assert PE not in [e.id for e in model.candidates(prep)]
    with pytest.raises(ValueError, match="no length along the hull"):
        run_iteration(model, prep, (PE,))


def test_wave_phase_and_amplitude_are_read_from_wave_m(hull):
    """The model's crest phase theta(t) and amplitude ratio a(t), demodulated from the recorded
    elevation at G, match the truth's formula theta = sign(k_x)(w_e t - psi) within 0.02 rad and
    a = 1 within 2 % while the wave acts (away from the ends), and a < 0.02 once it has passed."""
    cond = _design(hull, wave_phase_deg=40.0)
    m = synthesize(hull, "parametric_roll", cond, {}, noise_relative=0.0)
    model = model_for("parametric_roll")
    prep = model.prepare(hull, cond, m)
    t_half = prep.measurement.x[0] + 0.5 * (prep.dt / prep.substeps) * np.arange(prep.wave_theta.size)
    k = 2 * math.pi / LAMBDA
    omega_e = math.sqrt(G * k) + k * cond["speed_mps"]
    theta = -(omega_e * t_half - math.radians(40.0))  # head seas: k_x < 0
    on = (t_half > 50) & (t_half < 250)
    err = np.angle(np.exp(1j * (prep.wave_theta[on] - theta[on])))
    assert np.max(np.abs(err)) < 0.02
    assert np.max(np.abs(prep.wave_amp[on] - 1)) < 0.02
    assert np.max(prep.wave_amp[t_half > 400]) < 0.02


def test_gm_variation_of_model_and_truth_routes_agree(hull):
    """The model's GM on the wave (waterplane inertia of the balanced hull, IMO route) and the
    truth's (slope of gz_curve on the wave at 0.5 deg) are different computations of the same
    quantity: at the design loading on H = 3 m, lambda = L they agree within 2 % of the calm GM
    at crest amidships and trough amidships (seed 001 Fig. 8: GM much lower on the crest)."""
    from hullab.physics.stability.gz import gz_curve
    from hullab.workbench.kinds.parametric_roll import _gm_on_wave
    from hullab.physics.waves import RegularWave

    loading = Loading(**DESIGN_LOADING)
    gm_model = _gm_on_wave(hull, loading, 3.0, LAMBDA, 2)  # crest at G, trough at G
    x_g = DESIGN_LOADING["LCG_m"]
    gm_truth = [float(gz_curve(hull, loading, [0.0, 0.5], wave=RegularWave(LAMBDA, 3.0, x_g + f * LAMBDA)).gz_m[1])
                / math.sin(math.radians(0.5)) for f in (0.0, 0.5)]
    gm = roll_geometry(hull, loading).gm_m
    assert gm_model[0] < 0.7 * gm < gm_model[1]
    assert np.max(np.abs(np.array(gm_truth) - gm_model)) < 0.02 * gm


def test_envelope_operator_closed_forms():
    """Roll 2 + 10 e^(sigma t) sin(r w0 t + phase) deg, 6 samples per period: M = 2 within 0.05
    deg and A = 10 e^(sigma t) within 1.5 % at every sample, ends included, for every phase, for
    r = 0.8, 1, 1.25 and sigma = 0, +-0.01 1/s (the envelope is phase-free). White noise of unit
    variance: the mean amplitude over 300 records equals the Rice mean at zero signal,
    (sqrt(pi)/2) s_n, within 1.5 %."""
    w0, n = 0.381, 150
    dt = 2 * math.pi / w0 / 6
    op = _EnvelopeOperator(n, dt, w0)
    t = dt * np.arange(n)
    for ratio in (1.0, 0.8, 1.25):
        for sigma in (0.0, 0.01, -0.01):
            for phase in np.linspace(0, math.pi, 7):
                a = 10.0 * np.exp(sigma * t)
                mean, amp = op.parts(2.0 + a * np.sin(ratio * w0 * t + phase))
                assert np.max(np.abs(mean - 2.0)) < 0.05
                assert np.max(np.abs(amp / a - 1)) < 0.015
    rng = np.random.default_rng(0)
    means = [op.parts(rng.normal(0.0, 1.0, n))[1][30:-30].mean() for _ in range(300)]
    floor = float(_rice_mean(np.zeros(1), math.sqrt(op.noise_gain[n // 2]))[0])
    assert np.mean(means) == pytest.approx(floor, rel=0.015)


def test_full_diagnosis_time(hull):
    """One full diagnosis (prepare, iteration 0, six candidate fits, ranking) of the 800 s
    design-loading record takes under 10 s of CPU (about 2 s measured on the 2-core dev machine;
    the target is 5 s)."""
    cond = _design(hull)
    m = synthesize(hull, "parametric_roll", cond, {PE: {"gm_scale": 1.0}, "roll.quadratic_damping": {"b2": 0.3}},
                   noise_relative=0.01, seed=3)
    t0 = time.process_time()
    *_, d = _diagnose(hull, cond, m)
    assert time.process_time() - t0 < 10.0
    assert d["candidates"][0]["effect"] == PE


@pytest.mark.parametrize("rho", [0.0, 0.5, 0.9])
def test_band_noise_carries_coloured_noise_to_the_roll_frequency(rho):
    """The noise the envelope sees near w0 (kinds.parametric_roll._band_noise_std): for AR(1)
    noise x[i] = rho x[i-1] + e[i], its spectrum at w0 is that of white noise of standard
    deviation sigma_e / sqrt(1 - 2 rho cos(w0 dt) + rho^2) (within 20 %); white noise (rho 0)
    keeps the high-band estimate (within 10 %). Noise only, 30 samples per roll period."""
    import math

    import numpy as np

    from hullab.workbench.kinds.parametric_roll import _band_noise_std, _noise_std

    rng = np.random.default_rng(7)
    w0, n = 0.33, 6000
    dt = 2 * math.pi / w0 / 30
    e = rng.normal(0.0, 0.1, n)
    x = np.zeros(n)
    for i in range(1, n):
        x[i] = rho * x[i - 1] + e[i]
    t = dt * np.arange(n)
    white = _noise_std(t, x, w0)
    band = _band_noise_std(t, x, w0, white)
    want = 0.1 / math.sqrt(1 - 2 * rho * math.cos(w0 * dt) + rho**2)
    assert band == pytest.approx(want, rel=0.2)
    if rho == 0.0:
        assert band == pytest.approx(white, rel=0.1)
