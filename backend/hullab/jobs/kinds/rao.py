"""Job kind ``rao``: heave, pitch and roll RAOs over wave frequency, for several speeds and
headings (issue 4 REST contract).

Engines: ``"strip"`` (default) -- Salvesen-Tuck-Faltinsen strip theory for coupled heave and
pitch (:func:`hullab.physics.seakeeping.strip_theory.heave_pitch_raos`) at any speed and
heading, roll from :mod:`hullab.physics.seakeeping.roll` (sway-roll with Ikeda damping linearised
at ``wave_amplitude_m``), both through :func:`hullab.physics.seakeeping.strip_raos.strip_raos`; ``"bem"`` -- Capytaine (the optional
``bem`` extra), zero speed only, inviscid roll.

Conventions of the result (``conventions``): time factor exp(i omega_e t); phases in degrees
relative to the wave crest at the centre of gravity, lead positive; heave up + per wave
amplitude [m/m]; pitch bow-down + (STF, Capytaine) and roll starboard-down + (hullab heel sign),
both per wave slope k zeta_a with k = omega^2/g (deep water). The BEM engine's exp(-i omega t)
phases, referenced by Capytaine to the hull origin, are converted to the same reference.
"""

from __future__ import annotations

import csv
import importlib.util
import io
import math

import numpy as np

from hullab.contracts.params.rao import RAOParams
from hullab.physics.constants import G
from hullab.physics.equilibrium import float_upright
from hullab.physics.loading import Loading
from hullab.physics.seakeeping.strip_raos import strip_raos
from hullab.physics.seakeeping.strip_theory import SectionTable

from ...contracts.bilge_keels import bilge_keels_of
from ...contracts.loading import floating_problems
from ...contracts.results.seakeeping import RAOResult
from ..registry import JobContext, JobKind, register

BEM_HINT = "engine 'bem' needs Capytaine, which is not installed: pip install 'hullab[bem]'"


def bem_available() -> bool:
    return importlib.util.find_spec("capytaine") is not None


def check(p: RAOParams, hulls: dict) -> list[tuple[str, str]]:
    """Submit-time check: the loading floats the hull; Capytaine is there for engine 'bem'."""
    problems = floating_problems(hulls[p.hull_id], p.loading.to_loading(p.water))
    if p.engine == "bem" and not bem_available():
        problems.append(("engine", BEM_HINT))
    return problems


def _amp_phase(z: np.ndarray | None) -> tuple[list | None, list | None]:
    if z is None:
        return None, None
    z = np.asarray(z, dtype=complex)
    amp = np.abs(z)
    phase = np.degrees(np.angle(z))
    phase = np.where(amp > 0, phase, np.nan)
    return amp.tolist(), phase.tolist()


def _response(speed, heading, omega_e, heave, pitch, roll, warns) -> dict:
    h, hp = _amp_phase(heave)
    p, pp = _amp_phase(pitch)
    r, rp = _amp_phase(roll)
    return {"speed_mps": float(speed), "heading_deg": float(heading),
            "omega_e_radps": np.asarray(omega_e, dtype=float).tolist(),
            "heave": h, "pitch": p, "roll": r,
            "heave_phase_deg": hp, "pitch_phase_deg": pp, "roll_phase_deg": rp,
            "warnings": list(dict.fromkeys(warns))}


def _bem(hull, loading: Loading, omega: np.ndarray, headings: list[float], progress) -> dict:
    """Capytaine RAOs at zero speed, converted to the strip-theory phase reference, per heading.

    Capytaine sorts its wave directions, so it is called with sorted unique directions in
    [0, 360) and the result is mapped back by value. Frequencies are solved in chunks so that
    progress moves.
    """
    from hullab.physics.seakeeping.bem import bem_raos

    cond = float_upright(hull, loading)
    xg, yg = float(cond.g[0]), float(cond.g[1])
    dirs = sorted({float(h) % 360.0 for h in headings})
    n = omega.size
    chunk = max(1, math.ceil(n / 10))
    parts = []
    for start in range(0, n, chunk):
        progress(start / n, f"BEM: frequencies {start + 1}-{min(n, start + chunk)} of {n}")
        parts.append(bem_raos(hull, loading, omega[start:start + chunk], dirs))
    out = {}
    for h in headings:
        j = dirs.index(float(h) % 360.0)
        beta = math.radians(h)
        k = omega**2 / G
        ref = np.exp(1j * k * (xg * math.cos(beta) + yg * math.sin(beta)))
        modes = {}
        for mode in ("heave", "pitch", "roll"):
            raw = np.concatenate([np.asarray(r.rao[mode])[j] for r in parts])
            modes[mode] = np.conj(raw) * ref  # exp(-i w t) -> exp(i w t), origin -> CG
        out[h] = modes
    return out


def run(p: RAOParams, ctx: JobContext) -> dict:
    hull = ctx.hull(p.hull_id)
    loading = p.loading.to_loading(p.water)
    omega = p.omegas()
    cases = [(u, h) for u in p.speeds_mps for h in p.headings_deg]
    responses = []
    if p.engine == "bem":
        bem = _bem(hull, loading, omega, p.headings_deg, ctx.progress)
        bem_warn = ("BEM roll is inviscid (radiation damping only): it is overpredicted near the "
                    "natural roll frequency; engine 'strip' adds Ikeda's viscous damping")
        for u, h in cases:
            m = bem[h]
            responses.append(_response(u, h, omega, m["heave"], m["pitch"], m["roll"], [bem_warn]))
    else:
        table = SectionTable.for_sweep(hull, loading, omega, p.speeds_mps, p.headings_deg)
        for i, (u, h) in enumerate(cases):
            ctx.progress(i / len(cases), f"speed {u:g} m/s, heading {h:g} deg ({i + 1}/{len(cases)})")
            heave, pitch, roll, omega_e, warns, info = strip_raos(
                hull, loading, omega, u, h, p.wave_amplitude_m, bilge_keels_of(p.bilge_keels), table=table)
            responses.append({**_response(u, h, omega_e, heave, pitch, roll, warns), **info})
    cond = float_upright(hull, loading)
    warnings = sorted({w for r in responses for w in r["warnings"]})
    return {
        "omega_radps": omega.tolist(),
        "wave_length_m": (2 * np.pi * G / omega**2).tolist(),
        "responses": responses,
        "engine": p.engine,
        "wave_amplitude_m": p.wave_amplitude_m,
        "centre_of_gravity_m": [float(v) for v in cond.g],
        "draft_m": float(cond.draft_m),
        "warnings": warnings,
        "units": {"omega_radps": "rad/s", "omega_e_radps": "rad/s", "wave_length_m": "m",
                  "speed_mps": "m/s", "heading_deg": "deg", "heave": "m/m",
                  "pitch": "rad/rad (per wave slope k zeta_a)", "roll": "rad/rad (per wave slope k zeta_a)",
                  "heave_phase_deg": "deg", "pitch_phase_deg": "deg", "roll_phase_deg": "deg"},
        "conventions": CONVENTIONS,
    }


CONVENTIONS = {
    "time": "exp(i omega_e t): a response is Re(A exp(i (omega_e t + phase)))",
    "phase_reference": "the wave crest at the centre of gravity; phase lead positive [deg]",
    "wave": "zeta = zeta_a cos(omega_e t - k (x cos(beta) + y sin(beta))), x, y from the centre of gravity",
    "heading": "beta: direction the waves travel relative to the bow; 180 deg head seas, "
               "90 deg beam seas (waves travelling to port), 0 deg following seas",
    "heave": "up positive, per wave amplitude zeta_a",
    "pitch": "bow down positive (Salvesen-Tuck-Faltinsen, Capytaine; hullab's static trim is "
             "bow-up positive), per wave slope k zeta_a, k = omega^2/g",
    "roll": "starboard down positive (hullab's heel sign), per wave slope k zeta_a",
    "vertical_motion": "s3 = heave + y roll k - x pitch k at (x, y) from the centre of gravity",
    "frequency": "omega_radps is the wave frequency; omega_e_radps = omega - k U cos(beta) the "
                 "encounter frequency (negative when the ship overtakes the waves)",
}


def to_csv(result: dict) -> str:
    """One row per (speed, heading, wave frequency)."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    cols = ["heave", "heave_phase_deg", "pitch", "pitch_phase_deg", "roll", "roll_phase_deg"]
    w.writerow(["speed_mps", "heading_deg", "omega_radps", "omega_e_radps", "wave_length_m", *cols])
    omega = result["omega_radps"]
    lengths = result.get("wave_length_m") or [None] * len(omega)
    for r in result["responses"]:
        for i, om in enumerate(omega):
            row = [r["speed_mps"], r["heading_deg"], om, r["omega_e_radps"][i], lengths[i]]
            row += [r[c][i] if r.get(c) is not None else None for c in cols]
            w.writerow(["" if v is None else v for v in row])
    return out.getvalue()


register(JobKind(name="rao", result_model=RAOResult, title="Heave, pitch and roll RAOs (strip theory or BEM)",
                 params_model=RAOParams, run=run, to_csv=to_csv, check=check))
