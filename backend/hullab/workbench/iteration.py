"""An iteration of a study: fit a configuration, then measure how far it is and where it fails."""

from __future__ import annotations

import numpy as np

from .catalog import get_effect
from .fitting import FitResult, fit, parameters_for
from .measured_apart import measured_rows
from .metrics import AT_NOISE_LEVEL, basic_metrics, noise_floor, regime_breakdown
from .model import KindModel

MAX_PLOT_POINTS = 2000


def _thin_index(n: int, limit: int = MAX_PLOT_POINTS) -> np.ndarray:
    return np.arange(0, n, max(1, -(-n // limit)))


def _listed(tracks: dict | list[dict] | None) -> list[dict] | None:
    """A kind's one track (a study of one record) as the records' list."""
    return [tracks] if isinstance(tracks, dict) else tracks


def particulars(prep) -> dict | None:
    """What a roll study's header shows: GM [m] and the dry roll period 2 pi / w0 [s] (I44 = m kxx^2,
    no added inertia), of the first record; None for other kinds."""
    first = prep.preps[0] if hasattr(prep, "preps") else prep
    gm, w0 = getattr(first, "gm_m", None), getattr(first, "w0", None)
    if gm is None or not w0:
        return None
    return {"GM_m": float(gm), "dry_roll_period_s": float(2 * np.pi / w0),
            "note": "dry period: I44 = m kxx^2 without added inertia; the fitted period is in classical"}


def damping(model: KindModel, prep, fitres: FitResult) -> dict | None:
    """Roll decays: the fitted damping in naval-architecture terms (first record of a multi-record study)."""
    inner, first = (model.inner, prep.preps[0]) if hasattr(prep, "preps") else (model, prep)
    summary = getattr(inner, "damping_summary", None)
    return summary(first, fitres.values, tuple(fitres.effects)) if summary is not None else None


def evaluate(model: KindModel, prep, fitres: FitResult) -> dict:
    """Metrics, regime breakdown, parameters and the curves to plot (JSON-able)."""
    observed = model.observed(prep)
    metrics = basic_metrics(observed, fitres.compared)
    metrics.update(model.extra_metrics(prep, fitres.prediction))
    metrics.update({"bic": fitres.bic, "aic": fitres.aic, "rss": fitres.rss, "k": fitres.k})
    variable, bands, var_name = model.regime_variable(prep)
    x = prep.measurement.x
    floor = None if model.compares_envelope else noise_floor(x, prep.measurement.y, getattr(prep, "segments", None))
    metrics["noise_floor"] = floor
    noise = floor["rmse"] if floor else None
    regimes = regime_breakdown(variable, observed, fitres.compared, bands, x, noise_rmse=noise)
    _, owner = parameters_for(model, prep, fitres.effects)
    idx = _thin_index(x.size)
    curves = {"x": x[idx].tolist(), "measured": prep.measurement.y[idx].tolist(),
              "model": np.asarray(fitres.prediction, dtype=float)[idx].tolist(),
              "residual": fitres.residual[idx].tolist()}
    segments = getattr(prep, "segments", None)
    if segments and len(segments) > 1:  # which record each plotted point belongs to
        record = np.concatenate([np.full(sg.stop - sg.start, i) for i, sg in enumerate(segments)])
        curves["record"] = record[idx].tolist()
        curves["record_labels"] = list(prep.labels)
    if model.compares_envelope:
        curves["measured_envelope"] = observed[idx].tolist()
        curves["model_envelope"] = fitres.compared[idx].tolist()
    return {
        "effects": list(fitres.effects),
        "effect_titles": {e: get_effect(e).title for e in fitres.effects},
        "parameters": {p.name: fitres.values[p.name] for p in fitres.parameters},
        "parameter_rows": fitres.parameter_rows(owner),
        "metrics": metrics,
        "regimes": {"variable": var_name, "bands": regimes,
                    "at_noise_level": bool(noise is not None and metrics["rmse"] <= AT_NOISE_LEVEL * noise)},
        "curves": curves,
        "x_name": model.x_name, "y_name": model.y_name, "x_unit": model.x_unit, "y_unit": model.y_unit,
        "compares": "envelope" if model.compares_envelope else "signal",
        "classical": model.classical(prep, np.asarray(fitres.prediction, dtype=float)),
        "tracks": _listed(model.track(prep, fitres.effects, fitres.values)),
        "fit": {"success": fitres.success, "message": fitres.message, "evaluations": fitres.evaluations,
                "at_bound": fitres.at_bound},
        "warnings": list(getattr(prep, "warnings", [])),
        "particulars": particulars(prep),
        "damping": damping(model, prep, fitres),
        "measured_apart": measured_rows(prep),
    }


def run_iteration(model: KindModel, prep, effects: tuple[str, ...],
                  start: dict | None = None) -> tuple[FitResult, dict]:
    """Fit ``effects`` (validated against the kind) and evaluate the result."""
    names = [e.id for e in model.candidates(prep)]
    for e in effects:
        get_effect(e)
        if e not in names:
            ok, why = model.applicable(prep, get_effect(e))
            raise ValueError(f"effect {e!r} does not apply to this {model.kind} study" + (f": {why}" if why else ""))
    fitres = fit(model, prep, tuple(effects), start=start)
    return fitres, evaluate(model, prep, fitres)
