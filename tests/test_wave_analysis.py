"""Wave analysis on synthetic signals with known answers."""
import math

import numpy as np
import pytest

from sph import theory
from sph.analysis.waves import (harmonic_fit, reflection, velocity_stats,
                                wavelength_from_phases)

T, D = 1.0, 0.30
W = 2 * math.pi / T


def synthetic_gauges(x, t, H_i, Kr, U, phase_r=0.7, noise=0.0, seed=0):
    kI = theory.wavenumber(W, D, U)
    kR = theory.wavenumber(W, D, -U)
    rng = np.random.default_rng(seed)
    eta = (H_i / 2 * np.cos(kI * x[None, :] - W * t[:, None])
           + Kr * H_i / 2 * np.cos(-kR * x[None, :] - W * t[:, None] + phase_r)
           + 0.1 * H_i / 2 * np.cos(2 * (kI * x[None, :] - W * t[:, None])))
    return eta + noise * rng.standard_normal(eta.shape)


def test_harmonic_fit_recovers_amplitudes_on_uneven_samples():
    rng = np.random.default_rng(1)
    t = np.sort(rng.uniform(0, 10, 800))
    y = 0.003 + 0.0117 * np.cos(W * t - 0.4) + 0.002 * np.cos(2 * W * t + 1.0)
    a0, B = harmonic_fit(t, y, W)
    assert a0 == pytest.approx(0.003, abs=1e-9)
    assert 2 * abs(B[0]) == pytest.approx(0.0234, rel=1e-9)
    assert np.angle(B[0]) == pytest.approx(-0.4, abs=1e-9)
    assert abs(B[1]) == pytest.approx(0.002, rel=1e-9)


@pytest.mark.parametrize("U", [0.0, 0.08, -0.08, 0.10])
def test_three_gauge_reflection_recovers_kr(U):
    x = np.array([4.119, 4.256, 4.462])
    t = np.arange(0, 10, 0.025)
    eta = synthetic_gauges(x, t, 0.0234, 0.100, U, noise=2e-4)
    B = [harmonic_fit(t, eta[:, p], W)[1][0] for p in range(3)]
    r = reflection(x, B, W, D, U)
    assert r["Kr"] == pytest.approx(0.100, abs=0.002)
    assert r["H_incident"] == pytest.approx(0.0234, rel=0.01)


def test_still_water_wavenumber_misreads_kr_on_a_current():
    """Why the incident and reflected wavenumbers must be apart: with k(U=0) the same
    signal at U = 0.1 m/s is analysed wrongly."""
    x = np.array([4.119, 4.256, 4.462])
    t = np.arange(0, 10, 0.025)
    eta = synthetic_gauges(x, t, 0.0234, 0.100, 0.10)
    B = [harmonic_fit(t, eta[:, p], W)[1][0] for p in range(3)]
    assert abs(reflection(x, B, W, D, 0.0)["Kr"] - 0.100) > 0.01


def test_wavelength_from_gauge_phases():
    x = np.linspace(1.0, 4.5, 12)
    t = np.arange(0, 10, 0.025)
    for U in (0.0, 0.08):
        eta = synthetic_gauges(x, t, 0.0234, 0.0, U)
        B = [harmonic_fit(t, eta[:, p], W)[1][0] for p in range(len(x))]
        L = wavelength_from_phases(x, B)
        assert L == pytest.approx(2 * math.pi / theory.wavenumber(W, D, U), rel=1e-6)


def test_wavelength_with_gauges_over_half_a_wavelength_apart():
    """The opposing scene's gauges (x = 1.5 ... 4.433 m, one gap of 0.619 m against
    L/2 = 0.627 m, k dx = 3.10 rad) with 0.05 rad of phase noise: np.unwrap alone reads a
    step past pi as a step back, and the wavelength comes out far off (the opposing runs'
    "phase fit lost", L +91 %); unwrapping about the theory's phase recovers it."""
    U = -0.08
    k = theory.wavenumber(W, D, U)
    x = np.array([1.5, 2.0, 2.5, 3.0, 3.5, 4.119, 4.244, 4.433])
    noise = np.array([0.0, -0.03, 0.02, 0.0, -0.05, 0.05, -0.02, 0.01])
    B = 0.0117 * np.exp(-1j * (k * x + noise))
    L_true = 2 * math.pi / k
    assert abs(wavelength_from_phases(x, B) / L_true - 1) > 0.2   # the plain unwrap fails
    L = wavelength_from_phases(x, B, k_guess=theory.wavenumber(W, D, U))
    assert L == pytest.approx(L_true, rel=0.01)
    # a guess 20 % off still unwraps right: the fit, not the guess, gives L
    L20 = wavelength_from_phases(x[::-1], B[::-1], k_guess=1.2 * k)
    assert L20 == pytest.approx(L, rel=1e-9)


def test_velocity_stats_crest_trough_and_mean():
    t = np.arange(0, 20, 0.025)
    eta = 0.0117 * np.cos(W * t - 0.3)
    u = 0.08 + 0.05 * np.cos(W * t - 0.3) + 0.005 * np.cos(2 * (W * t - 0.3))
    s = velocity_stats(t, u, eta, W, 5.0, 15.0)
    assert s["mean"] == pytest.approx(0.08, abs=1e-6)
    assert s["crest"] == pytest.approx(0.08 + 0.05 + 0.005, abs=2e-3)
    assert s["trough"] == pytest.approx(0.08 - 0.05 + 0.005, abs=2e-3)
    assert s["amp1"] == pytest.approx(0.05, rel=1e-6)


def test_harmonic_fit_slow_terms_take_a_drift_out_of_the_first_harmonic():
    """A paddle stroke of 16 mm riding on a drift of 4.6 mm/s (the current scenes' slow
    paddle motion): the plain mean reads the drift as 2 b / omega of first
    harmonic; a linear slow term reads the stroke."""
    t = np.arange(8.0, 12.0, 0.025)
    b = 0.0046
    y = 0.008 * np.cos(W * t + 1.2) + b * (t - 8.0)
    _, B0 = harmonic_fit(t, y, W)
    _, B1 = harmonic_fit(t, y, W, slow_degree=1)
    err0 = abs(B0[0] - 0.008 * np.exp(1.2j))
    assert err0 == pytest.approx(2 * b / W, rel=0.02)
    assert 2 * abs(B1[0]) == pytest.approx(0.016, rel=1e-9)
    y2 = y + 0.003 * ((t - 10.0) / 2.0) ** 2
    assert 2 * abs(harmonic_fit(t, y2, W, slow_degree=2)[1][0]) == pytest.approx(0.016, rel=1e-9)
    with pytest.raises(ValueError, match="slow_degree"):
        harmonic_fit(t, y, W, slow_degree=-1)


def test_velocity_stats_reads_an_empty_phase_bin_across_its_neighbours():
    """Samples locked to the period (40 a period, T = 1 s) with the phase on a bin edge
    can leave a bin empty: the crest and trough are read across it, not lost, and equal
    the full sampling's where every bin is filled."""
    from sph.analysis.waves import phase_profile
    t = np.arange(0, 20, 0.025)
    eta = 0.0117 * np.cos(W * t - 0.3)
    u = 0.08 + 0.05 * np.cos(W * t - 0.3) + 0.005 * np.cos(2 * (W * t - 0.3))
    full = velocity_stats(t, u, eta, W, 5.0, 15.0)
    _, prof = phase_profile(t, u, eta, W, 5.0, 15.0)
    assert np.all(np.isfinite(prof))
    ph = np.mod(W * t - 0.3, 2 * np.pi)
    keep = ~((ph > 2 * np.pi * 3 / 40) & (ph < 2 * np.pi * 4 / 40))  # bin 3 emptied
    _, prof_k = phase_profile(t[keep], u[keep], eta[keep], W, 5.0, 15.0)
    assert np.isnan(prof_k).sum() == 1
    s = velocity_stats(t[keep], u[keep], eta[keep], W, 5.0, 15.0)
    assert s["crest"] == pytest.approx(full["crest"], abs=1e-9)   # bin 3 is not beside 0
    assert s["trough"] == pytest.approx(full["trough"], abs=1e-9)
    # the crest's own bin emptied: read across, within the profile's curvature
    keep0 = ~(ph < 2 * np.pi / 40)
    s0 = velocity_stats(t[keep0], u[keep0], eta[keep0], W, 5.0, 15.0)
    assert np.isfinite(s0["crest"])
    assert s0["crest"] == pytest.approx(0.08 + 0.05 + 0.005, abs=3e-3)
    # under half the bins filled: no crest
    half = ph < np.pi * 0.9
    assert np.isnan(velocity_stats(t[half], u[half], eta[half], W, 5.0, 15.0)["crest"])
