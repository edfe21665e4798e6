"""The effect catalog of the validation workbench: model extensions with stable ids (issue 6)."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter

from hullab.services import catalog
from hullab.services.catalog import KINDS

router = APIRouter(tags=["validation"])

MeasurementKind = Literal[KINDS]  # type: ignore[valid-type]


@router.get("/effects")
def list_effects(kind: MeasurementKind | None = None) -> dict:
    """Every catalog effect (id, title, physics, residual signature, reference, parameters with
    units and bounds, kinds it applies to, what separates it from look-alikes), in catalog
    order; ``kind`` keeps those that apply to one measurement kind."""
    return catalog.effects(kind)
