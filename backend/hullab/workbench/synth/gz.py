"""Truth simulator for the GZ heel test, independent of the diagnosed model.

The diagnosed model (:mod:`..kinds.gz`) uses the app's station hydrostatics: each station
polygon clipped in its own plane (Green's theorem), integrated along x with linear-area
weights, balanced by Newton on exact water-line derivatives (``stability.gz.gz_curve``). This
simulator shares none of that path:

* **Geometry** (``conditions.truth_hull``): by default the stations as a *stepped hull*, each
  closed station polygon extruded into a prism over its share of the length (midpoint to
  midpoint) - the body whose exact integral is the trapezoidal rule over stations, i.e. the
  body the station model describes, so the pure-noise control really is "base physics +
  noise". ``"smooth"`` lofts the stations instead into a smooth triangle mesh (monotone cubic
  through corresponding points; stations with different point counts resampled by arc length
  with their own vertices kept): the smooth hull through the stations, which the station model
  only approximates (0.1-1 % of GZmax on the demo hulls, most on small-GM hulls).
* **Hydrostatics**: the mesh is rotated as a rigid body into earth axes, every triangle is
  clipped by the free surface ``z = eta(x)`` (own vectorised clipper, linear in the signed
  distance), and volume and moments come from the divergence theorem with fields that vanish
  on the free surface, e.g. V = sum over wet triangles of int (z - eta(x)) n_z dS, so the
  cap needs no construction even on a wave (3-point edge-midpoint rule per triangle).
* **Balance**: scipy's ``root`` (hybrid Powell) on (volume, longitudinal lever) in the
  earth frame for free trim, ``brentq`` on the heave for fixed trim; continuation in heel.
* **Effects**, each formulated on its own: ``gz.kg_shift`` moves G in the body before the
  balance (the trim re-balances; nothing is subtracted); ``gz.running_attitude`` holds the
  mesh at the running trim with the body point (LCG, 0, static draft + sinkage) on the
  surface upright, the running volume kept at every heel and the righting moment of that
  buoyancy divided by the full weight (lift vertical through G, as seed 000 sec. 5 tests);
  ``gz.free_trim`` balances trim at every heel (without it a ``trim: "fixed"`` test holds the
  upright trim); ``gz.wave_profile`` clips the mesh by the wave surface in *earth* x, resolved
  along every slab (the model samples the wave at the stations' body x).

Conditions: ``loading`` (``draft_m`` or ``displacement_kg``, ``KG_m``, optional ``LCG_m``,
``TCG_m``, ``free_surface_m``, ``water``), ``trim`` ("free", default, or "fixed"),
``wave_length_m`` (default: the hull length, first to last station), ``heels_deg`` (the
measured heels, default 0, 5, ..., 60 deg), ``truth_hull`` ("stations", default, or
"smooth"). The wave crest of ``gz.wave_profile`` is at ``crest_x_over_L`` x the hull length
from the hull origin. With both running attitude and wave hidden the hull is held at the
running trim and volume on the wave.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq, root

from ..condition_docs import choice_doc
from ..kinds.roll_decay import loading_from
from ..model import Measurement
from ...physics.errors import InputError

DEFAULT_HEELS_DEG = tuple(float(h) for h in range(0, 61, 5))

#: The truth simulator's own conditions (beyond the study's), for the conditions validator.
CONDITION_DOCS = {
    "heels_deg": {"type": "any", "required": False,
                  "description": "GZ synth: the heels of the test [deg], at least three within -90..90; default 0, 5, "
                                 "..., 60"},
    "truth_hull": choice_doc(("stations", "smooth"), "GZ synth: the body the truth floats: 'stations', the stations as a "
                                                     "stepped hull (what the station model integrates), or 'smooth', a smooth "
                                                     "loft through them (then the model's own discretisation shows, about "
                                                     "0.1-1 % of GZmax)", default="stations"),
}


# ------------------------------------------------------------------------------------ mesh
def _resample(y: np.ndarray, z: np.ndarray, n: int) -> np.ndarray:
    """``n`` points along the closed polygon (y, z) by arc length, the polygon's own vertices kept
    (each snapped onto the nearest free resampled point, so corners stay sharp)."""
    py, pz = np.append(y, y[0]), np.append(z, z[0])
    seg = np.hypot(np.diff(py), np.diff(pz))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        return np.column_stack([np.full(n, y[0]), np.full(n, z[0])])
    u = s[:-1] / s[-1]  # fraction of every own vertex
    grid = np.arange(n) / n
    taken = np.zeros(n, dtype=bool)
    for f in u:
        j = int(np.argmin(np.where(taken, np.inf, np.abs(grid - f))))
        grid[j], taken[j] = f, True
    grid = np.sort(grid)
    t = grid * s[-1]
    return np.column_stack([np.interp(t, s, py), np.interp(t, s, pz)])


def hull_mesh(hull, rings_per_interval: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Closed triangle mesh (vertices (n, 3), faces (m, 3)), outward normals, body axes.

    Corresponding points of the stations (their own vertices when every station has the same
    number, else arc-length resamplings that keep each station's vertices) are joined along x
    by monotone cubic (PCHIP) curves, sampled at ``rings_per_interval`` rings per station
    interval: the mesh approximates the smooth hull through the stations (the station model
    instead integrates linearly between them). End rings with area are closed by fans.
    """
    polys = [s.closed_polygon() for s in hull.sections]
    counts = {len(p[0]) for p in polys}
    if len(counts) == 1:
        rings2 = np.array([np.column_stack(p) for p in polys])
    else:
        n = max(100, 2 * max(counts))
        rings2 = np.array([_resample(y, z, n) for y, z in polys])
    xs = np.array([s.x for s in hull.sections])
    k = max(1, int(rings_per_interval))
    xf = np.concatenate([np.linspace(xs[i], xs[i + 1], k, endpoint=False) for i in range(len(xs) - 1)] + [xs[-1:]])
    yz = PchipInterpolator(xs, rings2, axis=0)(xf) if k > 1 else rings2
    m = yz.shape[1]
    verts = np.concatenate([np.column_stack([np.full(m, x), r]) for x, r in zip(xf, yz)])
    faces = []
    j = np.arange(m)
    j2 = (j + 1) % m
    for i in range(len(xf) - 1):
        a, b = i * m, (i + 1) * m
        faces.append(np.column_stack([a + j, b + j, b + j2]))
        faces.append(np.column_stack([a + j, b + j2, a + j2]))
    for ring, flip in ((0, True), (len(xf) - 1, False)):
        centre = len(verts)
        verts = np.vstack([verts, verts[ring * m:(ring + 1) * m].mean(axis=0)])
        f = np.column_stack([np.full(m, centre), ring * m + j2, ring * m + j])
        faces.append(f[:, ::-1] if flip else f)
    faces = np.concatenate(faces)
    area = np.linalg.norm(np.cross(verts[faces[:, 1]] - verts[faces[:, 0]], verts[faces[:, 2]] - verts[faces[:, 0]]),
                          axis=1)
    faces = faces[area > 1e-14 * float(np.ptp(verts, axis=0).max()) ** 2]  # degenerate ones add nothing
    if _closed_volume(verts, faces) < 0:
        faces = faces[:, ::-1]
    return verts, faces


def stepped_mesh(hull, slices: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """The stations as a stepped hull: each station's closed polygon extruded over its share of
    the length (from the midpoint to the previous station to the midpoint to the next; the end
    stations over half an interval), every slab a closed triangle prism (sides, and both ends
    fanned from the polygon's first vertex: signed fans hold for any simple polygon). The
    trapezoidal rule over stations is this hull's exact integral, so the station model and this
    mesh see the same body. ``slices`` > 1 cuts every slab into that many prisms along x (a
    curved free surface is then followed more closely)."""
    xs = np.array([s.x for s in hull.sections])
    mids = 0.5 * (xs[1:] + xs[:-1])
    lo, hi = np.concatenate([[xs[0]], mids]), np.concatenate([mids, [xs[-1]]])
    verts, faces, base = [], [], 0
    for sec, a, b in zip(hull.sections, lo, hi):
        y, z = sec.closed_polygon()
        keep = np.ones(len(y), dtype=bool)
        keep[1:] = (np.diff(y) != 0) | (np.diff(z) != 0)
        y, z = y[keep], z[keep]
        if len(y) < 3 or b <= a or abs(np.sum(y * np.roll(z, -1) - np.roll(y, -1) * z)) < 1e-12 * (np.ptp(z) or 1) ** 2:
            continue
        m = len(y)
        j = np.arange(m)
        j2 = (j + 1) % m
        for k in range(max(1, int(slices))):
            xa, xb = a + (b - a) * k / slices, a + (b - a) * (k + 1) / slices
            v = np.concatenate([np.column_stack([np.full(m, xa), y, z]), np.column_stack([np.full(m, xb), y, z])])
            f = [np.column_stack([j, m + j2, m + j]), np.column_stack([j, j2, m + j2]),
                 np.column_stack([np.zeros(m - 2, int), j[2:], j[1:-1]]),
                 np.column_stack([np.full(m - 2, m), m + j[1:-1], m + j[2:]])]
            f = np.concatenate(f)
            if _closed_volume(v, f) < 0:
                f = f[:, ::-1]
            verts.append(v)
            faces.append(f + base)
            base += 2 * m
    return np.concatenate(verts), np.concatenate(faces)


def _closed_volume(v: np.ndarray, f: np.ndarray) -> float:
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def rotation(heel_rad: float, trim_rad: float) -> np.ndarray:
    """Body -> earth: heel about the body x axis (starboard down +), then trim about the earth
    y axis (bow up +)."""
    cp, sp, ct, st = math.cos(heel_rad), math.sin(heel_rad), math.cos(trim_rad), math.sin(trim_rad)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cp, -sp], [0.0, sp, cp]])
    ry = np.array([[ct, 0.0, -st], [0.0, 1.0, 0.0], [st, 0.0, ct]])  # R_y(-trim)
    return ry @ rx


def _face_terms(t: np.ndarray, eta, c: float = 0.0) -> np.ndarray:
    """Per-triangle divergence-theorem terms of triangles ``t`` (3 corners, 3 coordinates, k;
    earth axes): rows (A, A h, A x h, A x, A y h, A y, A (z^2 - eta^2)/2, A z) averaged over the
    3 edge midpoints (exact for quadratics), with h = z - eta(x), z measured up from the level
    ``c`` and A the signed area projected on the horizontal (n_z dS)."""
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    area = 0.5 * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))
    k = np.zeros((8, area.size))
    for (ux, uy, uz), (vx, vy, vz) in (((ax, ay, az), (bx, by, bz)), ((bx, by, bz), (cx, cy, cz)),
                                       ((cx, cy, cz), (ax, ay, az))):
        mx, my, mz = 0.5 * (ux + vx), 0.5 * (uy + vy), 0.5 * (uz + vz) - c
        e = eta(mx)
        h = mz - e
        k[1] += h
        k[2] += mx * h
        k[3] += mx
        k[4] += my * h
        k[5] += my
        k[6] += 0.5 * (mz * mz - e * e)
        k[7] += mz
    k[1:] *= area / 3.0
    k[0] = area
    return k


class _Wet:
    """Volume and first moments (earth axes) of the mesh below the free surface ``z = eta(x)``,
    the mesh in a given orientation (:meth:`pose`) and lowered by ``c`` (earth z = rotated z - c).

    Divergence theorem with fields vanishing on the free surface: V = int (z - eta) n_z dS,
    (Mx, My) = int (x, y) (z - eta) n_z dS, Mz = int (z^2 - eta^2)/2 n_z dS over the wet hull.
    Triangles wholly below the surface contribute per-pose terms that are polynomials in c;
    those the surface cuts are clipped linearly in the signed distance z - eta(x) of their
    vertices at every c.
    """

    def __init__(self, verts: np.ndarray, faces: np.ndarray, eta):
        self.body = np.stack([verts[faces[:, k]].T for k in range(3)])  # (3 corners, 3 coords, m)
        self.eta = eta
        self.rot = None

    def pose(self, rot: np.ndarray) -> None:
        if self.rot is not None and np.array_equal(rot, self.rot):
            return
        self.rot = rot
        b = self.body
        t = np.empty_like(b)
        for i in range(3):
            t[:, i] = rot[i, 0] * b[:, 0] + rot[i, 1] * b[:, 1] + rot[i, 2] * b[:, 2]
        self.t = t
        self.e = np.stack([self.eta(t[k, 0]) for k in range(3)])
        dz = t[:, 2] - self.e
        self.zmin, self.zmax = float(dz.min()), float(dz.max())
        self.k = _face_terms(t, self.eta)

    def __call__(self, c: float) -> tuple[float, np.ndarray]:
        d = self.t[:, 2] - c - self.e  # (3, m)
        w = d < 0.0
        nw = w.sum(axis=0)
        s = self.k @ (nw == 3).astype(float)
        terms = [s[1] - c * s[0], s[2] - c * s[3], s[4] - c * s[5], s[6] - c * s[7] + 0.5 * c * c * s[0]]
        out = np.array(terms)
        cut = np.flatnonzero((nw == 1) | (nw == 2))
        if cut.size:
            t, dd, ww, n1 = self.t[:, :, cut], d[:, cut], w[:, cut], nw[cut] == 1
            odd = np.where(n1, np.argmax(ww, axis=0), np.argmin(ww, axis=0))  # the lone wet / dry corner
            r = np.arange(cut.size)
            i, j, k = odd, (odd + 1) % 3, (odd + 2) % 3
            pi, pj, pk = t[i, :, r].T, t[j, :, r].T, t[k, :, r].T  # (3 coords, n)
            di, dj, dk = dd[i, r], dd[j, r], dd[k, r]
            pij = pi + di / (di - dj) * (pj - pi)
            pik = pi + di / (di - dk) * (pk - pi)
            one = n1
            two = ~n1
            tris = [np.stack([pi[:, one], pij[:, one], pik[:, one]]),  # i wet alone
                    np.stack([pij[:, two], pj[:, two], pk[:, two]]),  # i dry alone: the wet quad
                    np.stack([pij[:, two], pk[:, two], pik[:, two]])]  # pij, pj, pk, pik
            kk = _face_terms(np.concatenate(tris, axis=2), self.eta, c).sum(axis=1)
            out += [kk[1], kk[2], kk[4], kk[6]]
        return float(out[0]), out[1:]


# --------------------------------------------------------------------------------- balance
class _Floater:
    """The mesh floating on a surface: volume for a heave, heave for a volume, free-trim balance."""

    def __init__(self, verts, faces, eta, length):
        self.wet = _Wet(verts, faces, eta)
        self.length = length
        self.zspan = float(np.ptp(verts[:, 2]) + np.ptp(verts[:, 1]) + 1.0)

    def at(self, heel, trim, c):
        self.wet.pose(rotation(heel, trim))
        return self.wet(c)

    def heave_for_volume(self, heel, trim, volume, c0):
        """c with the given immersed volume at a fixed heel and trim (brentq, bracket grown from c0)."""
        self.wet.pose(rotation(heel, trim))
        lo_lim, hi_lim = self.wet.zmin - 1e-9, self.wet.zmax + 1e-9

        def f(cc):
            return self.wet(cc)[0] - volume

        if f(hi_lim) < 0:
            raise ArithmeticError("the hull cannot immerse this volume")
        step = 0.01 * (hi_lim - lo_lim)
        lo, hi = max(lo_lim, c0 - step), min(hi_lim, c0 + step)
        while f(lo) > 0 and lo > lo_lim:
            lo, step = max(lo_lim, lo - 2 * step), 2 * step
        while f(hi) < 0 and hi < hi_lim:
            hi, step = min(hi_lim, hi + 2 * step), 2 * step
        return brentq(f, lo, hi, xtol=1e-13 * self.zspan, rtol=1e-15, maxiter=200)

    def free(self, heel, volume, g, trim0, c0):
        """(c, trim) with the volume immersed and B on G's vertical (``g``: body axes) in the
        longitudinal plane: hybrid Powell from (c0, trim0), else trim bisection over +-30 deg."""
        def resid(u):
            c, trim = u[0], u[1]
            v, m = self.at(heel, trim, c)
            gx = (self.wet.rot @ g)[0]
            bx = m[0] / v if v > 0 else 0.0
            return [v / volume - 1.0, (bx - gx) / self.length]

        sol = root(resid, [c0, trim0], method="hybr", options={"xtol": 1e-13})
        if np.max(np.abs(resid(sol.x))) < 1e-10:
            return float(sol.x[0]), float(sol.x[1])
        # fall back: nested bisection, trim outside, heave inside
        def lever(trim):
            c = self.heave_for_volume(heel, trim, volume, c0)
            v, m = self.wet(c)
            return m[0] / v - (self.wet.rot @ g)[0]

        lim = math.radians(30.0)
        grid = np.linspace(-lim, lim, 61)
        vals = []
        for t in grid:
            try:
                vals.append(lever(t))
            except ArithmeticError:
                vals.append(np.nan)
        vals = np.array(vals)
        cands = [i for i in range(60) if np.isfinite(vals[i]) and np.isfinite(vals[i + 1])
                 and vals[i] * vals[i + 1] <= 0]
        if not cands:
            raise ArithmeticError("no free-trim balance")
        i = min(cands, key=lambda i: abs(grid[i] - trim0))
        trim = brentq(lever, grid[i], grid[i + 1], xtol=1e-12)
        return self.heave_for_volume(heel, trim, volume, c0), float(trim)


def _eta_for(wave):
    if wave is None:
        return lambda x: np.zeros_like(x)
    length, height, crest = wave
    k = 2 * math.pi / length
    return lambda x: 0.5 * height * np.cos(k * (x - crest))


def truth(hull, conditions: dict, hidden: dict) -> Measurement:
    loading = loading_from(conditions)
    trim_mode = conditions.get("trim", "free")
    if trim_mode not in ("free", "fixed"):
        raise InputError("conditions.trim", "must be 'free' or 'fixed'")
    heels = np.asarray(conditions.get("heels_deg", DEFAULT_HEELS_DEG), dtype=float)
    if heels.ndim != 1 or heels.size < 3 or not np.all(np.isfinite(heels)) or np.any(np.abs(heels) > 90):
        raise InputError("conditions.heels_deg", "give at least three finite heels within -90..90 deg")
    heels = np.unique(heels)
    length = float(hull.length)
    wave_len = float(conditions.get("wave_length_m") or length)
    free = trim_mode == "free" or "gz.free_trim" in hidden
    dkg = hidden.get("gz.kg_shift", {}).get("dkg_m", 0.0)
    wave = None
    if "gz.wave_profile" in hidden:
        w = hidden["gz.wave_profile"]
        if w["wave_height_m"] / wave_len > 1 / 7:
            raise InputError("hidden.gz.wave_profile.wave_height_m", "steeper than the breaking limit 1/7")
        wave = (wave_len, w["wave_height_m"], w["crest_x_over_L"] * length)
    intervals = len(hull.sections) - 1
    geometry = conditions.get("truth_hull", "stations")
    if geometry == "stations":  # finer slabs on a wave: 80 per wave length
        verts, faces = stepped_mesh(hull, 1 if wave is None else math.ceil(80 * length / wave_len / intervals))
    elif geometry == "smooth":
        rings = max(math.ceil(160 / intervals), 1 if wave is None else math.ceil(80 * length / wave_len / intervals))
        verts, faces = hull_mesh(hull, rings)
    else:
        raise InputError("conditions.truth_hull", "must be 'stations' or 'smooth'")

    # static upright condition in calm water, from the loading alone
    calm = _Floater(verts, faces, _eta_for(None), length)
    if loading.draft_m is not None:
        c_even = float(loading.draft_m)
        volume, mom = calm.at(0.0, 0.0, c_even)
    else:
        volume = loading.displacement_kg / loading.rho
        c_even = calm.heave_for_volume(0.0, 0.0, volume, 0.5 * hull.depth)
        volume, mom = calm.wet(c_even)
    lcg = mom[0] / volume if loading.LCG_m is None else float(loading.LCG_m)
    g = np.array([lcg, float(loading.TCG_m), loading.KG_fluid_m + dkg])
    c0, trim0 = (c_even, 0.0) if loading.LCG_m is None and dkg == 0 else calm.free(0.0, volume, g, 0.0, c_even)

    floater = _Floater(verts, faces, _eta_for(wave), length)
    scale = 1.0
    if "gz.running_attitude" in hidden:
        a = hidden["gz.running_attitude"]
        trim_r = math.radians(a["trim_deg"])
        static_draft = (c0 - lcg * math.sin(trim0)) / math.cos(trim0)  # at x = LCG, body z
        point = np.array([lcg, 0.0, static_draft + a["sinkage_m"]])
        c_r = float((rotation(0.0, trim_r) @ point)[2])
        v_run, _ = calm.at(0.0, trim_r, c_r)
        if v_run <= 0:
            raise InputError("hidden.gz.running_attitude", "the hull leaves the water")
        scale, target, free, trim_start, c_start = v_run / volume, v_run, False, trim_r, c_r
    else:
        target, trim_start, c_start = volume, trim0, c0
    if wave is not None:  # upright on the wave first
        if free:
            c_start, trim_start = floater.free(0.0, target, g, trim_start, c_start)
        else:
            c_start = floater.heave_for_volume(0.0, trim_start, target, c_start)

    gz = np.full(heels.size, np.nan)
    for seq in (np.flatnonzero(heels >= 0), np.flatnonzero(heels < 0)[::-1]):
        c, trim = c_start, trim_start
        for i in seq:
            phi = math.radians(heels[i])
            try:
                if free:
                    c, trim = floater.free(phi, target, g, trim, c)
                else:
                    c = floater.heave_for_volume(phi, trim, target, c)
            except (ArithmeticError, ValueError):
                continue
            v, m = floater.at(phi, trim, c)
            b = m / v
            gz[i] = scale * ((floater.wet.rot @ g)[1] - b[1])
    ok = np.isfinite(gz)
    if ok.sum() < 3:
        raise InputError("truth", "the hull finds no balance at most of the heels")
    return Measurement("gz", "heel_deg", "gz_m", heels[ok], gz[ok])
