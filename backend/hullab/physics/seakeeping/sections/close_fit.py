"""Section offsets -> the immersed half-section -> a close-fit conformal map (least squares on
the contour, many sections at once)."""

from __future__ import annotations

import warnings as _warnings

import numpy as np

from .maps import ConformalMap, _map_xy, lewis_form


def immersed_half_section(y_half, z_up, draft_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Immersed port half-contour keel -> waterline, z measured from the waterline (<= 0).

    ``y_half``, ``z_up``: offsets keel -> deck with z above the baseline (``Section`` layout).
    A flat bottom starting off the centreline gets the centreline keel point prepended. Returns
    empty arrays when nothing is immersed.
    """
    y = np.asarray(y_half, dtype=float)
    z = np.asarray(z_up, dtype=float)
    if y.shape != z.shape or y.ndim != 1 or len(y) < 2:
        raise ValueError("y_half and z_up must be 1-D arrays of the same length >= 2")
    if draft_m <= z[0]:
        return np.empty(0), np.empty(0)
    j = int(np.searchsorted(z, draft_m, side="left"))  # first index with z >= T
    if j >= len(z):
        yy, zz = y, z
        _warnings.warn(f"draft {draft_m:g} m is above the section top {z[-1]:g} m; "
                       "section treated as wall-sided above its last point", stacklevel=3)
        yy = np.append(yy, yy[-1])
        zz = np.append(zz, draft_m)
    elif z[j] == draft_m:
        yy, zz = y[: j + 1], z[: j + 1]
    else:
        f = (draft_m - z[j - 1]) / (z[j] - z[j - 1])
        yy = np.append(y[:j], y[j - 1] + f * (y[j] - y[j - 1]))
        zz = np.append(z[:j], draft_m)
    if yy[0] > 0.0:
        yy = np.concatenate([[0.0], yy])
        zz = np.concatenate([[zz[0]], zz])
    zz = zz - draft_m
    # drop repeated points
    keep = np.ones(len(yy), dtype=bool)
    keep[1:] = (np.diff(yy) != 0) | (np.diff(zz) != 0)
    return yy[keep], zz[keep]


def _half_area(y: np.ndarray, z: np.ndarray) -> float:
    """Area between the half contour (keel -> waterline), the centreline and the waterline."""
    # closed polygon: contour, then waterline back to the centreline, then down to the keel
    yy = np.concatenate([y, [0.0]])
    zz = np.concatenate([z, [0.0]])
    return float(0.5 * abs(np.sum(yy * np.roll(zz, -1) - np.roll(yy, -1) * zz)))


def _resample(y: np.ndarray, z: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    t = np.linspace(0.0, s[-1], n)
    return np.interp(t, s, y), np.interp(t, s, z)


def _project(scale, coefs, theta, py, pz, grid=None):
    """Nearest-point parameters of target points on mapped contours (batched over sections).

    ``scale`` (S,), ``coefs`` (S, N), ``py``/``pz`` (S, P). With ``grid`` a global grid search
    starts the Newton iteration, otherwise it starts from ``theta`` (S, P). The endpoints
    stay at the keel (0) and the waterline (pi/2).
    """
    scale = np.asarray(scale, dtype=float)[:, None]
    c = np.asarray(coefs, dtype=float)[:, None, :]
    if grid is not None:
        gy, gz, _, _ = _map_xy(scale, c, np.broadcast_to(grid, (len(scale), len(grid))))
        d2 = (py[:, :, None] - gy[:, None, :]) ** 2 + (pz[:, :, None] - gz[:, None, :]) ** 2
        th = grid[np.argmin(d2, axis=2)]
    else:
        th = np.array(theta, dtype=float)
    n = np.arange(1, c.shape[-1] + 1)
    p = 2 * n - 1
    sgn = (-1.0) ** (n - 1)
    for _ in range(2):
        t = th[..., None]
        sp, cp = np.sin(p * t), np.cos(p * t)
        st, ct = np.sin(th), np.cos(th)
        y0 = scale * (st + (sgn * c * sp).sum(-1))
        z0 = scale * (-ct + (sgn * c * cp).sum(-1))
        dy = scale * (ct + (sgn * c * p * cp).sum(-1))
        dz = scale * (st - (sgn * c * p * sp).sum(-1))
        ddy = scale * (-st - (sgn * c * p * p * sp).sum(-1))
        ddz = scale * (ct - (sgn * c * p * p * cp).sum(-1))
        f0 = (y0 - py) * dy + (z0 - pz) * dz
        df = dy * dy + dz * dz + (y0 - py) * ddy + (z0 - pz) * ddz
        df = np.where(df > 1e-30, df, dy * dy + dz * dz + 1e-300)
        th = np.clip(th - np.clip(f0 / df, -0.05, 0.05), 0.0, np.pi / 2)
    th[:, 0], th[:, -1] = 0.0, np.pi / 2
    return np.maximum.accumulate(th, axis=1)


def _fit_batch(py, pz, half_beam, draft, n_coef, theta0, iterations=30, tol=1e-5):
    """Close-fit least squares for S sections at once: c = M_s [1, a1, a3, ...] (S, N+1).

    Beam and draft are matched exactly (KKT system); contour parameters are updated by
    nearest-point projection. Returns scale (S,), coefs (S, N), rms (S,), ok (S,).
    """
    S, P = py.shape
    n = np.arange(1, n_coef + 1)
    p = 2 * n - 1
    sgn = (-1.0) ** (n - 1)
    cons = np.zeros((2, n_coef + 1))
    cons[0, 0], cons[0, 1:] = 1.0, 1.0          # y(pi/2) = B/2
    cons[1, 0], cons[1, 1:] = -1.0, sgn         # z(0) = -T
    rhs_c = np.stack([half_beam, -draft], axis=-1)  # (S, 2)
    theta = theta0.copy()
    b = np.concatenate([py, pz], axis=1)  # (S, 2P)
    for _ in range(iterations):
        t = theta[..., None]
        ay = np.concatenate([np.sin(t), sgn * np.sin(p * t)], axis=-1)
        az = np.concatenate([-np.cos(t), sgn * np.cos(p * t)], axis=-1)
        a = np.concatenate([ay, az], axis=1)  # (S, 2P, N+1)
        ata = 2 * np.einsum("spi,spj->sij", a, a)
        kkt = np.zeros((S, n_coef + 3, n_coef + 3))
        kkt[:, : n_coef + 1, : n_coef + 1] = ata
        kkt[:, : n_coef + 1, n_coef + 1:] = cons.T
        kkt[:, n_coef + 1:, : n_coef + 1] = cons
        rhs = np.concatenate([2 * np.einsum("spi,sp->si", a, b), rhs_c], axis=-1)
        sol = np.linalg.solve(kkt, rhs[..., None])[..., : n_coef + 1, 0]
        scale = np.where(sol[:, 0] > 0, sol[:, 0], np.nan)
        coefs = sol[:, 1:] / scale[:, None]
        bad = ~np.isfinite(scale)
        scale_s = np.where(bad, 1.0, scale)
        coefs_s = np.where(bad[:, None], 0.0, coefs)
        new = _project(scale_s, coefs_s, theta, py, pz)
        done = np.max(np.abs(new - theta)) < tol
        theta = new
        if done:
            break
    y, z, _, _ = _map_xy(scale_s[:, None], coefs_s[:, None, :], theta)
    rms = np.sqrt(np.mean((y - py) ** 2 + (z - pz) ** 2, axis=1))
    return scale_s, coefs_s, rms, ~bad


def _prepare(y, z):
    """Beam/2, draft, area of an immersed half contour; None if degenerate."""
    if len(y) < 2:
        return None
    half_beam = float(y[-1])
    draft = float(-z.min())
    area = 2.0 * _half_area(y, z)
    if half_beam <= 1e-9 * max(draft, 1.0) or draft <= 1e-12 or area <= 1e-12 * max(
            half_beam, draft) ** 2:
        return None
    return half_beam, draft, area


def _fit_many(contours, n_coef: int, n_points: int = 61) -> list[ConformalMap]:
    """Close-fit maps of several immersed half contours (batched); see fit_conformal_map."""
    out: list[ConformalMap | None] = [None] * len(contours)
    idx, pys, pzs, hbs, ts, lews = [], [], [], [], [], []
    for i, (y, z) in enumerate(contours):
        prep = _prepare(np.asarray(y, float), np.asarray(z, float))
        if prep is None:
            out[i] = ConformalMap(0.0, np.zeros(max(n_coef, 2)), "degenerate")
            continue
        hb, t, area = prep
        lew = lewis_form(2 * hb, t, area)
        if n_coef <= 2:
            out[i] = lew.mapping()
            continue
        py, pz = _resample(np.asarray(y, float), np.asarray(z, float), n_points)
        idx.append(i), pys.append(py), pzs.append(pz), hbs.append(hb), ts.append(t)
        lews.append(lew)
    if idx:
        py, pz = np.array(pys), np.array(pzs)
        hb, t = np.array(hbs), np.array(ts)
        lscale = np.array([lw.scale_m for lw in lews])
        lco = np.array([[lw.a1, lw.a3] for lw in lews])
        grid = np.linspace(0.0, np.pi / 2, 721)
        theta0 = _project(lscale, lco, None, py, pz, grid)
        todo = np.arange(len(idx))
        for n in range(int(n_coef), 2, -1):
            if todo.size == 0:
                break
            sc, co, rms, ok = _fit_batch(py[todo], pz[todo], hb[todo], t[todo], n, theta0[todo])
            keep = []
            for k, j in enumerate(todo):
                cm = ConformalMap(float(sc[k]), co[k], "close-fit", float(rms[k]))
                if ok[k] and cm.is_valid():
                    w = list(lews[j].warnings)
                    if n < n_coef:
                        w.append(f"close-fit with {n_coef} coefficients is reentrant; used {n}")
                    out[idx[j]] = ConformalMap(cm.scale_m, cm.coefficients, "close-fit",
                                               cm.fit_rms_m, tuple(w))
                else:
                    keep.append(j)
            todo = np.array(keep, dtype=int)
        for j in todo:  # not mappable: Lewis fallback
            lw = lews[j]
            th = _project(lscale[j:j + 1], lco[j:j + 1], None, py[j:j + 1], pz[j:j + 1], grid)
            ly, lz, _, _ = _map_xy(lw.scale_m, lco[j], th[0])
            rms = float(np.sqrt(np.mean((ly - py[j]) ** 2 + (lz - pz[j]) ** 2)))
            out[idx[j]] = ConformalMap(lw.scale_m, lco[j], "lewis", rms, tuple(
                list(lw.warnings) + ["section is not mappable by a non-reentrant close-fit; "
                                     "fell back to the Lewis form"]))
    return out  # type: ignore[return-value]


def fit_conformal_map(y_half, z_wl, n_coef: int = 8, n_points: int = 61) -> ConformalMap:
    """Close-fit conformal map with ``n_coef`` odd coefficients of an immersed half-section.

    ``y_half`` >= 0 and ``z_wl`` (up, from the waterline, <= 0) run keel -> waterline, the keel
    on the centreline (see :func:`immersed_half_section`). The coefficients minimise the
    distance of the (arc-length resampled) offsets from the mapped contour, with beam and
    draft matched exactly; the contour parameters are found by alternating linear least squares
    and nearest-point projection (iterative close-fit, cf. von Kerczek & Tuck 1969; Journée &
    Adegeest 2003 §4). If the fit is reentrant, fewer coefficients are tried, down to the
    Lewis form (N = 2, clamped if needed), with a warning.
    """
    return _fit_many([(np.asarray(y_half, float), np.asarray(z_wl, float))], n_coef,
                     n_points)[0]
