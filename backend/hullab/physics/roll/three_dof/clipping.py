"""Froude-Krylov and hydrostatic forces on the instantaneous wetted hull: each station's chord
clipped at its local wave level, integrated along the ship."""

from __future__ import annotations

import math

import numpy as np

from ...section_integrals import StationGeometry


class _Clipper:
    """Volume and first moments of the hull below n . p = c + zeta_i (section_integrals' Green's-
    theorem formulas, same results to rounding), touching only the edges the water line crosses.

    For a closed station polygon with vertex depths d (wet where d >= 0), the fully wet edges form
    arcs between crossings; with cumulative sums CQ of the per-edge integrands, an arc from edge
    i to edge j - 1 is CQ[j] - CQ[i]: an edge leaving the water (wet -> dry) at e closes an arc with
    +CQ[e], one entering at e opens the next with -CQ[e + 1], and a station whose first vertex is
    wet closes its last arc with +CQ[end]. Crossing edges add their wet part [t0, t1]. All the
    integrands are linear in the water-line offset, so the sums go straight into V and V B.
    """

    def __init__(self, geom: StationGeometry):
        s, e = geom.ya.shape
        self.S, self.E1 = s, e + 1
        self.x = np.asarray(geom.x, dtype=float)
        self.vy = np.ascontiguousarray(geom.y.ravel())
        self.vz = np.ascontiguousarray(geom.z.ravel())
        ysum = geom.y[:, :-1] + geom.y[:, 1:]
        zsum = geom.z[:, :-1] + geom.z[:, 1:]
        q = np.stack([geom.ab, ysum * geom.ab, zsum * geom.ab, geom.dz, ysum * geom.dz, zsum * geom.dz,
                      geom.dy, ysum * geom.dy, zsum * geom.dy], axis=-1)
        cq = np.zeros((s, e + 1, 9))
        cq[:, 1:] = np.cumsum(q, axis=1)
        self.cq = cq.reshape(s * (e + 1), 9)
        self.last = np.arange(s) * (e + 1) + e
        nv = s * (e + 1)
        # edge data indexed by the flat index of the edge's first vertex
        ed = np.zeros((s, e + 1, 9))
        ed[:, :e, 0], ed[:, :e, 1], ed[:, :e, 2] = geom.ab, geom.dz, geom.dy
        ed[:, :e, 3], ed[:, :e, 4], ed[:, :e, 5] = 1.0, 2.0 * geom.ya, 2.0 * geom.za
        ed[:, :e, 7], ed[:, :e, 8] = geom.dy, geom.dz
        self.ed = ed.reshape(nv, 9)
        self.w = np.asarray(geom.weights, dtype=float)
        self.wx = np.asarray(geom.weights_x, dtype=float)
        valid = np.ones(nv - 1, dtype=bool)
        valid[e::e + 1] = False  # last vertex of a station -> first of the next: no edge
        self.valid = valid
        self.station = np.repeat(np.arange(s), e + 1)
        self.stations = np.arange(s)

    def moments(self, n, c: float, zeta) -> tuple[float, float, float, float]:
        """(V, V x_B, V y_B, V z_B) [m^3, m^4] below n . p = c + zeta_i (zeta: array or 0)."""
        ny, nz = n[1], n[2]
        inv = 1.0 / math.sqrt(ny * ny + nz * nz)
        nuy, nuz = ny * inv, nz * inv
        off = zeta * inv + (c * inv - (n[0] * inv) * self.x)  # water-line offset in each station plane
        depth = self.vy * nuy + self.vz * nuz
        wet = (depth.reshape(self.S, self.E1) <= off[:, None]).ravel()
        fv = ((wet[:-1] != wet[1:]) & self.valid).nonzero()[0]  # crossing edges (first vertex)
        si = self.station[fv]
        offr = off[si]
        d0 = depth[fv]
        da = offr - d0
        tc = da / (depth[fv + 1] - d0)  # crossing parameter along the edge
        qn = (da < 0.0).astype(float)  # 1 where the edge enters the water (dry -> wet)
        sgn = 1.0 - 2.0 * qn
        ed = self.ed[fv]
        # wet part of each crossing edge: twice the area of triangle (o, s, e) and its moments
        cross = (ed[:, 0] - offr * (nuy * ed[:, 1] - nuz * ed[:, 2])) * (qn + sgn * tc)
        part = (ed[:, 3:6] + (tc + qn)[:, None] * ed[:, 6:9]) * cross[:, None]
        rows = np.concatenate((fv + qn.astype(np.intp), self.last))
        sg = np.concatenate((sgn, wet[::self.E1]))
        o = np.concatenate((offr, off))
        g = self.cq[rows]
        xyz = (g[:, 0:3] - (o * nuy)[:, None] * g[:, 3:6] + (o * nuz)[:, None] * g[:, 6:9]) * sg[:, None]
        xyz[:si.size] += part
        ss = np.concatenate((si, self.stations))
        ws = self.w[ss]
        m = (ws @ xyz).tolist()
        x0 = xyz[:, 0]
        vx = self.wx[ss] @ x0
        ox = (ws * o) @ x0
        return 0.5 * m[0], 0.5 * vx, (m[1] + nuy * ox) / 6.0, (m[2] + nuz * ox) / 6.0
