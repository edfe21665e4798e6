"""The roll case as the roll job kinds take it (issue 5): the wave, the damping, the ship."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, model_validator

from ..physics.loading import Loading
from ..physics.roll import seaway as sw
from ..physics.roll.damping import RollDamping
from ..physics.roll.ikeda import BilgeKeels, roll_geometry
from .base import STRICT, HullId, invalid
from .bilge_keels import BilgeKeelParams, bilge_keels_of
from .loading import LoadingParams, floating_problems

MAX_STEPS = 400_000  # per simulation: keeps a job's memory and time bounded


class WaveSpec(BaseModel):
    """The sea: ``type`` none, regular (``height_m``, ``length_m``) or jonswap (``Hs_m``, ``Tp_s``,
    ``gamma``, ``seed``)."""

    model_config = STRICT
    type: Literal["none", "regular", "jonswap"] = "none"
    height_m: float | None = Field(None, ge=0, description="regular wave: crest-to-trough height [m]")
    length_m: float | None = Field(None, gt=0, description="regular wave: length [m]")
    Hs_m: float | None = Field(None, gt=0, description="jonswap: significant wave height [m]")
    Tp_s: float | None = Field(None, gt=0, description="jonswap: peak period [s]")
    gamma: float = Field(3.3, ge=1, le=10, description="jonswap: peak enhancement factor [-]")
    seed: int = Field(0, ge=0, description="jonswap: random-phase seed (same seed, same sea)")

    @model_validator(mode="after")
    def _fields_for_type(self):
        need = {"regular": ("height_m", "length_m"), "jonswap": ("Hs_m", "Tp_s")}.get(self.type, ())
        errors = [((k,), "missing", f"required for a {self.type} wave") for k in need if getattr(self, k) is None]
        if self.type == "regular" and not errors and self.height_m / self.length_m > 1 / 7:
            errors.append((("height_m",), "value_error",
                           f"steepness H/lambda = {self.height_m / self.length_m:.3f} exceeds the breaking limit 1/7"))
        if errors:
            raise invalid("WaveSpec", errors)
        return self

    def seaway(self, heading_deg: float, speed_mps: float) -> sw.Seaway:
        if self.type == "regular":
            return sw.regular(self.height_m, self.length_m, heading_deg, speed_mps)
        if self.type == "jonswap":
            return sw.irregular_jonswap(self.Hs_m, self.Tp_s, self.gamma, self.seed, heading_deg, speed_mps)
        return sw.calm(heading_deg, speed_mps)


class DampingParams(BaseModel):
    """Roll damping about G: B1 p + B2 p|p| + B3 p^3 (p = roll rate in rad/s)."""

    model_config = STRICT
    B1: float = Field(0.0, ge=0, description="linear [N m s/rad]")
    B2: float = Field(0.0, ge=0, description="quadratic [N m s^2/rad^2]")
    B3: float = Field(0.0, ge=0, description="cubic [N m s^3/rad^3]")

    def damping(self) -> RollDamping:
        return RollDamping(self.B1, self.B2, self.B3, source="given")


class RollCaseParams(BaseModel):
    """A ship, its loading and how it rolls: damping given or by Ikeda's method (the default)."""

    model_config = STRICT
    hull_id: HullId
    loading: LoadingParams
    water: Literal["sea", "fresh"] = "sea"
    speed_mps: float = Field(0.0, ge=0, le=40, description="ship speed [m/s]")
    damping: DampingParams | None = None
    ikeda: bool | None = Field(None, description="Ikeda's roll damping (default when no damping is given)")
    ikeda_amplitude_deg: float = Field(10.0, gt=0, le=60,
                                       description="roll amplitude at which Ikeda's eddy/bilge-keel parts are split")
    bilge_keels: BilgeKeelParams | None = None
    added_inertia_kgm2: float | None = Field(None, ge=0, description="A44 about G [kg m^2]; default strip theory")

    @model_validator(mode="after")
    def _damping_choice(self):
        errors = []
        if self.damping is not None and self.ikeda:
            errors.append((("ikeda",), "value_error", "give damping coefficients or ikeda: true, not both"))
        if self.loading.kxx_m is None:
            errors.append((("loading", "kxx_m"), "missing", "required here: the roll radius of gyration [m]"))
        if errors:
            raise invalid(type(self).__name__, errors)
        return self

    def to_loading(self) -> Loading:
        return self.loading.to_loading(self.water)

    def given_damping(self) -> RollDamping | None:
        """None means: compute Ikeda's."""
        return self.damping.damping() if self.damping is not None else None

    def bilge_keels_arg(self) -> BilgeKeels | None:
        return bilge_keels_of(self.bilge_keels)


def check_case(p: RollCaseParams, hulls: dict) -> list[tuple[str, str]]:
    """Submit-time: the loading floats the hull upright with a positive GM."""
    hull = hulls[p.hull_id]
    problems = floating_problems(hull, p.to_loading())
    if problems:
        return problems
    gm = roll_geometry(hull, p.to_loading()).gm_m
    if not gm > 0:
        return [("loading.KG_m", f"GM = {gm:.4g} m: the upright ship is unstable, it cannot roll about upright")]
    return []


def steps_error(duration_s: float, dt_s: float) -> list[tuple[tuple, str, str]]:
    n = duration_s / dt_s
    if n > MAX_STEPS:
        return [(("dt_s",), "value_error", f"duration_s/dt_s = {n:.0f} steps exceeds {MAX_STEPS}: raise dt_s or "
                                           "shorten duration_s")]
    return []
