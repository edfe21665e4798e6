"""The report of a validation study: the hull and records, the error history over the
iterations, the newest iteration's measured and model curves with its fitted parameters, and
every diagnosis with its verdict and the measurement that would separate the candidates."""

from __future__ import annotations

from . import figures
from .document import Report, Table


def build(view: dict) -> Report:
    iterations = view.get("iterations") or []
    report = Report(title=f"Validation study: {view['name']}",
                    subject=f"study {view['id']} · {view['kind']} · hull {view.get('hull_name') or view['hull_id']}",
                    provenance={"study_id": view["id"], "hull_id": view["hull_id"],
                                "iterations": [{"index": i["index"], "effects": i["effects"], "job_id": i["job_id"]}
                                               for i in iterations],
                                "diagnoses": [{"id": d["id"], "job_id": d["job_id"]} for d in view.get("diagnoses") or []],
                                "records": [{"label": r["label"], "conditions": r["conditions"]} for r in view.get("records") or []]})
    s = report.section("Records")
    s.table(Table("Measured records", [("record", ""), ("samples", ""), ("from", ""), ("to", ""), ("columns", "")],
                  [[r["label"], (r.get("measurement_summary") or {}).get("n"), (r.get("measurement_summary") or {}).get("x_min"),
                    (r.get("measurement_summary") or {}).get("x_max"), ", ".join((r.get("measurement_summary") or {}).get("columns") or [])]
                   for r in view.get("records") or []], sheet="records"))
    history = report.section("Error history")
    history.table(Table("Iterations", [("iteration", ""), ("effects", ""), ("status", ""), ("RMSE", ""), ("BIC", "")],
                        [[i["index"], ", ".join(i["effects"]) or "base model", i["status"],
                          (i.get("metrics") or {}).get("rmse"), (i.get("metrics") or {}).get("bic")] for i in iterations],
                        sheet="iterations"))
    done = [i for i in iterations if i.get("metrics")]
    if len(done) > 1:
        history.figure(figures.lines([("RMSE", [i["index"] for i in done], [i["metrics"]["rmse"] for i in done])],
                                     "iteration", f"RMSE [{done[-1].get('y_unit') or ''}]"), "The error as effects are added.")
    if done:
        last = done[-1]
        fit = report.section(f"Iteration {last['index']}: model against measurement")
        curves = last.get("curves") or {}
        x_label = f"{last.get('x_name')} [{last.get('x_unit')}]"
        y_label = f"{last.get('y_name')} [{last.get('y_unit')}]"
        fit.figure(figures.lines([("measured", curves.get("x"), curves.get("measured")),
                                  ("model", curves.get("x"), curves.get("model"))], x_label, y_label),
                   "Measured and model; the residual below.")
        fit.figure(figures.lines([("residual", curves.get("x"), curves.get("residual"))], x_label, y_label),
                   "Residual (measured − model).")
        fit.table(Table("Fitted parameters", [("parameter", ""), ("value", "")],
                        [[k, v] for k, v in (last.get("parameters") or {}).items()], sheet="parameters"))
        if last.get("warnings"):
            fit.items(last["warnings"], "warnings")
    for d in view.get("diagnoses") or []:
        result = d.get("result") or {}
        ds = report.section(f"Diagnosis of iteration {d['iteration_index']}")
        ds.paragraph(f"Verdict: {result.get('verdict') or d.get('status')}. {result.get('summary') or ''}")
        if isinstance(result.get("recommendation"), str):
            ds.paragraph(f"Recommendation: {result['recommendation']}")
        candidates = result.get("candidates") or []
        if candidates:
            ds.table(Table("Candidates, best first", [("effect", ""), ("ΔBIC", "-"), ("RMSE before", ""),
                                                      ("RMSE after", ""), ("significant", "")],
                           [[c.get("title") or c.get("effect"), c.get("delta_bic"), c.get("rmse_before"),
                             c.get("rmse_after"), c.get("significant")] for c in candidates],
                           sheet=f"diagnosis {d['iteration_index']}"))
    return report
