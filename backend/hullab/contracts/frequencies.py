"""Wave frequencies, speeds and headings as the frequency-domain analyses take them."""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import BaseModel, Field, model_validator

from ..physics.seakeeping.deck_msi import MAX_OMEGAS
from .base import STRICT, invalid

#: A wave frequency [rad/s]: 100 rad/s is a 6 mm deep-water wave, past any ship's response.
Omega = Annotated[float, Field(gt=0, le=100, description="wave frequency [rad/s]")]
Speed = Annotated[float, Field(ge=0, le=100, description="ship speed [m/s]")]
Heading = Annotated[float, Field(ge=0, le=360, description="wave heading [deg], 180 head seas")]


class OmegaRange(BaseModel):
    """``n`` equally spaced wave frequencies from ``min`` to ``max`` [rad/s]."""

    model_config = STRICT
    min: float = Field(..., gt=0, le=100, description="lowest wave frequency [rad/s]")
    max: float = Field(..., gt=0, le=100, description="highest wave frequency [rad/s]")
    n: int = Field(..., ge=2, le=MAX_OMEGAS, description="number of frequencies")

    @model_validator(mode="after")
    def _ordered(self):
        if self.max <= self.min:
            raise invalid("OmegaRange", [(("max",), "value_error", f"must be greater than min ({self.min} rad/s)")])
        return self

    def values(self) -> list[float]:
        return np.linspace(self.min, self.max, self.n).tolist()


class FrequencyFields(BaseModel):
    """``omegas_radps`` or ``omega_range`` (exactly one where the kind requires frequencies)."""

    model_config = STRICT
    omegas_radps: list[Omega] | None = Field(
        None, min_length=1, max_length=MAX_OMEGAS, description="wave frequencies [rad/s], increasing")
    omega_range: OmegaRange | None = None

    def frequency_errors(self, required: bool) -> list[tuple[tuple, str, str]]:
        errors = []
        if self.omegas_radps is not None and self.omega_range is not None:
            errors.append((("omega_range",), "extra_forbidden", "give omegas_radps or omega_range, not both"))
        elif required and self.omegas_radps is None and self.omega_range is None:
            errors.append((("omegas_radps",), "missing", "give omegas_radps or omega_range (wave frequencies, rad/s)"))
        w = self.omegas_radps
        if w is not None and any(b <= a for a, b in zip(w, w[1:])):
            errors.append((("omegas_radps",), "value_error", "wave frequencies must be strictly increasing"))
        return errors

    def omegas(self) -> np.ndarray | None:
        if self.omegas_radps is not None:
            return np.asarray(self.omegas_radps, dtype=float)
        if self.omega_range is not None:
            return np.asarray(self.omega_range.values())
        return None
