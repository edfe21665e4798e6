"""Running attitude from captive-test forces: the sinkage and trim at which buoyancy and the
dynamic forces carry the weight and balance the trimming moment about G (Ikeda et al. 1993, the
database approach of seed 000 section 3.1).

At a speed U (Fn = U / sqrt(g L), L the waterline length at rest), unknowns the sinkage s of G
(down +, from its position at rest) and the trim theta (bow up +), rotating about G:

    rho g V(s, theta) + F_z(Fn, theta, s) = W
    M_B(s, theta) + M_y(Fn, theta, s) = 0        (bow-up moments about G)

V and M_B are the hydrostatics of the hull clipped exactly at the plane that lies d0 + s above
G along the vertical (d0 that height at rest); F_z and M_y are the database's, between its cells
(:mod:`.interpolation`) and Froude-scaled (:mod:`.scaling`). Newton's method with a
finite-difference Jacobian, steps halved until the residual falls, each speed started from the
last. The thrust's own moment and any change of the forces with heel are not modelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..constants import G, WATER_DENSITY
from ..equilibrium import float_upright, lever_moments
from ..hull.types import Hull
from ..hydrostatics import hydrostatics, reference_x
from ..loading import Loading
from ..section_integrals import StationGeometry, integrate
from ..stability.gz import RunningAttitude
from .interpolation import CaptiveForces
from .pose import plane_about_g, rest_offset
from .scaling import FroudeScaling

_TOL = 1e-9
_MAX_ITER = 60
_MAX_TRIM_STEP = math.radians(2.0)


@dataclass
class AttitudePoint:
    """The balance at one speed (ship scale, SI)."""

    speed_mps: float
    froude_number: float
    sinkage_m: float
    trim_deg: float
    lift_N: float
    moment_Nm: float
    resistance_N: float | None
    buoyancy_N: float
    converged: bool
    inside: bool
    warnings: list[str] = field(default_factory=list)


@dataclass
class Setup:
    """The hull at rest in its loading, and the database scaled to it."""

    hull: Hull
    geom: StationGeometry
    cond: object
    d0: float
    weight_n: float
    rho: float
    scaling: FroudeScaling
    forces: CaptiveForces
    warnings: list[str] = field(default_factory=list)

    @property
    def rest_trim(self) -> float:
        return self.cond.upright.trim

    def plane(self, sinkage_m: float, trim_rad: float) -> tuple[np.ndarray, float]:
        return plane_about_g(self.cond.g, self.d0, sinkage_m, trim_rad)

    def dynamic(self, fn: float, trim_rad: float, sinkage_m: float) -> dict[str, float]:
        raw = self.forces.at(fn, math.degrees(trim_rad), self.scaling.sinkage_to_model(sinkage_m))
        # A force the database lacks is taken as zero (said in the warnings); Fx only reports.
        return {"Fx_N": float(self.scaling.surge_force(raw["Fx_N"], fn)),
                "Fz_N": float(self.scaling.force(np.nan_to_num(raw["Fz_N"]))),
                "My_Nm": float(self.scaling.moment(np.nan_to_num(raw["My_Nm"])))}

    def residual(self, fn: float, sinkage_m: float, trim_rad: float) -> tuple[np.ndarray, dict]:
        n, c = self.plane(sinkage_m, trim_rad)
        vol = integrate(self.geom, n, c)
        buoyancy = self.rho * G * vol.volume
        _, trim_lever = lever_moments(vol, n, self.cond.g)
        dyn = self.dynamic(fn, trim_rad, sinkage_m)
        length = self.scaling.length_m
        r = np.array([(buoyancy + dyn["Fz_N"] - self.weight_n) / self.weight_n,
                      (-buoyancy * trim_lever + dyn["My_Nm"]) / (self.weight_n * length)])
        return r, {**dyn, "buoyancy_N": buoyancy}


def setup(hull: Hull, loading: Loading, forces: CaptiveForces) -> Setup:
    """The hull floating at rest in ``loading`` and ``forces`` scaled to it."""
    geom = StationGeometry.from_hull(hull)
    cond = float_upright(hull, loading, geom)
    rho = WATER_DENSITY[loading.water]
    rest = hydrostatics(hull, cond.draft_m, cond.trim_deg, rho=rho, geom=geom)
    db = forces.db
    scaling = FroudeScaling(scale=db.scale, water_model=db.water, water_ship=loading.water, rho_model=db.rho,
                            rho_ship=rho, length_m=rest.lwl_m, wetted_m2=rest.wetted_surface_m2)
    d0 = rest_offset(cond)
    warnings = [f"the captive database has no {name}: {what} taken as zero" for name, what in
                (("Fz_N", "the dynamic lift"), ("My_Nm", "the dynamic trim moment")) if not forces.has(name)]
    return Setup(hull, geom, cond, d0, rho * G * cond.volume, rho, scaling, forces, warnings)


def _solve(st: Setup, fn: float, s0: float, t0: float) -> tuple[float, float, np.ndarray, dict, bool]:
    draft = max(st.cond.draft_m, 1e-6)
    hs, ht = 1e-6 * draft, 1e-6
    s, t = s0, t0
    f, info = st.residual(fn, s, t)
    for _ in range(_MAX_ITER):
        if np.all(np.isfinite(f)) and np.max(np.abs(f)) < _TOL:
            return s, t, f, info, True
        f_s, _ = st.residual(fn, s + hs, t)
        f_t, _ = st.residual(fn, s, t + ht)
        jac = np.column_stack([(f_s - f) / hs, (f_t - f) / ht])
        try:
            step = np.linalg.solve(jac, -f)
        except np.linalg.LinAlgError:
            break
        if not np.all(np.isfinite(step)):
            break
        step *= min(1.0, _MAX_TRIM_STEP / max(abs(step[1]), 1e-300), 0.25 * draft / max(abs(step[0]), 1e-300))
        norm = np.max(np.abs(f))
        for _ in range(20):
            f_new, info_new = st.residual(fn, s + step[0], t + step[1])
            if np.all(np.isfinite(f_new)) and np.max(np.abs(f_new)) < norm:
                break
            step *= 0.5
        else:
            break
        s, t, f, info = s + step[0], t + step[1], f_new, info_new
    ok = bool(np.all(np.isfinite(f)) and np.max(np.abs(f)) < 1e3 * _TOL)
    return s, t, f, info, ok


def balance_at(st: Setup, speed_mps: float, start: tuple[float, float] | None = None) -> AttitudePoint:
    """The running attitude at ``speed_mps`` (started from ``start`` = (sinkage, trim [rad]))."""
    fn = float(st.scaling.froude(speed_mps))
    s0, t0 = start if start is not None else (0.0, st.rest_trim)
    s, t, f, info, ok = _solve(st, fn, s0, t0)
    warnings = []
    inside = st.forces.inside(fn, math.degrees(t), float(st.scaling.sinkage_to_model(s)))
    if not ok:
        warnings.append(f"{speed_mps:g} m/s (Fn {fn:.3f}): no balance of weight and trim moment found "
                        f"(residual {np.max(np.abs(f)):.2g})")
    elif fn < st.forces.froude_min:
        warnings.append(f"{speed_mps:g} m/s (Fn {fn:.3f}) is below the lowest Froude number measured "
                        f"({st.forces.froude_min:.3g}): the forces there are those at it times (Fn/Fn_min)^2")
    elif not inside:
        warnings.append(f"{speed_mps:g} m/s (Fn {fn:.3f}): the balance at trim {math.degrees(t):.2f} deg, sinkage "
                        f"{s:.4g} m lies outside the measured cells; the forces there are extrapolated")
    resistance = -info["Fx_N"] if np.isfinite(info["Fx_N"]) else None
    return AttitudePoint(speed_mps=float(speed_mps), froude_number=fn, sinkage_m=float(s), trim_deg=math.degrees(t),
                         lift_N=info["Fz_N"], moment_Nm=info["My_Nm"], resistance_N=resistance,
                         buoyancy_N=info["buoyancy_N"], converged=ok, inside=inside, warnings=warnings)


def running_attitude(hull: Hull, loading: Loading, forces: CaptiveForces, speeds_mps,
                     progress: Callable[[float, str], None] | None = None) -> tuple[Setup, list[AttitudePoint]]:
    """The running attitude at each speed [m/s], in the order given."""
    st = setup(hull, loading, forces)
    speeds = [float(v) for v in speeds_mps]
    order = np.argsort(speeds, kind="stable")
    points: list[AttitudePoint | None] = [None] * len(speeds)
    start = None
    for k, i in enumerate(order):
        point = balance_at(st, speeds[i], start)
        points[i] = point
        if point.converged:
            start = (point.sinkage_m, math.radians(point.trim_deg))
        if progress is not None:
            progress((k + 1) / len(speeds), f"{speeds[i]:g} m/s")
    return st, points


def as_running_attitude(st: Setup, point: AttitudePoint) -> RunningAttitude:
    """The point as the GZ curve's :class:`RunningAttitude` (sinkage at the LCG along the hull's
    vertical), holding exactly the plane of the balance."""
    n, c = st.plane(point.sinkage_m, math.radians(point.trim_deg))
    x_s = float(st.cond.g[0])
    static_draft = st.cond.draft_m - (x_s - reference_x(st.hull)) * math.tan(math.radians(st.cond.trim_deg))
    return RunningAttitude((c - n[0] * x_s) / n[2] - static_draft, point.trim_deg)
