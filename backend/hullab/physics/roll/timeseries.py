"""Roll time series: the result of a simulation, and what a decay record says about damping.

Decay analysis (Himeno 1981; ITTC 7.5-02-07-04.5): successive roll extremes phi_n (absolute
values, half a cycle apart) give the decrement d = phi_n - phi_{n+1} against the mean
amplitude phi_m = (phi_n + phi_{n+1})/2. For damping B1 p + B2 p|p| about a natural frequency
w, energy balance over half a cycle gives d = a phi_m + b phi_m^2 with

    a = pi B1 / (2 I w)     (= pi zeta_1)       b = (4/3) B2 / I,

where I = I44 + A44, so a fit of (phi_m, d) returns B1 = 2 I w a / pi and B2 = 3 I b / 4.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class RollTimeSeries:
    """Motions against time (SI, angles in degrees). ``heave_m`` is positive up."""

    time_s: np.ndarray
    roll_deg: np.ndarray
    roll_rate_degps: np.ndarray
    pitch_deg: np.ndarray
    heave_m: np.ndarray
    wave_m: np.ndarray
    model: str
    capsized: bool = False
    capsize_time_s: float | None = None
    info: dict = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)

    @property
    def max_roll_deg(self) -> float:
        r = self.roll_deg[np.isfinite(self.roll_deg)]
        return float(np.max(np.abs(r))) if r.size else float("nan")

    def steady_amplitude_deg(self, fraction: float = 0.25) -> float:
        """Largest |roll| over the last ``fraction`` of the record (the saturated amplitude)."""
        n = max(1, int(self.time_s.size * fraction))
        tail = self.roll_deg[-n:]
        tail = tail[np.isfinite(tail)]
        return float(np.max(np.abs(tail))) if tail.size else float("nan")

    def to_dict(self, digits: int = 5) -> dict:
        """JSON-able result; arrays rounded to ``digits`` significant digits (compact storage)."""
        def arr(a):
            a = np.asarray(a, dtype=float)
            return [None if not math.isfinite(v) else float(f"{v:.{digits}g}") for v in a]

        return {
            "model": self.model,
            "time_s": arr(self.time_s), "roll_deg": arr(self.roll_deg), "roll_rate_degps": arr(self.roll_rate_degps),
            "pitch_deg": arr(self.pitch_deg), "heave_m": arr(self.heave_m), "wave_m": arr(self.wave_m),
            "max_roll_deg": self.max_roll_deg, "steady_roll_amplitude_deg": self.steady_amplitude_deg(),
            "capsized": self.capsized, "capsize_time_s": self.capsize_time_s,
            "info": self.info, "warnings": list(self.warnings),
        }


def extremes(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times and values of the local extremes of a sampled signal, refined by a parabola
    through each extreme sample and its neighbours."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.size < 3:
        return np.zeros(0), np.zeros(0)
    d = np.diff(x)
    i = np.nonzero((d[:-1] * d[1:] < 0) | ((d[:-1] != 0) & (d[1:] == 0)))[0] + 1
    y0, y1, y2 = x[i - 1], x[i], x[i + 1]
    den = y0 - 2 * y1 + y2
    off = np.where(den != 0, 0.5 * (y0 - y2) / np.where(den != 0, den, 1), 0.0)
    off = np.clip(off, -0.5, 0.5)
    dt = t[i + 1] - t[i]
    return t[i] + off * dt, y1 - 0.25 * (y0 - y2) * off


def measured_extremes(t: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One extreme per half cycle of a noisy record: the largest |x| between successive zero
    crossings of the signal smoothed over a sixteenth of its period (crossings closer than a
    quarter period are noise chatter and merged), its time and value from a least-squares parabola
    through the raw samples within a sixteenth of a period; half cycles smaller than four noise deviations (or 0.05 deg) are dropped. On a clean signal
    these are the extremes of :func:`extremes`."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.size < 8:
        return extremes(t, x)
    raw_t, raw_x = extremes(t, x)
    big = raw_x[np.abs(raw_x) >= 0.5 * np.max(np.abs(raw_x))] if raw_x.size else raw_x
    times = raw_t[np.abs(raw_x) >= 0.5 * np.max(np.abs(raw_x))] if raw_x.size else raw_t
    signs = np.sign(big)
    flips = np.flatnonzero(np.diff(signs) != 0)
    if flips.size == 0:
        return extremes(t, x)
    period = 2.0 * float(np.median(np.diff(times[np.r_[flips, flips[-1] + 1]])))
    dt = float(np.median(np.diff(t)))
    width = max(1, int(round(period / 16.0 / dt)))
    if width > 1:
        kernel = np.ones(width) / width
        smooth = np.convolve(np.pad(x, (width // 2, width - 1 - width // 2), mode="edge"), kernel, mode="valid")
    else:
        smooth = x
    noise = float(np.std(x - smooth)) if width > 1 else 0.0
    floor = max(0.05, 4.0 * noise)
    crossings = np.flatnonzero(np.diff(np.sign(smooth)) != 0) + 1
    kept: list[int] = []
    for c in crossings:
        if kept and t[c] - t[kept[-1]] < 0.25 * period:
            kept.pop()  # chatter: this crossing and the previous one cancel
            continue
        kept.append(int(c))
    pt, pv = [], []
    for a, b in zip(kept[:-1], kept[1:]):
        i = a + int(np.argmax(np.abs(smooth[a:b])))
        if abs(smooth[i]) < floor:
            continue
        # The value from a least-squares parabola through the raw samples around the extreme:
        # smoothing would flatten the peak, a local fit only averages the noise.
        lo, hi = max(a, i - width), min(b, i + width + 1)
        if hi - lo >= 3:
            tc = t[lo:hi] - t[i]
            c2, c1, c0 = np.polyfit(tc, x[lo:hi], 2)
            at = -c1 / (2 * c2) if c2 != 0 else 0.0
            at = float(np.clip(at, tc[0], tc[-1]))
            pt.append(t[i] + at)
            pv.append(c0 + c1 * at + c2 * at * at)
        else:
            pt.append(t[i])
            pv.append(x[i])
    return np.array(pt), np.array(pv)


@dataclass
class DecayAnalysis:
    """What a roll-decay record says: period, decrements and fitted damping coefficients."""

    peak_time_s: np.ndarray
    peak_deg: np.ndarray
    period_s: float
    mean_amplitude_deg: np.ndarray
    decrement_deg: np.ndarray
    zeta: np.ndarray  # equivalent linear damping ratio per half cycle
    a: float  # d = a phi_m + b phi_m^2 (phi in rad)
    b: float
    B1: float | None
    B2: float | None
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        def arr(v):
            return [float(f"{x:.6g}") for x in np.asarray(v, dtype=float)]

        return {"peak_time_s": arr(self.peak_time_s), "peak_deg": arr(self.peak_deg), "period_s": self.period_s,
                "mean_amplitude_deg": arr(self.mean_amplitude_deg), "decrement_deg": arr(self.decrement_deg),
                "zeta": arr(self.zeta), "decay_a": self.a, "decay_b_per_rad": self.b,
                "fit": {k: arr(v) for k, v in self.fit_curve().items()},
                "B1_Nms_per_rad": self.B1, "B2_Nms2_per_rad2": self.B2, "warnings": list(self.warnings)}

    def fit_curve(self, n: int = 61) -> dict[str, np.ndarray]:
        """The fitted law d = a phi_m + b phi_m^2 on ``n`` mean amplitudes from 0 to 1.05 x the
        largest measured one, with the damping ratio of each half cycle it implies (the two
        extremes phi_m +- d/2, delta = ln of their ratio, zeta = delta / sqrt(pi^2 + delta^2);
        NaN where the decrement reaches the amplitude). Empty without a fit."""
        if not (self.mean_amplitude_deg.size and math.isfinite(self.a) and math.isfinite(self.b)):
            return {"mean_amplitude_deg": np.zeros(0), "decrement_deg": np.zeros(0), "zeta": np.zeros(0)}
        phi = np.linspace(0.0, 1.05 * float(np.max(self.mean_amplitude_deg)), n)
        pm = np.radians(phi)
        dec = np.degrees(self.a * pm + self.b * pm**2)
        hi, lo = phi + dec / 2, phi - dec / 2
        with np.errstate(divide="ignore", invalid="ignore"):
            delta = np.where((hi > 0) & (lo > 0), np.log(hi / lo), np.nan)
        return {"mean_amplitude_deg": phi, "decrement_deg": dec, "zeta": delta / np.sqrt(np.pi**2 + delta**2)}


def decay_analysis(t, roll_deg, inertia_kgm2: float | None = None, min_peak_deg: float = 0.05,
                   noisy: bool = False) -> DecayAnalysis:
    """Analyse a free-decay record (module docstring). ``inertia_kgm2`` = I44 + A44 turns the
    fitted (a, b) into B1 [N m s/rad] and B2 [N m s^2/rad^2]; without it they stay None.
    ``noisy`` (a measured record) takes one extreme per half cycle (:func:`measured_extremes`)."""
    tp, xp = measured_extremes(t, roll_deg) if noisy else extremes(t, roll_deg)
    keep = np.abs(xp) >= min_peak_deg
    tp, xp = tp[keep], xp[keep]
    # Alternate in sign: drop ripples (two extremes of one sign in a row keep the larger).
    pt, pv = [], []
    for ti, vi in zip(tp, xp):
        if pv and np.sign(vi) == np.sign(pv[-1]):
            if abs(vi) > abs(pv[-1]):
                pt[-1], pv[-1] = ti, vi
            continue
        pt.append(ti)
        pv.append(vi)
    pt, pv = np.array(pt), np.array(pv)
    warnings: list[str] = []
    if pv.size < 3:
        warnings.append("fewer than three roll extremes: no period or decrement can be measured")
        nan = float("nan")
        return DecayAnalysis(pt, pv, nan, np.zeros(0), np.zeros(0), np.zeros(0), nan, nan, None, None, warnings)
    period = float(2.0 * np.median(np.diff(pt)))
    amp = np.abs(pv)
    phi_m = 0.5 * (amp[:-1] + amp[1:])
    dec = amp[:-1] - amp[1:]
    ratio = amp[:-1] / amp[1:]
    delta_half = np.log(np.where(ratio > 0, ratio, np.nan))
    zeta = delta_half / np.sqrt(np.pi**2 + delta_half**2)
    pm = np.radians(phi_m)
    dr = np.radians(dec)
    if pm.size >= 2:
        a, b = np.linalg.lstsq(np.stack([pm, pm**2], axis=1), dr, rcond=None)[0]
    else:
        a, b = float(dr[0] / pm[0]), 0.0
    B1 = B2 = None
    if inertia_kgm2 is not None:
        w = 2 * math.pi / period
        B1 = float(2 * inertia_kgm2 * w * a / math.pi)
        B2 = float(0.75 * inertia_kgm2 * b)
    return DecayAnalysis(pt, pv, period, phi_m, dec, zeta, float(a), float(b), B1, B2, warnings)
