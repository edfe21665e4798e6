"""The msi job's parameters: loading, the sea, speed and heading, exposure, the deck points and grid."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, Field, model_validator

from hullab.contracts.base import HullId, STRICT, invalid
from hullab.contracts.frequencies import FrequencyFields
from hullab.contracts.loading import LoadingParams, radii_errors
from hullab.contracts.sea import SeaParams

MAX_POINTS = 50
MAX_GRID_POINTS = 2500


class PointParams(BaseModel):
    model_config = STRICT
    x_m: float = Field(..., description="from the hull origin, forward + [m]")
    y_m: float = Field(0.0, description="off the centre plane, port + [m]")
    z_m: float = Field(0.0, description="above the baseline [m] (echoed: z does not enter the vertical motion)")
    label: str | None = Field(None, min_length=1, max_length=80)


class GridParams(BaseModel):
    """A deck grid for an MSI heat map: nx x ny points at height z_m (hull coordinates)."""

    model_config = STRICT
    x_min: float
    x_max: float
    nx: int = Field(..., ge=2, le=100)
    y_min: float
    y_max: float
    ny: int = Field(..., ge=1, le=100)
    z_m: float = 0.0

    @model_validator(mode="after")
    def _ordered(self):
        errors = []
        if self.x_max <= self.x_min:
            errors.append((("x_max",), "value_error", f"must be greater than x_min ({self.x_min} m)"))
        if self.ny > 1 and self.y_max <= self.y_min:
            errors.append((("y_max",), "value_error", f"must be greater than y_min ({self.y_min} m) when ny > 1"))
        if self.nx * self.ny > MAX_GRID_POINTS:
            errors.append((("nx",), "value_error", f"nx * ny must be at most {MAX_GRID_POINTS}"))
        if errors:
            raise invalid("GridParams", errors)
        return self

    def axes(self) -> tuple[np.ndarray, np.ndarray]:
        y = np.linspace(self.y_min, self.y_max, self.ny) if self.ny > 1 else np.array([self.y_min])
        return np.linspace(self.x_min, self.x_max, self.nx), y


class MSIParams(FrequencyFields):
    hull_id: HullId
    loading: LoadingParams
    water: Literal["sea", "fresh"] = "sea"
    speed_mps: float = Field(0.0, ge=0, le=100, description="ship speed [m/s]")
    heading_deg: float = Field(180.0, ge=0, le=360, description="wave heading [deg], 180 head seas")
    sea: SeaParams
    points: list[PointParams] = Field(default_factory=list, max_length=MAX_POINTS)
    grid: GridParams | None = None
    exposure_h: float = Field(2.0, gt=0, le=24, description="exposure time [h]")
    regular_wave_amplitude_m: float = Field(
        0.05, gt=0, le=20, description="regular-wave amplitude for the per-frequency MSI curves [m]")
    msi_model: Literal["auto", "lloyd", "mccauley"] = Field(
        "auto", description="auto: Lloyd (O'Hanlon & McCauley) at 2 h, McCauley (1976) otherwise")
    msi_frequency: Literal["m4_m2", "m2_m0", "m5_m4", "m6_m4", "peak"] = "m4_m2"

    @model_validator(mode="after")
    def _consistent(self):
        errors = self.frequency_errors(required=False)
        errors += radii_errors(self.loading, ("kyy_m",))
        if not self.points and self.grid is None:
            errors.append((("points",), "missing", "give at least one point (x_m, y_m, z_m) or a grid"))
        if self.msi_model == "lloyd" and self.exposure_h != 2.0:
            errors.append((("msi_model",), "value_error",
                           "the Lloyd (O'Hanlon & McCauley) form is for 2 h only; use 'mccauley' or 'auto'"))
        w = self.omegas()
        if w is not None and w.size < 8:
            errors.append((("omegas_radps",) if self.omegas_radps is not None else ("omega_range", "n"),
                           "value_error", "at least 8 wave frequencies are needed to integrate a spectrum"))
        if errors:
            raise invalid("MSIParams", errors)
        return self
