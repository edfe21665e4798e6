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
from typing import Any

import numpy as np

from hullab.contracts.jsonsafe import sha256_hex
from hullab.contracts.params.study import DiagnoseParams, IterationParams, StudyJobParams, SynthParams, _loc_msg
from hullab.workbench.catalog import get_effect
from hullab.workbench.diagnosis import conclude, diagnose, safe_fit
from hullab.workbench.fitting import PENALTY, FitResult, information_criteria, parameters_for
from hullab.workbench.iteration import run_iteration
from hullab.workbench.kinds import model_for
from hullab.workbench.measurements import MAX_ROWS, measurement_from_columns
from hullab.workbench.moves import Move, first_moves
from hullab.workbench.records import Record, RecordsModel
from hullab.workbench.synth import synthesize, to_csv

from ...contracts.results.studies import StudyDiagnoseResult, StudyIterationResult, SynthResult
from ...physics.errors import InputError
from ..registry import JobContext, JobKind, columns_to_csv, register

log = logging.getLogger(__name__)
PREP_CACHE_SIZE = 4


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
