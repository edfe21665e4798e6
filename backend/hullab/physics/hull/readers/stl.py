"""STL (ASCII or binary) -> Hull by slicing the mesh into transverse half-sections.

Assumptions, stated because STL carries neither units nor axes:

* Axes: x forward, y to port, z up (:mod:`hullab.physics.axes`). The file's ``x`` is kept
  as is (the origin stays where the CAD put it; the hull metadata records the x range).
  ``z`` is shifted so that the lowest point of the mesh lies on the baseline ``z = 0``
  (drafts are measured from the baseline); the shift is recorded as ``z_shift_m``.
* A full hull must be symmetric about ``y = 0`` (its y extent balanced to 1 % of the
  breadth); a Y-up export is rejected with a hint rather than read sideways.
* A half hull (``half_hull=True``) is the port half, ``y >= 0``, open along the centre plane
  or closed by faces in it; it is mirrored to a full hull. A starboard half is mirrored to
  port, with a warning.
* The mesh must be a closed, consistently wound surface (a hull with a deck) after merging
  duplicate vertices. Repairs tried: merge vertices, fill small (triangle/quad) holes, fix
  winding and normals (trimesh.repair). Anything still open or non-manifold is rejected,
  naming the number of open edges: hydrostatics of an open mesh would be wrong silently.

Slicing: ``n_stations`` planes x = const from 0.05 % of the length inside the aft end to
0.05 % inside the forward end (a plane exactly at an end touches only an edge or a vertex
and gives a degenerate slice), using ``trimesh.Trimesh.section``. A slice with several loops
keeps the loop of largest area (warning: a multihull or an internal surface). The loop is
clipped to ``y >= 0``; its port outline runs from the lower centre-plane point (keel) to the
upper one (deck centre, so deck camber is kept). If the outline goes back down anywhere (an
overhang: spray rail, bulwark lip) it is replaced, with a warning, by its outer envelope
``y_max(z)``. Outlines longer than ``points_per_section`` are resampled by arc length, always
keeping corners (turn > 20 deg) such as chines and a box's bilge, so flat and hard-chine
sections stay exact.

References: trimesh (MIT) I/O and repair; checks as recommended in
docs/notes/stability.md section 2 (``is_watertight``, ``is_winding_consistent``, ``fix_normals``).
"""

from __future__ import annotations

import io

import numpy as np
import trimesh

from ..limits import check_triangles
from ..types import Hull, HullError, Section
from ..validate import validate_sections

#: Length units accepted for STL files, as metres per unit.
STL_UNITS: dict[str, float] = {"m": 1.0, "cm": 0.01, "mm": 0.001}

#: End inset of the first/last slicing plane as a fraction of the mesh length.
END_INSET = 5e-4


def _load(data: bytes) -> trimesh.Trimesh:
    if not isinstance(data, (bytes, bytearray)):
        raise HullError("file", "STL data must be bytes")
    if len(data) == 0:
        raise HullError("file", "empty file")
    try:
        mesh = trimesh.load_mesh(io.BytesIO(bytes(data)), file_type="stl", process=False)
    except Exception as exc:  # trimesh raises many types on malformed files
        raise HullError("file", f"not a readable STL file: {exc}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise HullError("file", "not a readable STL file: no triangles found")
    check_triangles(len(mesh.faces))
    if not np.all(np.isfinite(mesh.vertices)):
        raise HullError("file", "STL contains NaN or infinite coordinates")
    return mesh


def _open_edges(mesh: trimesh.Trimesh) -> tuple[int, int]:
    """(edges used by one face, edges used by more than two faces)."""
    counts = np.unique(mesh.edges_sorted, axis=0, return_counts=True)[1]
    return int(np.sum(counts == 1)), int(np.sum(counts > 2))


def _mirror_half(mesh: trimesh.Trimesh, warnings: list[str]) -> trimesh.Trimesh:
    v = np.array(mesh.vertices, dtype=float)
    f = np.array(mesh.faces)
    size = float(np.ptp(v, axis=0).max())
    tol = 1e-6 * size
    if v[:, 1].max() <= tol and v[:, 1].min() < -tol:
        warnings.append("half hull given as the starboard half (y <= 0): mirrored to port")
        v[:, 1] *= -1.0
        f = f[:, ::-1]
    if v[:, 1].min() < -tol:
        raise HullError("file", f"half_hull: the mesh reaches y = {v[:, 1].min():g} m; a half hull "
                                "must be the port half (y >= 0) with the centre plane at y = 0")
    v[np.abs(v[:, 1]) <= tol, 1] = 0.0  # snap the seam so mirrored vertices merge exactly
    on_plane = np.all(v[f][:, :, 1] == 0.0, axis=1)  # faces closing the half in the centre plane
    f = f[~on_plane]
    vm = v * np.array([1.0, -1.0, 1.0])
    full = trimesh.Trimesh(np.vstack([v, vm]), np.vstack([f, f[:, ::-1] + len(v)]), process=False)
    return full


def _check_and_repair(mesh: trimesh.Trimesh, warnings: list[str]) -> trimesh.Trimesh:
    mesh.merge_vertices()
    mesh.update_faces(mesh.nondegenerate_faces())
    mesh.update_faces(mesh.unique_faces())
    mesh.remove_unreferenced_vertices()
    if not mesh.is_watertight:
        before = _open_edges(mesh)[0]
        trimesh.repair.fill_holes(mesh)
        after, nonmanifold = _open_edges(mesh)
        if mesh.is_watertight:
            warnings.append(f"repaired: filled small holes ({before} open edges before)")
        else:
            extra = f", {nonmanifold} edges shared by more than two faces" if nonmanifold else ""
            raise HullError("file", f"STL is not watertight: {after} open edges after repair"
                                    f"{extra}; export a closed hull (with deck and transom)")
    if not mesh.is_winding_consistent:
        trimesh.repair.fix_winding(mesh)
        if not mesh.is_winding_consistent:
            raise HullError("file", "STL faces are not consistently wound even after repair "
                                    "(non-orientable or self-overlapping surface)")
        warnings.append("repaired: inconsistent face winding fixed")
    if mesh.volume < 0:
        mesh.invert()
        warnings.append("repaired: faces pointed inward; normals inverted")
    if not mesh.volume > 0:
        raise HullError("file", "STL encloses no volume")
    return mesh


def _loop_area(p: np.ndarray) -> float:
    y, z = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(y, np.roll(z, -1)) - np.dot(z, np.roll(y, -1)))


def _clip_port(p: np.ndarray) -> np.ndarray:
    """Sutherland-Hodgman clip of a closed (y, z) polygon to the half-plane y >= 0."""
    out: list[np.ndarray] = []
    n = len(p)
    for k in range(n):
        a, b = p[k], p[(k + 1) % n]
        ina, inb = a[0] >= 0.0, b[0] >= 0.0
        if ina:
            out.append(a)
        if ina != inb:
            t = a[0] / (a[0] - b[0])
            c = a + t * (b - a)
            c[0] = 0.0
            out.append(c)
    return np.array(out) if out else np.empty((0, 2))


def _port_outline(loop: np.ndarray, tol: float) -> np.ndarray | None:
    """Port outline keel -> deck from a closed full-section loop, or None if it has no centre edge."""
    q = _clip_port(loop)
    if len(q) < 3:
        return None
    q[np.abs(q[:, 0]) <= tol, 0] = 0.0
    n = len(q)
    on_axis = (q[:, 0] == 0.0) & (np.roll(q[:, 0], -1) == 0.0)  # edge k -> k+1 on y = 0
    if not on_axis.any():
        return None
    lengths = np.where(on_axis, np.abs(np.roll(q[:, 1], -1) - q[:, 1]), -1.0)
    k = int(np.argmax(lengths))
    chain = np.roll(q, -(k + 1), axis=0)  # starts at the end of the longest centre-plane edge
    if chain[0, 1] > chain[-1, 1]:
        chain = chain[::-1]
    keep = np.ones(n, dtype=bool)
    keep[1:] = np.any(np.abs(np.diff(chain, axis=0)) > tol, axis=1)
    chain = chain[keep]
    # Drop interior points of straight runs (trimesh leaves triangle-edge crossings on them).
    if len(chain) > 2:
        d1 = chain[1:-1] - chain[:-2]
        d2 = chain[2:] - chain[1:-1]
        cross = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
        dot = np.sum(d1 * d2, axis=1)
        straight = (np.abs(cross) <= 1e-9 * np.linalg.norm(d1, axis=1) * np.linalg.norm(d2, axis=1)) & (dot > 0)
        chain = np.vstack([chain[:1], chain[1:-1][~straight], chain[-1:]])
    return chain


def _envelope(loop: np.ndarray, levels: np.ndarray) -> np.ndarray:
    """Outer port envelope y_max(z) of a closed loop clipped to y >= 0, at heights ``levels``."""
    q = _clip_port(loop)
    a, b = q, np.roll(q, -1, axis=0)
    pts = []
    for zl in levels:
        ys = [0.0]
        lo, hi = np.minimum(a[:, 1], b[:, 1]), np.maximum(a[:, 1], b[:, 1])
        hit = (lo <= zl) & (zl <= hi)
        for pa, pb in zip(a[hit], b[hit]):
            if pb[1] == pa[1]:
                ys.extend([pa[0], pb[0]])
            else:
                t = (zl - pa[1]) / (pb[1] - pa[1])
                ys.append(pa[0] + t * (pb[0] - pa[0]))
        pts.append((max(ys), zl))
    env = np.array(pts)
    return np.vstack([[0.0, levels[0]], env, [0.0, levels[-1]]])


def _resample(chain: np.ndarray, m: int) -> np.ndarray:
    """At most ~m points by arc length, always keeping corners sharper than 20 deg."""
    if len(chain) <= m:
        return chain
    seg = np.linalg.norm(np.diff(chain, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    d = np.diff(chain, axis=0)
    ang = np.abs(np.arctan2(d[1:, 0] * d[:-1, 1] - d[1:, 1] * d[:-1, 0], np.sum(d[1:] * d[:-1], axis=1)))
    corners = s[1:-1][ang > np.radians(20.0)]
    targets = np.union1d(np.linspace(0.0, s[-1], m), corners)
    targets = targets[np.concatenate([[True], np.diff(targets) > 1e-9 * s[-1]])]
    return np.column_stack([np.interp(targets, s, chain[:, 0]), np.interp(targets, s, chain[:, 1])])


def read_stl(data: bytes, name: str, units: str = "m", half_hull: bool = False,
             n_stations: int = 41, points_per_section: int = 30) -> Hull:
    """Read an ASCII or binary STL hull and slice it into ``n_stations`` half-sections.

    Parameters
    ----------
    data : the file's bytes.
    units : ``"m"``, ``"cm"`` or ``"mm"`` (the unit of the file's coordinates).
    half_hull : the file holds only the port half (y >= 0); it is mirrored.
    n_stations : number of transverse slices (>= 3).
    points_per_section : target points per half-section (>= 4); corners are always kept.
    """
    if units not in STL_UNITS:
        raise HullError("units", f"unknown unit {units!r}; expected one of {', '.join(STL_UNITS)}")
    if not (isinstance(n_stations, int) and 3 <= n_stations <= 1000):
        raise HullError("n_stations", f"must be an integer from 3 to 1000, got {n_stations!r}")
    if not (isinstance(points_per_section, int) and 4 <= points_per_section <= 1000):
        raise HullError("points_per_section", f"must be an integer from 4 to 1000, got {points_per_section!r}")
    warnings: list[str] = []
    mesh = _load(data)
    mesh.apply_scale(STL_UNITS[units])
    if half_hull:
        mesh = _mirror_half(mesh, warnings)
    mesh = _check_and_repair(mesh, warnings)

    lo, hi = mesh.bounds
    breadth = hi[1] - lo[1]
    if not half_hull and abs(hi[1] + lo[1]) > 0.01 * breadth:
        raise HullError("file", f"mesh is not symmetric about y = 0 (y from {lo[1]:g} to {hi[1]:g} m); "
                                "hullab needs x forward, y to port, z up with the centre plane at "
                                "y = 0 (rotate a Y-up export), or set half_hull for a port half")
    z_shift = 0.0 - float(lo[2]) + 0.0  # "+ 0.0" avoids a printed -0.0
    mesh.apply_translation([0.0, 0.0, z_shift])
    length = float(hi[0] - lo[0])
    size = float(np.ptp(mesh.vertices, axis=0).max())
    tol = 1e-9 * size
    xs = np.linspace(lo[0] + END_INSET * length, hi[0] - END_INSET * length, n_stations)

    sections: list[Section] = []
    for i, x in enumerate(xs):
        where = f"station {i} (x = {x:g} m)"
        path = mesh.section(plane_origin=[x, 0.0, 0.0], plane_normal=[1.0, 0.0, 0.0])
        if path is None:
            warnings.append(f"{where}: empty slice, station skipped")
            continue
        loops = [np.asarray(d)[:, 1:] for d in path.discrete if len(d) >= 4]
        loops = [lp[:-1] if np.allclose(lp[0], lp[-1]) else lp for lp in loops]
        if not loops:
            warnings.append(f"{where}: degenerate slice, station skipped")
            continue
        areas = [abs(_loop_area(lp)) for lp in loops]
        loop = loops[int(np.argmax(areas))]
        if len(loops) > 1:
            warnings.append(f"{where}: slice has {len(loops)} loops (multihull, appendage or internal "
                            "surface?); kept the largest")
        chain = _port_outline(loop, tol)
        if chain is None:
            raise HullError(where, "the slice does not cross the centre plane y = 0 "
                                   "(multihull or off-centre mesh?): cannot form a half-section")
        if np.any(np.diff(chain[:, 1]) < -1e-6 * size):
            levels = np.linspace(chain[:, 1].min(), chain[:, 1].max(), points_per_section)
            chain = _envelope(loop, levels)
            keep = np.concatenate([[True], np.any(np.abs(np.diff(chain, axis=0)) > tol, axis=1)])
            chain = chain[keep]
            warnings.append(f"{where}: outline overhangs (z goes down keel -> deck); replaced by its "
                            "outer envelope y_max(z)")
        else:
            chain[:, 1] = np.maximum.accumulate(chain[:, 1])  # remove round-off dips below tol
        chain = _resample(chain, points_per_section)
        sections.append(Section(float(x), chain[:, 0], chain[:, 1]))

    def locate(station: int | None, point: int | None, field: str | None) -> str:
        if station is None:
            return "file"
        return f"station {station} (x = {sections[station].x:g} m)" + (
            f", point {point}" if point is not None else "")

    validate_sections(sections, locate)
    metadata = {
        "source_format": "stl",
        "units": units,
        "half_hull": half_hull,
        "x_range_m": [float(lo[0]), float(hi[0])],
        "z_shift_m": z_shift,
        "mesh_volume_m3": float(mesh.volume),
        "n_faces": int(len(mesh.faces)),
        "draft_m": None,
        "warnings": warnings,
    }
    return Hull(name=name or "hull", sections=tuple(sections), metadata=metadata)
