"""Shared pieces of every parameter model: strictness and errors that carry their own locations."""

from __future__ import annotations

from typing import Annotated

from pydantic import ConfigDict, Field
from pydantic_core import PydanticCustomError, ValidationError

#: The largest id the database's integer keys hold; a larger one is a 404 or a 422, never a 500.
MAX_ID = 2**63 - 1

#: A stored hull's id in any params model (an id no database can hold is a 422, not a 500).
HullId = Annotated[int, Field(ge=1, le=MAX_ID, description="stored hull (GET /api/v1/hulls)")]

#: Unknown fields and NaN/inf are refused (422 naming the field), for every kind.
STRICT = ConfigDict(extra="forbid", allow_inf_nan=False)


def invalid(title: str, errors: list[tuple[tuple, str, str]]) -> ValidationError:
    """A ValidationError whose entries carry their own locations (model validators have none):
    ``errors`` are (location tuple, error type, message)."""
    return ValidationError.from_exception_data(title, [
        {"type": PydanticCustomError(kind, msg.replace("{", "(").replace("}", ")")),
         "loc": loc, "input": None}
        for loc, kind, msg in errors
    ])
