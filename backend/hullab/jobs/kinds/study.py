"""Job kinds of the validation workbench (issue 6): ``study_iteration``, ``study_diagnose``, ``synth``.

``study_iteration`` fits one model configuration (the base model plus ``effects``) to a
measurement and evaluates it (:func:`hullab.workbench.iteration.run_iteration`); its
result *is* the iteration: ``index``, ``effects``, ``parameters``, ``parameter_rows``,
``metrics``, ``regimes``, ``curves`` (thinned to 2000 points), units and warnings.

``study_diagnose`` fits the iteration, then every move from it (add a candidate, remove an included
effect, replace one by a look-alike; :mod:`hullab.workbench.moves`) and concludes
(:func:`hullab.workbench.diagnosis.diagnose`). It fans out: ``split`` fits the iteration
once and returns one part per move (the move + the iteration's fitted values); ``run_part`` refits
the move's configuration and returns a compact JSON summary of the
:class:`~hullab.workbench.fitting.FitResult`; ``combine`` rebuilds lightweight FitResults
from the summaries, fits the joint move if there is one, and concludes. ``run`` does the same in
one process. Result: ``verdict``, ``summary``, ``recommendation`` {``add``, ``remove``} (post it as
it is to ``POST /api/v1/studies/{id}/iterations``), ``alternatives``, ``moves``, ``candidates``
(the additions, best first: ``effect``, ``score``, ``fitted``, ``explanation``, ``signature``, ...),
``indistinguishable``, ``evidence``, ``thresholds``.

``synth`` makes a synthetic measurement with hidden effects
(:func:`hullab.workbench.synth.synthesize`); its CSV download is the measurement CSV.

The kind model's preparation (hydrostatics, GZ tables) is cached per process for the last few
(hull geometry, kind, conditions, measurement) so that the parts of one diagnosis run by the same
worker process, and the request-time :func:`check_study` of the study routes, do not repeat it.
"""

from __future__ import annotations

import csv
import io
import logging
import threading
from collections import OrderedDict
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, Field, model_validator

from hullab.contracts.base import MAX_ID
from hullab.contracts.jsonsafe import sha256_hex
from hullab.workbench.catalog import EFFECTS, KINDS, get_effect
from hullab.workbench.conditions import ConditionsError, validate_conditions
from hullab.workbench.fitting import PENALTY, FitResult, information_criteria, parameters_for
from hullab.workbench.measurements import MAX_ROWS, measurement_from_columns
from hullab.workbench.records import Record, RecordsModel

from ...contracts.base import STRICT, invalid
from ..registry import JobContext, JobKind, register
from ...physics.errors import InputError, location_of
from ...contracts.results.studies import StudyDiagnoseResult, StudyIterationResult, SynthResult
from hullab.workbench.synth import _check_hidden
from hullab.workbench.kinds import model_for
from hullab.workbench.iteration import run_iteration
from ..registry import columns_to_csv
from hullab.workbench.diagnosis import diagnose
from hullab.workbench.moves import first_moves
from hullab.workbench.diagnosis import safe_fit
from hullab.workbench.moves import Move
from hullab.workbench.diagnosis import conclude
from hullab.workbench.synth import synthesize, to_csv

log = logging.getLogger(__name__)

Kind = Literal[KINDS]  # type: ignore[valid-type]
PREP_CACHE_SIZE = 4
#: Rows over all the records of a study: a few full-length records, not unbounded.
MAX_STUDY_ROWS = 2 * MAX_ROWS


def _loc_msg(exc: Exception, default: str, prefix: str = "") -> tuple[str, str]:
    """The error's own location (an :class:`InputError`'s) under ``prefix``, else ``default``."""
    loc, msg = location_of(exc, default)
    return prefix + loc, msg


def _as_error(loc: str, msg: str) -> tuple[tuple, str, str]:
    return (tuple(loc.split(".")), "value_error", msg)


# ---- params -----------------------------------------------------------------------------------

MAX_RECORDS = 12


class RecordParams(BaseModel):
    """One record of a multi-record study: its own conditions and measured columns."""

    model_config = STRICT

    label: str = Field(min_length=1, max_length=100, description="the record's name in tables and plots")
    conditions: dict[str, Any] = Field(description="GET /api/v1/studies/conditions documents the keys")
    measurement: dict[str, list[float]] = Field(description="measured columns {name: [values]}, canonical SI names")


class StudyJobParams(BaseModel):
    """A study's data is one record (``conditions`` + ``measurement``) or several (``records``)."""

    model_config = STRICT

    hull_id: int = Field(ge=1, le=MAX_ID, description="stored hull")
    kind: Kind = Field(description="measurement kind")
    conditions: dict[str, Any] | None = Field(None, description="GET /api/v1/studies/conditions documents the keys")
    measurement: dict[str, list[float]] | None = Field(
        None, description="measured columns {name: [values]}, canonical SI names")
    records: list[RecordParams] | None = Field(
        None, min_length=1, max_length=MAX_RECORDS,
        description="several records of this kind in their own conditions, fitted with shared parameters "
                    "(in place of conditions + measurement)")
    effects: list[str] = Field(default_factory=list, max_length=len(EFFECTS),
                               description="effect ids (GET /api/v1/effects) included in this iteration")
    start: dict[str, float] | None = Field(None, description="starting values of the fitted parameters")
    index: int = Field(0, ge=0, le=10_000, description="the iteration's number in its study")

    def _check_record(self, conditions, measurement, prefix: str) -> tuple[dict, list]:
        """The record's conditions (cleaned) and its errors, located under ``prefix``."""
        errors = []
        try:
            conditions = validate_conditions(self.kind, conditions)
        except ConditionsError as exc:
            errors += [_as_error(prefix + loc, msg) for loc, msg in exc.errors]
        try:
            measurement_from_columns(self.kind, measurement)
        except ValueError as exc:
            errors.append(_as_error(*_loc_msg(exc, "measurement", prefix)))
        return conditions, errors

    @model_validator(mode="after")
    def _check_study(self):
        errors = []
        if self.records is not None:
            for field in ("conditions", "measurement"):
                if getattr(self, field) is not None:
                    errors.append(((field,), "value_error", f"give {field} inside each record, not beside records"))
            labels = [r.label for r in self.records]
            for i, r in enumerate(self.records):
                if r.label in labels[:i]:
                    errors.append((("records", i, "label"), "value_error", f"label {r.label!r} is used twice"))
                r.conditions, errs = self._check_record(r.conditions, r.measurement, f"records.{i}.")
                errors += errs
            rows = sum(len(next(iter(r.measurement.values()), [])) for r in self.records)
            if rows > MAX_STUDY_ROWS:
                errors.append((("records",), "value_error",
                               f"{rows} rows over all records, more than a study may hold ({MAX_STUDY_ROWS})"))
        else:
            for field in ("conditions", "measurement"):
                if getattr(self, field) is None:
                    errors.append(((field,), "missing", "field required (or give records)"))
            if not errors:
                self.conditions, errs = self._check_record(self.conditions, self.measurement, "")
                errors += errs
        seen = set()
        for i, eid in enumerate(self.effects):
            if eid not in EFFECTS:
                errors.append(((("effects", i)), "value_error", f"unknown effect {eid!r}; GET /api/v1/effects"))
            elif self.kind not in EFFECTS[eid].kinds:
                errors.append(((("effects", i)), "value_error", f"{eid} does not apply to {self.kind} measurements"))
            elif eid in seen:
                errors.append(((("effects", i)), "value_error", f"{eid} is listed twice"))
            seen.add(eid)
        if errors:
            raise invalid(type(self).__name__, errors)
        return self

    def data(self) -> dict:
        """What identifies the study's data (for caching)."""
        if self.records is not None:
            return {"records": [r.model_dump() for r in self.records]}
        return {"conditions": self.conditions, "measurement": self.measurement}


class IterationParams(StudyJobParams):
    pass


class DiagnoseParams(StudyJobParams):
    history: list[list[str]] = Field(default_factory=list, max_length=10_000,
                                     description="the effects of the study's earlier iterations, oldest first: a "
                                                 "move back to one of them is never recommended")


class SynthParams(BaseModel):
    model_config = STRICT

    hull_id: int = Field(ge=1, le=MAX_ID, description="stored hull")
    kind: Kind = Field(description="measurement kind")
    conditions: dict[str, Any] = Field(description="study conditions plus the truth simulator's own keys")
    hidden: dict[str, dict[str, float]] = Field(default_factory=dict, description="{effect id: {parameter: value}}")
    noise_relative: float = Field(0.01, ge=0, le=0.5, description="noise standard deviation / max |y|")
    noise_std: float | None = Field(None, ge=0, description="noise standard deviation in y units (overrides)")
    seed: int = Field(0, ge=0, le=2**32 - 1)

    @model_validator(mode="after")
    def _check_synth(self):

        errors = []
        try:
            self.conditions = validate_conditions(self.kind, self.conditions, synth=True)
        except ConditionsError as exc:
            errors += [_as_error(loc, msg) for loc, msg in exc.errors]
        for eid, values in self.hidden.items():
            try:
                _check_hidden(self.kind, {eid: values})
            except ValueError as exc:
                loc, msg = _loc_msg(exc, f"hidden.{eid}")
                rest = loc[len(f"hidden.{eid}"):].lstrip(".") if loc.startswith(f"hidden.{eid}") else ""
                errors.append((("hidden", eid, rest) if rest else ("hidden", eid), "value_error", msg))
        if errors:
            raise invalid("SynthParams", errors)
        return self


# ---- shared set-up ----------------------------------------------------------------------------

_prep_cache: OrderedDict[str, tuple[Any, Any]] = OrderedDict()
_prep_lock = threading.Lock()


def _prepared(hull, p: StudyJobParams):
    """(model, prep) for this hull, kind, conditions and measurement; cached per process."""

    key = sha256_hex({"hull": hull.to_dict(), "kind": p.kind, **p.data()})
    with _prep_lock:
        if key in _prep_cache:
            _prep_cache.move_to_end(key)
            return _prep_cache[key]
    with np.errstate(all="ignore"):
        if p.records is None:
            model = model_for(p.kind)
            prep = model.prepare(hull, p.conditions, measurement_from_columns(p.kind, p.measurement))
        else:
            model = RecordsModel(model_for(p.kind))
            prep = model.prepare_records(hull, [Record(r.label, r.conditions, measurement_from_columns(p.kind, r.measurement))
                                                for r in p.records])
    with _prep_lock:
        _prep_cache[key] = (model, prep)
        while len(_prep_cache) > PREP_CACHE_SIZE:
            _prep_cache.popitem(last=False)
    return model, prep


def _check_effects(model, prep, effects: list[str]) -> list[tuple[str, str]]:
    applicable = {e.id for e in model.candidates(prep)}
    problems = []
    for i, eid in enumerate(effects):
        if eid not in applicable:
            _, why = model.applicable(prep, get_effect(eid))
            problems.append((f"effects.{i}", f"{eid} does not apply to this study" + (f": {why}" if why else "")))
    return problems


def check_study(p: StudyJobParams, hulls: dict) -> list[tuple[str, str]]:
    """Request-time check: the kind model can be set up on this hull, conditions and data, and
    every effect applies. Any failure is the input's (422), never a server error. The study
    routes call it before creating a study or an iteration; it is not the kinds' submit ``check``
    because setting a model up can take seconds on a large hull (a GZ table), which a diagnosis
    of an iteration that already succeeded does not need."""
    try:
        model, prep = _prepared(hulls[p.hull_id], p)
    except ValueError as exc:
        return [_loc_msg(exc, "conditions")]
    except Exception as exc:  # untrusted combinations may upset the physics in other ways
        log.warning("preparing a %s study failed", p.kind, exc_info=True)
        return [("conditions", f"the {p.kind} model cannot be set up for this hull, conditions and data "
                               f"({type(exc).__name__}: {exc})")]
    return _check_effects(model, prep, p.effects)


# ---- study_iteration --------------------------------------------------------------------------

def run_study_iteration(p: IterationParams, ctx: JobContext) -> dict:

    ctx.progress(0.0, "preparing the model")
    model, prep = _prepared(ctx.hull(p.hull_id), p)
    ctx.progress(0.2, f"fitting the base model{' + ' + ', '.join(p.effects) if p.effects else ''}")
    with np.errstate(all="ignore"):
        _, evaluation = run_iteration(model, prep, tuple(p.effects), start=p.start)
    return {**evaluation, "index": p.index, "kind": p.kind, "base_model": model.base_title}


def iteration_csv(result: dict) -> str:
    """The iteration's curves: x, measured, model, residual (thinned as plotted)."""

    curves = result.get("curves") or {}
    x_name, y_name = result.get("x_name") or "x", result.get("y_name") or "y"
    columns = {x_name: curves.get("x", []), f"measured_{y_name}": curves.get("measured", []),
               f"model_{y_name}": curves.get("model", []), f"residual_{y_name}": curves.get("residual", [])}
    for key in ("measured_envelope", "model_envelope"):
        if key in curves:
            columns[f"{key}_{y_name}"] = curves[key]
    return columns_to_csv(columns)


# ---- study_diagnose ---------------------------------------------------------------------------

def fit_at(model, prep, effects: tuple[str, ...], values: dict[str, float]) -> FitResult:
    """The FitResult of a configuration at given (already fitted) values, without refitting:
    residual, RSS and BIC exactly as :func:`hullab.workbench.fitting.fit` scores them."""
    params, _ = parameters_for(model, prep, effects)
    observed = model.observed(prep)
    span = float(np.ptp(observed)) or 1.0
    with np.errstate(all="ignore"):
        prediction = model.predict(prep, effects, values)
        r = model.compared(prep, prediction) - observed
    r = np.clip(np.where(np.isfinite(r), r, PENALTY * span), -PENALTY * span, PENALTY * span)
    n, k = int(r.size), len(params)
    rss = float(np.sum(r**2))
    bic, aic = information_criteria(rss, n, k)
    return FitResult(effects=tuple(effects), parameters=params, values={p.name: float(values[p.name]) for p in params},
                     stderr={p.name: None for p in params}, correlation=np.eye(k), prediction=prediction,
                     compared=r + observed, residual=r, rss=rss, n=n, k=k, bic=bic, aic=aic, at_bound=[],
                     success=True, message="evaluated at the fitted values", evaluations=1)


def fit_summary(fitres: FitResult) -> dict:
    """What :func:`hullab.workbench.diagnosis.rank` needs of a candidate's fit, as JSON."""
    return {"effects": list(fitres.effects), "values": dict(fitres.values), "stderr": dict(fitres.stderr),
            "correlation": np.asarray(fitres.correlation, dtype=float).tolist(), "rss": fitres.rss, "n": fitres.n,
            "k": fitres.k, "bic": fitres.bic, "aic": fitres.aic, "at_bound": list(fitres.at_bound),
            "success": fitres.success, "message": fitres.message, "evaluations": fitres.evaluations,
            "warnings": list(fitres.warnings), "compared": np.asarray(fitres.compared, dtype=float).tolist()}


def _floats(values) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def fit_from_summary(model, prep, s: dict) -> FitResult:
    """A lightweight FitResult rebuilt from :func:`fit_summary` (no prediction: rank needs none)."""
    effects = tuple(s["effects"])
    params, _ = parameters_for(model, prep, effects)
    compared = _floats(s["compared"])
    k = len(params)
    corr = np.array(s["correlation"], dtype=float).reshape(k, k) if k else np.zeros((0, 0))
    return FitResult(effects=effects, parameters=params, values={k_: float(v) for k_, v in s["values"].items()},
                     stderr=dict(s["stderr"]), correlation=corr, prediction=compared, compared=compared,
                     residual=compared - model.observed(prep), rss=float(s["rss"]), n=int(s["n"]), k=int(s["k"]),
                     bic=float(s["bic"]), aic=float(s["aic"]), at_bound=list(s["at_bound"]),
                     success=bool(s["success"]), message=str(s["message"]), evaluations=int(s["evaluations"]),
                     warnings=list(s.get("warnings") or []))


def _current_fit(model, prep, p: DiagnoseParams) -> FitResult:

    with np.errstate(all="ignore"):
        fitres, _ = run_iteration(model, prep, tuple(p.effects), start=p.start)
    return fitres


def _diagnosis(p: DiagnoseParams, result: dict, parts: int | None) -> dict:
    result.update({"kind": p.kind, "index": p.index, "iteration_effects": list(p.effects),
                   "candidates_tested": len(result["candidates"]), "moves_tested": len(result["moves"]),
                   "parts": parts})
    return result


def run_study_diagnose(p: DiagnoseParams, ctx: JobContext) -> dict:
    """In-process: the iteration's fit, every move in turn, then the conclusion."""

    ctx.progress(0.0, "preparing the model")
    model, prep = _prepared(ctx.hull(p.hull_id), p)
    result = diagnose(model, prep, tuple(p.effects), start=p.start, history=p.history,
                      progress=lambda f, msg: ctx.progress(0.05 + 0.9 * f, msg))
    return _diagnosis(p, result, None)


def split_study_diagnose(p: DiagnoseParams, ctx: JobContext) -> list[dict]:

    model, prep = _prepared(ctx.hull(p.hull_id), p)
    current = _current_fit(model, prep, p)
    return [{"move": m.to_dict(), "current": current.values} for m in first_moves(model, prep, current.effects)]


def run_study_diagnose_part(p: DiagnoseParams, payload: dict, ctx: JobContext) -> dict:

    model, prep = _prepared(ctx.hull(p.hull_id), p)
    current = fit_at(model, prep, tuple(p.effects), payload["current"])
    fitted = safe_fit(model, prep, current, Move.from_dict(payload["move"]))
    out = {"move": payload["move"], "current": payload["current"]}
    if isinstance(fitted, str):
        return {**out, "error": fitted}
    return {**out, "fit": fit_summary(fitted)}


def combine_study_diagnose(p: DiagnoseParams, results: list[dict], ctx: JobContext) -> dict:
    """The moves' fits from the parts; the joint move (if any) is fitted here, then concluded."""

    model, prep = _prepared(ctx.hull(p.hull_id), p)
    if not results:  # the service runs ``run`` for fewer than two parts; never crash on none
        return run_study_diagnose(p, ctx)
    current = fit_at(model, prep, tuple(p.effects), results[0]["current"])
    moves = [Move.from_dict(r["move"]) for r in results]
    fits = {m.key: r["error"] if "error" in r else fit_from_summary(model, prep, r["fit"])
            for m, r in zip(moves, results)}
    with np.errstate(all="ignore"):
        result = conclude(model, prep, current, moves, fits, p.history)
    return _diagnosis(p, result, len(results))


CANDIDATE_COLUMNS = ("rank", "effect", "title", "score", "delta_bic", "explained_share", "rmse_before",
                     "rmse_after", "significant", "rejected", "fitted")


def diagnosis_csv(result: dict) -> str:
    """The ranked candidates, one row each (fitted values as ``name=value`` pairs)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CANDIDATE_COLUMNS)
    for i, c in enumerate(result.get("candidates") or [], start=1):
        row = {**c, "rank": i, "fitted": " ".join(f"{k}={v}" for k, v in (c.get("fitted") or {}).items())}
        writer.writerow(["" if row.get(col) is None else row.get(col) for col in CANDIDATE_COLUMNS])
    return out.getvalue()


# ---- synth ------------------------------------------------------------------------------------

def run_synth(p: SynthParams, ctx: JobContext) -> dict:

    ctx.progress(0.0, "simulating the truth")
    with np.errstate(all="ignore"):
        m = synthesize(ctx.hull(p.hull_id), p.kind, p.conditions, p.hidden, noise_relative=p.noise_relative,
                       noise_std=p.noise_std, seed=p.seed)
    if m.x.size > MAX_ROWS:
        raise InputError("conditions", f"{m.x.size} samples, more than a measurement may have ({MAX_ROWS})")
    return {"kind": p.kind, "csv": to_csv(m), "columns": m.to_columns(), "x_name": m.x_name, "y_name": m.y_name,
            "n": int(m.x.size), "hull_id": p.hull_id, "conditions": p.conditions, "hidden": p.hidden,
            "noise_relative": p.noise_relative, "noise_std": p.noise_std, "seed": p.seed}


def synth_csv(result: dict) -> str:
    return result.get("csv") or ""


register(JobKind(name="study_iteration", result_model=StudyIterationResult, title="Validation study: fit an iteration (base model + effects)",
                 params_model=IterationParams, run=run_study_iteration, to_csv=iteration_csv))
register(JobKind(name="study_diagnose", result_model=StudyDiagnoseResult, title="Validation study: diagnose the missing effect (candidates fan out)",
                 params_model=DiagnoseParams, run=run_study_diagnose, to_csv=diagnosis_csv,
                 split=split_study_diagnose, run_part=run_study_diagnose_part, combine=combine_study_diagnose))
register(JobKind(name="synth", result_model=SynthResult, title="Synthetic measurement with hidden effects",
                 params_model=SynthParams, run=run_synth, to_csv=synth_csv))
