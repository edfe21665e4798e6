"""Parametric roll: base model and effects for a roll record in head or following waves
``time_s, roll_deg`` (optionally ``wave_m``, the elevation at G's longitudinal position).

What is compared (``compares_envelope``). Parametric roll grows from small disturbances that
no record documents, so the phase of the roll cannot be reproduced: model and measurement are
compared by a phase-free **log-compressed roll envelope**, the upper envelope M + R on even
samples and the lower one M - R on odd ones (plotted, the two sides of the envelope):

    C(t) = E_ref asinh(E(t)/E_ref),   E(t) = M +- R(A(t), s_n),

* A(t): the roll amplitude, 2 |LP[phi e^(-i w0 t)]| (complex demodulation at the calm natural
  frequency w0, low-pass flat to 0.4 w0 and zero from 0.9 w0), the roll continued beyond both
  ends by a damped-sinusoid fit so that the envelope there does not depend on the phase at
  which the record starts or stops (within 1.5 % at every sample for any phase, for roll
  frequencies 0.8-1.25 w0 growing or decaying);
* M: the mean heel of the record, Hann-weighted (from every raw sample for the measurement). A
  static list moves both sides of the envelope one way, an amplitude change moves them apart,
  so the two are told apart (on the upper envelope alone any level offset, e.g. of the noise
  floor of a decayed record, would look like a list). M is one number that every compared sample
  carries, so the model's mismatch of it is scaled (g <= 1) to weigh as one measurement of its
  standard error, coloured noise included (:func:`_mean_weight`);
* R(A, s_n): the mean modulus of A plus complex Gaussian noise of power s_n^2 (Rice), i.e. the
  envelope the model's roll would show through the record's measurement noise. s_n(t) follows
  from the noise standard deviation (median periodogram above 4 w0) through the envelope
  operator (it varies near the record ends), and is profiled (scaled within 0.5-1.5) where the
  model's roll is at the noise level;
* E_ref = 0.1 x the largest measured envelope: C is in degrees below E_ref and logarithmic
  above, so that the growth and decay rates (slopes of ln E), which carry the linear damping
  and the GM variation, weigh as much as the saturated amplitude. On the plain envelope the
  large-amplitude part dominates and the linear damping cannot be told from the GM variation
  (|correlation| > 0.98: the diagnosis would reject the parametric excitation).

The record is thinned to about five samples per roll period (the envelope's noise is
correlated over about one period: this keeps the samples the BIC counts near independent), and
a tail in which the roll stays below three times the band noise is left out (it carries no
information, and the BIC would count it). The linear damping can be told from the GM variation
only where the record holds a decay without the wave (``wave_m`` near zero: after the wave
train has passed, or before it arrives): while the wave acts, growth and saturation depend on
(GM variation - damping) alone.

Base (iteration 0): linear calm-water restoring from the hull's hydrostatic GM with the dry
inertia I44 = m kxx^2 (as in the roll-decay kind; the added inertia is the effect
``roll.added_inertia``), so the base cannot grow, and linear damping fitted,

    phi'' + b1 phi' + w0^2 phi = 0,   w0^2 = W GM / I44,

with the state at the first sample (phi, phi') fitted too: phi within four noise standard
deviations of the first measured sample, phi' within the amplitude of the first roll period.
Effects (catalog ids):

* ``roll.parametric_excitation`` (gm_scale s): Mathieu-type restoring
  w0^2 [1 + s a(t) dGM(theta(t))/GM] phi, dGM(theta) = GM_wave(theta) - GM, GM_wave from the
  waterplane inertia of the hull balanced in sinkage and trim on the wave (the IMO
  MSC.1/Circ.1627 route of :mod:`hullab.physics.stability.sgisc_parametric_roll`) at 16 crest
  positions, a periodic cubic spline in the crest phase theta (all harmonics, the mean shift of
  GM included). theta(t) and the local wave amplitude a(t) (over wave_height_m/2) are measured
  from ``wave_m`` by complex demodulation at w_e, so the phase psi of the GM variation is not
  fitted; without ``wave_m`` the wave is regular over the whole record with psi = 0 (for the
  linear model psi only moves the growth in time, which the fitted initial state absorbs).
  The fit starts from the gm_scale whose undamped Floquet growth rate equals the measured one;
* ``roll.nonlinear_restoring``: GZ(phi)/GM of the calm hull instead of phi and, with the
  parametric excitation, + s a(t) [GZ_wave(phi, theta) - GZ(phi)]/GM, both from
  :func:`hullab.physics.roll.restoring.restoring_table` (2-deg heel step, 12 crests, linear
  interpolation);
* ``roll.quadratic_damping`` b2 phi'|phi'|, ``roll.cubic_damping`` b3 phi'^3 (over I44): they
  saturate the growth and shape the decay from large roll;
* ``roll.added_inertia``: divides by (1 + A44/I44): moves w_phi, hence the tuning w_e/w_phi
  (the roll period itself is phase information and is not compared);
* ``roll.heel_bias``: restoring about phi_0 (the mean heel M).

Integration: fixed-step RK4 in plain floats (T0/16 per step or finer), with the wave-dependent
coefficients at every stage precomputed with numpy.
"""

from __future__ import annotations

from .dynamics import _gm_on_wave  # noqa: F401
from .envelope import _band_noise_std, _EnvelopeOperator, _noise_std, _rice_mean  # noqa: F401
from .model import ParametricRollModel, ParametricRollPrep  # noqa: F401
