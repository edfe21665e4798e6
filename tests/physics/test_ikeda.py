"""Ikeda's roll-damping components (hullab.physics.roll.ikeda).

Published printed values: rolldecay-estimators (martinlarsalbert), tests/test_ikeda_speed_S175.py,
S175 (L 175 m, B 25.4 m, d 9.5 m, Cm 0.95, KG 9.52 m, bilge radius 3 m, b_BK 0.4 m, T_roll 20 s,
phi_a 5 deg, rho 1025, g 9.81). Matched where that code follows Ikeda: hull lift (exact),
friction speed factor, bilge-keel normal force. Its wave factor uses (A1 + 1) for Ikeda's
(A2 + 1) and is compared after removing the constant difference 0.5 (A1 - A2) B_W0."""

import math
import warnings

import numpy as np
import pytest

from hullab.physics.hull.generators import round_bilge
from hullab.physics.loading import Loading
from hullab.physics.roll import ikeda as ik

W = 2 * math.pi / 20
PHI = math.radians(5)
SPEEDS = np.arange(1, 18)


def test_lift_matches_s175_printed_values():
    """B_L at V = 1..17 m/s (kappa = 0.1 for Cm 0.95; OG = d - KG = -0.02 m) to 1e-9."""
    printed = np.array([4595742.29457220, 9191484.58914441, 13787226.8837166, 78127619.0077275])
    got = ik.lift_damping(np.array([1.0, 2.0, 3.0, 17.0]), rho=1025, L=175, B=25.4, d=9.5,
                          Cm=0.95, OG=-0.02)
    np.testing.assert_allclose(got, printed, rtol=1e-9)
    assert ik.lift_damping(0.0, rho=1025, L=175, B=25.4, d=9.5, Cm=0.95, OG=-0.02) == 0.0


def test_friction_speed_factor_matches_s175_series():
    """B_F(V)/B_F(1 m/s) follows the printed series (1 + 4.1 V/(w L)) to 1e-6."""
    printed = np.array([753901.662857896, 806222.383670775, 858543.104483653, 1591033.19586395])
    v = np.array([1.0, 2.0, 3.0, 17.0])
    got = ik.friction_damping(W, PHI, v, rho=1025, nu=1.15e-6, S_f=5404.4, L=175, Cb=0.58, OG=-0.02)
    np.testing.assert_allclose(got / got[0], printed / printed[0], rtol=1e-6)


def test_friction_equals_kato_form():
    """The phi_a-safe form equals 4/(3 pi) rho S r^3 phi w C_f with Kato's C_f (0.2 %)."""
    rho, nu, S, L, Cb, OG = 1025, 1.19e-6, 6000.0, 175.0, 0.58, 0.5
    r_f = ((0.887 + 0.145 * Cb) * S / L - 2 * OG) / math.pi
    for w, pa in ((0.3, 0.05), (0.6, 0.3)):
        rn = 0.512 * (r_f * pa) ** 2 * w / nu
        cf = 1.328 * rn**-0.5 + 0.014 * rn**-0.114
        kato = 4 / (3 * math.pi) * rho * S * r_f**3 * pa * w * cf
        assert ik.friction_damping(w, pa, 0.0, rho=rho, nu=nu, S_f=S, L=L, Cb=Cb, OG=OG) == \
            pytest.approx(kato, rel=2e-3)


def test_wave_speed_factor_against_s175_series():
    """Printed B_W (their A1+1 variant) minus 0.5 (A1 - A2) B_W0 equals Ikeda's factor x B_W0
    (B_W0 = 1.4812e6 at T 20 s from their Bw0_S175 table), 0.2 %; factor = 1 at U = 0."""
    bw0 = 1.481175688811950e06
    printed = np.array([5699056.52723334, 5768890.58302138, 6103827.43105922, 7254068.96665544,
                        10031079.9833426, 14587981.3683833, 19308156.9962379, 21828526.5996131])
    xi = W**2 * 9.5 / 9.81
    a1 = 1 + xi**-1.2 * math.exp(-2 * xi)
    a2 = 0.5 + xi**-1 * math.exp(-2 * xi)
    fac = np.array([ik.wave_speed_factor(W, v, 9.5, g=9.81) for v in SPEEDS[:8]])
    np.testing.assert_allclose(fac * bw0, printed - 0.5 * (a1 - a2) * bw0, rtol=2e-3)
    assert ik.wave_speed_factor(W, 0.0, 9.5) == pytest.approx(1.0, abs=1e-3)


def test_bilge_keel_normal_force_matches_s175():
    """Normal-force part per unit length 1.38498e5 N m s/rad/m (their OG input +0.02 m enters
    r as Ikeda's downward OG; f^2 vs their f differ by 1e-4 at sigma 0.95), 0.1 %."""
    normal, pressure = ik.bilge_keel_section(W, PHI, rho=1025, B=25.4, d=9.5, sigma=0.95,
                                             OG=0.02, b_bk=0.4, bilge_radius_m=3.0)
    assert normal == pytest.approx(1.384980250651594e05, rel=1e-3)
    assert pressure > 0


@pytest.fixture(scope="module")
def ship():
    hull = round_bilge(175, 25.4, 9.5, 15.4, Cb=0.58, Cm=0.95, n_stations=31)
    return hull, Loading(KG_m=9.0, draft_m=9.5, kxx_m=10.0)


def test_components_limits_and_split(ship):
    """Components positive; B_L proportional to U (0 at rest); B_E -> 0 at high speed
    (< 1 % of B_E0 at 20 m/s, w = 0.2); B1 + 8/(3 pi) w phi_a B2 = total (1e-12)."""
    hull, loading = ship
    w = np.array([0.2, 0.35, 0.5])
    bk = ik.BilgeKeels(40.0, 0.4)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r0 = ik.ikeda_damping(hull, loading, w, PHI, 0.0, bilge_keels=bk)
        r5 = ik.ikeda_damping(hull, loading, w, PHI, 5.0, bilge_keels=bk)
        r10 = ik.ikeda_damping(hull, loading, w, PHI, 10.0, bilge_keels=bk)
        r20 = ik.ikeda_damping(hull, loading, w, PHI, 20.0, bilge_keels=bk)
    for r in (r0, r5, r10):
        for c in (r.friction, r.eddy, r.wave, r.bilge_keel_normal, r.bilge_keel_pressure):
            assert np.all(c > 0)
        np.testing.assert_allclose(r.B1 + 8 / (3 * math.pi) * w * PHI * r.B2, r.total, rtol=1e-12)
    assert np.all(r0.lift == 0)
    np.testing.assert_allclose(r10.lift, 2 * r5.lift, rtol=1e-12)
    assert r20.eddy[0] < 0.01 * r0.eddy[0]
    assert np.all(r5.eddy < r0.eddy) and np.all(r5.friction > r0.friction)
    # eddy and bilge keel grow with amplitude (quadratic damping)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        big = ik.ikeda_damping(hull, loading, w, 2 * PHI, 0.0, bilge_keels=bk)
    np.testing.assert_allclose(big.eddy, 2 * r0.eddy, rtol=1e-12)
    assert np.all(big.bilge_keel > r0.bilge_keel)


def test_nondimensional_and_validity(ship):
    """B^ = B/(rho V B^2) sqrt(B/2g); a high KG (OG/d < -1.5) is flagged."""
    hull, loading = ship
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = ik.ikeda_damping(hull, loading, [0.3], PHI)
        geom = ik.roll_geometry(hull, loading)
    expect = r.total / (geom.rho * geom.volume_m3 * geom.B_m**2) * math.sqrt(geom.B_m / (2 * 9.80665))
    np.testing.assert_allclose(r.nondim["total"], expect, rtol=1e-12)
    assert 1e-4 < r.nondim["total"][0] < 0.05
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        hi = ik.ikeda_damping(hull, Loading(KG_m=9.5 + 1.6 * 9.5, draft_m=9.5, kxx_m=10.0), [0.3], PHI)
    assert any("OG/d" in m for m in hi.warnings)


def test_eddy_speed_factor_is_finite_at_every_speed():
    """Ikeda's B_E/B_E0 = K^2/(K^2 + 1), K = 0.04 w L/U (as 1/(1 + (U/0.04 w L)^2)): 1 at U = 0
    and in the limit U -> 0 (U = 1e-300 gave inf/inf = NaN, which then refused the damping), 0 at
    w = 0 with way on, and 1/2 where 0.04 w L = U; exact to 1e-12."""
    from hullab.physics.roll.ikeda import eddy_speed_factor

    w, L = np.array([0.0, 0.5, 1.0]), 20.0
    np.testing.assert_allclose(eddy_speed_factor(w, 0.0, L), [1.0, 1.0, 1.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(eddy_speed_factor(w[1:], 1e-300, L), [1.0, 1.0], rtol=0, atol=1e-12)
    assert eddy_speed_factor(np.array([0.0]), 2.0, L)[0] == 0.0
    assert eddy_speed_factor(np.array([1.0]), 0.04 * 1.0 * L, L)[0] == pytest.approx(0.5, abs=1e-12)
