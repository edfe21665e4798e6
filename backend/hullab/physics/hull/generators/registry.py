"""Each generator's parameters (unit, default, bounds) for forms and the API, and :func:`generate`,
which validates a parameter dict against them."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from ..types import Hull, HullError
from .common import _err
from .mathematical import box, wigley, wigley1
from .round_bilge import round_bilge
from .v_planing import v_planing


@dataclass(frozen=True)
class ParamSpec:
    """One generator parameter: bounds are inclusive; ``optional`` parameters accept ``None``."""

    name: str
    unit: str
    default: float | int | None
    min: float
    max: float
    description: str
    integer: bool = False
    optional: bool = False


@dataclass(frozen=True)
class GeneratorSpec:
    """A generator, its title and its parameters (for forms, the API and :func:`generate`)."""

    func: Callable[..., Hull]
    title: str
    params: tuple[ParamSpec, ...]
    description: str = ""

    def to_dict(self) -> dict:
        """JSON-ready description (no function object)."""
        return {"title": self.title, "description": self.description,
                "params": [asdict(p) for p in self.params]}


def _P(name, unit, default, lo, hi, desc, integer=False, optional=False) -> ParamSpec:  # noqa: N802
    return ParamSpec(name, unit, default, lo, hi, desc, integer, optional)


_NST = lambda d: _P("n_stations", "", d, 3, 401, "number of stations, equally spaced", True)  # noqa: E731



def _wigley_parameters(length: float, breadth: float, draft: float, depth: float, depth_text: str) -> tuple:
    """A Wigley hull's parameters with these defaults."""
    return (_P("length_m", "m", length, 0.1, 1000.0, "length"),
            _P("breadth_m", "m", breadth, 0.01, 200.0, "waterline breadth"),
            _P("draft_m", "m", draft, 0.005, 100.0, "design draft"),
            _P("depth_m", "m", depth, 0.01, 100.0, depth_text),
            _NST(41),
            _P("points", "", 31, 5, 201, "points per section", True))


GENERATORS: dict[str, GeneratorSpec] = {
    "box": GeneratorSpec(box, "Box barge", (
        _P("length_m", "m", 10.0, 0.01, 1000.0, "length"),
        _P("breadth_m", "m", 2.0, 0.01, 200.0, "breadth"),
        _P("depth_m", "m", 1.0, 0.01, 100.0, "depth (keel to deck)"),
        _P("draft_m", "m", None, 0.001, 100.0, "design draft (metadata; default D/2)", optional=True),
        _NST(21),
    ), "rectangular sections; analytic hydrostatics"),
    "wigley": GeneratorSpec(wigley, "Wigley parabolic hull", _wigley_parameters(
        4.0, 0.4, 0.25, 0.4, "depth (wall-sided above the waterline)"), "y = B/2 (1 - xi^2)(1 - zeta^2); V = 4/9 LBT"),
    "wigley1": GeneratorSpec(wigley1, "Wigley I (Journee 1992)", _wigley_parameters(
        3.0, 0.3, 0.1875, 0.25, "depth (assumed; wall-sided above the waterline)"),
        "TU Delft report 909 Wigley I: Cb 0.561, Cm 0.909"),
    "v_planing": GeneratorSpec(v_planing, "Hard-chine V (planing) hull", (
        _P("length_m", "m", 0.64, 0.1, 200.0, "length (transom to stem)"),
        _P("chine_beam_m", "m", 0.18, 0.01, 50.0, "beam over the chines"),
        _P("deadrise_deg", "deg", 20.0, 0.0, 70.0, "deadrise angle (constant aft of the bow)"),
        _P("depth_m", "m", 0.10, 0.005, 30.0, "depth (keel to deck)"),
        _P("keel_half_width_m", "m", 0.0, 0.0, 10.0,
           "half-width of a flat keel strip (derived instead when the chine height is given)"),
        _P("chine_height_m", "m", None, 0.001, 30.0,
           "chine height above the keel at full beam (default (b/2 - k) tan(deadrise)); "
           "given, it sets the flat-keel width; at most the pure-V height (b/2) tan(deadrise)",
           optional=True),
        _P("transom_beam_m", "m", None, 0.005, 50.0,
           "chine beam at the transom: linear taper of the aft body to the chine beam at the "
           "start of the bow, constant deadrise (default: the chine beam, prismatic)",
           optional=True),
        _P("flare_deg", "deg", 0.0, -30.0, 45.0, "topside flare from vertical, outward +"),
        _P("bow_length_frac", "", 0.4, 0.05, 1.0, "tapering bow length / L"),
        _P("draft_m", "m", None, 0.001, 30.0, "design draft (metadata; default chine height)",
           optional=True),
        _NST(21),
    ), "constant-deadrise aft body (prismatic or tapered to the transom), bow tapering to a "
       "sharp stem"),
    "round_bilge": GeneratorSpec(round_bilge, "Round-bilge hull from particulars", (
        _P("length_m", "m", 100.0, 0.1, 1000.0, "length between perpendiculars"),
        _P("breadth_m", "m", 16.0, 0.01, 200.0, "moulded breadth"),
        _P("draft_m", "m", 6.0, 0.005, 100.0, "design draft"),
        _P("depth_m", "m", 10.0, 0.01, 100.0, "depth"),
        _P("Cb", "", 0.6, 0.25, 0.95, "block coefficient at the design draft"),
        _P("Cm", "", 0.95, 0.5, 0.995, "midship-section coefficient"),
        _P("Cwp", "", None, 0.5, 0.99, "waterplane coefficient (default: similar sections)",
           optional=True),
        _P("lcb_frac", "L", 0.0, -0.05, 0.05, "LCB forward of midship / L"),
        _NST(21),
        _P("points", "", 25, 5, 201, "points per section below the waterline", True),
        _P("flare_deg", "deg", 0.0, 0.0, 60.0,
           "side flare above the design waterline at the forward end, from vertical; grows "
           "linearly from 0 at midship; breadth capped at B"),
        _P("flare_aft_deg", "deg", None, 0.0, 60.0,
           "flare above the design waterline at the aft end (default: same as forward)",
           optional=True),
    ), "sectional-area curve and superelliptic sections fitted to Cb, Cm (and Cwp, LCB); "
       "optional flare above the waterline"),
}


def _coerce(p: ParamSpec, value) -> float | int | None:
    loc = p.name
    if value is None or (isinstance(value, str) and value.strip() == ""):
        if p.optional:
            return None
        raise _err(loc, "required")
    if isinstance(value, bool):
        raise _err(loc, f"not a number: {value!r}")
    if isinstance(value, str):
        try:
            value = float(value.strip())
        except ValueError:
            raise _err(loc, f"not a number: {value!r}") from None
    if not isinstance(value, (int, float, np.integer, np.floating)):
        raise _err(loc, f"not a number: {value!r}")
    v = float(value)
    unit = f" {p.unit}" if p.unit else ""
    if not math.isfinite(v):
        raise _err(loc, f"not finite: {value!r}")
    if p.integer:
        if v != int(v):
            raise _err(loc, f"must be an integer, got {value!r}")
        v = int(v)
    if not (p.min <= v <= p.max):
        raise _err(loc, f"{v:g}{unit} is out of range: must be from {p.min:g} to {p.max:g}{unit}")
    return v


def generate(kind: str, params: dict, name: str) -> Hull:
    """Build hull ``kind`` from ``params`` (missing ones take their defaults), validated.

    Errors: unknown kind -> ``HullError("generator", ...)``; unknown, non-numeric or
    out-of-range parameter -> ``HullError("parameters.<p>", ...)`` with unit and bounds;
    cross-field faults (draft >= depth, Cb > Cm, chine above the deck, ...) likewise name a
    parameter.
    """
    spec = GENERATORS.get(kind)
    if spec is None:
        raise HullError("generator", f"unknown generator {kind!r}; expected one of {', '.join(GENERATORS)}")
    if not isinstance(params, dict):
        raise HullError("parameters", f"must be an object, got {type(params).__name__}")
    known = {p.name: p for p in spec.params}
    for k in params:
        if k not in known:
            raise _err(str(k), f"unknown parameter for {kind!r}; expected {', '.join(known)}")
    values = {p.name: _coerce(p, params.get(p.name, p.default)) for p in spec.params}
    return spec.func(**values, name=name)
