"""Truth simulator for parametric roll, independent of the diagnosed model.

Physical units throughout, integrated by scipy's DOP853 (rtol 1e-9; the model is a fixed-step
RK4 on coefficients normalised by the dry inertia):

    (I44 + A44) phi'' + B1 phi' + B2 phi'|phi'| + B3 phi'^3 + W R(phi, t) = M_h,

with the ship in a regular long-crested wave met at the encounter frequency w_e (deep water,
w_e = w - k U cos(beta)). The wave train is switched off after ``wave_duration_s`` by a
cos^2 taper of ``wave_taper_s`` (a(t) from 1 to 0), so that the record ends with the free decay
a towing-tank run shows once the waves have passed. The restoring R [m] is:

* calm, linear: GM phi with GM from :func:`hullab.physics.hydrostatics.hydrostatics`;
* ``roll.parametric_excitation`` (gm_scale s), linear: + s a(t) (GM_w(chi) - GM) phi, with GM_w
  the *slope of the GZ curve* at 0.5 deg of the hull balanced on the wave (gz_curve) at
  ``N_CREST`` crest positions chi = 2 pi (crest offset ahead of G)/lambda_x, written as a
  trigonometric (Fourier) series in chi (the model takes GM on the wave from the waterplane
  inertia route of the IMO criteria and a periodic cubic spline);
* ``roll.nonlinear_restoring``: GZ(phi) of the calm hull, a cubic spline through 1-deg samples,
  and, with the parametric excitation, + s a(t) [GZ_w(phi, chi) - GZ(phi)] from the same
  gz_curve runs on the wave, a cubic spline in heel of the Fourier coefficients in chi (the
  model: linear interpolation in a 2-deg RestoringTable of :mod:`hullab.physics.roll.restoring`);
* ``roll.heel_bias``: a constant heeling moment M_h = W R_calm(phi_0) (the model shifts the
  restoring instead);
* ``roll.added_inertia``: A44 = a44 I44; damping B1 = 2 zeta w0 I44, B2 = b2 I44, B3 = b3 I44.

The crest is at G (chi = 0) when w_e t = wave_phase; chi(t) = sign(k_x) (w_e t - wave_phase)
and the elevation at G, recorded as ``wave_m``, is a(t) (H/2) cos(w_e t - wave_phase).

Conditions: ``loading`` (with ``kxx_m``), ``speed_mps`` (0), ``heading_deg`` (180, head seas),
``wave_height_m`` (required), ``wave_length_m`` (the hull's waterline length),
``wave_phase_deg`` (0), ``linear_damping_ratio`` (0.03), ``initial_roll_deg`` (1, the small
disturbance the instability grows from; released at rest), ``duration_s`` (60 dry roll
periods), ``sample_dt_s`` (period/30), ``wave_duration_s`` (the whole record),
``wave_taper_s`` (two encounter periods), ``max_roll_deg`` (35: the GZ tables of the nonlinear
restoring reach 20 deg beyond it; a roll leaving them is refused as a capsize).

Independence from the model (kinds/parametric_roll/): another integrator (adaptive DOP853
in SI units vs fixed-step RK4 on normalised coefficients), another hydrostatic route for the
linear GM variation (GZ slope on the wave vs waterplane inertia), other crest sampling and
interpolation (10 crests, Fourier series, cubic splines on 1-deg heels vs 16 or 12 crests,
periodic spline or FFT-upsampled linear table on 2-deg heels), the wave phase from the formula
(the model demodulates the recorded ``wave_m``), and the list as a heeling moment.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline

from ...physics.constants import G
from ...physics.stability.gz import gz_curve
from ...physics.waves import RegularWave
from ..model import Measurement
from .roll_ship import roll_ship
from ...physics.errors import InputError

N_CREST = 10
HEEL_STEP_DEG = 1.0


def _number(conditions: dict, key: str, default: float | None) -> float:
    v = conditions.get(key, default)
    if v is None:
        raise InputError(f"conditions.{key}", "required")
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError(f"conditions.{key}", "must be a finite number")
    return float(v)


def _fourier(samples: np.ndarray) -> np.ndarray:
    """Real trigonometric coefficients [a0, a1, b1, a2, b2, ...] of samples at chi_k = 2 pi k/n
    (along axis 0); the Nyquist cosine is halved so the series interpolates the samples."""
    n = samples.shape[0]
    spec = np.fft.rfft(samples, axis=0) / n
    rows = [spec[0].real]
    for m in range(1, spec.shape[0]):
        f = 1.0 if (n % 2 == 1 or m < n // 2) else 0.5
        rows += [2 * f * spec[m].real, -2 * f * spec[m].imag]
    return np.array(rows)


class _Cubic:
    """Fast scalar evaluation of a scipy CubicSpline on uniform knots (values: a list per column)."""

    def __init__(self, spline: CubicSpline):
        x = spline.x
        self.x0, self.dx, self.n = float(x[0]), float(x[1] - x[0]), x.size - 1
        c = spline.c.reshape(4, self.n, -1)
        self.c = [[c[i, j].tolist() for i in range(4)] for j in range(self.n)]

    def __call__(self, x: float) -> list[float]:
        j = min(max(int((x - self.x0) / self.dx), 0), self.n - 1)
        u = x - (self.x0 + j * self.dx)
        a, b, c, d = self.c[j]
        return [((ai * u + bi) * u + ci) * u + di for ai, bi, ci, di in zip(a, b, c, d)]


def _series(coef, chi: float) -> float:
    """sum of [a0, a1, b1, a2, b2, ...] against [1, cos chi, sin chi, cos 2chi, ...] (floats)."""
    c1, s1 = math.cos(chi), math.sin(chi)
    c, s = 1.0, 0.0
    total = coef[0]
    for j in range(1, len(coef), 2):
        c, s = c * c1 - s * s1, s * c1 + c * s1
        total += coef[j] * c + (coef[j + 1] * s if j + 1 < len(coef) else 0.0)
    return total


def truth(hull, conditions: dict, hidden: dict) -> Measurement:
    ship = roll_ship(hull, conditions)
    loading, cond, hs = ship.loading, ship.condition, ship.hydrostatics
    weight, gm, I44, w0 = ship.weight_N, ship.gm_m, ship.I44_kgm2, ship.w0_radps
    period = 2 * math.pi / w0

    speed = _number(conditions, "speed_mps", 0.0)
    heading = _number(conditions, "heading_deg", 180.0)
    height = _number(conditions, "wave_height_m", None)
    lam = _number(conditions, "wave_length_m", float(hs.lwl_m))
    phase0 = math.radians(_number(conditions, "wave_phase_deg", 0.0))
    zeta = _number(conditions, "linear_damping_ratio", 0.03)
    phi_start = math.radians(_number(conditions, "initial_roll_deg", 1.0))
    duration = _number(conditions, "duration_s", 60 * period)
    dt = _number(conditions, "sample_dt_s", period / 30)
    if not (speed >= 0 and height >= 0 and lam > 0 and 0 <= zeta < 1 and duration > 0 and 0 < dt < duration):
        raise InputError("conditions", "need speed_mps >= 0, wave_height_m >= 0, wave_length_m > 0, "
                         "0 <= linear_damping_ratio < 1, duration_s > 0, 0 < sample_dt_s < duration_s")
    k = 2 * math.pi / lam
    kx = k * math.cos(math.radians(heading))
    omega_e = math.sqrt(G * k) - kx * speed
    t_on = _number(conditions, "wave_duration_s", duration + dt)
    taper = _number(conditions, "wave_taper_s", 2 * 2 * math.pi / max(abs(omega_e), 1e-9))
    if t_on < 0 or taper <= 0:
        raise InputError("conditions", "need wave_duration_s >= 0 and wave_taper_s > 0")

    def amplitude(t: float) -> float:
        if t <= t_on:
            return 1.0
        if t >= t_on + taper:
            return 0.0
        return math.cos(0.5 * math.pi * (t - t_on) / taper) ** 2

    sign_kx = math.copysign(1.0, kx)
    along = abs(kx) > 1e-6 * k and height > 0  # beam seas: no variation of GZ along the hull

    s_pe = hidden.get("roll.parametric_excitation", {}).get("gm_scale", 0.0) if along else 0.0
    nonlinear = "roll.nonlinear_restoring" in hidden
    x_g = float(cond.g[0])
    lam_x = 2 * math.pi / abs(kx) if along else lam

    heels_tab = None
    if nonlinear or s_pe:
        top = min(70.0, _peak_guess(conditions) + 20.0)
        heels_tab = np.arange(0.0, top + 0.5 * HEEL_STEP_DEG, HEEL_STEP_DEG)
        if not nonlinear:
            heels_tab = np.array([0.0, 0.5])
    if nonlinear:
        gzc = np.asarray(gz_curve(hull, loading, heels_tab).gz_m, dtype=float)
        good = np.isfinite(gzc)
    if s_pe:
        crests = x_g + np.arange(N_CREST) / N_CREST * lam_x
        waves = [np.asarray(gz_curve(hull, loading, heels_tab, wave=RegularWave(lam_x, height, float(xc))).gz_m,
                            dtype=float) for xc in crests]
        gzw = np.array(waves)  # (N_CREST, n_heel)
        if nonlinear:
            good &= np.all(np.isfinite(gzw), axis=0)
    if nonlinear:
        last = int(np.argmin(good)) - 1 if not good.all() else good.size - 1
        h_deg = heels_tab[:last + 1]
        x_rad = np.radians(np.concatenate([-h_deg[:0:-1], h_deg]))
        calm_spline = _Cubic(CubicSpline(x_rad, np.concatenate([-gzc[last:0:-1], gzc[:last + 1]])))
        phi_max = float(x_rad[-1])
        if s_pe:
            d = gzw[:, :last + 1] - gzc[None, :last + 1]
            coef = _fourier(np.concatenate([-d[:, :0:-1], d], axis=1))  # (n_coef, n_heel_full)
            wave_spline = _Cubic(CubicSpline(x_rad, coef.T))
    elif s_pe:
        gm_wave = gzw[:, 1] / math.sin(math.radians(0.5))
        dgm_coef = _fourier(gm_wave - gm).tolist()

    inertia = I44 * (1 + hidden.get("roll.added_inertia", {}).get("a44", 0.0))
    B1 = 2 * zeta * w0 * I44
    B2 = hidden.get("roll.quadratic_damping", {}).get("b2", 0.0) * I44
    B3 = hidden.get("roll.cubic_damping", {}).get("b3", 0.0) * I44
    bias = math.radians(hidden.get("roll.heel_bias", {}).get("phi0_deg", 0.0))

    def calm_restoring(phi: float) -> float:
        if nonlinear:
            if abs(phi) > phi_max:
                raise _Capsize
            return calm_spline(phi)[0]
        return gm * phi

    heeling = weight * calm_restoring(bias)

    def restoring(t: float, phi: float) -> float:
        r = calm_restoring(phi)
        a = amplitude(t) * s_pe
        if a:
            chi = sign_kx * (omega_e * t - phase0)
            if nonlinear:
                r += a * _series(wave_spline(phi), chi)
            else:
                r += a * _series(dgm_coef, chi) * phi
        return r

    def rhs(t, s):
        phi, p = s
        return [p, (heeling - B1 * p - B2 * p * abs(p) - B3 * p**3 - weight * restoring(t, phi)) / inertia]

    t = np.arange(0.0, duration + 0.5 * dt, dt)
    try:
        sol = solve_ivp(rhs, (0.0, t[-1]), [phi_start, 0.0], method="DOP853", t_eval=t, rtol=1e-9, atol=1e-11,
                        max_step=min(period, 2 * math.pi / max(abs(omega_e), 1e-9)) / 8)
    except _Capsize:
        raise ValueError("truth simulation: the roll left the GZ curve (capsize); lower the wave or the hidden "
                         "parametric excitation") from None
    if not sol.success:
        raise ValueError(f"truth simulation failed: {sol.message}")
    elevation = 0.5 * height * np.array([amplitude(v) for v in t]) * np.cos(omega_e * t - phase0)
    return Measurement("parametric_roll", "time_s", "roll_deg", t, np.degrees(sol.y[0]),
                       {"wave_m": elevation})


class _Capsize(Exception):
    pass


def _peak_guess(conditions: dict) -> float:
    """Heel range [deg] the nonlinear tables must cover (``max_roll_deg`` in the conditions, or 35)."""
    return float(conditions.get("max_roll_deg", 35.0))
