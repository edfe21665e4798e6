"""Speed of the resistance engine: a 100-speed Savitsky sweep (issue 3 target: under 20 ms),
and the time per speed against openplaning (elcf/python-openplaning) when it is installed
(`pip install openplaning setuptools` in the venv), printed as a ratio.

Run: .venv/bin/python benchmarks/resistance.py [--repeat N]
Prints medians over N repetitions; nothing is asserted.
"""

from __future__ import annotations

import statistics
import warnings

import numpy as np
from timing import arguments, timed

from hullab.physics.constants import G
from hullab.physics.resistance.craft import PlaningCraft, ResistanceOptions
from hullab.physics.resistance.sweep import resistance_curve

# The openplaning README case (Savitsky & Brown 1976 hull), without flaps: both codes can run it.
CRAFT = PlaningCraft(displacement_kg=827400 / G, lcg_m=10.67, vcg_m=7.315 / 7, chine_beam_m=7.315,
                     deadrise_deg=15.0, length_m=24.38)
SPEEDS = np.linspace(8.0, 20.0, 100)


def openplaning_sweep():
    """openplaning, one PlaningBoat per speed (its API is scalar), Savitsky 1964 wetted lengths."""
    from openplaning import PlaningBoat

    out = []
    for v in SPEEDS:
        boat = PlaningBoat(v, CRAFT.weight_N, CRAFT.chine_beam_m, CRAFT.lcg_m, CRAFT.vcg_m,
                           0.25 * 24.38, CRAFT.deadrise_deg, 0.0, CRAFT.vcg_m, CRAFT.lcg_m,
                           wetted_lengths_type=2)
        boat.get_steady_trim()
        out.append(boat.tau)
    return out


def main() -> None:
    args = arguments(__doc__, 21)
    rows = [
        ("hullab, bare hull", lambda: resistance_curve(CRAFT, SPEEDS)),
        ("hullab, with whisker spray", lambda: resistance_curve(CRAFT, SPEEDS, ResistanceOptions(whisker_spray=True))),
    ]
    print(f"Resistance sweep, {SPEEDS.size} speeds {SPEEDS[0]:g}-{SPEEDS[-1]:g} m/s, {args.repeat} repetitions")
    print(f"{'case':30s} {'median ms':>10s} {'min ms':>8s} {'us/speed':>9s}")
    medians = {}
    for name, fn in rows:
        t = timed(fn, args.repeat)
        medians[name] = statistics.median(t)
        print(f"{name:30s} {1e3 * medians[name]:10.2f} {1e3 * min(t):8.2f} {1e6 * medians[name] / SPEEDS.size:9.1f}")
    try:
        import openplaning  # noqa: F401
    except ImportError:
        print("openplaning not installed: `pip install openplaning setuptools` to compare")
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        t = timed(openplaning_sweep, max(3, args.repeat // 7))
        taus = openplaning_sweep()
    ours = resistance_curve(CRAFT, SPEEDS).values["trim_deg"]
    med = statistics.median(t)
    print(f"{'openplaning (per speed)':30s} {1e3 * med:10.2f} {1e3 * min(t):8.2f} {1e6 * med / SPEEDS.size:9.1f}")
    print(f"ratio openplaning / hullab (bare hull): {med / medians['hullab, bare hull']:.0f}x; "
          f"max trim difference {np.nanmax(np.abs(np.array(taus) - ours)):.3g} deg")


if __name__ == "__main__":
    main()
