"""Job kind ``kn``: KN cross curves of a hull over a draft range and a set of heels."""

from __future__ import annotations

import csv
import io

import numpy as np

from hullab.contracts.params.kn import KNParams
from hullab.physics.stability.cross_curves import cross_curves

from ...contracts.results.stability import KNResult
from ..registry import JobContext, JobKind, register


def check(p: KNParams, hulls: dict) -> list[tuple[str, str]]:
    depth = hulls[p.hull_id].depth
    bad = [t for t in p.drafts_m if t > depth]
    return [("drafts_m", f"drafts {bad} m are above the deck ({depth:.4g} m)")] if bad else []


def run(p: KNParams, ctx: JobContext) -> dict:
    hull = ctx.hull(p.hull_id)
    heels = np.concatenate([[0.0], p.heels_deg])  # the balance starts upright
    cc = cross_curves(hull, p.drafts_m, heels, water=p.water, trim=p.trim, progress=ctx.progress)
    out = cc.to_dict()
    out["heel_deg"] = out["heel_deg"][1:]
    out["kn_m"] = [row[1:] for row in out["kn_m"]]
    out["units"] = {"displacement_kg": "kg", "draft_m": "m", "heel_deg": "deg", "kn_m": "m"}
    return out


def to_csv(result: dict) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["draft_m", "displacement_kg"] + [f"kn_{h:g}deg_m" for h in result["heel_deg"]])
    for t, d, row in zip(result["draft_m"], result["displacement_kg"], result["kn_m"]):
        w.writerow([t, d] + ["" if v is None else v for v in row])
    return out.getvalue()


register(JobKind(name="kn", result_model=KNResult, title="KN cross curves", params_model=KNParams, run=run, to_csv=to_csv,
                 check=check))
