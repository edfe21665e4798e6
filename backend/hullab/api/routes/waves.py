"""Facts of a regular wave for the forms' hints: frequencies, encounter, the tuned speed."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query

from hullab.services import waves

router = APIRouter(tags=["waves"])

WaveLength = Annotated[float, Query(gt=0, le=1e5, description="wave length [m]")]
Speed = Annotated[float, Query(ge=0, le=100, description="ship speed [m/s]")]
Heading = Annotated[float, Query(ge=-360, le=360, description="180 head seas [deg]")]
RollFrequency = Annotated[float | None, Query(gt=0, le=100, description="roll natural frequency [rad/s]")]
Ratio = Annotated[float | None, Query(gt=0, le=10, description="wanted omega_e / omega_phi")]


@router.get("/waves/regular")
def regular_wave(wave_length_m: WaveLength, speed_mps: Speed = 0.0, heading_deg: Heading = 180.0,
                 omega_phi_radps: RollFrequency = None, ratio: Ratio = None) -> dict:
    """omega, T, omega_e, T_e and the celerity of a deep-water regular wave met at ``speed_mps``
    and ``heading_deg``; with ``omega_phi_radps`` the ratio omega_e/omega_phi, and with ``ratio``
    too the speed that gives it (``speed_for_ratio_mps``, null when none >= 0 does)."""
    return waves.regular(wave_length_m, speed_mps, heading_deg, omega_phi_radps, ratio)
