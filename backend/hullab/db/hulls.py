"""Storing and loading hulls: the only place that converts between Hull and HullRecord."""

from __future__ import annotations

import numpy as np
from sqlalchemy import func, select
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session, defer

from hullab.physics.hull.library import demo_hulls
from hullab.physics.hull.types import Hull, HullError

from ..contracts.jsonsafe import sha256_hex, to_jsonable
from .models import AppMeta, HullRecord


def hull_geometry(hull: Hull) -> dict:
    """``hull.to_dict()`` as plain JSON. Non-finite station coordinates are refused, not nulled."""
    for i, section in enumerate(hull.sections):
        if not (np.isfinite(section.y).all() and np.isfinite(section.z).all()):
            raise HullError(f"stations[{i}]", "contains NaN or infinite coordinates")
    return to_jsonable(hull.to_dict())


def hull_summary(hull: Hull) -> dict:
    """What the library list shows of a hull: its particulars and metadata."""
    particulars = {"length_m": hull.length, "breadth_m": 2.0 * hull.max_half_breadth,
                   "depth_m": hull.depth, "n_stations": len(hull.sections)}
    if "draft_m" in hull.metadata:
        particulars["draft_m"] = hull.metadata["draft_m"]
    return to_jsonable({"particulars": particulars, "metadata": hull.metadata})


def add_hull(session: Session, hull: Hull, source: str, workspace_id: int | None = None) -> HullRecord:
    """Add ``hull`` to the session (flushed, not committed) and return its record."""
    geometry = hull_geometry(hull)
    record = HullRecord(name=hull.name, source=source, geometry=geometry, workspace_id=workspace_id,
                        content_hash=sha256_hex(geometry), summary=hull_summary(hull))
    session.add(record)
    session.flush()
    return record


def hull_from_record(record: HullRecord) -> Hull:
    return Hull.from_dict(record.geometry)


def summary_rows(session: Session, where: object = True) -> list[tuple[HullRecord, dict]]:
    """Every hull (``where`` holds) with its stored summary, in id order, without loading
    geometry; a row stored before summaries existed gets its summary now (once)."""
    records = session.scalars(select(HullRecord).options(defer(HullRecord.geometry)).where(where)
                              .order_by(HullRecord.id)).all()
    rows = []
    for record in records:
        if record.summary is None:
            record.summary = hull_summary(hull_from_record(record))
        rows.append((record, record.summary))
    if session.dirty:
        try:
            session.commit()
        except OperationalError:  # locked by a writer (a read-only session): store it next time
            session.rollback()
    return rows


def load_hull(session: Session, hull_id: int) -> Hull | None:
    record = session.get(HullRecord, hull_id)
    return None if record is None else hull_from_record(record)


DEMO_HULLS_SEEDED = "demo_hulls_seeded"


def seed_demo_hulls_once(session: Session) -> int:
    """Store the library's demo hulls the first time a database is used; returns how many.

    The marker row makes this "once per installation": deleting the demo hulls does not bring
    them back at the next start.
    """
    if session.get(AppMeta, DEMO_HULLS_SEEDED) is not None:
        return 0
    hulls = demo_hulls()
    for hull in hulls:
        add_hull(session, hull, source="library:demo")
    session.add(AppMeta(key=DEMO_HULLS_SEEDED, value=str(len(hulls))))
    session.commit()
    return len(hulls)


def hull_count(session: Session) -> int:
    return session.scalar(select(func.count()).select_from(HullRecord)) or 0
