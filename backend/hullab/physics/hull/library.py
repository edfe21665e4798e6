"""Demo hulls: the seed papers' hulls reconstructed from their principal particulars, plus
analytic shapes (box barge, Wigley).

None of the seed hulls' lines are published as offsets, so each is *reconstructed from its
particulars* with a generator; ``metadata["source"]`` says which table, and
``metadata["reconstruction"]`` what was matched, what was assumed and what does not agree.

``metadata["loading_conditions"]`` lists conditions the UI can prefill: dicts with ``name``
plus the fields of :class:`hullab.physics.loading.Loading` (``KG_m``, ``draft_m`` or
``displacement_kg``, ``LCG_m`` from the hull origin at the aft end, ``kxx_m``, ``water``) and a
``note``. ``KG_m`` is ``None`` where the seed does not give it (the user must enter it).

The hull shapes' tuned parameters (flat-keel widths, waterplane coefficient, the
containership's flare above the design waterline) were solved once with scipy's brentq against
the targets named below and are checked by ``tests/physics/test_generators.py`` and
``tests/physics/test_library.py`` (so a change to a generator that breaks them fails there).
"""

from __future__ import annotations

import math

from ..hydrostatics import hydrostatics
from ..roll.natural_period import dry_roll_period_s
from .generators import box, round_bilge, v_planing, wigley, wigley1
from .types import Hull

RHO_FRESH = 999.1  # kg/m^3 at 15 degC (constants.RHO_FRESH, ITTC 7.5-02-01-03)
G = 9.80665


def tc60() -> Hull:
    """TC-60 semi-displacement model, seed 000 Table 2, as a round-bilge hull from particulars."""
    h = round_bilge(length_m=0.950, breadth_m=0.166, draft_m=0.044, depth_m=0.10,
                    Cb=0.542, Cm=0.734, name="TC-60 (reconstructed)")
    disp_kg = 34.923 / G
    s_pub = 0.159
    s_rec = hydrostatics(h, 0.044, rho=RHO_FRESH).wetted_surface_m2
    h.metadata.update(
        source="seed 000 (semi-displacement craft in astern seas), Table 2 'TC-60 Principal Particulars'",
        reconstruction=[
            "reconstructed from particulars, not the real lines (Figure 2 lines plan is not tabulated)",
            "matched: LWL 0.950 m (station length), B 0.166 m, T 0.044 m, CB 0.542, CM 0.734 "
            "(CP = CB/CM = 0.738 as published)",
            "LOA 1.000 m overhangs are not modelled; depth 0.10 m is assumed (not published)",
            f"wetted surface: published {s_pub} m^2, reconstruction {s_rec:.4f} m^2 at 0.044 m "
            f"(hydrostatics: girth integrated over the stations), {100 * (s_rec / s_pub - 1):+.1f} %; "
            "not tuned (it is not a generator input, and forcing it would cost CB/CM). Likely causes: "
            "the LOA 1.000 m overhangs and the real transom stern are not modelled (both ends close "
            "to zero breadth here), and the girth integral has no end-slope correction",
            "published displacement 34.923 N = 3.561 kg corresponds to 3.564e-3 m^3 of fresh water, "
            f"but CB*LWL*B*T = {0.542 * 0.95 * 0.166 * 0.044:.4e} m^3 (5 % more): the table is "
            "internally inconsistent; the geometry follows the coefficients",
        ],
        published={"LOA_m": 1.000, "LWL_m": 0.950, "B_m": 0.166, "T_m": 0.044, "CB": 0.542,
                   "CM": 0.734, "CP": 0.738, "wetted_surface_m2": 0.159, "displacement_N": 34.923,
                   "roll_period_s": {"Fn 0.0": 0.909, "Fn 0.4": 0.550, "Fn 0.6": 0.625, "Fn 0.8": 0.267}},
        wetted_surface_check={"published_m2": s_pub, "reconstruction_m2": s_rec,
                              "relative_difference": s_rec / s_pub - 1.0, "draft_m": 0.044},
        KG_m=None,
        loading_conditions=[
            {"name": "design draft (Table 2 T)", "draft_m": 0.044, "KG_m": None, "LCG_m": None,
             "water": "fresh", "note": "KG not published"},
            {"name": "published displacement (Table 2)", "displacement_kg": disp_kg, "KG_m": None,
             "LCG_m": None, "water": "fresh",
             "note": "34.923 N / g; floats below T = 0.044 m on this reconstruction"},
        ],
    )
    return h


#: Seed 002 Table 1 and the tuned shape of each reconstruction (see :func:`v_hull`).
V_HULLS = {
    "I": dict(LOA=0.750, LWL=0.642, T=0.053, B=0.182, D=0.100, Cb=0.301, deadrise=55.0,
              chine_beam=0.139488, keel_half_width=0.0, chine_height=0.080, flare=46.743631,
              bow=0.4),
    "II": dict(LOA=0.700, LWL=0.625, T=0.054, B=0.182, D=0.096, Cb=0.302, deadrise=45.0,
               chine_beam=0.182, keel_half_width=0.005547, flare=0.0, bow=0.4),
    "III": dict(LOA=0.58, LWL=0.558, T=0.059, B=0.138, D=0.086, Cb=0.408, deadrise=40.0,
                chine_beam=0.138, keel_half_width=0.0, flare=0.0, bow=0.532206),
    "IV": dict(LOA=0.691, LWL=0.639, T=0.049, B=0.155, D=0.095, Cb=0.383, deadrise=40.0,
               chine_beam=0.155, keel_half_width=0.005884, flare=0.0, bow=0.4),
}
V_HULL_MASS_KG = 1.90


def v_hull(model: str) -> Hull:
    """Seed 002 V-hull Model I-IV as a hard-chine V of the published deadrise (fins ignored)."""
    p = V_HULLS[model]
    h = v_planing(length_m=p["LWL"], chine_beam_m=p["chine_beam"], deadrise_deg=p["deadrise"],
                  depth_m=p["D"], keel_half_width_m=p["keel_half_width"], flare_deg=p["flare"],
                  bow_length_frac=p["bow"], draft_m=p["T"], n_stations=21,
                  chine_height_m=p.get("chine_height"),
                  name=f"V-hull Model {model} (reconstructed)")
    vol = h.metadata["particulars"]["volume_m3"]
    how = {
        "I": "a V of 55 deg from a keel on the baseline cannot hold the displacement within "
             "B and T; the chine is put at 0.8 D (chine_height_m 0.080 m), which with the chine "
             "beam 139.5 mm derives a flat keel of half-width 13.7 mm that supplies it, and the "
             "topside flares 46.7 deg out to B/2 at the deck",
        "II": "chine beam = B; a flat keel (half-width 5.5 mm) brings the volume to target",
        "III": "chine beam = B, pure V (no flat keel); the V below the chine already exceeds the "
               "volume, so the tapering bow is lengthened to 53 % of L",
        "IV": "chine beam = B; a flat keel (half-width 5.9 mm) brings the volume to target; the "
              "fins of Model IV are ignored",
    }[model]
    h.metadata.update(
        source="seed 002 (four V-shaped monohulls), Table 1; deadrise from the text of section 3",
        reconstruction=[
            "reconstructed from particulars, not the real lines (Figure 3 is a rendering)",
            "stations span the waterline length LWL; the LOA overhangs are not modelled",
            how,
            f"target: {V_HULL_MASS_KG} kg in fresh water (rho {RHO_FRESH}) at draft T, i.e. "
            f"{V_HULL_MASS_KG / RHO_FRESH:.4e} m^3; reached: {vol:.4e} m^3",
            f"discrepancy: the published Cb (on B, LWL, T) gives Cb*LWL*B*T*rho = 1.90 kg only "
            f"with rho ~ 1024 kg/m^3 (sea water, as Maxsurf's default); in fresh water the "
            f"reconstruction's Cb on B is {vol / (p['LWL'] * p['B'] * p['T']):.4f} vs "
            f"{p['Cb']} published (+2.5 %)",
        ] + (["Model IV has fins (seed 002 section 3): not modelled"] if model == "IV" else []),
        published={k: p[k] for k in ("LOA", "LWL", "T", "B", "D", "Cb", "deadrise")}
        | {"displacement_kg": V_HULL_MASS_KG},
        KG_m=None,
        loading_conditions=[
            {"name": "full load (Table 1)", "displacement_kg": V_HULL_MASS_KG, "KG_m": None,
             "LCG_m": None, "water": "fresh", "note": "KG not published; floats at T by construction"},
        ],
    )
    h.metadata["particulars"]["Cb_on_B"] = vol / (p["LWL"] * p["B"] * p["T"])
    return h


#: Seed 001 Table 1-2 (full scale) and the tuned flare of the reconstruction.
CONTAINERSHIP = dict(LBP=275.0, B=30.0, D=21.65, T_design=10.3, T_scantling=12.5, Cb=0.569,
                     LCG_from_midship=-7.213, KG=(13.678, 14.996), GM=(1.926, 0.275),
                     roll_period=(19.05, 40.1), kxx_over_B=(0.38, 0.37),
                     Cm=0.975, Cwp=0.853, flare=43.8455)


def _roll_period_check(gm: float, kxx: float, published: float) -> dict:
    """Undamped roll period without added inertia, T = 2 pi kxx / sqrt(g GM), vs the published one."""
    t0 = dry_roll_period_s(gm, kxx)
    k_eff = published * math.sqrt(G * gm) / (2.0 * math.pi)
    return {"GM_m": gm, "kxx_m": kxx, "period_dry_s": round(t0, 3), "period_published_s": published,
            "kxx_effective_m": round(k_eff, 3),
            "added_inertia_fraction": round((k_eff / kxx) ** 2 - 1.0, 3),
            "GM_for_published_period_without_added_inertia_m": round(
                (2.0 * math.pi * kxx / published) ** 2 / G, 4)}


def containership() -> Hull:
    """275 m pod-driven containership of seed 001 Tables 1-2, round bilge with end flare."""
    c = CONTAINERSHIP
    L, B, D, T, Ts = c["LBP"], c["B"], c["D"], c["T_design"], c["T_scantling"]
    lcg_mid = c["LCG_from_midship"]
    h = round_bilge(length_m=L, breadth_m=B, draft_m=T, depth_m=D, Cb=c["Cb"], Cm=c["Cm"],
                    Cwp=c["Cwp"], lcb_frac=lcg_mid / L, n_stations=41, flare_deg=c["flare"],
                    name="275 m containership (reconstructed)")
    (kg_d, kg_s), (gm_d, gm_s) = c["KG"], c["GM"]
    (tp_d, tp_s), (kx_d, kx_s) = c["roll_period"], c["kxx_over_B"]
    vol_d = c["Cb"] * L * B * T
    h.metadata.update(
        source="seed 001 (parametric rolling of pod-driven ships), Tables 1 and 2 (FASTPOD containership)",
        reconstruction=[
            "reconstructed from particulars, not the real lines (Figure 7 is a picture)",
            "matched: LBP 275 m, B 30.0 m (maximum breadth, never exceeded), D 21.65 m, design "
            "draft 10.3 m, Cb 0.569, LCB = LCG = 7.213 m aft of midship (even keel at design draft)",
            f"volume: the displacement follows Cb, V = Cb L B T = {vol_d:.0f} m^3 at 10.3 m; "
            "Table 1's '10,725 m^3' (model 4.075) disagrees with it and is not used",
            "assumed: Cm 0.975 (not published); Cwp 0.853 chosen so that KM at 10.3 m equals "
            f"KG + GM = {kg_d} + {gm_d} = {kg_d + gm_d:.3f} m of Table 2",
            f"flare above the design waterline (round_bilge flare_deg): zero at midship growing "
            f"linearly to {c['flare']} deg at both ends, breadth capped at B; the angle was solved "
            f"(brentq) so that KM at the scantling draft 12.5 m equals KG + GM = {kg_s} + {gm_s} = "
            f"{kg_s + gm_s:.3f} m of Table 2 (wall-sided, KM there was 14.58 m and GM -0.41 m); "
            "the flare leaves everything below 10.3 m unchanged",
            "not matched: at 12.5 m the LCB is 132.07 m from the AP, 1.79 m forward of the "
            "published LCG (130.29 m), so with that LCG the hull floats 0.17 deg by the stern "
            "(12.91 m aft / 12.09 m forward) instead of even keel as Table 1 gives; GM there "
            "0.273 m instead of 0.275 m (the symmetric waterline puts the LCF at midship; the real "
            "hull's LCF is further aft)",
            "roll periods (not tuned): T = 2 pi kxx / sqrt(g GM) without added inertia gives "
            f"{_roll_period_check(gm_d, kx_d * B, tp_d)['period_dry_s']:.2f} s at design "
            f"(published {tp_d} s: consistent with ~34 % added roll inertia) and "
            f"{_roll_period_check(gm_s, kx_s * B, tp_s)['period_dry_s']:.2f} s at scantling "
            f"(published {tp_s} s is shorter, which added inertia cannot explain: it implies "
            "GM about 0.31 m with kxx = 0.37 B, or kxx about 0.35 B with GM 0.275 m); see "
            "metadata['roll_period_check']",
        ],
        published={"LBP_m": L, "B_m": B, "D_m": D, "draft_design_m": T, "draft_scantling_m": Ts,
                   "Cb": c["Cb"], "volume_table_m3": 10725.0, "LCG_from_midship_m": lcg_mid,
                   "model_scale": 51.3, "KG_m": {"design": kg_d, "scantling": kg_s},
                   "GM_m": {"design": gm_d, "scantling": gm_s},
                   "KM_m": {"design": kg_d + gm_d, "scantling": kg_s + gm_s},
                   "roll_period_s": {"design": tp_d, "scantling": tp_s},
                   "kxx_over_B": {"design": kx_d, "scantling": kx_s}},
        roll_period_check={"design": _roll_period_check(gm_d, kx_d * B, tp_d),
                           "scantling": _roll_period_check(gm_s, kx_s * B, tp_s),
                           "formula": "T = 2 pi kxx / sqrt(g GM), g = 9.80665 m/s^2, no added inertia"},
        KG_m=kg_d,
        loading_conditions=[
            {"name": "design", "draft_m": T, "KG_m": kg_d, "LCG_m": L / 2 + lcg_mid,
             "kxx_m": kx_d * B, "water": "sea",
             "note": f"Table 2: KG {kg_d} m, GM {gm_d} m, roll period {tp_d} s, kxx/B {kx_d}; "
                     "LCG 7.213 m aft of midship (Table 1)"},
            {"name": "scantling", "draft_m": Ts, "KG_m": kg_s, "LCG_m": L / 2 + lcg_mid,
             "kxx_m": kx_s * B, "water": "sea",
             "note": f"Table 2: KG {kg_s} m, GM {gm_s} m, roll period {tp_s} s, kxx/B {kx_s}; "
                     "LCG 7.213 m aft of midship (Table 1); trims 0.17 deg by the stern on "
                     "this reconstruction (see reconstruction)"},
        ],
    )
    return h


KVLCC2 = dict(Lpp=320.0, B=58.0, D=30.0, T=20.8, volume=312653.0, Cm=0.9954, lcb_frac=0.0348, Cwp=0.895,
              KG=18.6, GM=5.73, kxx=23.2, rho=1000.0, scale=68.0)


def kvlcc2() -> Hull:
    """KVLCC2 tanker reconstructed from the particulars of the SSPA roll-decay tests
    (examples/kvlcc2, from the SSPA model_test_parameters.csv): round bilge, no flare."""
    c = KVLCC2
    cb = c["volume"] / (c["Lpp"] * c["B"] * c["T"])
    h = round_bilge(length_m=c["Lpp"], breadth_m=c["B"], draft_m=c["T"], depth_m=c["D"], Cb=cb, Cm=c["Cm"],
                    Cwp=c["Cwp"], lcb_frac=c["lcb_frac"], n_stations=41, name="KVLCC2 (from particulars)")
    km = hydrostatics(h, c["T"], 0.0, KG_m=c["KG"], rho=c["rho"]).gmt_m + c["KG"]
    kg = round(km - c["GM"], 3)
    h.metadata.update(
        source="SSPA KVLCC2 roll-decay model tests 2018 (M. Alexandersson, MIT licence), model_test_parameters.csv",
        reconstruction=[
            "reconstructed from particulars, not the KVLCC2 lines",
            f"matched: Lpp 320 m, B 58 m, T 20.8 m even keel, volume 312 653 m^3 (Cb {cb:.4f}), Cm 0.9954, "
            "LCB 3.48 % Lpp forward of midship (the KVLCC2 value)",
            "assumed: D 30 m; Cwp 0.895, the smallest value the round-bilge form reaches with this Cb and LCB",
            f"KM of the reconstruction is {km:.3f} m against KG + GM = 18.6 + 5.73 = 24.33 m of the tests: the "
            f"loading below uses KG {kg} m so that GM is the measured 5.73 m (the tests' GM comes from the model's "
            "inclining; the lines' KM is what we cannot reproduce)",
        ],
        published={"Lpp_m": c["Lpp"], "B_m": c["B"], "T_m": c["T"], "volume_m3": c["volume"], "Cm": c["Cm"],
                   "KG_m": c["KG"], "GM_m": c["GM"], "kxx_m": c["kxx"], "rho_kgm3": c["rho"], "scale": c["scale"]},
        KG_m=kg,
        loading_conditions=[
            {"name": "roll-decay tests", "draft_m": c["T"], "KG_m": kg, "kxx_m": c["kxx"], "water": "fresh",
             "note": "GM 5.73 m and kxx 23.2 m as tested (SSPA 2018, water density 1000 kg/m^3)"},
        ],
    )
    return h


def _analytic_demo(h: Hull, source: str, condition: str, draft: float, kg: float, kxx: float, kyy: float,
                   water: str, note: str) -> Hull:
    """``h`` with its one loading condition at ``draft`` (LCG = LCB) recorded in the metadata."""
    h.metadata.update(source=source, loading_conditions=[
        {"name": condition, "draft_m": draft, "KG_m": kg, "LCG_m": None, "kxx_m": kxx, "kyy_m": kyy,
         "water": water, "note": note}])
    return h


def box_barge() -> Hull:
    """Box barge 20 x 6 x 3 m at 1.5 m draft: analytic reference (KB = T/2, BM = B^2/12T)."""
    h = box(20.0, 6.0, 3.0, n_stations=21, draft_m=1.5, name="Box barge 20 x 6 x 3 m")
    h.metadata["KG_m"] = 2.0
    return _analytic_demo(h, "analytic", "half depth", 1.5, 2.0, 2.1, 5.0, "sea",
                          "GM = 0.75 + 2 - 2 = 0.75 m; kxx 0.35 B, kyy 0.25 L assumed")


def wigley_demo() -> Hull:
    """ITTC-proportion Wigley hull L/B = 10, L/T = 16 (V = 4/9 LBT)."""
    h = wigley(4.0, 0.4, 0.25, 0.4, name="Wigley 4 m")
    h.metadata["KG_m"] = 0.15
    return _analytic_demo(h, "analytic (Wigley parabolic hull)", "design", 0.25, 0.15, 0.14, 1.0, "fresh",
                          "KG, kxx (0.35 B) and kyy (0.25 L) assumed")


def wigley_i_demo() -> Hull:
    """Journée's Wigley I seakeeping model (TU Delft report 909, 1992): L 3 m, B 0.3 m, T 0.1875 m."""
    return _analytic_demo(wigley1(name="Wigley I (Journee 1992)"), "Journee (1992), TU Delft report 909, Wigley I",
                          "model test", 0.1875, 0.17, 0.105, 0.75, "fresh",
                          "kyy 0.25 L; KG and kxx assumed (not read from the report)")


def demo_hulls() -> list[Hull]:
    """All demo hulls: TC-60, V-hulls I-IV, 275 m containership, box barge, Wigleys, KVLCC2."""
    return [tc60(), *(v_hull(m) for m in V_HULLS), containership(), box_barge(), wigley_demo(),
            wigley_i_demo(), kvlcc2()]
