"""Heave-roll-pitch (3-DOF) time-domain model with instantaneous Froude-Krylov forces (issue 5).

State: heave z of G (earth vertical, up +, from its calm equilibrium height), heel phi
(starboard down +) and pitch theta (bow up +, from the calm trim theta0), and their rates. Surge,
sway and yaw are held (the yaw moment is a constraint force doing no work).

Kinematics (:mod:`hullab.physics.axes`). n = up_vector(phi, theta0 + theta) is the earth up-vector
in body axes; these are the Z-Y-X Euler angles of the ship (roll phi about the body x axis last,
trim = minus the aircraft pitch). With G at earth height z_G (above the mean water level) the
still-water plane is n . p = c with c = n . g - z_G, and the incident wave raises it at station
i to n . p = c + zeta_i.

Forces (seed 001 §2.1, eqs. 8-14, generalised to the exact section shape):

* hydrostatic + Froude-Krylov: every station is clipped *exactly* by its plane (the Green's-
  theorem integrals of :mod:`hullab.physics.section_integrals`, re-implemented here in a form
  that touches only the edges the water line crosses - cumulative sums carry the fully wet arcs
  - so one evaluation costs about half of integrate()'s ~0.3 ms; tests hold it to integrate()
  within 1e-12). Buoyancy rho g V acts along n through B; the generalised forces are
  Q_z = rho g V - m g, Q_phi = M . e_x (= cos(theta) times the moment about the horizontal
  longitudinal axis of :func:`~hullab.physics.equilibrium.lever_moments`, i.e. -W GZ cos(theta)
  at the GZ balance) and Q_theta = -M . e_T (bow-up moment about the horizontal transverse axis),
  M = (B - G) x (rho g V n). These are -dU/dq of U = m g z_G - rho g int_V z dV, so calm-water
  motion conserves E = T + U exactly (:meth:`ThreeDofModel.mechanical_energy`).
* the effective elevation zeta_i = sum_j a_j exp(-k_j d_i) S_ij cos(psi_ij): per component the
  Smith factor exp(-k d) of seed eqs. 14 and 25 and the transverse factor
  S = sin(k_y b_i/2)/(k_y b_i/2) of eq. 14 (b_i the station's water-line breadth). The depth d_i is
  the station's *mean depth* A_i/b_i (immersed area over water-line breadth, calm upright): to
  first order in k it makes the vertical Froude-Krylov force of every section exact, since
  (1/b) int exp(k z) dy over the section's wetted contour = 1 - k A/b + O(k^2) (for a box
  section it is exact at every k: exp(-k T)). A centroid depth would halve the reduction of a
  box. ``smith="draft"`` uses the ship's draft for every station (seed eq. 14 literally),
  ``"none"`` the undisturbed elevation (the quasi-static GZ-in-waves convention).
* oblique seas: the clipping takes one plane per station, so the wave's variation *across* a
  section enters linearly: its even part by S_ij above, its odd part (the transverse slope) as
  the exact linear Froude-Krylov roll moment of the calm upright sections (the wetted contour
  integral of :mod:`hullab.physics.seakeeping.roll`, about G; seed eq. 12's sin(chi) term), zero
  in head and following seas, where the quasi-static FK is therefore exact.
* diffraction (``diffraction=True``): the relative-motion strip-theory force per station,
  a33 Dw/Dt + b33 w with w the Smith-reduced vertical wave velocity and a33, b33 at each
  component's |omega_e| (STF 1970 eq. 39's slender-body form, zero-speed sectional terms), in
  heave and pitch. It makes the long-wave heave RAO tend to 1.
* radiation, zero-speed strip theory (:class:`~hullab.physics.seakeeping.strip_theory.SectionTable`),
  x from G: A33 = int a33, A35 = A53 = int x a33, A55 = int x^2 a33 (pitch bow up +; likewise B).
  ``radiation="constant"``: A and B at one frequency each (default the heave and pitch natural
  frequencies, the coupling at their geometric mean; give ``omega_heave_pitch_radps`` = the
  encounter frequency of a regular wave for its steady response: at the natural frequencies the
  long-wave heave is under-predicted, 0.93 instead of 0.98 of the wave at lambda = 8 L on the
  seed 001 ship, as the diffraction sees A33(w) and the radiation A33(w3)). ``"cummins"``: A(inf)
  (Ogilvie's relation averaged over the table) and the memory integral of
  K(t) = (2/pi) int B cos(w t) dw,
  :mod:`hullab.physics.roll.radiation`. Roll: A44 constant at the roll natural frequency, with
  sway free (A44 - A42 A24/(m + A22), the frequency of :func:`roll_rao`) or sway fixed;
  its potential damping is left to the :class:`~hullab.physics.roll.damping.RollDamping`
  (Ikeda's B_W is in B1). ``roll_memory=True`` adds the roll kernel K44 (sway fixed) and A44(inf)
  instead: then pass a damping *without* the wave part (:func:`without_wave_damping`), or it is
  counted twice (a warning says so).
* roll damping B1 p + B2 p|p| + B3 p^3 about G.

Inertia: m, I44 = m kxx^2, I55 = m kyy^2 (kyy = 0.25 L with a warning when not given); the yaw
inertia is taken equal to I55, which makes the kinetic energy 1/2 (m z'^2 + I44 phi'^2 +
I55 theta'^2) in these Euler angles (the gyroscopic terms cancel exactly with yaw held), so the
equations are (M + A) q'' = Q_hyd + Q_wave - B q' - memory - damping, with M + A constant.

Integration: classical RK4 at fixed dt with the Froude-Krylov clipping at every stage, in plain
Python floats around it. The waves enter as one complex matrix (stations + 3 linear forces) x
components, applied to exp(-i w_e t) for the stage times of 1024 steps at a time, so a stage costs
the clipping and a row lookup; the memory integral one matrix-vector product per step.

Not modelled: speed terms of the radiation (U/w_e corrections of STF) and of the diffraction
(the zero-speed sectional terms at the encounter frequency are used), sway/yaw coupling, the
shift of a station's earth position by pitch (as in stability/gz.py), roll diffraction in
oblique seas, water on deck.
"""

from __future__ import annotations

from .build import simulate_3dof, three_dof_model  # noqa: F401
from .clipping import _Clipper  # noqa: F401
from .model import CAPSIZE_DEG, Progress, ThreeDofModel, without_wave_damping  # noqa: F401

__all__ = ["ThreeDofModel", "three_dof_model", "simulate_3dof", "without_wave_damping", "CAPSIZE_DEG"]
