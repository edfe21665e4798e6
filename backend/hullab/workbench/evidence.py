"""Evidence that holds for time series and curves: BIC on an effective sample size.

The residual of a time series (a roll decay, an envelope) or of a curve sampled densely (GZ over
heel, resistance over speed) is correlated from sample to sample: coloured measurement noise,
or a model-form error that no candidate removes. The white-noise BIC, n ln(RSS/n) + k ln n,
then counts every sample as independent information and turns a small systematic improvement
into "certainty" (Delta BIC in the thousands on a 2 000-sample decay).

Here each record's residual gives its integrated autocorrelation time

    tau = 1 + 2 sum_k rho_k,

summed over lags by Geyer's (1992) initial positive sequence (pairs rho_2m + rho_2m+1 while
positive and non-increasing), and the record counts as n_eff = n / tau independent samples
(Sokal 1997). When the record is not many correlation times long (a 13-point GZ, a decay
against noise correlated over 100 samples) the sample autocorrelation is biased low and the sum
stops early; so where the autocorrelation decays without oscillating (it never falls below
``OSCILLATION``, nor below three standard errors 3/sqrt(n) of a sample autocorrelation, before three
times its first zero), tau is at least the AR(1) value (1 + r)/(1 - r). Here r is the lag-1
coefficient corrected for its small-sample bias, rho_1 + (1 + 3 rho_1)/n (Marriott & Pope 1954),
and, when it exceeds one standard error 1/sqrt(n) (the residual shows correlation), raised to its
one-sided 75 % upper bound, + 0.67 sqrt((1 - r^2)/n): a short curve cannot show how correlated
its residual is, so a correlated one is credited with some of the correlation it could still
have, while white noise keeps its samples (13 white points count as 13; a 90 % bound lost KG
shifts ten noise deviations strong on 21-point GZ curves at correlation 0.5). On the
self-check's GZ controls with AR(1) noise at 0.9 (13 points, seeds 1-8) the false alarms go
from 8 in 32 without the floor, and 5 with it at the plain estimate, to 4. An oscillating residual
(a finely sampled roll record: lag-1 correlation near 1, yet decorrelated within a quarter period)
is left to the sum, which handles it; on a time series (``LONG_RECORD`` samples or more) oscillation
is looked for over the first quarter of the record only (a 481-sample decay in AR(1) noise at 0.99, 2.4 correlation times long, has a sample
autocorrelation below -0.3 at a third of its length: read as oscillating, its tau came out 42
instead of ~200 and its wandering mean passed for a list, Delta BIC 11.5). The criterion is

    BIC_eff = n_eff ln(RSS/n) + k ln n_eff,

the Gaussian BIC of n_eff independent values with the same mean square residual. Every model
compared in one diagnosis uses one n_eff, taken from the best-fitting model among them (its
residual is the closest to the measurement noise), so that the differences are differences of
one criterion. A Delta BIC_eff of 10 is an evidence ratio exp(5) ~ 150 in favour of the better
model (Kass & Raftery 1995: "very strong").
"""

from __future__ import annotations

import math

import numpy as np

#: Fewest samples per record for an autocorrelation estimate; shorter records count each sample.
MIN_SAMPLES = 8
#: An autocorrelation that dips below this is oscillating (no AR(1) floor).
OSCILLATION = -0.3
#: Records at least this long are time series, whose oscillation is judged over a quarter of them.
LONG_RECORD = 100
#: The one-sided 75 % normal quantile: the AR(1) floor takes the lag-1 correlation at this bound.
CONFIDENCE_Z = 0.67


def autocorrelation_time(residual: np.ndarray) -> float:
    """Integrated autocorrelation time tau >= 1 of one record's residual (Geyer's initial
    positive sequence; 1 for white noise)."""
    r = np.asarray(residual, dtype=float)
    r = r[np.isfinite(r)]
    n = r.size
    if n < MIN_SAMPLES:
        return 1.0
    r = r - r.mean()
    var = float(np.dot(r, r))
    if var <= 0:
        return 1.0
    size = 1 << (2 * n - 1).bit_length()
    spectrum = np.fft.rfft(r, size)
    acf = np.fft.irfft(spectrum * np.conj(spectrum), size)[:n] / var
    pairs = acf[: n - 1 - (n - 1) % 2].reshape(-1, 2).sum(axis=1) if n > 2 else np.array([1.0])
    total, previous = 0.0, math.inf
    for g in pairs:
        if g <= 0:
            break
        g = min(g, previous)  # initial monotone sequence
        total += g
        previous = g
    tau = 2.0 * total - 1.0
    negative = np.flatnonzero(acf <= 0)
    first_zero = int(negative[0]) if negative.size else n
    # on a time series, oscillation is judged over lags short against the record: past a quarter
    # of it the sample autocorrelation of a slow drift (AR(1) at 0.99 over 2-3 correlation times)
    # swings below OSCILLATION by itself, which is no sign of a roll-frequency residual
    window = min(n, 3 * first_zero + 1)
    if n >= LONG_RECORD:
        window = min(window, n // 4)
    if float(np.min(acf[:window])) > min(OSCILLATION, -3.0 / math.sqrt(n)):
        rho1 = float(acf[1])
        r = min(max(rho1 + (1.0 + 3.0 * rho1) / n, 0.0), 0.999)
        if r > 1.0 / math.sqrt(n):  # correlated beyond a standard error: credit what it could be
            r = min(r + CONFIDENCE_Z * math.sqrt((1.0 - r * r) / n), 0.999)
        tau = max(tau, (1.0 + r) / (1.0 - r))
    # A record counts as at least two independent values (its level and its trend).
    return min(max(1.0, tau), n / 2.0)


def effective_size(residual: np.ndarray, segments: list[slice] | None = None) -> float:
    """Sum over records (``segments`` of the stacked residual; one record if None) of n / tau."""
    r = np.asarray(residual, dtype=float)
    parts = segments or [slice(0, r.size)]
    return float(sum(r[s].size / autocorrelation_time(r[s]) for s in parts if r[s].size))


def bic(rss: float, n: int, k: int, n_eff: float) -> float:
    """BIC on ``n_eff`` independent samples with the mean square residual RSS/n."""
    n_eff = max(float(n_eff), 2.0)
    return n_eff * math.log(max(rss, 1e-300) / n) + k * math.log(n_eff)


def describe(n: int, n_eff: float) -> str:
    """What the evidence number means, in words."""
    tau = n / n_eff if n_eff > 0 else math.inf
    if tau < 1.5:
        basis = f"the residual is uncorrelated, so all {n} samples count"
    else:
        basis = (f"the residual stays correlated over ~{tau:.0f} samples, so the {n} samples count as "
                 f"{n_eff:.0f} independent ones")
    return (f"ΔBIC is the gain in the Bayesian information criterion ({basis}); above 10 the data favour the "
            f"change by more than 150 to 1")
