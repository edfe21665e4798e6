"""What the API shows of a study: each iteration and diagnosis read from its job, the records and
a summary of their measurements, and the list entry with the latest iteration's error."""

from __future__ import annotations

from dataclasses import dataclass

from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from hullab.db.models import HullRecord, Job, JobStatus, Study, StudyDiagnosis, StudyIteration, as_utc
from hullab.db.studies import iterations, latest_iterations
from hullab.workbench.measurements import COLUMNS

#: Fields of an iteration job's result copied into the iteration's view.
ITERATION_RESULT_FIELDS = ("parameters", "parameter_rows", "metrics", "regimes", "curves", "effect_titles",
                           "x_name", "y_name", "x_unit", "y_unit", "compares", "fit", "warnings", "classical",
                           "tracks", "particulars", "damping", "measured_apart")


def _job_state(job: Job | None) -> dict[str, Any]:
    if job is None:  # cannot happen with the foreign key, but never crash a read
        return {"status": "failed", "progress": 0.0, "message": "job missing", "error": "job missing", "parts": None}
    return {"status": job.status, "progress": job.progress, "message": job.message, "error": job.error,
            "parts": {"done": job.parts_done, "total": job.parts_total} if job.parts_total else None}


def iteration_view(row: StudyIteration, job: Job | None) -> dict[str, Any]:
    """One iteration: what the study says (index, effects, job) and what its job computed."""
    view: dict[str, Any] = {"index": row.index, "effects": list(row.effects), "job_id": row.job_id,
                            "created_at": as_utc(row.created_at), **_job_state(job)}
    result = job.result if job is not None and job.status == JobStatus.succeeded.value else None
    for key in ITERATION_RESULT_FIELDS:
        view[key] = (result or {}).get(key)
    return view


def diagnosis_view(row: StudyDiagnosis, job: Job | None) -> dict[str, Any]:
    result = job.result if job is not None and job.status == JobStatus.succeeded.value else None
    return {"id": row.id, "iteration_index": row.iteration_index, "job_id": row.job_id,
            "created_at": as_utc(row.created_at), **_job_state(job), "result": result}


def study_records(study: Study) -> list[dict[str, Any]]:
    """The study's records [{label, conditions, measurement}]; a one-record study has one."""
    if study.records:
        return list(study.records)
    return [{"label": "record 1", "conditions": study.conditions, "measurement": study.measurement}]


def _measurement_summary(kind: str, columns: list[dict]) -> dict[str, Any]:
    """Samples, x range and columns over the records' measurements."""
    (x_name, y_name), _ = COLUMNS.get(kind, ((None, None), ()))
    xs = [c.get(x_name) or [] for c in columns]
    values = [v for x in xs for v in (x[0], x[-1]) if x]
    names = list(dict.fromkeys(name for c in columns for name in c))
    return {"x_name": x_name, "y_name": y_name, "columns": names, "n": sum(len(x) for x in xs),
            "x_min": min(values) if values else None, "x_max": max(values) if values else None}


def _records_view(study: Study, with_measurement: bool) -> list[dict[str, Any]]:
    out = []
    for r in study_records(study):
        view = {"label": r["label"], "conditions": r["conditions"],
                "measurement_summary": _measurement_summary(study.kind, [r["measurement"]])}
        if with_measurement:
            view["measurement"] = r["measurement"]
        out.append(view)
    return out


def study_view(session: Session, study: Study, *, with_measurement: bool = True) -> dict[str, Any]:
    """The study with every iteration and diagnosis, each with its job's status and result."""
    rows = iterations(session, study.id)
    diagnoses = list(session.scalars(select(StudyDiagnosis).where(StudyDiagnosis.study_id == study.id)
                                     .order_by(StudyDiagnosis.id)))
    hull = session.get(HullRecord, study.hull_id)
    view: dict[str, Any] = {
        "id": study.id, "name": study.name, "hull_id": study.hull_id, "hull_name": hull.name if hull else None,
        "kind": study.kind, "conditions": study.conditions, "created_at": as_utc(study.created_at),
        "measurement_summary": _measurement_summary(study.kind, [r["measurement"] for r in study_records(study)]),
        "records": _records_view(study, with_measurement),
        "iterations": [iteration_view(r, session.get(Job, r.job_id)) for r in rows],
        "diagnoses": [diagnosis_view(d, session.get(Job, d.job_id)) for d in diagnoses],
    }
    if with_measurement:
        view["measurement"] = study.measurement
    return view


#: A study's data never change once stored, so their list summary is kept per (id, created_at):
#: the list then never loads the measurements (hundreds of kB for a study of tank runs).
_DATA_SUMMARIES: dict[tuple, dict[str, Any]] = {}
_DATA_SUMMARIES_MAX = 4096


def _data_summary(study: Study) -> dict[str, Any]:
    key = (study.id, study.created_at)
    if key not in _DATA_SUMMARIES:
        if len(_DATA_SUMMARIES) >= _DATA_SUMMARIES_MAX:
            _DATA_SUMMARIES.clear()
        records = study_records(study)
        _DATA_SUMMARIES[key] = {
            "measurement_summary": _measurement_summary(study.kind, [r["measurement"] for r in records]),
            "record_labels": [r["label"] for r in records]}
    return _DATA_SUMMARIES[key]


#: A succeeded job's result metrics (immutable), per job id; bounded.
_METRICS: dict[str, Any] = {}
_METRICS_MAX = 4096


@dataclass(frozen=True)
class _JobRow:
    status: str
    metrics: Any


def study_summaries(session: Session, studies: list[Study]) -> list[dict[str, Any]]:
    """List entries: each study without data, with its latest iteration's state and error. Four
    queries for the whole list, whatever its length."""
    latest = latest_iterations(session, [s.id for s in studies])
    # Only the columns shown. A succeeded job's metrics never change: extracted by the database
    # (json_extract / ->, a result with its curves is 100 kB and more) once, then kept.
    ids = [it.job_id for it in latest.values()]
    status = dict(session.execute(select(Job.id, Job.status).where(Job.id.in_(ids))).all())
    missing = [j for j, st in status.items() if st == JobStatus.succeeded.value and j not in _METRICS]
    if missing:
        for job_id, metrics in session.execute(select(Job.id, Job.result["metrics"]).where(Job.id.in_(missing))):
            if len(_METRICS) >= _METRICS_MAX:
                _METRICS.clear()
            _METRICS[job_id] = metrics
    jobs = {j: _JobRow(st, _METRICS.get(j) if st == JobStatus.succeeded.value else None) for j, st in status.items()}
    hull_names = dict(session.execute(select(HullRecord.id, HullRecord.name)
                                      .where(HullRecord.id.in_({s.hull_id for s in studies}))).all())
    out = []
    for study in studies:
        it = latest.get(study.id)
        job = jobs.get(it.job_id) if it is not None else None
        metrics = job.metrics if job is not None and job.status == JobStatus.succeeded.value else None
        out.append({"id": study.id, "name": study.name, "hull_id": study.hull_id,
                    "hull_name": hull_names.get(study.hull_id), "kind": study.kind,
                    "created_at": as_utc(study.created_at), **_data_summary(study),
                    "iterations": it.index + 1 if it is not None else 0,
                    "latest": None if it is None else {
                        "index": it.index, "effects": list(it.effects), "job_id": it.job_id,
                        "status": job.status if job else None,
                        "rmse": metrics.get("rmse") if isinstance(metrics, dict) else None}})
    return out
