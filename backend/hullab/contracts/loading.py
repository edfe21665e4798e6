"""A loading condition as the API takes it, and its check against the hull it must float."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, model_validator

from ..physics.equilibrium import float_upright
from ..physics.errors import location_of
from ..physics.hull.types import Hull
from ..physics.loading import Loading
from .base import STRICT

Water = Literal["sea", "fresh"]

RADII = {"kxx_m": "roll radius of gyration [m]", "kyy_m": "pitch radius of gyration [m]",
         "kzz_m": "yaw radius of gyration [m]"}


class LoadingParams(BaseModel):
    """A loading condition: exactly one of ``draft_m`` and ``displacement_kg``, and ``KG_m``."""

    model_config = STRICT
    draft_m: float | None = Field(None, gt=0, description="even-keel draft at the reference station [m]")
    displacement_kg: float | None = Field(None, gt=0, description="mass displacement [kg]")
    KG_m: float = Field(..., description="solid height of G above the baseline [m]")
    free_surface_m: float = Field(0.0, ge=0, description="virtual rise of G from free surfaces, FSM/displacement [m]")
    LCG_m: float | None = Field(None, description="G from the hull origin, forward + [m]; default: even keel")
    TCG_m: float = Field(0.0, description="G off the centre plane, port + [m]")
    kxx_m: float | None = Field(None, gt=0, description="roll radius of gyration [m]")
    kyy_m: float | None = Field(None, gt=0, description="pitch radius of gyration [m]")
    water: Water | None = Field(None, description="sea or fresh; default the request's water")

    @model_validator(mode="after")
    def _one_of_draft_or_displacement(self):
        if (self.draft_m is None) == (self.displacement_kg is None):
            raise ValueError("give exactly one of draft_m and displacement_kg")
        return self

    def to_loading(self, water: Water = "sea") -> Loading:
        """The physics loading; ``water`` applies when the loading does not name its own."""
        return Loading(KG_m=self.KG_m, draft_m=self.draft_m, displacement_kg=self.displacement_kg,
                       LCG_m=self.LCG_m, TCG_m=self.TCG_m, kxx_m=self.kxx_m, kyy_m=self.kyy_m,
                       water=self.water or water, free_surface_m=self.free_surface_m)


def bound_problems(hull: Hull, p: LoadingParams) -> list[tuple[str, str]]:
    """``[(loc, reason)]`` for values no loading of this hull can have (checked for every kind
    at submit): a KG of 1e300 m or a draft of 1e-300 m overflowed the physics in the worker."""
    L, B, D = hull.length, 2.0 * hull.max_half_breadth, hull.depth
    x0, x1 = float(hull.x[0]), float(hull.x[-1])
    limits = {"draft_m": (1e-3 * D, None, "a thousandth of the depth"),
              "KG_m": (-D, 10.0 * D, "-D to 10 D"),
              "free_surface_m": (None, 10.0 * D, "10 D"),
              "LCG_m": (x0 - L, x1 + L, "one length beyond either end"),
              "TCG_m": (-B, B, "-B to B"),
              "kxx_m": (None, 2.0 * max(L, B), "2 max(L, B)"),
              "kyy_m": (None, 2.0 * max(L, B), "2 max(L, B)"),
              "displacement_kg": (None, 100.0 * 1025.0 * L * B * D, "100 rho L B D")}
    problems = []
    for name, (low, high, what) in limits.items():
        value = getattr(p, name, None)
        if value is None or ((low is None or value >= low) and (high is None or value <= high)):
            continue
        unit = "kg" if name.endswith("_kg") else "m"
        span = f"{'' if low is None else f'{low:.4g}'} to {'' if high is None else f'{high:.4g}'}".strip()
        problems.append((f"loading.{name}", f"{value:.4g} {unit} is not a loading of this hull "
                                            f"(L {L:.4g} m, B {B:.4g} m, D {D:.4g} m): allowed {span} {unit} ({what})"))
    return problems


def floating_problems(hull: Hull, loading: Loading) -> list[tuple[str, str]]:
    """``[(loc, reason)]`` when the loading does not float the hull upright (milliseconds of work)."""
    try:
        float_upright(hull, loading)
    except ValueError as exc:
        loc, reason = location_of(exc, "loading")
        return [(loc if loc.startswith("loading") else "loading", reason)]
    return []


def radii_errors(loading: LoadingParams, needed: tuple[str, ...]) -> list[tuple[tuple, str, str]]:
    """Errors for the radii of gyration an analysis needs and the loading lacks."""
    return [(("loading", k), "missing", f"required here: the {RADII[k]}")
            for k in needed if getattr(loading, k) is None]
