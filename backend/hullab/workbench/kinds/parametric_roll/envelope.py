"""The roll envelope as the model compares it: the envelope operator (band-pass about w0, the
analytic signal, the compressed amplitude), the record's noise near w0, the Rice mean of a noisy
envelope, and the envelope statistics reported beside the fit."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from scipy.fft import next_fast_len
from scipy.special import i0e, i1e

if TYPE_CHECKING:
    from .model import ParametricRollPrep


#: Low-pass of the demodulated roll: flat below LOWPASS[0] w0, cos^2 to zero at LOWPASS[1] w0.
LOWPASS = (0.4, 0.9)
#: E_ref of the log-compressed envelope, as a fraction of the largest measured envelope.
COMPRESSION = 0.1
#: A record's tail whose roll amplitude stays below TRIM x the band noise is not fitted.
TRIM = 3.0


def _ramp(x: np.ndarray, a: float, b: float) -> np.ndarray:
    """0 below a, 1 above b, cos^2 in between."""
    u = np.clip((x - a) / (b - a), 0.0, 1.0)
    return np.sin(0.5 * np.pi * u) ** 2


class _EnvelopeOperator:
    """Mean heel M and band amplitude A of a uniformly sampled roll series.

    M is the mean of the roll weighted by a Hann window over the record (the plain mean of an
    oscillation whose envelope grows and decays is not zero and depends on its phase; the
    window's leakage at the roll frequency is negligible). A = 2 |LP[y e^(-i w0 t)]|: complex
    demodulation at w0 and a low-pass passing |w| < 0.4 w0, cos^2 to zero at 0.9 w0 (the
    analytic roll band-passed over about 0.1-1.9 w0; short impulse response, about two roll
    periods). At both ends the roll about M is continued for three periods by a damped-sinusoid
    (AR(2)) least-squares extrapolation of its last two periods, tapered to zero over the
    last two: the continuation keeps the phase, so the envelope near the ends does not depend on
    the phase at which the record happens to start or stop.
    """

    def __init__(self, n: int, dt: float, w0: float):
        self.n = n
        per = max(4, int(round(2 * math.pi / w0 / dt)))
        self.fit_len = min(n, 2 * per)
        self.pad = 3 * per
        self.taper = np.concatenate([np.ones(per), np.cos(0.5 * np.pi * np.arange(1, 2 * per + 1) / (2 * per)) ** 2])
        self.nfft = next_fast_len(n + 4 * self.pad)  # zeros beyond the continuations: no wrap-around
        t = dt * (np.arange(self.nfft) - self.pad)
        self.phasor = np.exp(-1j * w0 * t)
        w = 2 * math.pi * np.abs(np.fft.fftfreq(self.nfft, dt))
        self.lowpass = 1.0 - _ramp(w, LOWPASS[0] * w0, LOWPASS[1] * w0)
        window = np.hanning(n + 2)[1:-1]
        self.window = window / window.sum()
        # E|A_noise(t)|^2 / sigma^2 for white noise, per sample: the squared row norms of the
        # operator without the (data-dependent) end continuation.
        eye = np.zeros((self.nfft, n))
        eye[self.pad:self.pad + n] = np.eye(n)
        self.noise_gain = np.sum(np.abs(self._filter(eye)) ** 2, axis=0)

    def _filter(self, yp: np.ndarray) -> np.ndarray:
        """2 LP[yp e^(-i w0 t)] on the padded grid, cropped to the record (columns: series)."""
        ph = self.phasor if yp.ndim == 1 else self.phasor[:, None]
        lp = self.lowpass if yp.ndim == 1 else self.lowpass[:, None]
        out = 2.0 * np.fft.ifft(np.fft.fft(yp * ph, axis=0) * lp, axis=0)
        return out[self.pad:self.pad + self.n]

    def _extend(self, x: np.ndarray) -> np.ndarray:
        """Continuation of x beyond its end: x_k = a1 x_(k-1) + a2 x_(k-2) + c fitted to its last
        samples (a damped or growing sinusoid about a level), tapered."""
        seg = x[-self.fit_len:]
        if seg.size < 6 or not np.any(seg != seg[0]):
            return np.full(self.pad, float(x[-1])) * self.taper
        a = np.stack([seg[1:-1], seg[:-2], np.ones(seg.size - 2)], axis=1)
        coef, *_ = np.linalg.lstsq(a, seg[2:], rcond=None)
        a1, a2, c = (float(v) for v in coef)
        r = float(np.max(np.abs(np.roots([1.0, -a1, -a2]))))
        if r > 1.1 or r < 0.5:  # keep the continuation's growth or decay per sample moderate
            f = min(max(r, 0.5), 1.1) / r
            a1, a2 = a1 * f, a2 * f * f
        out = np.empty(self.pad)
        p1, p2 = float(x[-1]), float(x[-2])
        for k in range(self.pad):
            v = a1 * p1 + a2 * p2 + c
            out[k] = v
            p1, p2 = v, p1
        return out * self.taper

    def parts(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        mean = float(self.window @ y)
        x = y - mean
        yp = np.zeros(self.nfft)
        yp[self.pad:self.pad + self.n] = x
        yp[self.pad + self.n:self.pad + self.n + self.pad] = self._extend(x)
        yp[:self.pad] = self._extend(x[::-1])[::-1]
        return np.full(self.n, mean), np.abs(self._filter(yp))


def _demodulate(t: np.ndarray, wave: np.ndarray, omega_e: float) -> tuple[np.ndarray, np.ndarray]:
    """Local amplitude R(t) and phase delta(t) of wave = R cos(w_e t - delta), by complex
    demodulation and a smooth low-pass below |w_e|/2 (reflected ends)."""
    dt = float(np.median(np.diff(t)))
    z = wave * np.exp(-1j * omega_e * t)
    n = z.size
    pad = min(n - 1, max(4, int(round(2 * 2 * math.pi / abs(omega_e) / dt))))
    zp = np.concatenate([z[pad:0:-1], z, z[-2:-pad - 2:-1]])
    nfft = next_fast_len(zp.size)
    w = 2 * math.pi * np.abs(np.fft.fftfreq(nfft, dt))
    lp = 1.0 - _ramp(w, 0.3 * abs(omega_e), 0.6 * abs(omega_e))
    zf = np.fft.ifft(np.fft.fft(zp, nfft) * lp)[pad:pad + n]
    return 2 * np.abs(zf), -np.angle(zf)


def _informative_length(y: np.ndarray, dt: float, w0: float, noise: float) -> int:
    """Samples up to one roll period after the roll amplitude last exceeds TRIM x the band noise
    (at least SAMPLES_PER_PERIOD x 6 samples: three periods at the thinned rate)."""
    if noise <= 0 or y.size < 12:
        return y.size
    env = _EnvelopeOperator(y.size, dt, w0)
    amp = env.parts(y)[1]
    above = np.flatnonzero(amp > TRIM * noise * np.sqrt(env.noise_gain))
    if above.size == 0:
        return y.size
    per = int(round(2 * math.pi / w0 / dt))
    return int(min(y.size, max(above[-1] + 1 + per, 3 * per, 12)))


#: Largest low-frequency noise excess credited to the mean heel (:func:`_low_frequency_excess`).
LOW_EXCESS_CAP = 1.0e4


def _low_frequency_excess(t: np.ndarray, y: np.ndarray, w0: float) -> float:
    """How much more noise power the record holds near zero frequency (0 < w < 0.15 w0, where the
    roll has none) than above 4 w0: 1 for white noise, more for coloured; the mean heel's standard
    error grows with its square root. 1 when the record is too short to tell. Capped at
    ``LOW_EXCESS_CAP``: AR(1) noise at 0.99 per 0.5 s sample holds ~10^3 times more power there
    (a cap of 100 let its wandering mean read as a list in 3 of 12 controls; none at 10^4)."""
    n = y.size
    dt = float(np.median(np.diff(t)))
    spec = np.abs(np.fft.rfft((y - y.mean()) * np.hanning(n))) ** 2
    w = 2 * math.pi * np.fft.rfftfreq(n, dt)
    low, high = (w > 0) & (w < 0.15 * w0), w > 4 * w0
    if low.sum() < 3 or high.sum() < 16:
        return 1.0
    return float(np.clip(np.mean(spec[low]) / (np.median(spec[high]) / math.log(2)), 1.0, LOW_EXCESS_CAP))


def _noise_std(t: np.ndarray, y: np.ndarray, w0: float) -> float:
    """White-noise standard deviation [deg] from the median Hann periodogram above 4 w0 (0 if the
    sampling does not reach that band)."""
    n = y.size
    dt = float(np.median(np.diff(t)))
    win = np.hanning(n)
    spec = np.abs(np.fft.rfft((y - y.mean()) * win)) ** 2
    w = 2 * math.pi * np.fft.rfftfreq(n, dt)
    sel = w > 4 * w0
    if sel.sum() < 16:
        return 0.0
    return float(math.sqrt(np.median(spec[sel]) / (math.log(2) * np.sum(win**2))))


def _band_noise_std(t: np.ndarray, y: np.ndarray, w0: float, white_std: float) -> float:
    """The white-noise standard deviation [deg] that has the record's noise power at the roll
    frequency w0: coloured (AR(1)) noise holds more there than above 4 w0, where it is measured.
    White noise (rho ~ 0) gives ``white_std`` back. Without this, the noise floor of a decayed
    record's envelope in AR(1) noise at 0.9 exceeds the model's and reads as a missing effect."""
    return white_std * math.sqrt(_ar1_excess(t, y, w0, white_std, (w0,))[0])


def _ar1_excess(t: np.ndarray, y: np.ndarray, w0: float, white_std: float, w: tuple[float, ...]) -> tuple[float, ...]:
    """The noise power at each frequency of ``w`` over the level above 4 w0 where ``white_std``
    is measured, by the AR(1) spectral shape 1 / (1 - 2 rho cos(w dt) + rho^2) fitted (rho on a
    grid, least squares in log) to the median Hann periodogram in bins above 4 w0 (one fit for
    all of them); 1 when the record does not reach that band well enough to tell."""
    ones = tuple(1.0 for _ in w)
    if not white_std > 0:
        return ones
    n = y.size
    dt = float(np.median(np.diff(t)))
    spec = np.abs(np.fft.rfft((y - y.mean()) * np.hanning(n))) ** 2
    ws = 2 * math.pi * np.fft.rfftfreq(n, dt)
    high = ws > 4 * w0
    if high.sum() < 64:
        return ones
    edges = np.geomspace(4 * w0, ws[-1] * (1 + 1e-9), 9)
    centres, levels = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (ws >= lo) & (ws < hi)
        if sel.sum() >= 8:
            centres.append(float(np.sqrt(lo * hi)))
            levels.append(float(np.log(np.median(spec[sel]))))
    if len(centres) < 4:
        return ones
    wc, lv = np.array(centres), np.array(levels)

    def shape(rho: float, ww):
        return -np.log(1 - 2 * rho * np.cos(ww * dt) + rho**2)

    rhos = np.linspace(0.0, 0.995, 200)
    cost = [float(np.var(lv - shape(r, wc))) for r in rhos]
    rho = float(rhos[int(np.argmin(cost))])
    # level of the band median the white estimate used, relative to the spectrum at w
    band = float(np.median(np.exp(shape(rho, ws[high]))))
    return tuple(float(v) / band for v in np.exp(shape(rho, np.asarray(w, dtype=float))))


def _mean_weight(env: _EnvelopeOperator, amp: np.ndarray, ref: float, noise_std: float, w_raw: np.ndarray,
                 low_excess: float) -> float:
    """g <= 1 such that the mean heel's mismatch dM, which every compared sample carries, weighs in
    the residual as one measurement of its own noise: n (g dM)^2 = (dM / sigma_M)^2 s_env^2, with
    sigma_M the noise's standard error of the Hann mean (white, times the square root of the
    record's low-frequency excess: coloured noise moves a mean more) and s_env the compressed
    envelope's noise per sample (the band noise through the envelope operator and the
    compression's slope). Without it a mean offset of two standard errors in AR(1) noise read as
    ~20 of BIC evidence for a list. 1 on noise-free data."""
    if not noise_std > 0:
        return 1.0
    sigma_mean = noise_std * math.sqrt(low_excess * float(np.sum(w_raw**2))) / float(np.sum(w_raw))
    slope = 1.0 / np.sqrt(1.0 + (amp / ref) ** 2)  # d/dA of ref asinh(A/ref)
    s_env = float(np.sqrt(np.mean(env.noise_gain * noise_std**2 * slope**2)))
    return min(1.0, s_env / (sigma_mean * math.sqrt(amp.size))) if sigma_mean > 0 else 1.0


def _compress(prep: ParametricRollPrep, amp: np.ndarray) -> np.ndarray:
    """T(A) = E_ref asinh(A/E_ref): degrees below E_ref, logarithmic above (module docstring)."""
    return prep.envelope_ref_deg * np.arcsinh(amp / prep.envelope_ref_deg)


def _rice_mean(nu: np.ndarray, sigma_b) -> np.ndarray:
    """Mean modulus of nu + n, n circular complex Gaussian noise with E|n|^2 = sigma_b^2 (Rice;
    ``sigma_b`` a number or an array like ``nu``)."""
    sigma_b = np.asarray(sigma_b, dtype=float)
    if not np.any(sigma_b > 0):
        return nu
    q = (nu / np.maximum(sigma_b, 1e-300)) ** 2
    return sigma_b * math.sqrt(math.pi) / 2 * ((1 + q) * i0e(q / 2) + q * i1e(q / 2))


def _noise_floor(prep: ParametricRollPrep, amp: np.ndarray) -> np.ndarray:
    """The band noise s_n(t) [deg] of the record: the spectral estimate through the envelope
    operator, times a factor c in [0.5, 1.5] that makes the model's noise floor match the record
    where the model's roll is at the noise level (profiled: a nuisance of every configuration
    alike, not an effect). c minimises sum w (R(A, c s) - A_obs)^2 + lam (c - 1)^2 with weights
    w = exp(-(A / 2 s)^2) (the noise-level samples) and lam worth five such samples, by four
    Gauss-Newton steps from 1: a smooth function of the model's amplitude, so that the fit's
    finite-difference Jacobian stays clean."""
    est = np.sqrt(prep.env.noise_gain) * prep.noise_std_deg
    if prep.noise_std_deg <= 0:
        return est
    w = np.exp(-((amp / (2.0 * est)) ** 2))
    lam = 5.0 * (math.pi / 4) * float(np.median(est)) ** 2
    obs = prep.observed_amplitude
    c, dc = 1.0, 1e-4
    for _ in range(4):
        f = _rice_mean(amp, c * est) - obs
        j = (_rice_mean(amp, (c + dc) * est) - obs - f) / dc
        c = min(max(c - (float(w @ (j * f)) + lam * (c - 1.0)) / (float(w @ (j * j)) + lam), 0.5), 1.5)
    return c * est


def _model_parts(prep: ParametricRollPrep, yhat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(mean heel M, amplitude through the record's noise R(A, s_n)) of the model's roll; NaN
    from the first non-finite sample on (capsize or blow-up)."""
    y = np.asarray(yhat, dtype=float)
    bad = ~np.isfinite(y)
    if bad.any():
        first = int(np.argmax(bad))
        y = y.copy()
        y[first:] = y[first - 1] if first > 0 else 0.0
    mean, amp = prep.env.parts(y)
    amp = _rice_mean(amp, _noise_floor(prep, amp))
    if bad.any():
        amp[first:] = np.nan
    return mean, amp


def _model_envelope(prep: ParametricRollPrep, yhat: np.ndarray) -> np.ndarray:
    """Upper envelope M + R(A, s_n) of the model's roll [deg]."""
    mean, amp = _model_parts(prep, yhat)
    return mean + amp


def _alternate(mean: np.ndarray, amp: np.ndarray) -> np.ndarray:
    """Upper envelope M + A on even samples, lower M - A on odd ones."""
    sign = np.where(np.arange(amp.size) % 2 == 0, 1.0, -1.0)
    return mean + sign * amp


def envelope_statistics(prep: ParametricRollPrep, yhat: np.ndarray) -> dict:
    """Phase-free statistics of the roll, measured vs model: largest and mean upper envelope
    [deg], and the growth rate (slope of ln E between 20 % and 80 % of its first rise to the
    maximum); ``envelope_ref_deg`` is E_ref of the compared series (E = E_ref sinh(C/E_ref) for
    plotting it in degrees)."""
    t = prep.measurement.x
    obs = prep.observed_envelope
    mod = _model_envelope(prep, yhat)
    out = {"envelope_ref_deg": prep.envelope_ref_deg, "max_envelope_measured_deg": float(np.max(obs)),
           "max_envelope_model_deg": None,
           "max_envelope_error_percent": None, "mean_envelope_error_percent": None,
           "growth_rate_measured_per_s": _growth_rate(t, obs), "growth_rate_model_per_s": None,
           "growth_rate_error_percent": None}
    if not np.all(np.isfinite(mod)):
        return out
    out["max_envelope_model_deg"] = float(np.max(mod))
    out["max_envelope_error_percent"] = 100 * (float(np.max(mod)) / float(np.max(obs)) - 1)
    out["mean_envelope_error_percent"] = 100 * (float(np.mean(mod)) / float(np.mean(obs)) - 1)
    gm, go = _growth_rate(t, mod), out["growth_rate_measured_per_s"]
    out["growth_rate_model_per_s"] = gm
    if gm is not None and go is not None and abs(go) > 1e-9:
        out["growth_rate_error_percent"] = 100 * (gm / go - 1)
    return out


def _growth_rate(t: np.ndarray, env: np.ndarray) -> float | None:
    i_max = int(np.argmax(env))
    top = float(env[i_max])
    if i_max < 4 or top <= 0:
        return None
    rise = env[:i_max + 1]
    lo_i = np.flatnonzero(rise <= 0.2 * top)
    start = int(lo_i[-1]) if lo_i.size else 0
    sel = slice(start, i_max + 1)
    seg = rise[sel]
    keep = (seg >= 0.2 * top) & (seg <= 0.8 * top)
    if keep.sum() < 3:
        return None
    tt = t[sel][keep]
    return float(np.polyfit(tt, np.log(seg[keep]), 1)[0])
