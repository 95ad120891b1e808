"""Theory module against the independent test vectors of data/theory/reference_numbers.json."""
import json
import math
from pathlib import Path

import numpy as np
import pytest

from sph import theory as th

REF = json.loads((Path(__file__).parents[1] / "data/theory/reference_numbers.json").read_text())
W = 2 * math.pi / REF["conditions"]["T"]
D = REF["conditions"]["d"]
H = REF["conditions"]["H"]
SW = REF["still_water"]


def test_still_water_dispersion_and_piston_transfer():
    k = th.wavenumber(W, D)
    assert k == pytest.approx(SW["k"], rel=1e-6)
    assert 2 * math.pi / k == pytest.approx(SW["L"], rel=1e-6)
    assert th.piston_transfer(k, D) == pytest.approx(SW["Q"], rel=1e-6)


def test_evanescent_roots_and_sum():
    np.testing.assert_allclose(th.evanescent_roots(W, D, 5), SW["evanescent_k"], rtol=1e-6)
    for n in (5, 20, 100):
        assert th.evanescent_sum(W, D, n) == pytest.approx(SW[f"evanescent_sum_{n}"], rel=1e-6)
    # away from the paddle every mode decays at least as fast as the first, exp(-k_1 x)
    x = 0.03
    d_x = th.evanescent_sum(W, D, 20, x=x)
    assert d_x < math.exp(-SW["evanescent_k"][0] * x) * th.evanescent_sum(W, D, 20)
    assert d_x > 0.5 * math.exp(-SW["evanescent_k"][0] * x) * th.evanescent_sum(W, D, 1)


@pytest.mark.parametrize("U", ["+0.08", "-0.08", "+0.10", "-0.10"])
def test_doppler_dispersion_and_wave_action(U):
    r = REF["current"][U]
    u = float(U)
    k = th.wavenumber(W, D, u)
    assert k == pytest.approx(r["k"], rel=1e-6)
    assert W - k * u == pytest.approx(r["sigma"], rel=1e-6)
    assert th.wave_action_ratio(W, D, u) == pytest.approx(r["height_ratio_wave_action"], rel=1e-6)


@pytest.mark.parametrize("U", ["+0.00", "+0.08", "-0.08"])
def test_fenton_on_a_current(U):
    r = REF["fenton_stream_function"]["cases"][U]
    f = th.FentonCurrent(H, 1.0, D, float(U), N=12)
    assert f.L == pytest.approx(r["L"], rel=1e-4)
    uc, ut = f.crest_trough_u(REF["fenton_stream_function"]["probe_z_m"])
    np.testing.assert_allclose(uc, r["u_crest_m_s"], atol=1e-4 * 0.1 + 1e-5)
    np.testing.assert_allclose(ut, r["u_trough_m_s"], atol=1e-5)


def test_stokes2_reduces_to_linear_theory_for_small_waves():
    s = th.Stokes2(1e-4, 1.0, D, 0.0)
    k = SW["k"]
    assert s.eta(0.0, 0.0) == pytest.approx(0.5e-4, rel=1e-3)
    u, w = s.velocity(0.0, D, 0.0)
    assert u == pytest.approx(0.5e-4 * W / math.tanh(k * D), rel=1e-3)
    # crest higher than trough is deep at second order
    s2 = th.Stokes2(H, 1.0, D, 0.08)
    assert s2.eta(0.0, 0.0) > -s2.eta(s2.L / 2, 0.0)
    assert s2.L == pytest.approx(REF["current"]["+0.08"]["L"], rel=1e-6)


def test_blocked_and_breaking_waves_are_refused_with_the_limit():
    Ub = th.blocking_current(W, D)
    assert -0.45 < Ub < -0.3
    with pytest.raises(th.WaveError, match="weaker than"):
        th.wavenumber(W, D, Ub - 0.01)
    th.wavenumber(W, D, Ub + 0.01)  # just short of blocking still has a root
    with pytest.raises(th.WaveError, match="Miche"):
        th.check_wave(0.18, 1.0, D)  # limit 0.142 L tanh kd = 0.171 m
    th.check_wave(0.16, 1.0, D)
