"""Sectional (2D) added mass and radiation damping of ship sections in heave, sway and roll.

Method: the immersed half-section is mapped conformally onto the unit circle (Lewis form, or a
multi-parameter close-fit with N odd coefficients, Lewis being N = 2), and the radiation
potential is expanded in the mapped plane as a wave source (heave) or wave dipole (sway, roll)
at the origin plus Tasai's wave-free multipoles (Ursell 1949; Tasai 1959; Journée & Adegeest
2003 "Theoretical manual of strip theory program SEAWAY for Windows", TU Delft rep. 1370,
ch. 4). The body boundary condition is satisfied in the least-squares sense on Gauss points
of the quarter circle; added mass and damping come from integrating the pressure over the
contour. The method has no irregular frequencies (unlike Frank's close-fit source method).

Conventions (see :mod:`hullab.physics.axes`): section axes y to port, z up, origin on the
waterline at the centreline; heel (roll) positive starboard down (right-handed about +x).
Time dependence ``Re{. exp(+i w t)}``; a motion ``x_j`` gives the hydrodynamic force
``F_k = -(a_kj x_j'' + b_kj x_j')``. Roll coefficients are about the waterline point O; about
a point at height ``z_r`` above the waterline::

    a44' = a44 + 2 z_r a24 + z_r**2 a22,   a24' = a24 + z_r a22   (same for b)

The mapping, with ``zeta = -i exp(i theta)`` on the unit circle (theta = 0 at the keel,
pi/2 at the waterline), is ``W = y + i z = M_s (zeta + sum_n a_(2n-1) zeta**-(2n-1))``, i.e.

    y = M_s [sin t + sum_n (-1)**(n-1) a_(2n-1) sin((2n-1) t)]
    z = M_s [-cos t + sum_n (-1)**(n-1) a_(2n-1) cos((2n-1) t)]

which for N = 2 is the Lewis form of the references (a1, a3). Units SI throughout.
"""

from __future__ import annotations

from .close_fit import fit_conformal_map, immersed_half_section  # noqa: F401
from .maps import ConformalMap, LewisForm, LewisFormError, lewis_form, lewis_map, lewis_sigma_bounds  # noqa: F401
from .multipoles import (  # noqa: F401
    HullSectionCoefficients,
    SectionCoefficients,
    hull_section_coefficients,
    mapped_section_coefficients,
    section_coefficients,
)

__all__ = [
    "LewisForm",
    "LewisFormError",
    "ConformalMap",
    "SectionCoefficients",
    "HullSectionCoefficients",
    "lewis_form",
    "lewis_sigma_bounds",
    "lewis_map",
    "fit_conformal_map",
    "immersed_half_section",
    "mapped_section_coefficients",
    "section_coefficients",
    "hull_section_coefficients",
]
