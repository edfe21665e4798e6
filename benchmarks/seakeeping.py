"""Speed of the seakeeping engine: strip-theory heave and pitch RAOs for 3 headings x 60
frequencies x 3 speeds on a 25-section hull (issue 4 target: under 1 s), and the ratio against
the Capytaine BEM engine on the same hull and frequencies at zero speed (when installed).

Run: .venv/bin/python benchmarks/seakeeping.py [--repeat N]
Prints medians; nothing is asserted.
"""

from __future__ import annotations

import statistics

import numpy as np
from timing import arguments, timed

from hullab.physics.hull.generators import wigley1
from hullab.physics.loading import Loading
from hullab.physics.seakeeping.roll import roll_rao
from hullab.physics.seakeeping.strip_theory import SectionTable, rao_sweep

HULL = wigley1(n_stations=25, points=15)
LOADING = Loading(KG_m=0.12, draft_m=0.1875, kxx_m=0.105, kyy_m=0.75, water="fresh")  # GM_T > 0
OMEGAS = np.linspace(2.0, 12.0, 60)
SPEEDS = [0.0, 0.8, 1.6]  # Fn 0, 0.15, 0.3 for the 3 m Wigley I
HEADINGS = [180.0, 135.0, 90.0]


def main() -> None:
    args = arguments(__doc__, 7)
    n = len(SPEEDS) * len(HEADINGS) * OMEGAS.size
    t = timed(lambda: rao_sweep(HULL, LOADING, OMEGAS, SPEEDS, HEADINGS), args.repeat)
    med = statistics.median(t)
    print(f"Strip theory, {len(HULL.sections)} sections: {len(SPEEDS)} speeds x {len(HEADINGS)} headings x "
          f"{OMEGAS.size} frequencies ({n} responses), {args.repeat} repetitions")
    print(f"{'engine':28s} {'median s':>9s} {'min s':>7s} {'ms/response':>12s}")
    print(f"{'strip theory (heave, pitch)':28s} {med:9.3f} {min(t):7.3f} {1e3 * med / n:12.3f}")
    def with_roll():
        table = SectionTable.for_sweep(HULL, LOADING, OMEGAS, SPEEDS, HEADINGS)
        rao_sweep(HULL, LOADING, OMEGAS, SPEEDS, HEADINGS)
        for u in SPEEDS:
            for h in HEADINGS:
                roll_rao(HULL, LOADING, OMEGAS, u, h, wave_amplitude_m=0.02, table=table)

    r = timed(with_roll, max(1, args.repeat // 2))
    print(f"{'+ roll (Ikeda, linearised)':28s} {statistics.median(r):9.3f} {min(r):7.3f} "
          f"{1e3 * statistics.median(r) / n:12.3f}")
    zero = timed(lambda: rao_sweep(HULL, LOADING, OMEGAS, [0.0], [180.0]), args.repeat)
    z_med = statistics.median(zero)
    print(f"{'strip, zero speed, head seas':28s} {z_med:9.3f} {min(zero):7.3f} {1e3 * z_med / OMEGAS.size:12.3f}")
    try:
        from hullab.physics.seakeeping.bem import bem_raos
        bem = timed(lambda: bem_raos(HULL, LOADING, OMEGAS, [180.0], dofs=("Heave", "Pitch")), 1)
    except ImportError:
        print("Capytaine not installed (pip install 'hullab[bem]'): no BEM ratio")
        return
    print(f"{'Capytaine BEM, same case':28s} {bem[0]:9.3f} {bem[0]:7.3f} {1e3 * bem[0] / OMEGAS.size:12.3f}")
    print(f"ratio BEM / strip theory at zero speed: {bem[0] / z_med:.0f}x")


if __name__ == "__main__":
    main()
