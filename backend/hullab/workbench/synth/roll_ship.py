"""The ship both roll truth simulators start from: floated upright in the study's loading, its
hydrostatics, mass, weight, GM and dry roll inertia and frequency (SI)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ...physics.constants import G
from ...physics.equilibrium import FloatingCondition, float_upright
from ...physics.errors import InputError
from ...physics.hydrostatics import Hydrostatics, hydrostatics
from ...physics.loading import Loading
from ..kinds.roll_decay import loading_from


@dataclass(frozen=True)
class RollShip:
    loading: Loading
    condition: FloatingCondition
    hydrostatics: Hydrostatics
    mass_kg: float
    weight_N: float
    gm_m: float
    I44_kgm2: float  # dry: m kxx^2
    w0_radps: float  # dry natural frequency sqrt(W GM / I44)


def roll_ship(hull, conditions: dict) -> RollShip:
    loading = loading_from(conditions)
    if loading.kxx_m is None:
        raise InputError("conditions.loading.kxx_m", "required for roll")
    cond = float_upright(hull, loading)
    hs = hydrostatics(hull, cond.draft_m, cond.trim_deg, KG_m=loading.KG_fluid_m, rho=loading.rho)
    mass = cond.volume * loading.rho
    weight, gm = mass * G, hs.gmt_m
    if not gm > 0:
        raise InputError("conditions.loading.KG_m", f"GM = {gm:.4g} m is not positive")
    inertia = mass * loading.kxx_m**2
    return RollShip(loading, cond, hs, mass, weight, gm, inertia, math.sqrt(weight * gm / inertia))
