"""Roll added inertia about G above the waterline: the transfer of the sectional coefficients
from the waterline point O to G (hullab.physics.seakeeping.roll._transfer) against Capytaine's
3-D BEM on a long box (40 x 6 m, draft 1.5 m, rotation axes through O and 2 m above it).

Reference: Capytaine (Ancellin & Dias 2019), A44 per metre of a 40 m box at w = 1 rad/s;
kinematics of rolling about G: O moves sideways by z_r phi and the moment about G adds z_r F_2,
so A44(G) = a44 + 2 z_r a24 + z_r^2 a22. Tolerance 6 % (end effects of the 3-D box); the wrong
sign (a44 - 2 z_r a24 + ...) is ~30 % off here, so the test separates the two.
"""

import warnings

import numpy as np
import pytest

from hullab.physics.hull.generators import box
from hullab.physics.seakeeping.roll import _transfer
from hullab.physics.seakeeping.sections import hull_section_coefficients

L, B, T, Z_R, W, RHO = 40.0, 6.0, 1.5, 2.0, 1.0, 1025.0


def _capytaine_per_metre():
    import capytaine as cpt

    mesh = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0), resolution=(40, 8, 4), name="box")
    body = cpt.FloatingBody(mesh=mesh).immersed_part()
    body.add_rotation_dof(rotation_center=(0, 0, 0), direction=(1, 0, 0), name="roll_O")
    body.add_rotation_dof(rotation_center=(0, 0, Z_R), direction=(1, 0, 0), name="roll_G")
    solver = cpt.BEMSolver()
    out = {}
    for dof in ("roll_O", "roll_G"):
        res = solver.solve(cpt.RadiationProblem(body=body, radiating_dof=dof, omega=W, rho=RHO))
        out[dof] = res.added_masses[dof] / L
    return out


def test_roll_added_inertia_about_g_matches_bem():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        bem = _capytaine_per_metre()
        hull = box(L, B, 3.0, n_stations=21, draft_m=T)
        sec = hull_section_coefficients(hull, T, np.array([W]), rho=RHO)
    mid = len(hull.sections) // 2
    a44_g = _transfer(sec, Z_R)[0][mid][0]
    assert sec.a44[mid][0] == pytest.approx(bem["roll_O"], rel=0.06)
    assert a44_g == pytest.approx(bem["roll_G"], rel=0.06)
