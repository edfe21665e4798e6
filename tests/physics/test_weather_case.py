"""The IS Code 2008 Part A 2.3 weather criterion of a hull in a loading
(:mod:`hullab.physics.stability.weather_case`): the curve extended to windward and the areas.

Reference: the wall-sided box, GZ = sin(phi)(GM + BM tan^2(phi)/2) on both sides (valid while
the deck edge and the bilge stay out of the water, here |phi| < 38.7 deg), with the Code's
areas a (phi_r to phi_e, l_w2 above GZ) and b (phi_e to phi2, GZ above l_w2) integrated by
scipy's quad and the intercepts found by brentq: a code path that shares nothing with the
spline and trapezoid of :mod:`.weather_criterion`.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from hullab.physics.loading import Loading
from hullab.physics.stability.gz import gz_curve
from hullab.physics.stability.weather_case import weather_case

from .analytic_hulls import box_hull

G = 9.80665
GM, BM = 2.0 + 100 / 48 - 3.9, 100 / 48  # box 60 x 10 x 8 m at d = 4 m, KG = 3.9 m


def _wall_sided(phi_deg: float) -> float:
    p = math.radians(phi_deg)
    return math.sin(p) * (GM + BM * math.tan(p) ** 2 / 2)


def _case():
    return box_hull(60.0, 10.0, 8.0, n_stations=11), Loading(KG_m=3.9, draft_m=4.0)


def test_weather_criterion_on_the_wall_sided_box_both_sides():
    """A 200 m^2, Z 4 m, phi_f 30 deg: phi0 and phi_e within 0.001 deg of the wall-sided roots (1 deg
    samples through a spline; measured 2e-7 deg); phi_r = phi0 - phi1 to windward, inside the
    wall-sided range; areas a and b within 1e-4 of quad on the closed form (measured 3e-8);
    phi2 = phi_f."""
    hull, loading = _case()
    w = weather_case(hull, loading, windage_area_m2=200.0, windage_lever_m=4.0, flooding_angle_deg=30.0)
    lw1 = 504 * 200 * 4 / (G * loading.rho * 2400.0)
    lw2 = 1.5 * lw1
    assert w["lw1_m"] == pytest.approx(lw1, rel=1e-9)
    phi0 = brentq(lambda p: _wall_sided(p) - lw1, 1e-9, 35.0)
    phi_e = brentq(lambda p: _wall_sided(p) - lw2, 1e-9, 35.0)
    assert w["phi0_deg"] == pytest.approx(phi0, abs=1e-3)
    assert w["phi_e_deg"] == pytest.approx(phi_e, abs=1e-3)
    phi_r = phi0 - w["phi1_deg"]
    assert -38.0 < phi_r < -5.0 and min(w["heel_deg"]) <= phi_r
    area_a = quad(lambda p: lw2 - _wall_sided(p), phi_r, phi_e)[0] * math.pi / 180
    area_b = quad(lambda p: _wall_sided(p) - lw2, phi_e, 30.0)[0] * math.pi / 180
    assert w["area_a_m_rad"] == pytest.approx(area_a, rel=1e-4)
    assert w["area_b_m_rad"] == pytest.approx(area_b, rel=1e-4)
    assert w["phi2_deg"] == 30.0
    assert w["passed"] is (area_b >= area_a and phi0 <= 16.0)


def test_a_given_calm_curve_is_extended_to_windward_not_recomputed():
    """Given the calm curve from 0 to 90 deg, only the windward heels are computed: the result
    equals the one computed whole (1e-9), and the curve it was assessed on keeps the given heels."""
    hull, loading = _case()
    heels = np.arange(0.0, 90.01, 1.0)
    calm = gz_curve(hull, loading, heels)
    kwargs = dict(windage_area_m2=200.0, windage_lever_m=4.0, flooding_angle_deg=30.0)
    given = weather_case(hull, loading, heel_deg=heels, gz_m=calm.gz_m,
                         deck_edge_angle_deg=calm.deck_edge_angle_deg, **kwargs)
    whole = weather_case(hull, loading, **kwargs)
    for key in ("phi0_deg", "phi1_deg", "phi_e_deg", "area_a_m_rad", "area_b_m_rad"):
        assert given[key] == pytest.approx(whole[key], rel=1e-9), key
    assert given["heel_deg"][-1] == 90.0 and given["heel_deg"][0] < 0
    assert len(given["heel_deg"]) == len(set(given["heel_deg"]))
