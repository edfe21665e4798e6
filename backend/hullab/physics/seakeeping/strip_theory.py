"""Coupled heave and pitch by strip theory (Salvesen, Tuck & Faltinsen 1970), any speed and heading.

Per unit length the sections carry the 2D added mass a33(omega_e) and damping b33(omega_e) of
:mod:`.sections`. Time factor exp(i omega_e t); x forward from the centre of gravity; heave up
positive; pitch positive **bow down** (so the vertical motion at x is eta3 - x eta5), as in STF
and Capytaine. Waves zeta = zeta_a exp(i(omega_e t - k x cos(beta))), heading beta 180 deg = head
seas, omega_e = omega - k U cos(beta). Without transom terms:

* A33 = int a33, B33 = int b33, A35 = -int x a33 - U/we^2 B33, B35 = -int x b33 + U A33,
  A53 = -int x a33 + U/we^2 B33, B53 = -int x b33 - U A33,
  A55 = int x^2 a33 + U^2/we^2 A33, B55 = int x^2 b33 + U^2/we^2 B33 (STF eqs. 26-27);
* C33 = rho g int b, C35 = C53 = -rho g int x b, C55 = rho g V GM_L;
* excitation: Froude-Krylov with the exact vertical projection of each section's wetted
  contour, int exp(k z) dy, and the transverse factor sin(k b/2 sin beta)/(k b/2 sin beta) for
  oblique waves; diffraction by the sectional coefficients, h3 = (-omega omega_e a33 + i omega b33)
  exp(-k T*) (STF eq. 39's slender-body form, with the Froude-Krylov depth decay T*), and the
  speed term -(U / i omega_e) int h3 in the pitch moment (STF eq. 40).

RAOs: heave per wave amplitude [m/m], pitch per wave slope k zeta_a [rad/rad]; phases [deg]
relative to the wave crest at the centre of gravity, lead positive.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
from scipy.interpolate import PchipInterpolator

from ..constants import G
from ..equilibrium import float_upright
from ..hull.types import Hull
from ..hydrostatics import hydrostatics
from ..loading import Loading
from .sections import hull_section_coefficients
from .sections.multipoles import RADIATION
from ..errors import InputError


def rao_sweep(hull: Hull, loading: Loading, omegas_radps, speeds_mps, headings_deg,
              progress=None) -> list[HeavePitchRAO]:
    """Heave and pitch RAOs for every (speed, heading), sharing one sectional solve."""
    omega = np.atleast_1d(np.asarray(omegas_radps, dtype=float))
    table = SectionTable.for_sweep(hull, loading, omega, speeds_mps, headings_deg)
    out, n = [], len(speeds_mps) * len(headings_deg)
    for u in speeds_mps:
        for h in headings_deg:
            out.append(heave_pitch_raos(hull, loading, omega, u, h, table=table))
            if progress is not None:
                progress(len(out) / n, f"speed {u:g} m/s, heading {h:g} deg")
    return out


@dataclass
class HeavePitchRAO:
    """RAOs over wave frequency (arrays (n_omega,)) for one speed and heading."""

    omega_radps: np.ndarray
    omega_e_radps: np.ndarray
    speed_mps: float
    heading_deg: float
    heave: np.ndarray  # complex, m/m
    pitch: np.ndarray  # complex, rad per rad of wave slope (bow down +)
    warnings: list[str] = field(default_factory=list)

    @property
    def heave_amplitude(self) -> np.ndarray:
        return np.abs(self.heave)

    @property
    def pitch_amplitude(self) -> np.ndarray:
        return np.abs(self.pitch)


def _fk_depth_factor(hull: Hull, draft: float, k: np.ndarray) -> np.ndarray:
    """(n_stations, n_k): (1/b) int_section exp(k z) dy over the wetted contour's vertical
    projection (z from the water line, the half-section doubled); 1 at k = 0."""
    out = np.zeros((len(hull.sections), k.size))
    for i, s in enumerate(hull.sections):
        wet = s.z <= draft
        if wet.sum() < 1:
            continue
        y, z = s.y.copy(), s.z.copy()
        # clip the polyline at the water line
        idx = np.nonzero(~wet)[0]
        if idx.size:
            j = idx[0]
            if j > 0:
                t = (draft - z[j - 1]) / (z[j] - z[j - 1])
                y = np.append(y[:j], y[j - 1] + t * (y[j] - y[j - 1]))
                z = np.append(z[:j], draft)
            else:
                continue
        depth = z - draft  # <= 0
        half_b = y[-1]
        if half_b <= 0:
            continue
        e = np.exp(np.outer(depth, k))  # (n_points, n_k)
        dy = np.diff(y)[:, None]
        integral = (0.5 * (e[1:] + e[:-1]) * dy).sum(axis=0)
        out[i] = integral / half_b
    return out


class SectionTable:
    """Sectional coefficients of every station on a log-spaced frequency grid, interpolated.

    The 2D coefficients vary smoothly with frequency, so one solve on ~48 frequencies serves
    every speed and heading of a sweep (PCHIP in log(omega); the sweep test holds the RAOs to
    1e-3 of a direct solve). :meth:`at` returns an object with the attributes of
    :class:`~hullab.physics.seakeeping.sections.HullSectionCoefficients` (a22 ... b42, beam_m,
    draft_m, area_m2), so heave/pitch and roll share one table.
    """

    FIELDS = RADIATION

    def __init__(self, hull: Hull, draft_m: float, omega_min: float, omega_max: float,
                 rho: float, n: int = 48):
        lo, hi = max(omega_min, 1e-3) / 1.05, omega_max * 1.05
        self.grid = np.geomspace(lo, hi, n)
        sec = hull_section_coefficients(hull, draft_m, self.grid, rho=rho, g=G)
        self.fixed = {"beam_m": sec.beam_m, "draft_m": sec.draft_m, "area_m2": sec.area_m2,
                      "x_m": sec.x_m, "rho": sec.rho, "g": sec.g, "warnings": sec.warnings,
                      "mappings": sec.mappings}
        log_w = np.log(self.grid)
        self._interp = {f: PchipInterpolator(log_w, np.nan_to_num(getattr(sec, f), posinf=0.0), axis=1)
                        for f in self.FIELDS}

    @property
    def beam(self) -> np.ndarray:
        return self.fixed["beam_m"]

    def at(self, omega_e_abs):
        """Coefficients (n_stations, n_omega) at |omega_e| (clipped to the table's range)."""
        w = np.asarray(omega_e_abs, dtype=float)
        x = np.log(np.clip(w, self.grid[0], self.grid[-1]))
        return SimpleNamespace(omega_radps=w, **{f: f_(x) for f, f_ in self._interp.items()}, **self.fixed)

    @classmethod
    def for_sweep(cls, hull: Hull, loading: Loading, omegas, speeds, headings) -> "SectionTable":
        """A table covering every encounter frequency of the (speed, heading) sweep."""
        omega = np.atleast_1d(np.asarray(omegas, dtype=float))
        k = omega**2 / G
        we = np.concatenate([np.abs(omega - k * u * np.cos(np.radians(h))) for u in speeds for h in headings])
        we = we[we > 1e-3]
        if we.size == 0:
            we = omega
        cond = float_upright(hull, loading)
        lo, hi = float(we.min()), float(we.max())
        if loading.kxx_m:  # cover the roll natural-frequency search too (0.4-1.05 sqrt(g GM)/kxx)
            gm = hydrostatics(hull, cond.draft_m, cond.trim_deg, KG_m=loading.KG_fluid_m, rho=loading.rho).gmt_m
            if gm and gm > 0:
                w0 = np.sqrt(G * gm) / loading.kxx_m
                lo, hi = min(lo, 0.4 * w0), max(hi, 1.05 * w0)
        return cls(hull, cond.draft_m, lo, hi, loading.rho)


def heave_pitch_raos(
    hull: Hull,
    loading: Loading,
    omegas_radps,
    speed_mps: float = 0.0,
    heading_deg: float = 180.0,
    *,
    table: SectionTable | None = None,
) -> HeavePitchRAO:
    """Strip-theory heave and pitch RAOs of ``hull`` in ``loading`` (needs ``kyy_m``).

    ``table`` (a :class:`SectionTable` for this hull and draft) reuses the sectional solve
    across speeds and headings; without it the sections are solved at these frequencies.
    """
    if loading.kyy_m is None:
        raise InputError("loading.kyy_m", "the pitch radius of gyration is needed for RAOs")
    omega = np.atleast_1d(np.asarray(omegas_radps, dtype=float))
    if np.any(~np.isfinite(omega)) or np.any(omega <= 0):
        raise InputError("omegas_radps", "wave frequencies must be positive")
    if not np.isfinite(speed_mps) or speed_mps < 0:
        raise InputError("speed_mps", f"must be >= 0, got {speed_mps}")
    rho = loading.rho
    cond = float_upright(hull, loading)
    if abs(cond.trim_deg) > 0.5:
        warn = [f"the hull floats {cond.trim_deg:+.2f} deg out of trim; sections are taken at the "
                "mean draft (even keel)"]
    else:
        warn = []
    draft = cond.draft_m
    hs = hydrostatics(hull, draft, 0.0, KG_m=loading.KG_fluid_m, rho=rho)
    beta = np.radians(heading_deg)
    k = omega**2 / G
    omega_e = omega - k * speed_mps * np.cos(beta)
    small = np.abs(omega_e) < 1e-3
    if np.any(small):
        warn.append("encounter frequency near zero at some wave frequencies (following seas at "
                    "the wave speed): strip theory is singular there; those RAOs are NaN")
    we = np.where(small, np.nan, omega_e)
    w_abs = np.abs(np.where(small, 1.0, omega_e))
    if table is not None:
        tab = table.at(w_abs)
        a33, b33, b = tab.a33, tab.b33, table.beam
    else:
        sec = hull_section_coefficients(hull, draft, w_abs, rho=rho, g=G)
        a33, b33, b = np.nan_to_num(sec.a33, posinf=0.0), sec.b33, sec.beam_m
    x = hull.x - cond.g[0]  # from the centre of gravity, forward +

    def integrate(f):  # trapezoid along x, f (n_stations, ...) -> (...)
        return np.trapezoid(f, x, axis=0)

    U = speed_mps
    A33, B33 = integrate(a33), integrate(b33)
    xa, xb = integrate(x[:, None] * a33), integrate(x[:, None] * b33)
    x2a, x2b = integrate(x[:, None] ** 2 * a33), integrate(x[:, None] ** 2 * b33)
    A35, B35 = -xa - U / we**2 * B33, -xb + U * A33
    A53, B53 = -xa + U / we**2 * B33, -xb - U * A33
    A55, B55 = x2a + U**2 / we**2 * A33, x2b + U**2 / we**2 * B33
    C33 = rho * G * integrate(b)
    C35 = -rho * G * integrate(x * b)
    C55 = rho * G * hs.volume_m3 * hs.gml_m
    mass = cond.volume * rho
    M55 = mass * loading.kyy_m**2

    # Excitation per unit wave amplitude.
    depth = _fk_depth_factor(hull, draft, k)  # (n_st, n_w), exp(-k T*) times 1
    phase = np.exp(-1j * np.outer(x, k) * np.cos(beta))
    kb2 = np.outer(b / 2.0, k) * np.sin(beta)
    transverse = np.sinc(kb2 / np.pi)  # sin(u)/u
    fk = rho * G * b[:, None] * depth * transverse * phase
    h3 = (-omega * we * a33 + 1j * omega * b33) * depth * transverse * phase
    F3 = integrate(fk + h3)
    F5 = -integrate(x[:, None] * (fk + h3)) - U / (1j * we) * integrate(h3)

    z33 = -we**2 * (mass + A33) + 1j * we * B33 + C33
    z35 = -we**2 * A35 + 1j * we * B35 + C35
    z53 = -we**2 * A53 + 1j * we * B53 + C35
    z55 = -we**2 * (M55 + A55) + 1j * we * B55 + C55
    det = z33 * z55 - z35 * z53
    heave = (F3 * z55 - z35 * F5) / det
    pitch = (z33 * F5 - z53 * F3) / det
    return HeavePitchRAO(omega, omega_e, float(U), float(heading_deg), heave, pitch / k, warn)
