"""Strip theory (Salvesen, Tuck & Faltinsen 1970) heave and pitch of Wigley I (Journée 1992:
L 3 m, B 0.3 m, T 0.1875 m, fresh water), against limits and the Capytaine BEM engine."""

import warnings

import numpy as np
import pytest

from hullab.physics.constants import G
from hullab.physics.hull.generators import wigley1
from hullab.physics.loading import Loading
from hullab.physics.seakeeping.strip_theory import heave_pitch_raos

L = 3.0
LOADING = Loading(KG_m=0.17, draft_m=0.1875, kxx_m=0.105, kyy_m=0.75, water="fresh")


@pytest.fixture(scope="module")
def hull():
    return wigley1(n_stations=31, points=15)


def omegas_for(lam_over_l):
    return np.sqrt(2 * np.pi * G / (np.asarray(lam_over_l) * L))


def test_long_wave_limits(hull):
    """Issue 4: heave RAO -> 1 and pitch RAO -> 1 per wave slope as omega -> 0 in head seas
    (lambda = 20 L), at rest and at Fn 0.3, within 3 %; beam seas give no pitch (< 1e-6)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        w = omegas_for([20.0])
        for fn in (0.0, 0.3):
            r = heave_pitch_raos(hull, LOADING, w, fn * np.sqrt(G * L), 180.0)
            assert abs(r.heave[0]) == pytest.approx(1.0, abs=0.03)
            assert abs(r.pitch[0]) == pytest.approx(1.0, abs=0.03)
        beam = heave_pitch_raos(hull, LOADING, omegas_for([1.0, 2.0]), 0.0, 90.0)
        assert np.all(np.abs(beam.pitch) < 1e-6)


def test_encounter_frequency_and_bad_input(hull):
    """omega_e = omega + k U in head seas (heading 180 deg); kyy is required; speeds >= 0."""
    w = omegas_for([1.0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = heave_pitch_raos(hull, LOADING, w, 1.0, 180.0)
    assert r.omega_e_radps[0] == pytest.approx(w[0] + w[0] ** 2 / G * 1.0, rel=1e-12)
    with pytest.raises(ValueError, match="kyy_m"):
        heave_pitch_raos(hull, Loading(KG_m=0.17, draft_m=0.1875, water="fresh"), w)
    with pytest.raises(ValueError, match="speed_mps"):
        heave_pitch_raos(hull, LOADING, w, -1.0)


def test_zero_speed_against_capytaine(hull):
    """Issue 4: Wigley I at Fn 0, head seas, lambda/L 0.5-2: strip theory within 10 % of the
    BEM solution (Capytaine, same hull and inertia), taken as 0.10 on the RAO scale whose
    long-wave value is 1 (relative error is meaningless at the heave minimum near lambda = 0.75 L)."""
    from hullab.physics.seakeeping.bem import bem_raos

    w = omegas_for([0.5, 0.75, 1.0, 1.25, 1.5, 2.0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        strip = heave_pitch_raos(hull, LOADING, w, 0.0, 180.0)
        bem = bem_raos(hull, LOADING, w, [180.0], dofs=("Heave", "Pitch"))
    np.testing.assert_allclose(np.abs(strip.heave), np.abs(bem.rao["heave"][0]), atol=0.10)
    np.testing.assert_allclose(np.abs(strip.pitch), np.abs(bem.rao["pitch"][0]), atol=0.10)


def test_speed_trend_at_froude_0_3(hull):
    """Forward speed (issue 4: the speed trend at Fn 0.2-0.3): at Fn 0.3 in head seas the heave
    and pitch resonance moves to lambda/L ~ 1.25 with peaks far above 1, as in Capytaine's
    forward-speed BEM (an independent potential-flow model): same peak wavelength on the grid,
    peaks within 25 %, and the RAOs exceed their zero-speed values near resonance."""
    from hullab.physics.seakeeping.bem import bem_raos

    lam = np.array([0.75, 1.0, 1.25, 1.5, 2.0, 3.0])
    w = omegas_for(lam)
    u = 0.3 * np.sqrt(G * L)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        strip = heave_pitch_raos(hull, LOADING, w, u, 180.0)
        still = heave_pitch_raos(hull, LOADING, w, 0.0, 180.0)
        bem = bem_raos(hull, LOADING, w, [180.0], dofs=("Heave", "Pitch"), speed_mps=u)
    for mode in ("heave", "pitch"):
        s, b = np.abs(getattr(strip, mode)), np.abs(bem.rao[mode][0])
        assert np.argmax(s) == np.argmax(b)
        assert s.max() == pytest.approx(b.max(), rel=0.25)
        assert s.max() > 1.3 and s.max() > np.abs(getattr(still, mode)).max()


def test_shared_section_table_matches_direct_solve(hull):
    """A sweep's interpolated sectional table (48 log-spaced frequencies, PCHIP) reproduces the
    direct per-frequency solve: RAOs within 1e-3 (absolute, on a unit long-wave scale)."""
    from hullab.physics.seakeeping.strip_theory import rao_sweep

    w = omegas_for([0.6, 0.9, 1.2, 1.6, 2.5])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sweep = rao_sweep(hull, LOADING, w, [0.0, 1.0], [180.0, 135.0])
        direct = heave_pitch_raos(hull, LOADING, w, 1.0, 135.0)
    np.testing.assert_allclose(np.abs(sweep[3].heave), np.abs(direct.heave), atol=1e-3)
    np.testing.assert_allclose(np.abs(sweep[3].pitch), np.abs(direct.pitch), atol=1e-3)
