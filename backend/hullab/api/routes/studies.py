"""Validation studies (issues 6 and 10) over HTTP: the request models, JSON or multipart
parsing, size limits; the use cases themselves are :mod:`hullab.services.studies`.
"""

from __future__ import annotations

from pathlib import PurePath
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Path, Query, Request, Response
from fastapi.concurrency import run_in_threadpool
from pydantic import BaseModel, ConfigDict, Field, ValidationError
from starlette.datastructures import UploadFile

from hullab.contracts.base import MAX_ID
from hullab.services import catalog, studies
from hullab.services.catalog import EFFECT_COUNT, KINDS, MAX_RECORDS
from hullab.services.errors import invalid, validation_errors
from hullab.services.studies import CSV_FIELD

from ..report_routes import add_report_routes
from ..deps import DatabaseDep, SessionDep, SettingsDep
from ..docs import inline_schema
from ..errors import Problem
from ..uploads import form_text, parse_form, parse_json_object, read_body

router = APIRouter(tags=["validation"])

MeasurementKind = Literal[KINDS]  # type: ignore[valid-type]
StudyId = Annotated[int, Path(ge=1, le=MAX_ID)]


# ---- helpers ---------------------------------------------------------------------------------



def _pydantic_errors(exc: ValidationError) -> Problem:
    return invalid(validation_errors(exc))


# ---- documentation ----------------------------------------------------------------------------

@router.get("/studies/conditions")
def study_conditions() -> dict:
    """Per measurement kind: whether its model exists, the condition keys it reads (type, unit,
    limits, meaning), the synthetic generator's extra keys, and the measurement CSV columns."""
    return catalog.conditions()


# ---- create ------------------------------------------------------------------------------------

class RecordRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    label: str | None = Field(None, min_length=1, max_length=100,
                              description="the record's name in tables and plots (default: record N)")
    conditions: dict[str, Any] = Field(description="this record's conditions (speed, loading, amplitude, wave...)")
    measurements_csv: str = Field(description="this record's measurement as CSV text (same columns as a single study)")


class CreateStudyRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    hull_id: int = Field(ge=1, le=MAX_ID, description="stored hull (GET /api/v1/hulls)")
    kind: MeasurementKind = Field(description="measurement kind")
    conditions: dict[str, Any] | None = Field(
        None, description="GET /api/v1/studies/conditions documents the keys per kind (one-record study)")
    measurements_csv: str | None = Field(None, description="the measurement as CSV text with canonical SI columns, "
                                                           "e.g. time_s,roll_deg for roll_decay (one-record study)")
    records: list[RecordRequest] | None = Field(
        None, min_length=1, max_length=MAX_RECORDS,
        description="several records of this kind on this hull, each in its own conditions, fitted together with "
                    "shared parameters (in place of conditions + measurements_csv)")
    name: str | None = Field(None, min_length=1, max_length=200)

    def check_form(self) -> None:
        """One record (conditions + measurements_csv) or records, not both (422 naming the fields)."""
        single = {"conditions": self.conditions, CSV_FIELD: self.measurements_csv}
        if self.records is not None:
            given = [k for k, v in single.items() if v is not None]
            if given:
                raise invalid([(k, "give it inside each record, not beside records") for k in given])
        else:
            missing = [k for k, v in single.items() if v is None]
            if missing:
                raise invalid([(k, "field required (or give records)") for k in missing])
        labels = [label for label, *_ in self.record_list()]
        duplicates = [(f"records.{i}.label", f"label {label!r} is used twice")
                      for i, label in enumerate(labels) if label in labels[:i]]
        if duplicates:
            raise invalid(duplicates)

    def record_list(self) -> list[tuple[str, dict, str, str]]:
        """(label, conditions, CSV text, the CSV's field name) per record."""
        if self.records is None:
            return [("record 1", self.conditions, self.measurements_csv, CSV_FIELD)]
        return [(r.label or f"record {i + 1}", r.conditions, r.measurements_csv, f"records.{i}.{CSV_FIELD}")
                for i, r in enumerate(self.records)]


_CREATE_STUDY_OPENAPI = {
    "requestBody": {
        "required": True,
        "content": {
            "application/json": {"schema": inline_schema(CreateStudyRequest)},
            "multipart/form-data": {"schema": {
                "type": "object",
                "required": ["hull_id", "kind", "conditions", CSV_FIELD],
                "properties": {
                    "hull_id": {"type": "integer"},
                    "kind": {"type": "string", "enum": list(KINDS)},
                    "conditions": {"type": "string", "description": "a JSON object"},
                    "name": {"type": "string"},
                    CSV_FIELD: {"type": "string", "format": "binary"},
                },
            }},
        },
    }
}


async def _from_form(request: Request, body: bytes) -> tuple[dict, bytes | str]:
    """The multipart fields (hull_id, kind, conditions as JSON text, name) and the CSV bytes."""
    form = await parse_form(request, body)
    hull_text, kind = form_text(form, "hull_id"), form_text(form, "kind")
    if not (hull_text.isascii() and hull_text.isdigit() and len(hull_text) < 20):
        raise invalid([("hull_id", f"must be a positive integer, got {hull_text[:40]!r}")])
    conditions = parse_json_object(form_text(form, "conditions"), "conditions")
    name = form_text(form, "name", required=False)
    upload = form.get(CSV_FIELD)
    if isinstance(upload, UploadFile):
        data: bytes | str = await upload.read()
        if name is None and upload.filename:
            name = PurePath(upload.filename).stem[:200] or None
    elif isinstance(upload, str) and upload:
        data = upload
    else:
        raise invalid([(CSV_FIELD, "field required (a file part)")])
    return {"hull_id": int(hull_text), "kind": kind, "conditions": conditions, "name": name}, data


def _size(data: bytes | str) -> int:
    return len(data.encode("utf-8", "surrogatepass")) if isinstance(data, str) else len(data)


@router.post("/studies", status_code=201, openapi_extra=_CREATE_STUDY_OPENAPI)
async def create_study(request: Request, settings: SettingsDep, database: DatabaseDep) -> dict:
    """Create a study from a measurement (JSON with ``measurements_csv`` text, or a multipart
    upload with the file ``measurements_csv``); 201 with the study, its ``id`` and the ``job_id``
    computing iteration 0 (the base model). Nothing is stored on any error."""
    limit = settings.max_upload_bytes
    content_type = request.headers.get("content-type", "")
    if content_type.startswith("multipart/form-data"):
        fields, data = await _from_form(request, await read_body(request, limit))
        fields[CSV_FIELD] = ""  # the file itself is checked by the CSV reader below
    elif content_type.startswith("application/json"):
        fields = parse_json_object(await read_body(request, 2 * limit))  # JSON escapes every newline
        data = fields.get(CSV_FIELD)
    else:
        raise Problem(415, "send application/json (measurements_csv as text) or multipart/form-data "
                           "(a file measurements_csv)")
    if isinstance(data, (str, bytes)) and _size(data) > limit:
        raise Problem(413, f"{CSV_FIELD}: exceeds the upload limit of {limit} bytes", title="Upload too large")
    for i, r in enumerate(fields.get("records") or [] if isinstance(fields.get("records"), list) else []):
        text = r.get(CSV_FIELD) if isinstance(r, dict) else None
        if isinstance(text, str) and _size(text) > limit:
            raise Problem(413, f"records.{i}.{CSV_FIELD}: exceeds the upload limit of {limit} bytes",
                          title="Upload too large")
    try:
        req = CreateStudyRequest.model_validate(fields)
    except ValidationError as exc:
        raise _pydantic_errors(exc) from None
    req.check_form()
    records = req.record_list()

    if req.records is None:
        records = [(label, conditions, data, field) for label, conditions, _, field in records]

    def store_study() -> dict:
        with database.session() as session:
            return studies.create_study(session, request.app.state.enqueue, hull_id=req.hull_id, kind=req.kind,
                                        records=records, multi=req.records is not None, name=req.name)

    return await run_in_threadpool(store_study)


# ---- read, list, delete -----------------------------------------------------------------------

@router.get("/studies")
def list_studies(session: SessionDep, kind: MeasurementKind | None = None,
                 limit: Annotated[int, Query(ge=1, le=1000)] = 200) -> dict:
    """Studies, newest first, each with its latest iteration's status and RMSE."""
    return studies.list_summaries(session, kind, limit)


@router.get("/studies/{study_id}")
def get_study(study_id: StudyId, session: SessionDep,
              measurement: Annotated[bool, Query(description="include the measured columns")] = True) -> dict:
    """The study with every iteration (``index``, ``effects``, ``status``, ``parameters``,
    ``metrics``, ``regimes``, ``curves``...) and every diagnosis (``iteration_index``, ``status``,
    ``result``), each read from its job."""
    return studies.view(session, study_id, with_measurement=measurement)


@router.delete("/studies/{study_id}", status_code=204)
def delete_study(study_id: StudyId, session: SessionDep) -> Response:
    studies.delete_study(session, study_id)
    return Response(status_code=204)


# ---- diagnose ----------------------------------------------------------------------------------

@router.post("/studies/{study_id}/diagnose", status_code=202)
def diagnose_study(study_id: StudyId, request: Request, session: SessionDep) -> dict:
    """Diagnose the latest iteration: every move from it (add each applicable effect, remove or
    replace an included one; one Celery part each) is fitted and scored. 202 with the ``job_id``;
    its result holds ``verdict``, ``recommendation`` {``add``, ``remove``} (the body of the next
    ``POST .../iterations``), ``alternatives``, ``moves`` and ``candidates`` [{``effect``,
    ``score``, ``fitted``, ``explanation``...}], best first. 409 while the latest iteration has
    not succeeded."""
    return studies.diagnose(session, study_id, request.app.state.enqueue)

# ---- iterations ---------------------------------------------------------------------------------

class IterationRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    add: list[str] = Field(default_factory=list, max_length=EFFECT_COUNT, description="effect ids to add")
    remove: list[str] = Field(default_factory=list, max_length=EFFECT_COUNT, description="effect ids to remove")


@router.post("/studies/{study_id}/iterations", status_code=202)
def add_iteration(study_id: StudyId, body: IterationRequest, request: Request, session: SessionDep) -> dict:
    """The next iteration: the latest's effects minus ``remove`` plus ``add`` (catalog order),
    fitted from the latest's values. 202 with its ``job_id`` and ``index``; the job's result is
    the new iteration."""
    return studies.add_iteration(session, study_id, body.add, body.remove, request.app.state.enqueue)

@router.delete("/studies/{study_id}/iterations/{index}", status_code=204)
def undo_iteration(study_id: StudyId, index: Annotated[int, Path(ge=0, le=1_000_000)], session: SessionDep) -> Response:
    """Undo: delete the latest iteration (not iteration 0, the base model) and its diagnoses."""
    studies.undo_iteration(session, study_id, index)
    return Response(status_code=204)


# ---- synthetic measurements --------------------------------------------------------------------

class SynthRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    hull_id: int = Field(ge=1, le=MAX_ID, description="stored hull")
    kind: MeasurementKind
    conditions: dict[str, Any] = Field(description="study conditions plus the truth simulator's own keys "
                                                   "(GET /api/v1/studies/conditions: synth_conditions)")
    hidden: dict[str, dict[str, float]] = Field(default_factory=dict,
                                                description="hidden effects {effect id: {parameter: value}}")
    noise_relative: float = Field(0.01, ge=0, le=0.5, allow_inf_nan=False,
                                  description="noise standard deviation over max |y|")
    noise_std: float | None = Field(None, ge=0, allow_inf_nan=False,
                                    description="noise standard deviation in the measured unit (overrides)")
    seed: int = Field(0, ge=0, le=2**32 - 1)


@router.post("/synth", status_code=202)
def synthesize_measurement(body: SynthRequest, request: Request, session: SessionDep) -> dict:
    """Queue a synthetic measurement with hidden effects (truth simulator + Gaussian noise).
    202 with the ``job_id``; the CSV is at ``GET /api/v1/jobs/{job_id}/result.csv`` and the job's
    result holds ``csv`` and ``columns``."""
    submission = studies.synthesize(session, body.model_dump(), request.app.state.enqueue)
    return {"job_id": submission.job.id, "status": submission.job.status, "reused": submission.reused}


add_report_routes(router, "studies", "study", studies.report)
