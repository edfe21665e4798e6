"""Added mass and damping of a mapped section: Ursell's wave source (heave) or dipole (sway, roll)
plus Tasai's wave-free multipoles, the body condition satisfied in least squares on Gauss
points of the quarter circle."""

from __future__ import annotations

import warnings as _warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.special import exp1

from ...constants import RHO_SEA, G
from .close_fit import _fit_many, immersed_half_section
from .maps import ConformalMap, _map_xy


def _psi_source(u: np.ndarray) -> np.ndarray:
    """exp(u) E1(u) for Re u <= 0, Im u < 0 (principal branch); asymptotic series for |u|>40."""
    out = np.empty_like(u)
    big = np.abs(u) > 40.0
    small = ~big
    if np.any(small):
        us = u[small]
        out[small] = np.exp(us) * exp1(us)
    if np.any(big):
        ub = u[big]
        term = 1.0 / ub
        acc = term.copy()
        for k in range(1, 25):
            term = term * (-k) / ub
            acc = acc + term
        out[big] = acc
    return out


def _gauss_quarter(n: int) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.25 * np.pi * (x + 1.0), 0.25 * np.pi * w


#: The radiation coefficients of every section table, in this order.
RADIATION = ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24", "a42", "b42")


@dataclass(frozen=True)
class _Radiation:
    """Added mass a_ij and damping b_ij over the frequencies ``omega_radps``."""

    omega_radps: np.ndarray
    a22: np.ndarray
    b22: np.ndarray
    a33: np.ndarray
    b33: np.ndarray
    a44: np.ndarray
    b44: np.ndarray
    a24: np.ndarray
    b24: np.ndarray
    a42: np.ndarray
    b42: np.ndarray


@dataclass(frozen=True)
class SectionCoefficients(_Radiation):
    """2D added mass [kg/m, kg m/m, kg m^2/m] and damping [kg/(m s) ...] of one section over w.

    Modes: 2 sway (y, port), 3 heave (z, up), 4 roll (about +x through the waterline point O,
    starboard down positive). ``a24``: sway force per unit roll acceleration; ``a42``: roll
    moment per unit sway acceleration (equal in exact theory: their difference is a check).
    ``wave_amplitude_ratio_*``: radiated far-field wave amplitude per unit motion amplitude
    (per rad for roll), from the source/dipole strength. At w = 0 heave added mass is
    infinite in 2D (returned as ``inf``); at w = inf all damping is zero.
    """

    wave_amplitude_ratio_heave: np.ndarray
    wave_amplitude_ratio_sway: np.ndarray
    wave_amplitude_ratio_roll: np.ndarray
    mapping: ConformalMap
    rho: float = RHO_SEA
    g: float = G
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class HullSectionCoefficients(_Radiation):
    """Sectional coefficients of every station of a hull at a draft: arrays (n_stations, n_w)."""

    x_m: np.ndarray
    beam_m: np.ndarray
    draft_m: np.ndarray
    area_m2: np.ndarray
    mappings: tuple[ConformalMap, ...]
    rho: float = RHO_SEA
    g: float = G
    warnings: tuple[str, ...] = field(default_factory=tuple)

    def section(self, i: int) -> SectionCoefficients:
        """Coefficients of station ``i`` as a :class:`SectionCoefficients`."""
        nan = np.full(len(self.omega_radps), np.nan)
        return SectionCoefficients(
            omega_radps=self.omega_radps, **{k: getattr(self, k)[i] for k in RADIATION},
            wave_amplitude_ratio_heave=nan, wave_amplitude_ratio_sway=nan, wave_amplitude_ratio_roll=nan,
            mapping=self.mappings[i], rho=self.rho, g=self.g)


def _solve_batch(scales: np.ndarray, coefs: np.ndarray, omegas: np.ndarray, rho: float,
                 g: float, n_terms: int, n_gauss: int | None = None) -> dict[str, np.ndarray]:
    """Radiation solution for S mapped sections x W frequencies (all finite and > 0 or 0/inf).

    Heave: phi = alpha (G - i pi S) + sum p_m P_m, G = Re[e^u E1(u) - i pi e^u] (deep-water
    free-surface source at O, u = -i K W, K = w^2/g; checked against the principal-value
    integral), S = Re e^u; P_m = Re F_m with Tasai's wave-free multipoles in the mapped plane

        F_m = zeta^-2m + i K M_s [zeta^-(2m-1)/(2m-1) - sum_k (2k-1) a_(2k-1)
              zeta^-(2m+2k-1)/(2m+2k-1)],

    which satisfy K phi = d phi/dz on the free surface exactly. Sway/roll use the horizontal
    wave dipole dG/dy and the odd multipoles zeta^-(2m+1) + i K M_s[zeta^-2m/(2m) - ...].
    The body condition d phi/dn = n_j is imposed by least squares on Gauss points of the
    quarter circle, weighted by the Gauss weights.
    """
    S = len(scales)
    Wn = len(omegas)
    N = coefs.shape[1]
    M = int(n_terms)
    P = int(n_gauss or max(2 * M + 8, 4 * N + 8, 40))
    th, wq = _gauss_quarter(P)
    zeta = -1j * np.exp(1j * th)  # (P,)

    # geometry of each section at the Gauss points: (S, P)
    y, z, dy, dz = _map_xy(scales[:, None], coefs[:, None, :], np.broadcast_to(th, (S, P)))
    Wc = y + 1j * z
    zw = dz - 1j * dy  # zeta * dW/dzeta on the circle
    q = {3: -dy, 2: dz, 4: -(y * dy + z * dz)}  # n_j ds/dtheta (= d phi_j/dr on the circle)

    kk = np.arange(1, N + 1)
    pk = 2 * kk - 1
    ka = pk * coefs  # (S, N): (2k-1) a_(2k-1)

    def zpow(p):  # zeta^-p, p array-like -> (..., P)
        return zeta ** (-np.asarray(p)[..., None])

    m = np.arange(1, M + 1)
    # heave multipoles: base and "i K M_s" parts, values and r-derivatives, (S, M, P)
    hb_v = np.real(zpow(2 * m))[None].repeat(S, 0)
    hb_d = np.real(-2 * m[:, None] * zpow(2 * m))[None].repeat(S, 0)
    pp = 2 * m[:, None] + 2 * kk[None, :] - 1  # (M, N)
    zp = zpow(pp)  # (M, N, P)
    hi_v = np.real(1j * (zpow(2 * m - 1) / (2 * m - 1)[:, None])[None]
                   - 1j * np.einsum("sn,mnp->smp", ka, zp / pp[..., None]))
    hi_d = np.real(1j * (-zpow(2 * m - 1))[None]
                   + 1j * np.einsum("sn,mnp->smp", ka, zp))
    # sway/roll multipoles
    m0 = np.arange(0, M + 1)  # m = 0 only used at K = 0 (plain dipole zeta^-1)
    sb_v = np.real(zpow(2 * m0 + 1))[None].repeat(S, 0)
    sb_d = np.real(-(2 * m0 + 1)[:, None] * zpow(2 * m0 + 1))[None].repeat(S, 0)
    pq = 2 * m[:, None] + 2 * kk[None, :]
    zq = zpow(pq)
    si_v = np.real(1j * (zpow(2 * m) / (2 * m)[:, None])[None]
                   - 1j * np.einsum("sn,mnp->smp", ka, zq / pq[..., None]))
    si_d = np.real(1j * (-zpow(2 * m))[None] + 1j * np.einsum("sn,mnp->smp", ka, zq))

    out = {k: np.zeros((S, Wn)) for k in ("a22", "b22", "a33", "b33", "a44", "b44", "a24",
                                           "b24", "a42", "b42", "A3", "A2", "A4")}
    K = omegas**2 / g
    fin = np.isfinite(K) & (K > 0)
    zero = K == 0
    inf = ~np.isfinite(K)

    def gram_solve(src_d, src_v, bd, idd, bv, iv, kappa, modes):
        """Weighted least squares through the Gram matrix of the columns.

        Multipole columns are ``b + kappa i`` (kappa = K M_s), so their Gram matrix is
        assembled per section from three frequency-independent blocks; only the source
        column is recomputed per frequency (the Ursell-Tasai economy). Returns the source
        strengths (S, W', R) and the force matrix -rho int phi_j n_k ds (S, W', K, R).
        """
        qr = np.stack([q[j] for j in modes], axis=-1)  # (S, P, R)

        def ip(x, y, spec):
            return np.einsum(spec, x * wq, y)

        g = ip(bd, bd, "sip,sjp->sij")[:, None]
        rr = ip(bd, qr, "sip,spr->sir")[:, None]
        fb = ip(bv, qr, "sip,spk->sik")[:, None]
        if idd is not None:
            k1 = kappa[..., None, None]
            bi = ip(bd, idd, "sip,sjp->sij")
            g = g + k1 * (bi + np.swapaxes(bi, -1, -2))[:, None] + k1**2 * ip(
                idd, idd, "sip,sjp->sij")[:, None]
            rr = rr + k1 * ip(idd, qr, "sip,spr->sir")[:, None]
            fb = fb + k1 * ip(iv, qr, "sip,spk->sik")[:, None]
        nw = kappa.shape[1]
        if src_d is not None:
            cs = np.conj(src_d)
            g0 = ip(cs, bd, "swp,sjp->swj")
            r0 = ip(cs, qr, "swp,spr->swr")
            if idd is not None:
                g0 = g0 + kappa[..., None] * ip(cs, idd, "swp,sjp->swj")
            g00 = ip(cs, src_d, "swp,swp->sw")
            m1 = g.shape[-1] + 1
            full = np.empty((g.shape[0], nw, m1, m1), dtype=complex)
            full[..., 0, 0] = g00
            full[..., 0, 1:] = g0
            full[..., 1:, 0] = np.conj(g0)
            full[..., 1:, 1:] = g
            rhs = np.concatenate([r0[..., None, :], np.broadcast_to(
                rr, (rr.shape[0], nw) + rr.shape[2:])], axis=-2).astype(complex)
            fs = ip(src_v, qr, "swp,spk->swk")
            fall = np.concatenate([fs[..., None, :], np.broadcast_to(
                fb, (fb.shape[0], nw) + fb.shape[2:])], axis=-2)
        else:
            full = np.broadcast_to(g, (g.shape[0], nw) + g.shape[2:]).astype(complex)
            rhs = np.broadcast_to(rr, (rr.shape[0], nw) + rr.shape[2:]).astype(complex)
            fall = np.broadcast_to(fb, (fb.shape[0], nw) + fb.shape[2:]).astype(complex)
        d = np.sqrt(np.abs(np.einsum("...ii->...i", full)))
        d = np.where(d > 0, d, 1.0)
        coef = np.linalg.solve(full / (d[..., :, None] * d[..., None, :]), rhs / d[..., None])
        coef = coef / d[..., None]
        force = -2.0 * rho * np.einsum("swck,swcr->swkr", fall, coef)
        src = coef[..., 0, :] if src_d is not None else None
        return src, force

    def store(mask, force, modes, w_):
        for jj, j in enumerate(modes):
            for kk_, k in enumerate(modes):
                name = f"{k}{j}"
                c = force[..., kk_, jj]
                out["a" + name][:, mask] = c.real
                if w_ is not None:
                    out["b" + name][:, mask] = -w_ * c.imag

    if np.any(fin):
        Kf = K[fin]
        kap = Kf[None, :] * scales[:, None]  # (S, W)
        u = -1j * Kf[None, :, None] * Wc[:, None, :]  # (S, W, P)
        psi = _psi_source(u) - 1j * np.pi * np.exp(u)
        eu = np.exp(u)
        d1 = -1j * Kf[None, :, None] * psi - 1.0 / Wc[:, None, :]
        d2 = -1j * Kf[None, :, None] * d1 + 1.0 / Wc[:, None, :] ** 2
        zwb = zw[:, None, :]
        # heave: source column (time-complex 1j applied only after taking spatial Re parts)
        src_v = np.real(psi) - 1j * np.pi * np.real(eu)
        src_d = np.real(zwb * d1) - 1j * np.pi * np.real(zwb * (-1j * Kf[None, :, None]) * eu)
        c3, f3 = gram_solve(src_d, src_v, hb_d, hi_d, hb_v, hi_v, kap, [3])
        w_ = omegas[fin][None, :]
        store(fin, f3, [3], w_)
        # sway + roll: horizontal wave dipole dG/dy at O
        dip_v = np.real(d1) - 1j * np.pi * np.real(-1j * Kf[None, :, None] * eu)
        dip_d = np.real(zwb * d2) - 1j * np.pi * np.real(zwb * (-Kf[None, :, None] ** 2) * eu)
        c24, f24 = gram_solve(dip_d, dip_v, sb_d[:, 1:], si_d, sb_v[:, 1:], si_v, kap, [2, 4])
        store(fin, f24, [2, 4], w_)
        # far field: G - i pi S -> -i pi e^{Kz} e^{-iK|y|}; dipole -> -pi K sgn(y) e^{Kz}...
        out["A3"][:, fin] = np.pi * Kf[None] * np.abs(c3[..., 0])
        out["A2"][:, fin] = np.pi * Kf[None] ** 2 * np.abs(c24[..., 0])
        out["A4"][:, fin] = np.pi * Kf[None] ** 2 * np.abs(c24[..., 1])

    if np.any(inf):  # phi = 0 on the free surface: only the "i" parts of the multipoles
        kap0 = np.zeros((S, int(inf.sum())))
        _, f3 = gram_solve(None, None, hi_d, None, hi_v, None, kap0, [3])
        store(inf, f3, [3], None)
        _, f24 = gram_solve(None, None, si_d, None, si_v, None, kap0, [2, 4])
        store(inf, f24, [2, 4], None)

    if np.any(zero):  # rigid lid d phi/dz = 0: heave added mass diverges (log K) in 2D
        kap0 = np.zeros((S, int(zero.sum())))
        _, f24 = gram_solve(None, None, sb_d, None, sb_v, None, kap0, [2, 4])
        store(zero, f24, [2, 4], None)
        out["a33"][:, zero] = np.inf
    return out


def _check_omegas(omegas) -> np.ndarray:
    w = np.atleast_1d(np.asarray(omegas, dtype=float))
    if w.ndim != 1:
        raise ValueError("omegas_radps must be a 1-D array")
    if np.any(np.isnan(w)) or np.any(w < 0):
        raise ValueError("omegas_radps must be >= 0 (0 and inf give the limits)")
    return w


def _coefficients_for_maps(maps: list[ConformalMap], w: np.ndarray, rho: float, g: float,
                           n_terms: int) -> dict[str, np.ndarray]:
    S = len(maps)
    N = max(len(mp.coefficients) for mp in maps)
    scales = np.zeros(S)
    coefs = np.zeros((S, N))
    live = np.array([not mp.degenerate for mp in maps])
    for i, mp in enumerate(maps):
        if live[i]:
            scales[i] = mp.scale_m
            coefs[i, : len(mp.coefficients)] = mp.coefficients
    names = ("a22", "b22", "a33", "b33", "a44", "b44", "a24", "b24", "a42", "b42", "A3", "A2",
             "A4")
    out = {k: np.zeros((S, len(w))) for k in names}
    if np.any(live):
        # multipole count per section: the expansion converges like rho0**(2m), rho0 = largest
        # |zeta| with W(zeta) = 0 (the image of the source point O); slender sections need more
        need = np.full(S, int(n_terms))
        for i in np.flatnonzero(live):
            r0 = _origin_preimage_radius(coefs[i])
            if r0 > 0:
                need[i] = int(np.clip(np.ceil(np.log(1e-6) / (2 * np.log(r0))), n_terms,
                                      max(n_terms, _MAX_TERMS)))
            need[i] = int(np.ceil(need[i] / 8) * 8) if need[i] > n_terms else need[i]
        for mt in np.unique(need[live]):
            sel = live & (need == mt)
            res = _solve_batch(scales[sel], coefs[sel], w, rho, g, int(mt))
            for k in names:
                out[k][sel] = res[k]
    return out


_MAX_TERMS = 64


def _origin_preimage_radius(coefs: np.ndarray) -> float:
    """Largest |zeta| inside the unit circle mapped to the waterline origin W = 0."""
    c = np.trim_zeros(np.asarray(coefs, dtype=float), "b")
    if c.size == 0:
        return 0.0
    roots = np.roots(np.concatenate([[1.0], c]))  # s^N + a1 s^(N-1) + ... with s = zeta^2
    r = np.sqrt(np.abs(roots))
    r = r[r < 1.0]
    return float(r.max()) if r.size else 0.0


def mapped_section_coefficients(mapping: ConformalMap, omegas_radps, *, rho: float = RHO_SEA,
                                g: float = G, n_terms: int = 16) -> SectionCoefficients:
    """Added mass and damping of the section described by ``mapping`` (see module docstring).

    ``n_terms``: number of wave-free multipoles per mode. A degenerate map gives zeros.
    """
    w = _check_omegas(omegas_radps)
    r = _coefficients_for_maps([mapping], w, rho, g, n_terms)
    return SectionCoefficients(
        omega_radps=w, **{k: r[k][0] for k in RADIATION}, wave_amplitude_ratio_heave=r["A3"][0],
        wave_amplitude_ratio_sway=r["A2"][0], wave_amplitude_ratio_roll=r["A4"][0], mapping=mapping, rho=rho, g=g,
        warnings=mapping.warnings)


def _map_section(y_half, z_up, draft_m: float, n_map: int) -> ConformalMap:
    return _fit_many([immersed_half_section(y_half, z_up, draft_m)], n_map)[0]


def section_coefficients(y_half, z_up, draft_m: float, omegas_radps, *, rho: float = RHO_SEA,
                         g: float = G, n_terms: int = 16, n_map: int = 8
                         ) -> SectionCoefficients:
    """2D added mass and damping in sway, heave and roll of one section over frequency.

    ``y_half`` >= 0 [m] and ``z_up`` [m above the baseline] are the offsets keel -> deck (the
    :class:`~hullab.physics.hull.types.Section` layout); ``draft_m`` is the waterline height
    above the baseline. ``n_map`` = number of conformal-map coefficients (2 = Lewis form);
    ``n_terms`` = wave-free multipoles per mode. Zero breadth or no immersion -> zeros.
    Method: close-fit conformal map + Ursell–Tasai multipoles (module docstring).
    """
    w = _check_omegas(omegas_radps)
    with _warnings.catch_warnings(record=True) as caught:
        _warnings.simplefilter("always")
        mp = _map_section(y_half, z_up, draft_m, n_map)
    msgs = [str(c.message) for c in caught] + list(mp.warnings)
    for msg in mp.warnings:
        _warnings.warn(msg, stacklevel=2)
    sc = mapped_section_coefficients(mp, w, rho=rho, g=g, n_terms=n_terms)
    return SectionCoefficients(**{**sc.__dict__, "warnings": tuple(msgs)})


def hull_section_coefficients(hull, draft_m: float, omegas_radps, *, rho: float = RHO_SEA,
                              g: float = G, n_terms: int = 16, n_map: int = 8
                              ) -> HullSectionCoefficients:
    """Sectional coefficients of every station of ``hull`` at even-keel ``draft_m`` [m].

    All stations and frequencies are solved in one batched least-squares call. Stations with
    zero immersed breadth or area (ends) give zeros; stations that cannot be close-fitted fall
    back to the Lewis form with a warning (collected in ``warnings`` with the station index).
    """
    w = _check_omegas(omegas_radps)
    msgs: list[str] = []
    contours = []
    for i, s in enumerate(hull.sections):
        with _warnings.catch_warnings(record=True) as caught:
            _warnings.simplefilter("always")
            contours.append(immersed_half_section(s.y, s.z, draft_m))
        msgs += [f"station {i} (x = {s.x:g} m): {c.message}" for c in caught]
    maps = _fit_many(contours, n_map)
    for i, (s, mp) in enumerate(zip(hull.sections, maps)):
        msgs += [f"station {i} (x = {s.x:g} m): {m}" for m in mp.warnings]
    for m in msgs:
        _warnings.warn(m, stacklevel=2)
    r = _coefficients_for_maps(maps, w, rho, g, n_terms)
    beam = np.array([0.0 if m.degenerate else m.beam_m for m in maps])
    draft = np.array([0.0 if m.degenerate else m.draft_m for m in maps])
    area = np.array([0.0 if m.degenerate else m.area_m2 for m in maps])
    return HullSectionCoefficients(
        omega_radps=w, **{k: r[k] for k in RADIATION}, x_m=hull.x, beam_m=beam, draft_m=draft, area_m2=area,
        mappings=tuple(maps), rho=rho, g=g, warnings=tuple(msgs))
