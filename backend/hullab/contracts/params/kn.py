"""The kn job's parameters: drafts or displacements, heels, trim and water."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, model_validator

from hullab.contracts.base import STRICT, HullId


class KNParams(BaseModel):
    model_config = STRICT
    hull_id: HullId
    drafts_m: list[float] = Field(..., min_length=1, max_length=60, description="even-keel drafts [m]")
    heels_deg: list[float] = Field(
        default_factory=lambda: [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0],
        min_length=1, max_length=181,
    )
    water: Literal["sea", "fresh"] = "sea"
    trim: Literal["free", "fixed"] = "free"

    @model_validator(mode="after")
    def _sorted(self):
        for name in ("drafts_m", "heels_deg"):
            v = getattr(self, name)
            if any(b <= a for a, b in zip(v, v[1:])):
                raise ValueError(f"{name} must be strictly increasing")
        if any(t <= 0 for t in self.drafts_m):
            raise ValueError("drafts_m must be positive")
        if any(not 0 < h <= 180 for h in self.heels_deg):
            raise ValueError("heels_deg must lie in (0, 180]")
        return self
