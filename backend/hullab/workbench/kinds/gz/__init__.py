"""GZ (heel test): base model and effects for a measured righting-lever curve ``heel_deg, gz_m``.

Base (iteration 0): the hull's static GZ curve from its station hydrostatics
(:func:`hullab.physics.stability.gz.gz_curve`) in the stated loading, free trim by default or
the upright trim held (``conditions.trim = "fixed"``). It has no free parameter: the loading
fixes it (BIC with k = 0).

Effects (catalog ids), each evaluated with ``gz_curve`` itself:

* ``gz.kg_shift`` (dkg_m): GZ - dKG sin(phi) (G raised by dKG; the small re-trim this causes
  under free trim is neglected);
* ``gz.running_attitude`` (sinkage_m, trim_deg): ``gz_curve(attitude=RunningAttitude(...))``,
  the hull held at the running sinkage (at the LCG) and absolute trim (seed 000 sec. 5);
* ``gz.free_trim``: the free-trim curve instead of the fixed-trim base (only for a
  ``trim: "fixed"`` study);
* ``gz.wave_profile`` (wave_height_m, crest_x_over_L): ``gz_curve(wave=RegularWave(...))`` on a
  wave of ``conditions.wave_length_m`` (default the hull length L, first to last station) with
  its crest at crest_x_over_L x L from the hull origin. The crest position is a phase: the
  model lets it run half a wave length beyond [0, 1] so that a crest at the ends (0 = 1 when
  lambda = L) is an interior value, not a bound; read 1.2 as 0.2 when lambda = L.

With both running attitude and wave the two changes from the calm curve are added (gz_curve
cannot hold an attitude on a wave).

Cost: a gz_curve takes 10-60 ms, and a two-parameter fit asks for hundreds of curves. The
running-attitude and wave curves are therefore tabulated lazily on grids (:class:`_Family`,
steps below) and read by Catmull-Rom cubics; a fit computes only the nodes around its path,
shared by every fit of the study (a full diagnosis: about 60-120 curves).

Starts and inseparable parameters (:func:`_estimate`): each two-parameter effect is first
fitted alone to the data on its node lattice (hill-climb from a few nodes, then a polish). Its
fit starts there, off the symmetry points where a fore-aft symmetric hull has zero gradient.
Where the two parameters are more than ``HOLD`` correlated at that optimum, one GZ curve fixes
only a combination of them (on a symmetric hull trim acts like sinkage, the crest position
like the height): the model holds the trim (or the crest) at its best fit, fits the other,
and says so in the study's warnings and the parameter's description, naming the condition
that would measure it.

Conditions: ``loading`` {``draft_m`` | ``displacement_kg``, ``KG_m``, optional ``LCG_m``,
``TCG_m``, ``free_surface_m``, ``water``}; ``trim`` "free" (default) | "fixed";
``speed_mps`` (optional: when given as 0 the running attitude does not apply); ``wave_length_m``
(default L); measured values that hold a parameter instead of fitting it: ``wave_height_m``,
``wave_crest_x_over_L``, ``running_sinkage_m``, ``running_trim_deg``. Heels are the measured
``heel_deg`` (any order, repeats allowed); heels without a balance on the base curve are
dropped with a warning.
"""

from __future__ import annotations

from .families import _attitude_family, _wave_family, physical_parameters  # noqa: F401
from .model import GZModel, GZPrep  # noqa: F401
