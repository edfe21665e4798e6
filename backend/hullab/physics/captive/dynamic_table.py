"""The captive forces as the time-domain models need them: F_z and M_y at the ship's scale on a
regular (Fn, trim, sinkage) grid, read by trilinear interpolation in plain Python (a radial basis
function costs ~100 us a call; a 6-DOF run calls it four times a step for 10^4 steps).

The grid spans the measured cells (17 x 25 x 25 by default), the spline's values at its nodes
(:mod:`.interpolation`). Beyond its edges trim and sinkage are held at the edge (the record
says when a run went there) and below the lowest Froude number the forces fall as Fn^2.
Seed 000 (section 3.1) takes the forces so, as steady, under the low-encounter-frequency
assumption: the database was measured in calm water at steady positions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .interpolation import CaptiveForces
from .scaling import FroudeScaling


@dataclass
class DynamicForces:
    """F_z [N] (up +) and M_y [N m] (bow up +, about G) at a speed, absolute trim and sinkage of G."""

    froude: np.ndarray
    trim_deg: np.ndarray
    sinkage_m: np.ndarray  # ship scale
    fz: np.ndarray  # (n_fn, n_trim, n_sink), ship scale
    my: np.ndarray
    length_m: float
    left_range: list[str] = field(default_factory=list)

    def __post_init__(self):
        # An axis with one value (a database at one trim, say) is doubled, so that every cell has
        # a far corner and the interpolation needs no special case; its weight is always 0.
        fz, my = np.asarray(self.fz, dtype=float), np.asarray(self.my, dtype=float)
        self._single = [a.size == 1 for a in (self.froude, self.trim_deg, self.sinkage_m)]
        for dim, single in enumerate(self._single):
            if single:
                fz, my = np.repeat(fz, 2, axis=dim), np.repeat(my, 2, axis=dim)
        self._fz, self._my = fz.tolist(), my.tolist()
        self._axes = [a.tolist() for a in (self.froude, self.trim_deg, self.sinkage_m)]
        self._root_gl = math.sqrt(9.80665 * self.length_m)
        self._outside = False

    @property
    def went_outside(self) -> bool:
        """Did a call since :meth:`reset` fall beyond the grid (held at its edge)?"""
        return self._outside

    def reset(self) -> None:
        self._outside = False

    def _locate(self, axis: list[float], x: float) -> tuple[int, float]:
        n = len(axis)
        if n == 1:
            self._outside = self._outside or abs(x - axis[0]) > 1e-9 * max(1.0, abs(x))
            return 0, 0.0
        if x < axis[0] or x > axis[-1]:
            self._outside = True
            x = min(max(x, axis[0]), axis[-1])
        step = (axis[-1] - axis[0]) / (n - 1)
        i = min(int((x - axis[0]) / step), n - 2)
        return i, (x - axis[i]) / (axis[i + 1] - axis[i])

    def at(self, speed_mps: float, trim_rad: float, sinkage_m: float) -> tuple[float, float]:
        fn = speed_mps / self._root_gl
        fn_axis, trims, sinks = self._axes
        factor = 1.0
        if fn < fn_axis[0]:  # below the lowest speed measured: as the speed squared, not an edge
            factor, fn = (fn / fn_axis[0]) ** 2, fn_axis[0]
        i, a = self._locate(fn_axis, fn)
        j, b = self._locate(trims, math.degrees(trim_rad))
        k, c = self._locate(sinks, sinkage_m)
        out = []
        for table in (self._fz, self._my):
            corners = []
            for ii in (i, i + 1):  # along sinkage, then trim, at both Froude numbers
                lo, hi = (row[k] + c * (row[k + 1] - row[k]) for row in (table[ii][j], table[ii][j + 1]))
                corners.append(lo + b * (hi - lo))
            out.append(factor * (corners[0] + a * (corners[1] - corners[0])))
        return out[0], out[1]


def dynamic_forces(forces: CaptiveForces, scaling: FroudeScaling, shape: tuple[int, int, int] = (17, 25, 25)) -> DynamicForces:
    """The database's F_z and M_y Froude-scaled to the ship on a regular grid over its cells."""
    db = forces.db

    def axis(values, n):
        lo, hi = float(np.min(values)), float(np.max(values))
        return np.array([lo]) if hi <= lo else np.linspace(lo, hi, n)

    fn_ax, trim_ax, sink_model = axis(db.froude_number, shape[0]), axis(db.trim_deg, shape[1]), axis(db.sinkage_m, shape[2])
    F, T, S = np.meshgrid(fn_ax, trim_ax, sink_model, indexing="ij")
    at = forces.at(F, T, S)
    fz = scaling.force(np.nan_to_num(at["Fz_N"])) if forces.has("Fz_N") else np.zeros(F.shape)
    my = scaling.moment(np.nan_to_num(at["My_Nm"])) if forces.has("My_Nm") else np.zeros(F.shape)
    return DynamicForces(fn_ax, trim_ax, scaling.sinkage_to_ship(sink_model), np.asarray(fz), np.asarray(my),
                         scaling.length_m)
