"""Wave analysis (DESIGN 5): harmonic fits, wavelength from gauge phases, three-gauge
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


def harmonic_fit(t, y, omega, n_harm=2):
    """Least-squares mean and complex amplitudes B_1..B_n of y(t); NaN samples are dropped."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    ok = np.isfinite(y)
    t, y = t[ok], y[ok]
    cols = [np.ones_like(t)]
    for n in range(1, n_harm + 1):
        cols += [np.cos(n * omega * t), np.sin(n * omega * t)]
    A = np.stack(cols, axis=1)
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    B = np.array([coef[2 * n - 1] - 1j * coef[2 * n] for n in range(1, n_harm + 1)])
    return coef[0], B


def window(T, x, d, U=0.0, t_end=None, ramp_periods=2.0, settle_periods=3.0, g=9.81,
           periods=None):
    """Steady window [t0, t1] at gauge x: after the ramp, the wave front's arrival at the
    group velocity and ``settle_periods`` more; an integer number of periods up to t_end."""
    omega = 2 * math.pi / T
    k = theory.wavenumber(omega, d, U, g)
    cg = theory.group_velocity_relative(k, d, g) + U
    t0 = ramp_periods * T + x / cg + settle_periods * T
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
    rows = []
    for i, gid in enumerate(ds["gauge"].values):
        x = float(ds["gauge_x"].values[i])
        try:
            t0, t1 = window(T, x, d, U, t_end, ramp_periods, settle_periods, g)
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


def wavelength_from_phases(x, B):
    """L = 2 pi / k from a straight-line fit of the unwrapped phase of B against x.

    B = A exp(-i k x) for a progressive wave, so the phase falls by k per metre."""
    x = np.asarray(x, float)
    ph = np.unwrap(np.angle(np.asarray(B)))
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


def velocity_stats(t, u, eta_ref, omega, t0, t1, n_bins=40):
    """Time mean, crest and trough values (phase-averaged at the crest and trough phases of
    ``eta_ref``, the gauge above the probe) and harmonic amplitudes of u over [t0, t1]."""
    t = np.asarray(t, float)
    m = (t >= t0) & (t <= t1)
    tm, um = t[m], np.asarray(u, float)[m]
    a0, B = harmonic_fit(tm, um, omega)
    _, Be = harmonic_fit(tm, np.asarray(eta_ref, float)[m], omega)
    crest_phase = np.angle(Be[0])  # eta_1 = |Be| cos(omega t + angle(Be)): crest at omega t = -angle
    ph = np.mod(omega * tm + crest_phase, 2 * math.pi)  # 0 at the crest, pi at the trough
    bins = np.linspace(0, 2 * math.pi, n_bins + 1)
    idx = np.clip(np.digitize(ph, bins) - 1, 0, n_bins - 1)
    prof = np.array([np.nanmean(um[idx == b]) if np.any(idx == b) else np.nan
                     for b in range(n_bins)])
    centres = 0.5 * (bins[1:] + bins[:-1])
    crest = np.interp(0.0, np.r_[centres - 2 * math.pi, centres],
                      np.r_[prof, prof]) if np.all(np.isfinite(prof)) else np.nan
    trough = np.interp(math.pi, centres, prof) if np.all(np.isfinite(prof)) else np.nan
    return {"mean": a0, "crest": crest, "trough": trough, "amp1": abs(B[0]),
            "amp2": abs(B[1])}
