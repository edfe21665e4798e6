"""What every generator shares: parameter checks, station spacing, and the particulars at a draft
integrated from the generated stations (a small self-contained integrator: the app's
hydrostatics live in hullab.physics.hydrostatics)."""

from __future__ import annotations

import math

import numpy as np

from ..types import Hull, HullError, Section
from ..validate import validate_sections


def _err(param: str, reason: str) -> HullError:
    return HullError(f"parameters.{param}", reason)


def _positive(**kw: float) -> None:
    for k, v in kw.items():
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise _err(k, f"must be a positive number, got {v!r}")


def _stations(length: float, n: int, name: str = "n_stations") -> np.ndarray:
    if not (isinstance(n, (int, np.integer)) and n >= 3):
        raise _err(name, f"must be an integer >= 3, got {n!r}")
    return np.linspace(0.0, length, int(n))


def _dedupe(y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop consecutive repeated points (e.g. a flat keel that shrinks to zero at the stem)."""
    keep = np.ones(len(y), dtype=bool)
    keep[1:] = (np.diff(y) != 0) | (np.diff(z) != 0)
    return y[keep], z[keep]


# hydrostatics.py; this one only fills metadata and calibrates generators).


def _half_below(y: np.ndarray, z: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Closed port half-polygon of the part of a section below z = t, and the half-breadth at t."""
    if t <= z[0]:
        return np.empty(0), np.empty(0), 0.0
    j = int(np.searchsorted(z, t, side="left"))  # first index with z >= t
    if j >= len(z):
        yy, zz, b = y, z, 0.0
    elif z[j] == t:
        yy, zz, b = y[: j + 1], z[: j + 1], float(y[j])
    else:
        f = (t - z[j - 1]) / (z[j] - z[j - 1])
        b = float(y[j - 1] + f * (y[j] - y[j - 1]))
        yy, zz = np.append(y[:j], b), np.append(z[:j], t)
    top = zz[-1]
    return np.concatenate([[0.0], yy, [0.0]]), np.concatenate([[zz[0]], zz, [top]]), b


def particulars(sections: tuple[Section, ...] | list[Section], draft: float) -> dict:
    """Volume, coefficients, LCB, KB, BMt at even-keel ``draft`` (trapezoid over stations)."""
    xs = np.array([s.x for s in sections])
    area = np.zeros(len(xs))
    mz = np.zeros(len(xs))
    b = np.zeros(len(xs))
    for i, s in enumerate(sections):
        py, pz, b[i] = _half_below(s.y, s.z, draft)
        if py.size:
            cross = py * np.roll(pz, -1) - np.roll(py, -1) * pz
            a = 0.5 * cross.sum()
            area[i] = 2.0 * a
            mz[i] = 2.0 * (cross * (pz + np.roll(pz, -1))).sum() / 6.0
    length = float(xs[-1] - xs[0])
    breadth = 2.0 * float(max(s.y.max() for s in sections))
    vol = float(np.trapezoid(area, xs))
    awp = float(np.trapezoid(2.0 * b, xs))
    it = float(np.trapezoid(2.0 * b**3 / 3.0, xs))
    bwl = 2.0 * float(b.max())
    out = {"L_m": length, "B_m": breadth, "T_m": draft,
           "D_m": float(max(s.z.max() for s in sections)),
           "volume_m3": vol, "waterplane_area_m2": awp}
    if vol > 0 and bwl > 0:
        am = float(area.max())
        out.update(
            B_wl_m=bwl,
            Cb=vol / (length * bwl * draft),
            Cm=am / (bwl * draft),
            Cp=vol / (am * length),
            Cwp=awp / (length * bwl),
            LCB_m=float(np.trapezoid(area * xs, xs)) / vol,
            KB_m=float(np.trapezoid(mz, xs)) / vol,
            BMt_m=it / vol,
        )
        out["KMt_m"] = out["KB_m"] + out["BMt_m"]
    return out


def _hull(kind: str, name: str, sections: list[Section], params: dict, draft: float,
          notes: list[str]) -> Hull:
    validate_sections(sections)
    meta = {"generator": kind, "parameters": params, "draft_m": draft,
            "particulars": particulars(sections, draft), "notes": notes}
    return Hull(name=name or kind, sections=tuple(sections), metadata=meta)
