"""GZ curves as the model evaluates them: families of precomputed curves over an attitude or a
wave height (Catmull-Rom in between), the calm curve and the curve of a set of effects."""

from __future__ import annotations

import itertools
import math
from typing import TYPE_CHECKING

import numpy as np

from ....physics.stability.gz import RunningAttitude, gz_curve
from ....physics.waves import RegularWave
from ...catalog import Parameter, get_effect

if TYPE_CHECKING:
    from .model import GZPrep


#: Grid steps of the tabulated curve families, as fractions of the static draft T: sinkage in
#: steps of GRID_SINK T, trim in steps that move the ends by GRID_TRIM T, wave height in steps
#: of GRID_WAVE T and the crest in CREST_NODES steps per wave length. Catmull-Rom between the
#: nodes reproduces gz_curve to about 1e-3 of GZmax (275 m ship, Wigley, TC-60; checked in
#: tests/physics/test_validation_gz.py), below the noise of a heel test and the model's own
#: station discretisation.
GRID_SINK = 0.1
GRID_TRIM = 0.1
GRID_WAVE = 0.15
CREST_NODES = 16
#: Correlation of an effect's two parameters (fitted alone to the curve) above which one is
#: held: below the diagnosis' limit of 0.98, so that a held effect is not then rejected.
HOLD = 0.95

#: Conditions that hold an effect's parameter at a measured value (the parameter is then not
#: fitted): condition key -> parameter name.
HELD = {"running_sinkage_m": "sinkage_m", "running_trim_deg": "trim_deg", "wave_height_m": "wave_height_m",
        "wave_crest_x_over_L": "crest_x_over_L"}


def _catmull_rom(t: float) -> tuple[float, float, float, float]:
    """Weights of the 4 nodes i-1..i+2 at fraction t of [i, i+1] (interpolating, C1)."""
    t2, t3 = t * t, t * t * t
    return (0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2), 0.5 * (-3 * t3 + 4 * t2 + t), 0.5 * (t3 - t2))


class _Family:
    """GZ curves over one or two parameters, tabulated lazily on a regular grid and read by
    Catmull-Rom cubics (C1, exact at the nodes); a dimension with step ``None`` is evaluated
    exactly (a parameter held by the conditions). Nodes are computed on first use, so a fit
    costs the nodes around its path, however many times the optimiser asks."""

    def __init__(self, compute, origins, steps, periods):
        self.compute, self.origins, self.steps, self.periods = compute, origins, steps, periods
        self.nodes: dict[tuple, np.ndarray] = {}

    def node(self, key: tuple) -> np.ndarray:
        hit = self.nodes.get(key)
        if hit is None:
            values = []
            for k, (kind, v) in enumerate(key):
                values.append(v if kind == "x" else self.origins[k] + v * self.steps[k])
            try:
                hit = np.asarray(self.compute(*values), dtype=float)
            except (ValueError, ArithmeticError):
                hit = None
            if hit is None or hit.ndim != 1:
                hit = np.array([np.nan])
            self.nodes[key] = hit
        return hit

    def __call__(self, *values: float) -> np.ndarray:
        out = self._interpolate(values, cubic=True)
        if not np.all(np.isfinite(out)):  # a node without a balance nearby: linear between the two
            out = self._interpolate(values, cubic=False)
        return out

    def _interpolate(self, values, cubic: bool) -> np.ndarray:
        axes = []
        for k, x in enumerate(values):
            if self.steps[k] is None:
                axes.append([(("x", float(x)), 1.0)])
                continue
            a = (x - self.origins[k]) / self.steps[k]
            if not math.isfinite(a):
                return np.array([np.nan])
            i = math.floor(a)
            n = self.periods[k]
            w = _catmull_rom(a - i) if cubic else (0.0, 1.0 - (a - i), a - i, 0.0)
            axes.append([(("i", (i - 1 + p) % n if n else i - 1 + p), wp) for p, wp in enumerate(w) if wp != 0.0])
        total = 0.0
        for combo in (itertools.product(*axes) if len(axes) > 1 else ((c,) for c in axes[0])):
            w = 1.0
            for _, wk in combo:
                w *= wk
            total = total + w * self.node(tuple(c for c, _ in combo))
        return np.asarray(total, dtype=float)


def _calm(prep: GZPrep, free: bool) -> np.ndarray:
    if free == (prep.trim == "free"):
        return prep.base
    hit = prep.cache.get(("calm", free))
    if hit is None:
        try:
            hit = np.asarray(gz_curve(prep.hull, prep.loading, prep.heels, trim="free" if free else "fixed").gz_m)
        except (ValueError, ArithmeticError):
            hit = np.full(prep.heels.size, np.nan)
        prep.cache[("calm", free)] = hit
    return hit


def _held(prep: GZPrep, name: str) -> float | None:
    v = prep.held.get(name)
    return v if v is not None else prep.fixed.get(name)


def _attitude_family(prep: GZPrep) -> _Family:
    """Running-attitude curves over (sinkage, trim); a parameter the conditions measured is exact,
    one the model holds (:func:`_estimate`) is read from the same grid as before."""
    exact = ("sinkage_m" in prep.held, "trim_deg" in prep.held)
    fam = prep.cache.get(("attitude", exact))
    if fam is None:
        def compute(sinkage, trim_deg):
            return gz_curve(prep.hull, prep.loading, prep.heels, attitude=RunningAttitude(sinkage, trim_deg)).gz_m

        steps = (None if exact[0] else GRID_SINK * prep.draft_m,
                 None if exact[1] else math.degrees(math.atan(GRID_TRIM * prep.draft_m / (0.5 * prep.length_m))))
        fam = prep.cache[("attitude", exact)] = _Family(compute, (0.0, prep.static_trim_deg), steps, (None, None))
    return fam


def _wave_family(prep: GZPrep, free: bool) -> _Family:
    """Wave curves over (height, crest), as :func:`_attitude_family`."""
    exact = ("wave_height_m" in prep.held, "crest_x_over_L" in prep.held)
    fam = prep.cache.get(("wave", free, exact))
    if fam is None:
        period = prep.wave_length_m / prep.length_m

        def compute(height, crest):
            if height < 0:  # a negative height is the wave half a length on
                height, crest = -height, crest + 0.5 * period
            if height == 0:
                return _calm(prep, free)
            return gz_curve(prep.hull, prep.loading, prep.heels, trim="free" if free else "fixed",
                            wave=RegularWave(prep.wave_length_m, height, crest * prep.length_m)).gz_m

        steps = (None if exact[0] else GRID_WAVE * prep.draft_m, None if exact[1] else period / CREST_NODES)
        fam = prep.cache[("wave", free, exact)] = _Family(compute, (0.0, 0.0), steps, (None, CREST_NODES))
    return fam


def _value(prep: GZPrep, v: dict[str, float], name: str) -> float:
    held = _held(prep, name)
    return held if held is not None else v[name]


def _curve(prep: GZPrep, effects: tuple[str, ...], v: dict[str, float]) -> np.ndarray:
    free = prep.trim == "free" or "gz.free_trim" in effects
    attitude = "gz.running_attitude" in effects
    wave = "gz.wave_profile" in effects
    if attitude:
        g = _attitude_family(prep)(_value(prep, v, "sinkage_m"), _value(prep, v, "trim_deg"))
        if wave:
            g = g + _wave_family(prep, free)(_value(prep, v, "wave_height_m"),
                                             _value(prep, v, "crest_x_over_L")) - _calm(prep, free)
    elif wave:
        g = _wave_family(prep, free)(_value(prep, v, "wave_height_m"), _value(prep, v, "crest_x_over_L"))
    else:
        g = _calm(prep, free)
    if "gz.kg_shift" in effects:
        g = g - v["dkg_m"] * prep.sin_phi
    if g.shape != prep.heels.shape:
        return np.full(prep.heels.size, np.nan)
    return g


def physical_parameters(prep: GZPrep, effect_id: str) -> list[Parameter]:
    """The catalog's parameters of ``effect_id`` with bounds made physical for this hull: KG
    within keel..deck, sinkage short of emerging or burying the deck, the wave no steeper than
    1/7 and its crest (a phase, period lambda/L) free half a period beyond [0, 1], so that a
    crest at the ends is an interior value, not a bound."""
    cat = list(get_effect(effect_id).parameters)
    if effect_id == "gz.kg_shift":
        (p,) = cat
        return [Parameter(p.name, p.unit, max(p.lower, -prep.loading.KG_fluid_m), min(p.upper, prep.depth_m),
                          0.0, p.description)]
    if effect_id == "gz.running_attitude":
        ps, pt = cat
        lo, hi = max(ps.lower, -0.95 * prep.draft_m), min(ps.upper, 0.95 * (prep.depth_m - prep.draft_m))
        t0 = float(np.clip(prep.static_trim_deg, pt.lower, pt.upper))
        return [Parameter(ps.name, ps.unit, lo, hi, 0.5 * (lo + hi), ps.description),
                Parameter(pt.name, pt.unit, pt.lower, pt.upper, t0, pt.description)]
    if effect_id == "gz.wave_profile":
        ph, pc = cat
        period = prep.wave_length_m / prep.length_m
        hi = min(ph.upper, prep.wave_length_m / 7.0 * (1 - 1e-9))
        return [Parameter(ph.name, ph.unit, 0.0, hi, 0.5 * hi, ph.description),
                Parameter(pc.name, pc.unit, pc.lower - 0.5 * period, pc.upper + 0.5 * period, 0.5,
                          pc.description + "; a phase (period lambda/L): allowed half a period beyond [0, 1]")]
    return cat
