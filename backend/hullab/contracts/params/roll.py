"""The roll_simulation and roll_decay jobs' parameters: the roll case plus the sea or the release."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from hullab.contracts.base import invalid
from hullab.contracts.roll_case import RollCaseParams, WaveSpec, steps_error


class RollSimulationParams(RollCaseParams):
    model: Literal["1dof", "3dof"] = "1dof"
    heading_deg: float = Field(180.0, ge=-360, le=360, description="wave heading: 180 head, 90 beam, 0 following")
    wave: WaveSpec = Field(default_factory=WaveSpec)
    duration_s: float = Field(600.0, gt=0, le=4 * 3600, description="simulated time [s]")
    dt_s: float = Field(0.1, gt=0, le=5, description="integration step [s]")
    initial_roll_deg: float = Field(1.0, ge=-60, le=60, description="heel at t = 0 [deg], starboard down +")
    radiation: Literal["constant", "cummins"] = Field("constant", description="3-DOF radiation forces")
    output_dt_s: float | None = Field(None, gt=0, description="interval of the stored samples [s]")

    @model_validator(mode="after")
    def _steps(self):
        errors = steps_error(self.duration_s, self.dt_s)
        if errors:
            raise invalid("RollSimulationParams", errors)
        return self


class RollDecayParams(RollCaseParams):
    model: Literal["1dof", "3dof"] = "1dof"
    initial_roll_deg: float = Field(15.0, ge=0.5, le=60, description="heel at release [deg]")
    duration_s: float | None = Field(None, gt=0, le=4 * 3600, description="default: 15 natural roll periods")
    dt_s: float | None = Field(None, gt=0, le=5, description="default: natural roll period / 100")
    radiation: Literal["constant", "cummins"] = "constant"
