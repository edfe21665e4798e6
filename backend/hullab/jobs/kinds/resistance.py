"""Job kind ``resistance``: calm-water resistance and power over speed (Savitsky 1964 planing,
pre-planing below it), for one craft or several side by side.

A craft is given either as a stored hull and a loading (``hull_id`` + ``loading``: chine beam,
deadrise, LCG, VCG... are derived by :func:`~hullab.physics.resistance.from_hull.planing_craft_from_hull`)
or directly as Savitsky's inputs (``displacement_kg``, ``lcg_m`` forward of the transom,
``vcg_m`` above the keel, ``chine_beam_m``, ``deadrise_deg``). ``cases`` compares several
crafts at the same speeds (or Froude numbers): the result's ``cases`` lists every case and its
top-level arrays are those of the first, so a single-craft client reads a multi-case result
unchanged. In ``cases``, the thrust line, air drag and appendages given at the top level are
defaults that a case may override; the craft itself (hull or direct inputs) is per case.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import asdict

from hullab.contracts.params.resistance import SPEED_FIELDS, CraftFields, ResistanceParams
from hullab.physics.constants import G
from hullab.physics.resistance.craft import Appendage, PlaningCraft, ResistanceOptions
from hullab.physics.resistance.from_hull import planing_craft_from_hull
from hullab.physics.resistance.sweep import resistance_curve

from ...contracts.results.resistance import ResistanceResult
from ...physics.errors import location_of
from ..registry import JobContext, JobKind, register

KNOT_MPS = 1852.0 / 3600.0


def _extras(c: CraftFields) -> dict:
    return {
        "thrust_angle_deg": c.thrust_angle_deg or 0.0,
        "thrust_offset_m": c.thrust_offset_m or 0.0,
        "frontal_area_m2": c.frontal_area_m2 or 0.0,
        "air_drag_coefficient": 0.7 if c.air_drag_coefficient is None else c.air_drag_coefficient,
        "appendages": tuple(Appendage(a.drag_area_m2, a.name) for a in (c.appendages or ())),
        "flap_chord_m": c.flap_chord_m or 0.0,
        "flap_span_ratio": c.flap_span_ratio or 0.0,
        "flap_angle_deg": c.flap_angle_deg or 0.0,
    }


def build_craft(c: CraftFields, water: str, hull=None) -> tuple[PlaningCraft, list[str]]:
    """The :class:`PlaningCraft` of one case, and how it was derived (hull-based cases)."""
    if c.from_hull:
        return planing_craft_from_hull(hull, c.loading.to_loading(water), length_m=c.length_m,
                                       **_extras(c))
    return PlaningCraft(displacement_kg=c.displacement_kg, lcg_m=c.lcg_m, vcg_m=c.vcg_m,
                        chine_beam_m=c.chine_beam_m, deadrise_deg=c.deadrise_deg,
                        length_m=c.length_m, **_extras(c)), []


def build_options(p: ResistanceParams) -> ResistanceOptions:
    return ResistanceOptions(
        water=p.water_used, friction_line=p.friction_line, roughness_allowance=p.roughness_allowance,
        hull_roughness_um=p.hull_roughness_um, friction_velocity=p.friction_velocity,
        wetted_lengths=p.wetted_lengths, whisker_spray=p.whisker_spray, preplaning=p.preplaning,
        efficiency=p.efficiency,
    )


def speeds_for(p: ResistanceParams, craft: PlaningCraft) -> list[float]:
    """The sweep's speeds [m/s] for ``craft`` from whichever speed input was given."""
    if p.speeds_mps is not None:
        return list(p.speeds_mps)
    if p.speeds_kn is not None:
        return [v * KNOT_MPS for v in p.speeds_kn]
    return [fr * math.sqrt(G * craft.length_m) for fr in p.froude_numbers]


def _hull_ids(p: ResistanceParams) -> list[int]:
    ids = [c.hull_id for _, c in p.resolved_cases() if c.hull_id is not None]
    return list(dict.fromkeys(ids))


def check(p: ResistanceParams, hulls: dict) -> list[tuple[str, str]]:
    """Submit-time check: derive every craft (milliseconds per hull) and the options."""
    problems = []
    for prefix, c in p.resolved_cases():
        try:
            build_craft(c, p.water_used, hulls.get(c.hull_id))
        except (ValueError, ArithmeticError) as exc:
            loc, reason = location_of(exc, "")
            if c.from_hull and not loc.startswith("loading"):
                loc, reason = "hull_id", str(exc)
            problems.append((prefix + (loc or "hull_id"), reason))
    try:
        build_options(p)
    except ValueError as exc:
        loc, reason = location_of(exc, "")
        problems.append((loc or "efficiency", reason))
    return problems


def _craft_echo(craft: PlaningCraft, c: CraftFields, notes: list[str], hull) -> dict:
    out = asdict(craft)
    out.update(source="hull" if c.from_hull else "direct", hull_id=c.hull_id,
               hull_name=getattr(hull, "name", None), derived_from_hull=notes,
               units={"displacement_kg": "kg", "lcg_m": "m forward of the transom",
                      "vcg_m": "m above the keel", "chine_beam_m": "m", "deadrise_deg": "deg",
                      "thrust_angle_deg": "deg", "thrust_offset_m": "m", "length_m": "m",
                      "frontal_area_m2": "m^2", "transom_area_m2": "m^2", "max_section_area_m2": "m^2",
                      "half_entrance_angle_deg": "deg", "static_draft_at_lcg_m": "m",
                      "static_wetted_area_m2": "m^2",
                      "flap_chord_m": "m", "flap_span_ratio": "-", "flap_angle_deg": "deg"})
    return out


def run(p: ResistanceParams, ctx: JobContext) -> dict:
    options = build_options(p)
    resolved = p.resolved_cases()
    n = len(resolved)
    cases, used = [], set()
    for k, (_, c) in enumerate(resolved):
        hull = ctx.hull(c.hull_id) if c.from_hull else None
        craft, notes = build_craft(c, p.water_used, hull)
        label = getattr(c, "label", None) or (hull.name if hull is not None else f"case {k + 1}")
        base, m = label, 2
        while label in used:
            label, m = f"{base} ({m})", m + 1
        used.add(label)

        def progress(fraction=0.0, message="", k=k, label=label):
            ctx.progress((k + min(max(float(fraction), 0.0), 1.0)) / n,
                         f"{label}: {message}" if n > 1 else str(message))

        ctx.progress(k / n, f"{label}: solving" if n > 1 else "solving")
        curve = resistance_curve(craft, speeds_for(p, craft), options, progress=progress)
        d = curve.to_dict()
        cases.append({"label": label, **d, "craft": _craft_echo(craft, c, notes, hull),
                      "craft_warnings": [w.removeprefix("warning: ") for w in notes
                                         if w.startswith("warning")]})
    speed_input = next(f for f in SPEED_FIELDS if getattr(p, f) is not None)
    options_echo = {k: v for k, v in asdict(options).items() if k != "extra"}
    options_echo.update(rho_kg_m3=options.rho, nu_m2_s=options.nu)
    result = dict(cases[0])
    result.update(cases=cases, options=options_echo,
                  speed_input={"name": speed_input, "values": list(getattr(p, speed_input))})
    return result


def to_csv(result: dict) -> str:
    """One row per speed (and per case, with a leading ``case`` column when there are several)."""
    cases = result.get("cases") or [result]
    several = len(cases) > 1
    first = cases[0]
    n0 = len(first.get("speed_mps", []))
    cols = [k for k in first.get("units", {}) if isinstance(first.get(k), list) and len(first[k]) == n0]
    tail = [k for k in ("regime", "porpoising", "converged") if k in first]
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow((["case"] if several else []) + cols + tail + ["warnings"])
    for case in cases:
        for i in range(len(case.get("speed_mps", []))):
            row = [case[c][i] for c in cols] + [case[c][i] for c in tail]
            warns = case.get("warnings") or []
            row.append("; ".join(warns[i]) if i < len(warns) and warns[i] else "")
            w.writerow(([case["label"]] if several else []) + ["" if v is None else v for v in row])
    return out.getvalue()


register(JobKind(name="resistance", result_model=ResistanceResult, title="Calm-water resistance and power (Savitsky)",
                 params_model=ResistanceParams, run=run, to_csv=to_csv, hull_ids=_hull_ids,
                 check=check))
