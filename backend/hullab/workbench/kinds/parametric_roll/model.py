"""The parametric-roll kind model: the record prepared (wave, tuning, envelope, noise) and the
base model with its effects (the package docstring gives the physics)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline

from ....physics.constants import G
from ....physics.errors import InputError
from ....physics.roll.ikeda import roll_geometry
from ...catalog import Effect, Parameter
from ...metrics import Band
from ...model import KindModel, Measurement
from ..roll_decay import loading_from
from .dynamics import TABLE_HEEL_STEP_DEG, _gm_on_wave, _gm_scale_guess, _integrate
from .envelope import (
    COMPRESSION,
    _alternate,
    _ar1_excess,
    _compress,
    _demodulate,
    _EnvelopeOperator,
    _growth_rate,
    _informative_length,
    _low_frequency_excess,
    _mean_weight,
    _model_parts,
    _noise_std,
    envelope_statistics,
)

SAMPLES_PER_PERIOD = 5  # fitting grid (about the envelope noise correlation: BIC counts ~independent samples)
STEPS_PER_PERIOD = 16  # RK4 step <= T0/16
N_CREST_GM = 16


def _number(conditions: dict, key: str, default: float | None, *, positive: bool = False,
            nonnegative: bool = False) -> float:
    v = conditions.get(key, default)
    if v is None:
        raise InputError(f"conditions.{key}", "required")
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InputError(f"conditions.{key}", "must be a finite number")
    if positive and not v > 0:
        raise InputError(f"conditions.{key}", "must be > 0")
    if nonnegative and not v >= 0:
        raise InputError(f"conditions.{key}", "must be >= 0")
    return float(v)


@dataclass
class ParametricRollPrep:
    measurement: Measurement  # on the fitting grid (uniform, thinned)
    dt: float  # fitting grid spacing [s]
    substeps: int
    w0: float
    gm_m: float
    I44_kgm2: float
    weight_N: float
    omega_e: float  # signed encounter frequency [rad/s]
    along: bool  # the wave has a length along the hull (not calm, not beam seas)
    wave_amp: np.ndarray  # a(t) at the RK4 half-steps
    wave_theta: np.ndarray  # crest phase theta(t) at the RK4 half-steps
    dgm: np.ndarray  # a(t) dGM(theta)/GM at the half-steps (linear parametric restoring)
    env: _EnvelopeOperator
    noise_std_deg: float
    observed_envelope: np.ndarray
    observed_mean: np.ndarray
    observed_amplitude: np.ndarray
    hull: object = None
    mean_weight: float = 1.0  # g: the mean heel's mismatch weighed as one measurement (module docstring)
    loading: object = None
    wave_height_m: float = 0.0
    wave_length_along_m: float = 0.0
    x_ref_m: float = 0.0
    heel_top_deg: float = 30.0
    envelope_ref_deg: float = 1.0  # E_ref of the compression
    gm_scale_guess: float = 1.0  # gm_scale whose undamped growth matches the measured one (fit start)
    _calm: tuple | None = None  # (h0, dh, calm GZ/GM) for the nonlinear restoring alone, computed lazily
    _wave: tuple | None = None  # (h0, dh, calm GZ/GM, dGZ/GM rows per phase node, n_phase), lazily
    warnings: list[str] = field(default_factory=list)


class ParametricRollModel(KindModel):
    kind = "parametric_roll"
    x_name, y_name, x_unit, y_unit = "time_s", "roll_deg", "s", "deg"
    base_title = ("linear calm-water restoring (hydrostatic GM, dry inertia) + linear damping fitted; compared by the "
                  "roll envelope")
    record_parameters = ("phi_start_deg", "rate_start_degps")
    condition_keys = ("loading", "speed_mps", "heading_deg", "wave_height_m", "wave_length_m")
    compares_envelope = True

    # ------------------------------------------------------------------------------ prepare
    def prepare(self, hull, conditions: dict, measurement: Measurement) -> ParametricRollPrep:
        loading = loading_from(conditions)
        if loading.kxx_m is None:
            raise InputError("conditions.loading.kxx_m", "required for roll (radius of gyration, m)")
        speed = _number(conditions, "speed_mps", 0.0, nonnegative=True)
        heading = _number(conditions, "heading_deg", 180.0)
        height = _number(conditions, "wave_height_m", None, nonnegative=True)
        geom = roll_geometry(hull, loading)
        if not geom.gm_m > 0:
            raise InputError("conditions.loading.KG_m", f"GM = {geom.gm_m:.4g} m is not positive")
        lam = _number(conditions, "wave_length_m", float(geom.L_m), positive=True)
        if height / lam > 1.0 / 7.0:
            raise InputError("conditions.wave_height_m", "steepness H/lambda exceeds the breaking limit 1/7")
        warnings = list(geom.warnings)
        I44 = geom.mass_kg * loading.kxx_m**2
        weight = geom.mass_kg * G
        w0 = math.sqrt(weight * geom.gm_m / I44)
        k = 2 * math.pi / lam
        kx = k * math.cos(math.radians(heading))
        omega_e = math.sqrt(G * k) - kx * speed
        along = height > 0 and abs(kx) > 0.05 * k and abs(omega_e) > 1e-6
        lam_x = 2 * math.pi / abs(kx) if abs(kx) > 1e-12 else lam
        if height / lam_x > 1.0 / 7.0:
            along = False
            warnings.append("the apparent wave along the hull is steeper than 1/7: no GZ variation modelled")
        if along and not 0.5 < abs(omega_e) / (2 * w0) < 1.5:
            warnings.append(f"w_e/w0 = {abs(omega_e) / w0:.2f}: far from the principal parametric resonance "
                            "(w_e = 2 w0)")

        # Fitting grid: uniform, ~SAMPLES_PER_PERIOD per calm roll period.
        t_raw = np.asarray(measurement.x, dtype=float)
        y_raw = np.asarray(measurement.y, dtype=float)
        period = 2 * math.pi / w0
        if t_raw.size < 20:
            raise InputError("measurement", "at least 20 samples are needed")
        dt_raw = float(np.median(np.diff(t_raw)))
        if t_raw[-1] - t_raw[0] < 3 * period:
            raise InputError("measurement", f"the record ({t_raw[-1] - t_raw[0]:.4g} s) must span at least three roll "
                             f"periods ({3 * period:.4g} s)")
        step = max(1, int(period / SAMPLES_PER_PERIOD / dt_raw))
        dt = step * dt_raw
        uniform = np.max(np.abs(np.diff(t_raw) - dt_raw)) < 1e-3 * dt_raw
        if uniform:
            idx = np.arange(0, t_raw.size, step)
            t_fit, y_fit = t_raw[idx], y_raw[idx]
            extra = {kk: np.asarray(v, dtype=float)[idx] for kk, v in measurement.extra.items()}
        else:
            t_fit = t_raw[0] + dt * np.arange(int((t_raw[-1] - t_raw[0]) / dt) + 1)
            y_fit = np.interp(t_fit, t_raw, y_raw)
            extra = {kk: np.interp(t_fit, t_raw, v) for kk, v in measurement.extra.items()}
            warnings.append("the record is not uniformly sampled: resampled linearly for the envelope")
        if step > 1:
            warnings.append(f"{t_raw.size} samples thinned to every {step}th ({dt:.3g} s) for the envelope fit")
        # A record that ends in the noise: leave out the part after the roll has decayed below
        # TRIM x the band noise for good (it carries no information, and the BIC would count it).
        noise_white = _noise_std(t_raw, y_raw, w0)
        # The noise the envelope sees near w0 (coloured noise holds more there than above 4 w0,
        # where noise_white is measured), and the mean heel's noise excess near zero frequency,
        # both from the whole record (the part left out below is noise only: a short kept part
        # cannot resolve frequencies near zero, and would pass for white).
        excess_w0, mean_excess = _ar1_excess(t_raw, y_raw, w0, noise_white, (w0, 0.0))
        noise = noise_white * math.sqrt(excess_w0)
        keep = _informative_length(y_fit, dt, w0, noise)
        if keep < t_fit.size:
            warnings.append(f"the roll is at the noise level after t = {t_fit[keep - 1]:.4g} s: the last "
                            f"{t_fit[-1] - t_fit[keep - 1]:.4g} s are left out of the fit")
            t_fit, y_fit = t_fit[:keep], y_fit[:keep]
            extra = {kk: v[:keep] for kk, v in extra.items()}
            cut = t_raw <= t_fit[-1] + 1e-9 * dt
            t_raw, y_raw = t_raw[cut], y_raw[cut]
            measurement = Measurement(measurement.kind, measurement.x_name, measurement.y_name, t_raw, y_raw,
                                      {kk: np.asarray(v, dtype=float)[cut] for kk, v in measurement.extra.items()})
        m = Measurement(measurement.kind, measurement.x_name, measurement.y_name, t_fit, y_fit, extra)
        substeps = max(1, math.ceil(dt / (period / STEPS_PER_PERIOD)))
        h = dt / substeps
        n_steps = (t_fit.size - 1) * substeps
        t_half = t_fit[0] + 0.5 * h * np.arange(2 * n_steps + 1)

        # The wave at G: amplitude ratio a(t) and crest phase theta(t).
        if along:
            wave = measurement.extra.get("wave_m")
            if wave is not None:
                amp_r, delta = _demodulate(t_raw, np.asarray(wave, dtype=float), omega_e)
                ratio = amp_r / (0.5 * height)
                on = ratio > 0.5
                if on.any() and abs(float(np.median(ratio[on])) - 1) > 0.15:
                    warnings.append(f"the measured wave amplitude is {np.median(ratio[on]):.2f} x wave_height_m/2: the "
                                    "GM variation is scaled by the measured amplitude")
                a_half = np.interp(t_half, t_raw, ratio)
                d_half = np.interp(t_half, t_raw, np.unwrap(delta))
            else:
                warnings.append("no wave_m column: the wave is taken as regular over the whole record; its phase "
                                "is arbitrary (it only shifts the growth, which the fitted initial state absorbs)")
                a_half = np.ones_like(t_half)
                d_half = np.zeros_like(t_half)
            theta = math.copysign(1.0, kx) * (omega_e * t_half - d_half)
            gm_wave = _gm_on_wave(hull, loading, height, lam_x, N_CREST_GM)
            nodes = np.arange(N_CREST_GM + 1) * (2 * math.pi / N_CREST_GM)
            spline = CubicSpline(nodes, np.append(gm_wave, gm_wave[0]) - geom.gm_m, bc_type="periodic")
            dgm = a_half * spline(np.mod(theta, 2 * math.pi)) / geom.gm_m

            def dgm_of_theta(th, sp=spline, gm=geom.gm_m):
                return sp(np.mod(th, 2 * math.pi)) / gm
        else:
            dgm_of_theta = None
            a_half = np.zeros_like(t_half)
            theta = np.zeros_like(t_half)
            dgm = np.zeros_like(t_half)

        env = _EnvelopeOperator(t_fit.size, dt, w0)
        _, amp = env.parts(y_fit)
        # The measured mean heel from every raw sample (Hann-weighted like the model's): one number
        # for the whole record, so its noise is kept as small as the record allows.
        w_raw = np.hanning(y_raw.size + 2)[1:-1]
        mean = np.full(amp.size, float(w_raw @ y_raw / w_raw.sum()))
        observed = mean + amp  # the noise is already in the measured amplitude
        ref = max(COMPRESSION * float(np.max(observed)), 1e-6)
        mean_weight = _mean_weight(env, amp, ref, noise_white, w_raw,
                                   max(_low_frequency_excess(t_raw, y_raw, w0), mean_excess))
        guess = 1.0
        if dgm_of_theta is not None:
            guess = _gm_scale_guess(_growth_rate(t_fit, observed), w0, omega_e, dgm_of_theta)
        top = TABLE_HEEL_STEP_DEG * math.ceil(min(70.0, 1.3 * float(np.max(np.abs(y_raw))) + 10.0)
                                              / TABLE_HEEL_STEP_DEG)
        return ParametricRollPrep(
            measurement=m, dt=dt, substeps=substeps, w0=w0, gm_m=geom.gm_m, I44_kgm2=I44, weight_N=weight,
            omega_e=omega_e, along=along, wave_amp=a_half, wave_theta=theta, dgm=dgm, env=env,
            noise_std_deg=noise, observed_envelope=observed, observed_mean=mean, observed_amplitude=amp, hull=hull,
            loading=loading, wave_height_m=height, wave_length_along_m=lam_x, x_ref_m=geom.x_g_m,
            heel_top_deg=top, envelope_ref_deg=ref, gm_scale_guess=guess, mean_weight=mean_weight,
            warnings=warnings)

    # ------------------------------------------------------------------------------ parameters
    def base_parameters(self, prep: ParametricRollPrep) -> list[Parameter]:
        # The initial state must agree with the record: the roll at the first sample is measured
        # (within its noise), and the amplitude cannot much exceed that of the first roll period
        # (a base model that cannot grow would otherwise start far too large to match the later
        # part). Its phase is not compared, so a free roll angle would wander along the circle
        # of equal amplitude.
        y = prep.measurement.y
        y0 = float(y[0])
        n_first = max(3, int(round(2 * math.pi / prep.w0 / prep.dt)))
        amp0 = float(np.max(prep.observed_amplitude[:n_first]))
        noise = 4.0 * prep.noise_std_deg
        half = max(noise, 0.05 * abs(y0), 0.02)
        rate = prep.w0 * (1.2 * amp0 + noise + 0.05)  # [deg/s]: w0 [rad/s] x amplitude [deg]
        return [
            Parameter("b1", "1/s", 0.0, 2.0 * prep.w0, 0.06 * prep.w0, "B1/I44: linear damping over the dry inertia"),
            Parameter("phi_start_deg", "deg", y0 - half, y0 + half, y0, "roll at the first sample"),
            Parameter("rate_start_degps", "deg/s", -rate, rate, 0.0, "roll rate at the first sample"),
        ]

    def effect_parameters(self, prep: ParametricRollPrep, effect_id: str) -> list[Parameter]:
        params = super().effect_parameters(prep, effect_id)
        if effect_id == "roll.parametric_excitation":  # start where the undamped growth matches the record's
            params = [Parameter(p.name, p.unit, p.lower, p.upper, min(max(prep.gm_scale_guess, p.lower + 0.01 *
                                (p.upper - p.lower)), p.upper), p.description) for p in params]
        return params

    def applicable(self, prep: ParametricRollPrep, effect: Effect) -> tuple[bool, str]:
        if effect.id == "roll.parametric_excitation" and not prep.along:
            return False, ("the wave has no length along the hull (calm water, beam seas or too steep): GZ does not "
                           "vary along it")
        return True, ""

    # ------------------------------------------------------------------------------ model
    def predict(self, prep: ParametricRollPrep, effects: tuple[str, ...], v: dict[str, float]) -> np.ndarray:
        return _integrate(prep, effects, v)

    def observed(self, prep: ParametricRollPrep) -> np.ndarray:
        return _alternate(prep.observed_mean, _compress(prep, prep.observed_amplitude))

    def compared(self, prep: ParametricRollPrep, yhat: np.ndarray) -> np.ndarray:
        mean, amp = _model_parts(prep, yhat)
        mean = prep.observed_mean + prep.mean_weight * (mean - prep.observed_mean)
        return _alternate(mean, _compress(prep, amp))

    def regime_variable(self, prep: ParametricRollPrep):
        bands = [Band("0-2 deg", 0, 2), Band("2-5 deg", 2, 5), Band("5-10 deg", 5, 10), Band("10-20 deg", 10, 20),
                 Band("20-30 deg", 20, 30), Band("> 30 deg", 30, math.inf)]
        return prep.observed_amplitude, bands, "roll amplitude (measured envelope) [deg]"

    def extra_metrics(self, prep: ParametricRollPrep, yhat: np.ndarray) -> dict:
        return envelope_statistics(prep, yhat)
