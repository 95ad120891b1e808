"""Wave analysis: harmonic fits, wavelength from gauge phases, three-gauge
reflection analysis, velocity-probe statistics.

Harmonic fit over a window: eta(t) ~ a0 + sum_{n=1,2} (a_n cos n omega t + b_n sin n omega t),
by least squares on the (possibly uneven) sample times. The complex amplitude of harmonic n is
B_n = a_n - i b_n, so that eta_n = Re(B_n exp(i n omega t)); height H_n = 2 |B_n|.

Reflection (Mansard and Funke 1980, least squares over >= 3 gauges): at the first harmonic,
B(x_p) = A_I exp(-i k_I x_p) + A_R exp(+i k_R x_p), with k_I the wavenumber of the incident
wave on the current U and k_R that of the reflected wave, which travels against it
(k_R = k(omega, d, -U)). K_r = |A_R| / |A_I|.
"""
from __future__ import annotations

import math

import numpy as np

from .. import theory
from .current import profile_ids


def harmonic_fit(t, y, omega, n_harm=2, slow_degree=0):
    """Least-squares mean and complex amplitudes B_1..B_n of y(t); NaN samples are dropped.

    ``slow_degree`` > 0 fits a polynomial of that degree in t alongside the harmonics, so
    that a slow motion in the window (a drift, a seiche much longer than the window) is not
    read as part of the first harmonic. A plain mean (degree 0) over whole periods reads a
    trend b t as a first harmonic of amplitude 2 b / omega; the paddle's slow motion in the
    current scenes is enough for that to be up to 20 % of its stroke in a 4 s window
    (docs/notes/paddle-stroke-fit.md). The returned mean is then the
    polynomial's value at the middle of the window."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    ok = np.isfinite(y)
    t, y = t[ok], y[ok]
    if slow_degree < 0:
        raise ValueError(f"slow_degree must be >= 0, got {slow_degree}")
    cols = [np.ones_like(t)]
    if slow_degree:  # powers of t scaled to [-1, 1] over the window, for conditioning
        s = (t - 0.5 * (t.min() + t.max())) / max(0.5 * float(np.ptp(t)), 1e-12)
        cols += [s ** p for p in range(1, slow_degree + 1)]
    for n in range(1, n_harm + 1):
        cols += [np.cos(n * omega * t), np.sin(n * omega * t)]
    A = np.stack(cols, axis=1)
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    j = slow_degree
    B = np.array([coef[j + 2 * n - 1] - 1j * coef[j + 2 * n] for n in range(1, n_harm + 1)])
    return coef[0], B


def window(T, x, d, U=0.0, t_end=None, ramp_periods=2.0, settle_periods=3.0, g=9.81,
           periods=None, t_ready=0.0):
    """Steady window [t0, t1] at gauge x: after the paddle's ramp and the current's
    (``t_ready``: the current generator's t0), the travel time to x at the group velocity and
    ``settle_periods`` more; an integer number of periods up to t_end. The waves then seen at
    x left the paddle after the current stopped changing."""
    omega = 2 * math.pi / T
    k = theory.wavenumber(omega, d, U, g)
    cg = theory.group_velocity_relative(k, d, g) + U
    t0 = max(ramp_periods * T, t_ready) + x / cg + settle_periods * T
    if t_end is None:
        t_end = t0 + (periods or 10) * T
    n = int(math.floor((t_end - t0) / T + 1e-9))
    if periods:
        n = min(n, periods)
    if n < 2:
        raise ValueError(f"window at x = {x:g} m: fewer than 2 steady periods before "
                         f"t_end = {t_end:g} s (starts at {t0:.3g} s)")
    return t0, t0 + n * T


def gauge_harmonics(ds, T, d, U=0.0, ramp_periods=2.0, settle_periods=3.0, g=9.81):
    """Per gauge: window, mean, H1, phase1, H2 (first and second harmonic heights)."""
    omega = 2 * math.pi / T
    t = ds["time"].values
    t_end = float(t[-1])
    t_ready = float(ds.attrs.get("current_t0", 0.0))
    rows = []
    for i, gid in enumerate(ds["gauge"].values):
        x = float(ds["gauge_x"].values[i])
        try:
            t0, t1 = window(T, x, d, U, t_end, ramp_periods, settle_periods, g,
                            t_ready=t_ready)
        except ValueError:
            rows.append({"gauge": str(gid), "x": x, "t0": np.nan, "t1": np.nan,
                         "mean": np.nan, "H1": np.nan, "phase1": np.nan, "H2": np.nan,
                         "B1": np.nan})
            continue
        m = (t >= t0) & (t <= t1)
        a0, B = harmonic_fit(t[m], ds["eta"].values[m, i], omega)
        rows.append({"gauge": str(gid), "x": x, "t0": t0, "t1": t1, "mean": a0,
                     "H1": 2 * abs(B[0]), "phase1": float(np.angle(B[0])),
                     "H2": 2 * abs(B[1]), "B1": B[0]})
    return rows


def wavelength_from_phases(x, B, k_guess=None):
    """L = 2 pi / k from a straight-line fit of the unwrapped phase of B against x.

    B = A exp(-i k x) for a progressive wave, so the phase falls by k per metre. Gauges
    further apart than L/2 make np.unwrap alone ambiguous (a step of k dx > pi is read as
    k dx - 2 pi): with ``k_guess`` (the theory's wavenumber) the phase of B exp(i k_guess x),
    which changes only by (k - k_guess) dx between gauges, is unwrapped instead, so that the
    gauges may be up to pi / |k - k_guess| apart."""
    x = np.asarray(x, float)
    B = np.asarray(B, complex)
    order = np.argsort(x)
    x, B = x[order], B[order]
    if k_guess is None:
        ph = np.unwrap(np.angle(B))
    else:
        ph = np.unwrap(np.angle(B * np.exp(1j * k_guess * x))) - k_guess * x
    slope = np.polyfit(x, ph, 1)[0]
    return 2 * math.pi / abs(slope)


def reflection(x, B, omega, d, U=0.0, g=9.81):
    """Incident and reflected complex amplitudes and K_r from gauges at x with amplitudes B."""
    x = np.asarray(x, float)
    kI = theory.wavenumber(omega, d, U, g)
    kR = theory.wavenumber(omega, d, -U, g)
    A = np.stack([np.exp(-1j * kI * x), np.exp(1j * kR * x)], axis=1)
    (aI, aR), *_ = np.linalg.lstsq(A, np.asarray(B, complex), rcond=None)
    return {"H_incident": 2 * abs(aI), "H_reflected": 2 * abs(aR), "Kr": abs(aR) / abs(aI),
            "k_incident": kI, "k_reflected": kR}


def phase_profile(t, y, eta_ref, omega, t0, t1, n_bins=40):
    """Phase average of y over [t0, t1] against the phase of ``eta_ref``'s first harmonic:
    returns bin centres (0 = crest of eta_ref, pi = trough) and the mean of y in each bin."""
    t = np.asarray(t, float)
    m = (t >= t0) & (t <= t1)
    tm, ym = t[m], np.asarray(y, float)[m]
    _, Be = harmonic_fit(tm, np.asarray(eta_ref, float)[m], omega)
    # eta_1 = |Be| cos(omega t + angle(Be)): the crest is where omega t + angle(Be) = 0
    ph = np.mod(omega * tm + np.angle(Be[0]), 2 * math.pi)
    bins = np.linspace(0, 2 * math.pi, n_bins + 1)
    idx = np.clip(np.digitize(ph, bins) - 1, 0, n_bins - 1)
    prof = np.array([np.nanmean(ym[idx == b]) if np.any(idx == b) else np.nan
                     for b in range(n_bins)])
    return 0.5 * (bins[1:] + bins[:-1]), prof


def velocity_stats(t, u, eta_ref, omega, t0, t1, n_bins=40):
    """Time mean, crest and trough values (phase-averaged at the crest and trough phases of
    ``eta_ref``, the gauge above the probe) and harmonic amplitudes of u over [t0, t1]."""
    t = np.asarray(t, float)
    m = (t >= t0) & (t <= t1)
    a0, B = harmonic_fit(t[m], np.asarray(u, float)[m], omega)
    centres, prof = phase_profile(t, u, eta_ref, omega, t0, t1, n_bins)
    # a bin the samples miss (a sampling locked to the period can leave one empty) is read
    # across from its neighbours, periodically; under half the bins filled gives none
    ok = np.isfinite(prof)
    if ok.sum() >= n_bins // 2:
        c, p = centres[ok], prof[ok]
        cc, pp = np.r_[c - 2 * math.pi, c, c + 2 * math.pi], np.r_[p, p, p]
        crest, trough = np.interp(0.0, cc, pp), np.interp(math.pi, cc, pp)
    else:
        crest = trough = np.nan
    return {"mean": a0, "crest": crest, "trough": trough, "amp1": abs(B[0]),
            "amp2": abs(B[1])}


def fit_window(ds, gauge_ids, omega, t0, t1):
    """First-harmonic complex amplitudes of the named gauges over [t0, t1]."""
    ids = list(map(str, ds["gauge"].values))
    t = ds["time"].values
    m = (t >= t0) & (t <= t1)
    xs, Bs = [], []
    for gid in gauge_ids:
        i = ids.index(gid)
        xs.append(float(ds["gauge_x"].values[i]))
        Bs.append(harmonic_fit(t[m], ds["eta"].values[m, i], omega)[1][0])
    return np.array(xs), np.array(Bs)


def wave_metrics(ds, H, T, d, U=0.0, gauge="g_3L",
                 array=("g_3L", "g_3L+L/10", "g_3L+L/4"), x_range=None):
    """The error metrics of a wave run against Fenton theory at (H, T, d, U).

    L and the decay are fitted over the gauges in ``x_range``: by default 0.9-4.5 m, and
    from 0.7 m past the opening nearer the paddle where the run has a current generator
    (1.5 m in the Umeyama scenes), so that the fit leaves out the change of the waves over
    the opening (docs/method.md, height along the tank)."""
    if x_range is None:
        x_range = (0.9, 4.5)
        if "current_x_inlet" in ds.attrs:
            x_open = min(float(ds.attrs["current_x_inlet"]), float(ds.attrs["current_x_outlet"]))
            x_range = (max(0.9, x_open + 0.7 - 1e-9), 4.5)
    omega = 2 * math.pi / T
    fen = theory.FentonCurrent(H, T, d, U)
    rows = [r for r in gauge_harmonics(ds, T, d, U) if np.isfinite(r["H1"])]
    by_id = {r["gauge"]: r for r in rows}
    g = by_id[gauge]
    along = [r for r in rows if x_range[0] <= r["x"] <= x_range[1]]
    L = wavelength_from_phases([r["x"] for r in along], [r["B1"] for r in along],
                               k_guess=theory.wavenumber(omega, d, U))
    xs = np.array([r["x"] for r in along])
    Hs = np.array([r["H1"] for r in along])
    decay_per_L = 1.0 - math.exp(np.polyfit(xs, np.log(Hs), 1)[0] * fen.L)
    x_a, B_a = fit_window(ds, array, omega, g["t0"], g["t1"])
    refl = reflection(x_a, B_a, omega, d, U)
    gi = list(map(str, ds["gauge"].values)).index(gauge)
    ids = list(map(str, ds["probe"].values))
    cols = [ids.index(p) for p in profile_ids(ds)]
    z = ds["probe_z"].values[cols]
    st = [velocity_stats(ds["time"].values, ds["u"].values[:, i], ds["eta"].values[:, gi],
                         omega, g["t0"], g["t1"]) for i in cols]
    uc, ut = fen.crest_trough_u(z)
    scale = np.ptp(np.r_[uc, ut])
    crest = np.array([s["crest"] for s in st])
    trough = np.array([s["trough"] for s in st])
    mean = np.array([s["mean"] for s in st])
    nrmse = lambda a, b: float(np.sqrt(np.nanmean((a - b) ** 2)) / scale)  # noqa: E731
    return {
        "H_gauge_m": g["H1"], "H_rel_error": g["H1"] / H - 1.0,
        "L_phases_m": L, "L_fenton_m": fen.L, "L_rel_error": L / fen.L - 1.0,
        "Kr": refl["Kr"], "H_incident_m": refl["H_incident"],
        "decay_per_wavelength": decay_per_L,
        "u_crest_nrmse": nrmse(crest, uc), "u_trough_nrmse": nrmse(trough, ut),
        "u_mean_nrmse": nrmse(mean, np.full_like(mean, U)),
        "u_crest_max_abs_error": float(np.nanmax(np.abs(crest - uc))),
        "u_trough_max_abs_error": float(np.nanmax(np.abs(trough - ut))),
        "window_s": f"{g['t0']:.2f}-{g['t1']:.2f}", "mean_level_m": g["mean"],
        "z_m": z.tolist(), "u_crest_m_s": crest.tolist(), "u_trough_m_s": trough.tolist(),
        "u_mean_m_s": mean.tolist(), "u_crest_fenton_m_s": uc.tolist(),
        "u_trough_fenton_m_s": ut.tolist(),
    }


def incident_envelope(ds, H, T, d, U=0.0, array=("g_3L", "g_3L+L/10", "g_3L+L/4"),
                      periods=4, step_periods=2, t_from=None):
    """Incident and reflected heights from the three-gauge split in sliding windows."""
    omega = 2 * math.pi / T
    t = ds["time"].values
    ids = list(map(str, ds["gauge"].values))
    x0 = float(ds["gauge_x"].values[ids.index(array[0])])
    t_start = t_from if t_from is not None else window(T, x0, d, U, float(t[-1]),
                                                          t_ready=float(ds.attrs.get(
                                                              "current_t0", 0.0)))[0]
    out = []
    ts = t_start
    while ts + periods * T <= t[-1] + 1e-9:
        x_a, B_a = fit_window(ds, array, omega, ts, ts + periods * T)
        r = reflection(x_a, B_a, omega, d, U)
        out.append({"t_mid": ts + 0.5 * periods * T, "H_incident": r["H_incident"],
                    "H_reflected": r["H_reflected"], "Kr": r["Kr"]})
        ts += step_periods * T
    return out


def scene_current(cfg, U=None):
    """The current U [m/s] a run's waves ride on: ``U`` if given, else the scene's
    ``parts.current.U`` (0 without a current generator)."""
    if U is not None:
        return float(U)
    cur = (cfg.get("parts") or {}).get("current")
    return float(cur["U"]) if cur else 0.0


def target_height(cfg, U=None):
    """The wave height [m] a run should show on its current: ``parts.piston.H`` when
    ``H_at`` is ``current`` or there is no current, else H times the wave-action ratio."""
    pc = cfg["parts"]["piston"]
    U = scene_current(cfg, U)
    if pc.get("H_at", "paddle") == "current" or U == 0.0:
        return pc["H"]
    return pc["H"] * theory.wave_action_ratio(2 * math.pi / pc["T"], cfg["fluid"]["depth"], U)
