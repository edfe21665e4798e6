"""Truth simulator for roll decay, independent of the diagnosed model.

Physical units throughout: (I44 + A44) phi'' + B1 phi' + B2 phi'|phi'| + B3 phi'^3
+ W GZ(phi) = M_h, integrated by scipy's DOP853 (rtol 1e-10), not the model's fixed-step RK4.
GZ is the hull's curve as a cubic spline through 1-deg samples (the model uses GZ/GM on a
0.5-deg linear table) or W GM phi when nonlinear restoring is hidden; a static list is a
constant heeling moment M_h = W GM_or_GZ(phi_0) (the model shifts the restoring instead); the
lift damping is Ikeda's formula written out here again from Ikeda, Himeno & Tanaka (1978).

Conditions: ``loading`` (with ``kxx_m``), ``speed_mps`` (0), ``linear_damping_ratio`` (0.03,
B1 = 2 zeta w0 I44 with w0 the dry natural frequency), ``initial_roll_deg`` (15),
``duration_s`` (12 dry periods), ``sample_dt_s`` (period/40).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.integrate import solve_ivp

from ...physics.stability.gz import gz_curve
from ..model import Measurement
from .roll_ship import roll_ship
from ...physics.errors import InputError


def _lift_b44(rho, L, B, d, Cm, KG, U):
    """Ikeda's hull-lift roll damping [N m s/rad] (lift slope from aspect ratio 2d/L)."""
    kappa = 0.3 if Cm > 0.97 else (0.1 if Cm > 0.92 else 0.0)
    slope = 2 * math.pi * d / L + kappa * (4.1 * B / L - 0.045)
    l_o, l_r = 0.3 * d, 0.5 * d
    og = d - KG
    return 0.5 * rho * L * d * U * slope * l_o * l_r * (1.0 - 1.4 * og / l_r + 0.7 * og * og / (l_o * l_r))


def truth(hull, conditions: dict, hidden: dict) -> Measurement:
    ship = roll_ship(hull, conditions)
    loading, cond, hs = ship.loading, ship.condition, ship.hydrostatics
    weight, gm, I44, w0 = ship.weight_N, ship.gm_m, ship.I44_kgm2, ship.w0_radps
    period = 2 * math.pi / w0
    zeta = float(conditions.get("linear_damping_ratio", 0.03))
    phi_start = math.radians(float(conditions.get("initial_roll_deg", 15.0)))
    duration = float(conditions.get("duration_s", 12 * period))
    dt = float(conditions.get("sample_dt_s", period / 40))
    speed = float(conditions.get("speed_mps", 0.0))
    if not (0 <= zeta < 1 and duration > 0 and 0 < dt < duration):
        raise InputError("conditions", "need 0 <= linear_damping_ratio < 1, duration_s > 0, 0 < sample_dt_s < duration_s")

    inertia = I44 * (1 + hidden.get("roll.added_inertia", {}).get("a44", 0.0))
    B1 = 2 * zeta * w0 * I44
    if "roll.speed_lift_damping" in hidden:
        B1 += hidden["roll.speed_lift_damping"]["c_lift"] * _lift_b44(
            loading.rho, hs.lwl_m, hs.bwl_m, cond.draft_m, hs.cm, loading.KG_fluid_m, speed)
    B2 = hidden.get("roll.quadratic_damping", {}).get("b2", 0.0) * I44
    B3 = hidden.get("roll.cubic_damping", {}).get("b3", 0.0) * I44
    if "roll.nonlinear_restoring" in hidden:
        top = min(85.0, math.degrees(abs(phi_start)) * 1.5 + 10)
        heels = np.arange(0.0, top + 0.5, 1.0)
        gz = gz_curve(hull, loading, heels).gz_m
        ok = np.isfinite(gz)
        heels, gz = heels[ok], gz[ok]
        spline = CubicSpline(np.concatenate([-heels[:0:-1], heels]), np.concatenate([-gz[:0:-1], gz]))

        def righting(phi):
            return weight * float(spline(math.degrees(phi)))
    else:
        def righting(phi):
            return weight * gm * phi
    bias = math.radians(hidden.get("roll.heel_bias", {}).get("phi0_deg", 0.0))
    # Dry friction: a constant moment W GM phi_c against the motion, smoothed as tanh(p / 1e-4 rad/s).
    friction = weight * gm * math.radians(hidden.get("roll.coulomb_damping", {}).get("phi_c_deg", 0.0))
    heeling = righting(bias)

    def rhs(_t, s):
        phi, p = s
        return [p, (heeling - B1 * p - B2 * p * abs(p) - B3 * p**3 - friction * math.tanh(p / 1e-4)
                    - righting(phi)) / inertia]

    t = np.arange(0.0, duration + 0.5 * dt, dt)
    sol = solve_ivp(rhs, (0.0, t[-1]), [phi_start, 0.0], method="DOP853", t_eval=t, rtol=1e-10, atol=1e-12)
    if not sol.success:
        raise ValueError(f"truth simulation failed: {sol.message}")
    return Measurement("roll_decay", "time_s", "roll_deg", t, np.degrees(sol.y[0]))
