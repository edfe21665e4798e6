"""Effects measured apart (issue 10, part 5: a not-separable verdict says what measurement separates
the candidates; taking it must separate them).

The measurements come from the resistance truth simulator (hullab.workbench.synth.resistance,
written apart from the diagnosed model) on seed 002's V-hull model III (1.9 kg, fresh water),
20 speeds, 1 % white noise. Air drag and whisker spray both grow as V^2 on one resistance curve:
fitted alone, the spray absorbs the air drag. A wind-tunnel C_D A entered as
``conditions.measured_effects`` holds the air drag at that value and leaves the spray to the fit.
"""

import numpy as np
import pytest

from hullab.physics.errors import InputError
from hullab.physics.hull.library import v_hull
from hullab.workbench.catalog import EFFECTS
from hullab.workbench.iteration import run_iteration
from hullab.workbench.kinds import model_for
from hullab.workbench.synth import synthesize
from tests.physics.validation_helpers import follow

HULL = v_hull("III")
COND = {"loading": {"KG_m": 0.05, "displacement_kg": 1.9, "water": "fresh"}}
HIDDEN = {"resistance.air_drag": {"cda_m2": 0.02}, "resistance.whisker_spray": {"spray_scale": 1.0}}


@pytest.fixture(scope="module")
def record():
    return synthesize(HULL, "resistance", {**COND, "n_speeds": 20}, HIDDEN, noise_relative=0.01, seed=1)


def test_measuring_air_drag_apart_separates_it_from_the_spray(record):
    """Reference: the truth simulator's hidden spray_scale 1.0 beside C_D A 0.02 m^2. Alone, the
    record gives missing_effect_not_separable with air drag among the effects to measure apart,
    and the spray fitted at about twice its size (it absorbs the air drag: spray_scale > 1.5).
    With the air drag measured apart at 3 % above the truth (a wind-tunnel error), following the
    recommendations adds the spray with spray_scale within 10 % of 1.0. Fails if the measured
    value is not held (the spray would absorb it again) or if it is fitted as a free parameter."""
    final, steps, _ = follow("resistance", HULL, COND, record)
    assert steps[0]["verdict"] == "missing_effect_not_separable"
    assert "resistance.air_drag" in steps[0]["measure_apart"]
    assert "conditions.measured_effects" in steps[0]["summary"]
    assert final == ("resistance.whisker_spray",)
    assert steps[-1]["current"]["values"]["spray_scale"] > 1.5

    measured = {**COND, "measured_effects": {"resistance.air_drag": {"cda_m2": 0.0206}}}
    final, steps, _ = follow("resistance", HULL, measured, record)
    assert final == ("resistance.whisker_spray",)
    values = steps[-1]["current"]["values"]
    assert "cda_m2" not in values
    assert values["spray_scale"] == pytest.approx(1.0, rel=0.10)


def test_an_effect_measured_apart_is_held_at_its_value_and_not_offered(record):
    """Reference: the kind's own prediction with the effect included at that value (identity to
    1e-12 of the largest resistance). The measured effect is not a candidate, an iteration that
    names it is refused, and the iteration reports it with its value and unit."""
    model = model_for("resistance")
    plain = model.prepare(HULL, COND, record)
    held = model.prepare(HULL, {**COND, "measured_effects": {"resistance.air_drag": {"cda_m2": 0.02}}}, record)
    with_air = model.predict(plain, ("resistance.air_drag",), {"cda_m2": 0.02})
    assert np.allclose(model.predict(held, (), {}), with_air, rtol=0, atol=1e-12 * np.max(record.y))
    assert not np.allclose(model.predict(plain, (), {}), with_air)
    assert "resistance.air_drag" not in [e.id for e in model.candidates(held)]
    with pytest.raises(ValueError, match="measured apart"):
        run_iteration(model, held, ("resistance.air_drag",))
    _, evaluation = run_iteration(model, held, ())
    assert evaluation["measured_apart"] == [{
        "effect": "resistance.air_drag", "title": EFFECTS["resistance.air_drag"].title, "record": None,
        "values": {"cda_m2": 0.02}, "units": {"cda_m2": "m^2"}, "measured_by": EFFECTS["resistance.air_drag"].measured_by}]


@pytest.mark.parametrize("measured, loc, needle", [
    ([1], "conditions.measured_effects", "must be an object"),
    ({"resistance.whisker_spray": {"spray_scale": 1.0}}, "conditions.measured_effects.resistance.whisker_spray",
     "can be measured apart"),
    ({"roll.heel_bias": {"phi0_deg": 1.0}}, "conditions.measured_effects.roll.heel_bias", "can be measured apart"),
    ({"resistance.air_drag": {}}, "conditions.measured_effects.resistance.air_drag", "cda_m2 [m^2]"),
    ({"resistance.air_drag": {"cda_m2": "0.02"}}, "conditions.measured_effects.resistance.air_drag.cda_m2", "finite"),
    ({"resistance.air_drag": {"cda_m2": float("nan")}}, "conditions.measured_effects.resistance.air_drag.cda_m2",
     "finite"),
    ({"resistance.air_drag": {"cda_m2": 5.0}}, "conditions.measured_effects.resistance.air_drag.cda_m2", "within"),
])
def test_bad_measured_effects_name_the_field(record, measured, loc, needle):
    """Every refusal names conditions.measured_effects.<effect>[.<parameter>] and the reason: not an
    object, an effect the catalog cannot measure directly or of another kind, a missing parameter
    (with its unit), a string or NaN, a value outside the hull's bound (C_D A <= 1.5 b^2 = 0.029 m^2
    for the 0.138 m model)."""
    with pytest.raises(InputError) as err:
        model_for("resistance").prepare(HULL, {**COND, "measured_effects": measured}, record)
    assert err.value.loc == loc and needle in str(err.value)


def test_every_effect_measured_apart_does_nothing_at_zero():
    """The self-check measures an absent effect as 0 (selfcheck._measure_apart): each effect the
    catalog says can be measured directly must have 0 within its bounds."""
    apart = [e for e in EFFECTS.values() if e.measured_by]
    assert {e.id for e in apart} >= {"resistance.air_drag", "resistance.appendage_drag",
                                     "resistance.roughness_allowance", "roll.heel_bias"}
    for e in apart:
        for p in e.parameters:
            assert p.lower <= 0.0 <= p.upper, (e.id, p.name)
