"""Storing and reading validation studies (issue 6).

The study tables hold only what the user decided: the hull, kind, conditions and measurement,
which effects each iteration includes, which iterations were diagnosed, and the jobs doing the
work. What an iteration *is* (fitted parameters, metrics, regimes, curves) and what a diagnosis
found are the results of their jobs; :mod:`hullab.services.study_views` assembles them on reading. The worker
never writes these tables.
"""

from __future__ import annotations

from sqlalchemy import delete, func, select
from sqlalchemy.orm import Session, defer

from .models import Study, StudyDiagnosis, StudyIteration


def create_study(session: Session, *, name: str, hull_id: int, kind: str, conditions: dict,
                 measurement: dict, job_id: str, records: list[dict] | None = None,
                 workspace_id: int | None = None) -> Study:
    """Add a study and its iteration 0 (no effects, computed by ``job_id``); flushed, not committed.
    A multi-record study gives ``records`` [{label, conditions, measurement}] and empty
    ``conditions`` and ``measurement``."""
    study = Study(name=name, hull_id=hull_id, kind=kind, conditions=conditions, measurement=measurement,
                  records=records, workspace_id=workspace_id)
    session.add(study)
    session.flush()
    session.add(StudyIteration(study_id=study.id, index=0, effects=[], job_id=job_id))
    session.flush()
    return study


def get_study(session: Session, study_id: int) -> Study | None:
    return session.get(Study, study_id)


def iterations(session: Session, study_id: int) -> list[StudyIteration]:
    return list(session.scalars(select(StudyIteration).where(StudyIteration.study_id == study_id)
                                .order_by(StudyIteration.index)))


def latest_iteration(session: Session, study_id: int) -> StudyIteration | None:
    return session.scalars(select(StudyIteration).where(StudyIteration.study_id == study_id)
                           .order_by(StudyIteration.index.desc()).limit(1)).first()


def add_iteration(session: Session, study_id: int, index: int, effects: list[str], job_id: str) -> StudyIteration:
    row = StudyIteration(study_id=study_id, index=index, effects=list(effects), job_id=job_id)
    session.add(row)
    session.flush()
    return row


def delete_iteration(session: Session, row: StudyIteration) -> None:
    """Remove an iteration and the diagnoses of it (their jobs stay: results may be reused)."""
    session.execute(delete(StudyDiagnosis).where(StudyDiagnosis.study_id == row.study_id,
                                                 StudyDiagnosis.iteration_index >= row.index))
    session.delete(row)
    session.flush()


def add_diagnosis(session: Session, study_id: int, iteration_index: int, job_id: str) -> StudyDiagnosis:
    row = StudyDiagnosis(study_id=study_id, iteration_index=iteration_index, job_id=job_id)
    session.add(row)
    session.flush()
    return row


def delete_study(session: Session, study: Study) -> None:
    """Remove a study with its iterations and diagnoses (explicitly: not every database cascades)."""
    session.execute(delete(StudyDiagnosis).where(StudyDiagnosis.study_id == study.id))
    session.execute(delete(StudyIteration).where(StudyIteration.study_id == study.id))
    session.delete(study)
    session.flush()


def study_count(session: Session) -> int:
    return session.scalar(select(func.count()).select_from(Study)) or 0


def list_studies(session: Session, limit: int = 200, where: object = True, kind: str | None = None) -> list[Study]:
    """Newest first (those for which ``where`` holds, of ``kind`` if given). The measured data
    are loaded only when read: a list rarely needs them."""
    query = select(Study).options(defer(Study.measurement), defer(Study.records)).where(where)
    if kind is not None:
        query = query.where(Study.kind == kind)
    return list(session.scalars(query.order_by(Study.created_at.desc(), Study.id.desc()).limit(limit)))


def latest_iterations(session: Session, study_ids: list[int]) -> dict[int, StudyIteration]:
    """Each study's newest iteration, in one query."""
    newest = (select(StudyIteration.study_id, func.max(StudyIteration.index).label("index"))
              .where(StudyIteration.study_id.in_(study_ids)).group_by(StudyIteration.study_id).subquery())
    rows = session.scalars(select(StudyIteration).join(
        newest, (StudyIteration.study_id == newest.c.study_id) & (StudyIteration.index == newest.c.index)))
    return {row.study_id: row for row in rows}
