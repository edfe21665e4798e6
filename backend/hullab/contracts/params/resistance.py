"""The resistance job's parameters: the craft (a hull and loading, or Savitsky's inputs), speeds, options, and hulls compared."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, Field, model_validator

from hullab.contracts.base import STRICT, HullId
from hullab.contracts.base import invalid as _invalid_errors
from hullab.contracts.loading import LoadingParams

_Strict = STRICT

#: Savitsky's inputs when no hull is given, all required together.
DIRECT_FIELDS = ("displacement_kg", "lcg_m", "vcg_m", "chine_beam_m", "deadrise_deg")
#: Per-craft extras that the top level passes on to ``cases`` as defaults.
SHARED_FIELDS = ("thrust_angle_deg", "thrust_offset_m", "frontal_area_m2", "air_drag_coefficient",
                 "appendages", "flap_chord_m", "flap_span_ratio", "flap_angle_deg")
SPEED_FIELDS = ("speeds_mps", "speeds_kn", "froude_numbers")

PositiveFloat = Annotated[float, Field(gt=0)]


class AppendageParams(BaseModel):
    model_config = _Strict
    name: str = Field("appendage", min_length=1, max_length=80)
    drag_area_m2: float = Field(..., ge=0, description="C_D x reference area [m^2]; drag 1/2 rho V^2 C_D A")


class CraftFields(BaseModel):
    """One craft: ``hull_id`` + ``loading``, or the direct Savitsky inputs; and its extras."""

    model_config = _Strict
    hull_id: HullId | None = Field(None, description="stored hull; with loading, Savitsky's inputs are derived")
    loading: LoadingParams | None = None
    displacement_kg: float | None = Field(None, gt=0, description="mass displacement [kg]")
    lcg_m: float | None = Field(None, gt=0, description="G forward of the transom, along the keel [m]")
    vcg_m: float | None = Field(None, ge=0, description="G above the keel [m]")
    chine_beam_m: float | None = Field(None, gt=0, description="beam over the chines [m]")
    deadrise_deg: float | None = Field(None, ge=0, lt=90, description="deadrise at the LCG [deg]")
    length_m: float | None = Field(None, gt=0, description="waterline length [m], for Froude numbers "
                                                           "(default with a hull: its at-rest waterline length)")
    thrust_angle_deg: float | None = Field(None, gt=-45, lt=45, description="thrust line to the keel, bow-up + [deg]")
    thrust_offset_m: float | None = Field(None, description="thrust line below G, normal to it [m]")
    frontal_area_m2: float | None = Field(None, ge=0, description="frontal area above water, for air drag [m^2]")
    air_drag_coefficient: float | None = Field(None, ge=0, le=5)
    appendages: list[AppendageParams] | None = Field(None, max_length=50)
    flap_chord_m: float | None = Field(None, ge=0, description="trim-flap chord [m] (Savitsky & Brown 1976); 0: none")
    flap_span_ratio: float | None = Field(None, ge=0, le=1, description="flap span / chine beam")
    flap_angle_deg: float | None = Field(None, ge=-10, le=30, description="flap angle, trailing edge down + [deg]")

    def craft_errors(self) -> list[tuple[tuple, str, str]]:
        """Exactly one of hull_id + loading and the complete direct set."""
        errors = []
        given = [f for f in DIRECT_FIELDS if getattr(self, f) is not None]
        if self.hull_id is not None or self.loading is not None:
            if self.hull_id is None:
                errors.append((("hull_id",), "missing", "required with loading: the hull it floats"))
            if self.loading is None:
                errors.append((("loading",), "missing",
                               "required with hull_id: KG_m and a draft_m or displacement_kg"))
            for f in given:
                errors.append(((f,), "extra_forbidden",
                               (f"not allowed with hull_id: {f} is derived from the hull; give "
                                "either hull_id and loading, or the direct inputs")))
        elif not given:
            errors.append((("hull_id",), "missing",
                           "give hull_id and loading, or the direct inputs " + ", ".join(DIRECT_FIELDS)))
        else:
            for f in DIRECT_FIELDS:
                if getattr(self, f) is None:
                    errors.append(((f,), "missing",
                                   f"required with the direct inputs ({', '.join(DIRECT_FIELDS)})"))
        return errors

    @property
    def from_hull(self) -> bool:
        return self.hull_id is not None


class CaseParams(CraftFields):
    label: str | None = Field(None, min_length=1, max_length=80,
                              description="name of the case (default: the hull's name, or 'case <n>')")

    @model_validator(mode="after")
    def _one_craft(self):
        errors = self.craft_errors()
        if errors:
            raise _invalid_errors("CaseParams", errors)
        return self


class ResistanceParams(CraftFields):
    speeds_mps: list[PositiveFloat] | None = Field(None, min_length=1, max_length=200, description="speeds [m/s]")
    speeds_kn: list[PositiveFloat] | None = Field(None, min_length=1, max_length=200, description="speeds [kn]")
    froude_numbers: list[PositiveFloat] | None = Field(
        None, min_length=1, max_length=200, description="length Froude numbers V/sqrt(g L), L the waterline length")
    water: Literal["sea", "fresh"] | None = Field(
        None, description="water of the sweep; default: the loadings' water, else sea")
    friction_line: Literal["ittc1957", "schoenherr"] = "ittc1957"
    roughness_allowance: float = Field(0.0004, ge=0, lt=0.01, description="Delta C_F added to the friction line")
    hull_roughness_um: float | None = Field(
        None, gt=0, lt=5000,
        description="Townsin (1984) average hull roughness [um]; replaces roughness_allowance")
    friction_velocity: Literal["mean_bottom", "boat"] = "mean_bottom"
    wetted_lengths: Literal["savitsky1964", "savitsky_brown1976"] = "savitsky1964"
    whisker_spray: bool = False
    preplaning: bool = True
    efficiency: float = Field(0.7, gt=0, le=1, description="propulsive efficiency P_E / P_D")
    cases: list[CaseParams] | None = Field(None, min_length=1, max_length=12)

    @model_validator(mode="after")
    def _consistent(self):
        errors = []
        speeds = [f for f in SPEED_FIELDS if getattr(self, f) is not None]
        if not speeds:
            errors.append((("speeds_mps",), "missing", "give one of " + ", ".join(SPEED_FIELDS)))
        for f in speeds[1:]:
            errors.append(((f,), "extra_forbidden",
                           f"give only one of {', '.join(SPEED_FIELDS)} (got {', '.join(speeds)})"))
        if self.cases is None:
            errors += self.craft_errors()
            crafts = [((), self)]
        else:
            for f in ("hull_id", "loading", "length_m", *DIRECT_FIELDS):
                if getattr(self, f) is not None:
                    errors.append(((f,), "extra_forbidden",
                                   (f"with cases, give {f} in each case (the top level may only "
                                    f"hold defaults for {', '.join(SHARED_FIELDS)})")))
            labels = {}
            for i, case in enumerate(self.cases):
                if case.label is not None and case.label in labels:
                    errors.append((("cases", i, "label"), "value_error",
                                   f"label {case.label!r} is already used by case {labels[case.label]}"))
                labels.setdefault(case.label, i)
            crafts = [(("cases", i), c) for i, c in enumerate(self.cases)]
        waters = {(prefix, c.loading.water) for prefix, c in crafts
                  if c.loading is not None and c.loading.water is not None}
        for prefix, w in waters:
            if self.water is not None and w != self.water:
                errors.append(((*prefix, "loading", "water"), "value_error",
                               f"{w!r} differs from the sweep's water {self.water!r}"))
        if self.water is None and len({w for _, w in waters}) > 1:
            errors.append((("water",), "value_error",
                           "the loadings name different waters; one sweep has one water: give water"))
        if self.froude_numbers is not None:
            for prefix, c in crafts:
                if not c.from_hull and c.length_m is None:
                    errors.append(((*prefix, "length_m"), "missing",
                                   "required with froude_numbers when no hull gives the length"))
        if errors:
            raise _invalid_errors("ResistanceParams", errors)
        return self

    @property
    def water_used(self) -> str:
        """The sweep's water: ``water``, else the loadings' (all alike), else sea."""
        if self.water is not None:
            return self.water
        crafts = self.cases if self.cases is not None else [self]
        named = [c.loading.water for c in crafts if c.loading is not None and c.loading.water]
        return named[0] if named else "sea"

    def resolved_cases(self) -> list[tuple[str, CraftFields]]:
        """(location prefix, craft) per case; cases take the top-level shared fields as defaults."""
        if self.cases is None:
            return [("", self)]
        out = []
        for i, case in enumerate(self.cases):
            fill = {f: getattr(self, f) for f in SHARED_FIELDS
                    if getattr(case, f) is None and getattr(self, f) is not None}
            out.append((f"cases.{i}.", case.model_copy(update=fill) if fill else case))
        return out
