"""Job kind ``sgisc_parametric_roll``: IMO second-generation intact stability, parametric rolling,
levels 1 and 2 (:mod:`hullab.physics.stability.sgisc_parametric_roll`, MSC.1/Circ.1627 (2020)).

The result is the physics' ``assess`` dict plus ``rows``: one line per criterion with its value,
limit and pass/fail, for the dashboard's table. Level 2's second check runs the 1-DOF model over
the scatter diagram (``c2``: "bisection" on the effective wave height, ~20 s; "full", every
cell, a few minutes; "skip").
"""

from __future__ import annotations

from hullab.contracts.params.sgisc import SGISCParams
from hullab.physics.stability.sgisc_parametric_roll import assess

from ...contracts.results.roll import SGISCResult
from ...contracts.roll_case import check_case
from ..registry import JobContext, JobKind, register


def _rows(res: dict) -> list[dict]:
    rows = []
    l1 = res.get("level1") or {}
    if l1:
        rows.append({"id": "sgisc.pr.level1", "title": "Level 1: δGM1/GM ≤ R_PR",
                     "value": l1.get("delta_gm1_over_gm"), "limit": l1.get("r_pr"), "unit": "-",
                     "pass": not l1.get("vulnerable"), "method": l1.get("method")})
    l2 = res.get("level2") or {}
    c1 = l2.get("c1") or {}
    if c1:
        rows.append({"id": "sgisc.pr.level2.c1", "title": "Level 2 first check: C1 ≤ R_PR1", "value": c1.get("c1"),
                     "limit": c1.get("r_pr1"), "unit": "-", "pass": c1.get("passed")})
    c2 = l2.get("c2") or {}
    if c2:
        rows.append({"id": "sgisc.pr.level2.c2", "title": "Level 2 second check: C2 ≤ R_PR2", "value": c2.get("c2"),
                     "limit": c2.get("r_pr2"), "unit": "-", "pass": c2.get("passed")})
    elif c1:
        rows.append({"id": "sgisc.pr.level2.c2", "title": "Level 2 second check: C2 ≤ R_PR2", "value": None,
                     "limit": None, "unit": "-", "pass": None, "note": "not evaluated"})
    return rows


def run(p: SGISCParams, ctx: JobContext) -> dict:
    hull, loading = ctx.hull(p.hull_id), p.to_loading()
    ctx.progress(0.05, "level 1")
    particulars = {k: v for k, v in (("length_m", p.length_m), ("full_load_draft_m", p.full_load_draft_m))
                   if v is not None}
    res = assess(hull, loading, speed_mps=p.speed_mps, bilge_keel_area_m2=p.bilge_keel_area_m2,
                 sharp_bilge=p.sharp_bilge, run_level2=True, simulate=None if p.c2 == "skip" else "one_dof",
                 roll_period_s=p.roll_period_s, bilge_keels=p.bilge_keels_arg(),
                 monotonic_in_height=p.c2 == "bisection", **particulars)
    res["rows"] = _rows(res)
    res["c2_method"] = {"bisection": "bisection on the effective wave height (assumes roll grows with height; "
                                     "not the Circ.'s cell-by-cell procedure)",
                        "full": "every scatter-diagram cell (the Circ.'s procedure)",
                        "skip": "not evaluated"}[p.c2]
    return res


def check(p: SGISCParams, hulls: dict) -> list[tuple[str, str]]:
    if p.c2 != "skip" and p.loading.kxx_m is None:
        return [("loading.kxx_m", "required for level 2's second check (1-DOF roll); or set c2 to 'skip'")]
    return check_case(p, hulls)


register(JobKind(name="sgisc_parametric_roll", result_model=SGISCResult, title="IMO SGISC parametric rolling, levels 1 and 2",
                 params_model=SGISCParams, run=run, check=check))
