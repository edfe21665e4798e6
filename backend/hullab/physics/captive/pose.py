"""The waterplane of a hull that sinks and trims about its centre of gravity G: the captive
tests' frame (sinkage of G down +, from its position at rest; trim bow up +)."""

from __future__ import annotations

import numpy as np

from ..axes import up_vector


def rest_offset(cond) -> float:
    """d0 of the balance at rest ``cond`` (:func:`..equilibrium.float_upright`): the waterplane's
    height above G along its normal, so that the plane at (s, theta) is n(theta) . x = n . G + d0 + s."""
    return float(cond.upright.c - cond.upright.n @ cond.g)


def plane_about_g(g: np.ndarray, d0: float, sinkage_m: float, trim_rad: float) -> tuple[np.ndarray, float]:
    """(n, c) of the waterplane n . x = c with G sunk by ``sinkage_m`` and the hull trimmed by ``trim_rad``."""
    n = up_vector(0.0, trim_rad)
    return n, float(n @ g + d0 + sinkage_m)
