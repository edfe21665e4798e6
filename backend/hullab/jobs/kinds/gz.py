"""Job kind ``gz``: a GZ curve with its derived values and the intact-stability criteria.

Criteria (IS Code 2008 Part A 2.2, and 2.3 when ``weather`` gives the windage; HSC Code
monohull) are assessed on the calm-water curve, as the codes intend; with a wave the calm, crest and trough curves are returned side by side
(seed 001 Figs. 8-10), and with a running attitude its curve beside the static one; solved from
the captive database (``attitude.from: captive``), the curves at rest, at the running trim alone
and with the dynamic lift (seed 000 section 5).
"""

from __future__ import annotations

import csv
import io

import numpy as np

from hullab.contracts.params.gz import GZParams
from hullab.physics.captive.attitude import as_running_attitude, running_attitude
from hullab.physics.captive.interpolation import CaptiveForces
from hullab.physics.errors import InputError
from hullab.physics.equilibrium import float_upright
from hullab.physics.hydrostatics import hydrostatics, reference_x
from hullab.physics.loading import Loading
from hullab.physics.stability.criteria import criteria_summary, hsc_code_monohull, is_code_2008_general
from hullab.physics.stability.derived import derived_quantities
from hullab.physics.stability.gz import RunningAttitude, gz_curve
from hullab.physics.stability.weather_case import weather_case
from hullab.physics.waves import RegularWave

from ...contracts.loading import floating_problems
from ...contracts.results.stability import GZResult
from ..registry import JobContext, JobKind, register


def _loading(p: GZParams) -> Loading:
    return p.loading.to_loading(p.water)


def _curve_brief(curve) -> dict:
    d = curve.to_dict()
    return {k: d[k] for k in ("heel_deg", "gz_m", "kn_m", "trim_deg", "draft_m", "warnings")}


def check(p: GZParams, hulls: dict) -> list[tuple[str, str]]:
    """Submit-time check: the loading must float the hull upright (milliseconds of work)."""
    return floating_problems(hulls[p.hull_id], _loading(p))


def run(p: GZParams, ctx: JobContext) -> dict:
    hull = ctx.hull(p.hull_id)
    loading = _loading(p)
    heels = p.heels()
    cond = float_upright(hull, loading)
    upright = hydrostatics(hull, cond.draft_m, cond.trim_deg, KG_m=loading.KG_fluid_m, rho=loading.rho)

    parts: dict[str, dict] = {"calm": {}}
    solved = None
    if p.wave:
        crest = p.wave.crest_x_m if p.wave.crest_x_m is not None else reference_x(hull)
        parts["crest"] = {"wave": RegularWave(p.wave.length_m, p.wave.height_m, crest)}
        parts["trough"] = {"wave": RegularWave(p.wave.length_m, p.wave.height_m, crest + 0.5 * p.wave.length_m)}
    elif p.attitude and p.attitude.source == "captive":
        solved, captive_setup = _captive_attitude(p, hull, loading, ctx)
        parts["running_attitude"] = {"held_trim_deg": solved.trim_deg}
        parts["dynamic_lift"] = {"attitude": as_running_attitude(captive_setup, solved)}
    elif p.attitude:
        parts["running"] = {"attitude": RunningAttitude(p.attitude.sinkage_m, p.attitude.trim_deg, p.attitude.x_m)}
    curves = {}
    for k, (part, kwargs) in enumerate(parts.items()):
        def progress(frac, msg, k=k, part=part):
            ctx.progress((k + frac) / len(parts), f"{part}: {msg}")

        curves[part] = gz_curve(hull, loading, heels, trim=p.trim, progress=progress, **kwargs)

    calm = curves["calm"]
    primary = curves["crest"] if p.wave else curves.get("running", curves.get("dynamic_lift", calm))
    derived = _derived(calm, upright.gmt_m, p.flooding_angle_deg)
    weather = _weather(p, hull, loading, calm) if p.weather else None
    criteria = is_code_2008_general(derived, gm0_m=upright.gmt_m, weather=weather) + hsc_code_monohull(
        derived, gm0_m=upright.gmt_m
    )
    result = primary.to_dict()
    result.update(
        condition=primary.condition,
        equilibrium={**calm.upright, "GM_m": upright.gmt_m, "KG_solid_m": loading.KG_m,
                     "free_surface_m": loading.free_surface_m},
        hydrostatics=upright.to_dict(),
        derived=derived,
        derived_primary=_derived(primary, None, p.flooding_angle_deg) if primary is not calm else derived,
        criteria=criteria,
        criteria_summary=criteria_summary(criteria),
        criteria_basis="calm water (IS Code and HSC Code assess the still-water curve)",
        warnings=sorted(set(primary.warnings + calm.warnings + derived.get("warnings", []))),
        units={"heel_deg": "deg", "gz_m": "m", "kn_m": "m", "trim_deg": "deg", "draft_m": "m"},
    )
    if weather is not None:
        result["weather"] = weather
        result["warnings"] = sorted(set(result["warnings"] + weather["warnings"]))
    if len(curves) > 1:
        result["overlay"] = {name: _curve_brief(c) for name, c in curves.items()}
    if solved is not None:
        result["attitude"] = {"from": "captive", **{k: getattr(solved, k) for k in (
            "speed_mps", "froude_number", "sinkage_m", "trim_deg", "lift_N", "moment_Nm", "resistance_N", "inside")},
            "curves": CAPTIVE_CURVES}
        result["warnings"] = sorted(set(result["warnings"] + captive_setup.warnings + solved.warnings))
    return result


#: What the three curves of a GZ at speed hold (seed 000 section 5, Fig. 23).
CAPTIVE_CURVES = {
    "calm": "at rest",
    "running_attitude": "the running trim held, the whole weight on the buoyancy (the attitude alone)",
    "dynamic_lift": "the running sinkage and trim: the buoyancy carries the weight less the dynamic lift, which acts "
                    "vertically through G and adds no roll moment; GZ is the buoyancy's righting moment over the weight",
}


def _captive_attitude(p: GZParams, hull, loading, ctx):
    """The running attitude at ``p.attitude.speed_mps`` from the hull's captive database."""
    st, (point,) = running_attitude(hull, loading, CaptiveForces(ctx.captive(p.hull_id)), [p.attitude.speed_mps])
    if not point.converged:
        raise InputError("attitude.speed_mps", point.warnings[0])
    return point, st


def _weather(p: GZParams, hull, loading, calm) -> dict:
    """IS Code 2.3 on the calm curve (at heels >= 0), extended to windward at the curve's own step."""
    heel, gz = np.asarray(calm.heel_deg), np.asarray(calm.gz_m)
    keep = heel >= 0
    step = float(np.median(np.diff(heel))) if heel.size > 1 else p.heel_step_deg
    w = p.weather
    return weather_case(hull, loading, windage_area_m2=w.windage_area_m2, windage_lever_m=w.windage_lever_m,
                        heel_deg=heel[keep], gz_m=gz[keep], deck_edge_angle_deg=calm.deck_edge_angle_deg,
                        flooding_angle_deg=p.flooding_angle_deg, bilge_keel_area_m2=w.bilge_keel_area_m2,
                        sharp_bilge=w.sharp_bilge, heel_step_deg=min(max(step, 0.25), 2.0), trim=p.trim)


def _derived(curve, gm_m, flooding_angle_deg) -> dict:
    heel, gz = np.asarray(curve.heel_deg), np.asarray(curve.gz_m)
    ok = np.isfinite(gz) & (heel >= 0)
    if ok.sum() < 4:
        return {"warnings": ["too few converged heels (>= 4 needed) for derived values"]}
    return derived_quantities(
        heel[ok], gz[ok], gm_m=gm_m, flooding_angle_deg=flooding_angle_deg,
        deck_edge_angle_deg=curve.deck_edge_angle_deg,
    )


def to_csv(result: dict) -> str:
    """One row per heel. One curve: ``gz_m``, ``kn_m``, ``trim_deg``, ``draft_m``. Several (a wave,
    a running attitude): each curve's columns named by it (``gz_calm_m``, ``gz_crest_m``, ...), so
    that no column leaves the reader to guess which condition it holds."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    overlay = result.get("overlay")
    if not overlay:
        cols = ["heel_deg", "gz_m", "kn_m", "trim_deg", "draft_m"]
        w.writerow(cols)
        rows = ([result[c][i] for c in cols] for i in range(len(result["heel_deg"])))
    else:
        quantities = (("gz", "m"), ("kn", "m"), ("trim", "deg"), ("draft", "m"))
        w.writerow(["heel_deg"] + [f"{q}_{name}_{unit}" for name in overlay for q, unit in quantities])
        rows = ([result["heel_deg"][i]] + [c[f"{q}_{unit}"][i] for c in overlay.values() for q, unit in quantities]
                for i in range(len(result["heel_deg"])))
    for row in rows:
        w.writerow(["" if v is None else v for v in row])
    return out.getvalue()


register(JobKind(name="gz", result_model=GZResult, title="GZ curve and intact-stability criteria", params_model=GZParams,
                 run=run, to_csv=to_csv, check=check,
                 captive_hull_ids=lambda p: [p.hull_id] if p.attitude and p.attitude.source == "captive" else []))
