"""The sgisc_parametric_roll job's parameters: the roll case, the speed, and the level 2 options."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from hullab.contracts.base import invalid
from hullab.contracts.roll_case import RollCaseParams


class SGISCParams(RollCaseParams):
    speed_mps: float = Field(..., gt=0, le=40, description="service speed V_s [m/s]")
    bilge_keel_area_m2: float = Field(0.0, ge=0, description="total bilge-keel area A_k [m^2]")
    sharp_bilge: bool = False
    roll_period_s: float | None = Field(None, gt=0, le=100, description="natural roll period; default the Circ.'s")
    length_m: float | None = Field(None, gt=0, description="L of the Circ.; default the hull's L_pp")
    full_load_draft_m: float | None = Field(None, gt=0, description="d_full; default the loading's draft")
    c2: Literal["bisection", "full", "skip"] = "bisection"

    @model_validator(mode="after")
    def _damping_choice(self):  # overrides the roll cases' check: kxx is optional here
        if self.damping is not None or self.ikeda is not None:
            raise invalid("SGISCParams", [(("damping",), "value_error", "level 2 uses Ikeda's damping; "
                                           "damping and ikeda are not options of this kind")])
        return self
