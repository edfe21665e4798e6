"""Seed 002's design comparison, ready-made: Models I–IV at the paper's displacement, speed and
sea, and the paper's published values (Tables 3 and 4 and the text of its sections 4.1–4.2) to
set beside hullab's, each difference explained.

Units: the paper's values are converted to the comparison rows' units (5.36 cm -> 0.0536 m); the
published figure and unit stay beside them.
"""

from __future__ import annotations

MODELS = ("I", "II", "III", "IV")
HULL_NAMES = {m: f"V-hull Model {m} (reconstructed)" for m in MODELS}

#: The paper's conditions (Table 1 displacement 1.90 kg in fresh water, the lake sea of Table 2,
#: Fr 1.0 of Table 4's resistance, the three headings of its figures). KG is not published.
ASSUMED_KG_M = 0.045
NAME = "Seed 002: Models I–IV (Tables 3–5)"


def params(hull_ids: list[int]) -> dict:
    """The comparison request for the four demo hulls (in Model I..IV order)."""
    return {"name": NAME, "hull_ids": list(hull_ids),
            "loading": {"displacement_kg": 1.90, "KG_m": ASSUMED_KG_M}, "water": "fresh",
            "froude_number": 1.0, "sea": {"spectrum": "jonswap", "Hs_m": 0.100, "Tp_s": 9.967},
            "wave_amplitude_m": 0.05, "headings_deg": [90.0, 135.0, 180.0],
            "deck_points": [{"label": "bow", "x_frac": 0.9}, {"label": "midship", "x_frac": 0.5}],
            # Table 5: resistance is the specific criterion (battery-limited race), stability and
            # seakeeping the general ones
            "weights": {"stability": 1.0, "resistance": 2.0, "seakeeping": 1.0}}


_COMMON = ("hullab's hulls are reconstructed from the particulars of Table 1, not the real lines (its "
           "Figure 3 is a rendering); Model IV's fins are not modelled")
_KG = (f"KG is not published: hullab assumes {ASSUMED_KG_M} m for every model; GZ depends on it "
       "directly (GZ = KN - KG sin(phi))")

#: row id -> (published values I..IV, published unit, factor to the row's unit, where, why ours differ)
PAPER: dict[str, tuple[tuple[float, ...], str, float, str, str]] = {
    "gz.area_0_vanishing": ((303.2, 144.6, 47.8, 181.7), "cm·deg", 1.0, "Table 4, 'Area under GZ curve'",
                            f"{_KG}; {_COMMON}; the paper's large-angle curves include room definitions "
                            "and deck geometry hullab does not have"),
    "gz.gz_max": ((5.36, 2.74, 0.98, 3.05), "cm", 0.01, "Table 4 and section 4.1", f"{_KG}; {_COMMON}"),
    "gz.angle_gz_max": ((41.0, 38.2, 34.5, 44.5), "deg", 1.0, "section 4.1 text",
                        f"{_KG}; {_COMMON}: the reconstructed topsides (flare of Model I) move the deck edge"),
    "gz.angle_vanishing": ((92.7, 83.6, 80.0, 96.4), "deg", 1.0, "Table 4", f"{_KG}; {_COMMON}"),
    "resistance.resistance": ((3.34, 3.51, 4.13, 3.50), "N", 1.0,
                              "Table 4 (Maxsurf; Table 3 analytical: 3.26, 3.42, 4.01, 3.41 N)",
                              "both use Savitsky's method, but with deadrise 40–55°, outside its 10–30° data, and "
                              "a wetted length beyond its range: an extrapolation (see the warnings); "
                              "hullab derives chine beam, deadrise and LCG from the reconstructed hull"),
    "resistance.delivered_power": ((11.97, 12.43, 13.79, 12.54), "W", 1.0, "section 4.2 text ('required power')",
                                   "the paper's power is R·V over an efficiency of about 0.7 (3.34 N × 2.51 m/s "
                                   "/ 11.97 W = 0.70); hullab's delivered power uses 0.70 too"),
    "rao.heave_peak": ((1.95, 1.98, 3.62, 2.31), "'rad/s' (as printed)", 1.0, "Table 4, 'Max heaving (rad/s)'",
                       "the printed unit cannot be a heave RAO's (m/m) nor a frequency (the heave resonance of "
                       "a 0.64 m model lies near 12 rad/s): read as the peak heave RAO [m/m]; hullab's "
                       "strip theory at Fr 1.0 is outside its low-speed validity (see the warnings)"),
    "rao.roll_peak": ((6.63, 6.64, 6.61, 6.52), "'rad/s' (as printed)", 1.0, "Table 4, 'Max rolling (rad/s)'",
                      "the printed unit is unclear: read as the peak roll RAO per wave slope [deg/deg]; roll "
                      "depends on the unpublished KG and kxx (hullab assumes 0.40 B) and on roll damping "
                      "(Ikeda in hullab, unknown in Maxsurf)"),
}
#: The paper's verdict (section 5, conclusion 4): Model I is chosen.
PAPER_WINNER = "I"


def reference(rows: list[dict], hull_models: dict[int, str]) -> dict:
    """The paper's values beside the comparison's rows, for the hulls recognised as Models I-IV
    (``hull_models``: hull id -> model)."""
    by_row = {r["criterion"]: r for r in rows}
    out = []
    for row_id, (values, unit, factor, where, why) in PAPER.items():
        ours = by_row.get(row_id, {}).get("values") or {}
        paper = {str(h): values[MODELS.index(m)] * factor for h, m in hull_models.items()}
        out.append({"criterion": row_id, "paper": paper, "published": {str(h): f"{values[MODELS.index(m)]:g} {unit}"
                                                                        for h, m in hull_models.items()},
                    "ours": {h: ours.get(h) for h in paper}, "source": where, "difference": why})
    winner = next((h for h, m in hull_models.items() if m == PAPER_WINNER), None)
    return {"source": "seed 002: four V-shaped monohulls, Tables 3-5", "rows": out, "paper_winner": winner,
            "notes": [_COMMON, _KG, "the paper ranks by Table 5's preferences without numeric weights; hullab's "
                      "weights (stability 1, resistance 2, seakeeping 1) encode its 'resistance prioritised'"]}


def models_of(hulls: list[dict]) -> dict[int, str]:
    """Hull id -> Model I..IV for the compared hulls that are the demo V-hulls (by name)."""
    names = {v: k for k, v in HULL_NAMES.items()}
    return {h["hull_id"]: names[h["name"]] for h in hulls if h.get("name") in names}
