"""The 6-DOF's captive force grid (:mod:`hullab.physics.captive.dynamic_table`) read trilinearly.

Reference: scipy's ``RegularGridInterpolator`` (linear) on the same grid, an independent
implementation; tolerance 1e-12 relative to the table's scale. Axes with a single value (a
database measured at one trim, say) drop out of the interpolation."""

import math

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from hullab.physics.captive.dynamic_table import DynamicForces

LENGTH = 100.0


def _axes(shape):
    full = (np.linspace(0.2, 0.8, shape[0]), np.linspace(-2.0, 4.0, shape[1]), np.linspace(-0.1, 0.3, shape[2]))
    single = (np.array([0.5]), np.array([1.0]), np.array([0.0]))
    return [f if n > 1 else s for f, s, n in zip(full, single, shape)]


@pytest.mark.parametrize("shape", [(5, 6, 7), (1, 6, 7), (5, 1, 7), (5, 6, 1), (1, 1, 3)])
def test_trilinear_equals_scipy_on_the_grid_and_between(shape):
    """100 random points inside each grid, single-value axes included: scipy's value (1e-12)."""
    rng = np.random.default_rng(7)
    axes = _axes(shape)
    fz, my = rng.normal(size=shape), rng.normal(size=shape)
    table = DynamicForces(*axes, fz, my, length_m=LENGTH)
    live = [i for i, a in enumerate(axes) if a.size > 1]
    refs = [RegularGridInterpolator([axes[i] for i in live], t.reshape([shape[i] for i in live])) for t in (fz, my)]
    for _ in range(100):
        point = [rng.uniform(a[0], a[-1]) for a in axes]
        got = table.at(point[0] * math.sqrt(9.80665 * LENGTH), math.radians(point[1]), point[2])
        for value, ref, t in zip(got, refs, (fz, my)):
            expected = ref([point[i] for i in live])[0]
            assert value == pytest.approx(expected, abs=1e-12 * np.abs(t).max())
    assert not table.went_outside


def test_below_the_lowest_froude_number_the_forces_fall_as_its_square_and_edges_are_flagged():
    """Half the lowest Fn: a quarter of the forces there (1e-12); a trim beyond the grid is held
    at its edge and flagged until reset."""
    axes = _axes((3, 4, 5))
    fz = np.arange(60.0).reshape(3, 4, 5) + 1.0
    table = DynamicForces(*axes, fz, -fz, length_m=LENGTH)
    u0 = 0.2 * math.sqrt(9.80665 * LENGTH)
    at_lowest = table.at(u0, math.radians(1.0), 0.1)
    half = table.at(0.5 * u0, math.radians(1.0), 0.1)
    assert half == pytest.approx((0.25 * at_lowest[0], 0.25 * at_lowest[1]), rel=1e-12)
    assert not table.went_outside
    assert table.at(u0, math.radians(9.0), 0.1) == pytest.approx(table.at(u0, math.radians(4.0), 0.1), rel=1e-12)
    assert table.went_outside
    table.reset()
    assert not table.went_outside
