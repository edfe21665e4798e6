"""The self-check of issue 10 (part 6) as a test: 100 random synthetic cases followed to the end.

40 noise-only controls and 60 cases with one or two hidden effects of random magnitude, over the
kinds and hulls of :mod:`hullab.workbench.selfcheck` (roll decay, GZ, RAO, resistance,
parametric roll; box, Wigley, containership, V-hull, TC-60), white and AR(1) noise up to 0.99 correlation, each
made by the kind's truth simulator (written apart from the diagnosed models) and diagnosed from
the base model by following the recommendations (the shared ``diagnose()``). Prints the table.

Where a verdict says the candidates cannot be told apart and one of them can be measured directly
(the diagnosis's ``measure_apart``: air drag by a wind tunnel, appendage drag from the drawings,
roughness from a hull survey), the case measures it on the truth with a 5 % error (0 when the
effect is absent), enters it as ``conditions.measured_effects`` and follows the recommendations
again, as the verdict tells a user to (:func:`hullab.workbench.selfcheck.run_case`).

Asserted (fixed seed; ``benchmarks/diagnosis_sweep.py --seed S`` draws others), over the cases
whose hidden effects leave a misfit the base model cannot absorb of at least the noise deviation
(RMS, on the noise-free truth; fainter cases are listed, not counted, and may be at most a fifth):
* controls clean (no ``missing_effect`` verdict on the way) in >= 95 %;
* issue 10's targets: the hidden effects in the final model in >= 90 %, a wrong effect in it in
  <= 5 %;
* the same over the separable cases (each hidden effect, dropped or swapped for a look-alike, leaves
  the noise-free truth at least the noise deviation worse fitted on the one record; these must be
  at least 60 % of the counted cases): the V^2-like drags on one resistance record are not, and are
  separated only by the measurement taken apart.
"""

import warnings

import numpy as np
import pytest

from hullab.workbench.selfcheck import control_cases, hidden_cases, run_case

SEED = 11


@pytest.fixture(scope="module")
def outcomes():
    warnings.simplefilter("ignore")
    return [run_case(c) for c in control_cases(40, SEED) + hidden_cases(60, SEED)]


def test_randomised_sweep_meets_the_targets(outcomes):
    controls = [o for o in outcomes if o.control]
    hidden = [o for o in outcomes if not o.control and o.detectable]
    faint = [o for o in outcomes if not o.control and not o.detectable]
    separable = [o for o in hidden if o.separable]
    clean = sum(not any(v.startswith("missing_effect") for v in o.verdicts) for o in controls)
    found_all = sum(o.found for o in hidden)
    wrong_all = sum(bool(o.wrong) for o in hidden)
    found = sum(o.found for o in separable)
    wrong = sum(bool(o.wrong) for o in separable)
    measured = sum(bool(o.measured) for o in hidden)
    print(f"\ncontrols clean {clean}/{len(controls)}; hidden effects in the final model {found_all}/{len(hidden)}, a "
          f"wrong effect in {wrong_all}/{len(hidden)} ({measured} took a measurement apart); of the {len(separable)} "
          f"separable cases the hidden effects are in the final model in {found}, a wrong effect in {wrong}; "
          f"{len(faint)} cases whose hidden effects leave less misfit than the noise (not counted): "
          f"{[(o.case.kind, sorted(o.case.hidden), round(o.signal_to_noise, 2)) for o in faint]}")
    for o in hidden:
        if not o.found or o.wrong:
            print(f"  {o.case.kind} {o.case.hull} hidden {sorted(o.case.hidden)} separability "
                  f"{o.separability:.2f} -> {o.final} {o.verdicts}")
    assert len(outcomes) >= 100 and len(hidden) >= 0.8 * (len(hidden) + len(faint))
    assert {o.case.kind for o in hidden} >= {"roll_decay", "gz", "rao", "resistance", "parametric_roll"}
    assert {o.case.hull for o in hidden} >= {"box", "wigley", "containership", "v_hull"}
    assert clean >= 0.95 * len(controls)
    assert found_all >= 0.90 * len(hidden)
    assert wrong_all <= 0.05 * len(hidden)
    assert len(separable) >= 0.6 * len(hidden)
    assert found >= 0.90 * len(separable)
    assert wrong <= 0.05 * len(separable)


def test_manoeuvre_cases_are_drawn_apart_with_heading_noise_in_range():
    """The manoeuvre self-check cases (benchmarks/diagnosis_sweep.py --manoeuvres; each takes ~30 s to
    follow, too long for this suite): controls first, then one hidden MMG effect each within its
    range in the manoeuvre that shows it; heading noise 0.05-0.3 deg (noise_relative x the truth's
    peak heading, to 1e-9); drawing them leaves the other kinds' random cases as they were."""
    from hullab.workbench import selfcheck

    before = [(c.kind, c.hull, c.hidden, c.seed) for c in selfcheck.hidden_cases(6, seed=3)]
    cases = selfcheck.manoeuvre_cases(2, 4, seed=3)
    assert [(c.kind, c.hull, c.hidden, c.seed) for c in selfcheck.hidden_cases(6, seed=3)] == before
    assert [bool(c.hidden) for c in cases] == [False, False, True, True, True, True]
    hull = selfcheck._hull("kvlcc2")
    for c in cases:
        ranges = dict(selfcheck._MANOEUVRE_HIDDEN[c.conditions["manoeuvre_type"]])
        for eid, values in c.hidden.items():
            assert all(ranges[eid][p][0] <= v <= ranges[eid][p][1] for p, v in values.items())
        peak = float(np.max(np.abs(selfcheck.synthesize(hull, "manoeuvre", c.synth_conditions, c.hidden,
                                                         noise_relative=0.0).y)))
        assert 0.05 - 1e-9 <= c.noise_relative * peak <= 0.3 + 1e-9
