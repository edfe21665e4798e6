"""A sea spectrum as the API takes it (MSI, irregular responses)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, model_validator

from ..physics.errors import location_of
from ..physics.spectra import WaveSpectrum, spectrum_from
from .base import STRICT, invalid


class SeaParams(BaseModel):
    """A sea spectrum: ``spectrum``, ``Hs_m`` and exactly one of ``Tp_s``, ``Tz_s``, ``T1_s``."""

    model_config = STRICT
    spectrum: Literal["jonswap", "pm", "ittc", "bretschneider"]
    Hs_m: float = Field(..., gt=0, le=30, description="significant wave height [m]")
    Tp_s: float | None = Field(None, ge=0.1, le=60, description="peak period [s]")
    Tz_s: float | None = Field(None, ge=0.1, le=60, description="zero-crossing period [s]")
    T1_s: float | None = Field(None, ge=0.1, le=60, description="mean period 2 pi m0/m1 [s]")
    gamma: float | Literal["dnv"] | None = Field(
        None, description="JONSWAP peak shape (>= 1, default 3.3) or 'dnv' (from Tp/sqrt(Hs))")
    sigma_a: float | None = Field(None, gt=0, lt=1, description="JONSWAP spectral width below the peak")
    sigma_b: float | None = Field(None, gt=0, lt=1, description="JONSWAP spectral width above the peak")
    normalisation: Literal["dnv", "exact"] = "dnv"

    @model_validator(mode="after")
    def _builds(self):
        try:
            self.build()
        except ValueError as exc:
            loc, reason = location_of(exc, "spectrum")
            raise invalid("SeaParams", [((loc,), "value_error", reason)]) from None
        return self

    def build(self) -> WaveSpectrum:
        return spectrum_from(self.model_dump(exclude_none=True), prefix="")
