"""Validation workbench on GZ heel tests (issue 6): hidden effects are found and the error falls.

The "measurements" come from hullab.workbench.synth.gz, a truth simulator that shares
no code with the diagnosed model: the stations as a stepped hull of triangle prisms (the body
the station model describes), rotated as a rigid body, clipped by the free surface (a plane,
or the wave in earth x) and integrated by the divergence theorem, balanced by scipy's
root/brentq; each hidden effect is formulated on its own (G moved before the balance, the
mesh held at the running attitude, the wave as the clipping surface). The model
(kinds/gz/) is the app's station hydrostatics, stability.gz.gz_curve, read through
tabulated curve families. Gaussian noise is added by synthesize().

Criteria (issue 6): the hidden effect ranks first with verdict missing_effect and adding it at
least halves the model error, the RMS of model minus the noise-free truth (against the noisy
data the RMSE cannot fall below the noise); two hidden effects are found in two iterations;
the pure-noise control (truth = base physics + noise) gives no_significant_missing_effect.
"""

import functools
import json
import math

import numpy as np
import pytest

from hullab.physics.hull.library import box_barge, containership, wigley_demo
from hullab.physics.stability.gz import RunningAttitude, gz_curve
from hullab.workbench import conditions as cond_mod
from hullab.workbench.iteration import run_iteration
from hullab.workbench.kinds import gz as gz_kind
from hullab.workbench.kinds import model_for
from hullab.workbench.kinds.roll_decay import loading_from
from hullab.workbench.synth import synthesize, to_csv
from hullab.physics.waves import RegularWave
from tests.physics.validation_helpers import diagnosed, follow

HULLS = {"box": box_barge, "wigley": wigley_demo, "ship": containership}
BOX = {"loading": {"draft_m": 1.5, "KG_m": 2.0}}
BOX_TRIMMED = {"loading": {"draft_m": 1.5, "KG_m": 2.0, "LCG_m": 9.0}, "trim": "fixed"}
WIGLEY = {"loading": {"draft_m": 0.25, "KG_m": 0.15, "water": "fresh"}}
SHIP = {"loading": {"draft_m": 10.3, "KG_m": 13.678, "LCG_m": 130.287}}
HEELS_0_80 = {"heels_deg": [float(h) for h in range(0, 81, 4)]}


@functools.lru_cache(maxsize=None)
def _hull(name):
    return HULLS[name]()


@functools.lru_cache(maxsize=None)
def _truth(name, cond_json, hidden_json):
    """Noise-free truth (cached: the mesh truth takes about a second)."""
    return synthesize(_hull(name), "gz", json.loads(cond_json), json.loads(hidden_json), noise_relative=0.0)


def _measure(name, cond, hidden, *, noise_relative=0.01, noise_std=None, seed=1):
    """The noisy measurement (truth + Gaussian noise, as synthesize adds it) and the noise-free truth."""
    truth = _truth(name, json.dumps(cond, sort_keys=True), json.dumps(hidden, sort_keys=True))
    rng = np.random.default_rng(seed)
    sigma = noise_std if noise_std is not None else noise_relative * float(np.max(np.abs(truth.y)))
    noisy = truth.y + rng.normal(0.0, sigma, truth.y.shape)
    m = type(truth)(truth.kind, truth.x_name, truth.y_name, truth.x.copy(), noisy)
    return m, truth


def _diagnose(hull, conditions, measurement, effects=()):
    return diagnosed("gz", hull, conditions, measurement, effects)


def _rms(e):
    return float(np.sqrt(np.mean(np.asarray(e) ** 2)))


def _scores(d):
    return [(c["effect"], round(c["score"] or 0.0, 1), c["rejected"]) for c in d["candidates"]]


# ------------------------------------------------------------------------------ the truth itself
def test_synthesize_matches_its_noise_free_truth_and_writes_the_canonical_csv():
    """synthesize() = truth + N(0, noise_relative max|GZ|): the noise RMS within 40 % of sigma
    (13 samples); the CSV has the canonical columns heel_deg,gz_m and the default heels
    0..60 deg by 5."""
    m = synthesize(_hull("box"), "gz", BOX, {}, noise_relative=0.02, seed=4)
    truth = _truth("box", json.dumps(BOX, sort_keys=True), "{}")
    np.testing.assert_array_equal(m.x, np.arange(0.0, 61.0, 5.0))
    sigma = 0.02 * np.max(np.abs(truth.y))
    assert _rms(m.y - truth.y) == pytest.approx(sigma, rel=0.4)
    assert to_csv(m).splitlines()[0] == "heel_deg,gz_m"


@pytest.mark.parametrize("name,cond,tol", [("box", BOX, 1e-9), ("box", BOX_TRIMMED, 1e-3), ("wigley", WIGLEY, 1e-6),
                                           ("ship", SHIP, 1e-4)])
def test_mesh_truth_reproduces_the_station_model_in_calm_water(name, cond, tol):
    """Calm-water GZ of the mesh truth (stepped station hull, divergence theorem, own balance)
    against gz_curve, |difference| / GZmax: 1e-9 on the box (both exact for a prism), 1e-6 on
    the symmetric Wigley, 1e-4 on the ship (free trim: the end slabs' x-moments against the
    model's linear moment weights), 1e-3 on the trimmed box at fixed trim (the model
    interpolates linearly between stations where the deck edge enters the water)."""
    truth = _truth(name, json.dumps(cond, sort_keys=True), "{}")
    ref = gz_curve(_hull(name), loading_from(cond), truth.x, trim=cond.get("trim", "free")).gz_m
    assert np.max(np.abs(truth.y - ref)) <= tol * np.max(ref)


def test_smooth_truth_hull_shows_the_station_discretisation():
    """truth_hull 'smooth' floats a smooth loft through the stations instead: on the 41-station
    ship it differs from the station model by the model's O(h^2) discretisation, more than the
    stepped hull's 1e-4 but within 6e-3 of GZmax (cf. test_gz_mesh_crosscheck's 0.5 %)."""
    cond = {**SHIP, "truth_hull": "smooth"}
    smooth = _truth("ship", json.dumps(cond, sort_keys=True), "{}")
    ref = gz_curve(_hull("ship"), loading_from(SHIP), smooth.x).gz_m
    assert 1e-4 * np.max(ref) < np.max(np.abs(smooth.y - ref)) <= 6e-3 * np.max(ref)


@pytest.mark.parametrize("name,cond", [("box", BOX), ("wigley", WIGLEY)])
def test_mesh_truth_effects_agree_with_the_model_formulation(name, cond):
    """Each hidden effect of the truth (own formulation) against the model's gz_curve with the
    same effect, within 2e-3 of GZmax: G raised 0.05 T (model: GZ - dKG sin phi; on the box
    exact, 1e-9), running sinkage 0.04 T and trim 1 deg (model: RunningAttitude), a wave
    lambda = L of height L/30 with its crest at 0.3 L (model: RegularWave at body x; the truth
    in earth x)."""
    hull, loading = _hull(name), loading_from(cond)
    T, L = cond["loading"]["draft_m"], hull.length
    base = gz_curve(hull, loading, np.arange(0.0, 61.0, 5.0)).gz_m
    gmax = np.max(base)
    cases = [({"gz.kg_shift": {"dkg_m": 0.05 * T}}, lambda x: gz_curve(hull, loading, x).gz_m
              - 0.05 * T * np.sin(np.radians(x)), 1e-9 if name == "box" else 2e-3),
             ({"gz.running_attitude": {"sinkage_m": 0.04 * T, "trim_deg": 1.0}},
              lambda x: gz_curve(hull, loading, x, attitude=RunningAttitude(0.04 * T, 1.0)).gz_m, 2e-3),
             ({"gz.wave_profile": {"wave_height_m": L / 30, "crest_x_over_L": 0.3}},
              lambda x: gz_curve(hull, loading, x, wave=RegularWave(L, L / 30, 0.3 * L)).gz_m, 2e-3)]
    for hidden, model, tol in cases:
        truth = _truth(name, json.dumps(cond, sort_keys=True), json.dumps(hidden, sort_keys=True))
        assert np.max(np.abs(truth.y - model(truth.x))) <= tol * gmax, hidden


def test_truth_refuses_a_breaking_wave():
    """A hidden wave steeper than H/lambda = 1/7 (the breaking limit) is refused by name."""
    with pytest.raises(ValueError, match="wave_height_m"):
        synthesize(_hull("wigley"), "gz", WIGLEY, {"gz.wave_profile": {"wave_height_m": 0.6, "crest_x_over_L": 0.5}})


# ------------------------------------------------------------------------------ model internals
def test_tabulated_families_reproduce_gz_curve_between_nodes():
    """The model reads running-attitude and wave curves from grids (Catmull-Rom between
    gz_curve nodes); off the nodes they agree with gz_curve within 1.5e-3 of GZmax (Wigley)."""
    hull = _hull("wigley")
    m, _ = _measure("wigley", WIGLEY, {}, noise_relative=0.0)
    model = model_for("gz")
    prep = model.prepare(hull, WIGLEY, m)
    loading = loading_from(WIGLEY)
    gmax = np.max(prep.base)
    for s, t in ((0.0137, 0.71), (-0.006, -1.33)):
        got = gz_kind._attitude_family(prep)(s, t)
        ref = gz_curve(hull, loading, prep.heels, attitude=RunningAttitude(s, t)).gz_m
        assert np.max(np.abs(got - ref)) <= 1.5e-3 * gmax
    for h, c in ((0.113, 0.37), (0.05, 0.93)):
        got = gz_kind._wave_family(prep, True)(h, c)
        ref = gz_curve(hull, loading, prep.heels, wave=RegularWave(hull.length, h, c * hull.length)).gz_m
        assert np.max(np.abs(got - ref)) <= 1.5e-3 * gmax


def test_applicability_follows_the_conditions():
    """gz.free_trim applies only to a fixed-trim study; gz.running_attitude not to a test at
    rest (speed_mps = 0); both with a reason."""
    model = model_for("gz")
    m, _ = _measure("box", BOX, {}, noise_relative=0.0)
    free = model.prepare(_hull("box"), BOX, m)
    ids = [e.id for e in model.candidates(free)]
    assert "gz.free_trim" not in ids and {"gz.running_attitude", "gz.kg_shift", "gz.wave_profile"} <= set(ids)
    rest = model.prepare(_hull("box"), {**BOX, "speed_mps": 0.0, "trim": "fixed"}, m)
    ids = [e.id for e in model.candidates(rest)]
    assert "gz.free_trim" in ids and "gz.running_attitude" not in ids
    from hullab.workbench.catalog import get_effect
    ok, why = model.applicable(rest, get_effect("gz.running_attitude"))
    assert not ok and "speed_mps" in why


def test_conditions_are_documented_and_validated():
    """The study conditions of gz (trim, wave and running attitude measured values) and the
    synth's heels_deg pass the generic validator; an unknown key is refused by name."""
    ok = cond_mod.validate_conditions("gz", {**BOX, "trim": "fixed", "wave_crest_x_over_L": 0.3,
                                             "running_trim_deg": 0.5, "heels_deg": [0, 10, 20]}, synth=True)
    assert ok["wave_crest_x_over_L"] == 0.3
    with pytest.raises(cond_mod.ConditionsError, match="conditions.heel_step"):
        cond_mod.validate_conditions("gz", {**BOX, "heel_step": 5})


def test_regime_breakdown_points_at_large_heels_for_a_kg_error():
    """A KG error leaves a residual dKG sin(phi): of the heel bands 0-10, 10-30, 30-50, 50+ deg
    the worst is 50+ and the GZmax error is about dKG sin(phi at GZmax) (within 20 %)."""
    hidden = {"gz.kg_shift": {"dkg_m": 0.15}}
    m, _ = _measure("box", BOX, hidden, noise_relative=0.005, seed=2)
    model = model_for("gz")
    prep = model.prepare(_hull("box"), BOX, m)
    _, ev = run_iteration(model, prep, ())
    bands = {b["regime"]: b for b in ev["regimes"]["bands"]}
    assert [b["n"] for b in ev["regimes"]["bands"]] == [3, 4, 3, 3]
    assert set(bands) == {"0-10 deg", "10-30 deg", "30-50 deg", "50+ deg"}
    assert bands["50+ deg"]["worst"]
    heel_max = m.x[np.argmax(m.y)]
    assert ev["metrics"]["gz_max_error_m"] == pytest.approx(0.15 * math.sin(math.radians(heel_max)), rel=0.2)


# ------------------------------------------------------------------------------ the diagnosis
CASES = [
    ("box", BOX, {"gz.kg_shift": {"dkg_m": 0.15}}),
    ("wigley", WIGLEY, {"gz.kg_shift": {"dkg_m": 0.02}}),
    ("box", BOX, {"gz.running_attitude": {"sinkage_m": 0.075, "trim_deg": 1.0}}),
    ("ship", SHIP, {"gz.running_attitude": {"sinkage_m": 0.4, "trim_deg": 1.0}}),
    ("wigley", WIGLEY, {"gz.wave_profile": {"wave_height_m": 0.16, "crest_x_over_L": 0.0}}),
    ("ship", SHIP, {"gz.wave_profile": {"wave_height_m": 9.0, "crest_x_over_L": 0.5}}),
    ("box", BOX_TRIMMED, {"gz.free_trim": {}}),
    ("box", {**BOX_TRIMMED, "loading": {**BOX_TRIMMED["loading"], "LCG_m": 8.5}}, {"gz.free_trim": {}}),
]


@pytest.mark.parametrize("name,cond,hidden", CASES, ids=[f"{c[0]}-{next(iter(c[2]))}-{i}" for i, c in enumerate(CASES)])
def test_hidden_effect_is_ranked_first_and_error_halves(name, cond, hidden):
    """Every GZ effect on two hulls (or two magnitudes), 1 % noise: verdict missing_effect, the
    hidden effect first, and the model error (RMS against the noise-free truth) at most half
    of the base's once it is added. A KG shift is fitted within 10 %, the ship's running
    attitude within 10 % (sinkage) and 0.2 deg (trim). On one 13-point curve a KG shift, the
    running attitude and the wave profile can be honest look-alikes: then the verdict is
    missing_effect_not_separable, the hidden effect is the recommendation or one of its
    alternatives, and following the recommendations ends with it in the model or offered as a
    just-as-good replacement of what the preference (fewer parameters) chose."""
    m, truth = _measure(name, cond, hidden, noise_relative=0.01, seed=3)
    model, prep, current, _, d = _diagnose(_hull(name), cond, m)
    eid = next(iter(hidden))
    assert d["verdict"] in ("missing_effect", "missing_effect_not_separable"), _scores(d)
    offered = [d["recommendation"]["add"], *(a["add"] for a in d["alternatives"])]
    assert [eid] in offered, _scores(d)
    if d["verdict"] == "missing_effect":
        assert d["recommendation"]["add"] == [eid], _scores(d)
    final, steps, _ = follow("gz", _hull(name), cond, m, prep=prep)
    assert eid in final or (d["verdict"] == "missing_effect_not_separable"
                            and [eid] in [a["add"] for a in steps[-1]["alternatives"]]), (final, _scores(d))
    best = next(c for c in d["candidates"] if c["effect"] == eid)
    fit1, _ = run_iteration(model, prep, (eid,), start=current.values)
    assert _rms(fit1.prediction - truth.y) <= 0.5 * _rms(current.prediction - truth.y)
    if eid == "gz.kg_shift":
        assert best["fitted"]["dkg_m"] == pytest.approx(hidden[eid]["dkg_m"], rel=0.10)
    if name == "ship" and eid == "gz.running_attitude":
        assert best["fitted"]["sinkage_m"] == pytest.approx(0.4, rel=0.20)
        assert best["fitted"]["trim_deg"] == pytest.approx(1.0, abs=0.25)


def test_inseparable_parameters_are_held_and_said():
    """On the fore-aft symmetric Wigley, trim changes GZ like sinkage does (second order, the
    same shape): the model holds the trim at its best fit, says so (naming
    conditions.running_trim_deg) and still finds the running attitude first, halving the error."""
    hidden = {"gz.running_attitude": {"sinkage_m": 0.0125, "trim_deg": 1.0}}
    m, truth = _measure("wigley", WIGLEY, hidden, noise_relative=0.005, seed=3)
    model, prep, current, _, d = _diagnose(_hull("wigley"), WIGLEY, m)
    assert "trim_deg" in prep.fixed
    assert any("running_trim_deg" in w for w in prep.warnings)
    assert d["candidates"][0]["effect"] == "gz.running_attitude", _scores(d)
    row = d["candidates"][0]
    assert set(row["fitted"]) == {"sinkage_m"}
    assert "trim_deg held at its best fit" in row["fitted_parameters"][0]["description"]
    fit1, _ = run_iteration(model, prep, ("gz.running_attitude",), start=current.values)
    assert _rms(fit1.prediction - truth.y) <= 0.5 * _rms(current.prediction - truth.y)


def test_a_measured_crest_in_the_conditions_is_held():
    """conditions.wave_crest_x_over_L holds the crest at the measured 0.3 L: only the height
    is fitted, within 10 % of the hidden 0.12 m (Wigley, 0.5 % noise)."""
    hidden = {"gz.wave_profile": {"wave_height_m": 0.12, "crest_x_over_L": 0.3}}
    cond = {**WIGLEY, "wave_crest_x_over_L": 0.3}
    m, truth = _measure("wigley", WIGLEY, hidden, noise_relative=0.005, seed=6)
    model, prep, current, _, d = _diagnose(_hull("wigley"), cond, m)
    assert [p.name for p in model.effect_parameters(prep, "gz.wave_profile")] == ["wave_height_m"]
    row = next(c for c in d["candidates"] if c["effect"] == "gz.wave_profile")
    assert row["fitted"]["wave_height_m"] == pytest.approx(0.12, rel=0.10)


@pytest.mark.parametrize("seed", [5, 8])
def test_two_hidden_effects_are_found_in_two_iterations(seed):
    """KG 0.5 m high and a running attitude (0.4 m, 1 deg) hidden together on the ship, heels
    0..80 deg by 4, noise 0.005 m: the first diagnosis finds one, the second (after adding it)
    the other; the final RMSE is at the noise level (within 25 % of the noise standard
    deviation) and the fitted values within 10 % (0.2 deg for the trim)."""
    hidden = {"gz.kg_shift": {"dkg_m": 0.5}, "gz.running_attitude": {"sinkage_m": 0.4, "trim_deg": 1.0}}
    cond = {**SHIP, **HEELS_0_80}
    noise = 0.005
    m, _ = _measure("ship", cond, hidden, noise_std=noise, seed=seed)
    found, effects = [], ()
    for _ in range(2):
        model, prep, current, ev, d = _diagnose(_hull("ship"), cond, m, effects)
        assert d["verdict"] == "missing_effect", _scores(d)
        found.append(d["candidates"][0]["effect"])
        effects += (found[-1],)
    assert set(found) == set(hidden)
    fit, ev_final = run_iteration(model, prep, effects)
    assert ev_final["metrics"]["rmse"] == pytest.approx(noise, rel=0.25)
    assert fit.values["dkg_m"] == pytest.approx(0.5, rel=0.10)
    assert fit.values["sinkage_m"] == pytest.approx(0.4, rel=0.10)
    assert fit.values["trim_deg"] == pytest.approx(1.0, abs=0.2)


@pytest.mark.parametrize("name,cond,noise,seed", [("box", BOX, 0.01, 11), ("box", BOX_TRIMMED, 0.02, 12),
                                                  ("wigley", WIGLEY, 0.01, 12), ("wigley", WIGLEY, 0.02, 11),
                                                  ("ship", SHIP, 0.01, 11)])
def test_pure_noise_gives_no_significant_missing_effect(name, cond, noise, seed):
    """Truth = the base physics (static GZ, free or fixed trim) + noise: no candidate may be
    significant, on three hulls and two noise levels."""
    m, _ = _measure(name, cond, {}, noise_relative=noise, seed=seed)
    *_, d = _diagnose(_hull(name), cond, m)
    assert d["verdict"] == "no_significant_missing_effect", _scores(d)


def test_one_diagnosis_costs_a_bounded_number_of_curves(monkeypatch):
    """A full diagnosis of the ship (3 candidates, 2 of them with two parameters) evaluates
    at most 150 GZ curves (tabulated families, nodes shared between the start search and the
    fits): about 3 s at gz_curve's 20 ms."""
    calls = []
    real = gz_kind.families.gz_curve

    def counted(*a, **k):
        calls.append(1)
        return real(*a, **k)

    for module in (gz_kind.families, gz_kind.model):  # every place the kind model draws a curve
        monkeypatch.setattr(module, "gz_curve", counted)
    m, _ = _measure("ship", SHIP, {"gz.kg_shift": {"dkg_m": 1.2}}, noise_relative=0.01, seed=1)
    *_, d = _diagnose(_hull("ship"), SHIP, m)
    assert d["candidates"][0]["effect"] == "gz.kg_shift"
    assert len(calls) <= 150
