"""Building the 3-DOF model from a hull and loading: equilibrium, inertia, radiation (constant,
frequency-dependent with Cummins' memory), damping and wave excitation tables."""

from __future__ import annotations

import math
import warnings as _warnings

import numpy as np
from scipy.optimize import brentq

from ...constants import G
from ...equilibrium import float_upright
from ...errors import InputError
from ...hull.types import Hull
from ...hydrostatics import hydrostatics
from ...loading import Loading
from ...seakeeping.strip_theory import SectionTable
from ...section_integrals import StationGeometry, clip_stations
from ..damping import RollDamping
from ..radiation import damping_grid, ogilvie_added_mass
from ..restoring import calm_vanishing_angle_deg
from ..seaway import Seaway
from ..timeseries import RollTimeSeries
from .clipping import _Clipper
from .model import _DOFS, Progress, ThreeDofModel


def _trapz_x(f: np.ndarray, x: np.ndarray) -> np.ndarray:
    return np.trapezoid(f, x, axis=0)


def _solve_natural(fn, c: float, inertia: float, lo: float, hi: float) -> tuple[float, bool]:
    """w with w^2 (inertia + A(w)) = c on [lo, hi] (fn(w) = A(w)); (sqrt(c/inertia), False) if none."""
    if not c > 0:
        return float("nan"), False

    def res(w):
        return w * w * (inertia + float(fn(w))) - c

    try:
        if res(lo) < 0 < res(hi):
            return float(brentq(res, lo, hi, xtol=1e-12, rtol=1e-12)), True
    except ValueError:
        pass
    return math.sqrt(c / inertia), False


def three_dof_model(hull: Hull, loading: Loading, *, radiation: str = "constant",
                    omega_heave_pitch_radps: float | None = None, omega_roll_radps: float | None = None,
                    radiation_damping: bool = True, roll_added_inertia: str = "sway_free",
                    A44_kgm2: float | None = None, roll_memory: bool = False, smith: str = "mean_depth",
                    diffraction: bool = True, free=_DOFS, kernel_window_s: float | None = None,
                    table_points: int = 64) -> ThreeDofModel:
    """Build a :class:`ThreeDofModel` of ``hull`` in ``loading`` (needs ``kxx_m``; ``kyy_m`` defaults
    to 0.25 L with a warning). See the module docstring for the options:

    ``radiation`` "constant" | "cummins"; ``omega_heave_pitch_radps``: one frequency for all the
    constant heave/pitch coefficients (default: heave at w3, pitch at w5, coupling at sqrt(w3 w5));
    ``radiation_damping`` False drops B33, B35, B55 (constant mode); ``omega_roll_radps`` (default
    the roll natural frequency) and ``roll_added_inertia`` "sway_free" | "sway_fixed" for A44, or
    ``A44_kgm2`` given; ``roll_memory`` (cummins) adds K44; ``smith`` "mean_depth" | "draft" |
    "none"; ``diffraction``; ``free``: the degrees of freedom that move (others stay at their
    initial offsets); ``kernel_window_s`` (default 12 sqrt(L/g)).
    """
    if radiation not in ("constant", "cummins"):
        raise InputError("radiation", f"must be 'constant' or 'cummins', got {radiation!r}")
    if smith not in ("mean_depth", "draft", "none"):
        raise InputError("smith", f"must be 'mean_depth', 'draft' or 'none', got {smith!r}")
    if roll_added_inertia not in ("sway_free", "sway_fixed"):
        raise InputError("roll_added_inertia", f"must be 'sway_free' or 'sway_fixed', got {roll_added_inertia!r}")
    free_set = set(free)
    if not free_set or not free_set <= set(_DOFS):
        raise InputError("free", f"give a non-empty subset of {_DOFS}, got {free!r}")
    if loading.kxx_m is None or not loading.kxx_m > 0:
        raise InputError("loading.kxx_m", "the roll radius of gyration [m] is needed")
    warnings: list[str] = []
    geom = StationGeometry.from_hull(hull)
    cond = float_upright(hull, loading, geom)
    rho = loading.rho
    T = cond.draft_m
    hs = hydrostatics(hull, T, cond.trim_deg, KG_m=loading.KG_fluid_m, rho=rho, geom=geom)
    if abs(cond.trim_deg) > 0.5:
        warnings.append(f"the hull floats {cond.trim_deg:+.2f} deg out of trim; radiation and diffraction use "
                        "the sections at the mean draft (even keel)")
    mass = cond.volume * rho
    L = hs.lwl_m
    kyy = loading.kyy_m
    if kyy is None or not kyy > 0:
        kyy = 0.25 * L
        warnings.append(f"loading.kyy_m not given: pitch radius of gyration taken as 0.25 L = {kyy:.4g} m")
    I44, I55 = mass * loading.kxx_m**2, mass * kyy**2
    g_body = np.asarray(cond.g, dtype=float)
    bal = cond.upright
    n0 = bal.n
    z_g0 = float(n0 @ g_body - bal.c)
    clipper = _Clipper(geom)

    # calm stations: water-line breadth and mean depth (Smith)
    im = clip_stations(geom, n0, bal.c, details=True)
    beam = np.where(im.chord > 0, im.chord, 0.0)
    mean_depth = np.where(beam > 1e-9 * max(T, 1e-9), im.area / np.where(beam > 0, beam, 1.0), 0.0)
    mean_depth = np.clip(mean_depth, 0.0, np.maximum(im.keel_depth, 0.0))
    depth = {"mean_depth": mean_depth, "draft": np.full(beam.shape, T), "none": np.zeros(beam.shape)}[smith]

    # sectional coefficients
    scale_w = math.sqrt(G / T)
    lo, hi = 0.05 * scale_w, 4.0 * scale_w
    with _warnings.catch_warnings(record=True) as caught:
        _warnings.simplefilter("always")
        table = SectionTable(hull, T, lo, hi, rho, n=table_points)
    msgs = sorted({str(c.message) for c in caught})
    if msgs:
        warnings.append(f"sectional coefficients: {len(msgs)} warnings, e.g. {msgs[0]}")
    w_lo, w_hi = float(table.grid[0]), float(table.grid[-1])
    x = hull.x
    xr = x - g_body[0]
    zr = g_body[2] - T  # height of G above the water line

    def sec_at(w):
        with _warnings.catch_warnings():
            _warnings.simplefilter("ignore")
            return table.at(np.atleast_1d(np.asarray(w, dtype=float)))

    def hp(w):
        s = sec_at(w)
        a33, b33 = np.nan_to_num(s.a33), np.nan_to_num(s.b33)
        return {"A33": _trapz_x(a33, x), "A35": _trapz_x(xr[:, None] * a33, x),
                "A55": _trapz_x(xr[:, None] ** 2 * a33, x), "B33": _trapz_x(b33, x),
                "B35": _trapz_x(xr[:, None] * b33, x), "B55": _trapz_x(xr[:, None] ** 2 * b33, x)}

    def roll(w):
        s = sec_at(w)
        a44 = s.a44 + 2 * zr * s.a24 + zr**2 * s.a22  # transfer O -> G (seakeeping.roll._transfer)
        b44 = s.b44 + 2 * zr * s.b24 + zr**2 * s.b22
        a24, a42 = s.a24 + zr * s.a22, s.a42 + zr * s.a22
        A44, A22 = _trapz_x(a44, x), _trapz_x(s.a22, x)
        A_eff = A44 - _trapz_x(a42, x) * _trapz_x(a24, x) / (mass + A22)
        return {"A44": A44, "A44_eff": A_eff, "B44": _trapz_x(b44, x)}

    c33 = rho * G * hs.waterplane_area_m2
    c55 = rho * G * hs.volume_m3 * hs.gml_m
    c44 = rho * G * hs.volume_m3 * hs.gmt_m
    w3, ok3 = _solve_natural(lambda w: hp(w)["A33"][0], c33, mass, w_lo, w_hi)
    w5, ok5 = _solve_natural(lambda w: hp(w)["A55"][0], c55, I55, w_lo, w_hi)
    roll_memory = bool(roll_memory and radiation == "cummins")
    # the memory kernel is the sway-fixed B44, so its natural frequency uses the sway-fixed A44
    roll_key = "A44_eff" if roll_added_inertia == "sway_free" and not roll_memory else "A44"
    if c44 > 0:
        w4, ok4 = _solve_natural(lambda w: roll(w)[roll_key][0], c44, I44, w_lo, w_hi)
    else:
        w4, ok4 = 0.5 * math.sqrt(2 * G / max(hs.bwl_m, 1e-9)), False
        warnings.append(f"GM_T = {hs.gmt_m:.4g} m is not positive: the upright ship is unstable; roll added "
                        f"inertia taken at {w4:.3g} rad/s")
    for ok, name in ((ok3, "heave"), (ok5, "pitch"), (ok4 or c44 <= 0, "roll")):
        if not ok:
            warnings.append(f"{name} natural frequency outside the sectional table: taken without added mass")
    w_r = float(omega_roll_radps) if omega_roll_radps is not None else w4
    rcoef = roll(w_r)
    A44 = float(A44_kgm2) if A44_kgm2 is not None else float(rcoef[roll_key][0])
    if not (math.isfinite(A44) and A44 >= 0):
        raise InputError("A44_kgm2", f"must be a finite number >= 0, got {A44}")

    if omega_heave_pitch_radps is not None:
        if not (math.isfinite(omega_heave_pitch_radps) and omega_heave_pitch_radps > 0):
            raise InputError("omega_heave_pitch_radps", "must be > 0 rad/s")
        wh = wp = wc = float(omega_heave_pitch_radps)
    else:
        wh, wp, wc = w3, w5, math.sqrt(w3 * w5)
    ch, cp_, cc = hp(wh), hp(wp), hp(wc)
    const = {"A33": float(ch["A33"][0]), "B33": float(ch["B33"][0]), "A55": float(cp_["A55"][0]),
             "B55": float(cp_["B55"][0]), "A35": float(cc["A35"][0]), "B35": float(cc["B35"][0])}

    mm = np.diag([mass, I44 + A44, I55])
    bm = np.zeros((3, 3))
    info_rad: dict = {"radiation": radiation}
    mem_omega = mem_b = None
    window = None
    if radiation == "constant":
        mm[0, 0] += const["A33"]
        mm[2, 2] += const["A55"]
        mm[0, 2] = mm[2, 0] = const["A35"]
        if radiation_damping:
            bm[0, 0], bm[2, 2] = const["B33"], const["B55"]
            bm[0, 2] = bm[2, 0] = const["B35"]
        info_rad["omega_radiation_radps"] = {"heave": wh, "pitch": wp, "coupling": wc, "roll": w_r}
    else:
        window = float(kernel_window_s) if kernel_window_s is not None else 12.0 * math.sqrt(L / G)
        if not (math.isfinite(window) and window > 0):
            raise InputError("kernel_window_s", "must be > 0 s")

        def bmat(w):
            c = hp(w)
            out = np.zeros((np.size(w), 3, 3))
            out[:, 0, 0], out[:, 2, 2] = c["B33"], c["B55"]
            out[:, 0, 2] = out[:, 2, 0] = c["B35"]
            if roll_memory:
                out[:, 1, 1] = roll(w)["B44"]
            return out

        dg = damping_grid(bmat, w_lo, w_hi, d_omega=math.pi / (4.0 * window))
        mem_omega, mem_b = dg.omega, dg.damping
        # Ogilvie: A(inf) from the table nodes away from its ends
        wfit = table.grid[(table.grid >= 3 * w_lo) & (table.grid <= w_hi / 1.06)]
        cf = hp(wfit)
        amat = np.zeros((wfit.size, 3, 3))
        amat[:, 0, 0], amat[:, 2, 2] = cf["A33"], cf["A55"]
        amat[:, 0, 2] = amat[:, 2, 0] = cf["A35"]
        if roll_memory:
            amat[:, 1, 1] = roll(wfit)["A44"]
        a_inf, a_std = ogilvie_added_mass(wfit, amat, mem_omega, mem_b, window)
        mm[0, 0] += a_inf[0, 0]
        mm[2, 2] += a_inf[2, 2]
        mm[0, 2] = mm[2, 0] = a_inf[0, 2]
        if roll_memory:
            mm[1, 1] = I44 + a_inf[1, 1]
        info_rad.update({"kernel_window_s": window, "A33_inf_kg": float(a_inf[0, 0]),
                         "A35_inf_kgm": float(a_inf[0, 2]), "A55_inf_kgm2": float(a_inf[2, 2]),
                         "A_inf_spread_rel": {"A33": float(a_std[0, 0] / abs(a_inf[0, 0])),
                                              "A55": float(a_std[2, 2] / abs(a_inf[2, 2]))},
                         "kernel_omega_max_radps": dg.omega_end, "roll_memory": roll_memory})
        if roll_memory:
            info_rad["A44_inf_kgm2"] = float(a_inf[1, 1])
        info_rad["omega_radiation_radps"] = {"roll": w_r}

    fr = np.array([d in free_set for d in _DOFS])
    model = ThreeDofModel(hull=hull, loading=loading, geom=geom, clipper=clipper, rho=rho, mass_kg=mass,
                          I44_kgm2=I44, I55_kgm2=I55, g_body=g_body, trim0_rad=float(bal.trim), z_g0_m=z_g0,
                          draft_m=T, free=fr, mass_matrix=mm, damping_matrix=bm, radiation=radiation, smith=smith,
                          smith_depth_m=depth, beam_m=beam, diffraction=diffraction, table=table,
                          stiffness=np.zeros((3, 3)), memory_omega=mem_omega, memory_damping=mem_b,
                          memory_window_s=window, roll_memory=roll_memory,
                          vanishing_deg=calm_vanishing_angle_deg(hull, loading), warnings=warnings)

    # linearised stiffness and the calm residual
    steps = (1e-4 * T, 1e-5, 1e-6)
    cmat = np.zeros((3, 3))
    zero = np.zeros(x.size)
    for j in range(3):
        dq = np.zeros(3)
        dq[j] = steps[j]
        fp = model._hydro(*dq, zero)[:3]
        fm = model._hydro(*(-dq), zero)[:3]
        cmat[:, j] = -(np.array(fp) - np.array(fm)) / (2 * steps[j])
    model.stiffness = cmat
    res = model._hydro(0.0, 0.0, 0.0, zero)
    weight = mass * G
    if abs(res[0]) > 1e-6 * weight or abs(res[2]) > 1e-6 * weight * L:
        warnings.append(f"the calm equilibrium leaves a residual force {res[0]:.3g} N / moment {res[2]:.3g} N m")

    # natural periods: the uncoupled formulas (brief) and the coupled linear system
    a33_n, a55_n = hp(w3)["A33"][0], hp(w5)["A55"][0]
    T3 = 2 * math.pi * math.sqrt((mass + a33_n) / c33)
    T5 = 2 * math.pi * math.sqrt((I55 + a55_n) / c55) if c55 > 0 else float("nan")
    a44_n = float(roll(w4)[roll_key][0]) if roll_memory else A44
    T4 = 2 * math.pi * math.sqrt((I44 + a44_n) / c44) if c44 > 0 else float("inf")
    idx = np.flatnonzero(fr)
    coupled = {}
    try:
        ev = np.linalg.eigvals(np.linalg.solve(mm[np.ix_(idx, idx)], cmat[np.ix_(idx, idx)]))
        coupled = sorted(float(2 * math.pi / math.sqrt(e.real)) for e in ev if e.real > 0)
    except np.linalg.LinAlgError:
        coupled = []
    model.info = {
        "model": "3dof", "free_dofs": [d for d in _DOFS if d in free_set], "mass_kg": mass, "volume_m3": cond.volume,
        "I44_kgm2": I44, "I55_kgm2": I55, "kxx_m": loading.kxx_m, "kyy_m": kyy,
        "A33_kg": float(mm[0, 0] - mass), "A35_kgm": float(mm[0, 2]), "A55_kgm2": float(mm[2, 2] - I55),
        "A44_kgm2": float(mm[1, 1] - I44), "A44_source": ("A44(inf), sway fixed (roll memory)" if roll_memory
                       else "given" if A44_kgm2 is not None else roll_added_inertia),
        "B33_Nspm": float(bm[0, 0]), "B35_Ns_per_rad": float(bm[0, 2]), "B55_Nms_per_rad": float(bm[2, 2]),
        "constant_coefficients": {"A33_kg": const["A33"], "A35_kgm": const["A35"], "A55_kgm2": const["A55"],
                                  "B33_Nspm": const["B33"], "B35_Ns_per_rad": const["B35"],
                                  "B55_Nms_per_rad": const["B55"]},
        "roll_potential_B44_Nms_per_rad": float(rcoef["B44"][0]),
        "C33_Npm": float(cmat[0, 0]), "C35_N_per_rad": float(cmat[0, 2]), "C53_Nm_per_m": float(cmat[2, 0]),
        "C55_Nm_per_rad": float(cmat[2, 2]), "C44_Nm_per_rad": float(cmat[1, 1]),
        "GM_T_m": hs.gmt_m, "GM_L_m": hs.gml_m, "waterplane_area_m2": hs.waterplane_area_m2, "LCF_m": hs.lcf_m,
        "draft_m": T, "calm_trim_deg": cond.trim_deg, "length_m": L,
        "omega_heave_radps": w3, "omega_pitch_radps": w5, "omega_roll_radps": w4,
        "natural_period_heave_s": T3, "natural_period_pitch_s": T5, "natural_period_roll_s": T4,
        "natural_periods_coupled_s": coupled,
        "calm_residual": {"heave_N": res[0], "roll_Nm": res[1], "pitch_Nm": res[2]},
        "smith": smith, "smith_depth_m": depth.tolist(), "diffraction": diffraction,
        **info_rad,
    }
    return model


def simulate_3dof(hull: Hull, loading: Loading, seaway: Seaway, *, duration_s: float, dt_s: float,
                  initial_roll_deg: float = 0.0, initial_heave_m: float = 0.0, initial_pitch_deg: float = 0.0,
                  damping: RollDamping | None = None, radiation: str = "constant", output_dt_s: float | None = None,
                  ramp_s: float = 0.0, progress: Progress | None = None, model: ThreeDofModel | None = None,
                  **model_options) -> RollTimeSeries:
    """Build (or reuse ``model``, then ``radiation`` and ``model_options`` are ignored) and run a
    3-DOF simulation; ``model_options`` go to :func:`three_dof_model`. See
    :meth:`ThreeDofModel.simulate`."""
    if model is None:
        model = three_dof_model(hull, loading, radiation=radiation, **model_options)
    return model.simulate(seaway, duration_s=duration_s, dt_s=dt_s, initial_roll_deg=initial_roll_deg,
                          initial_heave_m=initial_heave_m, initial_pitch_deg=initial_pitch_deg, damping=damping,
                          output_dt_s=output_dt_s, ramp_s=ramp_s, progress=progress)
