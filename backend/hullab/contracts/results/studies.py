"""Results of the validation workbench's kinds: an iteration, a diagnosis, a synthetic record."""

from __future__ import annotations

from typing import Any

from pydantic import Field

from .base import Obj, ResultModel


class StudyIterationResult(ResultModel):
    index: int
    kind: str
    base_model: str
    effects: list[str]
    effect_titles: dict[str, str]
    parameters: Obj = Field(description="fitted parameters by name, SI")
    parameter_rows: list[Obj] = Field(description="name, value, unit, standard error, bounds, at_bound")
    metrics: Obj = Field(description="rmse, nrmse, max_error, bias, r2, bic, aic, rss, n, k; per record in records")
    regimes: Obj
    curves: Obj = Field(description="x, measured, model, residual (and per-record labels)")
    x_name: str
    y_name: str
    x_unit: str
    y_unit: str
    compares: str
    classical: list[Obj] | None = Field(description="decays: decrement and period against mean amplitude; manoeuvres: "
                                                      "a turning circle's times and steady rate or a zig-zag's overshoots")
    fit: Obj = Field(description="success, message, evaluations, at_bound")
    tracks: list[Obj] | None = Field(None, description="manoeuvres: per record (label), the plan-view track at the "
                                                        "record's times: time_s [s], model_x_m, model_y_m [m] and, "
                                                        "when the record has them, measured_x_m, measured_y_m [m], in "
                                                        "the record's frame (x along the approach course, y to "
                                                        "starboard)")
    warnings: list[str]
    particulars: Obj | None = Field(None, description="roll studies: GM_m [m] and dry_roll_period_s [s]")
    damping: Obj | None = Field(None, description="roll decays: B44_eq [N m s], zeta and B^ against amplitude, "
                                                  "fitted and by Ikeda's method")
    measured_apart: list[Obj] = Field(default_factory=list, description=(
        "effects held at values measured apart (conditions.measured_effects): effect, title, record, values, "
        "units, measured_by"))


class StudyDiagnoseResult(ResultModel):
    verdict: str = Field(description="missing_effect | missing_effect_not_separable | no_significant_missing_effect")
    summary: str
    recommendation: Obj = Field(description="{add: [ids], remove: [ids]}: post it to /studies/{id}/iterations")
    current: Obj
    recommended_move: Obj | None
    alternatives: list[Obj]
    moves: list[Obj]
    candidates: list[Obj]
    indistinguishable: list[Any]
    measure_apart: list[str] = Field(default_factory=list, description=(
        "effects of a tie (and their look-alikes) whose size can be measured directly: enter the measured "
        "values as conditions.measured_effects to settle it"))
    evidence: Obj = Field(description="n, n_effective, criterion and what the number means")
    thresholds: Obj
    kind: str
    index: int
    iteration_effects: list[str]
    candidates_tested: int
    moves_tested: int
    parts: int


class SynthResult(ResultModel):
    kind: str
    csv: str = Field(description="the measurement CSV")
    columns: Obj
    x_name: str
    y_name: str
    n: int
    hull_id: int
    conditions: Obj
    hidden: Obj = Field(description="the hidden effects and their parameters")
    noise_relative: float | None
    noise_std: float | None
    seed: int | None
