"""The fast JSON writer and reader (``contracts.jsonsafe.dumps_bytes`` / ``loads_stored``) mean
exactly what the reference path means: ``json.dumps(to_jsonable(value))`` of the standard
library. Reference: that path, value for value (exact equality after parsing); tolerance none.
"""

from __future__ import annotations

import dataclasses
import json
import math
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pytest
from pydantic import BaseModel

from hullab.contracts.jsonsafe import dumps_bytes, loads_stored, to_jsonable


@dataclasses.dataclass
class Plain:
    a: float
    b: list


@dataclasses.dataclass
class OwnForm:
    """A dataclass with its own JSON form: ``to_dict`` must win over its fields."""

    secret: float

    def to_dict(self) -> dict:
        return {"shown": self.secret * 2}


class Model(BaseModel):
    x: float
    when: datetime


CASES = {
    "non-finite floats": {"a": math.nan, "b": [math.inf, -math.inf, 1.5], "c": -0.0},
    "numpy arrays with NaN": {"v": np.array([1.0, np.nan, np.inf]), "m": np.arange(6.0).reshape(2, 3)},
    "numpy scalars": [np.float64("nan"), np.float32(0.25), np.int64(7), np.bool_(True)],
    "integer arrays": np.array([[1, 2], [3, 4]], dtype=np.int32),
    "non-string keys": {1: "one", 2.5: "two and a half"},
    "datetimes": {"t": datetime(2026, 12, 24, 3, 0, 1, 250, tzinfo=timezone.utc), "naive": datetime(2026, 1, 2, 3, 4, 5)},
    "tuples and sets": {"t": (1, 2.0, "x"), "s": {3}},
    "dataclass": Plain(1.0, [math.nan]),
    "dataclass with to_dict": OwnForm(2.0),
    "pydantic model": Model(x=1.25, when=datetime(2026, 1, 1, tzinfo=timezone.utc)),
    "path": {"p": Path("/tmp/x")},
    "integer beyond 64 bits": {"big": 2 ** 70, "small": 3},
    "text": {"s": "ünïcode \u2028 \"quoted\" </script>", "empty": ""},
    "deep": {"a": [{"b": [{"c": [1, 2, {"d": None}]}]}]},
}


@pytest.mark.parametrize("name", CASES)
def test_fast_writer_means_what_the_reference_path_means(name):
    value = CASES[name]
    reference = json.loads(json.dumps(to_jsonable(value), allow_nan=False))
    assert json.loads(dumps_bytes(value)) == reference


def test_writer_never_emits_nan_or_infinity():
    """Reference: RFC 8259 has no NaN; strict parsers (the browser's JSON.parse) refuse it."""
    text = dumps_bytes({"a": [math.nan, np.inf], "b": np.array([np.nan])}).decode()
    assert "NaN" not in text and "Infinity" not in text
    assert json.loads(text, parse_constant=lambda c: pytest.fail(f"constant {c}")) == {"a": [None, None], "b": [None]}


def test_writer_refuses_what_cannot_be_json():
    """As ``to_jsonable``: an object with no JSON form is a TypeError, not a silent repr."""
    with pytest.raises(TypeError):
        dumps_bytes({"x": object()})


def test_stored_reader_reads_old_nan_rows():
    """A row written by the standard library with NaN (before results were cleaned) still reads."""
    assert loads_stored('{"a": [1.0, 2]}') == {"a": [1.0, 2]}
    old = loads_stored('{"a": NaN}')
    assert math.isnan(old["a"])
