"""The regular-wave runs request (``POST /api/v1/tank/regular-waves``): each run's CSV text,
its analysis window and wave-maker frequency, and the test's mode, speed, heading and probe."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

MAX_RUNS = 60


class RunRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    label: str | None = Field(None, min_length=1, max_length=100, description="the run's name (default: run N)")
    csv: str = Field(description="the run as CSV text: time_s, wave_m and the mode's motion column (heave_m, "
                                 "pitch_deg or roll_deg)")
    window_s: Annotated[list[float], Field(min_length=2, max_length=2)] | None = Field(
        None, description="[start, end] of the analysed part [s]; default: from a third of the record (and three "
                          "periods in) to a period before its end, in whole periods")
    omega_radps: float | None = Field(None, gt=0, description="the wave maker's frequency [rad/s], when known "
                                                              "(needed in following seas with a carriage probe)")


class RegularWavesRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    mode: Literal["heave", "pitch", "roll"] = Field(description="the motion of the RAO")
    speed_mps: float = Field(0.0, ge=0, le=100, description="carriage speed [m/s]")
    heading_deg: float | None = Field(None, ge=0, le=360, description="wave heading: 180 head seas, 90 beam, 0 "
                                                                      "following (default 180; 90 for roll)")
    probe: Literal["carriage", "fixed"] = Field("carriage", description="the wave probe moves with the carriage "
                                                                        "(sees the encounter frequency) or stands "
                                                                        "in the tank (sees the wave frequency)")
    runs: list[RunRequest] = Field(min_length=1, max_length=MAX_RUNS)
    curves: bool = Field(True, description="include each run's thinned curves for plotting")
