"""Honest evidence on correlated residuals (issue 10, part 2).

References: the integrated autocorrelation time of AR(1) noise with lag-1 correlation rho is
(1 + rho)/(1 - rho) (Sokal 1997, eq. 2.21 for an exponential autocorrelation); white noise has
tau = 1. The false-positive target is the issue's: on noise-only controls, white and coloured
(AR(1) up to 0.99 per sample), over every kind, at most 1 in 20 gives a missing-effect verdict.
"""

import numpy as np
import pytest

from hullab.workbench import evidence
from hullab.workbench.selfcheck import control_cases, run_case
from hullab.workbench.synth import coloured_noise


def test_white_noise_counts_every_sample():
    """tau of 20 000 white samples within 10 % of 1."""
    r = np.random.default_rng(1).normal(size=20_000)
    assert evidence.autocorrelation_time(r) == pytest.approx(1.0, abs=0.1)
    assert evidence.effective_size(r) == pytest.approx(20_000, rel=0.1)


@pytest.mark.parametrize("rho", [0.5, 0.9, 0.99])
def test_ar1_noise_has_the_analytic_autocorrelation_time(rho):
    """tau of 200 000 AR(1) samples within 15 % of (1 + rho)/(1 - rho) (Sokal 1997)."""
    e = coloured_noise(np.random.default_rng(2), 200_000, 1.0, rho)
    assert np.std(e) == pytest.approx(1.0, rel=0.1)
    assert evidence.autocorrelation_time(e) == pytest.approx((1 + rho) / (1 - rho), rel=0.15)


def test_segments_are_counted_apart():
    """Two records stacked: n_eff is the sum of each record's n / tau, not the tau of the join."""
    rng = np.random.default_rng(3)
    a, b = coloured_noise(rng, 50_000, 1.0, 0.9), rng.normal(size=50_000)
    both = np.concatenate([a, b])
    n_eff = evidence.effective_size(both, [slice(0, 50_000), slice(50_000, 100_000)])
    assert n_eff == pytest.approx(50_000 / 19 + 50_000, rel=0.1)


def test_short_curve_correlation_is_not_underestimated():
    """On 13 points of AR(1) noise at rho 0.9 the sample lag-1 correlation is biased low and its
    oscillation test is noise; the AR(1) floor at the bias-corrected correlation (raised to its
    75 % upper bound when it exceeds a standard error) keeps the median tau above 5 and tau above
    2.5 in 9 draws of 10 (the true 19 cannot be seen in 13 points, but counting them as 13
    independent samples would be wrong). White noise keeps its samples: median tau under 1.25 on
    13 points and under 1.1 on 2 000, and 2 000 samples at rho 0.5 stay within 15 % of the analytic 3
    (Sokal 1997). 400 draws each."""
    rng = np.random.default_rng(4)

    def taus(n, rho):
        return [evidence.autocorrelation_time(coloured_noise(rng, n, 1.0, rho)) for _ in range(400)]

    short = taus(13, 0.9)
    assert np.median(short) > 5.0 and np.percentile(short, 10) > 2.5
    assert np.median(taus(13, 0.0)) < 1.25
    assert np.median(taus(2000, 0.0)) < 1.1
    assert np.median(taus(2000, 0.5)) == pytest.approx(3.0, rel=0.15)


def test_a_slow_drift_over_a_short_time_series_is_not_read_as_oscillation():
    """481 samples of AR(1) noise at rho 0.99 (a decay 2.4 correlation times long): past a third of
    the record its sample autocorrelation swings below -0.3 by itself. Judging oscillation over
    the first quarter only, the AR(1) floor holds and the median tau over 20 draws is above 150
    (the analytic 199, Sokal 1997; judged over the whole record it was 92). A decaying roll
    residual (40 samples per period over 2 000 samples, 5 % white noise) still reads as
    oscillating: tau under 20 (the floor would put it near 2 000 / 2)."""
    rng = np.random.default_rng(5)
    drift = [evidence.autocorrelation_time(coloured_noise(rng, 481, 1.0, 0.99)) for _ in range(20)]
    assert np.median(drift) > 150.0
    k = np.arange(2000)
    roll = np.cos(2 * np.pi * k / 40) * np.exp(-k / 800) + 0.05 * rng.normal(size=k.size)
    assert evidence.autocorrelation_time(roll) < 20.0


def test_the_number_is_explained():
    assert "all 2000 samples count" in evidence.describe(2000, 1990.0)
    assert "count as 20 independent" in evidence.describe(2000, 20.0)


def test_noise_only_controls_stay_clean_on_every_kind():
    """36 noise-only controls (roll decay on box, Wigley and containership; GZ on the same; RAO
    roll or heave on Wigley and containership; resistance on V-hull III and TC-60), noise 0.3-3 %
    of max |y|, AR(1) correlation 0, 0.5, 0.9 and 0.99; the recommendations are followed from
    the base model. A missing-effect verdict (separable or not) at any step is a false alarm: at
    most 1 in 20. The rate is printed (pytest -s)."""
    outcomes = [run_case(c) for c in control_cases(36, seed=20261218)]
    alarms = [o for o in outcomes if any(v.startswith("missing_effect") for v in o.verdicts)]
    by_corr = {}
    for o in outcomes:
        by_corr.setdefault(o.case.noise_correlation, []).append(o in alarms)
    print("\nfalse-alarm rate by noise correlation:",
          {k: f"{sum(v)}/{len(v)}" for k, v in sorted(by_corr.items())},
          f"overall {len(alarms)}/{len(outcomes)}")
    assert len(alarms) <= len(outcomes) / 20, [(o.case.kind, o.case.hull, o.case.noise_correlation, o.final)
                                              for o in alarms]


def test_separating_measurement_may_name_a_base_parameter():
    """The not-separable verdict asks the catalog for the measurement that separates an effect from
    the base model's parameters (``base.linear_damping``) as well as from other effects: lift
    damping names decays at two speeds; an effect without such an entry gets the generic advice
    instead of an error."""
    from hullab.workbench.catalog import EFFECTS
    from hullab.workbench.diagnosis import _separate_by

    assert "two or more speeds" in _separate_by(["roll.speed_lift_damping"], ["base.linear_damping", *EFFECTS])
    assert "wider range" in _separate_by(["roll.heel_bias"], ["base.linear_damping"])


def test_noise_floor_from_second_differences_and_from_repeats():
    """The data's own noise estimate (workbench.metrics.noise_floor). White noise sigma 0.05 on a
    smooth decay sampled 2000 times: recovered within 10 %; repeat runs (100 x values three times each, sigma
    0.2 about a quadratic): the pooled scatter within 15 %; a 20-point curve without repeats: None.
    Two records each timed from 0: their common times are not repeats."""
    import numpy as np

    from hullab.workbench.metrics import noise_floor

    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 200.0, 2000)
    y = 10 * np.exp(-0.01 * t) * np.cos(0.5 * t) + rng.normal(0, 0.05, t.size)
    assert noise_floor(t, y)["rmse"] == pytest.approx(0.05, rel=0.10)
    both = noise_floor(np.concatenate([t, t]), np.concatenate([y, y[::-1]]), [slice(0, 2000), slice(2000, 4000)])
    assert both["rmse"] == pytest.approx(0.05, rel=0.10) and "second differences" in both["method"]
    xr = np.repeat(np.linspace(1, 10, 100), 3)
    yr = 0.3 * xr**2 + rng.normal(0, 0.2, xr.size)
    assert noise_floor(xr, yr)["rmse"] == pytest.approx(0.2, rel=0.15)
    assert noise_floor(np.linspace(0, 1, 20), np.linspace(0, 1, 20) ** 2) is None
