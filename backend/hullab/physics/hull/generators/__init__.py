"""Parametric hull generators: box, Wigley, Wigley I (Journee), hard-chine V, round bilge.

Every generator returns a validated :class:`Hull` with origin on the baseline at the aft end
(x = 0 at the aft perpendicular, x = L at the forward one), stations equally spaced from 0 to
L, and ``metadata``::

    {"generator": kind, "parameters": {...}, "draft_m": design draft,
     "particulars": {L_m, B_m, T_m, D_m, volume_m3, Cb, Cm, Cp, Cwp, LCB_m, KB_m, BMt_m, KMt_m},
     "notes": [...]}

The particulars are integrated from the generated stations themselves (trapezoid over the
stations, exact polygon areas per station), so they are what hydrostatics will see.

:data:`GENERATORS` describes each generator's parameters (unit, default, bounds) for forms
and the API; :func:`generate` validates a parameter dict against it.
"""

from __future__ import annotations

from .common import particulars  # noqa: F401
from .mathematical import box, wigley, wigley1  # noqa: F401
from .registry import GENERATORS, GeneratorSpec, ParamSpec, generate  # noqa: F401
from .round_bilge import round_bilge  # noqa: F401
from .v_planing import v_planing  # noqa: F401
