"""Job kinds ``roll_simulation`` and ``roll_decay``: roll in the time domain (issue 5).

``roll_simulation``: 1-DOF (GZ on the wave, :mod:`hullab.physics.roll.one_dof`) or 3-DOF
heave-roll-pitch (instantaneous Froude-Krylov, :mod:`hullab.physics.roll.three_dof`) in calm
water, a regular wave or a long-crested JONSWAP sea, at any speed and heading.
``roll_decay``: free decay from an initial heel in calm water at speed, with the period and
damping read back from the record (:func:`hullab.physics.roll.timeseries.decay_analysis`).
Arrays are stored at ``output_dt_s`` (at most ``MAX_OUTPUT`` samples) to 5 significant digits.
"""

from __future__ import annotations

import math

from hullab.contracts.params.roll import RollDecayParams, RollSimulationParams
from hullab.physics.roll import seaway as sw
from hullab.physics.roll.damping import ikeda_roll_damping
from hullab.physics.roll.mathieu import operating_point
from hullab.physics.roll.one_dof import one_dof_model, simulate_1dof
from hullab.physics.roll.three_dof import simulate_3dof
from hullab.physics.roll.timeseries import RollTimeSeries, decay_analysis
from hullab.physics.seakeeping.roll import roll_natural_frequency

from ...contracts.results.roll import RollDecayResult, RollSimulationResult
from ...contracts.roll_case import check_case, steps_error
from ..registry import JobContext, JobKind, columns_to_csv, register

MAX_OUTPUT = 6000
UNITS = {"time_s": "s", "roll_deg": "deg", "roll_rate_degps": "deg/s", "pitch_deg": "deg (bow up +)",
         "heave_m": "m (up +)", "wave_m": "m (at G's station)", "max_roll_deg": "deg"}


def _output_dt(duration_s: float, dt_s: float, requested: float | None) -> float:
    return max(dt_s, requested or 0.0, duration_s / MAX_OUTPUT)


def _progress(ctx: JobContext, lo: float, hi: float):
    return lambda f, msg="": ctx.progress(lo + (hi - lo) * f, msg)


def _simulate(p, hull, loading, seaway: sw.Seaway, ctx: JobContext, *, duration_s: float, dt_s: float,
              initial_roll_deg: float, model: str, radiation: str = "constant") -> tuple[RollTimeSeries, dict]:
    """Run one simulation; returns the series and the model facts (omega_phi, table GM variation...)."""
    out_dt = _output_dt(duration_s, dt_s, getattr(p, "output_dt_s", None))
    if model == "3dof":

        damping = p.given_damping() or _ikeda_3dof(p, hull, loading, seaway)
        ctx.progress(0.05, "3-DOF: building the model")
        series = simulate_3dof(hull, loading, seaway, duration_s=duration_s, dt_s=dt_s,
                               initial_roll_deg=initial_roll_deg, damping=damping, radiation=radiation,
                               output_dt_s=out_dt, progress=_progress(ctx, 0.1, 1.0))
        info = series.info
        # The same names as the 1-DOF model's facts, so that a result reads the same for both models.
        info.setdefault("omega_phi_radps", info.get("omega_roll_radps"))
        info.setdefault("roll_period_s", info.get("natural_period_roll_s"))
        info.setdefault("gm_m", info.get("GM_T_m"))
        if "I44_kgm2" in info and "A44_kgm2" in info:
            info.setdefault("roll_inertia_kgm2", info["I44_kgm2"] + info["A44_kgm2"])
        return series, {"omega_phi_radps": info["omega_phi_radps"], "table": None, "damping": damping}
    ctx.progress(0.0, "restoring in waves")
    m = one_dof_model(hull, loading, seaway, damping=p.given_damping(), ikeda_amplitude_deg=p.ikeda_amplitude_deg,
                      bilge_keels=p.bilge_keels_arg(), added_inertia_kgm2=p.added_inertia_kgm2,
                      duration_s=duration_s, progress=_progress(ctx, 0.0, 0.5))
    series = simulate_1dof(m, seaway, duration_s=duration_s, dt_s=dt_s, initial_roll_deg=initial_roll_deg,
                           output_dt_s=out_dt, progress=_progress(ctx, 0.5, 1.0))
    return series, {"omega_phi_radps": m.omega_phi_radps, "table": m.table, "damping": m.damping, "model": m}


def _ikeda_3dof(p, hull, loading, seaway):

    _, w1, _ = roll_natural_frequency(hull, loading)
    return ikeda_roll_damping(hull, loading, w1, math.radians(p.ikeda_amplitude_deg), seaway.speed_mps,
                              p.bilge_keels_arg())


def _operating_point(seaway: sw.Seaway, facts: dict, amplitude_deg: float) -> dict | None:
    """The regular wave's point on the Ince-Strutt chart: h = dGM/GM from the table, the damping
    ratio at the reference amplitude (``ikeda_amplitude_deg``, as the ``ince_strutt`` kind), w_e
    and w_phi."""
    table, m = facts.get("table"), facts.get("model")
    if seaway.kind != "regular" or table is None or m is None or m.equivalent_wave_length_m is None:
        return None
    var = table.gm_variation()
    gm, dgm = var["gm_mean_m"][0], var["delta_gm_m"][0]
    if not gm > 0:
        return {"h": None, "unstable": None, "warnings": [f"mean GM on the wave {gm:.3g} m is not positive"]}
    we = abs(float(seaway.omega_e[0]))
    amp = math.radians(amplitude_deg)
    zeta = m.damping.equivalent_linear(m.omega_phi_radps, amp) / (2 * m.inertia_kgm2 * m.omega_phi_radps)
    if we <= 0:
        return None
    op = operating_point(gm, dgm, m.omega_phi_radps, we, zeta)
    return {"delta": op.delta, "eps": op.eps, "c": op.c, "unstable": op.unstable, "h": op.h, "zeta": zeta,
            "gm_mean_m": gm, "delta_gm_m": dgm, "warnings": op.warnings}


def run_simulation(p: RollSimulationParams, ctx: JobContext) -> dict:
    hull, loading = ctx.hull(p.hull_id), p.to_loading()
    seaway = p.wave.seaway(p.heading_deg, p.speed_mps)
    series, facts = _simulate(p, hull, loading, seaway, ctx, duration_s=p.duration_s, dt_s=p.dt_s,
                              initial_roll_deg=p.initial_roll_deg, model=p.model, radiation=p.radiation)
    out = series.to_dict()
    omega = facts["omega_phi_radps"]
    out["encounter"] = sw.regular_encounter(seaway, omega) if omega else None
    out["operating_point"] = _operating_point(seaway, facts, p.ikeda_amplitude_deg)
    out["units"] = UNITS
    return out


def run_decay(p: RollDecayParams, ctx: JobContext) -> dict:
    hull, loading = ctx.hull(p.hull_id), p.to_loading()
    seaway = sw.calm(180.0, p.speed_mps)

    _, w1, _ = roll_natural_frequency(hull, loading)
    period = 2 * math.pi / w1
    dt = p.dt_s or period / 100
    duration = p.duration_s or 15 * period
    if steps_error(duration, dt):
        raise ValueError(steps_error(duration, dt)[0][2])
    series, facts = _simulate(p, hull, loading, seaway, ctx, duration_s=duration, dt_s=dt,
                              initial_roll_deg=p.initial_roll_deg, model=p.model, radiation=p.radiation)
    m = facts.get("model")
    inertia = m.inertia_kgm2 if m is not None else series.info.get("roll_inertia_kgm2")
    d = decay_analysis(series.time_s, series.roll_deg, inertia)
    out = series.to_dict()
    decay = d.to_dict()
    if m is not None:
        decay["linear_period_s"] = 2 * math.pi * math.sqrt(m.inertia_kgm2 / (m.weight_N * m.gm_m))
        decay["formula"] = "2 pi sqrt((I44 + A44)/(W GM)), GM from the GZ slope"
    else:
        decay["linear_period_s"] = series.info.get("roll_period_s")
    decay["period_error_percent"] = (100 * (d.period_s / decay["linear_period_s"] - 1)
                                     if decay["linear_period_s"] else None)
    out["decay"] = decay
    out["units"] = {**UNITS, "decay.B1_Nms_per_rad": "N m s/rad", "decay.B2_Nms2_per_rad2": "N m s^2/rad^2"}
    out["warnings"] = out["warnings"] + d.warnings
    return out


def _series_csv(result: dict) -> str:

    keys = ("time_s", "roll_deg", "roll_rate_degps", "pitch_deg", "heave_m", "wave_m")
    return columns_to_csv({k: result[k] for k in keys if k in result})


def _check(p, hulls):
    return check_case(p, hulls)


register(JobKind(name="roll_simulation", result_model=RollSimulationResult, title="Roll in the time domain (1-DOF or 3-DOF, waves)",
                 params_model=RollSimulationParams, run=run_simulation, to_csv=_series_csv, check=_check))
register(JobKind(name="roll_decay", result_model=RollDecayResult, title="Roll decay from an initial heel (period, damping)",
                 params_model=RollDecayParams, run=run_decay, to_csv=_series_csv, check=_check))
