"""Regular-wave runs as time series -> one RAO record (issue 10, part 4), as a use case: each run
parsed, its window fitted with first harmonics, its curves thinned for plotting. Refusals name
the run and the column (:func:`runs_refused`)."""

from __future__ import annotations

import numpy as np

from hullab.contracts.tank import RegularWavesRequest
from hullab.workbench.measurements import MeasurementCSVError
from hullab.workbench.regular_waves import MOTION_COLUMNS, RunError, analyse_run, parse_run, rao_csv

from .errors import ServiceError, refused

#: Samples over all runs of one request. The analysis answers at once (the dashboard repeats it as a
#: window is dragged): ~0.2 s for 10 runs x 6 000 samples, ~3 s at this bound (2-core machine).
MAX_TOTAL_SAMPLES = 500_000
#: Points per plotted curve of a run (the analysis uses every sample).
CURVE_POINTS = 1500


def runs_refused(entries: list[dict]) -> ServiceError:
    """422 whose entries carry, beside ``loc`` and ``msg``, the run and the CSV line and column."""
    return refused(entries, "Invalid regular-wave runs")


def _thin(n: int) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(n, CURVE_POINTS)).round().astype(int))


def _curves(run, point) -> dict:
    """Thinned time series and the fitted first harmonics (inside the window only)."""
    t = run.time_s
    idx = _thin(t.size)
    ts = t[idx]
    inside = (ts >= point.window_s[0]) & (ts <= point.window_s[1])

    def fitted(h, y):
        coef_mean = float(np.mean(y[(t >= point.window_s[0]) & (t <= point.window_s[1])]))
        values = coef_mean + h.amplitude * np.cos(h.omega_radps * ts - h.phase_rad)
        return [float(v) if ok else None for v, ok in zip(values, inside)]

    return {"time_s": ts.tolist(), "wave_m": run.wave_m[idx].tolist(), "motion": run.motion[idx].tolist(),
            "wave_fit": fitted(point.wave, run.wave_m), "motion_fit": fitted(point.motion, run.motion)}


def analyse(req: RegularWavesRequest, heading: float, labels: list[str]) -> dict:
    """Every run of the request -> its RAO point (and curves)."""
    points, curves, total = [], [], 0
    for i, (r, label) in enumerate(zip(req.runs, labels)):
        try:
            run = parse_run(req.mode, label, r.csv)
        except MeasurementCSVError as exc:
            raise runs_refused([{"loc": f"runs.{i}.csv", "msg": f"{exc.location}: {exc.message}", "line": exc.line,
                              "column": exc.column, "run": label}]) from None
        total += run.time_s.size
        if total > MAX_TOTAL_SAMPLES:
            raise runs_refused([{"loc": f"runs.{i}.csv", "msg": f"the runs hold more than {MAX_TOTAL_SAMPLES} samples "
                              "in all; thin them or send fewer runs at a time", "run": label}])
        run.window_s = tuple(r.window_s) if r.window_s else None
        run.omega_radps = r.omega_radps
        try:
            with np.errstate(all="ignore"):
                point = analyse_run(run, req.mode, speed_mps=req.speed_mps, heading_deg=heading,
                                    probe=req.probe, loc=f"runs.{i}")
        except RunError as exc:
            raise runs_refused([{"loc": exc.loc, "msg": exc.reason, "run": label}]) from None
        points.append(point)
        if req.curves:
            curves.append(_curves(run, point))
    out = {"mode": req.mode, "motion_column": MOTION_COLUMNS[req.mode], "speed_mps": req.speed_mps,
           "heading_deg": heading, "probe": req.probe,
           "rao_unit": "m/m" if req.mode == "heave" else "rad per rad of wave slope (k zeta_a)",
           "points": [p.to_dict() for p in points], "measurements_csv": rao_csv(points),
           "warnings": [w for p in points for w in p.warnings]}
    if req.curves:
        out["curves"] = curves
    return out
