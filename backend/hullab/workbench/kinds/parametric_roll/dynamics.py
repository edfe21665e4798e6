"""The roll equation the model integrates: GM on the wave over the crest position, the Floquet
growth rate that starts the fit, the calm and wave restoring tables, and the fixed-step RK4."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ....physics.errors import InputError
from ....physics.roll.restoring import restoring_table
from ....physics.stability import sgisc_parametric_roll as sg
from ....physics.stability.gz import gz_curve

if TYPE_CHECKING:
    from .model import ParametricRollPrep

TABLE_HEEL_STEP_DEG = 2.0
TABLE_CRESTS = 12
MAX_ROLL_RAD_LINEAR = 10.0  # a linear model beyond this has blown up: reported as NaN


def _gm_on_wave(hull, loading, height: float, lam_x: float, n: int) -> np.ndarray:
    """GM [m] on the wave from the waterplane inertia, crest 0, 1/n, ... wave lengths ahead of G."""

    ship = sg._resolve(hull, loading, speed_mps=0.0, bilge_keel_area_m2=0.0, sharp_bilge=False, length_m=None,
                       breadth_m=None, depth_m=None, full_load_draft_m=None, midship_coefficient=1.0)
    rows, _ = sg._gm_series(ship, height, lam_x, [j / n for j in range(n)])
    gm = np.array([np.nan if r["gm_m"] is None else r["gm_m"] for r in rows], dtype=float)
    if not np.all(np.isfinite(gm)):
        raise InputError("conditions.wave_height_m", "the hull finds no upright balance at some crest position")
    return gm


def _floquet_rate(s: float, w0: float, omega_e: float, dgm_of_theta, steps: int = 48) -> float:
    """Growth rate [1/s] of phi'' + w0^2 (1 + s dGM(theta)/GM) phi = 0 over one encounter period
    (largest Floquet multiplier), by RK4 on the two fundamental solutions."""
    period = 2 * math.pi / abs(omega_e)
    h = period / steps
    th = omega_e * h * 0.5 * np.arange(2 * steps + 1)
    c = (w0**2 * (1.0 + s * dgm_of_theta(th))).tolist()
    cols = []
    for x, p in ((1.0, 0.0), (0.0, 1.0)):
        for i in range(steps):
            ca, cb, cc = c[2 * i], c[2 * i + 1], c[2 * i + 2]
            k1p = -ca * x
            k2x = p + 0.5 * h * k1p
            k2p = -cb * (x + 0.5 * h * p)
            k3x = p + 0.5 * h * k2p
            k3p = -cb * (x + 0.5 * h * k2x)
            k4x = p + h * k3p
            k4p = -cc * (x + h * k3x)
            x += h / 6 * (p + 2 * k2x + 2 * k3x + k4x)
            p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p)
        cols.append((x, p))
    mono = np.array(cols).T
    return float(math.log(max(np.max(np.abs(np.linalg.eigvals(mono))), 1e-300)) / period)


def _gm_scale_guess(sigma: float | None, w0: float, omega_e: float, dgm_of_theta) -> float:
    """The smallest gm_scale in [0, 3] whose undamped Floquet growth rate reaches the measured
    envelope growth ``sigma`` (the base fit's damping is ~0 on a growing record); 1 if the
    record does not grow or no scale reaches it."""
    if sigma is None or not sigma > 0:
        return 1.0
    scales = np.linspace(0.0, 3.0, 61)
    rates = np.array([_floquet_rate(s, w0, omega_e, dgm_of_theta) for s in scales])
    above = np.flatnonzero(rates >= sigma)
    if above.size == 0 or above[0] == 0:
        return 1.0
    j = int(above[0])
    f = (sigma - rates[j - 1]) / (rates[j] - rates[j - 1])
    return float(scales[j - 1] + f * (scales[j] - scales[j - 1]))


def _calm_table(prep: ParametricRollPrep) -> tuple[float, float, list[float]]:
    """Calm GZ/GM [rad] on a uniform heel grid from -top to top (computed once)."""
    if prep._calm is None:

        heels = np.arange(0.0, prep.heel_top_deg + 1e-9, TABLE_HEEL_STEP_DEG)
        gz = np.asarray(gz_curve(prep.hull, prep.loading, heels).gz_m, dtype=float)
        ok = np.isfinite(gz)
        last = int(np.argmin(ok)) - 1 if not ok.all() else ok.size - 1
        gz, heels = gz[:last + 1], heels[:last + 1]
        full = np.concatenate([-gz[:0:-1], gz]) / prep.gm_m
        prep._calm = (-math.radians(heels[-1]), math.radians(TABLE_HEEL_STEP_DEG), full.tolist())
    return prep._calm


def _wave_table(prep: ParametricRollPrep):
    """(h0, dh, calm GZ/GM row, dGZ/GM rows per phase node, number of phase nodes) on the wave,
    from the lead's RestoringTable (computed once)."""
    if prep._wave is None:

        tab = restoring_table(prep.hull, prep.loading, wave_length_m=prep.wave_length_along_m,
                              heights_m=[0.0, prep.wave_height_m], x_ref_m=prep.x_ref_m, n_crest=TABLE_CRESTS,
                              heel_max_deg=prep.heel_top_deg, heel_step_deg=TABLE_HEEL_STEP_DEG)
        prep.warnings.extend(w for w in tab.warnings if w not in prep.warnings)
        calm = tab.gz_m[0, 0] / prep.gm_m
        rows = (tab.gz_m[1] - tab.gz_m[0, 0][None, :]) / prep.gm_m
        prep._wave = (float(tab.heel_rad[0]), float(tab.heel_rad[1] - tab.heel_rad[0]), calm.tolist(),
                      [r.tolist() for r in rows], tab.phase_rad.size)
    return prep._wave


def _integrate(prep: ParametricRollPrep, effects: tuple[str, ...], v: dict[str, float]) -> np.ndarray:
    inv_m = 1.0 / (1.0 + v.get("a44", 0.0)) if "roll.added_inertia" in effects else 1.0
    w2 = prep.w0**2 * inv_m
    b1 = v["b1"] * inv_m
    b2 = (v.get("b2", 0.0) if "roll.quadratic_damping" in effects else 0.0) * inv_m
    b3 = (v.get("b3", 0.0) if "roll.cubic_damping" in effects else 0.0) * inv_m
    bias = math.radians(v.get("phi0_deg", 0.0)) if "roll.heel_bias" in effects else 0.0
    param = "roll.parametric_excitation" in effects and prep.along
    s = v.get("gm_scale", 0.0) if param else 0.0
    n = prep.measurement.x.size
    sub = prep.substeps
    h = prep.dt / sub
    hh, h6 = 0.5 * h, h / 6.0
    phi, p = math.radians(v["phi_start_deg"]) - bias, math.radians(v["rate_start_degps"])
    out = [phi]
    m = 0

    if "roll.nonlinear_restoring" not in effects:
        # Linear restoring w2 (1 + s dGM/GM) x, x = phi - bias: the RK4 written out (hot loop).
        c = (w2 * (1.0 + s * prep.dgm)).tolist() if param else [w2] * prep.dgm.size
        lim = MAX_ROLL_RAD_LINEAR
        nonlinear_damping = b2 != 0.0 or b3 != 0.0
        for _ in range(n - 1):
            for _ in range(sub):
                ca, cb, cc = c[m], c[m + 1], c[m + 2]
                if nonlinear_damping:
                    k1p = -(b1 * p + b2 * p * abs(p) + b3 * p * p * p + ca * phi)
                    k2x = p + hh * k1p
                    k2p = -(b1 * k2x + b2 * k2x * abs(k2x) + b3 * k2x * k2x * k2x + cb * (phi + hh * p))
                    k3x = p + hh * k2p
                    k3p = -(b1 * k3x + b2 * k3x * abs(k3x) + b3 * k3x * k3x * k3x + cb * (phi + hh * k2x))
                    k4x = p + h * k3p
                    k4p = -(b1 * k4x + b2 * k4x * abs(k4x) + b3 * k4x * k4x * k4x + cc * (phi + h * k3x))
                else:
                    k1p = -(b1 * p + ca * phi)
                    k2x = p + hh * k1p
                    k2p = -(b1 * k2x + cb * (phi + hh * p))
                    k3x = p + hh * k2p
                    k3p = -(b1 * k3x + cb * (phi + hh * k2x))
                    k4x = p + h * k3p
                    k4p = -(b1 * k4x + cc * (phi + h * k3x))
                phi += h6 * (p + 2 * k2x + 2 * k3x + k4x)
                p += h6 * (k1p + 2 * k2p + 2 * k3p + k4p)
                m += 2
            if not -lim < phi < lim:
                break
            out.append(phi)
        out += [math.nan] * (n - len(out))
        return np.degrees(np.array(out) + bias)

    # Nonlinear restoring: GZ/GM tables (calm, plus the wave variation when parametric).
    if param:
        h0, dh, table, rows, n_phase = _wave_table(prep)
        u = np.mod(prep.wave_theta, 2 * math.pi) * (n_phase / (2 * math.pi))
        p0 = np.floor(u).astype(int) % n_phase
        pw = u - np.floor(u)
        amp = s * prep.wave_amp
        ra = [rows[i] for i in p0.tolist()]
        rb = [rows[i] for i in ((p0 + 1) % n_phase).tolist()]
        wa = (amp * (1 - pw)).tolist()
        wb = (amp * pw).tolist()
    else:
        h0, dh, table = _calm_table(prep)
    inv_dh = 1.0 / dh
    last = len(table) - 1
    tab = table

    def acc(x: float, q: float, k: int) -> float:
        u = (x - h0) * inv_dh
        j = int(u)
        if j < 0 or j >= last:
            raise OverflowError
        f = u - j
        r = tab[j] + f * (tab[j + 1] - tab[j])
        if param:
            a, b = ra[k], rb[k]
            r += wa[k] * (a[j] + f * (a[j + 1] - a[j])) + wb[k] * (b[j] + f * (b[j + 1] - b[j]))
        return -(b1 * q + b2 * q * abs(q) + b3 * q * q * q + w2 * r)

    try:
        for _ in range(n - 1):
            for _ in range(sub):
                k1p = acc(phi, p, m)
                k2x = p + hh * k1p
                k2p = acc(phi + hh * p, k2x, m + 1)
                k3x = p + hh * k2p
                k3p = acc(phi + hh * k2x, k3x, m + 1)
                k4x = p + h * k3p
                k4p = acc(phi + h * k3x, k4x, m + 2)
                phi += h6 * (p + 2 * k2x + 2 * k3x + k4x)
                p += h6 * (k1p + 2 * k2p + 2 * k3p + k4p)
                m += 2
            out.append(phi)
    except OverflowError:
        pass
    out += [math.nan] * (n - len(out))
    return np.degrees(np.array(out) + bias)
