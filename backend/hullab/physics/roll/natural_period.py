"""The natural roll period of the ship alone (no added inertia): T = 2 pi kxx / sqrt(g GM)."""

from __future__ import annotations

import math

from ..constants import G


def dry_roll_period_s(gm_m: float | None, kxx_m: float | None) -> float | None:
    """2 pi kxx / sqrt(g GM) [s] for the dry roll inertia m kxx^2 (small-angle, linear restoring
    W GM phi); None when GM or kxx is missing or not positive (no oscillation about upright)."""
    if gm_m is None or kxx_m is None or not (gm_m > 0 and kxx_m > 0):
        return None
    return 2.0 * math.pi * kxx_m / math.sqrt(G * gm_m)
