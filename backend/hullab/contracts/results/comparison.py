"""Result of the ``comparison`` kind: the criteria rows of every hull, the ranking and its weight
sensitivity, and the curves the overlay plots draw."""

from __future__ import annotations

from pydantic import Field

from .base import Obj, ResultModel


class ComparisonResult(ResultModel):
    name: str
    hull_ids: list[int]
    hulls: list[Obj] = Field(description="per hull: hull_id, name, speed_mps, froude_number, lwl_m, loading "
                                         "(as analysed, radii filled in), omegas, notes")
    rows: list[Obj] = Field(description="criterion, title, group, unit, better (higher|lower|null: not scored), "
                                        "values {hull_id: value}, best (hull id), pass {hull_id: bool} or null, "
                                        "detail {hull_id: where or why missing}, source {hull_id: job id}, note")
    weights: list[Obj] = Field(description="the weights as used: key (group or row id), weight")
    ranking: list[Obj] = Field(description="hull_id, score (0 worst to 1 best), rank; best first")
    sensitivity: list[Obj] = Field(description="per weight: weight (key), value, winner, min_weight, max_weight "
                                               "(null: unbounded), holds")
    curves: dict[str, Obj] = Field(description="per hull id: gz {heel_deg, gz_m}, resistance {speed_mps, "
                                               "froude_length, resistance_N, effective_power_W, trim_deg}, rao "
                                               "{omega_radps, responses}, msi [per heading]")
    warnings: list[str]
    units: dict[str, str]
