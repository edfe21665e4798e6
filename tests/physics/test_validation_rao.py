"""Validation workbench on RAOs (issue 6): hidden effects are found and the error falls.

The "measurements" come from hullab.workbench.synth.rao, a truth simulator written apart
from the diagnosed model (kinds/rao.py): Froude-Krylov forces by the divergence theorem over each
section's immersed area (the model integrates the contour), the forward-speed terms from the
substantial-derivative operator (i w_e - U d/dx) applied to the sectional momentum (the model
uses STF's closed forms), the exact pitch stiffness about G, the viscous roll damping as
time-domain moments of the roll rate (laminar + power-law turbulent friction, quadratic eddy
making, lift) solved by harmonic balance with three harmonics (the model linearises Ikeda's
components at the response amplitude by a root search), the roll added inertia scaled before
assembly (the model corrects the sway-eliminated impedance), the sectional coefficients solved
at each frequency (the model interpolates a table). Gaussian noise is added.

Criteria (as for roll decay): the hidden effect ranks first with verdict missing_effect (its
fitted viscous_scale or a44_scale within 10 % of the hidden one), and adding it at least halves the model
error (RMS of model minus the noise-free truth); two hidden effects are found in two
iterations with the final RMSE within 25 % of the noise level; the pure-noise control (truth =
base physics + noise) gives no_significant_missing_effect, on two hulls and two noise levels.
"""

import json
import math
import warnings
from functools import lru_cache

import numpy as np
import pytest

from hullab.physics.constants import G
from hullab.physics.hull.library import containership, wigley_demo
from hullab.physics.loading import Loading
from hullab.physics.seakeeping.roll import roll_rao
from hullab.physics.seakeeping.strip_theory import heave_pitch_raos
from hullab.workbench.catalog import get_effect
from hullab.workbench.iteration import run_iteration
from hullab.workbench.kinds import model_for
from hullab.workbench.model import Measurement
from hullab.workbench.synth import synthesize
from tests.physics.validation_helpers import diagnosed, follow

SHIP_LOADING = {"draft_m": 10.3, "KG_m": 13.678, "LCG_m": 130.287, "kxx_m": 11.4, "kyy_m": 68.0}
WIGLEY_LOADING = {"draft_m": 0.25, "KG_m": 0.15, "kxx_m": 0.14, "kyy_m": 1.0, "water": "fresh"}
HULLS = {"ship": (containership, SHIP_LOADING, 275.0), "wigley": (wigley_demo, WIGLEY_LOADING, 4.0)}
VISCOUS, FORWARD, INERTIA = "rao.viscous_roll_damping", "rao.forward_speed", "rao.roll_added_inertia"


def _conditions(hull: str, mode: str, fn: float = 0.0, heading: float | None = None) -> dict:
    _, loading, length = HULLS[hull]
    cond = {"loading": dict(loading), "mode": mode, "speed_mps": fn * math.sqrt(G * length)}
    if heading is not None:
        cond["heading_deg"] = heading
    return cond


@lru_cache(maxsize=None)
def _synth(hull: str, conditions: str, hidden: str, noise: float, seed: int) -> Measurement:
    warnings.simplefilter("ignore")
    return synthesize(HULLS[hull][0](), "rao", json.loads(conditions), json.loads(hidden), noise_relative=noise,
                      seed=seed)


def _data(hull, cond, hidden, noise, seed):
    key = (hull, json.dumps(cond, sort_keys=True), json.dumps(hidden, sort_keys=True))
    return _synth(*key, noise, seed), _synth(*key, 0.0, 0).y


def _diagnose(hull, conditions, measurement, effects=(), prep=None):
    return diagnosed("rao", HULLS[hull][0](), conditions, measurement, effects, prep)


def _rms(e):
    return float(np.sqrt(np.mean(np.asarray(e) ** 2)))


@pytest.mark.parametrize("hull,mode,fn,heading,hidden,noise", [
    ("ship", "roll", 0.0, 90.0, {VISCOUS: {"viscous_scale": 1.0}}, 0.01),
    ("wigley", "roll", 0.0, 60.0, {VISCOUS: {"viscous_scale": 1.5}}, 0.02),
    ("ship", "heave", 0.2, 180.0, {FORWARD: {}}, 0.01),
    ("wigley", "pitch", 0.3, 180.0, {FORWARD: {}}, 0.02),
    ("ship", "pitch", 0.25, 150.0, {FORWARD: {}}, 0.01),
    ("wigley", "heave", 0.25, 180.0, {FORWARD: {}}, 0.01),
    ("ship", "roll", 0.0, 90.0, {INERTIA: {"a44_scale": 1.4}}, 0.01),
    ("wigley", "roll", 0.0, 60.0, {INERTIA: {"a44_scale": 0.6}}, 0.02),
])
def test_hidden_effect_is_ranked_first_and_error_halves(hull, mode, fn, heading, hidden, noise):
    """Viscous roll damping hidden in a zero-speed roll RAO (containership in beam seas,
    Wigley at 60 deg), forward speed hidden in heave and pitch at Fn 0.2-0.3 (head and bow
    seas), the roll added inertia scaled (both hulls): the effect ranks first, its fitted
    parameter within 10 %, the error at least halves."""
    cond = _conditions(hull, mode, fn, heading)
    m, truth = _data(hull, cond, hidden, noise, 3)
    model, prep, current, ev0, d = _diagnose(hull, cond, m)
    assert d["verdict"] == "missing_effect", d["summary"]
    (eid, magnitudes), = hidden.items()
    best = d["candidates"][0]
    assert best["effect"] == eid
    for name, value in magnitudes.items():
        assert best["fitted"][name] == pytest.approx(value, rel=0.10)
    fit1, _ = run_iteration(model, prep, (eid,), start=current.values)
    assert _rms(fit1.prediction - truth) <= 0.5 * _rms(current.prediction - truth)


@pytest.mark.parametrize("hull,fn,heading,hidden,noise", [
    ("ship", 0.2, 120.0, {VISCOUS: {"viscous_scale": 1.0}, FORWARD: {}}, 0.01),
    ("wigley", 0.2, 120.0, {VISCOUS: {"viscous_scale": 2.0}, FORWARD: {}}, 0.02),
    ("ship", 0.0, 90.0, {INERTIA: {"a44_scale": 0.6}, VISCOUS: {"viscous_scale": 1.0}}, 0.01),
    ("wigley", 0.2, 120.0, {INERTIA: {"a44_scale": 1.3}, FORWARD: {}}, 0.01),
])
def test_two_hidden_effects_are_found_in_two_iterations(hull, fn, heading, hidden, noise):
    """Two effects hidden in one roll RAO - viscous damping with the forward-speed terms at Fn 0.2
    in bow-quartering seas (120 deg; the encounter frequency moves the peak, which viscous damping
    alone cannot do, so forward speed comes first), added inertia with viscous damping at zero
    speed, added inertia with forward speed: following the recommendations (one at a time, or both
    at once when the joint move wins) ends in exactly the hidden model; the
    final RMSE is the noise level (within 25 %), the fitted parameters within 5 % of the hidden
    ones and the model within a quarter of the noise from the noise-free truth."""
    cond = _conditions(hull, "roll", fn, heading)
    m, truth = _data(hull, cond, hidden, noise, 5)
    effects, steps, prep = follow("rao", HULLS[hull][0](), cond, m)
    assert set(effects) == set(hidden), [s["summary"] for s in steps]
    model = model_for("rao")
    fit2, ev_final = run_iteration(model, prep, effects)
    sigma = noise * float(np.max(np.abs(truth)))
    assert ev_final["metrics"]["rmse"] == pytest.approx(sigma, rel=0.25)
    for magnitudes in hidden.values():
        for name, value in magnitudes.items():
            assert fit2.values[name] == pytest.approx(value, rel=0.05)
    assert _rms(fit2.prediction - truth) < 0.25 * sigma


@pytest.mark.parametrize("noise,seed", [(0.01, 11), (0.03, 12)])
def test_pure_noise_gives_no_significant_missing_effect(noise, seed):
    """Truth = the base physics (zero-speed potential strip theory at the wave frequency) + noise:
    no candidate may be significant - roll of both hulls at zero speed and at Fn 0.2 (120 deg),
    heave and pitch at Fn 0.25 in head seas."""
    for hull, mode, fn, heading in (("ship", "roll", 0.0, 90.0), ("wigley", "roll", 0.0, 90.0),
                                    ("ship", "roll", 0.2, 120.0), ("wigley", "heave", 0.25, 180.0),
                                    ("ship", "pitch", 0.25, 180.0)):
        cond = _conditions(hull, mode, fn, heading)
        m, _ = _data(hull, cond, {}, noise, seed)
        *_, d = _diagnose(hull, cond, m)
        assert d["verdict"] == "no_significant_missing_effect", (hull, mode, [(c["effect"], c["score"])
                                                                             for c in d["candidates"]])


def test_viscous_effect_reproduces_library_roll_rao():
    """viscous_scale = 1 is roll_rao(viscous=True) (Ikeda's linearisation by the library's
    relaxed fixed point converged to 1e-9, our Illinois root search on the sway-eliminated
    impedance from the interpolated section table): equal to 1e-4 of the peak, at zero speed
    (beam seas) and with the forward-speed effect at 8 m/s (120 deg, lift and speed factors in)."""
    hull = containership()
    loading = Loading(**SHIP_LOADING)
    model = model_for("rao")
    w = np.linspace(0.2, 0.6, 30)
    for speed, heading, effects in ((0.0, 90.0, (VISCOUS,)), (8.0, 120.0, (VISCOUS, FORWARD))):
        cond = {"loading": dict(SHIP_LOADING), "mode": "roll", "speed_mps": speed, "heading_deg": heading,
                "wave_height_m": 3.0}
        prep = model.prepare(hull, cond, Measurement("rao", "omega_radps", "rao", w, np.ones_like(w)))
        ours = model.predict(prep, effects, {"viscous_scale": 1.0})
        lib = np.abs(roll_rao(hull, loading, w, speed, heading, wave_amplitude_m=1.5, tol=1e-9, max_iter=400).roll)
        assert np.max(np.abs(ours - lib)) < 1e-4 * lib.max()


def test_truth_base_agrees_with_library_strip_theory():
    """The truth's independent code (area-integral Froude-Krylov, operator-form radiation, its own
    sway-roll assembly) against heave_pitch_raos / roll_rao(viscous=False) on the same
    frequencies, no hidden effect: heave and roll within 0.2 % of the peak; pitch within 1.5 %
    (the truth's pitch stiffness about G includes the parallel-axis term rho g A_wp x_F^2, which
    heave_pitch_raos leaves out: 1.1 % of C55 for the containership, whose LCF is 7.2 m from G)."""
    hull = containership()
    loading = Loading(**SHIP_LOADING)
    for mode, tol in (("heave", 0.002), ("pitch", 0.015), ("roll", 0.002)):
        t = _synth("ship", json.dumps(_conditions("ship", mode), sort_keys=True), "{}", 0.0, 0)
        if mode == "roll":
            lib = np.abs(roll_rao(hull, loading, t.x, 0.0, 90.0, viscous=False).roll)
        else:
            r = heave_pitch_raos(hull, loading, t.x, 0.0, 180.0)
            lib = np.abs(r.heave if mode == "heave" else r.pitch)
        assert np.max(np.abs(t.y - lib)) < tol * lib.max(), mode


def test_applicability_regimes_and_metrics():
    """Forward speed is not a candidate at zero speed, the roll effects not in heave; the regime
    breakdown has the three bands around the measured peak with the worst flagged; the peak
    error is reported (the base roll peak is > 20 % above the viscous truth's: 33 vs 25)."""
    cond = _conditions("ship", "roll")
    m, _ = _data("ship", cond, {VISCOUS: {"viscous_scale": 1.0}}, 0.01, 3)
    model, prep, current, ev, d = _diagnose("ship", cond, m)
    assert sorted(c["effect"] for c in d["candidates"]) == [INERTIA, VISCOUS]
    assert model.applicable(prep, get_effect(FORWARD))[0] is False
    names = [b["regime"] for b in ev["regimes"]["bands"]]
    assert names == ["below resonance (< 0.8 w_ref)", "resonance (0.8-1.2 w_ref)", "above resonance (> 1.2 w_ref)"]
    worst = [b for b in ev["regimes"]["bands"] if b["worst"]]
    assert worst and worst[0]["regime"].startswith("resonance")
    assert ev["metrics"]["peak_amplitude_error_percent"] > 20
    heave = _conditions("wigley", "heave", 0.25, 180.0)
    mh, _ = _data("wigley", heave, {}, 0.01, 11)
    hprep = model.prepare(wigley_demo(), heave, mh)
    assert model.applicable(hprep, get_effect(VISCOUS))[0] is False
    assert model.applicable(hprep, get_effect(INERTIA))[0] is False
    assert model.applicable(hprep, get_effect(FORWARD))[0] is True


@pytest.mark.parametrize("change,message", [
    ({"mode": None}, "conditions.mode"),
    ({"mode": "roll", "heading_deg": 180.0}, "conditions.heading_deg"),
    ({"mode": "pitch", "loading": {"draft_m": 0.25, "KG_m": 0.15, "water": "fresh"}}, "conditions.loading.kyy_m"),
    ({"mode": "roll", "wave_steepness": 0.5}, "conditions.wave_steepness"),
    ({"mode": "roll", "speed_mps": -1.0}, "conditions.speed_mps"),
    ({"mode": "roll", "bilge_keels": {"length_m": 1.0}}, "conditions.bilge_keels.height_m"),
])
def test_bad_conditions_name_the_field(change, message):
    """Errors name the offending conditions field."""
    cond = {**_conditions("wigley", "roll"), **change}
    w = np.linspace(2.0, 6.0, 10)
    with pytest.raises(ValueError, match=message.replace(".", r"\.")):
        model_for("rao").prepare(wigley_demo(), cond, Measurement("rao", "omega_radps", "rao", w, np.ones_like(w)))


def test_an_addition_stuck_in_a_local_minimum_is_refitted():
    """A roll RAO whose added inertia (a44 x 1.645) moves the peak well below the base model's: a
    warm-started fit of the added inertia stops in a local minimum worse than the base (the
    seed-2 self-check case, 1.8 % white noise). An addition contains the model it extends, so
    moves.fit_move refits it from spread starts: the addition ranks first, significant, with
    a44_scale within 10 % of the truth and less residual than the base (reference: the hidden
    value; the base fit's RSS)."""
    cond = _conditions("ship", "roll", heading=90.0)
    m = _synth("ship", json.dumps(cond, sort_keys=True), json.dumps({INERTIA: {"a44_scale": 1.6454560789609112}}),
               0.01797112183172298, 22564072)
    *_, d = _diagnose("ship", cond, m)
    add = next(r for r in d["moves"] if r["move"] == "add" and r["add"] == [INERTIA])
    assert add["significant"] and not add["worse_fit"], add
    assert d["recommendation"]["add"] == [INERTIA]
    assert add["fitted"]["a44_scale"] == pytest.approx(1.645, rel=0.1)
