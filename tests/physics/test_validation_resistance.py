"""Validation workbench on towing-tank resistance (issue 6): hidden effects are found, or honestly
reported as look-alikes, and the error falls.

The "measurements" come from hullab.workbench.synth.resistance, a truth simulator
written apart from the diagnosed model: Savitsky's (1964) equations written out again and solved
forward in lambda, one speed at a time, with nested scipy brentq (the model inverts C_Lbeta ->
C_L0 -> lambda by Newton steps on all speeds at once); each effect in physical units in its own
code (air and appendage drag, Delta C_F in the friction, the whisker-spray geometry integrated
again with the projected spray angle, the Mercier & Savitsky regression evaluated again), with
Gaussian noise of 1 % of the largest resistance unless stated.

Criteria: a hidden effect with a signature of its own (whisker spray at full scale, the
pre-planing regime) ranks first with verdict missing_effect, its fitted magnitude within 10 %
of the hidden one, and adding it at least halves the model error (RMS of model minus the
noise-free truth). Air drag, appendage drag and a roughness allowance all add a drag close to
V^2 (their shapes over a speed sweep differ by 1-2 % of the effect, see
test_parasitic_drags_are_lookalikes): hidden, each is significant and either ranks first or is
reported tied with the first, with the measurement that would separate them; its fitted value is
within 10 % and adding it halves the error. The pure-noise control gives
no_significant_missing_effect.
"""

import time

import numpy as np
import pytest

from hullab.physics.constants import G
from hullab.physics.hull.generators import v_planing
from hullab.physics.hull.library import tc60, v_hull
from hullab.physics.resistance.craft import RHO_AIR
from hullab.physics.resistance.spray import whisker_spray
from hullab.physics.resistance.sweep import resistance_curve
from hullab.workbench.catalog import effects_for
from hullab.workbench.conditions import validate_conditions
from hullab.workbench.iteration import run_iteration
from hullab.workbench.kinds import model_for
from hullab.workbench.kinds.resistance import base_options, craft_from_conditions
from hullab.workbench.model import Measurement
from hullab.workbench.synth import synthesize
from tests.physics.validation_helpers import diagnosed, follow

#: A 12 m, 9 t hard-chine planing craft (full scale, sea water): chine beam 3.4 m, deadrise 18 deg.
FULL = v_planing(length_m=12.0, chine_beam_m=3.4, deadrise_deg=18.0, depth_m=1.8, n_stations=21, name="12 m craft")
FULL_COND = {"loading": {"KG_m": 1.0, "displacement_kg": 9000.0, "LCG_m": 4.2}}
#: Seed 002 V-hull models (model scale, fresh water, 1.9 kg).
MODEL_COND = {"loading": {"KG_m": 0.05, "displacement_kg": 1.9, "water": "fresh"}}
TC60_COND = {"loading": {"KG_m": 0.05, "draft_m": 0.044, "water": "fresh"}}
WIDE = {"froude_volume_range": [1.0, 4.5], "n_speeds": 24}  # pre-planing and planing speeds


def _diagnose(hull, conditions, measurement, effects=()):
    return diagnosed("resistance", hull, conditions, measurement, effects)


def _rms(e):
    return float(np.sqrt(np.mean(np.asarray(e) ** 2)))


def _halves(hull, cond, hidden, model, prep, current, effect):
    fit1, _ = run_iteration(model, prep, (effect,), start=current.values)
    truth = synthesize(hull, "resistance", cond, hidden, noise_relative=0.0).y
    return _rms(fit1.prediction - truth) <= 0.5 * _rms(current.prediction - truth)


def test_truth_reproduces_the_base_model():
    """Without hidden effects the independent truth equals the base (bare-hull Savitsky via the
    model, and hullab's resistance sweep) to 1e-5 relative on three hulls: full-scale craft,
    V-hull Model II and the round-bilge TC-60 (the two solvers' tolerances are 1e-8 deg)."""
    model = model_for("resistance")
    for hull, cond in ((FULL, FULL_COND), (v_hull("II"), MODEL_COND), (tc60(), TC60_COND)):
        m = synthesize(hull, "resistance", dict(cond, **WIDE), {}, noise_relative=0.0)
        prep = model.prepare(hull, cond, m)
        assert model.predict(prep, (), {}) == pytest.approx(m.y, rel=1e-5)
        craft, water, _ = craft_from_conditions(hull, cond)
        sweep = resistance_curve(craft, m.x, base_options(water)).values["resistance_N"]
        assert sweep == pytest.approx(m.y, rel=1e-5)


def test_added_drag_formulas_of_the_truth():
    """Truth with one hidden effect minus the bare truth, at each speed of the full-scale craft:
    air drag = 1/2 rho_air cda V^2 and appendage drag = 1/2 rho V^2 S C_F,ITTC57(V L / nu) within
    3 % (the rest is the attitude's response: the thrust, inclined at the trim angle, lifts the
    hull); whisker spray within 5 % of hullab's spray.py at the running trim (the truth projects
    the spray angle differently)."""
    v = synthesize(FULL, "resistance", FULL_COND, {}, noise_relative=0.0)
    air = synthesize(FULL, "resistance", FULL_COND, {"resistance.air_drag": {"cda_m2": 5.0}}, noise_relative=0.0)
    assert air.y - v.y == pytest.approx(0.5 * RHO_AIR * 5.0 * v.x**2, rel=0.03)
    app = synthesize(FULL, "resistance", FULL_COND, {"resistance.appendage_drag": {"app_area_m2": 2.0}},
                     noise_relative=0.0)
    opts = base_options("sea")
    cf = 0.075 / (np.log10(v.x * 12.0 / opts.nu) - 2) ** 2
    assert app.y - v.y == pytest.approx(0.5 * opts.rho * v.x**2 * 2.0 * cf, rel=0.03)
    spray = synthesize(FULL, "resistance", FULL_COND, {"resistance.whisker_spray": {"spray_scale": 1.0}},
                       noise_relative=0.0)
    craft, _, _ = craft_from_conditions(FULL, FULL_COND)
    curve = resistance_curve(craft, v.x, opts).values
    ref = [whisker_spray(s, craft.chine_beam_m, craft.deadrise_deg, t, opts.rho, opts.nu, keel_wetted_length_m=k).drag_N
           for s, t, k in zip(v.x, curve["trim_deg"], curve["keel_wetted_length_m"])]
    assert spray.y - v.y == pytest.approx(np.array(ref), rel=0.05)


@pytest.mark.parametrize("case,hidden,param,value", [
    ("full", "resistance.whisker_spray", "spray_scale", 1.0),
    ("full", "resistance.whisker_spray", "spray_scale", 0.6),
    ("full_wide", "resistance.preplaning", None, None),
    ("model_wide", "resistance.preplaning", None, None),
])
def test_distinct_hidden_effect_is_ranked_first_and_error_halves(case, hidden, param, value):
    """Whisker spray on the full-scale craft (Fn_vol 2-5: the spray grows from 2 to 24 % of R as
    the trim falls, unlike any V^2 drag) and the pre-planing regime (Fn_vol 1-4.5) on the
    full-scale craft and on V-hull Model II: ranked first, missing_effect, fitted magnitude within
    10 %, error at least halved."""
    hull, cond = {"full": (FULL, FULL_COND), "full_wide": (FULL, dict(FULL_COND, **WIDE)),
                  "model_wide": (v_hull("II"), dict(MODEL_COND, **WIDE))}[case]
    magnitudes = {param: value} if param else {}
    m = synthesize(hull, "resistance", cond, {hidden: magnitudes}, noise_relative=0.01, seed=3)
    model, prep, current, _, d = _diagnose(hull, cond, m)
    assert d["verdict"] == "missing_effect"
    best = d["candidates"][0]
    assert best["effect"] == hidden, [(c["effect"], c["score"]) for c in d["candidates"]]
    if param:
        assert best["fitted"][param] == pytest.approx(value, rel=0.10)
    assert _halves(hull, cond, {hidden: magnitudes}, model, prep, current, hidden)


LOOKALIKES = [
    ("full", "resistance.air_drag", "cda_m2", 5.0),
    ("full", "resistance.appendage_drag", "app_area_m2", 2.0),
    ("full", "resistance.roughness_allowance", "delta_cf", 0.0004),
    ("model", "resistance.air_drag", "cda_m2", 0.02),
    ("model", "resistance.appendage_drag", "app_area_m2", 0.01),
    ("model", "resistance.roughness_allowance", "delta_cf", 0.0005),
    ("model", "resistance.whisker_spray", "spray_scale", 1.0),
]


@pytest.mark.parametrize("case,hidden,param,value", LOOKALIKES)
def test_lookalike_drag_is_ranked_first_or_reported_tied(case, hidden, param, value):
    """Hidden air drag, appendage drag or roughness allowance on the full-scale craft and on
    V-hull Model II (model scale, where the whisker spray also grows like V^2): verdict
    missing_effect, or missing_effect_not_separable when look-alikes tie; the hidden effect is
    significant, fitted within 10 %, and is the recommendation or is listed as indistinguishable
    from it with a separating measurement named; adding it (or the first-ranked look-alike) at
    least halves the error."""
    hull, cond = (FULL, FULL_COND) if case == "full" else (v_hull("II"), MODEL_COND)
    magnitudes = {param: value}
    m = synthesize(hull, "resistance", cond, {hidden: magnitudes}, noise_relative=0.01, seed=4)
    model, prep, current, _, d = _diagnose(hull, cond, m)
    assert d["verdict"] == ("missing_effect_not_separable" if d["indistinguishable"] else "missing_effect")
    row = next(c for c in d["candidates"] if c["effect"] == hidden)
    assert row["significant"]
    assert row["fitted"][param] == pytest.approx(value, rel=0.10)
    best = d["recommendation"]["add"][0]
    if best != hidden:
        tie = next(t for t in d["indistinguishable"] if set(t["effects"]) == {best, hidden})
        assert "wider range of the regime variable" not in tie["separate_by"]  # a specific measurement
        assert "cannot choose" in d["summary"]
        assert _halves(hull, cond, {hidden: magnitudes}, model, prep, current, best)
    assert _halves(hull, cond, {hidden: magnitudes}, model, prep, current, hidden)


def test_parasitic_drags_are_lookalikes():
    """Why the ties are honest: over Fn_vol 1-4.5 on the full-scale craft, the increment of any
    of air drag, appendage drag and roughness, refitted by the best multiple of another one,
    leaves less than 3 % of its own largest value (the shapes differ only through C_F(Re) and the
    wetted area), while the whisker spray leaves more than 5 % (it grows as the trim falls)."""
    model = model_for("resistance")
    cond = dict(FULL_COND, **WIDE)
    m = synthesize(FULL, "resistance", cond, {}, noise_relative=0.0)
    prep = model.prepare(FULL, cond, m)
    unit = {"resistance.air_drag": {"cda_m2": 5.0}, "resistance.appendage_drag": {"app_area_m2": 2.0},
            "resistance.roughness_allowance": {"delta_cf": 0.0004}, "resistance.whisker_spray": {"spray_scale": 1.0}}
    inc = {e: model.predict(prep, (e,), v) - prep.base_resistance for e, v in unit.items()}

    def left(a, b):
        k = inc[b] @ inc[a] / (inc[b] @ inc[b])
        return _rms(inc[a] - k * inc[b]) / np.max(np.abs(inc[a]))

    parasitic = ["resistance.air_drag", "resistance.appendage_drag", "resistance.roughness_allowance"]
    for a in parasitic:
        for b in parasitic:
            if a != b:
                assert left(a, b) < 0.03
        assert left("resistance.whisker_spray", a) > 0.05


def test_two_hidden_effects_are_found_in_two_iterations():
    """Pre-planing regime and whisker spray hidden together on the full-scale craft (Fn_vol
    1-4.5): while both are missing, neither alone is significant on the effective sample size
    (the other's signature keeps the residual correlated), so the search adds them jointly;
    following the recommendations ends in exactly the hidden model, with the final RMSE at the
    noise level (within 25 % of the noise standard deviation)."""
    cond = dict(FULL_COND, **WIDE)
    hidden = {"resistance.preplaning": {}, "resistance.whisker_spray": {"spray_scale": 1.0}}
    noise = 60.0  # N, about 0.4 % of the top-speed resistance
    m = synthesize(FULL, "resistance", cond, hidden, noise_std=noise, seed=5)
    effects, steps, prep = follow("resistance", FULL, cond, m)
    assert set(effects) == set(hidden)
    assert steps[-1]["verdict"] == "no_significant_missing_effect"
    _, ev_final = run_iteration(model_for("resistance"), prep, effects)
    assert ev_final["metrics"]["rmse"] == pytest.approx(noise, rel=0.25)


@pytest.mark.parametrize("seed", [11, 12])
def test_pure_noise_gives_no_significant_missing_effect(seed):
    """Truth = bare-hull Savitsky + noise: no candidate may be significant, on the full-scale
    craft (1 % noise, Fn_vol 1-4.5, so the pre-planing candidate is tested too), V-hull Model III
    (0.5 % noise) and TC-60 (2 % noise)."""
    for hull, cond, noise in ((FULL, dict(FULL_COND, **WIDE), 0.01), (v_hull("III"), MODEL_COND, 0.005),
                              (tc60(), TC60_COND, 0.02)):
        m = synthesize(hull, "resistance", cond, {}, noise_relative=noise, seed=seed)
        *_, d = _diagnose(hull, cond, m)
        assert d["verdict"] == "no_significant_missing_effect", [(c["effect"], c["score"]) for c in d["candidates"]]


def test_diagnosis_time_and_regimes():
    """One full diagnosis (24 speeds, 5 candidates) takes 1-3 s on the 2-core test machine
    (asserted under 10 s, so that a loaded machine does not fail it);
    the regime breakdown is by Fn_vol and flags the pre-planing band as the worst when the
    pre-planing regime is hidden."""
    cond = dict(FULL_COND, **WIDE)
    m = synthesize(FULL, "resistance", cond, {"resistance.preplaning": {}}, noise_relative=0.01, seed=1)
    t0 = time.perf_counter()
    model, prep, current, ev, d = _diagnose(FULL, cond, m)
    assert time.perf_counter() - t0 < 10.0
    assert len(d["candidates"]) == 5
    worst = next(b for b in ev["regimes"]["bands"] if b["worst"])
    assert worst["regime"].startswith("pre-planing")
    assert "Fn_vol" in ev["regimes"]["variable"]
    assert ev["metrics"]["relative_rmse_percent"] > 10


def test_scale_aware_bounds_and_applicability():
    """Bounds follow the craft's size (cda <= 1.5 b^2, app_area <= half the wetted area, Delta C_F
    >= -0.3 C_F,min) at model and full scale; the pre-planing effect is offered only when the data
    reach Fn_vol 1-1.9, and the spray only with deadrise."""
    model = model_for("resistance")
    for hull, cond, b in ((FULL, FULL_COND, 3.4), (v_hull("II"), MODEL_COND, None)):
        m = synthesize(hull, "resistance", cond, {}, noise_relative=0.0)
        prep = model.prepare(hull, cond, m)
        b = prep.craft.chine_beam_m
        (cda,) = model.effect_parameters(prep, "resistance.air_drag")
        assert cda.upper == pytest.approx(min(50.0, 1.5 * b * b))
        (app,) = model.effect_parameters(prep, "resistance.appendage_drag")
        assert 0 < app.upper <= 0.5 * prep.wetted_area_m2 + 1e-12
        (dcf,) = model.effect_parameters(prep, "resistance.roughness_allowance")
        assert -0.001 <= dcf.lower < 0 < dcf.upper
        ok, why = model.applicable(prep, next(e for e in effects_for("resistance") if e.id == "resistance.preplaning"))
        assert not ok and "Fn_vol" in why
    assert model.effect_parameters(prep, "resistance.air_drag")[0].upper < 0.1  # model: b = 0.182 m


def test_conditions_direct_inputs_and_errors():
    """Savitsky's inputs given directly (no loading) give the same base as the hull-derived craft
    (1e-9); unknown fields, missing direct inputs and bad speeds are refused naming the field."""
    model = model_for("resistance")
    craft, _, _ = craft_from_conditions(FULL, FULL_COND)
    direct = {"displacement_kg": craft.displacement_kg, "LCG_m": craft.lcg_m, "VCG_m": craft.vcg_m,
              "chine_beam_m": craft.chine_beam_m, "deadrise_deg": craft.deadrise_deg, "length_m": craft.length_m}
    m = synthesize(FULL, "resistance", FULL_COND, {}, noise_relative=0.0)
    a = model.prepare(FULL, FULL_COND, m)
    b = model.prepare(FULL, direct, m)
    assert b.base_resistance == pytest.approx(a.base_resistance, rel=1e-9)
    assert not model.applicable(b, next(e for e in effects_for("resistance") if e.id == "resistance.preplaning"))[0]
    with pytest.raises(ValueError, match="conditions.deadrise"):
        model.prepare(FULL, {**FULL_COND, "deadrise": 12.0}, m)
    with pytest.raises(ValueError, match="conditions.chine_beam_m"):
        model.prepare(FULL, {k: v for k, v in direct.items() if k != "chine_beam_m"}, m)
    with pytest.raises(ValueError, match="conditions.lcg_m"):
        model.prepare(FULL, {**direct, "lcg_m": 4.0}, m)
    bad = Measurement("resistance", "speed_mps", "resistance_N", np.array([5.0, -1.0, 9.0]), np.ones(3))
    with pytest.raises(ValueError, match=r"speed_mps\[1\]"):
        model.prepare(FULL, FULL_COND, bad)
    fn = m.x / np.sqrt(G * (9000.0 / 1026.02) ** (1 / 3))
    assert fn[0] == pytest.approx(2.0, rel=1e-3) and fn[-1] == pytest.approx(5.0, rel=1e-3)  # default range
    assert validate_conditions("resistance", dict(FULL_COND, **WIDE), synth=True)["n_speeds"] == 24
    for bad_synth, field in (({"speeds_mps": [3.0, -1.0, 5.0]}, "speeds_mps"), ({"n_speeds": 2}, "n_speeds"),
                             ({"froude_volume_range": [3.0]}, "froude_volume_range")):
        with pytest.raises(ValueError, match=f"conditions.{field}"):
            synthesize(FULL, "resistance", {**FULL_COND, **bad_synth}, {})


def test_repeat_runs_at_the_same_speed_are_used_as_they_are():
    """Tank data as it comes: every other speed run twice (repeat runs share a speed, each with
    its own 1 % noise). The CSV is accepted (speed non-decreasing), every row is a sample of
    the fit (n = rows), and hidden air drag is still found first or tied with its look-alikes."""
    from hullab.workbench.measurements import parse_measurement_csv

    m = synthesize(FULL, "resistance", FULL_COND, {"resistance.air_drag": {"cda_m2": 5.0}}, noise_relative=0.0)
    idx = np.sort(np.concatenate([np.arange(m.x.size), np.arange(0, m.x.size, 2)]))
    rng = np.random.default_rng(2)
    y = m.y[idx] + rng.normal(0.0, 0.01 * np.max(m.y), idx.size)
    text = "speed_mps,resistance_N\n" + "".join(f"{a:.9g},{b:.9g}\n" for a, b in zip(m.x[idx], y))
    measured = parse_measurement_csv("resistance", text)
    assert measured.x.size == idx.size and (np.diff(measured.x) == 0).sum() == (m.x.size + 1) // 2
    *_, current, _, d = _diagnose(FULL, FULL_COND, measured)
    assert current.n == idx.size
    offered = [d["recommendation"]["add"], *(a["add"] for a in d["alternatives"])]
    assert ["resistance.air_drag"] in offered, d["summary"]


@pytest.mark.parametrize("speeds", [[2.0, 5.0], [1.5, 7.0]])
def test_a_wider_speed_range_does_not_separate_air_drag_from_spray(speeds):
    """What the catalog tells the user to measure must separate the look-alikes it names. On the
    V-hull model (seed 002 Model III, 1.9 kg) air drag (C_D A 0.02 m^2) hidden in a noise-free
    curve at 18 speeds: fitting whisker spray instead leaves it within 0.3 noise deviations
    (1 % of the top resistance, RMS) of the fit with the air drag, over the usual planing range
    and over a range twice as wide, so the catalog does not offer a wider speed range for this
    pair (it asks for the spray or the air drag measured apart)."""
    from hullab.workbench.catalog import EFFECTS
    from hullab.workbench.fitting import fit

    hull = v_hull("III")
    cond = {"loading": {"KG_m": 0.05, "displacement_kg": 1.9, "water": "fresh"}}
    m = synthesize(hull, "resistance", {**cond, "n_speeds": 18, "froude_volume_range": speeds},
                   {"resistance.air_drag": {"cda_m2": 0.02}}, noise_relative=0.0)
    model = model_for("resistance")
    prep = model.prepare(hull, cond, m)
    sigma = 0.01 * float(np.max(np.abs(m.y)))
    air, spray = fit(model, prep, ("resistance.air_drag",)), fit(model, prep, ("resistance.whisker_spray",))
    assert np.sqrt(max(spray.rss - air.rss, 0.0) / air.n) < 0.3 * sigma
    for a, b in (("resistance.air_drag", "resistance.whisker_spray"), ("resistance.whisker_spray", "resistance.air_drag")):
        assert "measured apart" in EFFECTS[a].separated_by[b]
