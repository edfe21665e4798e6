"""Roll damping by Ikeda's component method (Ikeda, Himeno & Tanaka 1978; Himeno 1981,
"Prediction of ship roll damping - state of the art", Univ. Michigan NAME rep. 239; as collected
in ITTC RP 7.5-02-07-04.5, 2011).

B44 = B_F + B_E + B_L + B_W + B_BK, each a *linear-equivalent* damping [N m s/rad] at roll
amplitude ``phi_a`` [rad] and (encounter) roll frequency ``omega`` [rad/s], about the centre of
gravity G, at forward speed U [m/s]:

* friction (Kato 1958; Ikeda's speed factor): B_F0 = 4/(3 pi) rho S_f r_f^3 phi_a w C_f with
  C_f = 1.328 Rn^-1/2 + 0.014 Rn^-0.114, Rn = 0.512 (r_f phi_a)^2 w / nu,
  r_f = [(0.887 + 0.145 Cb) S_f/L - 2 OG]/pi;  B_F = B_F0 (1 + 4.1 U/(w L)). Evaluated in the
  algebraically identical, phi_a -> 0 safe form 0.787 rho S_f r_f^2 sqrt(w nu)
  [1 + 0.00814 (r_f^2 phi_a^2 w/nu)^0.386] (Falzarano, Somayajula & Seah 2015, OSE 5(2)).
  S_f is the hull's wetted surface from the hydrostatics (Ikeda's L(1.7d + Cb B) is the fallback).
* eddy (Ikeda 1978, naked hull, per Lewis section; Himeno 1981 eqs.): B'_E0 = 4/(3 pi) rho d^4
  w phi_a C_R with C_R = (r_max/d)^2 C_P [(1 - f1 R/d)(1 - OG/d - f1 R/d) + f2 (H0 - f1 R/d)^2],
  C_P = 0.5 [0.87 e^-gamma - 4 e^(-0.187 gamma) + 3], f1, f2, f3, gamma as in Ikeda; integrated
  along the hull; speed factor B_E/B_E0 = (0.04 K)^2/((0.04 K)^2 + 1), K = w L/U.
* hull lift (Ikeda 1978): B_L = rho/2 S_L U k_N l_o l_R [1 - 1.4 OG/l_R + 0.7 OG^2/(l_o l_R)],
  S_L = L d, k_N = 2 pi d/L + kappa (4.1 B/L - 0.045), kappa = 0 (Cm <= 0.92), 0.1
  (Cm <= 0.97), 0.3 (above), l_o = 0.3 d, l_R = 0.5 d.
* wave (potential): B_W0 from the strip sections (roll damping about G, integrated), times
  Ikeda's speed factor B_W/B_W0 = 0.5 [A2 + 1 + (A2 - 1) tanh(20 (Omega - 0.3))
  + (2 A1 - A2 - 1) exp(-150 (Omega - 0.25)^2)], Omega = w U/g, xi = w^2 d/g,
  A1 = 1 + xi^-1.2 e^-2xi, A2 = 0.5 + xi^-1 e^-2xi (equals 1 at U = 0).
* bilge keels (Ikeda 1978, per unit length over the keel length): normal force
  B'_N = 8/(3 pi) rho r^3 w phi_a b_BK f^2 C_D, C_D = 22.5 b_BK/(pi r phi_a f) + 2.4,
  f = 1 + 0.3 exp(-160 (1 - sigma)); hull pressure B'_H = 4/(3 pi) rho r^2 d^2 w phi_a f^2
  (-A C_p- + B C_p+), C_p+ = 1.2, C_p- = -22.5 b_BK/(pi r f phi_a) - 1.2, A and B from the
  bilge geometry (m1..m8, S0 = 0.3 pi f r phi_a + 1.95 b_BK); r = distance G - bilge keel,
  r = d sqrt((H0 - 0.293 R/d)^2 + (1 - OG/d - 0.293 R/d)^2). The keel lift and keel wave parts
  are not included (small; recorded in ``warnings`` when keels are given at speed).

Conventions: OG = T - KG is the depth of G below the still waterline (positive downward, as in
Ikeda); bilge radius R from Ikeda's formula R = 2 d sqrt(H0 (sigma - 1)/(pi - 4)) (capped at d,
or B/2 for H0 < 1). Non-dimensional damping B^ = B44/(rho V B^2) sqrt(B/(2 g)).

Split for the time domain (issue 5): B1 = B_F + B_W + B_L (linear) and
B2 = (B_E + B_BK) / (8/(3 pi) w phi_a) (quadratic, N m s^2/rad^2), so that
B1 + 8/(3 pi) w phi_a B2 reproduces the total at the amplitude it was computed for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..constants import G, NU_FRESH, NU_SEA
from ..equilibrium import float_upright
from ..hydrostatics import hydrostatics
from ..seakeeping.sections import hull_section_coefficients, immersed_half_section, lewis_form
from ..errors import InputError

__all__ = [
    "BilgeKeels",
    "RollGeometry",
    "IkedaDamping",
    "roll_geometry",
    "ikeda_components",
    "ikeda_damping",
    "nondimensional",
    "friction_damping",
    "lift_damping",
    "eddy_speed_factor",
    "wave_speed_factor",
    "eddy_coefficient",
    "bilge_keel_section",
]

_K83 = 8.0 / (3.0 * math.pi)
_K43 = 4.0 / (3.0 * math.pi)


@dataclass(frozen=True)
class BilgeKeels:
    """A pair of bilge keels: ``length_m`` along the hull, ``height_m`` (breadth b_BK, normal to
    the hull), centred at ``x_center_m`` (hull x; None = mid-length of the stations)."""

    length_m: float
    height_m: float
    x_center_m: float | None = None

    def __post_init__(self) -> None:
        for name in ("length_m", "height_m"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"bilge_keels.{name}", f"must be a positive number of metres, got {v}")


# --------------------------------------------------------------------------------------------
# component formulas (scalars or numpy arrays; SI)


def friction_damping(omega, phi_a, speed, *, rho, nu, S_f, L, Cb, OG):
    """Friction B_F [N m s/rad] (Kato 1958 via Ikeda 1978; speed factor 1 + 4.1 U/(w L))."""
    w = np.asarray(omega, dtype=float)
    r_f = ((0.887 + 0.145 * Cb) * S_f / L - 2.0 * OG) / math.pi
    r_f = max(r_f, 0.0)
    bf0 = 0.787 * rho * S_f * r_f**2 * np.sqrt(w * nu) * (
        1.0 + 0.00814 * (r_f**2 * np.asarray(phi_a) ** 2 * w / nu) ** 0.386)
    return bf0 * (1.0 + 4.1 * speed / (w * L))


def lift_kappa(Cm: float) -> float:
    """Ikeda's kappa(Cm) of the lift slope k_N."""
    return 0.0 if Cm <= 0.92 else (0.1 if Cm <= 0.97 else 0.3)


def lift_damping(speed, *, rho, L, B, d, Cm, OG):
    """Hull lift B_L [N m s/rad] (Ikeda 1978): rho/2 L d U k_N l_o l_R [1 - 1.4 OG/l_R + ...]."""
    k_n = 2 * math.pi * d / L + lift_kappa(Cm) * (4.1 * B / L - 0.045)
    lo, lr = 0.3 * d, 0.5 * d
    return 0.5 * rho * L * d * np.asarray(speed, dtype=float) * k_n * lo * lr * (
        1.0 - 1.4 * OG / lr + 0.7 * OG**2 / (lo * lr))


def eddy_speed_factor(omega, speed, L):
    """Ikeda's B_E/B_E0 = (0.04 K)^2/((0.04 K)^2 + 1), K = w L/U (1 at U = 0)."""
    w = np.asarray(omega, dtype=float)
    if speed <= 0:
        return np.ones_like(w)
    # As 1 / (1 + (U / 0.04 w L)^2): the same value, finite for every U (K^2 overflowed to
    # inf/inf at U ~ 1e-300); w = 0 gives 0 (K = 0).
    with np.errstate(divide="ignore"):
        r = speed / (0.04 * w * L)
    return 1.0 / (1.0 + r * r)


def wave_speed_factor(omega, speed, d, g=G):
    """Ikeda's B_W/B_W0 (ITTC 7.5-02-07-04.5 form, with A2 + 1: equals 1 at U = 0)."""
    w = np.asarray(omega, dtype=float)
    Om = w * speed / g
    xi = w**2 * d / g
    a1 = 1.0 + xi**-1.2 * np.exp(-2 * xi)
    a2 = 0.5 + xi**-1.0 * np.exp(-2 * xi)
    return 0.5 * (a2 + 1.0 + (a2 - 1.0) * np.tanh(20 * (Om - 0.3))
                  + (2 * a1 - a2 - 1.0) * np.exp(-150 * (Om - 0.25) ** 2))


def bilge_radius(B, d, sigma):
    """Ikeda's bilge radius R = 2 d sqrt(H0 (sigma - 1)/(pi - 4)), capped at d (H0 >= 1) or B/2."""
    h0 = B / (2 * d)
    r = 2 * d * math.sqrt(max(h0 * (min(sigma, 0.999) - 1.0) / (math.pi - 4.0), 0.0))
    if h0 >= 1 and r > d:
        r = d
    elif h0 < 1 and r > B / 2:
        r = B / 2
    return r


def eddy_coefficient(B, d, sigma, a1, a3, OG, bilge_radius_m=None):
    """C_R of a Lewis section (Ikeda 1978, naked hull); 0 where the roll axis is too deep.
    ``bilge_radius_m`` overrides Ikeda's area-equivalent estimate (a box with a round bilge of the
    section's sigma); near H0 = 1 C_R falls to 0 as R approaches d, so a known radius matters there."""
    if d <= 0 or B <= 0 or (1.0 - OG / d) <= 0.05:
        return 0.0
    h0 = B / (2 * d)
    M = B / (2 * (1 + a1 + a3))

    def rmax(psi):
        return M * math.hypot((1 + a1) * math.sin(psi) - a3 * math.sin(3 * psi),
                              (1 - a1) * math.cos(psi) + a3 * math.cos(3 * psi))

    psi = 0.0
    if a3 != 0.0:
        c = a1 * (1 + a3) / (4 * a3)
        if abs(c) <= 1.0:
            psi2 = 0.5 * math.acos(c)
            if rmax(psi2) > rmax(0.0):
                psi = psi2
    r_max = rmax(psi)
    A = (-2 * a3 * math.cos(5 * psi) + a1 * (1 - a3) * math.cos(3 * psi)
         + ((6 - 3 * a1) * a3**2 + (a1**2 - 3 * a1) * a3 + a1**2) * math.cos(psi))
    Bc = (-2 * a3 * math.sin(5 * psi) + a1 * (1 - a3) * math.sin(3 * psi)
          + ((6 + 3 * a1) * a3**2 + (3 * a1 + a1**2) * a3 + a1**2) * math.sin(psi))
    H = 1 + a1**2 + 9 * a3**2 + 2 * a1 * (1 - 3 * a3) * math.cos(2 * psi) - 6 * a3 * math.cos(4 * psi)
    f1 = 0.5 * (1 + math.tanh(20 * (sigma - 0.7)))
    f2 = 0.5 * (1 - math.cos(math.pi * sigma)) - 1.5 * (1 - math.exp(-5 * (1 - sigma))) * math.sin(math.pi * sigma) ** 2
    f3 = 1 + 4 * math.exp(-1.65e5 * (1 - sigma) ** 2)
    h0p = h0 / (1 - OG / d)
    sigp = (sigma - OG / d) / (1 - OG / d)
    if sigp <= 0 or H <= 0:
        return 0.0
    gamma = (math.sqrt(math.pi) * f3 * (r_max + 2 * M / H * math.hypot(A, Bc))
             / (2 * d * (1 - OG / d) * math.sqrt(h0p * sigp)))
    cp = 0.5 * (0.87 * math.exp(-gamma) - 4 * math.exp(-0.187 * gamma) + 3)
    R = bilge_radius(B, d, sigma) if bilge_radius_m is None else float(bilge_radius_m)
    cr = (r_max / d) ** 2 * cp * ((1 - f1 * R / d) * (1 - OG / d - f1 * R / d) + f2 * (h0 - f1 * R / d) ** 2)
    return max(cr, 0.0)


def bilge_keel_section(omega, phi_a, *, rho, B, d, sigma, OG, b_bk, bilge_radius_m=None):
    """Bilge-keel damping per unit length (normal-force, hull-pressure) [N m s/rad per m]
    of a section with breadth B, draft d, area coefficient sigma (Ikeda 1978; ITTC 2011).
    ``bilge_radius_m`` overrides Ikeda's bilge-radius estimate."""
    w = np.asarray(omega, dtype=float)
    pa = np.maximum(np.asarray(phi_a, dtype=float), 1e-8)
    h0 = B / (2 * d)
    R = bilge_radius(B, d, sigma) if bilge_radius_m is None else float(bilge_radius_m)
    r = d * math.hypot(h0 - 0.293 * R / d, 1 - OG / d - 0.293 * R / d)
    f = 1 + 0.3 * math.exp(-160 * (1 - sigma))
    cd = 22.5 * b_bk / (math.pi * r * pa * f) + 2.4
    normal = _K83 * rho * r**3 * w * pa * b_bk * f**2 * cd
    m1, m2 = R / d, OG / d
    m3, m4 = 1 - m1 - m2, h0 - m1
    den = (h0 - 0.215 * m1) * (1 - 0.215 * m1)
    m5 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 * h0 + 0.0106) * m1) / den
    m6 = (0.414 * h0 + 0.0651 * m1**2 - (0.382 + 0.0106 * h0) * m1) / den
    s0 = 0.3 * math.pi * f * r * pa + 1.95 * b_bk
    big = s0 > 0.25 * math.pi * R
    m7 = np.where(big, s0 / d - 0.25 * math.pi * m1, 0.0)
    cos_term = np.cos(np.minimum(s0 / R, math.pi / 4)) if R > 0 else np.ones_like(s0)
    m8 = np.where(big, m7 + 0.414 * m1, m7 + math.sqrt(2) * (1 - cos_term) * m1)
    A = (m3 + m4) * m8 - m7**2
    Bc = m4**3 / (3 * (h0 - 0.215 * m1)) + (1 - m1) ** 2 * (2 * m3 - m2) / (6 * (1 - 0.215 * m1)) \
        + m1 * (m3 * m5 + m4 * m6)
    cp_minus = -22.5 * b_bk / (math.pi * r * f * pa) - 1.2
    pressure = _K43 * rho * r**2 * d**2 * w * pa * f**2 * (-A * cp_minus + Bc * 1.2)
    return normal, pressure


def nondimensional(b44, *, rho, volume, beam, g=G):
    """B^ = B44/(rho V B^2) sqrt(B/(2 g))."""
    return np.asarray(b44) / (rho * volume * beam**2) * math.sqrt(beam / (2 * g))


# --------------------------------------------------------------------------------------------
# hull-level geometry and components


@dataclass
class RollGeometry:
    """What Ikeda's method needs of a hull in a loading, computed once (SI)."""

    rho: float
    nu: float
    volume_m3: float
    mass_kg: float
    draft_m: float
    KG_m: float
    OG_m: float  # T - KG, positive when G is below the waterline
    L_m: float  # water-line length
    B_m: float  # water-line breadth
    Cb: float
    Cm: float
    gm_m: float
    wetted_surface_m2: float
    x_m: np.ndarray  # stations
    x_g_m: float
    beam_s: np.ndarray
    draft_s: np.ndarray
    sigma_s: np.ndarray
    cr_s: np.ndarray  # Ikeda eddy C_R per station
    trim_deg: float
    warnings: list[str] = field(default_factory=list)


def roll_geometry(hull, loading) -> RollGeometry:
    """Resolve ``loading`` on ``hull`` (upright, even keel sections at the mean draft)."""
    rho = loading.rho
    nu = NU_SEA if loading.water == "sea" else NU_FRESH
    cond = float_upright(hull, loading)
    T = cond.draft_m
    hs = hydrostatics(hull, T, 0.0, KG_m=loading.KG_fluid_m, rho=rho)
    warn: list[str] = []
    if abs(cond.trim_deg) > 0.5:
        warn.append(f"the hull floats {cond.trim_deg:+.2f} deg out of trim; roll damping uses "
                    "the sections at the mean draft (even keel)")
    KG = loading.KG_fluid_m
    OG = T - KG
    n = len(hull.sections)
    beam, draft, area, cr = (np.zeros(n) for _ in range(4))
    for i, s in enumerate(hull.sections):
        y, z = immersed_half_section(s.y, s.z, T)
        if y.size < 2 or y.max() <= 0:
            continue
        b = 2 * float(y.max())
        d = float(-z.min())
        a = 2 * float(np.trapezoid(y, z))  # z from -d (keel) up to 0
        if b <= 0 or d <= 0 or a <= 0:
            continue
        beam[i], draft[i], area[i] = b, d, a
        lf = lewis_form(b, d, a)
        cr[i] = eddy_coefficient(b, d, min(lf.sigma_used, 0.999), lf.a1, lf.a3, OG)
    sigma = np.divide(area, beam * draft, out=np.zeros(n), where=beam * draft > 0)
    return RollGeometry(
        rho=rho, nu=nu, volume_m3=hs.volume_m3, mass_kg=cond.volume * rho, draft_m=T, KG_m=KG,
        OG_m=OG, L_m=hs.lwl_m, B_m=hs.bwl_m, Cb=hs.cb, Cm=hs.cm, gm_m=hs.gmt_m,
        wetted_surface_m2=hs.wetted_surface_m2, x_m=hull.x, x_g_m=float(cond.g[0]),
        beam_s=beam, draft_s=draft, sigma_s=sigma, cr_s=cr, trim_deg=cond.trim_deg, warnings=warn)


@dataclass
class IkedaDamping:
    """Ikeda components [N m s/rad] over frequency (arrays (n,)), linear-equivalent at the
    roll amplitude(s) ``roll_amplitude_rad``; ``B2`` in N m s^2/rad^2; ``nondim`` holds B^."""

    omega_radps: np.ndarray
    roll_amplitude_rad: np.ndarray
    speed_mps: float
    friction: np.ndarray
    eddy: np.ndarray
    lift: np.ndarray
    wave: np.ndarray
    bilge_keel: np.ndarray
    bilge_keel_normal: np.ndarray
    bilge_keel_pressure: np.ndarray
    total: np.ndarray
    B1: np.ndarray
    B2: np.ndarray
    nondim: dict
    warnings: list[str] = field(default_factory=list)

    @property
    def viscous(self) -> np.ndarray:
        """Everything but the (potential) wave part."""
        return self.friction + self.eddy + self.lift + self.bilge_keel


def _validity(geom: RollGeometry, omega, bk: BilgeKeels | None) -> list[str]:
    """Ikeda's data ranges, as tabulated for the simplified method (Kawahara et al. 2011),
    which was fitted to computations by the full method on its series of cargo-ship forms."""
    w = []
    B, d = geom.B_m, geom.draft_m

    def rng(name, v, lo, hi):
        if not (lo <= v <= hi):
            w.append(f"Ikeda validity: {name} = {v:.3g} outside {lo:g}-{hi:g} (Kawahara et al. "
                     "2011 data range); the roll damping is extrapolated")

    rng("Cb", geom.Cb, 0.5, 0.85)
    rng("B/d", B / d, 2.5, 4.5)
    rng("OG/d", geom.OG_m / d, -1.5, 0.2)
    rng("Cm", geom.Cm, 0.9, 0.99)
    wh = np.max(np.asarray(omega)) * math.sqrt(B / (2 * G))
    if wh > 1.0:
        w.append(f"Ikeda validity: non-dimensional frequency w^ = w sqrt(B/2g) up to {wh:.3g} > 1")
    if bk is not None:
        rng("b_BK/B", bk.height_m / B, 0.01, 0.06)
        rng("l_BK/L", bk.length_m / geom.L_m, 0.05, 0.4)
    return w


def ikeda_components(geom: RollGeometry, omegas_radps, roll_amplitude_rad, speed_mps: float = 0.0,
                     *, wave_b44_zero_speed=None, bilge_keels: BilgeKeels | None = None
                     ) -> IkedaDamping:
    """Ikeda's components for ``geom`` at frequencies ``omegas_radps`` (encounter, rad/s) and
    roll amplitudes ``roll_amplitude_rad`` (scalar or same shape). ``wave_b44_zero_speed``:
    potential roll damping about G at U = 0 [N m s/rad] per frequency (None: 0, wave part off)."""
    w = np.atleast_1d(np.asarray(omegas_radps, dtype=float))
    if np.any(~np.isfinite(w)) or np.any(w <= 0):
        raise InputError("omegas_radps", "roll frequencies must be positive")
    pa = np.broadcast_to(np.asarray(roll_amplitude_rad, dtype=float), w.shape).copy()
    if np.any(pa < 0) or np.any(~np.isfinite(pa)):
        raise InputError("roll_amplitude_rad", "must be >= 0")
    U = float(speed_mps)
    if not (math.isfinite(U) and U >= 0):
        raise InputError("speed_mps", f"must be >= 0, got {speed_mps}")
    rho, L, d, OG = geom.rho, geom.L_m, geom.draft_m, geom.OG_m
    warn = list(geom.warnings) + _validity(geom, w, bilge_keels)

    bf = friction_damping(w, pa, U, rho=rho, nu=geom.nu, S_f=geom.wetted_surface_m2, L=L,
                          Cb=geom.Cb, OG=OG)
    be0_per_len = _K43 * rho * geom.draft_s[:, None] ** 4 * geom.cr_s[:, None] * (w * pa)[None]
    be = np.trapezoid(be0_per_len, geom.x_m, axis=0) * eddy_speed_factor(w, U, L)
    bl = lift_damping(U, rho=rho, L=L, B=geom.B_m, d=d, Cm=geom.Cm, OG=OG) * np.ones_like(w)
    if wave_b44_zero_speed is None:
        bw = np.zeros_like(w)
    else:
        bw = np.asarray(wave_b44_zero_speed, dtype=float) * wave_speed_factor(w, U, d)
        if U > 0 and np.any(wave_speed_factor(w, U, d) > 5):
            warn.append("Ikeda wave-damping speed factor exceeds 5 at some frequencies "
                        "(w U/g near 0.25, small w^2 d/g): check the wave component")
    bkn = np.zeros_like(w)
    bkh = np.zeros_like(w)
    if bilge_keels is not None:
        xs = geom.x_m
        xc = 0.5 * (xs[0] + xs[-1]) if bilge_keels.x_center_m is None else bilge_keels.x_center_m
        x0, x1 = xc - bilge_keels.length_m / 2, xc + bilge_keels.length_m / 2
        if x0 < xs[0] or x1 > xs[-1]:
            raise InputError("bilge_keels.length_m", "the keels extend beyond the hull stations")
        xq = np.linspace(x0, x1, 41)
        nq = np.zeros((xq.size, w.size))
        hq = np.zeros((xq.size, w.size))
        for j, xj in enumerate(xq):
            b = float(np.interp(xj, xs, geom.beam_s))
            dd = float(np.interp(xj, xs, geom.draft_s))
            sg = float(np.interp(xj, xs, geom.sigma_s))
            if b <= 0 or dd <= 0 or sg <= 0:
                continue
            nq[j], hq[j] = bilge_keel_section(w, pa, rho=rho, B=b, d=dd, sigma=min(sg, 0.999),
                                              OG=OG, b_bk=bilge_keels.height_m)
        bkn = np.trapezoid(nq, xq, axis=0)
        bkh = np.trapezoid(hq, xq, axis=0)
        if U > 0:
            warn.append("bilge keels at speed: the keel lift and keel wave parts of Ikeda's "
                        "method are not included (conservative)")
    bbk = bkn + bkh
    total = bf + be + bl + bw + bbk
    b1 = bf + bw + bl
    b2 = (be + bbk) / (_K83 * w * np.maximum(pa, 1e-4))
    nd = {k: nondimensional(v, rho=rho, volume=geom.volume_m3, beam=geom.B_m)
          for k, v in (("friction", bf), ("eddy", be), ("lift", bl), ("wave", bw),
                       ("bilge_keel", bbk), ("total", total))}
    return IkedaDamping(w, pa, U, bf, be, bl, bw, bbk, bkn, bkh, total, b1, b2, nd, warn)


def potential_roll_damping(hull, geom: RollGeometry, omegas_radps):
    """(A44, B44, sections) about G from the strip sections at ``omegas_radps`` (sway fixed)."""
    sec = hull_section_coefficients(hull, geom.draft_m, omegas_radps, rho=geom.rho, g=G)
    zr = geom.KG_m - geom.draft_m  # height of G above the waterline
    a44 = sec.a44 + 2 * zr * sec.a24 + zr**2 * sec.a22  # transfer O -> G (seakeeping.roll._transfer)
    b44 = sec.b44 + 2 * zr * sec.b24 + zr**2 * sec.b22
    return (np.trapezoid(a44, geom.x_m, axis=0), np.trapezoid(b44, geom.x_m, axis=0), sec)


def ikeda_damping(hull, loading, omegas_radps, roll_amplitude_rad, speed_mps: float = 0.0, *,
                  bilge_keels: BilgeKeels | None = None, wave: bool = True) -> IkedaDamping:
    """Ikeda roll damping of ``hull`` in ``loading`` (about G) at roll frequencies
    ``omegas_radps`` [rad/s], amplitude ``roll_amplitude_rad`` [rad] and speed [m/s]; the wave
    part from the strip sections (``wave=False`` leaves it out). See the module docstring."""
    geom = roll_geometry(hull, loading)
    w = np.atleast_1d(np.asarray(omegas_radps, dtype=float))
    bw0 = potential_roll_damping(hull, geom, w)[1] if wave else None
    return ikeda_components(geom, w, roll_amplitude_rad, speed_mps, wave_b44_zero_speed=bw0,
                            bilge_keels=bilge_keels)
