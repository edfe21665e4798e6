"""The classical measures of a manoeuvre record, measured beside model, from the headings alone
(as ITTC 7.5-04-02-01 and IMO MSC.137(76) report them): a turning circle's times to 90, 180 and
360 deg of heading change and its steady yaw rate (over the record's last third); a zig-zag's
overshoot angles (each heading extreme beyond the switching heading) and the times of the extremes.
A zig-zag's extremes are read one per swing between crossings of half the switching heading, so
that noise near zero heading is not taken for a swing."""

from __future__ import annotations

import math

import numpy as np

from hullab.physics.manoeuvring.metrics import crossing_time


def _f(v) -> float | None:
    return float(f"{v:.6g}") if v is not None and math.isfinite(v) else None


def turning_side(t: np.ndarray, psi: np.ndarray) -> dict:
    ok = np.isfinite(psi)
    t, psi = t[ok], psi[ok]
    change = psi - psi[0]
    sign = 1.0 if change[-1] >= 0 else -1.0
    c = sign * change
    tail = t >= t[-1] * 2 / 3
    rate = float(np.polyfit(t[tail], psi[tail], 1)[0]) if tail.sum() >= 3 else math.nan
    return {"direction": "starboard" if sign > 0 else "port", "heading_change_deg": _f(float(c[-1])),
            **{f"time_to_{k}_deg_s": _f(crossing_time(t, c, k)) for k in (90, 180, 360)},
            "steady_yaw_rate_degps": _f(rate)}


def zigzag_side(t: np.ndarray, psi: np.ndarray, switch_deg: float) -> dict:
    ok = np.isfinite(psi)
    t, psi = t[ok], psi[ok]
    half = 0.5 * switch_deg
    side, start, extremes = 0, None, []
    for i, v in enumerate(psi):
        now = 1 if v >= half else (-1 if v <= -half else side)
        if now != side:
            if side != 0 and start is not None:
                seg = slice(start, i)
                j = start + int(np.argmax(side * psi[seg]))
                extremes.append((float(t[j]), float(psi[j])))
            side, start = now, i
    return {"overshoots_deg": [_f(abs(p) - switch_deg) for _, p in extremes],
            "extreme_times_s": [_f(tt) for tt, _ in extremes], "switch_deg": switch_deg}


def manoeuvre_table(t: np.ndarray, measured: np.ndarray, model: np.ndarray, kind: str, switch_deg: float) -> dict:
    """{kind, type, measured, model} of a turning circle or a zig-zag."""
    if kind == "zigzag":
        return {"kind": "manoeuvre", "type": "zigzag", "measured": zigzag_side(t, measured, switch_deg),
                "model": zigzag_side(t, model, switch_deg)}
    return {"kind": "manoeuvre", "type": "turning", "measured": turning_side(t, measured),
            "model": turning_side(t, model)}
