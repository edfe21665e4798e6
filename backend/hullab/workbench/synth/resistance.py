"""Truth simulator for resistance (towing tank), independent of the diagnosed model.

The model (kinds/resistance.py) uses hullab's vectorised Savitsky solver: C_Lbeta -> C_L0 ->
lambda inverted by Newton steps, the vertical balance by three fixed-point passes on the lift,
the moment root by a grid and Illinois steps, and the added drags through the sweep's building
blocks. Here Savitsky's (1964) equations are written out again and solved the other way round,
one speed at a time with scipy's brentq to 1e-13:

* forward in lambda: for a trial trim tau, C_L0 = tau^1.1 (0.012 lambda^0.5 + 0.0055
  lambda^2.5 / Cv^2) (eq. 14), C_Lbeta = C_L0 - 0.0065 beta C_L0^0.6 (eq. 16), lift
  C_Lbeta rho/2 V^2 b^2; the mean bottom velocity V_1 = V [1 - (0.012 lambda^0.5 tau^1.1 -
  0.0065 beta (0.012 lambda^0.5 tau^1.1)^0.6) / (lambda cos tau)]^0.5 (eq. 31) and the friction
  1/2 rho V_1^2 S (C_F + Delta C_F), S the wetted bottom between the spray-root line and the
  transom over cos(beta), C_F = 0.075 / (log10 Re - 2)^2 on Re = V_1 lambda b / nu;
* lambda is the root of the vertical balance lift + T sin(tau + eps) - D_f sin(tau) = W with the
  thrust T cos(tau + eps) = lift tan(tau) + D_f cos(tau) + E (E the added drags);
* the running trim is the first bow-up to bow-down root of the pitch moment about G,
  N (l_p - LCG) + D_f (z_f - VCG) + T f (N = lift / cos tau, l_p from eq. 22, z_f the mean height
  of the wet bottom: b tan(beta)/4 on the wet-chine part, b tan(beta)/6 on the triangle ahead).

Hidden effects, each written directly in physical units:

* ``resistance.air_drag``: E += 1/2 rho_air cda V^2 (rho_air 1.225 kg/m^3, ISA sea level);
* ``resistance.appendage_drag``: E += 1/2 rho V^2 app_area C_F(V L / nu) (Holtrop & Mennen 1982,
  ITTC 1957 line on the waterline length);
* ``resistance.roughness_allowance``: Delta C_F in the bottom friction, inside the balance;
* ``resistance.whisker_spray``: Savitsky, DeLorme & Datla (2007) from the geometry: stagnation
  line at alpha to the keel, tan(alpha) = pi tan(tau) / (2 tan(beta)), spray between it and the
  reflected line at 2 alpha up to the chine (cut at the transom when the chines are dry), its
  area integrated here; the sheet moves at V in the bottom plane at theta = atan(tan(2 alpha) /
  cos(beta)) to the keel (the projected angle 2 alpha lifted onto the bottom plane -- the model
  uses 2 alpha / cos(beta)); C_f laminar 1.328 Re^-0.5 below Re 1.5e6, else 0.074 Re^-0.2 -
  4800/Re on the mean flow length b / (4 sin(2 alpha) cos(beta)); E += spray_scale 1/2 rho V^2
  C_f A cos(theta), evaluated at the running trim of each trial (the model evaluates it once at
  the base attitude);
* ``resistance.preplaning``: at Fn_vol 1.0-1.9 the Mercier & Savitsky (1973) regression,
  evaluated here from its published coefficient table (the data of
  :data:`hullab.physics.resistance.preplaning.MERCIER_SAVITSKY_1973`; coefficients interpolated
  in Fn_vol, then the polynomial), with its friction scaling to size (eq. 18 of Savitsky & Brown
  1976) written again, plus the air and appendage drags and Delta C_F on the wetted area at rest.

The craft (chine beam, deadrise, LCG, VCG, length, transom and entrance particulars) comes from
the same conditions as the model's (:func:`..kinds.resistance.craft_from_conditions`): the
geometry is the input both describe, not the physics under test.

Conditions besides the craft's: ``speeds_mps`` (a list), or ``n_speeds`` (20) speeds evenly over
``froude_volume_range`` (default [2.0, 5.0], the planing range of Fn_vol = V / sqrt(g vol^(1/3))).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from ...physics.constants import G, NU_FRESH, NU_SEA, RHO_FRESH, RHO_SEA
from ...physics.resistance.preplaning import MERCIER_SAVITSKY_1973
from ..condition_docs import number_doc
from ..kinds.resistance import craft_from_conditions
from ..model import Measurement
from ...physics.errors import InputError

RHO_AIR = 1.225
#: The truth simulator's own condition keys (validation.conditions.synth_keys).
CONDITION_DOCS = {
    "speeds_mps": {"type": "array", "required": False, "unit": "m/s",
                   "description": "towing speeds (three or more, > 0); default n_speeds over froude_volume_range"},
    "froude_volume_range": {"type": "array", "required": False, "unit": "-",
                            "description": "[low, high] volume Froude numbers V/sqrt(g vol^(1/3)) of the "
                                           "default speeds; default [2.0, 5.0] (planing)"},
    "n_speeds": number_doc("-", "number of default speeds; default 20", lower=3.0, upper=500.0),
}
DEFAULT_FN_RANGE = (2.0, 5.0)
DEFAULT_N = 20
TRIM_GRID = np.arange(0.5, 30.0 + 1e-9, 0.5)
LAM_MIN, LAM_MAX = 0.01, 100.0
_FT = 0.3048  # m


def _ittc57(re):
    return 0.075 / (math.log10(re) - 2.0) ** 2


def _spray_drag(p, V, tau_deg, keel_length):
    """Whisker-spray drag [N] (Savitsky, DeLorme & Datla 2007), this module's own geometry."""
    beta = math.radians(p["beta"])
    if beta <= 0.0:
        return 0.0
    tau = math.radians(tau_deg)
    alpha = math.atan(math.pi * math.tan(tau) / (2.0 * math.tan(beta)))
    if 2.0 * alpha >= math.pi / 2:
        return 0.0
    theta = math.atan(math.tan(2.0 * alpha) / math.cos(beta))
    h = 0.5 * p["b"]
    t1, t2 = math.tan(alpha), math.tan(2.0 * alpha)
    x_end = min(max(keel_length, 0.0), h / t1)  # the spray ends at the chine, or at the transom
    x_e = h / t2

    def strip_integral(x):  # int_0^x (min(t2 s, h) - t1 s) ds
        if x <= x_e:
            return 0.5 * (t2 - t1) * x * x
        return 0.5 * (t2 - t1) * x_e * x_e + h * (x - x_e) - 0.5 * t1 * (x * x - x_e * x_e)

    area = 2.0 * strip_integral(x_end) / math.cos(beta)
    length = p["b"] / (4.0 * math.sin(2.0 * alpha) * math.cos(beta))
    re = V * length / p["nu"]
    cf = 1.328 / math.sqrt(re) if re < 1.5e6 else 0.074 * re**-0.2 - 4800.0 / re
    return 0.5 * p["rho"] * V * V * cf * area * math.cos(theta)


def _forces(p, V, tau_deg, lam, hidden):
    """Savitsky's forces at trim tau [deg] and mean wetted length-beam ratio lam: (vertical force
    balance, pitch moment about G bow up +, horizontal drag = T cos(tau + eps)), plain floats."""
    b, beta_d = p["b"], p["beta"]
    beta, tau = math.radians(beta_d), math.radians(tau_deg)
    cv2 = V * V / (G * b)
    q = 0.5 * p["rho"] * V * V
    cl0 = tau_deg**1.1 * (0.012 * math.sqrt(lam) + 0.0055 * lam**2.5 / cv2)
    lift = (cl0 - 0.0065 * beta_d * cl0**0.6) * q * b * b
    c = 0.012 * math.sqrt(lam) * tau_deg**1.1
    v1 = V * math.sqrt(max(1.0 - (c - 0.0065 * beta_d * c**0.6) / (lam * math.cos(tau)), 0.0))
    run = b / math.pi * math.tan(beta) / math.tan(tau)  # keel-wetting to chine-wetting distance
    lk = lam * b + 0.5 * run
    lc = lk - run
    wet = lc > 0
    projected = b * (lk - 0.5 * run) if wet else b * lk * lk / (2.0 * run)
    friction = 0.0
    if v1 > 0:
        cf = _ittc57(v1 * lam * b / p["nu"]) + p["dcf"]
        friction = 0.5 * p["rho"] * v1 * v1 * projected / math.cos(beta) * cf
    lp = lam * b * (0.75 - 1.0 / (5.21 * cv2 / (lam * lam) + 2.39))
    zf = (b * math.tan(beta) * (0.25 * lc + run / 12.0) / (lc + 0.5 * run)) if wet else b * math.tan(beta) / 6.0
    added = p["added"](V)
    if "resistance.whisker_spray" in hidden:
        added += hidden["resistance.whisker_spray"]["spray_scale"] * _spray_drag(p, V, tau_deg, lk)
    te = tau + math.radians(p["eps"])
    thrust = (lift * math.tan(tau) + friction * math.cos(tau) + added) / math.cos(te)
    vertical = lift + thrust * math.sin(te) - friction * math.sin(tau) - p["W"]
    moment = lift / math.cos(tau) * (lp - p["lcg"]) + friction * (zf - p["vcg"]) + thrust * p["f"]
    return vertical, moment, thrust * math.cos(te)


def _lambda_at(p, V, tau_deg, hidden, guess=None):
    """Mean wetted length-beam ratio that carries the weight at trim tau (None if none): the
    vertical balance is negative for a short wetted length and positive for a long one; bracket
    its first sign change by steps of 1.25 from a small lambda (or around ``guess``), then brentq."""
    def g(lam):
        return _forces(p, V, tau_deg, lam, hidden)[0]

    lo = LAM_MIN
    if guess is not None and g(guess / 1.25) < 0:
        lo = guess / 1.25
    g_lo = g(lo)
    if not g_lo < 0:
        return None
    while lo < LAM_MAX:
        hi = lo * 1.25
        g_hi = g(hi)
        if g_hi >= 0:
            return brentq(g, lo, hi, xtol=1e-13, rtol=1e-13, maxiter=200)
        lo = hi
    return None


def _planing_resistance(p, V, hidden) -> float:
    """Resistance at the running trim: the first bow-up to bow-down root of the pitch moment,
    scanned from 0.5 deg in steps of 0.5 deg and refined by brentq."""
    state = {"lam": None}

    def moment(tau):
        lam = _lambda_at(p, V, tau, hidden, state["lam"])
        if lam is None:
            return math.nan
        state["lam"] = lam
        return _forces(p, V, tau, lam, hidden)[1]

    prev_t, prev_m = None, math.nan
    for t in TRIM_GRID:
        m = moment(float(t))
        if prev_t is not None and math.isfinite(prev_m) and math.isfinite(m) and prev_m > 0 >= m:
            tau = brentq(moment, prev_t, float(t), xtol=1e-12, rtol=1e-14, maxiter=200)
            lam = _lambda_at(p, V, tau, hidden, state["lam"])
            return _forces(p, V, tau, lam, hidden)[2]
        prev_t, prev_m = float(t), m
    raise InputError("truth", f"no planing equilibrium at {V:.4g} m/s")


def _preplaning_resistance(craft, p, V) -> float:
    """Mercier & Savitsky (1973) at Fn_vol 1.0-1.9 with the friction scaling to size; NaN outside
    or where the regression gives R/Delta <= 0."""
    vol = craft.displacement_kg / p["rho"]
    fn = V / math.sqrt(G * vol ** (1.0 / 3.0))
    table = MERCIER_SAVITSKY_1973
    fns = np.asarray(table.fn_volume)
    if not fns[0] - 1e-12 <= fn <= fns[-1] + 1e-12:
        return math.nan
    area_x = craft.max_section_area_m2 or craft.chine_beam_m**2 * math.tan(math.radians(craft.deadrise_deg)) / 4
    x = vol ** (1.0 / 3.0) / craft.length_m
    u = math.sqrt(2.0 * craft.half_entrance_angle_deg)
    w = craft.transom_area_m2 / area_x
    z = vol / craft.chine_beam_m**3
    terms = np.array([1.0, x, u, w, x * z, x * u, x * w, z * u, z * w, w * w, x * w * w, z * x * x, u * w * w,
                      w * u * u])
    coeff = np.array([np.interp(fn, fns, col) for col in np.asarray(table.coefficients).T])
    r_delta = float(coeff @ terms)
    if r_delta <= 0:
        return math.nan
    vol_ref = 100_000 / 64.0 * _FT**3
    nu_ref = 1.2817e-5 * _FT**2
    re_act = V * craft.length_m / p["nu"]
    v_ref = fn * math.sqrt(G * vol_ref ** (1.0 / 3.0))
    re_ref = v_ref * (vol_ref ** (1.0 / 3.0) / x) / nu_ref
    r_delta += (_ittc57(re_act) - _ittc57(re_ref)) * fn * fn * craft.static_wetted_area_m2 / (2 * vol ** (2 / 3))
    return r_delta * craft.displacement_kg * G


def speeds_from(conditions: dict, craft, rho: float) -> np.ndarray:
    if conditions.get("speeds_mps") is not None:
        try:
            v = np.asarray(conditions["speeds_mps"], dtype=float)
        except (TypeError, ValueError):
            v = np.zeros(0)
        if v.ndim != 1 or v.size < 3 or v.size > 500 or not np.all(np.isfinite(v) & (v > 0)):
            raise InputError("conditions.speeds_mps", "give 3 to 500 positive speeds [m/s]")
        return np.sort(v)
    rng = conditions.get("froude_volume_range") or DEFAULT_FN_RANGE
    try:
        lo, hi = (float(a) for a in rng)
    except (TypeError, ValueError):
        raise InputError("conditions.froude_volume_range", "give [low, high] volume Froude numbers") from None
    if not (0 < lo < hi and math.isfinite(hi)):
        raise InputError("conditions.froude_volume_range", "need 0 < low < high")
    n = conditions.get("n_speeds", DEFAULT_N)
    if isinstance(n, bool) or not isinstance(n, (int, float)) or n != int(n) or not 3 <= n <= 500:
        raise InputError("conditions.n_speeds", "must be a whole number from 3 to 500")
    n = int(n)
    scale = math.sqrt(G * (craft.displacement_kg / rho) ** (1.0 / 3.0))
    return np.linspace(lo, hi, n) * scale


def truth(hull, conditions: dict, hidden: dict) -> Measurement:
    craft, water, _ = craft_from_conditions(hull, conditions)
    rho, nu = (RHO_SEA, NU_SEA) if water == "sea" else (RHO_FRESH, NU_FRESH)
    cda = hidden.get("resistance.air_drag", {}).get("cda_m2", 0.0)
    app = hidden.get("resistance.appendage_drag", {}).get("app_area_m2", 0.0)
    length = craft.length_m

    def added(V):  # air and appendage drag [N]
        return 0.5 * RHO_AIR * cda * V * V + 0.5 * rho * V * V * app * _ittc57(V * length / nu)

    p = {"b": craft.chine_beam_m, "beta": craft.deadrise_deg, "rho": rho, "nu": nu, "W": craft.displacement_kg * G,
         "lcg": craft.lcg_m, "vcg": craft.vcg_m, "eps": craft.thrust_angle_deg, "f": craft.thrust_offset_m,
         "added": added, "dcf": hidden.get("resistance.roughness_allowance", {}).get("delta_cf", 0.0)}
    v = speeds_from(conditions, craft, rho)
    r = np.empty(v.size)
    dcf = hidden.get("resistance.roughness_allowance", {}).get("delta_cf", 0.0)
    for i, V in enumerate(v):
        pre = math.nan
        if "resistance.preplaning" in hidden:
            if craft.transom_area_m2 is None or craft.half_entrance_angle_deg is None \
                    or craft.static_wetted_area_m2 is None:
                raise InputError("hidden.resistance.preplaning", "the craft has no hull particulars for it")
            pre = _preplaning_resistance(craft, p, V)
        if math.isfinite(pre):
            r[i] = pre + added(V) + dcf * 0.5 * rho * V * V * craft.static_wetted_area_m2
        else:
            r[i] = _planing_resistance(p, V, hidden)
    return Measurement("resistance", "speed_mps", "resistance_N", v, r)
