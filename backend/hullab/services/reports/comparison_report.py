"""The report of a design comparison: hulls and conditions, the criteria table with the best value
of each row marked, the ranking with its weights and their ranges, the overlaid curves, the
published values beside hullab's (seed 002), the warnings, and the jobs behind every number."""

from __future__ import annotations

from . import figures
from .document import Report, Table


def _names(view: dict) -> dict[str, str]:
    return {str(h["hull_id"]): h.get("name") or f"hull {h['hull_id']}" for h in view.get("hulls") or []}


def build(view: dict) -> Report:
    names = _names(view)
    ids = [str(h) for h in (view.get("params") or {}).get("hull_ids", [])]
    report = Report(title=f"Design comparison: {view['name']}",
                    subject=f"{len(ids)} hulls: " + ", ".join(names.get(h, h) for h in ids),
                    provenance={"comparison_id": view["id"], "job_id": view["job_id"], "params": view.get("params"),
                                "weights": view.get("stored_weights"),
                                "sources": {r["criterion"]: r.get("source") for r in view.get("rows") or []}})
    conditions = report.section("Hulls and conditions")
    conditions.table(Table("Compared hulls", [("hull", ""), ("id", ""), ("LWL", "m"), ("speed", "m/s"), ("Fr", "-"),
                                              ("displacement", "kg"), ("KG", "m"), ("kxx", "m"), ("kyy", "m")],
                           [[h.get("name"), h["hull_id"], h.get("lwl_m"), h.get("speed_mps"), h.get("froude_number"),
                             (h.get("loading") or {}).get("displacement_kg"), (h.get("loading") or {}).get("KG_m"),
                             (h.get("loading") or {}).get("kxx_m"), (h.get("loading") or {}).get("kyy_m")]
                            for h in view.get("hulls") or []], sheet="hulls"))
    params = view.get("params") or {}
    sea = params.get("sea")
    conditions.paragraph(f"Water: {params.get('water')}. Headings: {', '.join(f'{x:g}°' for x in params.get('headings_deg', []))}. "
                         + (f"Sea: {sea.get('spectrum')} Hs {sea.get('Hs_m')} m, Tp {sea.get('Tp_s')} s." if sea else
                            "No sea given: no MSI rows."))

    rows = view.get("rows") or []
    table = Table("Criteria", [("criterion", ""), ("unit", ""), ("better", "")] + [(names.get(h, h), "") for h in ids],
                  [], sheet="criteria")
    for r in rows:
        table.rows.append([r["title"], r["unit"], r["better"] or "not scored"] + [r["values"].get(h) for h in ids])
        table.best.append({3 + ids.index(str(r["best"]))} if r.get("best") is not None and str(r["best"]) in ids else set())
    report.section("Criteria (best of each row marked ★)").table(table)

    ranking = report.section("Ranking")
    ranking.table(Table("Scores (0 worst, 1 best)", [("rank", ""), ("hull", ""), ("score", "-")],
                        [[x["rank"], names.get(str(x["hull_id"]), x["hull_id"]), x["score"]]
                         for x in view.get("ranking") or []], sheet="ranking"))
    ranking.table(Table("Weights and the range over which the winner stays first",
                        [("weight", ""), ("value", "-"), ("winner", ""), ("from", "-"), ("to", "-")],
                        [[s["weight"], s["value"], names.get(str(s["winner"]), s["winner"]), s["min_weight"],
                          "unbounded" if s["max_weight"] is None else s["max_weight"]]
                         for s in view.get("sensitivity") or []], sheet="sensitivity"))

    _figures(report, view, names, ids)
    reference = view.get("reference")
    if reference:
        ref = report.section("Beside the published values")
        ref.paragraph(reference["source"])
        t = Table("Published and hullab", [("criterion", ""), ("source", "")] +
                  [(f"{names.get(h, h)} {what}", "") for h in ids for what in ("paper", "hullab")] + [("why they differ", "")],
                  [], sheet="reference")
        for r in reference["rows"]:
            t.rows.append([r["criterion"], r["source"]] + [v for h in ids for v in (r["published"].get(h), r["ours"].get(h))]
                          + [r["difference"]])
        ref.table(t)
        ref.items(reference.get("notes") or [])
    if view.get("warnings"):
        report.section("Warnings").items(view["warnings"], "warnings")
    return report


def _figures(report: Report, view: dict, names: dict[str, str], ids: list[str]) -> None:
    curves = view.get("curves") or {}
    plots = report.section("Curves")
    gz = [(names.get(h, h), curves.get(h, {}).get("gz", {}).get("heel_deg"), curves.get(h, {}).get("gz", {}).get("gz_m"))
          for h in ids if curves.get(h, {}).get("gz")]
    if gz:
        plots.figure(figures.lines(gz, "heel [deg]", "GZ [m]"), "Righting lever GZ against heel, calm water.")
    res = [curves.get(h, {}).get("resistance") for h in ids]
    if any(res):
        plots.figure(figures.lines([(names.get(h, h), r["froude_length"], r["resistance_N"]) for h, r in zip(ids, res) if r],
                                   "Froude number Fn [-]", "resistance [N]"), "Calm-water resistance (Savitsky).")
        plots.figure(figures.lines([(names.get(h, h), r["froude_length"], r["effective_power_W"]) for h, r in zip(ids, res) if r],
                                   "Froude number Fn [-]", "effective power [W]"), "Effective power R·V.")
    for motion, unit in (("heave", "m/m"), ("roll", "deg/deg")):
        series = []
        for h in ids:
            for resp in (curves.get(h, {}).get("rao") or {}).get("responses") or []:
                if resp.get(motion):
                    series.append((f"{names.get(h, h)} {resp['heading_deg']:g}°", resp["omega_e_radps"], resp[motion]))
        if series:
            plots.figure(figures.lines(series, "encounter frequency ωe [rad/s]", f"{motion} RAO [{unit}]"),
                         f"{motion.capitalize()} RAO per heading (180° head seas).")
    msi = [r for r in view.get("rows") or [] if r["criterion"].startswith("msi.")]
    if msi:
        plots.figure(figures.bars([r["criterion"][4:] for r in msi],
                                  [(names.get(h, h), [r["values"].get(h) for r in msi]) for h in ids], "MSI [%]"),
                     "Motion sickness incidence at the deck points, worst heading.")
