"""Facts of a regular wave for the forms' hints (the dashboard computes no wave physics)."""

from __future__ import annotations

from hullab.physics.regular_wave import regular_wave_facts, speed_for_encounter_ratio

UNITS = {"k_radpm": "rad/m", "omega_radps": "rad/s", "period_s": "s", "omega_e_radps": "rad/s",
         "encounter_period_s": "s", "celerity_mps": "m/s", "speed_for_ratio_mps": "m/s"}


def regular(wave_length_m: float, speed_mps: float, heading_deg: float, omega_phi_radps: float | None,
            ratio: float | None) -> dict:
    """omega, T, omega_e, T_e and the celerity; with ``omega_phi_radps`` the ratio omega_e/omega_phi,
    and with ``ratio`` too the speed that gives it (``speed_for_ratio_mps``, null when none >= 0 does)."""
    out = regular_wave_facts(wave_length_m, speed_mps, heading_deg, omega_phi_radps)
    if ratio is not None and omega_phi_radps is not None:
        out["speed_for_ratio_mps"] = speed_for_encounter_ratio(ratio, omega_phi_radps, wave_length_m, heading_deg)
    return {**out, "units": UNITS}
