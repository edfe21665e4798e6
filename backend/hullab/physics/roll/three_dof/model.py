"""The built 3-DOF model (heave, roll, pitch) and its RK4 time integration in waves."""

from __future__ import annotations

import math
import warnings as _warnings
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from ...constants import G
from ...errors import InputError
from ...hull.types import Hull
from ...loading import Loading
from ...seakeeping.roll import _fk_sway_roll, _section_contours
from ...seakeeping.strip_theory import SectionTable
from ...section_integrals import StationGeometry
from ..damping import RollDamping
from ..radiation import MemoryConvolution
from ..seaway import Seaway
from ..timeseries import RollTimeSeries
from .clipping import _Clipper

#: Heel beyond which the simulation stops and reports a capsize [deg] when the calm-water GZ curve
#: has no angle of vanishing stability to judge by (otherwise that angle is the limit).
CAPSIZE_DEG = 80.0
_DOFS = ("heave", "roll", "pitch")
Progress = Callable[[float, str], None]


def without_wave_damping(damping: RollDamping) -> RollDamping:
    """The damping without its potential (wave) part, for ``roll_memory=True``: B1 minus Ikeda's
    wave component (``details['components_Nms_per_rad']['wave']``); a given damping is returned
    unchanged (its make-up is unknown)."""
    comp = damping.details.get("components_Nms_per_rad") if damping.details else None
    if not comp or "wave" not in comp:
        return damping
    b1 = max(damping.B1 - float(comp["wave"]), 0.0)
    return replace(damping, B1=b1, source=f"{damping.source} without wave part",
                   details={**damping.details, "wave_part_removed_Nms_per_rad": float(comp["wave"])})


@dataclass
class ThreeDofModel:
    """Everything a 3-DOF simulation reuses: geometry, equilibrium, inertia, radiation (SI)."""

    hull: Hull
    loading: Loading
    geom: StationGeometry
    clipper: _Clipper
    rho: float
    mass_kg: float
    I44_kgm2: float
    I55_kgm2: float
    g_body: np.ndarray  # G in body axes [m]
    trim0_rad: float  # calm trim (bow up +)
    z_g0_m: float  # calm height of G above the water level
    draft_m: float
    free: np.ndarray  # (3,) bool: heave, roll, pitch free
    mass_matrix: np.ndarray  # (3, 3) rigid + added (A(inf) for cummins)
    damping_matrix: np.ndarray  # (3, 3) constant radiation damping (constant mode)
    radiation: str
    smith: str
    smith_depth_m: np.ndarray  # per station
    beam_m: np.ndarray  # calm water-line breadth per station
    diffraction: bool
    table: SectionTable
    stiffness: np.ndarray  # (3, 3) linearised C at the calm equilibrium
    memory_omega: np.ndarray | None = None
    memory_damping: np.ndarray | None = None  # (n_omega, 3, 3)
    memory_window_s: float | None = None
    roll_memory: bool = False
    # calm-water angle of vanishing stability [deg] (None: not found; CAPSIZE_DEG is the limit)
    vanishing_deg: float | None = None
    info: dict = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)

    # ------------------------------------------------------------------ forces
    def _hydro(self, q0: float, q1: float, q2: float, zeta) -> tuple[float, float, float, float]:
        """(Q_z, Q_phi, Q_theta, V) of hydrostatics + Froude-Krylov at a state (module docstring)."""
        sp, cp = math.sin(q1), math.cos(q1)
        th = self.trim0_rad + q2
        st, ct = math.sin(th), math.cos(th)
        n = (st, ct * sp, ct * cp)
        g = self.g_body
        c = n[0] * g[0] + n[1] * g[1] + n[2] * g[2] - (self.z_g0_m + q0)
        vol, vx, vy, vz = self.clipper.moments(n, c, zeta)
        rg = self.rho * G
        mx, my, mz = vx - vol * g[0], vy - vol * g[1], vz - vol * g[2]  # V (B - G)
        kx = rg * (my * n[2] - mz * n[1])
        ky = rg * (mz * n[0] - mx * n[2])
        kz = rg * (mx * n[1] - my * n[0])
        return rg * vol - self.mass_kg * G, kx, -(ky * cp - kz * sp), vol

    def hydrostatic_forces(self, heave_m: float = 0.0, roll_rad: float = 0.0, pitch_rad: float = 0.0,
                           zeta_m=0.0) -> dict:
        """Generalised hydrostatic + Froude-Krylov forces at a state (pitch from the calm trim):
        heave force [N], roll moment about the body x axis [N m], bow-up pitch moment [N m] and the
        immersed volume [m^3]; ``zeta_m`` an elevation per station (or a scalar)."""
        fz, kphi, mth, vol = self._hydro(float(heave_m), float(roll_rad), float(pitch_rad),
                                         np.broadcast_to(np.asarray(zeta_m, dtype=float), self.geom.x.shape))
        return {"heave_N": fz, "roll_Nm": kphi, "pitch_Nm": mth, "volume_m3": vol}

    def mechanical_energy(self, heave_m, roll_rad, pitch_rad, heave_rate, roll_rate, pitch_rate) -> np.ndarray:
        """T + U [J] in calm water, U = m g z_G - rho g int_V z dV (zero at the calm equilibrium up
        to a constant), T = 1/2 q'^T (M + A) q' with the constant mass matrix of the model."""
        arrs = [np.atleast_1d(np.asarray(a, dtype=float)) for a in
                (heave_m, roll_rad, pitch_rad, heave_rate, roll_rate, pitch_rate)]
        out = np.empty(arrs[0].shape)
        g = self.g_body
        rg = self.rho * G
        for i in range(out.size):
            z, ph, th = arrs[0][i], arrs[1][i], self.trim0_rad + arrs[2][i]
            n = (math.sin(th), math.cos(th) * math.sin(ph), math.cos(th) * math.cos(ph))
            zg = self.z_g0_m + z
            c = n[0] * g[0] + n[1] * g[1] + n[2] * g[2] - zg
            vol, vx, vy, vz = self.clipper.moments(n, c, 0.0)
            # earth height of B: n . (B - G) + z_G
            zb = (n[0] * (vx - vol * g[0]) + n[1] * (vy - vol * g[1]) + n[2] * (vz - vol * g[2])) / vol + zg
            u = self.mass_kg * G * zg - rg * vol * zb
            v = np.array([arrs[3][i], arrs[4][i], arrs[5][i]])
            out[i] = u + 0.5 * v @ self.mass_matrix @ v
        return out

    def _convolution(self, dt_s: float) -> MemoryConvolution:
        """The memory convolution at this time step (cached: the weights depend on dt)."""
        cache = self.__dict__.setdefault("_conv_cache", {})
        key = round(float(dt_s), 12)
        if key not in cache:
            if len(cache) > 4:
                cache.clear()
            cache[key] = MemoryConvolution(self.memory_omega, self.memory_damping, dt_s, self.memory_window_s)
        return cache[key]

    # ------------------------------------------------------------------ waves
    def _wave_terms(self, seaway: Seaway) -> dict | None:
        """Per-station effective elevation and linear wave forces as matrices on [cos(w_e t), sin(w_e t)]."""
        if seaway.is_calm:
            return None
        a = np.asarray(seaway.amplitude_m, dtype=float)
        k = np.asarray(seaway.wavenumber_radpm, dtype=float)
        w = np.asarray(seaway.omega_radps, dtype=float)
        we = np.asarray(seaway.omega_e, dtype=float)
        kx, ky = np.asarray(seaway.kx, dtype=float), np.asarray(seaway.ky, dtype=float)
        x = self.geom.x
        kappa = np.outer(x, kx) + np.asarray(seaway.phase_rad, dtype=float)[None, :]
        ck, sk = np.cos(kappa), np.sin(kappa)
        f = a[None, :] * np.exp(-np.outer(self.smith_depth_m, k)) * np.sinc(np.outer(self.beam_m, ky) / (2 * np.pi))
        rows_c = [f * ck]  # zeta_i = sum_j f (cos k cos(we t) + sin k sin(we t))
        rows_s = [f * sk]
        lin_c, lin_s = np.zeros((3, a.size)), np.zeros((3, a.size))
        xr = x - self.g_body[0]
        tw = np.zeros_like(x)  # trapezoid weights along x
        dx = np.diff(x)
        tw[:-1] += 0.5 * dx
        tw[1:] += 0.5 * dx
        if self.diffraction:
            with _warnings.catch_warnings():
                _warnings.simplefilter("ignore")
                sec = self.table.at(np.abs(we))
            a33, b33 = np.nan_to_num(sec.a33), np.nan_to_num(sec.b33)
            # D_i = sum_j f [-w we a33 cos psi + w b33 sin psi], cos psi = ck C + sk S, sin psi = sk C - ck S
            p1 = -(w * we)[None, :] * a33 * f
            p2 = w[None, :] * b33 * f
            dc = p1 * ck + p2 * sk
            ds = p1 * sk - p2 * ck
            lin_c[0], lin_s[0] = tw @ dc, tw @ ds
            lin_c[2], lin_s[2] = (tw * xr) @ dc, (tw * xr) @ ds
        if np.any(np.abs(ky) > 1e-12):

            with _warnings.catch_warnings():
                _warnings.simplefilter("ignore")
                contours = _section_contours(self.hull, self.draft_m)
            _, f4 = _fk_sway_roll(contours, k, ky, self.g_body[2] - self.draft_m, self.rho)
            # moment = Re{f4 a e^{-i psi}} = a (Re f4 cos psi + Im f4 sin psi)
            r, im = f4.real * a[None, :], f4.imag * a[None, :]
            lin_c[1] = tw @ (r * ck + im * sk)
            lin_s[1] = tw @ (r * sk - im * ck)
        # every row r(t) = C cos(w_e t) + S sin(w_e t) = Re{(C + i S) exp(-i w_e t)}
        mat = np.concatenate([rows_c[0] + 1j * rows_s[0], lin_c + 1j * lin_s], axis=0)
        return {"matrix": np.ascontiguousarray(mat), "omega_e": we, "n_stations": x.size}

    # ------------------------------------------------------------------ simulation
    def simulate(self, seaway: Seaway, *, duration_s: float, dt_s: float, initial_roll_deg: float = 0.0,
                 initial_heave_m: float = 0.0, initial_pitch_deg: float = 0.0, initial_roll_rate_degps: float = 0.0,
                 damping: RollDamping | None = None, output_dt_s: float | None = None, ramp_s: float = 0.0,
                 record_rates: bool = False, free=None, progress: Progress | None = None) -> RollTimeSeries:
        """Integrate the 3-DOF equations (module docstring) from rest at the initial offsets.

        ``free`` overrides the model's free degrees of freedom for this run (a subset of
        ("heave", "roll", "pitch"); the others stay at their initial offsets).
        ``ramp_s`` fades the waves in over that time (raised cosine; 0: sudden start).
        ``record_rates`` adds ``heave_rate_mps`` and ``pitch_rate_degps`` (lists) to ``info``.
        Returns a :class:`RollTimeSeries` (model "3dof"; heave up from the calm equilibrium, pitch
        from the calm trim, ``wave_m`` the elevation at the LCG).
        """
        for name, v in (("duration_s", duration_s), ("dt_s", dt_s)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise InputError(f"{name}", f"must be a positive number of seconds, got {v!r}")
        t_min = min(self.info["natural_period_heave_s"], self.info["natural_period_pitch_s"],
                    self.info["natural_period_roll_s"])
        if dt_s > t_min / 10:
            raise InputError("dt_s", f"must be at most T_min/10 = {t_min / 10:.3g} s (shortest natural period "
                             f"{t_min:.3g} s) for an accurate RK4, got {dt_s}")
        n_steps = int(math.ceil(duration_s / dt_s - 1e-9))
        if n_steps > 2_000_000:
            raise ValueError(f"duration_s/dt_s: {n_steps} steps is more than the 2,000,000 allowed")
        if not (math.isfinite(ramp_s) and ramp_s >= 0):
            raise InputError("ramp_s", f"must be >= 0 s, got {ramp_s}")
        for name, v in (("initial_roll_deg", initial_roll_deg), ("initial_heave_m", initial_heave_m),
                        ("initial_pitch_deg", initial_pitch_deg), ("initial_roll_rate_degps", initial_roll_rate_degps)):
            if not math.isfinite(v):
                raise InputError(f"{name}", f"must be a finite number, got {v}")
        every = 1 if output_dt_s is None else max(1, int(round(output_dt_s / dt_s)))
        warnings = list(self.warnings) + list(seaway.warnings)
        if damping is None:
            damping = RollDamping(source="none")
            warnings.append("no roll damping given: roll is damped only by what the radiation model holds")
        if self.roll_memory and damping.details and "wave" in (damping.details.get("components_Nms_per_rad") or {}):
            if "wave_part_removed_Nms_per_rad" not in damping.details:
                warnings.append("roll_memory=True and the damping holds Ikeda's wave part: the potential roll "
                                "damping is counted twice (use without_wave_damping)")
        b1, b2, b3 = damping.B1, damping.B2, damping.B3

        if free is None:
            free = self.free
        else:
            if not set(free) or not set(free) <= set(_DOFS):
                raise InputError("free", f"give a non-empty subset of {_DOFS}, got {free!r}")
            free = np.array([d in set(free) for d in _DOFS])
        idx = np.flatnonzero(free)
        minv = np.zeros((3, 3))
        minv[np.ix_(idx, idx)] = np.linalg.inv(self.mass_matrix[np.ix_(idx, idx)])
        (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = minv.tolist()
        (c00, c01, c02), (c10, c11, c12), (c20, c21, c22) = self.damping_matrix.tolist()
        wave = self._wave_terms(seaway)
        ns = self.geom.x.size
        mem = None
        if self.radiation == "cummins":
            mem = self._convolution(dt_s)
            mem.reset()
            w_stage = [w.tolist() for w in mem.w_stage]
            w_last = [w.tolist() for w in mem.w_last]
        zero_zeta = np.zeros(ns)
        h = dt_s

        def ramp(t):
            t = np.asarray(t, dtype=float)
            if ramp_s <= 0:
                return np.ones(t.shape)
            return np.where(t >= ramp_s, 1.0, 0.5 * (1.0 - np.cos(np.pi * np.minimum(t, ramp_s) / ramp_s)))

        block = 1024
        blk = {"start": -1, "rows": None}

        def wave_rows(step: int):
            """Effective elevations and linear forces at t_n, t_n + h/2, t_n + h (blocks of steps)."""
            b0 = (step // block) * block
            if blk["start"] != b0:
                tt = (b0 + 0.5 * np.arange(2 * block + 1)) * h
                z = (wave["matrix"] @ np.exp(-1j * np.outer(wave["omega_e"], tt))).real.T
                blk["rows"] = np.ascontiguousarray(z * ramp(tt)[:, None])
                blk["lin"] = blk["rows"][:, ns:].tolist()
                blk["start"] = b0
            m = 2 * (step - b0)
            r, lin = blk["rows"], blk["lin"]
            return (r[m, :ns], r[m + 1, :ns], r[m + 2, :ns]), (lin[m], lin[m + 1], lin[m + 2])

        hydro = self._hydro
        vol_last = [1.0]

        def accel(zeta, lin, q0, q1, q2, v0, v1, v2, mu):
            f0, f1, f2, vol = hydro(q0, q1, q2, zeta)
            vol_last[0] = vol
            f1 -= b1 * v1 + b2 * v1 * abs(v1) + b3 * v1 * v1 * v1
            f0 -= c00 * v0 + c01 * v1 + c02 * v2
            f1 -= c10 * v0 + c11 * v1 + c12 * v2
            f2 -= c20 * v0 + c21 * v1 + c22 * v2
            if lin is not None:
                f0 += lin[0]
                f1 += lin[1]
                f2 += lin[2]
            if mu is not None:
                f0 -= mu[0]
                f1 -= mu[1]
                f2 -= mu[2]
            return (m00 * f0 + m01 * f1 + m02 * f2, m10 * f0 + m11 * f1 + m12 * f2,
                    m20 * f0 + m21 * f1 + m22 * f2)

        def memory(ic, v, hist):
            """mem.force in floats: w_stage v + w_last v_last + hist."""
            ws, wl, hr, last = w_stage[ic], w_last[ic], hist[ic], mem_last
            return [ws[i][0] * v[0] + ws[i][1] * v[1] + ws[i][2] * v[2]
                    + wl[i][0] * last[0] + wl[i][1] * last[1] + wl[i][2] * last[2] + hr[i] for i in range(3)]

        q0, q1, q2 = float(initial_heave_m), math.radians(initial_roll_deg), math.radians(initial_pitch_deg)
        v0, v1, v2 = 0.0, (math.radians(initial_roll_rate_degps) if free[1] else 0.0), 0.0
        mem_last = [v0, v1, v2]
        if mem is not None:
            mem.push(mem_last)
        out_q, out_v = [(q0, q1, q2)], [(v0, v1, v2)]
        capsized_at, stop_reason = None, None
        limit_deg = self.vanishing_deg if self.vanishing_deg is not None else CAPSIZE_DEG
        limit_text = (f"the calm-water angle of vanishing stability ({limit_deg:.1f} deg)"
                      if self.vanishing_deg is not None else f"{CAPSIZE_DEG:g} deg")
        phi_max = math.radians(limit_deg)
        report = max(1, n_steps // 50)
        no_lin = (None, None, None)
        zc = (zero_zeta, zero_zeta, zero_zeta)
        for step in range(n_steps):
            t = step * h
            zs, ls = wave_rows(step) if wave is not None else (zc, no_lin)
            if mem is not None:
                hist = mem.history().tolist()
                mu1 = memory(0, [v0, v1, v2], hist)
            else:
                hist = mu1 = None
            a0, a1, a2 = accel(zs[0], ls[0], q0, q1, q2, v0, v1, v2, mu1)
            hh = 0.5 * h
            w0, w1, w2 = v0 + hh * a0, v1 + hh * a1, v2 + hh * a2
            mu = memory(1, [w0, w1, w2], hist) if mem is not None else None
            b0_, b1_, b2_ = accel(zs[1], ls[1], q0 + hh * v0, q1 + hh * v1, q2 + hh * v2, w0, w1, w2, mu)
            u0, u1, u2 = v0 + hh * b0_, v1 + hh * b1_, v2 + hh * b2_
            mu = memory(1, [u0, u1, u2], hist) if mem is not None else None
            d0, d1, d2 = accel(zs[1], ls[1], q0 + hh * w0, q1 + hh * w1, q2 + hh * w2, u0, u1, u2, mu)
            s0, s1, s2 = v0 + h * d0, v1 + h * d1, v2 + h * d2
            mu = memory(2, [s0, s1, s2], hist) if mem is not None else None
            e0, e1, e2 = accel(zs[2], ls[2], q0 + h * u0, q1 + h * u1, q2 + h * u2, s0, s1, s2, mu)
            h6 = h / 6.0
            q0 += h6 * (v0 + 2.0 * w0 + 2.0 * u0 + s0)
            q1 += h6 * (v1 + 2.0 * w1 + 2.0 * u1 + s1)
            q2 += h6 * (v2 + 2.0 * w2 + 2.0 * u2 + s2)
            v0 += h6 * (a0 + 2.0 * b0_ + 2.0 * d0 + e0)
            v1 += h6 * (a1 + 2.0 * b1_ + 2.0 * d1 + e1)
            v2 += h6 * (a2 + 2.0 * b2_ + 2.0 * d2 + e2)
            if mem is not None:
                mem_last = [v0, v1, v2]
                mem.push(mem_last)
            if not all(map(math.isfinite, (q0, q1, q2, v0, v1, v2))):
                capsized_at, stop_reason = t + h, "the integration diverged"
                break
            if abs(q1) > phi_max:
                capsized_at, stop_reason = t + h, f"|roll| passed {limit_text}"
                break
            if vol_last[0] <= 0.0:
                capsized_at, stop_reason = t + h, "the hull left the water (zero immersed volume)"
                break
            if (step + 1) % every == 0:
                out_q.append((q0, q1, q2))
                out_v.append((v0, v1, v2))
            if progress is not None and step % report == 0:
                progress(step / n_steps, f"t = {t:.0f} of {duration_s:g} s")

        n_out = n_steps // every + 1
        qa = np.full((n_out, 3), np.nan)
        va = np.full((n_out, 3), np.nan)
        qa[:len(out_q)] = out_q
        va[:len(out_v)] = out_v
        t_out = np.arange(n_out) * (every * h)
        x_g = float(self.g_body[0])
        wave_m = np.asarray(seaway.elevation(t_out, x_g), dtype=float) * ramp(t_out)
        if capsized_at is not None:
            warnings.append(f"{stop_reason} at t = {capsized_at:.1f} s: capsize (the record stops there)")
        info = {**self.info, "dt_s": dt_s, "duration_s": duration_s, "output_dt_s": every * h, "ramp_s": ramp_s,
                "damping": damping.to_dict(), "seaway": seaway.description,
                "initial": {"roll_deg": initial_roll_deg, "heave_m": initial_heave_m, "pitch_deg": initial_pitch_deg,
                            "roll_rate_degps": initial_roll_rate_degps}}
        if record_rates:
            info["heave_rate_mps"] = va[:, 0].tolist()
            info["pitch_rate_degps"] = np.degrees(va[:, 2]).tolist()
        if progress is not None:
            progress(1.0, "done")
        return RollTimeSeries(time_s=t_out, roll_deg=np.degrees(qa[:, 1]), roll_rate_degps=np.degrees(va[:, 1]),
                              pitch_deg=np.degrees(qa[:, 2]), heave_m=qa[:, 0], wave_m=wave_m, model="3dof",
                              capsized=capsized_at is not None, capsize_time_s=capsized_at, info=info,
                              warnings=warnings)
