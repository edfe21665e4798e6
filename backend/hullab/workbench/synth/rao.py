"""Truth simulator for RAO measurements (heave, pitch, roll), independent of the diagnosed model.

What is shared with the model, and why: the hull's hydrostatics (:func:`hydrostatics`,
:func:`float_upright`) and its 2D sectional added mass and damping
(:func:`hull_section_coefficients`, solved here directly at the measured frequencies, where the
model interpolates a PCHIP table), with the transfer of the sway-roll coefficients from the
waterline point to G (:func:`hullab.physics.seakeeping.roll._transfer`) and Ikeda's empirical
eddy coefficient C_R per station (:func:`roll_geometry`). These are the hull's hydrodynamic
"data base", as the GZ curve is for roll decay. Everything else is written again here:

* **Excitation.** Froude-Krylov sectional forces by the divergence theorem: the pressure of the
  incident wave p = rho g e^{kz} e^{-i k_y y} is integrated over the immersed *area* of each
  section (its gradient, with the waterline closing term), by Duffy-collapsed Gauss-Legendre
  quadrature on a fan of triangles - not over the contour as the model does. Diffraction from
  the relative-motion (slender-body) force of the sectional momentum.
* **Radiation with forward speed.** The sectional force is the substantial derivative
  f = -(i w_e - U d/dx)[(a + b/(i w_e)) V] of the sectional momentum, V the vertical velocity of
  the section relative to the water (V = i w_e (eta3 - x eta5) + U eta5 for the body, minus the
  incident wave's), integrated over the hull by parts with no end terms (Salvesen, Tuck &
  Faltinsen 1970, section 3). The heave-pitch matrices are built numerically from this operator
  for unit motions (the model uses STF's closed-form A35 ... B55); the pitch stiffness is the
  exact one about G, C55 = rho g V GM_L + C35^2/C33 (GM_L about the centre of flotation, moved
  to G by the parallel-axis term rho g A_wp x_F^2, which the model's C55 = rho g V GM_L leaves
  out: 1.1 % for the containership, 0 for fore-aft symmetric hulls). In sway-roll the
  U d/dx part integrates to end terms only, so there are no speed terms there; Ikeda's
  wave-damping speed factor on B44 is written out again.
* **Viscous roll damping** as time-domain damping moments of the roll rate p(t), each scaled by
  ``viscous_scale``: Kato's skin friction split into its laminar part (Stokes layer, linear in p)
  and its turbulent part (a power law c |p|^0.772 p whose describing function is Kato's
  0.014 Rn^-0.114 term), with Ikeda's speed factor 1 + 4.1 U/(w L); eddy making as a quadratic
  moment c |p| p with c = int rho d^4 C_R / 2 dx and Ikeda's eddy speed factor; hull lift at
  speed (linear, Ikeda 1978, written out again). The periodic steady state in regular waves is
  found by harmonic balance with the 1st, 3rd and 5th harmonics (collocation on 64 points per
  period, scipy ``root``), the moments evaluated in the time domain - not by the model's
  equivalent linearisation at the response amplitude. Constant (encounter-frequency)
  coefficients are used for the higher harmonics, as a constant-coefficient time-domain
  simulation would. Bilge keels are not simulated.
* **Roll added inertia** (``a44_scale``): the integrated A44 about G multiplied before the
  equations of motion are assembled.

Conventions as the model: time factor e^{i w_e t}; x forward from G; heave up; pitch bow down;
roll starboard down (y to port); heading 180 deg = head seas, 90 deg = waves from starboard.
The forward-speed effect is the truth at the stated speed; without it the truth is the
zero-speed physics at the wave frequency (the base of iteration 0), whatever ``speed_mps``
says. RAOs: heave |eta3|/zeta_a [m/m]; pitch and roll |eta|/(k zeta_a) [rad/rad].

Conditions: ``mode`` (heave | pitch | roll), ``loading`` (kxx_m for roll, kyy_m for heave and
pitch), ``speed_mps`` (0), ``heading_deg`` (180 heave/pitch, 90 roll), ``wave_height_m``
(constant over frequency; default L/100) or ``wave_steepness`` (H/lambda), and the frequency
grid ``omega_min_radps``, ``omega_max_radps``, ``n_omega`` (40; default range: roll 0.45-1.5
sqrt(C44/I44), heave and pitch lambda/L from 3 to 0.4).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from scipy.optimize import root
from scipy.special import gamma

from ...physics.constants import G, NU_FRESH, NU_SEA
from ...physics.equilibrium import float_upright
from ...physics.hydrostatics import hydrostatics
from ...physics.roll.ikeda import roll_geometry
from ...physics.seakeeping.roll import _transfer
from ...physics.seakeeping.sections import hull_section_coefficients
from ..condition_docs import number_doc
from ..kinds.roll_decay import loading_from
from ..model import Measurement
from ...physics.errors import InputError

#: The truth simulator's own condition keys (validation.conditions.synth_keys).
CONDITION_DOCS = {
    "omega_min_radps": number_doc("rad/s", "lowest wave frequency; default roll 0.45 sqrt(C44/I44), heave and "
                                           "pitch lambda = 3 L", lower=0.0, lower_strict=True),
    "omega_max_radps": number_doc("rad/s", "highest wave frequency; default roll 1.5 sqrt(C44/I44), heave and "
                                           "pitch lambda = 0.4 L", lower=0.0, lower_strict=True),
    "n_omega": number_doc("-", "number of equally spaced wave frequencies; default 40", lower=5.0, upper=400.0),
}

_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
_GL_X, _GL_W = 0.5 * (_GL_X + 1.0), 0.5 * _GL_W
TURBULENT_EXPONENT = 0.772  # 1 - 2 x 0.114: Kato's turbulent C_f ~ Rn^-0.114, Rn ~ phi_a^2
HARMONICS = (1, 3, 5)
N_COLLOCATION = 64


# ----------------------------------------------------------------------------------- geometry


def _wetted_half(section, draft: float) -> tuple[np.ndarray, np.ndarray]:
    """Port half-contour keel -> waterline, z from the waterline (<= 0), with the keel point on
    the centreline; empty if nothing is immersed."""
    y, z = np.asarray(section.y, float), np.asarray(section.z, float)
    if z[0] >= draft:
        return np.empty(0), np.empty(0)
    pts = [(y[0], z[0])]
    for i in range(1, len(z)):
        if z[i] < draft:
            pts.append((y[i], z[i]))
            continue
        t = (draft - z[i - 1]) / (z[i] - z[i - 1]) if z[i] != z[i - 1] else 1.0
        pts.append((y[i - 1] + t * (y[i] - y[i - 1]), draft))
        break
    else:
        pts.append((y[-1], draft))  # wall-sided above the last offset
    if pts[0][0] > 0:
        pts.insert(0, (0.0, pts[0][1]))
    a = np.array(pts)
    return a[:, 0], a[:, 1] - draft


def _area_rule(yc: np.ndarray, zc: np.ndarray):
    """Quadrature points and signed weights over the port half-area bounded by the contour,
    the centreline and the waterline: a fan of triangles from the waterline centre O, each
    mapped from the unit square (Duffy) with 8 x 8 Gauss-Legendre points."""
    if yc.size < 2:
        return np.empty(0), np.empty(0), np.empty(0)
    ys, zs, ws = [], [], []
    u, v = np.meshgrid(_GL_X, _GL_X, indexing="ij")
    wuv = np.outer(_GL_W, _GL_W)
    for i in range(yc.size - 1):
        ay, az, by, bz = yc[i], zc[i], yc[i + 1], zc[i + 1]
        det = ay * bz - az * by  # (A - O) x (B - O)
        if det == 0.0:
            continue
        py = u * (ay + v * (by - ay))
        pz = u * (az + v * (bz - az))
        ys.append(py.ravel())
        zs.append(pz.ravel())
        ws.append((wuv * u * det).ravel())
    if not ys:
        return np.empty(0), np.empty(0), np.empty(0)
    w = np.concatenate(ws)
    # the contour runs keel -> waterline: the fan's signed area has one sign for the whole
    # half-section (negative parts, e.g. a re-entrant bulb, keep their relative sign)
    return np.concatenate(ys), np.concatenate(zs), (w if w.sum() > 0 else -w)


class _Hull:
    """The truth's view of the hull: hydrostatics, sections and their area quadrature."""

    def __init__(self, hull, loading):
        cond = float_upright(hull, loading)
        self.T = cond.draft_m
        self.rho = loading.rho
        self.nu = NU_SEA if loading.water == "sea" else NU_FRESH
        hs = hydrostatics(hull, self.T, 0.0, KG_m=loading.KG_fluid_m, rho=self.rho)
        self.hs = hs
        self.mass = cond.volume * self.rho
        self.volume = cond.volume
        self.KG = loading.KG_fluid_m
        self.x_hull = np.asarray(hull.x, float)
        self.x = self.x_hull - cond.g[0]  # from G, forward +
        self.z_g = self.KG - self.T  # height of G above the waterline
        self.rules, half_b, drafts = [], [], []
        for s in hull.sections:
            yc, zc = _wetted_half(s, self.T)
            self.rules.append(_area_rule(yc, zc))
            half_b.append(float(yc[-1]) if yc.size else 0.0)
            drafts.append(-float(zc.min()) if zc.size else 0.0)
        self.half_b, self.drafts = np.array(half_b), np.array(drafts)

    def integrate(self, f):
        return np.trapezoid(f, self.x_hull, axis=0)

    def froude_krylov(self, k: np.ndarray, ky: np.ndarray):
        """Sectional FK sway force, heave force and roll moment about G per unit wave amplitude
        (n_stations, n_w), by the divergence theorem over the immersed area:
        F = -int_A grad p dA + e_z int_wl p dy,  M = -int_A (y dp/dz - (z - z_G) dp/dy) dA
        + int_wl p y dy, p = rho g e^{kz} e^{-i k_y y}."""
        n, m = len(self.rules), k.size
        f2, f3, f4 = (np.zeros((n, m), complex) for _ in range(3))
        rg = self.rho * G
        for i, (yq, zq, wq) in enumerate(self.rules):
            if wq.size == 0:
                continue
            hb = self.half_b[i]
            ez = np.exp(np.outer(zq, k))
            for side in (1.0, -1.0):
                y = side * yq
                p = rg * ez * np.exp(-1j * np.outer(y, ky))  # (q, w)
                dpdz = p * k[None, :]
                dpdy = -1j * ky[None, :] * p
                f2[i] -= (wq[:, None] * dpdy).sum(0)
                f3[i] -= (wq[:, None] * dpdz).sum(0)
                f4[i] -= (wq[:, None] * (y[:, None] * dpdz - (zq - self.z_g)[:, None] * dpdy)).sum(0)
            # waterline closing terms, exact: int_{-hb}^{hb} e^{-i ky y} dy and int_{-hb}^{hb} y e^{-i ky y} dy
            kyh = ky * hb
            with np.errstate(invalid="ignore", divide="ignore"):
                wl0 = np.where(np.abs(kyh) > 1e-8, 2 * np.sin(kyh) / np.where(ky != 0, ky, 1.0), 2 * hb)
                wl1 = np.where(np.abs(kyh) > 1e-6,
                               2j * (hb * np.cos(kyh) / np.where(ky != 0, ky, 1.0)
                                     - np.sin(kyh) / np.where(ky != 0, ky, 1.0) ** 2),
                               -2j * ky * hb**3 / 3.0)
            f3[i] += rg * wl0
            f4[i] += rg * wl1
        return f2, f3, f4

    def depth_factors(self, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(vertical, horizontal) mean decay of the incident flow over each section:
        1 - (k/b) int_A e^{kz} dA  (= (1/b) int e^{kz} dy along the contour) and
        (1 - e^{-kd})/(kd) over the section's draft d."""
        n = len(self.rules)
        dv, dh = np.zeros((n, k.size)), np.zeros((n, k.size))
        for i, (_, zq, wq) in enumerate(self.rules):
            if wq.size == 0 or self.half_b[i] <= 0:
                continue
            b = 2 * self.half_b[i]
            dv[i] = 1.0 - k / b * 2 * (wq[:, None] * np.exp(np.outer(zq, k))).sum(0)
            kd = k * self.drafts[i]
            dh[i] = np.where(kd > 1e-9, -np.expm1(-kd) / np.where(kd > 1e-9, kd, 1.0), 1.0)
        return dv, dh


def _sinc(u):
    return np.sinc(np.asarray(u) / np.pi)


# ----------------------------------------------------------------------------- conditions


def _settings(hull, conditions: dict):
    loading = loading_from(conditions)
    mode = conditions.get("mode")
    if mode not in ("heave", "pitch", "roll"):
        raise InputError("conditions.mode", "required, heave | pitch | roll")
    if mode == "roll" and loading.kxx_m is None:
        raise InputError("conditions.loading.kxx_m", "required for roll RAOs")
    if mode != "roll" and loading.kyy_m is None:
        raise InputError("conditions.loading.kyy_m", "required for heave and pitch RAOs")
    U = float(conditions.get("speed_mps", 0.0) or 0.0)
    heading = float(conditions.get("heading_deg", 90.0 if mode == "roll" else 180.0))
    if not (math.isfinite(U) and U >= 0):
        raise InputError("conditions.speed_mps", "must be >= 0")
    return loading, mode, U, heading


def _wave_amplitude(conditions: dict, k: np.ndarray, L: float) -> np.ndarray:
    if conditions.get("wave_steepness") is not None:
        s = float(conditions["wave_steepness"])
        return np.full(k.shape, 0.5 * s) * (2 * np.pi / k)
    h = float(conditions.get("wave_height_m", L / 100.0))
    return np.full(k.shape, 0.5 * h)


# -------------------------------------------------------------------------------- heave/pitch


def _heave_pitch(th: _Hull, sec, omega, U, beta, kyy):
    """Heave [m/m] and pitch [rad/m] per wave amplitude (complex), operator-form strip theory."""
    k = omega**2 / G
    we = omega - k * U * math.cos(beta)
    a, b = np.nan_to_num(sec.a33, posinf=0.0), sec.b33
    x = th.x[:, None]
    beam = 2 * th.half_b
    rg = th.rho * G
    iw = 1j * we

    def radiation(V):  # sectional momentum (a + b/(i we)) V -> (F3, F5) of -(i we - U d/dx)[...]
        h = iw * a + b
        F3 = -th.integrate(h * V)
        F5 = th.integrate(x * h * V) + U * th.integrate((a + b / iw) * V)
        return F3, F5

    R33, R53 = radiation(np.broadcast_to(iw, a.shape))
    R35, R55 = radiation(-iw * x + U)
    C33 = rg * th.integrate(beam)
    C35 = -rg * th.integrate(th.x * beam)
    # exact pitch stiffness about G: rho g V GM_L about the centre of flotation F, moved to G by
    # the parallel-axis term rho g A_wp x_F^2 = C35^2 / C33 (so that C55 - C35^2/C33 = rho g V GM_L)
    C55 = rg * th.volume * th.hs.gml_m + C35**2 / C33
    M, I55 = th.mass, th.mass * kyy**2
    ky = k * math.sin(beta)
    _, f3, _ = th.froude_krylov(k, ky)
    dv, _ = th.depth_factors(k)
    phase = np.exp(-1j * np.outer(th.x, k) * math.cos(beta))
    w_inc = 1j * omega * dv * _sinc(np.outer(th.half_b, ky)) * phase  # vertical water velocity / zeta_a
    h_d = (iw * a + b) * w_inc
    F3 = th.integrate(f3 * phase) + th.integrate(h_d)
    F5 = -th.integrate(x * f3 * phase) - th.integrate(x * h_d) - U * th.integrate((a + b / iw) * w_inc)
    out = np.empty((2, omega.size), complex)
    for j in range(omega.size):
        Z = np.array([[-we[j]**2 * M - R33[j] + C33, -R35[j] + C35],
                      [-R53[j] + C35, -we[j]**2 * I55 - R55[j] + C55]])
        out[:, j] = np.linalg.solve(Z, [F3[j], F5[j]])
    return out[0], out[1]


# ------------------------------------------------------------------------------------- roll


def _wave_speed_factor(w, U, d):
    """Ikeda's B_W/B_W0 for the potential roll damping at speed (ITTC 7.5-02-07-04.5)."""
    if U <= 0:
        return np.ones_like(w)
    xi = w**2 * d / G
    om = w * U / G
    A1 = 1 + xi**-1.2 * np.exp(-2 * xi)
    A2 = 0.5 + np.exp(-2 * xi) / xi
    return 0.5 * ((A2 + 1) + (A2 - 1) * np.tanh(20 * (om - 0.3)) + (2 * A1 - A2 - 1) * np.exp(-150 * (om - 0.25)**2))


def _lift_b44(rho, L, B, d, Cm, OG, U):
    """Ikeda's hull-lift roll damping [N m s/rad]: the hull as a low-aspect-ratio wing."""
    kappa = 0.3 if Cm > 0.97 else (0.1 if Cm > 0.92 else 0.0)
    k_n = 2 * math.pi * d / L + kappa * (4.1 * B / L - 0.045)
    l_o, l_r = 0.3 * d, 0.5 * d
    return 0.5 * rho * L * d * U * k_n * l_o * l_r * (1 - 1.4 * OG / l_r + 0.7 * OG**2 / (l_o * l_r))


def _describing(n: float) -> float:
    """First-harmonic gain of |p|^n p for p = P sin(wt): (1/pi P) int |p|^n p sin = kappa P^n."""
    return 2 / math.sqrt(math.pi) * gamma((n + 3) / 2) / gamma(n / 2 + 2)


class _Viscous:
    """Ikeda's viscous damping as damping moments of the roll rate p [N m]: linear (laminar
    friction, lift), power-law turbulent friction, quadratic eddy making."""

    def __init__(self, th: _Hull, geom, we: float, U: float):
        hs, rho, nu = th.hs, th.rho, th.nu
        L, Cb = hs.lwl_m, hs.cb
        OG = th.T - th.KG
        S = hs.wetted_surface_m2
        r = max(((0.887 + 0.145 * Cb) * S / L - 2 * OG) / math.pi, 0.0)
        speed_f = 1 + 4.1 * U / (we * L)

        def kato(phi_a, cf):  # Kato (1958): B_F0 = 4/(3 pi) rho S r^3 phi_a w C_f
            return 4 / (3 * math.pi) * rho * S * r**3 * phi_a * we * cf

        rn1 = 0.512 * r**2 * we / nu  # Reynolds number at phi_a = 1 rad
        self.linear = kato(1.0, 1.328 * rn1**-0.5) * speed_f  # laminar: amplitude-independent
        n = TURBULENT_EXPONENT
        self.turb = kato(1.0, 0.014 * rn1**-0.114) * speed_f / (_describing(n) * we**n)
        self.n = n
        kk = 0.04 * we * L / U if U > 0 else math.inf
        eddy_f = kk**2 / (kk**2 + 1) if U > 0 else 1.0
        self.quad = float(np.trapezoid(0.5 * rho * geom.draft_s**4 * geom.cr_s, geom.x_m)) * eddy_f
        if U > 0:
            self.linear += _lift_b44(rho, L, hs.bwl_m, th.T, hs.cm, OG, U)

    def moment(self, p: np.ndarray) -> np.ndarray:
        ap = np.abs(p)
        return -(self.linear * p + self.turb * ap**self.n * p + self.quad * ap * p)


def _roll(th: _Hull, geom, sec, omega, U, beta, kxx, zeta_a, scale, inertia_scale=1.0):
    """Roll per wave amplitude [rad/m] (first harmonic, complex) by harmonic balance."""
    k = omega**2 / G
    we = omega - k * U * math.cos(beta)
    if np.any(we <= 1e-3):
        raise InputError("truth", "encounter frequencies must be positive (no following seas at the wave speed)")
    a44, b44, a24, b24, a42, b42 = _transfer(sec, th.z_g)
    A22, B22 = th.integrate(sec.a22), th.integrate(sec.b22)
    A44 = inertia_scale * th.integrate(a44)
    B44 = th.integrate(b44) * _wave_speed_factor(we, U, th.T)
    A24, B24, A42, B42 = (th.integrate(c) for c in (a24, b24, a42, b42))
    m, I44 = th.mass, th.mass * kxx**2
    C44 = th.rho * G * th.volume * th.hs.gmt_m
    ky = k * math.sin(beta)
    f2, _, f4 = th.froude_krylov(k, ky)
    _, dh = th.depth_factors(k)
    phase = np.exp(-1j * np.outer(th.x, k) * math.cos(beta))
    v = omega * math.sin(beta) * dh * _sinc(np.outer(th.half_b, ky)) * phase  # sway water velocity / zeta_a
    F2 = th.integrate(f2 * phase + (1j * we * sec.a22 + sec.b22) * v)
    F4 = th.integrate(f4 * phase + (1j * we * a42 + b42) * v)
    out = np.empty(omega.size, complex)
    guess = None
    for j in range(omega.size):
        w = we[j]
        zs = []
        for n in HARMONICS:  # impedances at n w_e with the coefficients at w_e (constant-coefficient model)
            nw = n * w
            z22 = -nw**2 * (m + A22[j]) + 1j * nw * B22[j]
            z24 = -nw**2 * A24[j] + 1j * nw * B24[j]
            z42 = -nw**2 * A42[j] + 1j * nw * B42[j]
            z44 = -nw**2 * (I44 + A44[j]) + 1j * nw * B44[j] + C44
            zs.append((z22, z24, z42, z44))
        zeff = np.array([z[3] - z[1] * z[2] / z[0] for z in zs])  # roll with sway eliminated
        z22, _, z42, _ = zs[0]
        moment = (F4[j] - z42 * F2[j] / z22) * zeta_a[j]  # roll excitation with sway free [N m]
        if scale <= 0:
            out[j] = moment / zeff[0] / zeta_a[j]
            continue
        c1, guess = _harmonic_balance(zeff, moment, w, _Viscous(th, geom, w, U), scale, guess)
        if c1 is None:
            raise InputError("truth", f"harmonic balance did not converge at w = {omega[j]:.4g} rad/s")
        out[j] = c1 / zeta_a[j]
    return out


def _harmonic_balance(zeff, moment, w, visc: _Viscous, scale: float, guess):
    """Periodic roll phi(t) = Re sum_n c_n e^{i n w t} (n = 1, 3, 5) of
    zeff_n c_n = M_n + moment delta_n1, M_n the harmonics of the damping moment evaluated on 64
    points of the period. Returns (c_1, solution for the next start) or (None, None)."""
    nh = len(HARMONICS)
    harm = np.array(HARMONICS)
    t = 2 * np.pi * np.arange(N_COLLOCATION) / N_COLLOCATION  # w t over one period
    basis = np.exp(1j * np.outer(t, harm))
    lin = moment / zeff[0]
    norm = abs(zeff[0]) * max(abs(lin), 1e-300)
    force = np.zeros(nh, complex)
    force[0] = moment

    def residual(xr):
        c = xr[:nh] + 1j * xr[nh:]
        rate = (basis * (1j * w * harm * c)).real.sum(1)
        mom = scale * visc.moment(rate)
        mom_h = 2 * (basis.conj() * mom[:, None]).mean(0)  # complex amplitude of each harmonic
        r = zeff * c - mom_h - force
        return np.concatenate([r.real, r.imag]) / norm

    starts = [] if guess is None else [guess]
    small = np.zeros(2 * nh)
    small[0], small[nh] = (0.1 * lin).real, (0.1 * lin).imag
    starts += [small, np.concatenate([[lin.real], np.zeros(nh - 1), [lin.imag], np.zeros(nh - 1)])]
    for x0 in starts:
        sol = root(residual, x0, method="hybr", options={"xtol": 1e-13})
        if float(np.max(np.abs(residual(sol.x)))) < 1e-10:
            return sol.x[0] + 1j * sol.x[nh], sol.x
    return None, None


# ------------------------------------------------------------------------------------ truth


def truth(hull, conditions: dict, hidden: dict) -> Measurement:
    loading, mode, U, heading = _settings(hull, conditions)
    forward = "rao.forward_speed" in hidden
    scale = hidden.get("rao.viscous_roll_damping", {}).get("viscous_scale", 0.0)
    inertia = hidden.get("rao.roll_added_inertia", {}).get("a44_scale", 1.0)
    for eid in ("rao.viscous_roll_damping", "rao.roll_added_inertia"):
        if eid in hidden and mode != "roll":
            raise InputError(f"hidden.{eid}", "applies to roll RAOs only")
    if forward and U <= 0:
        raise InputError("hidden.rao.forward_speed", "needs conditions.speed_mps > 0")
    if conditions.get("bilge_keels"):
        raise InputError("conditions.bilge_keels", "the RAO truth simulator has no bilge keels")
    th = _Hull(hull, loading)
    L = th.hs.lwl_m
    beta = math.radians(heading)
    n = int(conditions.get("n_omega", 40))
    if mode == "roll":
        if not th.hs.gmt_m > 0:
            raise InputError("conditions.loading.KG_m", f"GM = {th.hs.gmt_m:.4g} m is not positive")
        if abs(math.sin(beta)) < 1e-6:
            raise InputError("conditions.heading_deg", "no roll excitation in head or following seas")
        w0 = math.sqrt(th.rho * G * th.volume * th.hs.gmt_m / (th.mass * loading.kxx_m**2))
        lo, hi = 0.45 * w0, 1.5 * w0
    else:
        lo, hi = math.sqrt(2 * math.pi * G / (3.0 * L)), math.sqrt(2 * math.pi * G / (0.4 * L))
    omega = np.linspace(float(conditions.get("omega_min_radps", lo)), float(conditions.get("omega_max_radps", hi)), n)
    if not (omega[0] > 0 and omega[-1] > omega[0]):
        raise InputError("conditions", "need 0 < omega_min_radps < omega_max_radps")
    Ut = U if forward else 0.0
    k = omega**2 / G
    we = omega - k * Ut * math.cos(beta)
    if np.any(we <= 1e-3):
        raise InputError("truth", "encounter frequencies must be positive (no following seas at the wave speed)")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sec = hull_section_coefficients(hull, th.T, we, rho=th.rho, g=G)
    if mode == "roll":
        geom = roll_geometry(hull, loading)
        zeta_a = _wave_amplitude(conditions, k, L)
        r = _roll(th, geom, sec, omega, Ut, beta, loading.kxx_m, zeta_a, scale, inertia)
        y = np.abs(r) / k
    else:
        heave, pitch = _heave_pitch(th, sec, omega, Ut, beta, loading.kyy_m)
        y = np.abs(heave) if mode == "heave" else np.abs(pitch) / k
    return Measurement("rao", "omega_radps", "rao", omega, y)
