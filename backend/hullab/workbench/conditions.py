"""Study conditions: the documented keys per measurement kind, and their validation.

A study's ``conditions`` is a JSON object. Which top-level keys a kind reads is the kind
model's ``condition_keys`` (:func:`hullab.workbench.kinds.model_for`); what each key
means, its unit and its limits is documented here once (:data:`KEY_DOCS`, :data:`LOADING_DOCS`)
and served by ``GET /api/v1/studies/conditions``. A kind model may document a key of its own in
an optional ``condition_docs`` mapping (same shape); such a key is then accepted as any JSON
value and checked by the model when the study runs. A synthetic measurement (``synth``) also
takes the truth simulator's own keys (:data:`SYNTH_DOCS`, or a ``CONDITION_DOCS`` mapping in
the kind's synth module), e.g. the release heel and the record length of a roll decay.

Unknown keys are refused: every error names ``conditions.<key>`` (``conditions.loading.<key>``).
"""

from __future__ import annotations

import importlib
import math
from typing import Any

from ..physics.constants import RHO_FRESH, RHO_SEA
from .catalog import KINDS
from .condition_docs import choice_doc, number_doc
from . import measured_apart
from ..physics.errors import InputError
from ..physics.errors import location_of


class ConditionsError(ValueError):
    """Rejected conditions; ``errors`` are ``(location, message)`` pairs, e.g. ``conditions.mode``."""

    def __init__(self, errors: list[tuple[str, str]]):
        self.errors = errors
        super().__init__("; ".join(f"{loc}: {msg}" for loc, msg in errors))


#: ``conditions.loading``: weight and centre of gravity (:class:`hullab.physics.loading.Loading`).
LOADING_DOCS: dict[str, dict] = {
    "draft_m": number_doc("m", "draft at the hull's reference (even keel unless LCG_m says otherwise); give exactly "
                         "one of draft_m and displacement_kg", lower=0.0, lower_strict=True),
    "displacement_kg": number_doc("kg", "mass displacement; the hull is balanced in draft and trim", lower=0.0,
                            lower_strict=True),
    "KG_m": number_doc("m", "height of the centre of gravity above the baseline (solid, before free-surface correction)",
                 lower=0.0, required=True),
    "kxx_m": number_doc("m", "roll radius of gyration about G (required by the roll kinds and roll RAOs)", lower=0.0,
                  lower_strict=True),
    "kyy_m": number_doc("m", "pitch radius of gyration about G (pitch RAO)", lower=0.0, lower_strict=True),
    "LCG_m": number_doc("m", "longitudinal position of G from the hull origin (x forward); omitted: even keel"),
    "TCG_m": number_doc("m", "transverse position of G, to port + (a list to starboard needs TCG_m < 0)"),
    "water": choice_doc(("sea", "fresh"), f"water density: sea {RHO_SEA} kg/m^3 or fresh {RHO_FRESH} kg/m^3 (ITTC 7.5-02-01-03, 15 degC)", "sea"),
    "free_surface_m": number_doc("m", "virtual rise of G from free surfaces in tanks (sum FSM / displacement)",
                           lower=0.0),
}

#: Top-level condition keys; each kind reads the subset its model lists in ``condition_keys``.
KEY_DOCS: dict[str, dict] = {
    "loading": {"type": "object", "description": "weight and centre of gravity: draft_m or displacement_kg, KG_m, "
                                                 "kxx_m, optional kyy_m, LCG_m, TCG_m, water, free_surface_m; "
                                                 "needed by every kind except resistance given Savitsky's inputs "
                                                 "directly (the kind's model says so when it is missing)",
                "keys": LOADING_DOCS, "required": False},
    "speed_mps": number_doc("m/s", "forward speed of the test (towing-tank carriage or model speed)", lower=0.0),
    "heading_deg": number_doc("deg", "wave heading relative to the ship: 180 head seas, 90 beam, 0 following",
                        lower=-360.0, upper=360.0),
    "wave_height_m": number_doc("m", "regular wave height, crest to trough", lower=0.0),
    "wave_length_m": number_doc("m", "regular wave length", lower=0.0, lower_strict=True),
    "mode": choice_doc(("heave", "pitch", "roll"), "the RAO's motion: heave in m/m; pitch and roll as rotation "
                                              "amplitude over the wave slope k zeta_a"),
    "LCG_m": number_doc("m", "longitudinal centre of gravity for a planing craft (Savitsky), forward of the transom"),
    "VCG_m": number_doc("m", "vertical centre of gravity above the keel for a planing craft (Savitsky)", lower=0.0),
    "deadrise_deg": number_doc("deg", "deadrise angle at the LCG (planing)", lower=0.0, upper=90.0, upper_strict=True),
    "chine_beam_m": number_doc("m", "beam over the chines (planing)", lower=0.0, lower_strict=True),
    "water": choice_doc(("sea", "fresh"), f"water density: sea {RHO_SEA} kg/m^3 or fresh {RHO_FRESH} kg/m^3 (ITTC 7.5-02-01-03, 15 degC)", "sea"),
    measured_apart.KEY: measured_apart.DOC,
    "trim": choice_doc(("free", "fixed"), "GZ: the hull trims freely as it heels (free) or keeps its upright trim "
                                     "(fixed)", "free"),
}

#: Extra keys of the synthetic-measurement generators (the truth simulator's test set-up).
SYNTH_DOCS: dict[str, dict[str, dict]] = {
    "roll_decay": {
        "linear_damping_ratio": number_doc("-", "the truth's linear damping ratio zeta (B1 = 2 zeta w0 I44); default 0.03",
                                     lower=0.0, upper=1.0, upper_strict=True),
        "initial_roll_deg": number_doc("deg", "release heel; default 15", lower=-60.0, upper=60.0),
        "duration_s": number_doc("s", "record length; default 12 natural periods", lower=0.0, lower_strict=True,
                           upper=7200.0),
        "sample_dt_s": number_doc("s", "sampling interval; default period / 40", lower=0.0, lower_strict=True),
    },
}


def _model(kind: str):
    from .kinds import model_for

    return model_for(kind)


def kind_keys(kind: str) -> dict[str, dict]:
    """The documented condition keys of ``kind`` (raises ``ValueError("kind: ...")``)."""
    if kind not in KINDS:
        raise InputError("kind", f"must be one of {', '.join(KINDS)}, got {kind!r}")
    model = _model(kind)
    own = dict(getattr(model, "condition_docs", None) or {})
    out = {}
    for key in model.condition_keys:
        doc = own.get(key) or KEY_DOCS.get(key)  # the model's own word on a key comes first
        out[key] = doc if isinstance(doc, dict) else {"type": "any", "required": False,
                                                      "description": f"read by the {kind} model"}
    return out


def synth_keys(kind: str) -> dict[str, dict]:
    """The synthetic generator's own keys for ``kind`` (beyond the study keys)."""
    docs = dict(SYNTH_DOCS.get(kind, {}))
    module = importlib.import_module(f"{__package__}.synth.{kind}")
    declared = getattr(module, "CONDITION_DOCS", None)
    if isinstance(declared, dict):
        docs.update({k: v if isinstance(v, dict) else {"type": "any", "required": False, "description": str(v)}
                     for k, v in declared.items()})
    for key in getattr(module, "CONDITION_KEYS", ()) or ():
        docs.setdefault(key, {"type": "any", "required": False, "description": "read by the truth simulator"})
    return docs


def _check_value(doc: dict, value: Any) -> str | None:
    """An error message for ``value`` against ``doc``, or None."""
    kind = doc.get("type")
    if kind == "number" and doc.get("enum") is None:
        if value is None:
            return None if not doc.get("required") else "required"
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            return "must be a finite number"
        lo, hi = doc.get("lower"), doc.get("upper")
        unit = f" {doc['unit']}" if doc.get("unit") not in (None, "-") else ""
        if lo is not None and (value < lo or doc.get("lower_strict") and value == lo):
            return f"must be {'>' if doc.get('lower_strict') else '>='} {lo:g}{unit}, got {value:g}"
        if hi is not None and (value > hi or doc.get("upper_strict") and value == hi):
            return f"must be {'<' if doc.get('upper_strict') else '<='} {hi:g}{unit}, got {value:g}"
        return None
    if kind == "string" and isinstance(doc.get("enum"), list):
        if value not in doc["enum"]:
            return f"must be one of {', '.join(doc['enum'])}, got {value!r}"
        return None
    return None


def _check_loading(value: Any, errors: list[tuple[str, str]]) -> dict | None:
    root = "conditions.loading"
    if not isinstance(value, dict):
        errors.append((root, "must be an object with draft_m or displacement_kg, KG_m and kxx_m"))
        return None
    out = {}
    for key, v in value.items():
        if key not in LOADING_DOCS:
            errors.append((f"{root}.{key}", f"unknown field; valid fields: {', '.join(LOADING_DOCS)}"))
            continue
        msg = _check_value(LOADING_DOCS[key], v)
        if msg:
            errors.append((f"{root}.{key}", msg))
        elif v is not None:
            out[key] = v
    if "KG_m" not in value or value.get("KG_m") is None:
        errors.append((f"{root}.KG_m", "required (height of G above the baseline, m)"))
    if ("draft_m" in out) == ("displacement_kg" in out) and not any(
            loc in (f"{root}.draft_m", f"{root}.displacement_kg") for loc, _ in errors):
        errors.append((f"{root}.draft_m", "give exactly one of draft_m and displacement_kg"))
    return out


def validate_conditions(kind: str, conditions: Any, *, synth: bool = False) -> dict:
    """Check ``conditions`` against the documented keys of ``kind`` (plus the synthetic
    generator's with ``synth``); returns a clean copy (``None`` values dropped). Raises
    :class:`ConditionsError` listing every problem, each naming ``conditions.<key>``."""
    try:
        keys = kind_keys(kind)
    except ValueError as exc:
        raise ConditionsError([location_of(exc, "kind")]) from None
    if synth:
        keys = {**keys, **{k: v for k, v in synth_keys(kind).items() if k not in keys}}
    if not isinstance(conditions, dict):
        raise ConditionsError([("conditions", "must be a JSON object")])
    errors: list[tuple[str, str]] = []
    out: dict = {}
    for key, value in conditions.items():
        loc = f"conditions.{key}"
        if key not in keys:
            errors.append((loc, f"unknown key for {kind}; valid keys: {', '.join(keys) or '(none)'}"))
            continue
        doc = keys[key]
        if key == "loading":
            loading = _check_loading(value, errors)
            if loading is not None:
                out[key] = loading
            continue
        msg = _check_value(doc, value)
        if msg:
            errors.append((loc, msg))
        elif value is not None:
            out[key] = value
    for key, doc in keys.items():
        if doc.get("required") is True and key not in conditions:
            errors.append((f"conditions.{key}", "required"))
    if errors:
        raise ConditionsError(errors)
    return out


def describe() -> dict:
    """The documentation of every condition key per kind (whether its model exists yet, the
    keys its model reads, the synthetic generator's extra keys), for ``GET /api/v1/studies/conditions``."""
    kinds = {}
    for kind in KINDS:
        try:
            keys = kind_keys(kind)
            available, reason = True, None
        except ValueError as exc:
            keys, available, reason = {}, False, str(exc)
        kinds[kind] = {"available": available, "reason": reason, "conditions": keys,
                       "synth_conditions": synth_keys(kind) if available else {}}
    return {"kinds": kinds, "loading": LOADING_DOCS, "keys": KEY_DOCS}
