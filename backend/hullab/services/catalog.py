"""What the workbench offers, for the API: the measurement kinds, the effect catalog, the
conditions each kind reads and its measurement CSV columns."""

from __future__ import annotations

from hullab.contracts.params.study import MAX_RECORDS
from hullab.workbench.catalog import EFFECTS, KINDS
from hullab.workbench.conditions import describe
from hullab.workbench.measurements import describe_columns

__all__ = ["KINDS", "MAX_RECORDS", "EFFECT_COUNT", "effects", "conditions"]

#: How many effects the catalog holds (a bound on the ids one request may name).
EFFECT_COUNT = len(EFFECTS)


def effects(kind: str | None = None) -> dict:
    """Every catalog effect (id, title, physics, residual signature, reference, parameters with
    units and bounds, kinds it applies to, what separates it from look-alikes), in catalog order;
    ``kind`` keeps those that apply to one measurement kind."""
    rows = [e.to_dict() for e in EFFECTS.values() if kind is None or kind in e.kinds]
    return {"kind": kind, "kinds": list(KINDS), "effects": rows}


def conditions() -> dict:
    """Per measurement kind: whether its model exists, the condition keys it reads (type, unit,
    limits, meaning), the synthetic generator's extra keys, and the measurement CSV columns."""
    doc = describe()
    columns = describe_columns()
    for kind, entry in doc["kinds"].items():
        entry["measurement_columns"] = columns[kind]
    return doc
