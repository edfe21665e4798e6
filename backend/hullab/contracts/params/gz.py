"""The gz job's parameters: the loading, the heels, and a wave or a running attitude."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from hullab.contracts.base import STRICT, HullId, invalid
from hullab.contracts.loading import LoadingParams


class WaveParams(BaseModel):
    model_config = STRICT
    length_m: float = Field(..., gt=0, description="wave length [m]")
    height_m: float = Field(..., ge=0, description="crest-to-trough height [m]")
    crest_x_m: float | None = Field(None, description="crest position from the hull origin [m]; default amidships")


class AttitudeParams(BaseModel):
    """A running attitude: given (``sinkage_m``, ``trim_deg``), or ``from: captive`` at ``speed_mps``,
    solved from the hull's captive-test database (then GZ at rest, at the running trim alone and
    with the dynamic lift come side by side, seed 000 section 5)."""

    model_config = ConfigDict(**STRICT, serialize_by_alias=True)
    source: Literal["given", "captive"] = Field("given", alias="from", description="given sinkage and trim, or "
                                                "solved from the hull's captive-test database at speed_mps")
    sinkage_m: float | None = Field(None, description="running sinkage, down + [m], at x_m (given)")
    trim_deg: float | None = Field(None, ge=-20, le=20, description="running trim, bow up + [deg] (given)")
    x_m: float | None = Field(None, description="where the sinkage is measured [m]; default the LCG (given)")
    speed_mps: float | None = Field(None, ge=0, le=100, description="speed [m/s] (from captive)")

    @model_validator(mode="after")
    def _one_source(self):
        given = {"sinkage_m": self.sinkage_m, "trim_deg": self.trim_deg}
        if self.source == "given":
            missing = [k for k, v in given.items() if v is None]
            problems = [((k,), "missing", "required unless from is captive") for k in missing]
            if self.speed_mps is not None:
                problems.append((("speed_mps",), "extra", "only with from: captive"))
        else:
            problems = [((k,), "extra", "solved from the captive database: leave it out")
                        for k, v in {**given, "x_m": self.x_m}.items() if v is not None]
            if self.speed_mps is None:
                problems.append((("speed_mps",), "missing", "required with from: captive"))
        if problems:
            raise invalid("AttitudeParams", problems)
        return self


class WeatherParams(BaseModel):
    """The windage of the IS Code 2008 2.3 severe wind and rolling (weather) criterion; with it the
    criterion is evaluated on the calm curve, extended to windward to phi0 - phi1."""

    model_config = STRICT
    windage_area_m2: float = Field(..., gt=0, le=1e6, description="A: projected lateral area of the ship and "
                                   "deck cargo above the waterline [m^2]")
    windage_lever_m: float = Field(..., gt=0, le=1e3, description="Z: from the centre of A to the centre of the "
                                   "underwater lateral area, or about to half the draught [m]")
    bilge_keel_area_m2: float = Field(0.0, ge=0, le=1e5, description="A_k: total area of the bilge keels (or "
                                      "bar keel) [m^2], for the factor k of phi1")
    sharp_bilge: bool = Field(False, description="a sharp bilge: k = 0.7")


class GZParams(BaseModel):
    model_config = STRICT
    hull_id: HullId
    loading: LoadingParams
    water: Literal["sea", "fresh"] = "sea"
    heels_deg: list[float] | None = Field(
        None, min_length=2, max_length=721, description="heels [deg]; default 0..heel_max_deg"
    )
    heel_max_deg: float = Field(90.0, gt=0, le=180)
    heel_step_deg: float = Field(1.0, ge=0.25, le=30)
    trim: Literal["free", "fixed"] = "free"
    wave: WaveParams | None = None
    attitude: AttitudeParams | None = None
    flooding_angle_deg: float | None = Field(None, gt=0, le=180)
    weather: WeatherParams | None = Field(None, description="windage for the IS Code 2.3 weather criterion; "
                                          "without it that row is not evaluated")

    @model_validator(mode="after")
    def _consistent(self):
        if self.wave is not None and self.attitude is not None:
            raise ValueError("give either wave or attitude, not both")
        if self.heels_deg is not None and any(b <= a for a, b in zip(self.heels_deg, self.heels_deg[1:])):
            raise ValueError("heels_deg must be strictly increasing")
        return self

    def heels(self) -> np.ndarray:
        if self.heels_deg is not None:
            return np.asarray(self.heels_deg, dtype=float)
        n = int(round(self.heel_max_deg / self.heel_step_deg))
        heels = np.arange(n + 1) * self.heel_step_deg
        return heels if heels[-1] >= self.heel_max_deg - 1e-9 else np.append(heels, self.heel_max_deg)
