"""Turning and zig-zag measures from a run, and the IMO manoeuvrability rows (MSC.137(76),
Standards for ship manoeuvrability, 2002, with MSC/Circ.1053 for the test conditions).

Turning (ITTC 7.5-04-02-01 definitions): advance is the distance the midship travels along the
approach heading from the rudder execute until the heading has changed by 90°, transfer the
distance sideways at that moment, tactical diameter the sideways distance when it has changed by
180°; the steady turning diameter is 2U/r once the turn has settled. Zig-zag: the overshoot is
how far the heading goes beyond the switching heading after each rudder reversal.
"""

from __future__ import annotations

import numpy as np

from .manoeuvres import Run


def _crossing(values: np.ndarray, level: float) -> float | None:
    """The fractional index where ``values`` first reaches ``level`` (linear between samples)."""
    hit = np.nonzero(values >= level)[0]
    if not len(hit):
        return None
    i = int(hit[0])
    if i == 0:
        return 0.0
    a, b = values[i - 1], values[i]
    return i - 1 + (level - a) / (b - a) if b != a else float(i)


def _at(series: np.ndarray, index: float) -> float:
    return float(np.interp(index, np.arange(len(series)), series))


def crossing_time(t: np.ndarray, values: np.ndarray, level: float) -> float | None:
    """The time at which ``values`` first reaches ``level`` (linear between samples); None if never."""
    i = _crossing(values, level)
    return None if i is None else _at(t, i)


def turning(run: Run, L_m: float) -> dict:
    """Advance, transfer, tactical diameter and steady diameter [m] and over L, the speed loss
    (steady speed / approach speed); None with a reason when the turn did not get that far."""
    sign = 1.0 if run.psi_deg[-1] >= 0 else -1.0  # a port turn is measured as its mirror
    psi, y = sign * run.psi_deg, sign * run.y_m
    out: dict = {"direction": "starboard" if sign > 0 else "port", "notes": []}
    i90, i180 = _crossing(psi, 90.0), _crossing(psi, 180.0)
    out["advance_m"] = _at(run.x_m, i90) if i90 is not None else None
    out["transfer_m"] = _at(y, i90) if i90 is not None else None
    out["tactical_diameter_m"] = _at(y, i180) if i180 is not None else None
    if i180 is None:
        out["notes"].append(f"the heading changed by only {psi.max():.0f}°: run longer for the tactical diameter")
    U = np.hypot(run.u_mps, run.v_mps)
    settled = psi >= (psi[-1] - 90.0) if psi[-1] >= 270.0 else None
    if settled is not None and abs(run.r_degps[-1]) > 0:
        r = np.radians(np.abs(run.r_degps[settled]))
        out["steady_diameter_m"] = float(np.mean(2.0 * U[settled] / r))
        out["steady_speed_mps"] = float(np.mean(U[settled]))
        out["speed_loss"] = float(out["steady_speed_mps"] / U[0])
        out["steady_yaw_rate_degps"] = float(np.mean(np.abs(run.r_degps[settled])))
        out["drift_angle_deg"] = float(np.mean(np.degrees(np.arctan2(-sign * run.v_mps[settled], run.u_mps[settled]))))
    else:
        out.update(steady_diameter_m=None, steady_speed_mps=None, speed_loss=None, steady_yaw_rate_degps=None,
                   drift_angle_deg=None)
        out["notes"].append("the turn did not reach 270°: no steady turning values (run longer)")
    for key in ("advance", "transfer", "tactical_diameter", "steady_diameter"):
        v = out[f"{key}_m"]
        out[f"{key}_L"] = v / L_m if v is not None else None
    return out


def zigzag(run: Run, switch_deg: float) -> dict:
    """Overshoot angles [deg] after each rudder reversal (first, second, …), the times the
    heading reached each switching value, and the period [s] between every second reversal."""
    t, psi = run.time_s, run.psi_deg
    switches = list(run.switches_s)
    overshoots, times = [], []
    first = 1.0 if switches and np.interp(switches[0], t, psi) >= 0 else -1.0  # the first swing's side
    for k, ts in enumerate(switches):
        end = switches[k + 1] if k + 1 < len(switches) else None
        if end is None:
            break  # the heading may still be swinging: an overshoot is known only at the next reversal
        window = (t >= ts) & (t <= end)
        side = first if k % 2 == 0 else -first
        beyond = psi[window].max() - switch_deg if side > 0 else -psi[window].min() - switch_deg
        overshoots.append(float(beyond))
        times.append(float(ts))
    period = float(np.mean(np.diff(switches[::2]))) if len(switches) >= 3 else None
    first_reach = switches[0] if switches else None
    return {"overshoots_deg": overshoots, "switch_times_s": [float(x) for x in switches], "period_s": period,
            "time_to_first_switch_s": first_reach,
            "notes": [] if len(overshoots) >= 2 else ["fewer than two overshoots: run the zig-zag longer"]}


def initial_turning(run: Run, L_m: float, heading_deg: float = 10.0) -> float | None:
    """Distance run along the track [m] until the heading has changed by ``heading_deg`` (IMO's
    initial turning ability: with 10° rudder, at most 2.5 L by a 10° change)."""
    i = _crossing(np.abs(run.psi_deg), heading_deg)
    if i is None:
        return None
    step = np.hypot(np.diff(run.x_m), np.diff(run.y_m))
    track = np.r_[0.0, np.cumsum(step)]
    return _at(track, i)


def overshoot_limits(L_m: float, U_mps: float) -> dict:
    """The IMO limits [deg] on the 10°/10° first and second and the 20°/20° first overshoot,
    which depend on L/V [s] (MSC.137(76) 5.4)."""
    lv = L_m / U_mps
    first = 10.0 if lv < 10 else 20.0 if lv >= 30 else 5.0 + 0.5 * lv
    second = 25.0 if lv < 10 else 40.0 if lv >= 30 else 17.5 + 0.75 * lv
    return {"L_over_V_s": lv, "zigzag10_first": first, "zigzag10_second": second, "zigzag20_first": 25.0}


def imo_rows(L_m: float, U_mps: float, turning_35: dict | None, zz10: dict | None, zz20: dict | None,
             initial_turning_m: float | None) -> list[dict]:
    """Every MSC.137(76) criterion as a row {id, title, value, limit, unit, passed, note}; a row
    whose manoeuvre was not run has value and passed None with the reason."""
    lim = overshoot_limits(L_m, U_mps)

    def row(rid: str, title: str, value: float | None, limit: float, unit: str, why_none: str) -> dict:
        passed = None if value is None else bool(value <= limit + 1e-9)
        return {"id": rid, "title": title, "value": value, "limit": limit, "unit": unit, "passed": passed,
                "note": why_none if value is None else ""}

    t = turning_35 or {}
    os10 = (zz10 or {}).get("overshoots_deg") or []
    os20 = (zz20 or {}).get("overshoots_deg") or []
    return [
        row("advance", "Turning ability: advance (35° rudder)", t.get("advance_L"), 4.5, "L",
            "needs a turning circle at the maximum rudder"),
        row("tactical_diameter", "Turning ability: tactical diameter (35° rudder)", t.get("tactical_diameter_L"), 5.0,
            "L", "needs a turning circle through 180°"),
        row("initial_turning", "Initial turning: track reach at 10° heading change (10° rudder)",
            initial_turning_m / L_m if initial_turning_m is not None else None, 2.5, "L", "needs a 10°/10° zig-zag"),
        row("zigzag10_first", "Yaw checking: 10°/10° first overshoot", os10[0] if os10 else None,
            lim["zigzag10_first"], "deg", "needs a 10°/10° zig-zag"),
        row("zigzag10_second", "Yaw checking: 10°/10° second overshoot", os10[1] if len(os10) > 1 else None,
            lim["zigzag10_second"], "deg", "needs a 10°/10° zig-zag with two overshoots"),
        row("zigzag20_first", "Yaw checking: 20°/20° first overshoot", os20[0] if os20 else None,
            lim["zigzag20_first"], "deg", "needs a 20°/20° zig-zag"),
        {"id": "stopping", "title": "Stopping ability: track reach (full astern)", "value": None, "limit": 15.0,
         "unit": "L", "passed": None,
         "note": "not evaluated: the MMG standard method has no astern-propeller (four-quadrant) model"},
    ]


#: IS Code 2008 Part A 3.1.2.4 (passenger ships): the heel on account of turning at most 10°.
TURNING_HEEL_LIMIT_DEG = 10.0
G = 9.80665


def turning_heel(turn: dict, mass_kg: float, KG_m: float, d_m: float, GM_m: float, L_wl_m: float,
                 U0_mps: float) -> dict:
    """The heel in the steady turn, quasi-static: the centrifugal force m U r at G against the
    hull's side force at half draft makes the moment m U r (KG - d/2), held by W GM sin φ; beside it
    the IS Code 2008 A 3.1.2.4 estimate M_R = 0.200 (V0²/L_WL) Δ (KG - d/2) at the approach speed.
    Heel to the turn's outside; small angles (GM upright)."""
    out = {"limit_deg": TURNING_HEEL_LIMIT_DEG, "GM_m": float(GM_m), "lever_m": float(KG_m - d_m / 2),
           "note": "quasi-static (GM upright, no roll dynamics); the IS Code limit applies to passenger ships"}
    W = mass_kg * G
    is_code = 0.200 * U0_mps**2 / L_wl_m * mass_kg * (KG_m - d_m / 2)
    out["is_code_moment_Nm"] = is_code
    out["is_code_heel_deg"] = _heel(is_code, W, GM_m)
    U, r = turn.get("steady_speed_mps"), turn.get("steady_yaw_rate_degps")
    if U is None or r is None:
        out.update(moment_Nm=None, heel_deg=None, passed=None)
        return out
    moment = mass_kg * U * np.radians(r) * (KG_m - d_m / 2)
    out.update(moment_Nm=float(moment), heel_deg=_heel(moment, W, GM_m))
    out["passed"] = None if out["heel_deg"] is None else bool(abs(out["heel_deg"]) <= TURNING_HEEL_LIMIT_DEG)
    return out


def _heel(moment: float, weight: float, gm: float) -> float | None:
    """asin(M / (W GM)) [deg]; None when GM is not positive or the moment capsizes the ship."""
    if not gm > 0 or abs(moment) > weight * gm:
        return None
    return float(np.degrees(np.arcsin(moment / (weight * gm))))
