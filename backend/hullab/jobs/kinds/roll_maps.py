"""Job kinds ``ince_strutt`` and ``susceptibility_map``: where parametric roll happens (issue 5).

``ince_strutt``: the stability chart of the damped Mathieu equation by Floquet multipliers
(:mod:`hullab.physics.roll.mathieu`), with the ship's operating point on a regular wave.
``susceptibility_map``: steady roll amplitude of the 1-DOF model over wave height x ship speed x
wave length (lambda/L) or frequency (seed 001 Figs. 18, 30-31). It fans out: one Celery part per
(height, wave) pair, which builds that wave's restoring table once and runs every speed.
"""

from __future__ import annotations

import csv
import io
import math

import numpy as np

from hullab.contracts.params.roll_maps import InceStruttParams, ShipPoint, SusceptibilityParams
from hullab.physics.constants import G
from hullab.physics.roll import seaway as sw
from hullab.physics.roll.damping import RollDamping, ikeda_roll_damping_speeds
from hullab.physics.roll.ikeda import roll_geometry
from hullab.physics.roll.mathieu import is_unstable, ship_to_standard
from hullab.physics.roll.one_dof import one_dof_model, simulate_1dof

from ...contracts.results.roll import InceStruttResult, SusceptibilityMapResult
from ...contracts.roll_case import check_case, steps_error
from ..registry import JobContext, JobKind, register


def _ship_point(s: ShipPoint, ctx: JobContext) -> dict:
    hull, loading = ctx.hull(s.hull_id), s.to_loading()
    length = s.wave_length_m or roll_geometry(hull, loading).L_m
    seaway = sw.regular(s.wave_height_m, length, s.heading_deg, s.speed_mps)
    m = one_dof_model(hull, loading, seaway, damping=s.given_damping(), ikeda_amplitude_deg=s.ikeda_amplitude_deg,
                      bilge_keels=s.bilge_keels_arg(), added_inertia_kgm2=s.added_inertia_kgm2, heel_max_deg=20.0,
                      progress=lambda f, msg="": ctx.progress(0.3 * f, msg))
    var = m.table.gm_variation()
    gm, dgm = var["gm_mean_m"][0], var["delta_gm_m"][0]
    we = abs(float(seaway.omega_e[0]))
    zeta = m.damping.equivalent_linear(m.omega_phi_radps, math.radians(s.ikeda_amplitude_deg)) / (
        2 * m.inertia_kgm2 * m.omega_phi_radps)
    out = {"gm_calm_m": m.gm_m, "gm_mean_m": gm, "delta_gm_m": dgm, "omega_phi_radps": m.omega_phi_radps,
           "omega_e_radps": we, "zeta": zeta, "wave_length_m": length, "warnings": list(m.warnings)}
    if gm > 0 and we > 0:
        delta, eps, c = (float(v) for v in ship_to_standard(dgm / gm, m.omega_phi_radps, we, zeta))
        out.update(delta=delta, eps=eps, c=c, h=dgm / gm, unstable=bool(is_unstable(delta, eps, c)))
    else:
        out.update(delta=None, eps=None, c=None, h=None, unstable=None)
        out["warnings"].append("no operating point: the mean GM on the wave is not positive or w_e = 0")
    return out


def run_ince_strutt(p: InceStruttParams, ctx: JobContext) -> dict:
    point = _ship_point(p.ship, ctx) if p.ship is not None else None
    if p.zeta is not None:
        zeta = p.zeta
    else:
        zeta = point["zeta"] if point is not None and p.c is None else 0.0
    delta = np.linspace(p.delta_min, p.delta_max, p.n_delta)
    eps = np.linspace(0.0, p.eps_max, p.n_eps)
    D, E = np.meshgrid(delta, eps)
    C = np.full_like(D, p.c) if p.c is not None else 2 * zeta * np.sqrt(np.maximum(D, 0.0))
    unstable = np.zeros(D.shape, dtype=bool)
    rows = max(1, p.n_eps // 20)
    for i in range(0, p.n_eps, rows):
        unstable[i:i + rows] = is_unstable(D[i:i + rows], E[i:i + rows], C[i:i + rows])
        ctx.progress(0.3 + 0.7 * (i + rows) / p.n_eps, f"Floquet multipliers, row {i + rows} of {p.n_eps}")
    return {
        "delta": delta.tolist(), "eps": eps.tolist(), "unstable": unstable.tolist(),
        "damping": {"zeta": zeta, "c": p.c, "form": "c constant" if p.c is not None else "c = 2 zeta sqrt(delta)"},
        "operating_point": point,
        "equation": "x'' + c x' + (delta + eps cos t) x = 0; delta = (w_phi/w_e)^2, eps = h delta, h = dGM/GM",
        "units": {"delta": "-", "eps": "-", "c": "-"},
    }


def _ince_hulls(p: InceStruttParams) -> list[int]:
    return [p.ship.hull_id] if p.ship is not None else []


def _ince_check(p: InceStruttParams, hulls: dict):
    return [(f"ship.{loc}", msg) for loc, msg in check_case(p.ship, hulls)] if p.ship is not None else []


def _wave_length(p: SusceptibilityParams, x: float, length: float) -> float:
    return x * length if p.x_axis == "lambda_over_L" else 2 * math.pi * G / x**2


def split_map(p: SusceptibilityParams, ctx: JobContext) -> list[dict]:
    """Shared work first (inertia, damping per speed), then one part per (height, wave)."""
    hull, loading = ctx.hull(p.hull_id), p.to_loading()
    base = one_dof_model(hull, loading, sw.calm(p.heading_deg), damping=RollDamping(),
                         added_inertia_kgm2=p.added_inertia_kgm2, heel_max_deg=10.0)
    given = p.given_damping()
    if given is not None:
        dampings = [given] * len(p.speeds_mps)
    else:
        dampings = ikeda_roll_damping_speeds(hull, loading, base.omega_phi_radps, math.radians(p.ikeda_amplitude_deg),
                                             p.speeds_mps, p.bilge_keels_arg())
    period = 2 * math.pi / base.omega_phi_radps
    common = {"A44_kgm2": base.A44_kgm2, "omega_phi_radps": base.omega_phi_radps, "length_m": base.length_m,
              "damping": [[d.B1, d.B2, d.B3] for d in dampings],
              "duration_s": p.duration_s or 40 * period, "dt_s": p.dt_s or period / 60,
              "warnings": sorted(set(base.warnings + [w for d in dampings for w in d.warnings]))}
    if steps_error(common["duration_s"], common["dt_s"]):
        raise ValueError(steps_error(common["duration_s"], common["dt_s"])[0][2])
    return [{"ih": ih, "ix": ix, **common} for ih in range(len(p.heights_m)) for ix in range(len(p.x_values))]


def run_map_part(p: SusceptibilityParams, part: dict, ctx: JobContext) -> dict:
    hull, loading = ctx.hull(p.hull_id), p.to_loading()
    height, lam = p.heights_m[part["ih"]], _wave_length(p, p.x_values[part["ix"]], part["length_m"])
    out = {"ih": part["ih"], "ix": part["ix"], "wave_length_m": lam, "amplitude": [], "max": [], "capsized": [],
           "omega_e": [], "warnings": []}
    if height / lam > 1 / 7:
        n = len(p.speeds_mps)
        out.update(amplitude=[None] * n, max=[None] * n, capsized=[None] * n, omega_e=[None] * n,
                   warnings=[f"H = {height:g} m on lambda = {lam:.4g} m is steeper than 1/7: not computed"])
        return out
    model = one_dof_model(hull, loading, sw.regular(height, lam, p.heading_deg, 0.0), damping=RollDamping(),
                          added_inertia_kgm2=part["A44_kgm2"], heel_step_deg=p.heel_step_deg)
    for speed, (b1, b2, b3) in zip(p.speeds_mps, part["damping"]):
        model.damping = RollDamping(b1, b2, b3, source="ikeda" if p.damping is None else "given")
        seaway = sw.regular(height, lam, p.heading_deg, speed)
        r = simulate_1dof(model, seaway, duration_s=part["duration_s"], dt_s=part["dt_s"],
                          initial_roll_deg=p.initial_roll_deg, output_dt_s=part["dt_s"] * 5)
        out["amplitude"].append(r.max_roll_deg if r.capsized else r.steady_amplitude_deg())
        out["max"].append(r.max_roll_deg)
        out["capsized"].append(r.capsized)
        out["omega_e"].append(float(seaway.omega_e[0]))
    out["warnings"] = sorted(set(model.warnings) - set(part["warnings"]))
    return out


def combine_map(p: SusceptibilityParams, parts: list[dict], ctx: JobContext) -> dict:
    nh, ns, nx = len(p.heights_m), len(p.speeds_mps), len(p.x_values)
    amp = [[[None] * nx for _ in range(ns)] for _ in range(nh)]
    mx = [[[None] * nx for _ in range(ns)] for _ in range(nh)]
    cap = [[[None] * nx for _ in range(ns)] for _ in range(nh)]
    ratio = [[None] * nx for _ in range(ns)]
    lengths = [None] * nx
    warnings: set[str] = set()
    omega_phi = None
    for part in parts:
        ih, ix = part["ih"], part["ix"]
        lengths[ix] = part["wave_length_m"]
        warnings.update(part["warnings"])
        for js in range(ns):
            amp[ih][js][ix] = part["amplitude"][js]
            mx[ih][js][ix], cap[ih][js][ix] = part["max"][js], part["capsized"][js]
            if part["omega_e"][js] is not None and part.get("omega_phi_radps"):
                ratio[js][ix] = abs(part["omega_e"][js]) / part["omega_phi_radps"]
        omega_phi = part.get("omega_phi_radps", omega_phi)
    return {
        "heading_deg": p.heading_deg, "speeds_mps": p.speeds_mps, "heights_m": p.heights_m, "x_axis": p.x_axis,
        "x_values": p.x_values, "wave_length_m": lengths, "roll_amplitude_deg": amp, "max_roll_deg": mx,
        "capsized": cap, "omega_e_over_omega_phi": ratio, "omega_phi_radps": omega_phi,
        "units": {"roll_amplitude_deg": "deg (largest |roll| over the last quarter of each record)",
                  "speeds_mps": "m/s", "heights_m": "m", "x_values": "-" if p.x_axis == "lambda_over_L" else "rad/s"},
        "warnings": sorted(warnings),
    }


def _map_part_with_facts(p, part, ctx):
    out = run_map_part(p, part, ctx)
    out["omega_phi_radps"] = part["omega_phi_radps"]
    return out


def run_map(p: SusceptibilityParams, ctx: JobContext) -> dict:
    """Everything in this process (no worker pool): the same parts, one after another."""
    parts = split_map(p, ctx)
    results = []
    for i, part in enumerate(parts):
        results.append(_map_part_with_facts(p, part, ctx))
        ctx.progress((i + 1) / len(parts), f"part {i + 1} of {len(parts)}")
    return combine_map(p, results, ctx)


def _map_csv(result: dict) -> str:

    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["height_m", "speed_mps", result["x_axis"], "wave_length_m", "roll_amplitude_deg", "max_roll_deg",
                "capsized", "omega_e_over_omega_phi"])
    for ih, hgt in enumerate(result["heights_m"]):
        for js, u in enumerate(result["speeds_mps"]):
            for ix, x in enumerate(result["x_values"]):
                w.writerow([hgt, u, x, result["wave_length_m"][ix], result["roll_amplitude_deg"][ih][js][ix],
                            result["max_roll_deg"][ih][js][ix], result["capsized"][ih][js][ix],
                            result["omega_e_over_omega_phi"][js][ix]])
    return out.getvalue()


register(JobKind(name="ince_strutt", result_model=InceStruttResult, title="Ince-Strutt chart (damped Mathieu) with the ship's operating point",
                 params_model=InceStruttParams, run=run_ince_strutt, hull_ids=_ince_hulls, check=_ince_check))
register(JobKind(name="susceptibility_map", result_model=SusceptibilityMapResult, title="Parametric-roll susceptibility map (speed x wave x height)",
                 params_model=SusceptibilityParams, run=run_map, to_csv=_map_csv, check=lambda p, h: check_case(p, h),
                 split=split_map, run_part=_map_part_with_facts, combine=combine_map))
