"""The optional Capytaine BEM engine on Wigley I (Journée 1992 model: L 3 m, B 0.3 m, T 0.1875 m).

Needs the `bem` extra (Capytaine), which scripts/test.sh installs; without it these fail, saying so.
"""

import numpy as np
import pytest

from hullab.physics.constants import G, RHO_FRESH
from hullab.physics.hull.generators import wigley1
from hullab.physics.hydrostatics import hydrostatics
from hullab.physics.loading import Loading
from hullab.physics.seakeeping.bem import bem_raos


@pytest.fixture(scope="module")
def wigley_bem():
    hull = wigley1(n_stations=31, points=15)
    loading = Loading(KG_m=0.17, draft_m=0.1875, kxx_m=0.105, kyy_m=0.75, water="fresh")
    return hull, loading, bem_raos(hull, loading, [1.0, 3.0, 9.0], [180.0], dofs=("Heave", "Pitch"))


def test_panel_stiffness_matches_section_hydrostatics(wigley_bem):
    """Capytaine's hydrostatic stiffness from the immersed panels against hullab's section
    clipping: C33 = rho g A_w and C55 = rho g V GM_L (independent geometry paths), within 0.5 %."""
    hull, loading, r = wigley_bem
    hs = hydrostatics(hull, 0.1875, KG_m=0.17, rho=RHO_FRESH)
    assert r.stiffness[0, 0] == pytest.approx(RHO_FRESH * G * hs.waterplane_area_m2, rel=5e-3)
    assert r.stiffness[1, 1] == pytest.approx(RHO_FRESH * G * hs.volume_m3 * hs.gml_m, rel=5e-3)


def test_long_wave_limits(wigley_bem):
    """Long waves (omega = 1 rad/s: lambda = 62 m = 21 L): the hull follows the surface, heave
    RAO -> 1 and pitch RAO -> 1 per wave slope (issue 4's long-wave limits), within 5 %; short
    waves (omega = 9 rad/s, lambda = 0.25 L) excite almost nothing (< 0.1)."""
    _, _, r = wigley_bem
    assert abs(r.rao["heave"][0, 0]) == pytest.approx(1.0, abs=0.05)
    assert abs(r.rao["pitch"][0, 0]) == pytest.approx(1.0, abs=0.05)
    assert abs(r.rao["heave"][0, 2]) < 0.1 and abs(r.rao["pitch"][0, 2]) < 0.1
    assert np.all(np.isfinite(r.added_mass)) and r.panels > 200


def test_unsorted_headings_keep_their_labels(wigley_bem):
    """Headings given as 180 then 90 come back in that order: beam seas give ~no pitch (< 0.01
    per wave slope, a symmetric hull), head seas do (Capytaine sorts directions internally)."""
    hull, loading, _ = wigley_bem
    r = bem_raos(hull, loading, [3.0], [180.0, 90.0], dofs=("Heave", "Pitch"))
    assert list(r.heading_deg) == [180.0, 90.0]
    assert abs(r.rao["pitch"][0, 0]) > 0.5 and abs(r.rao["pitch"][1, 0]) < 1e-2
