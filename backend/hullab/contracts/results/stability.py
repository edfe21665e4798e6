"""Results of the ``gz`` and ``kn`` kinds."""

from __future__ import annotations

from pydantic import Field

from .base import Floats, FloatTable, Obj, ResultModel


class GZResult(ResultModel):
    """The primary curve (crest with a wave, running attitude when given, else calm) per heel,
    the calm-water derived values and criteria, and every curve in ``overlay`` when there are several."""

    heel_deg: Floats = Field(description="heel angles [deg], starboard down +")
    gz_m: Floats = Field(description="righting lever of the primary curve [m]; null where no balance")
    kn_m: Floats = Field(description="KN = GZ + KG sin(phi) [m]")
    trim_deg: Floats = Field(description="free-floating trim at each heel, bow up + [deg]")
    draft_m: Floats = Field(description="draft at the reference station at each heel [m]")
    volume_rel_error: Floats = Field(description="relative displacement error of each balance [-]")
    converged: list[bool] = Field(description="whether each heel's balance converged")
    deck_edge_angle_deg: float | None = Field(None, description="heel at which the deck edge immerses [deg]")
    upright: Obj = Field(description="the upright balance: draft_m, trim_deg, displacement_kg, ...")
    condition: str = Field(description="which curve is primary: calm, wave (the crest), running_attitude (the "
                                       "given or solved running position)")
    equilibrium: Obj = Field(description="upright equilibrium with GM_m, KG_solid_m, free_surface_m")
    hydrostatics: Obj = Field(description="upright hydrostatics at the equilibrium draft")
    derived: Obj = Field(description="calm-water GM, GZmax and its angle, vanishing angle, areas [m rad, cm deg]")
    derived_primary: Obj = Field(description="the same of the primary curve")
    criteria: list[Obj] = Field(description="IS Code 2008 and HSC Code rows: id, required, attained, margin, pass")
    criteria_summary: Obj = Field(description="verdict pass|fail|incomplete with counts")
    criteria_basis: str
    warnings: list[str]
    units: dict[str, str]
    overlay: dict[str, Obj] | None = Field(None, description="calm, crest, trough, running, running_attitude or "
                                                             "dynamic_lift curves by name")
    weather: Obj | None = Field(None, description="with weather: the IS Code 2.3 values (l_w1, l_w2 [m], phi0, "
                                                 "phi1, phi2 [deg], areas a and b [m rad], T [s], s, r, X1, X2, k) "
                                                 "and the curve, extended to windward, they were found on")
    attitude: Obj | None = Field(None, description="with attitude from captive: the solved running attitude "
                                                   "(speed, Fn, sinkage, trim, lift, moment, resistance) and "
                                                   "what each curve holds")


class KNResult(ResultModel):
    displacement_kg: Floats = Field(description="displacement of each draft [kg]")
    draft_m: Floats = Field(description="drafts [m]")
    heel_deg: Floats = Field(description="heels [deg]")
    kn_m: FloatTable = Field(description="KN [m], kn_m[draft][heel]")
    warnings: list[str]
    units: dict[str, str]
