"""Generators, the GENERATORS registry / generate(), and the demo hull library.

Hydrostatic checks here integrate the stations independently of the generators' own
``particulars``: section area = 2 * integral of y dz along each polyline, trapezoid over x.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from hullab.physics.hull.generators import (GENERATORS, box, generate, round_bilge, v_planing,
                                            wigley, wigley1)
from hullab.physics.hull.library import demo_hulls
from hullab.physics.hull.types import HullError
from hullab.physics.hull.validate import validate_sections
from hullab.physics.loading import Loading


def half_breadth_at(s, t):
    return float(np.interp(t, s.z, s.y)) if t <= s.z[-1] else 0.0


def section_area(s, t):
    a = 0.0
    for ya, yb, za, zb in zip(s.y[:-1], s.y[1:], s.z[:-1], s.z[1:]):
        if zb <= za or za >= t:
            continue
        zt = min(zb, t)
        a += 0.5 * (ya + ya + (yb - ya) * (zt - za) / (zb - za)) * (zt - za)
    return 2.0 * a


def section_moment_z(s, t, n=4001):
    """Vertical moment of the area below t by fine midpoint sampling of y(z) (independent of shoelace)."""
    z = np.linspace(s.z[0], t, n)
    zm = 0.5 * (z[1:] + z[:-1])
    y = np.interp(zm, s.z, s.y)
    return float(np.sum(2 * y * zm * np.diff(z)))


def hydro(h, t):
    x = h.x
    a = np.array([section_area(s, t) for s in h.sections])
    b = np.array([half_breadth_at(s, t) for s in h.sections])
    v = float(np.trapezoid(a, x))
    return {"V": v, "Am": a.max(), "Awp": float(np.trapezoid(2 * b, x)),
            "LCB": float(np.trapezoid(a * x, x)) / v,
            "BM": float(np.trapezoid(2 * b**3 / 3, x)) / v,
            "KB": float(np.trapezoid([section_moment_z(s, t) for s in h.sections], x)) / v}


# ------------------------------------------------------------------------------ box

def test_box_exact():
    """Reference: box V = L B T, KB = T/2, BM = B^2/(12 T) analytic; rel 1e-12 (KB 1e-6, sampled)."""
    h = box(12.0, 3.0, 2.0, n_stations=7, draft_m=0.8)
    r = hydro(h, 0.8)
    assert r["V"] == pytest.approx(12 * 3 * 0.8, rel=1e-12)
    assert r["BM"] == pytest.approx(9 / (12 * 0.8), rel=1e-12)
    assert r["KB"] == pytest.approx(0.4, rel=1e-6)
    s = h.sections[3]
    np.testing.assert_array_equal(s.y, [0, 1.5, 1.5])
    np.testing.assert_array_equal(s.z, [0, 0, 2.0])
    assert h.metadata["draft_m"] == 0.8 and h.metadata["generator"] == "box"
    assert box(1, 1, 1).metadata["draft_m"] == 0.5


# ------------------------------------------------------------------------------ Wigley

def test_wigley_volume_coefficients_and_ends():
    """Reference: Wigley V = 4/9 LBT, Cm = Cwp = 2/3, KB = 5T/8, BMt = 3B^2/(35T)
    (docs/notes/stability.md section 4), independent trapezoid integration: 0.5 %."""
    L, B, T = 4.0, 0.4, 0.25
    h = wigley(L, B, T, 0.4)
    r = hydro(h, T)
    assert r["V"] == pytest.approx(4 / 9 * L * B * T, rel=5e-3)
    assert r["Am"] / (B * T) == pytest.approx(2 / 3, rel=5e-3)
    assert r["Awp"] / (L * B) == pytest.approx(2 / 3, rel=5e-3)
    assert r["KB"] == pytest.approx(5 * T / 8, rel=5e-3)
    assert r["BM"] == pytest.approx(3 * B**2 / (35 * T), rel=5e-3)
    assert np.all(h.sections[0].y == 0) and np.all(h.sections[-1].y == 0)
    assert h.x[0] == 0 and h.x[-1] == L
    # wall-sided above T: deck half-breadth equals the waterline one
    mid = h.sections[20]
    assert mid.y[-1] == pytest.approx(B / 2) and half_breadth_at(mid, T) == pytest.approx(B / 2)


def test_wigley1_matches_journee():
    """Reference: Journee (1992) TU Delft report 909, Wigley I Cb = 0.561 and Cm = 0.909: 0.5 %."""
    h = wigley1()
    L, B, T = 3.0, 0.3, 0.1875
    r = hydro(h, T)
    assert r["V"] / (L * B * T) == pytest.approx(0.561, rel=5e-3)
    assert r["Am"] / (B * T) == pytest.approx(0.909, rel=5e-3)


# ------------------------------------------------------------------------------ V hull

def test_v_planing_section_points_and_prismatic_area():
    """Reference: hard-chine V geometry, keel (0,0), chine (b/2, b/2 tan beta), deck (b/2, D);
    area below the chine height h_c in the parallel body = (b/2) h_c (triangle pair), rel 1e-12."""
    b, beta, D = 0.2, 20.0, 0.12
    h = v_planing(1.0, b, beta, D, n_stations=11, bow_length_frac=0.4)
    zc = b / 2 * math.tan(math.radians(beta))
    s = h.sections[2]
    np.testing.assert_allclose(s.y, [0, b / 2, b / 2], atol=1e-15)
    np.testing.assert_allclose(s.z, [0, zc, D], atol=1e-15)
    assert section_area(s, zc) == pytest.approx(b / 2 * zc, rel=1e-12)
    assert np.all(h.sections[-1].y == 0)  # sharp stem
    # bow taper 1 - s^2 from x_b = 0.6: at x = 0.8 (s = 1/2) half-breadths are 3/4 of the aft ones
    assert h.sections[8].y[1] == pytest.approx(b / 2 * 0.75, rel=1e-12)
    assert h.metadata["particulars"]["chine_height_m"] == pytest.approx(zc)


def test_v_planing_flat_keel_and_flare():
    """Reference: flat keel k and flare phi: points (k,0), chine (b/2,(b/2-k)tan beta),
    deck (b/2 + (D - z_c) tan phi, D), exact."""
    h = v_planing(1.0, 0.2, 30.0, 0.15, keel_half_width_m=0.02, flare_deg=10.0)
    zc = 0.08 * math.tan(math.radians(30))
    s = h.sections[0]
    np.testing.assert_allclose(s.y, [0, 0.02, 0.1, 0.1 + (0.15 - zc) * math.tan(math.radians(10))])
    np.testing.assert_allclose(s.z, [0, 0, zc, 0.15])


def assert_refused(call, location, words=()):
    """``call()`` raises HullError at ``location`` whose reason contains each of ``words``."""
    with pytest.raises(HullError) as e:
        call()
    assert e.value.location == location
    for w in words:
        assert w in e.value.reason, (w, e.value.reason)


def test_v_planing_cross_field_errors():
    """Reference: cross-checks chine below deck, draft below depth."""
    assert_refused(lambda: v_planing(1.0, 0.2, 60.0, 0.1), "parameters.deadrise_deg", ["chine height"])
    assert_refused(lambda: v_planing(1.0, 0.2, 20.0, 0.1, draft_m=0.2), "parameters.draft_m")


# ------------------------------------------------------------------------------ round bilge

@pytest.mark.parametrize("kw", [
    dict(),
    dict(length_m=0.95, breadth_m=0.166, draft_m=0.044, depth_m=0.1, Cb=0.542, Cm=0.734),
    dict(length_m=275, breadth_m=30, draft_m=10.3, depth_m=21.65, Cb=0.569, Cm=0.975, Cwp=0.853,
         lcb_frac=-0.0262, n_stations=41),
    dict(Cb=0.8, Cm=0.99, Cwp=0.9, lcb_frac=0.02, n_stations=20),
    dict(Cb=0.3, Cm=0.55, points=9, n_stations=9),
])
def test_round_bilge_hits_coefficients(kw):
    """Reference: requested Cb, Cm (and Cwp, LCB when given) vs independent trapezoid integration
    of the generated sections: 1 % on coefficients, 0.1 % L on LCB."""
    h = round_bilge(**kw)
    p = h.metadata["parameters"]
    L, B, T = p["length_m"], p["breadth_m"], p["draft_m"]
    r = hydro(h, T)
    assert r["V"] / (L * B * T) == pytest.approx(p["Cb"], rel=1e-2)
    assert r["Am"] / (B * T) == pytest.approx(p["Cm"], rel=1e-2)
    if p["Cwp"] is not None:
        assert r["Awp"] / (L * B) == pytest.approx(p["Cwp"], rel=1e-2)
    assert (r["LCB"] - L / 2) / L == pytest.approx(p["lcb_frac"], abs=1e-3)
    assert L / 2 in h.x  # midship station inserted when the spacing misses it


def test_round_bilge_cross_field_errors():
    """Reference: cross-checks draft < depth, Cb <= Cm, Cwp >= Cp."""
    cases = [(dict(draft_m=10.0, depth_m=10.0), "parameters.draft_m"),
             (dict(Cb=0.9, Cm=0.8), "parameters.Cb"),
             (dict(Cb=0.6, Cm=0.95, Cwp=0.6), "parameters.Cwp")]
    for kw, loc in cases:
        assert_refused(lambda kw=kw: round_bilge(**kw), loc)


# ------------------------------------------------------------------------------ registry

def test_registry_keys_defaults_and_json():
    """Reference: registry contract, the five kinds; every default builds a valid hull."""
    assert set(GENERATORS) == {"box", "wigley", "wigley1", "v_planing", "round_bilge"}
    for kind, spec in GENERATORS.items():
        h = generate(kind, {}, f"demo {kind}")
        validate_sections(h.sections)
        assert h.name == f"demo {kind}" and h.metadata["generator"] == kind
        assert h.metadata["draft_m"] > 0
        json.dumps(spec.to_dict())
        for p in spec.params:
            assert p.default is None or p.min <= p.default <= p.max, (kind, p.name)


@pytest.mark.parametrize("kind,params,location,words", [
    ("hull", {}, "generator", ["unknown generator 'hull'"]),
    ("box", {"lenght_m": 3}, "parameters.lenght_m", ["unknown parameter"]),
    ("box", {"length_m": 0.001}, "parameters.length_m", ["0.001 m", "from 0.01 to 1000 m"]),
    ("box", {"breadth_m": "abc"}, "parameters.breadth_m", ["not a number: 'abc'"]),
    ("box", {"breadth_m": True}, "parameters.breadth_m", ["not a number"]),
    ("box", {"breadth_m": float("nan")}, "parameters.breadth_m", ["not finite"]),
    ("box", {"n_stations": 10.5}, "parameters.n_stations", ["integer"]),
    ("box", {"draft_m": 2.0, "depth_m": 1.0}, "parameters.draft_m", ["below the depth"]),
    ("round_bilge", {"Cb": 0.9, "Cm": 0.85}, "parameters.Cb", ["not above Cm"]),
    ("v_planing", {"deadrise_deg": 65}, "parameters.deadrise_deg", ["chine height"]),
    ("wigley", {"draft_m": 0.5, "depth_m": 0.4}, "parameters.draft_m", ["below the depth"]),
])
def test_generate_rejects_bad_parameters(kind, params, location, words):
    """Reference: generate() error contract (location 'generator' / 'parameters.<p>', unit and bounds)."""
    assert_refused(lambda: generate(kind, params, "x"), location, words)


def test_generate_accepts_numeric_strings_and_none_for_optional():
    """Reference: web forms send strings; optional parameters accept None (exact box volume)."""
    h = generate("box", {"length_m": "10", "breadth_m": "2", "depth_m": "1", "draft_m": None,
                         "n_stations": "5"}, "b")
    assert h.metadata["draft_m"] == 0.5 and len(h.sections) == 5
    assert hydro(h, 0.5)["V"] == pytest.approx(10.0, rel=1e-12)


# ------------------------------------------------------------------------------ library

def by_name(prefix):
    return next(h for h in demo_hulls() if h.name.startswith(prefix))


def test_demo_hulls_are_valid_and_documented():
    """Reference: library contract, every hull validated, with source, draft and loading conditions."""
    hulls = demo_hulls()
    assert len(hulls) == 10
    for h in hulls:
        validate_sections(h.sections)
        m = h.metadata
        assert m["source"] and m["draft_m"] > 0 and m["loading_conditions"]
        json.dumps(h.to_dict())
        for lc in m["loading_conditions"]:
            kw = {k: v for k, v in lc.items() if k not in ("name", "note")}
            if kw["KG_m"] is not None:
                Loading(**kw)


def test_tc60_particulars():
    """Reference: seed 000 Table 2, LWL 0.950, B 0.166, T 0.044, CB 0.542, CM 0.734: 1 %."""
    h = by_name("TC-60")
    r = hydro(h, 0.044)
    assert h.length == pytest.approx(0.95)
    assert r["V"] / (0.95 * 0.166 * 0.044) == pytest.approx(0.542, rel=1e-2)
    assert r["Am"] / (0.166 * 0.044) == pytest.approx(0.734, rel=1e-2)
    assert "reconstructed from particulars" in h.metadata["reconstruction"][0]


@pytest.mark.parametrize("model,L,B,T,D", [("I", 0.642, 0.182, 0.053, 0.100), ("II", 0.625, 0.182, 0.054, 0.096),
                                           ("III", 0.558, 0.138, 0.059, 0.086), ("IV", 0.639, 0.155, 0.049, 0.095)])
def test_v_hulls_displace_1_90_kg_in_fresh_water(model, L, B, T, D):
    """Reference: seed 002 Table 1, Delta = 1.90 kg at draft T, rho 999.1 (brief): 0.5 %; LWL, B, D exact."""
    h = by_name(f"V-hull Model {model} ")
    assert hydro(h, T)["V"] * 999.1 == pytest.approx(1.90, rel=5e-3)
    assert h.length == pytest.approx(L) and h.depth == pytest.approx(D)
    assert 2 * h.max_half_breadth == pytest.approx(B, rel=1e-5)
    assert h.metadata["draft_m"] == T


def test_containership_particulars_and_stability():
    """Reference: seed 001 Tables 1-2, Cb 0.569 at 10.3 m (1 %), LCB = LCG = L/2 - 7.213 m
    (0.1 % L), KM = KG + GM = 13.678 + 1.926 m (1 %, independent KB + BMt)."""
    h = by_name("275 m")
    r = hydro(h, 10.3)
    assert r["V"] / (275 * 30 * 10.3) == pytest.approx(0.569, rel=1e-2)
    assert r["LCB"] == pytest.approx(137.5 - 7.213, abs=0.275)
    assert r["KB"] + r["BM"] == pytest.approx(13.678 + 1.926, rel=1e-2)
    lc = {c["name"]: c for c in h.metadata["loading_conditions"]}
    assert lc["design"]["KG_m"] == 13.678 and lc["scantling"]["draft_m"] == 12.5


# ------------------------------------------------------------------------------ V hull: chine height, transom

def test_v_planing_chine_height_derives_flat_keel_exactly():
    """Reference: chine height h_c given -> flat keel k = b/2 - h_c / tan(beta), keel on the baseline;
    chine point read back from the sections: z = h_c exactly (every full and bow station), y = b/2 f(x)."""
    b, beta, D, hc = 0.2, 30.0, 0.15, 0.04
    h = v_planing(1.0, b, beta, D, chine_height_m=hc, n_stations=11, bow_length_frac=0.4)
    k = b / 2 - hc / math.tan(math.radians(beta))
    for s in h.sections[:-1]:  # all but the stem (zero breadth, points merged)
        assert s.z[0] == 0.0 and s.z[2] == hc and s.y[1] / s.y[2] == pytest.approx(k / (b / 2), rel=1e-12)
    full = h.sections[3]
    np.testing.assert_allclose(full.y, [0, k, b / 2, b / 2], rtol=1e-12, atol=0)
    np.testing.assert_array_equal(full.z, [0, 0, hc, D])
    m = h.metadata
    assert m["particulars"]["chine_height_m"] == hc and m["draft_m"] == hc
    assert m["particulars"]["keel_half_width_m"] == pytest.approx(k, rel=1e-12)
    assert m["parameters"]["chine_height_m"] == hc
    # the pure-V height itself is accepted (k = 0) and reproduces the default hull
    zv = b / 2 * math.tan(math.radians(beta))
    h0 = v_planing(1.0, b, beta, D, n_stations=11)
    h1 = v_planing(1.0, b, beta, D, n_stations=11, chine_height_m=zv)
    for s0, s1 in zip(h0.sections, h1.sections):
        np.testing.assert_allclose(s1.y, s0.y, rtol=0, atol=1e-15)
        np.testing.assert_allclose(s1.z, s0.z, rtol=0, atol=1e-15)
    # consistent keel_half_width_m alongside is accepted
    v_planing(1.0, b, beta, D, chine_height_m=hc, keel_half_width_m=k)


def test_v_planing_transom_beam_linear_monohedral_taper():
    """Reference: transom chine beam b_t, linear taper to b at x_b = L(1 - bow), constant deadrise and
    flat keel: chine (b(x)/2, (b(x)/2 - k) tan beta), deck (b(x)/2 + (D - z_c) tan phi, D); exact
    (rel 1e-12) read back from the sections."""
    L, b, bt, beta, D, k, phi = 1.0, 0.2, 0.16, 25.0, 0.15, 0.01, 8.0
    h = v_planing(L, b, beta, D, keel_half_width_m=k, flare_deg=phi, transom_beam_m=bt,
                  n_stations=11, bow_length_frac=0.4)
    tb, tf = math.tan(math.radians(beta)), math.tan(math.radians(phi))
    x_b = 0.6
    for s in h.sections:
        if s.x > x_b + 1e-12:
            break
        hb = bt / 2 + (b - bt) / 2 * s.x / x_b
        zc = (hb - k) * tb
        np.testing.assert_allclose(s.y, [0, k, hb, hb + (D - zc) * tf], rtol=1e-12)
        np.testing.assert_allclose(s.z, [0, 0, zc, D], rtol=1e-12)
    t = h.sections[0]
    assert t.x == 0.0 and t.y[2] == bt / 2  # transom chine beam honoured exactly
    assert h.sections[6].y[2] == b / 2      # full chine beam at x_b = 0.6
    pt = h.metadata["particulars"]
    assert pt["transom_chine_beam_m"] == bt
    assert pt["transom_chine_height_m"] == pytest.approx((bt / 2 - k) * tb, rel=1e-12)
    assert pt["chine_height_m"] == pytest.approx((b / 2 - k) * tb, rel=1e-12)
    # bow unchanged by the taper
    h0 = v_planing(L, b, beta, D, keel_half_width_m=k, flare_deg=phi, n_stations=11)
    for s0, s1 in zip(h0.sections[7:], h.sections[7:]):
        np.testing.assert_array_equal(s0.y, s1.y)


def test_v_planing_chine_height_and_transom_together():
    """Reference: chine height at the full-beam section, transom chine lower by (b - b_t)/2 tan beta;
    exact (rel 1e-12) from the sections."""
    b, bt, beta, D, hc = 0.2, 0.15, 30.0, 0.15, 0.045
    h = v_planing(1.0, b, beta, D, chine_height_m=hc, transom_beam_m=bt, n_stations=11)
    tb = math.tan(math.radians(beta))
    assert h.sections[6].z[2] == hc and h.sections[9].z[2] == hc
    assert h.sections[0].y[2] == bt / 2
    assert h.sections[0].z[2] == pytest.approx(hc - (b - bt) / 2 * tb, rel=1e-12)


def test_v_planing_backward_compatible_without_new_parameters():
    """Reference: previous behaviour, prismatic aft body (all aft stations identical), exact."""
    h = v_planing(1.0, 0.2, 20.0, 0.12, keel_half_width_m=0.01, n_stations=11)
    for s in h.sections[1:7]:
        np.testing.assert_array_equal(s.y, h.sections[0].y)
        np.testing.assert_array_equal(s.z, h.sections[0].z)
    assert h.metadata["particulars"]["transom_chine_beam_m"] == 0.2


# ------------------------------------------------------------------------------ round bilge flare

def test_round_bilge_flare_above_waterline_only():
    """Reference: flare law y = min(B/2, b + (z - T) tan(phi_end |xi|)) above T, unchanged below T;
    exact (rel 1e-12) from the sections, breadth never above B, particulars at T unchanged (1e-12)."""
    kw = dict(length_m=100.0, breadth_m=16.0, draft_m=6.0, depth_m=10.0, Cb=0.6, Cm=0.95,
              Cwp=0.8, n_stations=11)
    h0 = round_bilge(**kw)
    h1 = round_bilge(**kw, flare_deg=30.0, flare_aft_deg=40.0)
    assert h1.max_half_breadth <= 8.0 and h1.depth == 10.0
    for s0, s1 in zip(h0.sections, h1.sections):
        n = len(s0.z) - 1  # below-waterline points
        np.testing.assert_array_equal(s1.y[:n], s0.y[:n])
        np.testing.assert_array_equal(s1.z[:n], s0.z[:n])
        xi = (s1.x - 50.0) / 50.0
        phi = math.radians(abs(xi) * (40.0 if xi < 0 else 30.0))
        b = s0.y[n - 1]
        for y, z in zip(s1.y[n:], s1.z[n:]):
            assert y == pytest.approx(min(8.0, b + (z - 6.0) * math.tan(phi)), rel=1e-12)
    mid = h1.sections[5]
    assert mid.x == 50.0 and mid.y[-1] == mid.y[-2]  # wall-sided at midship
    assert h1.sections[0].y[-1] > 0 and h1.sections[-1].y[-1] > 0  # ends flare out above T
    for key in ("volume_m3", "KMt_m", "LCB_m", "Cb"):
        assert h1.metadata["particulars"][key] == pytest.approx(h0.metadata["particulars"][key], rel=1e-12)
    assert hydro(h1, 8.0)["V"] > hydro(h0, 8.0)["V"]
    assert h1.metadata["shape"]["flare_aft_deg"] == 40.0
    assert round_bilge(**kw, flare_deg=20.0).metadata["shape"]["flare_aft_deg"] == 20.0


# ------------------------------------------------------------------------------ spec and errors

def test_generator_spec_lists_new_parameters():
    """Reference: issue parameters in the GENERATORS spec (names, units, optional, bounds, description)."""
    vp = {p.name: p for p in GENERATORS["v_planing"].params}
    rb = {p.name: p for p in GENERATORS["round_bilge"].params}
    for name in ("length_m", "chine_beam_m", "deadrise_deg", "chine_height_m", "depth_m",
                 "transom_beam_m", "keel_half_width_m"):
        assert name in vp
    for name, spec, unit in (("chine_height_m", vp, "m"), ("transom_beam_m", vp, "m"),
                             ("flare_aft_deg", rb, "deg")):
        p = spec[name]
        assert p.unit == unit and p.optional and p.default is None and p.min < p.max and p.description
    assert rb["flare_deg"].unit == "deg" and rb["flare_deg"].default == 0.0 and rb["flare_deg"].max == 60.0
    d = GENERATORS["v_planing"].to_dict()
    assert any(p["name"] == "transom_beam_m" for p in d["params"])
    json.dumps(d)
    h = generate("v_planing", {"chine_height_m": "0.03", "transom_beam_m": "0.15"}, "v")
    assert h.metadata["particulars"]["chine_height_m"] == 0.03
    assert h.sections[0].y[2] == 0.075


@pytest.mark.parametrize("kind,params,location,words", [
    ("v_planing", {"chine_height_m": 0.0}, "parameters.chine_height_m", ["out of range"]),
    ("v_planing", {"chine_height_m": "x"}, "parameters.chine_height_m", ["not a number"]),
    ("v_planing", {"chine_height_m": 0.05}, "parameters.chine_height_m", ["pure-V chine height"]),
    ("v_planing", {"chine_height_m": 0.12, "deadrise_deg": 60}, "parameters.chine_height_m",
     ["below the depth"]),
    ("v_planing", {"chine_height_m": 0.02, "deadrise_deg": 0}, "parameters.chine_height_m",
     ["flat bottom"]),
    ("v_planing", {"chine_height_m": 0.02, "keel_half_width_m": 0.01}, "parameters.chine_height_m",
     ["give only one"]),
    ("v_planing", {"transom_beam_m": 0.001}, "parameters.transom_beam_m", ["out of range"]),
    ("v_planing", {"transom_beam_m": 0.2}, "parameters.transom_beam_m", ["not wider than the chine beam"]),
    ("v_planing", {"transom_beam_m": 0.05, "keel_half_width_m": 0.04}, "parameters.transom_beam_m",
     ["wider than the flat keel"]),
    ("v_planing", {"transom_beam_m": 0.1, "bow_length_frac": 1.0}, "parameters.transom_beam_m",
     ["no aft body"]),
    ("round_bilge", {"flare_deg": 70}, "parameters.flare_deg", ["from 0 to 60 deg"]),
    ("round_bilge", {"flare_deg": -5}, "parameters.flare_deg", ["out of range"]),
    ("round_bilge", {"flare_aft_deg": 61}, "parameters.flare_aft_deg", ["out of range"]),
])
def test_generate_rejects_bad_new_parameters(kind, params, location, words):
    """Reference: generate() error contract for the new parameters: HullError at 'parameters.<name>'."""
    assert_refused(lambda: generate(kind, params, "x"), location, words)


def test_direct_calls_reject_bad_new_parameters():
    """Reference: generator functions (not only generate()) name the parameter: 'parameters.<name>'."""
    for call, loc in ((lambda: round_bilge(flare_aft_deg=-1.0), "parameters.flare_aft_deg"),
                      (lambda: round_bilge(flare_deg=61.0), "parameters.flare_deg"),
                      (lambda: v_planing(chine_height_m=-0.01), "parameters.chine_height_m"),
                      (lambda: v_planing(transom_beam_m=float("nan")), "parameters.transom_beam_m")):
        assert_refused(call, loc)
