"""The rao job's parameters: loading, speeds, headings, frequencies, the engine and the roll damping."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from hullab.contracts.base import HullId, invalid
from hullab.contracts.bilge_keels import BilgeKeelParams
from hullab.contracts.frequencies import FrequencyFields, Heading, Speed
from hullab.contracts.loading import LoadingParams, radii_errors


class RAOParams(FrequencyFields):
    hull_id: HullId
    loading: LoadingParams
    water: Literal["sea", "fresh"] = "sea"
    speeds_mps: list[Speed] = Field([0.0], min_length=1, max_length=20, description="ship speeds [m/s]")
    headings_deg: list[Heading] = Field([180.0], min_length=1, max_length=37,
                                        description="wave headings [deg]: 180 head, 90 beam, 0 following seas")
    wave_amplitude_m: float | None = Field(
        None, gt=0, le=50, description="wave amplitude for the roll-damping linearisation [m]")
    engine: Literal["strip", "bem"] = "strip"
    bilge_keels: BilgeKeelParams | None = None

    @model_validator(mode="after")
    def _consistent(self):
        errors = self.frequency_errors(required=True)
        errors += radii_errors(self.loading, ("kxx_m", "kyy_m"))
        if self.engine == "bem" and any(u > 0 for u in self.speeds_mps):
            errors.append((("speeds_mps",), "value_error",
                           "engine 'bem' is zero speed only: every speed must be 0 (use engine 'strip' at speed)"))
        for name in ("speeds_mps", "headings_deg"):
            values = getattr(self, name)
            if len(set(values)) != len(values):
                errors.append(((name,), "value_error", "values must not repeat"))
        if errors:
            raise invalid("RAOParams", errors)
        return self
