"""Ikeda's eddy-making coefficient C_R (roll/ikeda.py) against Ikeda's measured 2-D sections.

Reference: Ikeda (1978), "On eddy making component of roll damping force on naked hull", forced
roll of 2-D cylinders A-L, digitized by M. Alexandersson (examples/ikeda1978, MIT; a copy of
shared/data/ikeda1978_sections).
The file's ``C_r`` is the eddy coefficient behind the measured eddy damping
(B_E0 = 4/(3 pi) rho d^4 omega phi_a C_R per unit length, zero speed, roll axis on the
waterline); it varies a little between the two frequencies of a section (digitizing and
experiment: section I gives 0.36 and 0.27), so ours, which does not depend on frequency, is
compared with the mean of the section's rows. Ours is computed from the section's Lewis
coefficients a1, a3, its area coefficient and OG = 0.

Measured agreement (run this file with -s for the table): A 0.88, B 0.94, C 1.01, D 0.79, G 0.89,
I 1.36, J 1.04, K 1.05, L 1.19 of the measured C_R; median 0.98. Section H (H0 = 1.03,
sigma = 0.89, a full section with a large round bilge) is the outlier: ours is 0.27 of the
measured value. The cause is not found yet (to check: the bilge radius from sigma and the
pressure-coefficient term gamma where H0 is near 1); it is reported here, not tuned away.
"""

import csv
import math
import statistics
from pathlib import Path

import pytest

from hullab.physics.roll.ikeda import eddy_coefficient

DATA = Path(__file__).resolve().parents[2] / "examples/ikeda1978/ikeda_sections.csv"


def _ratios():
    sections: dict[str, list[dict]] = {}
    for r in csv.DictReader(open(DATA)):
        sections.setdefault(r["model"], []).append(r)
    out = []
    for name, rows in sections.items():
        r = rows[0]
        ours = eddy_coefficient(float(r["beam"]), float(r["T"]), float(r["sigma"]), float(r["a_1"]),
                                float(r["a_3"]), 0.0)
        measured = statistics.mean(float(x["C_r"]) for x in rows)
        out.append((name, ours, measured, ours / measured))
    return out


def test_eddy_coefficient_against_ikedas_measured_sections():
    """Every section but H within 40 % of the measured C_R (section mean); the median ratio within
    15 % of 1; H below half (the documented outlier: if it ever agrees, revise the docstring)."""
    rows = _ratios()
    print("\nsection  C_R ours  C_R measured  ratio")
    for name, ours, measured, ratio in rows:
        print(f"{name:7s} {ours:9.4f} {measured:13.4f} {ratio:6.2f}")
    assert statistics.median(r[3] for r in rows) == pytest.approx(1.0, abs=0.15)
    for name, _, _, ratio in rows:
        if name == "H":
            assert ratio < 0.5
        else:
            assert 0.6 < ratio < 1.4, name
    assert all(math.isfinite(r[1]) for r in rows)
