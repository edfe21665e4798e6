"""GZ of a Wigley hull against an independent computation on a triangle mesh.

The reference lofts the same stations into a closed triangle mesh, heels it as a rigid body,
clips it with trimesh's ``slice_faces_plane`` and integrates signed tetrahedra whose apex lies
on the water plane (the open cap then contributes nothing). It shares no code with
``hullab.physics.section_integrals``; the two differ only by how the hull is interpolated
between stations (ruled loft against linear section areas), O(h^2) at 41 stations.
"""

import numpy as np
import pytest
from scipy.optimize import brentq
from trimesh.intersections import slice_faces_plane

from hullab.physics.loading import Loading
from hullab.physics.stability.gz import gz_curve

from .analytic_hulls import wigley_hull


def loft_mesh(hull):
    """Closed triangle mesh through the full (mirrored) station polygons, capped at both ends.

    Written with index arrays (no resampling, no loop over stations): every station polygon is
    used as given, so all of them must have the same number of points."""
    rings = np.stack([np.column_stack([np.full(len(y), s.x), y, z])
                      for s in hull.sections for y, z in [s.closed_polygon()]])
    n_rings, m, _ = rings.shape
    ring = np.arange(n_rings * m).reshape(n_rings, m)  # vertex index of point j of station k
    aft, fwd = ring[:-1], ring[1:]
    aft_next, fwd_next = np.roll(aft, -1, axis=1), np.roll(fwd, -1, axis=1)
    sides = np.concatenate([np.stack([fwd_next, fwd, aft], axis=-1).reshape(-1, 3),
                            np.stack([aft_next, fwd_next, aft], axis=-1).reshape(-1, 3)])
    first, last = ring[0], ring[-1]
    c_first, c_last = n_rings * m, n_rings * m + 1  # the two cap centres, appended below
    caps = np.concatenate([np.column_stack([np.full(m, c_first), np.roll(first, -1), first]),
                           np.column_stack([last, np.roll(last, -1), np.full(m, c_last)])])
    verts = np.vstack([rings.reshape(-1, 3), rings[0].mean(axis=0), rings[-1].mean(axis=0)])
    return verts, np.concatenate([sides, caps])  # outward normals: positive volumes


def immersed(verts, faces, level):
    """Volume and centroid of the mesh below z = level (apex of every tetrahedron on the plane)."""
    v, f = slice_faces_plane(verts, faces, np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, level]))[:2]
    if len(f) == 0:
        return 0.0, np.zeros(3)
    apex = np.array([0.0, 0.0, level])
    a, b, c = v[f[:, 0]] - apex, v[f[:, 1]] - apex, v[f[:, 2]] - apex
    vol = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0
    centroid = (vol[:, None] * (a + b + c) / 4.0).sum(axis=0) / vol.sum() + apex
    return float(vol.sum()), centroid


def mesh_gz(verts, faces, heel_deg, volume, g):
    """Fixed-trim GZ of the mesh: rotate by the heel about x, find the level that floats it."""
    p = np.radians(heel_deg)
    rot = np.array([[1, 0, 0], [0, np.cos(p), -np.sin(p)], [0, np.sin(p), np.cos(p)]])
    v = verts @ rot.T
    level = brentq(lambda h: immersed(v, faces, h)[0] - volume, v[:, 2].min() + 1e-9, v[:, 2].max())
    _, b = immersed(v, faces, level)
    return (rot @ g)[1] - b[1]


def test_wigley_gz_against_independent_mesh_integration():
    """Wigley L 100, B 10, T 6.25, D 9 m, KG 4 m at 15..85 deg: GZ within 0.5 % of GZmax of the
    mesh computation (tolerance covers the loft/linear-area interpolation difference). The hull
    is fore-aft symmetric, so free trim stays zero and the fixed-trim mesh reference applies."""
    hull = wigley_hull(n_stations=41, n_points=21)
    heels = np.array([0.0, 15.0, 30.0, 45.0, 60.0, 85.0])
    curve = gz_curve(hull, Loading(KG_m=4.0, draft_m=6.25), heels)
    verts, faces = loft_mesh(hull)
    volume, _ = immersed(verts, faces, 6.25)
    assert volume == pytest.approx(4 / 9 * 100 * 10 * 6.25, rel=5e-3)  # outward, closed mesh
    g = np.array([50.0, 0.0, 4.0])
    ref = np.array([mesh_gz(verts, faces, h, volume, g) for h in heels])
    assert np.max(np.abs(curve.trim_deg)) < 1e-6
    assert np.max(np.abs(curve.gz_m - ref)) < 5e-3 * np.max(ref)
