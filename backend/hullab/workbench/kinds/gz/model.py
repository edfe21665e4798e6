"""The GZ (heel test) kind model: the conditions read, the base model and its effects (the
package docstring gives the physics)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ....physics.errors import InputError
from ....physics.loading import Loading
from ....physics.stability.gz import gz_curve
from ...catalog import Effect, Parameter
from ...condition_docs import number_doc
from ...metrics import Band
from ...model import KindModel, Measurement
from ..roll_decay import loading_from
from .estimates import _start
from .families import HELD, _curve, physical_parameters


@dataclass
class GZPrep:
    measurement: Measurement
    hull: object
    loading: Loading
    heels: np.ndarray  # distinct measured heels [deg], increasing
    index: np.ndarray  # sample -> position in heels
    trim: str
    speed_mps: float | None
    wave_length_m: float
    length_m: float
    draft_m: float
    depth_m: float
    static_trim_deg: float
    sin_phi: np.ndarray  # at heels
    base: np.ndarray  # base curve at heels
    held: dict[str, float]  # parameter name -> value measured (from the conditions)
    fixed: dict[str, float] = field(default_factory=dict)  # held by the model: not separable on this hull
    cache: dict = field(default_factory=dict)
    starts: dict = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)


def _number(conditions: dict, key: str, *, positive: bool = False) -> float | None:
    v = conditions.get(key)
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or (positive and v <= 0):
        raise InputError(f"conditions.{key}", f"must be a {'positive' if positive else 'finite'} number")
    return float(v)


class GZModel(KindModel):
    kind = "gz"
    x_name, y_name, x_unit, y_unit = "heel_deg", "gz_m", "deg", "m"
    base_title = "static GZ curve of the hull's hydrostatics (free trim, or the upright trim held)"
    condition_keys = ("loading", "trim", "speed_mps", "wave_length_m", "wave_height_m", "wave_crest_x_over_L",
                      "running_sinkage_m", "running_trim_deg")
    condition_docs = {
        "speed_mps": number_doc("m/s", "GZ: speed of the heel test; 0 means at rest (then the running attitude does "
                                     "not apply); omitted: unknown", lower=0.0),
        "wave_length_m": number_doc("m", "GZ: length of the wave of gz.wave_profile; default the hull "
                                         "length", lower=0.0, lower_strict=True),
        "wave_height_m": number_doc("m", "GZ: measured wave height; holds gz.wave_profile's wave_height_m (not fitted)",
                                  lower=0.0),
        "wave_crest_x_over_L": number_doc("-", "GZ: measured crest position / hull length from the hull origin; holds "
                                             "gz.wave_profile's crest_x_over_L (not fitted)"),
        "running_sinkage_m": number_doc("m", "GZ: measured running sinkage at the LCG, down +; holds "
                                           "gz.running_attitude's sinkage_m (not fitted)"),
        "running_trim_deg": number_doc("deg", "GZ: measured running trim (absolute, bow up +); holds "
                                            "gz.running_attitude's trim_deg (not fitted)", lower=-45.0, upper=45.0),
    }

    # ------------------------------------------------------------------------------ prepare
    def prepare(self, hull, conditions: dict, measurement: Measurement) -> GZPrep:
        loading = loading_from(conditions)
        trim = conditions.get("trim", "free")
        if trim not in ("free", "fixed"):
            raise InputError("conditions.trim", f"must be 'free' or 'fixed', got {trim!r}")
        speed = _number(conditions, "speed_mps")
        if speed is not None and speed < 0:
            raise InputError("conditions.speed_mps", "must be >= 0")
        length = float(hull.length)
        wave_length = _number(conditions, "wave_length_m", positive=True) or length
        held = {name: _number(conditions, key) for key, name in HELD.items() if conditions.get(key) is not None}
        if held.get("wave_height_m") is not None and not 0 <= held["wave_height_m"] <= wave_length / 7:
            raise InputError("conditions.wave_height_m", "must lie between 0 and the breaking limit wave_length_m / 7")
        x = np.asarray(measurement.x, dtype=float)
        if not np.all(np.isfinite(x)) or np.any(np.abs(x) > 180):
            raise InputError("heel_deg", "every heel must be a finite angle within -180..180 deg")
        heels, index = np.unique(x, return_inverse=True)
        if heels.size < 3:
            raise InputError("heel_deg", "need at least three distinct heels")
        curve = gz_curve(hull, loading, heels, trim=trim)
        warnings = list(curve.warnings)
        ok = np.isfinite(curve.gz_m)
        if not ok.all():
            keep = ok[index]
            measurement = Measurement(measurement.kind, measurement.x_name, measurement.y_name,
                                      measurement.x[keep], measurement.y[keep],
                                      {k: v[keep] for k, v in measurement.extra.items()})
            if keep.sum() < 3:
                raise InputError("heel_deg", "fewer than three heels have a balance on the base curve")
            prep = self.prepare(hull, conditions, measurement)
            prep.warnings.insert(0, f"{int((~keep).sum())} samples at heels without a balance "
                                    f"({', '.join(f'{h:g}' for h in heels[~ok])} deg) dropped")
            return prep
        return GZPrep(measurement=measurement, hull=hull, loading=loading, heels=heels, index=index, trim=trim,
                      speed_mps=speed, wave_length_m=float(wave_length), length_m=length,
                      draft_m=float(curve.upright["draft_m"]), depth_m=float(hull.depth),
                      static_trim_deg=float(curve.upright["trim_deg"]), sin_phi=np.sin(np.radians(heels)),
                      base=np.asarray(curve.gz_m, dtype=float), held=held, warnings=warnings)

    def base_parameters(self, prep: GZPrep) -> list[Parameter]:
        return []

    catalog_parameters = staticmethod(physical_parameters)

    def effect_parameters(self, prep: GZPrep, effect_id: str) -> list[Parameter]:
        """:meth:`catalog_parameters` started from values estimated from the data, without those
        the conditions measured or this curve cannot separate (:func:`_estimate`)."""
        params = self.catalog_parameters(prep, effect_id)
        start = {}
        if effect_id == "gz.running_attitude":
            start = dict(zip(("sinkage_m", "trim_deg"), _start(prep, "attitude")))
        elif effect_id == "gz.wave_profile":
            start = dict(zip(("wave_height_m", "crest_x_over_L"), _start(prep, "wave")))
        notes = [f"{p.name} held at {prep.held[p.name]:.4g} {p.unit} (measured)" for p in params if p.name in prep.held]
        notes += [f"{p.name} held at its best fit {prep.fixed[p.name]:.4g} {p.unit} (not separable on this curve)"
                  for p in params if p.name in prep.fixed and p.name not in prep.held]
        out = []
        for p in params:
            if p.name in prep.held or p.name in prep.fixed:
                continue
            initial = p.initial
            if p.name in start:
                margin = 0.02 * (p.upper - p.lower)
                initial = float(np.clip(start[p.name], p.lower + margin, p.upper - margin))
            out.append(Parameter(p.name, p.unit, p.lower, p.upper, initial,
                                 p.description + "".join(f"; {n}" for n in notes)))
        return out

    def applicable(self, prep: GZPrep, effect: Effect) -> tuple[bool, str]:
        if effect.id == "gz.free_trim" and prep.trim == "free":
            return False, "the base already trims freely (conditions.trim is 'free')"
        if effect.id == "gz.running_attitude" and prep.speed_mps == 0:
            return False, "the test was at rest (conditions.speed_mps = 0): there is no running sinkage and trim"
        return True, ""

    def doubtful(self, prep: GZPrep, effect_id: str) -> str | None:
        if effect_id == "gz.running_attitude" and prep.speed_mps is None:
            return ("the conditions give no speed: a running sinkage and trim belong to a heel test at speed "
                    "(give conditions.speed_mps; 0 at rest rules it out), and a KG error changes GZ alike")
        return None

    # ------------------------------------------------------------------------------ predict
    def predict(self, prep: GZPrep, effects: tuple[str, ...], values: dict[str, float]) -> np.ndarray:
        return _curve(prep, effects, values)[prep.index]

    def regime_variable(self, prep: GZPrep):
        """Bands of |heel|: 0-10, 10-30, 30-50 and 50+ deg, each holding its upper limit except that
        50 opens the last band (so that the default heels 0, 5, ..., 60 put 3, 4, 3 and 3 samples
        in them; the breakdown skips bands of fewer than 3)."""
        bands = [Band("0-10 deg", 0, 10.5), Band("10-30 deg", 10.5, 30.5), Band("30-50 deg", 30.5, 50),
                 Band("50+ deg", 50, math.inf)]
        return np.abs(prep.measurement.x), bands, "heel |phi| [deg]"

    def extra_metrics(self, prep: GZPrep, yhat: np.ndarray) -> dict:
        """Errors of GZmax, of the heel at GZmax and of the area under the curve 0-30 deg (IS Code
        2008 2.2 criteria quantities) over the positive measured heels."""
        x, y = prep.measurement.x, prep.measurement.y
        pos = x >= 0
        out = {"gz_max_error_m": None, "heel_at_gz_max_error_deg": None, "area_0_30_error_mrad": None}
        if pos.sum() < 2:
            return out
        xs, ym, yp = x[pos], y[pos], np.asarray(yhat, dtype=float)[pos]
        if not np.all(np.isfinite(yp)):
            return out
        out["gz_max_error_m"] = float(yp.max() - ym.max())
        out["heel_at_gz_max_error_deg"] = float(xs[np.argmax(yp)] - xs[np.argmax(ym)])
        order = np.argsort(xs)
        xs, ym, yp = xs[order], ym[order], yp[order]
        if xs[0] <= 0.0 and xs[-1] >= 30.0:
            grid = np.unique(np.concatenate([xs[xs <= 30.0], [30.0]]))
            area = np.trapezoid(np.interp(grid, xs, yp) - np.interp(grid, xs, ym), np.radians(grid))
            out["area_0_30_error_mrad"] = float(area)
        return out
