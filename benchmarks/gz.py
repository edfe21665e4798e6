"""Speed of the GZ engine: a free-trim GZ curve 0-90 deg at 1 deg steps on a 41-station hull
with ~30 points per half-section (issue 2 target: under 0.1 s on a 2-core machine).

Run: .venv/bin/python benchmarks/gz.py [--repeat N]
Prints a table of medians (and min/max) over N repetitions; nothing is asserted.
"""

from __future__ import annotations

import statistics

import numpy as np
from timing import arguments, timed

from hullab.physics.hull.generators import box, wigley
from hullab.physics.loading import Loading
from hullab.physics.stability.gz import gz_curve
from hullab.physics.waves import RegularWave


def main() -> None:
    args = arguments(__doc__, 15)
    heels = np.arange(0.0, 91.0, 1.0)
    wig = wigley(length_m=100.0, breadth_m=10.0, draft_m=6.25, depth_m=9.0, n_stations=41, points=30)
    bx = box(length_m=60.0, breadth_m=10.0, depth_m=6.0, n_stations=41)
    cases = [
        ("Wigley, free trim", lambda: gz_curve(wig, Loading(KG_m=4.0, draft_m=6.25), heels), wig),
        ("Wigley, fixed trim", lambda: gz_curve(wig, Loading(KG_m=4.0, draft_m=6.25), heels, trim="fixed"), wig),
        ("Wigley, free trim, on a wave", lambda: gz_curve(
            wig, Loading(KG_m=4.0, draft_m=6.25), heels, wave=RegularWave(100.0, 5.0, 50.0)), wig),
        ("Wigley, free trim, LCG 2 m aft", lambda: gz_curve(
            wig, Loading(KG_m=4.0, draft_m=6.25, LCG_m=48.0), heels), wig),
        ("box, free trim", lambda: gz_curve(bx, Loading(KG_m=3.0, draft_m=3.0), heels), bx),
    ]
    print(f"GZ curve 0-90 deg at 1 deg (91 heels), {args.repeat} repetitions")
    print(f"{'case':34s} {'stations':>8s} {'pts/sect':>8s} {'median s':>9s} {'min s':>7s} {'max s':>7s} {'ms/heel':>8s}")
    for name, fn, hull in cases:
        t = timed(fn, args.repeat)
        pts = int(np.median([len(s.y) for s in hull.sections]))
        med = statistics.median(t)
        print(f"{name:34s} {len(hull.sections):8d} {pts:8d} {med:9.4f} {min(t):7.4f} {max(t):7.4f} {1e3 * med / heels.size:8.3f}")


if __name__ == "__main__":
    main()
