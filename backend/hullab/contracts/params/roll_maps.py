"""The ince_strutt and susceptibility_map jobs' parameters."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, model_validator

from hullab.contracts.base import STRICT, invalid
from hullab.contracts.roll_case import RollCaseParams, steps_error

MAX_CHART_POINTS = 40_000
MAX_MAP_POINTS = 2_000


# --------------------------------------------------------------------------- Ince-Strutt chart
class ShipPoint(RollCaseParams):
    """A ship on a regular wave: its operating point (delta, eps, c) on the chart."""

    heading_deg: float = Field(180.0, ge=-360, le=360)
    wave_height_m: float = Field(..., gt=0, description="crest-to-trough height [m]")
    wave_length_m: float | None = Field(None, gt=0, description="default: the water-line length L")


class InceStruttParams(BaseModel):
    model_config = STRICT
    zeta: float | None = Field(None, ge=0, le=0.5, description="roll damping ratio, c = 2 zeta sqrt(delta) in "
                               "standard form; default: the ship's zeta when a ship is given, else 0")
    c: float | None = Field(None, ge=0, le=2, description="constant damping of the standard form (instead of zeta)")
    delta_min: float = Field(0.0, ge=-0.5, le=5)
    delta_max: float = Field(1.5, gt=0, le=6)
    eps_max: float = Field(1.0, gt=0, le=3)
    n_delta: int = Field(121, ge=5, le=400)
    n_eps: int = Field(61, ge=3, le=200)
    ship: ShipPoint | None = None

    @model_validator(mode="after")
    def _grid(self):
        errors = []
        if self.delta_max <= self.delta_min:
            errors.append((("delta_max",), "value_error", "must exceed delta_min"))
        if self.n_delta * self.n_eps > MAX_CHART_POINTS:
            errors.append((("n_delta",), "value_error", f"n_delta x n_eps must not exceed {MAX_CHART_POINTS}"))
        if self.c is not None and self.zeta is not None:
            errors.append((("c",), "value_error", "give zeta or c, not both"))
        if errors:
            raise invalid("InceStruttParams", errors)
        return self


# --------------------------------------------------------------------------- susceptibility map
class SusceptibilityParams(RollCaseParams):
    heading_deg: float = Field(180.0, ge=-360, le=360, description="180 head, 0 following seas")
    speeds_mps: list[float] = Field(..., min_length=1, max_length=40, description="ship speeds [m/s]")
    heights_m: list[float] = Field(..., min_length=1, max_length=10, description="wave heights [m]")
    x_axis: Literal["lambda_over_L", "omega_radps"] = "lambda_over_L"
    x_values: list[float] = Field(..., min_length=1, max_length=40, description="wave lengths / L or frequencies")
    duration_s: float | None = Field(None, gt=0, le=3 * 3600, description="default: 40 natural roll periods")
    dt_s: float | None = Field(None, gt=0, le=5, description="default: natural roll period / 60")
    initial_roll_deg: float = Field(1.0, gt=0, le=20, description="initial heel that seeds the instability [deg]")
    heel_step_deg: float = Field(1.0, ge=0.5, le=5, description="heel step of the restoring tables [deg]")

    @model_validator(mode="after")
    def _grid(self):
        errors = []
        n = len(self.speeds_mps) * len(self.heights_m) * len(self.x_values)
        if n > MAX_MAP_POINTS:
            errors.append((("x_values",), "value_error", f"{n} points exceed the {MAX_MAP_POINTS} allowed"))
        for name in ("speeds_mps", "heights_m", "x_values"):
            v = getattr(self, name)
            if any(b <= a for a, b in zip(v, v[1:])):
                errors.append(((name,), "value_error", "must be strictly increasing"))
        if any(s < 0 or s > 40 for s in self.speeds_mps):
            errors.append((("speeds_mps",), "value_error", "speeds must lie in [0, 40] m/s"))
        if any(h <= 0 for h in self.heights_m) or any(x <= 0 for x in self.x_values):
            errors.append((("heights_m",), "value_error", "heights and x values must be > 0"))
        if self.duration_s and self.dt_s:
            errors += steps_error(self.duration_s, self.dt_s)
        if errors:
            raise invalid("SusceptibilityParams", errors)
        return self
