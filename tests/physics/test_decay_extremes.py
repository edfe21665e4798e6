"""One extreme per half cycle of a noisy measured decay (physics/roll/timeseries.measured_extremes),
against the analytic linear decay phi = phi0 e^(-zeta w t) cos(w_d t)."""

import math

import numpy as np
import pytest

from hullab.physics.roll.timeseries import decay_analysis, extremes, measured_extremes


def _decay(noise_deg, seed=0, zeta=0.04, w=0.6, phi0=12.0, dt=0.05, duration=150.0):
    t = np.arange(0.0, duration, dt)
    wd = w * math.sqrt(1 - zeta**2)
    clean = phi0 * np.exp(-zeta * w * t) * np.cos(wd * t)
    rng = np.random.default_rng(seed)
    return t, clean + noise_deg * rng.standard_normal(t.size), clean, zeta


def test_clean_signal_gives_the_plain_extremes():
    """Noise-free: the same extremes as :func:`extremes` (5 ms, 0.2 %: both are local parabolas)."""
    t, _, clean, _ = _decay(0.0)
    a_t, a_x = extremes(t, clean)
    b_t, b_x = measured_extremes(t, clean)
    assert b_t.size == a_t.size
    np.testing.assert_allclose(b_t, a_t, atol=5e-3)  # 0.05 % of the 10.5 s period
    np.testing.assert_allclose(b_x, a_x, rtol=2e-3)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_noisy_decay_keeps_one_extreme_per_half_cycle(seed):
    """0.15 deg white noise on a 12 deg decay (zeta 0.04): extremes alternate in sign, those above
    3 deg are half a damped period apart (5 %), and the damping ratio from the decrements is 0.04 within 10 %; the
    plain extremes of the noisy signal give hundreds of spurious ones. Fails if noise ripples are
    taken for half cycles."""
    t, y, _, zeta = _decay(0.15, seed)
    pt, pv = measured_extremes(t, y)
    assert np.all(np.sign(pv[1:]) != np.sign(pv[:-1]))
    half = math.pi / (0.6 * math.sqrt(1 - zeta**2))
    clear = np.abs(pv[1:]) > 3.0  # a flat peak times poorly; above 20 noise deviations it is sharp
    np.testing.assert_allclose(np.diff(pt)[clear], half, rtol=0.05)
    assert extremes(t, y)[0].size > 10 * pt.size
    d = decay_analysis(t, y, noisy=True)
    big = d.mean_amplitude_deg > 1.0
    assert float(np.median(d.zeta[big])) == pytest.approx(zeta, rel=0.10)


def test_decay_table_measured_beside_model():
    """Froude's decrement analysis of a noisy linear decay (zeta 0.04) beside its clean model: the
    fitted extinction coefficient a = pi zeta (Himeno 1981: d = a phi_m + b phi_m^2 with
    a = pi zeta for linear damping) within 10 % measured and 2 % model, b near zero, and the
    period per half cycle 2 pi / w_d within 1 % (model, median measured)."""
    from hullab.workbench.decay_table import decay_table

    t, y, clean, zeta = _decay(0.1, seed=4)
    table = decay_table(t, y, clean)
    wd = 0.6 * math.sqrt(1 - zeta**2)
    for side, tol in (("measured", 0.10), ("model", 0.02)):
        ext = table[side]["extinction"]
        assert ext["a"] == pytest.approx(math.pi * zeta, rel=tol), side
        assert abs(ext["b_per_rad"]) < 0.05 * ext["a"] / math.radians(12.0), side
    model_periods = np.array(table["model"]["period_s"])
    np.testing.assert_allclose(model_periods, 2 * math.pi / wd, rtol=0.01)
    assert float(np.median(table["measured"]["period_s"])) == pytest.approx(2 * math.pi / wd, rel=0.01)
    assert len(table["measured"]["mean_amplitude_deg"]) == len(table["measured"]["decrement_deg"])


def test_fit_curve_gives_back_the_damping_ratio_of_a_linear_decay():
    """x = 10 e^(-s t) cos(w_d t): a linear oscillator's decay, zeta = s / sqrt(s^2 + w_d^2)
    exactly (the log decrement of a half cycle is pi zeta / sqrt(1 - zeta^2)). The fitted law's
    curve (DecayAnalysis.fit_curve, what the dashboard plots) must give that zeta at every mean
    amplitude it spans, within 1e-3 relative, and its decrement must match the measured ones
    within 1 % of the largest; at zero amplitude the ratio is undefined (NaN, not a number)."""
    s, wd = 0.02, 0.6
    t = np.linspace(0.0, 200.0, 40001)
    d = decay_analysis(t, 10.0 * np.exp(-s * t) * np.cos(wd * t))
    fit = d.fit_curve()
    zeta = s / math.hypot(s, wd)
    assert math.isnan(fit["zeta"][0])
    assert np.allclose(fit["zeta"][1:], zeta, rtol=1e-3)
    measured = np.interp(d.mean_amplitude_deg, fit["mean_amplitude_deg"], fit["decrement_deg"])
    assert np.max(np.abs(measured - d.decrement_deg)) < 0.01 * np.max(d.decrement_deg)
    assert fit["mean_amplitude_deg"][-1] == pytest.approx(1.05 * np.max(d.mean_amplitude_deg), rel=1e-12)
