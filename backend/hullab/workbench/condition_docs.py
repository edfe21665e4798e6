"""The shape of a documented condition key (served by ``GET /api/v1/studies/conditions`` and
checked by :mod:`.conditions`): written once, used by every kind model and truth simulator."""

from __future__ import annotations


def number_doc(unit: str, description: str, *, lower: float | None = None, upper: float | None = None,
               lower_strict: bool = False, upper_strict: bool = False, required: bool = False) -> dict:
    """A number in ``unit`` within [lower, upper] (an open end when ``*_strict``)."""
    return {"type": "number", "unit": unit, "description": description, "lower": lower, "upper": upper,
            "lower_strict": lower_strict, "upper_strict": upper_strict, "required": required}


def choice_doc(values: tuple[str, ...], description: str, default: str | None = None, required: bool = False) -> dict:
    """One of ``values``."""
    return {"type": "string", "enum": list(values), "description": description, "default": default,
            "required": required}
