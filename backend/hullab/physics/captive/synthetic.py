"""A synthetic captive database made by hullab's own physics, for the demo and the dashboard: NOT
a measurement. Seed 000's forces are published only as figures, so the TC-60 demo holds what
slender-body theory gives at the seed's test matrix (its Table 1, with 27 of the 125 cells left
out where the seed lost them to spray: bow-down trim with the model sunk).

Vertical force and trim moment: cross-flow momentum (Munk's slender-body theory, the basis of
Zarnick's planing model). A fluid slice the hull passes through sees the section's depth change
at the rate -U T'(x); its vertical momentum is m(x) (-U T'(x)), m the section's heave added
mass at infinite frequency (a Lewis form of the immersed section: m = rho pi/2 M_s^2
((1 + a1)^2 + 3 a3^2)). The force on the hull is the rate of change of that momentum,
dF/dx = U^2 d(m T')/dx, up to where the flow leaves the hull: the transom when it is wet, else
the largest section (where a real afterbody flow separates rather than give the momentum back).
So, with x_s that station, x_b the bow (where m is zero unless the bow is blunt) and G the
centre of gravity, p = m T',

    F_z = U^2 (p(x_b) - p(x_s)),
    M_y = U^2 [(x_b - x_G) p(x_b) - (x_s - x_G) p(x_s)] - U^2 int_{x_s}^{x_b} p dx      (bow up +),

the second term Munk's destabilising moment. ``F_x`` is the ITTC 1957 friction of the wetted
surface at that position plus the lift's induced drag F_z tan(theta); no wave resistance.
What this leaves out (the suction of the hull's own wave system near Fn 0.3-0.5, spray, heel)
the demo says in its notes.
"""

from __future__ import annotations

import math

import numpy as np

from ..constants import G, WATER_DENSITY
from ..equilibrium import float_upright, lcg_for_trim
from ..hull.types import Hull
from ..hydrostatics import hydrostatics
from ..loading import Loading
from ..resistance.friction import ittc1957
from ..seakeeping.sections.maps import lewis_form
from ..section_integrals import StationGeometry, integrate
from .database import CaptiveDatabase
from .pose import plane_about_g, rest_offset
from .scaling import VISCOSITY

#: Seed 000 Table 1: the test matrix.
TABLE1_FROUDE = (0.4, 0.5, 0.6, 0.7, 0.8)
TABLE1_TRIM_DEG = (2.0, 1.0, 0.0, -2.0, -4.0)
TABLE1_SINKAGE_M = (0.020, 0.010, 0.0, -0.010, -0.020)


def table1_cells() -> list[tuple[float, float, float]]:
    """The 98 cells of seed 000's matrix this demo keeps: all 125 but the bow-down trims with the
    model sunk, where spray spoiled the seed's runs (which 27 it lost is not published: these are
    assumed)."""
    cells = []
    for fn in TABLE1_FROUDE:
        for trim in TABLE1_TRIM_DEG:
            for sink in TABLE1_SINKAGE_M:
                lost = (trim <= -2.0 and sink >= 0.010) or (trim == -4.0 and sink == 0.0 and fn >= 0.5) \
                    or (trim == -2.0 and sink == 0.0 and fn >= 0.6)
                if not lost:
                    cells.append((fn, trim, sink))
    return cells


def section_added_mass(area, beam, draft, rho: float) -> np.ndarray:
    """Infinite-frequency heave added mass per length [kg/m] of Lewis forms; 0 where dry."""
    out = np.zeros(len(area))
    for i, (a, b, t) in enumerate(zip(area, beam, draft)):
        if a > 0 and b > 0 and t > 0:
            lf = lewis_form(float(b), float(t), float(a))
            out[i] = rho * math.pi / 2 * lf.scale_m**2 * ((1 + lf.a1) ** 2 + 3 * lf.a3**2)
    return out


def slender_body_database(hull: Hull, loading: Loading, cells, *, water: str = "fresh") -> CaptiveDatabase:
    """The forces at each (Fn, trim [deg], sinkage [m]) cell on ``hull`` as it is (scale 1),
    rotating about the loading's G, in ``water``."""
    geom = StationGeometry.from_hull(hull)
    cond = float_upright(hull, loading, geom)
    rho, nu = WATER_DENSITY[water], VISCOSITY[water]
    length = hydrostatics(hull, cond.draft_m, cond.trim_deg, rho=rho, geom=geom).lwl_m
    d0 = rest_offset(cond)
    x = geom.x
    rows = []
    for fn, trim_deg, sink in cells:
        theta = math.radians(trim_deg)
        vol = integrate(geom, *plane_about_g(cond.g, d0, sink, theta), details=True)
        st = vol.stations
        depth = np.maximum(st.keel_depth, 0.0)
        m = section_added_mass(st.area, st.chord, depth, rho)
        slope = np.gradient(depth, x)
        i_s, i_b = (0 if m[0] > 0 else int(np.argmax(m))), len(x) - 1
        u2 = (fn * math.sqrt(G * length)) ** 2
        p = m * slope  # the momentum per unit speed squared; nonzero at a blunt bow too
        lift = u2 * (p[i_b] - p[i_s])
        fore = slice(i_s, None)
        munk = np.trapezoid(p[fore], x[fore])
        moment = u2 * ((x[i_b] - cond.g[0]) * p[i_b] - (x[i_s] - cond.g[0]) * p[i_s]) - u2 * munk
        wetted = float(geom.weights @ st.girth)
        u = math.sqrt(u2)
        friction = 0.5 * rho * u2 * wetted * float(ittc1957(u * length / nu))
        rows.append((fn, trim_deg, sink, -(friction + lift * math.tan(theta)), lift, moment))
    a = np.array(rows, dtype=float)
    return CaptiveDatabase(*a.T, scale=1.0, water=water)


#: The demo's static trim [deg, bow up]: semi-displacement craft are commonly trimmed by the stern
#: at rest; an even-keel hull with no transom and a straight keel gets no force from slender-body
#: theory at all (F_z and M_y vanish with T'), so the demo sits at a trim where they do not.
DEMO_TRIM_DEG = 1.0


def demo_loading(hull: Hull) -> Loading:
    """The condition a demo database is made for: the hull's own draft and KG, or KM - 0.1 B
    (a stiff small-craft GM of a tenth of the beam) when its data give no KG, and G placed for
    :data:`DEMO_TRIM_DEG` of static trim by the stern (both assumed), in fresh water."""
    draft = float(hull.metadata["draft_m"])
    kg = hull.metadata.get("KG_m")
    if not isinstance(kg, (int, float)):
        level = hydrostatics(hull, draft)
        kg = level.kmt_m - 0.1 * level.bwl_m
    trimmed = hydrostatics(hull, draft, DEMO_TRIM_DEG, rho=WATER_DENSITY["fresh"])
    lcg = lcg_for_trim(trimmed.lcb_m, trimmed.kb_m, float(kg), DEMO_TRIM_DEG)
    return Loading(KG_m=float(kg), displacement_kg=trimmed.displacement_kg, LCG_m=lcg, water="fresh")
