"""The validation-study jobs' parameters: the study (hull, kind, conditions or records, measurement, effects) for an iteration or a diagnosis, and the synthetic-measurement request."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field, model_validator

from hullab.contracts.base import MAX_ID, STRICT, invalid
from hullab.physics.errors import location_of
from hullab.workbench.catalog import EFFECTS, KINDS
from hullab.workbench.conditions import ConditionsError, validate_conditions
from hullab.workbench.measurements import MAX_ROWS, measurement_from_columns
from hullab.workbench.synth import _check_hidden

Kind = Literal[KINDS]  # type: ignore[valid-type]
#: Rows over all the records of a study: a few full-length records, not unbounded.
MAX_STUDY_ROWS = 2 * MAX_ROWS


def _loc_msg(exc: Exception, default: str, prefix: str = "") -> tuple[str, str]:
    """The error's own location (an :class:`InputError`'s) under ``prefix``, else ``default``."""
    loc, msg = location_of(exc, default)
    return prefix + loc, msg


def _as_error(loc: str, msg: str) -> tuple[tuple, str, str]:
    return (tuple(loc.split(".")), "value_error", msg)


# ---- params -----------------------------------------------------------------------------------

MAX_RECORDS = 12


class RecordParams(BaseModel):
    """One record of a multi-record study: its own conditions and measured columns."""

    model_config = STRICT

    label: str = Field(min_length=1, max_length=100, description="the record's name in tables and plots")
    conditions: dict[str, Any] = Field(description="GET /api/v1/studies/conditions documents the keys")
    measurement: dict[str, list[float]] = Field(description="measured columns {name: [values]}, canonical SI names")


class StudyJobParams(BaseModel):
    """A study's data is one record (``conditions`` + ``measurement``) or several (``records``)."""

    model_config = STRICT

    hull_id: int = Field(ge=1, le=MAX_ID, description="stored hull")
    kind: Kind = Field(description="measurement kind")
    conditions: dict[str, Any] | None = Field(None, description="GET /api/v1/studies/conditions documents the keys")
    measurement: dict[str, list[float]] | None = Field(
        None, description="measured columns {name: [values]}, canonical SI names")
    records: list[RecordParams] | None = Field(
        None, min_length=1, max_length=MAX_RECORDS,
        description="several records of this kind in their own conditions, fitted with shared parameters "
                    "(in place of conditions + measurement)")
    effects: list[str] = Field(default_factory=list, max_length=len(EFFECTS),
                               description="effect ids (GET /api/v1/effects) included in this iteration")
    start: dict[str, float] | None = Field(None, description="starting values of the fitted parameters")
    index: int = Field(0, ge=0, le=10_000, description="the iteration's number in its study")

    def _check_record(self, conditions, measurement, prefix: str) -> tuple[dict, list]:
        """The record's conditions (cleaned) and its errors, located under ``prefix``."""
        errors = []
        try:
            conditions = validate_conditions(self.kind, conditions)
        except ConditionsError as exc:
            errors += [_as_error(prefix + loc, msg) for loc, msg in exc.errors]
        try:
            measurement_from_columns(self.kind, measurement)
        except ValueError as exc:
            errors.append(_as_error(*_loc_msg(exc, "measurement", prefix)))
        return conditions, errors

    @model_validator(mode="after")
    def _check_study(self):
        errors = []
        if self.records is not None:
            for field in ("conditions", "measurement"):
                if getattr(self, field) is not None:
                    errors.append(((field,), "value_error", f"give {field} inside each record, not beside records"))
            labels = [r.label for r in self.records]
            for i, r in enumerate(self.records):
                if r.label in labels[:i]:
                    errors.append((("records", i, "label"), "value_error", f"label {r.label!r} is used twice"))
                r.conditions, errs = self._check_record(r.conditions, r.measurement, f"records.{i}.")
                errors += errs
            rows = sum(len(next(iter(r.measurement.values()), [])) for r in self.records)
            if rows > MAX_STUDY_ROWS:
                errors.append((("records",), "value_error",
                               f"{rows} rows over all records, more than a study may hold ({MAX_STUDY_ROWS})"))
        else:
            for field in ("conditions", "measurement"):
                if getattr(self, field) is None:
                    errors.append(((field,), "missing", "field required (or give records)"))
            if not errors:
                self.conditions, errs = self._check_record(self.conditions, self.measurement, "")
                errors += errs
        seen = set()
        for i, eid in enumerate(self.effects):
            if eid not in EFFECTS:
                errors.append(((("effects", i)), "value_error", f"unknown effect {eid!r}; GET /api/v1/effects"))
            elif self.kind not in EFFECTS[eid].kinds:
                errors.append(((("effects", i)), "value_error", f"{eid} does not apply to {self.kind} measurements"))
            elif eid in seen:
                errors.append(((("effects", i)), "value_error", f"{eid} is listed twice"))
            seen.add(eid)
        if errors:
            raise invalid(type(self).__name__, errors)
        return self

    def data(self) -> dict:
        """What identifies the study's data (for caching)."""
        if self.records is not None:
            return {"records": [r.model_dump() for r in self.records]}
        return {"conditions": self.conditions, "measurement": self.measurement}


class IterationParams(StudyJobParams):
    pass


class DiagnoseParams(StudyJobParams):
    history: list[list[str]] = Field(default_factory=list, max_length=10_000,
                                     description="the effects of the study's earlier iterations, oldest first: a "
                                                 "move back to one of them is never recommended")


class SynthParams(BaseModel):
    model_config = STRICT

    hull_id: int = Field(ge=1, le=MAX_ID, description="stored hull")
    kind: Kind = Field(description="measurement kind")
    conditions: dict[str, Any] = Field(description="study conditions plus the truth simulator's own keys")
    hidden: dict[str, dict[str, float]] = Field(default_factory=dict, description="{effect id: {parameter: value}}")
    noise_relative: float = Field(0.01, ge=0, le=0.5, description="noise standard deviation / max |y|")
    noise_std: float | None = Field(None, ge=0, description="noise standard deviation in y units (overrides)")
    seed: int = Field(0, ge=0, le=2**32 - 1)

    @model_validator(mode="after")
    def _check_synth(self):

        errors = []
        try:
            self.conditions = validate_conditions(self.kind, self.conditions, synth=True)
        except ConditionsError as exc:
            errors += [_as_error(loc, msg) for loc, msg in exc.errors]
        for eid, values in self.hidden.items():
            try:
                _check_hidden(self.kind, {eid: values})
            except ValueError as exc:
                loc, msg = _loc_msg(exc, f"hidden.{eid}")
                rest = loc[len(f"hidden.{eid}"):].lstrip(".") if loc.startswith(f"hidden.{eid}") else ""
                errors.append((("hidden", eid, rest) if rest else ("hidden", eid), "value_error", msg))
        if errors:
            raise invalid("SynthParams", errors)
        return self
