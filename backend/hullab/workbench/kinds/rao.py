"""RAO: base model and effects for a measured response amplitude operator ``omega_radps, rao``.

Measured: heave |eta3|/zeta_a [m/m], or pitch / roll |eta|/(k zeta_a) [rad per rad of wave
slope], over the *wave* frequency omega (k = omega^2/g, deep water), for one ``mode``, speed and
heading (180 deg = head seas, 90 deg = beam seas with the waves from starboard).

Base (iteration 0): strip theory with potential damping only, at zero speed and the wave
frequency - heave and pitch by :func:`~hullab.physics.seakeeping.strip_theory.heave_pitch_raos`
(U = 0), roll by sway-roll strip theory :func:`~hullab.physics.seakeeping.roll.roll_rao` with the
Ikeda viscous parts switched off (``viscous=False``: only the sections' wave damping B44). It has
no calibration parameter: a gain or a natural-frequency shift would absorb exactly the
signatures the effects leave (peak height and width, peak position), and the hull, loading and
speed fix everything else.

Effects:

* ``rao.forward_speed`` (no parameter; needs ``speed_mps`` > 0): the same strip theory at the
  stated speed - the encounter frequency w_e = w - k U cos(beta) for the sectional coefficients
  and the equations of motion, STF's U/(i w_e) speed terms in heave and pitch, Ikeda's
  wave-damping speed factor on B44 in roll - plotted against the measured wave frequency.
* ``rao.viscous_roll_damping`` (``viscous_scale``; roll only): adds viscous_scale x Ikeda's
  viscous roll damping - skin friction, eddy making, bilge keels (``conditions.bilge_keels``)
  and, when the forward-speed effect is in the model, hull lift and the friction and eddy speed
  factors - each the linear equivalent at the response's own roll amplitude phi_a = |RAO| k
  zeta_a, found per frequency by a bracketed root search (Illinois) on
  phi_a = |RAO(B_visc(phi_a))| k zeta_a. With sway free the roll RAO with the extra damping is
  RAO_0 Z / (Z + i w_e B_visc), Z = z44 - z24 z42 / z22 the roll impedance with sway eliminated
  (exact for the coupled 2 x 2 system).
* ``rao.roll_added_inertia`` (``a44_scale``; roll only): the strip theory's roll added inertia
  about G times a44_scale, through the same impedance: RAO_0 Z / (Z - w_e^2 (a44_scale - 1) A44).

Everything heavy (the sectional coefficients on one PCHIP table covering the wave and encounter
frequencies, both strip-theory solutions, the roll impedances) is computed once in
:meth:`RAOModel.prepare`; a prediction is then array algebra plus, for viscous damping, ~10-30
evaluations of Ikeda's components.

Conditions: ``mode`` (heave | pitch | roll, required), ``loading`` (``kxx_m`` for roll, ``kyy_m``
for heave and pitch), ``speed_mps`` (0), ``heading_deg`` (180 heave and pitch, 90 roll),
``wave_height_m`` (regular-wave height H, constant over the frequencies; default L/100 with a
warning) or ``wave_steepness`` (H/lambda, constant) - or, per point, the measurement's
``wave_amplitude_m`` column (each run's probe amplitude, :mod:`..regular_waves`) - optional ``bilge_keels`` {``length_m``,
``height_m``, ``x_center_m``}. Regimes: the wave frequency relative to the measured peak
(interior maximum; else the mode's natural frequency): below (< 0.8), resonance (0.8-1.2),
above (> 1.2).
"""

from __future__ import annotations

import math
import warnings as _warnings
from dataclasses import dataclass, field

import numpy as np

from ...physics.constants import G
from ...physics.equilibrium import float_upright
from ...physics.hydrostatics import hydrostatics
from ...physics.roll.ikeda import BilgeKeels, ikeda_components, roll_geometry, wave_speed_factor
from ...physics.seakeeping.roll import _transfer, roll_rao
from ...physics.seakeeping.strip_theory import SectionTable, heave_pitch_raos
from ..catalog import Effect, Parameter
from ..condition_docs import choice_doc, number_doc
from ..metrics import Band
from ..model import KindModel, Measurement
from .roll_decay import loading_from
from ...physics.errors import InputError

MODES = ("heave", "pitch", "roll")
TABLE_POINTS = 40
MIN_ENCOUNTER = 1e-3
ROOT_TOL = 1e-12
ROOT_ITER = 80


@dataclass
class _State:
    """One strip-theory solution at the measured wave frequencies."""

    speed_mps: float
    omega_e: np.ndarray  # signed encounter frequency
    w_abs: np.ndarray  # |w_e|, the frequency of the sectional coefficients
    rao: np.ndarray  # complex: heave per zeta_a, pitch and roll per k zeta_a
    z_roll: np.ndarray | None = None  # roll impedance with sway eliminated [N m/rad]
    a44: np.ndarray | None = None  # strip-theory roll added inertia about G [kg m^2]


@dataclass
class RAOPrep:
    measurement: Measurement
    mode: str
    speed_mps: float
    heading_deg: float
    k: np.ndarray
    wave_amplitude_m: np.ndarray
    states: dict[str, _State]
    natural_frequency_radps: float
    reference_frequency_radps: float
    reference: str
    geom: object = None
    bilge_keels: BilgeKeels | None = None
    warnings: list[str] = field(default_factory=list)


def _number(conditions: dict, key: str, default=None):
    v = conditions.get(key, default)
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError(f"conditions.{key}", "must be a finite number")
    return float(v)


def _bilge_keels(conditions: dict) -> BilgeKeels | None:
    bk = conditions.get("bilge_keels")
    if bk in (None, {}, False):
        return None
    if not isinstance(bk, dict):
        raise InputError("conditions.bilge_keels", "an object {length_m, height_m, x_center_m (optional)}")
    unknown = sorted(set(bk) - {"length_m", "height_m", "x_center_m"})
    if unknown:
        raise InputError(f"conditions.bilge_keels.{unknown[0]}", "unknown field")
    for key in ("length_m", "height_m"):
        if key not in bk:
            raise InputError(f"conditions.bilge_keels.{key}", "required")
    try:
        return BilgeKeels(float(bk["length_m"]), float(bk["height_m"]),
                          None if bk.get("x_center_m") is None else float(bk["x_center_m"]))
    except (TypeError, ValueError) as exc:
        raise ValueError(f"conditions.{exc}" if str(exc).startswith("bilge_keels") else
                         f"conditions.bilge_keels: {exc}") from None


def _smooth_peak(x: np.ndarray, y: np.ndarray, ends: bool = False) -> int | None:
    """Index of the maximum of y (3-point moving average); None if it is at an end (unless
    ``ends``) or there are fewer than 5 points."""
    if y.size < 5:
        return None if not ends else int(np.argmax(y))
    ys = np.convolve(y, np.ones(3) / 3, mode="same")
    ys[0], ys[-1] = y[0], y[-1]
    i = int(np.argmax(ys))
    return i if ends or 0 < i < y.size - 1 else None


class RAOModel(KindModel):
    kind = "rao"
    x_name, y_name, x_unit, y_unit = "omega_radps", "rao", "rad/s", "-"
    base_title = "strip theory with potential damping only (zero speed, at the wave frequency)"
    condition_keys = ("mode", "loading", "speed_mps", "heading_deg", "wave_height_m", "wave_steepness",
                      "bilge_keels")
    condition_docs = {
        "mode": choice_doc(MODES, "the RAO's motion: heave in m/m; pitch and roll as rotation amplitude over the "
                                  "wave slope k zeta_a (heave and pitch need loading.kyy_m, roll loading.kxx_m)",
                           required=True),
        "speed_mps": number_doc("m/s", "forward speed of the test; default 0 (the forward-speed effect needs "
                                       "> 0)", lower=0.0),
        "heading_deg": number_doc("deg", "wave heading: 180 head seas, 90 beam seas (waves from starboard), 0"
                                         " following; default 180 for heave and pitch, 90 for roll (roll "
                                         "needs sin(heading) != 0)", lower=-360.0, upper=360.0),
        "wave_height_m": number_doc("m", "regular-wave height H (crest to trough), the same at every "
                                         "frequency; sets the roll amplitude at which the viscous damping "
                                         "is linearised; default L/100 (a warning says so); or give "
                                         "wave_steepness", lower=0.0, lower_strict=True),
        "wave_steepness": number_doc("-", "regular-wave steepness H/lambda, the same at every frequency (instead "
                                          "of wave_height_m)", lower=0.0, upper=1 / 7, lower_strict=True,
                                     upper_strict=True),
        "bilge_keels": {"type": "object", "required": False,
                        "description": "roll only: a pair of bilge keels {length_m, height_m, x_center_m (optional, "
                                       "hull x)} whose Ikeda damping joins the viscous roll damping effect"},
    }

    # ----------------------------------------------------------------------------- prepare
    def prepare(self, hull, conditions: dict, measurement: Measurement) -> RAOPrep:
        mode = conditions.get("mode")
        if mode not in MODES:
            raise InputError("conditions.mode", "required, one of heave | pitch | roll")
        loading = loading_from(conditions)
        if mode == "roll" and loading.kxx_m is None:
            raise InputError("conditions.loading.kxx_m", "required for roll RAOs (roll radius of gyration, m)")
        if mode != "roll" and loading.kyy_m is None:
            raise InputError("conditions.loading.kyy_m", "required for heave and pitch RAOs (pitch radius of "
                             "gyration, m)")
        speed = _number(conditions, "speed_mps", 0.0)
        if speed < 0:
            raise InputError("conditions.speed_mps", "must be >= 0")
        heading = _number(conditions, "heading_deg", 90.0 if mode == "roll" else 180.0)
        beta = math.radians(heading)
        if mode == "roll" and abs(math.sin(beta)) < 1e-3:
            raise InputError("conditions.heading_deg", "roll is not excited in head or following seas (0 or 180 deg)")
        bk = _bilge_keels(conditions)
        if bk is not None and mode != "roll":
            raise InputError("conditions.bilge_keels", "only used for roll RAOs")
        w = np.asarray(measurement.x, dtype=float)
        y = np.asarray(measurement.y, dtype=float)
        if w.size < 3 or np.any(~np.isfinite(w)) or np.any(w <= 0):
            raise InputError("omega_radps", "need at least 3 positive wave frequencies")
        if np.any(~np.isfinite(y)):
            raise InputError("rao", "amplitudes must be finite numbers")
        warn: list[str] = []
        cond = float_upright(hull, loading)
        T = cond.draft_m
        hs = hydrostatics(hull, T, 0.0, KG_m=loading.KG_fluid_m, rho=loading.rho)
        k = w**2 / G
        steep = _number(conditions, "wave_steepness")
        height = _number(conditions, "wave_height_m")
        if steep is not None and height is not None:
            raise InputError("conditions.wave_steepness", "give wave_height_m or wave_steepness, not both")
        measured = measurement.extra.get("wave_amplitude_m")
        if measured is not None:
            given = "wave_steepness" if steep is not None else "wave_height_m" if height is not None else None
            if given:
                raise InputError(f"conditions.{given}", "the measurement has its own wave_amplitude_m column; "
                                 "drop one of them")
            zeta = np.asarray(measured, dtype=float)
        elif steep is not None:
            if not 0 < steep < 1 / 7:
                raise InputError("conditions.wave_steepness", "H/lambda must lie in (0, 1/7)")
            zeta = 0.5 * steep * 2 * np.pi / k
        else:
            if height is None:
                height = hs.lwl_m / 100.0
                if mode == "roll":
                    warn.append(f"conditions.wave_height_m not given: H = L/100 = {height:.4g} m assumed (the "
                                "viscous roll damping depends on the roll amplitude)")
            if not height > 0:
                raise InputError("conditions.wave_height_m", "must be > 0")
            zeta = np.full(w.shape, 0.5 * height)
        cosb = math.cos(beta)
        we = w - k * speed * cosb
        # one table of sectional coefficients for the wave and the encounter frequencies (and the
        # roll natural-frequency search of roll_rao: 0.4-1.05 sqrt(C44/I44))
        freqs = [w]
        if speed > 0:
            wa = np.abs(we)
            freqs.append(wa[wa > MIN_ENCOUNTER])
        if mode == "roll":
            w0 = math.sqrt(G * hs.gmt_m) / loading.kxx_m if hs.gmt_m and hs.gmt_m > 0 else None
            if w0 is None:
                raise InputError("conditions.loading.KG_m", f"GM = {hs.gmt_m:.4g} m is not positive")
            freqs.append(np.array([0.4 * w0, 1.05 * w0]))
        allf = np.concatenate(freqs)
        with _warnings.catch_warnings(record=True) as caught:
            _warnings.simplefilter("always")
            table = SectionTable(hull, T, float(allf.min()), float(allf.max()), loading.rho, n=TABLE_POINTS)
        warn += sorted({str(c.message) for c in caught})
        geom = roll_geometry(hull, loading) if mode == "roll" else None
        base, wn = _state(hull, loading, mode, w, 0.0, heading, table, geom, warn)
        states = {"base": base}
        if speed > 0 and np.all(np.abs(we) > MIN_ENCOUNTER):
            states["forward"] = _state(hull, loading, mode, w, speed, heading, table, geom, warn)[0]
        elif speed > 0:
            warn.append("the encounter frequency is near zero at some measured frequencies (following seas at "
                        "the wave speed): the forward-speed effect cannot be evaluated there")
        if wn is None:
            wn = _heave_pitch_natural_frequency(mode, table, hs, cond, loading, hull)
        ip = _smooth_peak(w, y)
        if ip is not None:
            ref, why = float(w[ip]), "the measured peak"
        else:
            ref, why = wn, f"the {mode} natural frequency (the measurement has no interior peak)"
        if geom is not None:
            warn += [m for m in geom.warnings if m not in warn]
        return RAOPrep(measurement=measurement, mode=mode, speed_mps=speed, heading_deg=heading, k=k,
                       wave_amplitude_m=zeta, states=states, natural_frequency_radps=wn,
                       reference_frequency_radps=ref, reference=why, geom=geom, bilge_keels=bk,
                       warnings=warn)

    # ------------------------------------------------------------------------ parameters
    def base_parameters(self, prep: RAOPrep) -> list[Parameter]:
        return []

    def effect_parameters(self, prep: RAOPrep, effect_id: str) -> list[Parameter]:
        params = super().effect_parameters(prep, effect_id)
        if effect_id != "rao.roll_added_inertia" or prep.mode != "roll":
            return params
        # The potential-only roll peak is sharp, so the fit of a44_scale from 1 can stall in a
        # local minimum away from the measured peak. Start it where it puts the model's resonance
        # (Re Z = 0) at the measured peak instead - with the encounter-frequency kinematics if the
        # strip theory at speed (with that scale) matches the data better than at zero speed.
        p = params[0]
        y = prep.measurement.y
        ip = _smooth_peak(prep.measurement.x, y, ends=True)
        span = p.upper - p.lower
        best = None
        for key in ("base", "forward"):
            st = prep.states.get(key)
            if st is None or not st.a44[ip] > 0:
                continue
            guess = 1.0 + st.z_roll.real[ip] / (st.w_abs[ip] ** 2 * st.a44[ip])
            guess = float(min(max(guess, p.lower + 0.01 * span), p.upper - 0.01 * span))
            effects = ("rao.roll_added_inertia",) + (("rao.forward_speed",) if key == "forward" else ())
            rss = float(np.sum((self.predict(prep, effects, {p.name: guess}) - y) ** 2))
            if best is None or rss < best[1]:
                best = (guess, rss)
        if best is None:
            return params
        return [Parameter(p.name, p.unit, p.lower, p.upper, best[0], p.description)]

    def applicable(self, prep: RAOPrep, effect: Effect) -> tuple[bool, str]:
        if effect.id in ("rao.viscous_roll_damping", "rao.roll_added_inertia") and prep.mode != "roll":
            return False, f"{effect.title.lower()} applies to roll RAOs (conditions.mode = roll)"
        if effect.id == "rao.forward_speed":
            if prep.speed_mps <= 0:
                return False, "the forward-speed terms need conditions.speed_mps > 0"
            if "forward" not in prep.states:
                return False, "the encounter frequency is near zero at some measured frequencies"
        return True, ""

    # --------------------------------------------------------------------------- predict
    def predict(self, prep: RAOPrep, effects: tuple[str, ...], values: dict[str, float]) -> np.ndarray:
        state = prep.states["forward" if "rao.forward_speed" in effects else "base"]
        r = state.rao
        if prep.mode != "roll":
            return np.abs(r)
        Z = state.z_roll
        if "rao.roll_added_inertia" in effects:  # A44 -> a44_scale A44: only z44 changes
            Z_new = Z - state.w_abs**2 * (float(values["a44_scale"]) - 1.0) * state.a44
            r, Z = r * Z / Z_new, Z_new
        if "rao.viscous_roll_damping" in effects:
            r = _with_viscous(prep, state, r, Z, float(values["viscous_scale"]))
        return np.abs(r)

    def regime_variable(self, prep: RAOPrep):
        ratio = prep.measurement.x / prep.reference_frequency_radps
        bands = [Band("below resonance (< 0.8 w_ref)", 0.0, 0.8), Band("resonance (0.8-1.2 w_ref)", 0.8, 1.2),
                 Band("above resonance (> 1.2 w_ref)", 1.2, math.inf)]
        name = f"wave frequency / w_ref, w_ref = {prep.reference_frequency_radps:.4g} rad/s ({prep.reference}) [-]"
        return ratio, bands, name

    def extra_metrics(self, prep: RAOPrep, yhat: np.ndarray) -> dict:
        w, y = prep.measurement.x, prep.measurement.y
        yhat = np.asarray(yhat, dtype=float)
        out = {"peak_amplitude_error_percent": None, "peak_frequency_error_percent": None,
               "natural_frequency_radps": prep.natural_frequency_radps,
               "reference_frequency_radps": prep.reference_frequency_radps}
        ip, im = _smooth_peak(w, y), _smooth_peak(w, yhat)
        if ip is not None and np.all(np.isfinite(yhat)):
            out["peak_amplitude_error_percent"] = float(100 * (yhat.max() / y[ip] - 1))
            if im is not None:
                out["peak_frequency_error_percent"] = float(100 * (w[im] / w[ip] - 1))
        return out


def _state(hull, loading, mode, w, speed, heading, table, geom, warn) -> tuple[_State, float | None]:
    k = w**2 / G
    we = w - k * speed * math.cos(math.radians(heading))
    wa = np.abs(we)
    if mode != "roll":
        r = heave_pitch_raos(hull, loading, w, speed, heading, table=table)
        warn += [m for m in r.warnings if m not in warn]
        return _State(speed, we, wa, np.asarray(r.heave if mode == "heave" else r.pitch, dtype=complex)), None
    r = roll_rao(hull, loading, w, speed, heading, viscous=False, table=table)
    warn += [m for m in r.warnings if m not in warn and not m.startswith("Ikeda validity")]
    sec = table.at(wa)
    a44, b44, a24, b24, a42, b42 = _transfer(sec, geom.KG_m - geom.draft_m)

    def integ(f):
        return np.trapezoid(f, geom.x_m, axis=0)

    m = geom.mass_kg
    I44 = m * loading.kxx_m**2
    C44 = geom.rho * G * geom.volume_m3 * geom.gm_m
    B44 = integ(b44) * wave_speed_factor(wa, speed, geom.draft_m)
    z22 = -wa**2 * (m + integ(sec.a22)) + 1j * wa * integ(sec.b22)
    z24 = -wa**2 * integ(a24) + 1j * wa * integ(b24)
    z42 = -wa**2 * integ(a42) + 1j * wa * integ(b42)
    z44 = -wa**2 * (I44 + integ(a44)) + 1j * wa * B44 + C44
    return (_State(speed, we, wa, np.asarray(r.roll, dtype=complex), z44 - z24 * z42 / z22, integ(a44)),
            float(r.natural_frequency_radps))


def _heave_pitch_natural_frequency(mode, table, hs, cond, loading, hull) -> float:
    """Undamped natural frequency of heave (C33/(m + A33)) or pitch (C55/(I55 + A55)) at zero speed,
    the fixed point over the table's added mass."""
    x = hull.x - cond.g[0]
    mass = cond.volume * loading.rho
    b = table.beam
    if mode == "heave":
        c, m = loading.rho * G * np.trapezoid(b, hull.x), mass
        weight = np.ones_like(x)
    else:
        c, m = loading.rho * G * hs.volume_m3 * hs.gml_m, mass * loading.kyy_m**2
        weight = x**2
    wn = math.sqrt(c / m)
    for _ in range(50):
        a = float(np.trapezoid(weight * table.at(np.array([wn])).a33[:, 0], hull.x))
        new = math.sqrt(c / (m + a))
        if abs(new - wn) < 1e-10 * wn:
            break
        wn = new
    return new


def _with_viscous(prep: RAOPrep, state: _State, r0: np.ndarray, Z: np.ndarray, scale: float) -> np.ndarray:
    """Roll RAO with scale x Ikeda's viscous damping linearised at its own amplitude, from the
    RAO r0 and sway-eliminated roll impedance Z without it."""
    wa = state.w_abs
    if scale <= 0:
        return r0
    per_rad = prep.k * prep.wave_amplitude_m  # roll amplitude [rad] per unit RAO
    hi = np.abs(r0) * per_rad
    geom, bk, U = prep.geom, prep.bilge_keels, state.speed_mps

    def rao_at(pa):
        with _warnings.catch_warnings():
            _warnings.simplefilter("ignore")
            d = ikeda_components(geom, wa, pa, U, bilge_keels=bk)
        return r0 * Z / (Z + 1j * wa * scale * d.viscous)

    def h(pa):
        return pa - np.abs(rao_at(pa)) * per_rad

    # h is increasing: h(0) = -|RAO_0| k zeta_a <= 0 and h(hi) >= 0 (damping only lowers the RAO)
    a, b = np.zeros_like(hi), hi.copy()
    fa, fb = h(a), h(b)
    side = np.zeros(hi.shape, int)
    for _ in range(ROOT_ITER):
        tol = ROOT_TOL * np.maximum(hi, 1e-300)
        done = (np.abs(b - a) <= tol) | (np.minimum(np.abs(fa), np.abs(fb)) <= tol)
        if done.all():
            break
        with np.errstate(invalid="ignore", divide="ignore"):
            c = np.where(fb != fa, (a * fb - b * fa) / (fb - fa), 0.5 * (a + b))
        c = np.where(np.isfinite(c) & (c >= np.minimum(a, b)) & (c <= np.maximum(a, b)), c, 0.5 * (a + b))
        fc = h(c)
        left = np.sign(fc) == np.sign(fa)  # root in [c, b]
        exact = fc == 0
        # Illinois: halve the function value of the end point kept twice in a row
        fb_new = np.where(left & (side == 1), 0.5 * fb, fb)
        fa_new = np.where(~left & (side == -1), 0.5 * fa, fa)
        a, fa = np.where(left, c, a), np.where(left, fc, fa_new)
        b, fb = np.where(left, b, c), np.where(left, fb_new, fc)
        side = np.where(left, 1, -1)
        a = np.where(exact, c, a)
        b = np.where(exact, c, b)
    pa = np.where(np.abs(fa) < np.abs(fb), a, b)
    return rao_at(pa)
