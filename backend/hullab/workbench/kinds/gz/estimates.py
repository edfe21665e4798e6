"""Starting values for the fit: a climb along a family of curves, and estimates of the running
attitude and the wave from the measured curve."""

from __future__ import annotations

import itertools
import math
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import least_squares

from .families import CREST_NODES, GRID_WAVE, HOLD, _attitude_family, _wave_family, physical_parameters

if TYPE_CHECKING:
    from .families import _Family
    from .model import GZPrep


def _cos(a: np.ndarray, b: np.ndarray) -> float:
    na, nb = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    return float(a @ b) / (na * nb) if na > 0 and nb > 0 else 0.0


def _pinv_corr(jac: np.ndarray) -> float:
    """Correlation of two estimates as the fit reports it (pseudo-inverse of J^T J, so that a
    parameter with next to no effect there counts as fully correlated, as in the diagnosis)."""
    cov = np.linalg.pinv(jac.T @ jac)
    sd = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    return float(cov[0, 1] / (sd[0] * sd[1])) if sd[0] > 0 and sd[1] > 0 else 0.0


def _climb(prep: GZPrep, fam: _Family, held: dict[int, float], bounds: dict[int, tuple[float, float]],
           starts: list[tuple[int, ...]]) -> tuple[dict[int, float], float]:
    """Fit ``fam`` to the measured curve on its node lattice: from the best of ``starts`` (lattice
    indices of the free dimensions), move to the best neighbour until none is better, then refine
    by a quadratic through the 3^n neighbourhood. Each node is one gz_curve, shared with the fits
    that follow. Returns the values of the free dimensions and the correlation of the two
    estimates there (the larger of that alone and that with a KG error, sin phi, fitted too;
    0 with one dimension)."""
    y = np.bincount(prep.index, weights=prep.measurement.y) / np.bincount(prep.index)  # mean per heel
    free = [k for k in range(len(fam.steps)) if k not in held]

    def value(k, i):
        return fam.origins[k] + i * fam.steps[k]

    def inside(idx):
        return all(bounds[k][0] <= value(k, i) <= bounds[k][1] for k, i in zip(free, idx))

    def curve(idx):
        key, it = [], iter(idx)
        for k in range(len(fam.steps)):
            if k in held:
                key.append(("x", float(held[k])))
            else:
                i = next(it)
                key.append(("i", i % fam.periods[k] if fam.periods[k] else i))
        g = fam.node(tuple(key))
        return g if g.shape == y.shape and np.all(np.isfinite(g)) else None

    def rss(idx):
        g = curve(idx) if inside(idx) else None
        return math.inf if g is None else float(np.sum((g - y) ** 2))

    moves = list(itertools.product((-1, 0, 1), repeat=len(free)))
    best = min(starts, key=rss)
    cost = rss(best)
    for _ in range(12):
        cand = min((tuple(b + m for b, m in zip(best, mv)) for mv in moves), key=rss)
        if rss(cand) >= cost:
            break
        best, cost = cand, rss(cand)
    out = {k: value(k, i) for k, i in zip(free, best)}
    if not math.isfinite(cost):
        return out, 0.0
    pts = [(mv, rss(tuple(b + m for b, m in zip(best, mv)))) for mv in moves]
    pts = [(mv, c) for mv, c in pts if math.isfinite(c)]
    if len(free) == 1 and len(pts) == 3:
        (_, cm), (_, c0), (_, cp) = sorted(pts)
        curv = cm - 2 * c0 + cp
        if curv > 0:
            out[free[0]] += float(np.clip(0.5 * (cm - cp) / curv, -0.5, 0.5)) * fam.steps[free[0]]
    elif len(free) == 2 and len(pts) >= 6:
        u = np.array([mv for mv, _ in pts], dtype=float)
        a = np.column_stack([np.ones(len(u)), u[:, 0], u[:, 1], u[:, 0] ** 2, u[:, 0] * u[:, 1], u[:, 1] ** 2])
        c, *_ = np.linalg.lstsq(a, np.array([c for _, c in pts]), rcond=None)
        hess = np.array([[2 * c[3], c[4]], [c[4], 2 * c[5]]])
        if np.all(np.linalg.eigvalsh(hess) > 0):
            step = np.clip(np.linalg.solve(hess, -c[1:3]), -0.5, 0.5)
            for k, d in zip(free, step):
                out[k] += float(d) * fam.steps[k]
    corr = 0.0
    if len(free) == 2:  # polish on the interpolated family (a crest can be sharply set at large heights)
        lo = np.array([bounds[k][0] for k in free])
        width = np.array([bounds[k][1] - bounds[k][0] for k in free])

        def resid(z):
            vals = dict(held)
            vals.update({k: lo[j] + width[j] * z[j] for j, k in enumerate(free)})
            g = fam(*(vals[k] for k in range(len(fam.steps))))
            return g - y if g.shape == y.shape and np.all(np.isfinite(g)) else np.full(y.size, 10.0 * (np.ptp(y) or 1))

        z0 = np.clip([(out[k] - lo[j]) / width[j] for j, k in enumerate(free)], 1e-4, 1 - 1e-4)
        sol = least_squares(resid, z0, bounds=(0.0, 1.0), method="trf", diff_step=1e-6, xtol=1e-6, ftol=1e-6,
                            max_nfev=30)
        if float(np.sum(sol.fun**2)) <= cost:
            out = {k: float(lo[j] + width[j] * sol.x[j]) for j, k in enumerate(free)}
        jac = sol.jac
        sp = prep.sin_phi / np.linalg.norm(prep.sin_phi)
        proj = jac - np.outer(sp, sp @ jac)
        corr = max((c for j in (jac, proj) for c in (-_cos(j[:, 0], j[:, 1]), _pinv_corr(j))), key=abs)
    return out, corr


def _start(prep: GZPrep, which: str) -> tuple[float, float]:
    """The start of ``which`` ("attitude" or "wave"), estimated once per study (:func:`_estimate`)."""
    if which not in prep.starts:
        prep.starts[which] = _estimate(prep, which)
    return prep.starts[which]


def _estimate(prep: GZPrep, which: str) -> tuple[float, float]:
    """Start values for the running attitude and the wave from the data, and which of their
    parameters this GZ curve cannot separate (then held, with a warning).

    Each family is fitted alone to the measured curve on its node lattice (:func:`_climb`), from
    the best of a few nodes: for the attitude a scan of trims at the static draft, for the wave
    eight crest positions at a height of 0.3 T and the first-order phase estimate (responses to
    a cos and a sin wave along x, least squares with a sin phi column for a KG error). When the
    two parameters are more than ``HOLD`` correlated there, one GZ curve fixes only a combination
    of them (trim and sinkage, or crest and height, change GZ alike, as on a fore-aft symmetric
    hull): the trim, or the crest, is held at its best-fit value and the other fitted.
    """
    y = np.bincount(prep.index, weights=prep.measurement.y) / np.bincount(prep.index)  # mean per heel
    sin_phi = prep.sin_phi

    def bounds(effect_id):
        return {p.name: (p.lower, p.upper) for p in physical_parameters(prep, effect_id)}

    if which == "attitude":
        return _estimate_attitude(prep, bounds("gz.running_attitude"))
    return _estimate_wave(prep, y, sin_phi, bounds("gz.wave_profile"))


def _estimate_attitude(prep: GZPrep, b: dict) -> tuple[float, float]:
    fam = _attitude_family(prep)
    names = ("sinkage_m", "trim_deg")
    held = {k: prep.held[n] for k, n in enumerate(names) if n in prep.held}
    attitude = {"sinkage_m": prep.held.get("sinkage_m", 0.0), "trim_deg": prep.held.get("trim_deg",
                                                                                    prep.static_trim_deg + 0.1)}
    if len(held) < 2:
        if 1 in held:
            starts = [(0,)]
        elif 0 in held:
            starts = [(k,) for k in (-6, -4, -2, 0, 2, 4, 6)]
        else:
            starts = [(0, k) for k in (-6, -4, -2, 0, 2, 4, 6)]
        fit, corr = _climb(prep, fam, held, {k: b[n] for k, n in enumerate(names)}, starts)
        attitude.update({names[k]: v for k, v in fit.items()})
        if abs(corr) > HOLD:
            prep.fixed["trim_deg"] = attitude["trim_deg"]
            prep.warnings.append(
                f"gz.running_attitude: sinkage and trim change this GZ curve alike ({100 * abs(corr):.1f} % "
                f"correlated), so it cannot separate them: the trim is held at its best fit "
                f"{attitude['trim_deg']:.3g} deg and the sinkage fitted; give the measured trim "
                "(conditions.running_trim_deg) to fit the sinkage at it")
        elif abs(attitude["trim_deg"] - prep.static_trim_deg) < 0.05:
            attitude["trim_deg"] += 0.1  # off a symmetry point (zero gradient in the trim)
    return attitude["sinkage_m"], attitude["trim_deg"]


def _estimate_wave(prep: GZPrep, y: np.ndarray, sin_phi: np.ndarray, b: dict) -> tuple[float, float]:
    free = prep.trim == "free"
    fam = _wave_family(prep, free)
    names = ("wave_height_m", "crest_x_over_L")
    held = {k: prep.held[n] for k, n in enumerate(names) if n in prep.held}
    period = prep.wave_length_m / prep.length_m
    wave = {"wave_height_m": prep.held.get("wave_height_m", 0.3 * prep.draft_m),
            "crest_x_over_L": prep.held.get("crest_x_over_L", 0.55 * period)}
    if len(held) < 2:
        n = CREST_NODES
        if 1 in held:
            starts = [(2,)]
        elif 0 in held:
            starts = [(k,) for k in range(0, n, 2)]
        else:
            starts = [(2, k) for k in range(0, n, 2)]
            probes = [fam.node((("i", 2), ("i", k * n // 4))) for k in range(4)]
            if all(p.shape == y.shape and np.all(np.isfinite(p)) for p in probes):
                hp = 2 * fam.steps[0]  # first-order estimate, snapped to a node
                cols = [(probes[0] - probes[2]) / hp, (probes[1] - probes[3]) / hp, sin_phi]
                coef, *_ = np.linalg.lstsq(np.column_stack(cols), y - prep.base, rcond=None)
                height = 2.0 * math.hypot(coef[0], coef[1])
                phase = (math.atan2(coef[1], coef[0]) % (2 * math.pi)) / (2 * math.pi)
                starts.insert(0, (max(1, round(height / fam.steps[0])), round(phase * n) % n))
        fit, corr = _climb(prep, fam, held, {k: b[n_] for k, n_ in enumerate(names)}, starts)
        wave.update({names[k]: v for k, v in fit.items()})
        if "crest_x_over_L" not in prep.held:
            wave["crest_x_over_L"] -= period * round((wave["crest_x_over_L"] - 0.5) / period)  # nearest mid-range
        low = wave["wave_height_m"] < 1.5 * GRID_WAVE * prep.draft_m
        if len(held) == 0 and (abs(corr) > HOLD or low):
            prep.fixed["crest_x_over_L"] = wave["crest_x_over_L"]
            why = (f"the best-fit wave is too low ({wave['wave_height_m']:.3g} m) for this GZ curve to fix its crest"
                   if low else f"crest position and wave height change this GZ curve alike ({100 * abs(corr):.1f} % "
                               "correlated), so it cannot separate them")
            prep.warnings.append(
                f"gz.wave_profile: {why}: the crest is held at its best fit {wave['crest_x_over_L']:.3g} L and the "
                "height fitted; give the measured crest (conditions.wave_crest_x_over_L) to fit the height at it")
    return wave["wave_height_m"], wave["crest_x_over_L"]
