"""The linear model of a wave crossing a current's transition (sph.analysis.transition)."""
import math

import numpy as np
import pytest

from sph import theory
from sph.analysis.transition import current_transition, transition_over_profile

W = 2 * math.pi / 1.0  # the Umeyama period, T = 1 s
D = 0.3


def _abrupt_step(U1, U2):
    """The step in closed form: phi and q = P phi' - i omega U phi continuous at x = 0."""
    def side(U):
        k = theory.wavenumber(W, D, U)
        s = W - k * U
        return k, s, (s / k) * theory.group_velocity_relative(k, D)
    kp, s1, c1 = side(U1)
    k2, s2, c2 = side(U2)
    P1, P2 = U1 * U1 - c1, U2 * U2 - c2
    km = 2 * W * U1 / P1 - kp  # the equation's -x root on U1
    # a + b = T;  P1 i (kp a + km b) - i W U1 T = (P2 i k2 - i W U2) T, with T = 1
    A = np.array([[1, 1], [1j * P1 * kp, 1j * P1 * km]])
    a, b = np.linalg.solve(A, [1.0, 1j * P2 * k2 - 1j * W * U2 + 1j * W * U1])
    return s2 / (s1 * abs(a)), (W - km * U1) * abs(b) / (s1 * abs(a))


@pytest.mark.parametrize("U", [-0.08, 0.08, -0.2])
def test_a_slow_transition_gives_wave_action(U):
    L = 2 * math.pi / theory.wavenumber(W, D, U)
    r = current_transition(W, D, 0.0, U, 10 * L)
    assert r["H_ratio"] == pytest.approx(theory.wave_action_ratio(W, D, U), rel=2e-5)
    assert r["reflection"] < 1e-3


def test_a_slow_transition_between_two_currents_gives_their_ratio():
    r = current_transition(W, D, -0.005, -0.083, 15.0)
    assert r["H_ratio"] == pytest.approx(
        theory.wave_action_ratio(W, D, -0.083) / theory.wave_action_ratio(W, D, -0.005), rel=2e-5)


@pytest.mark.parametrize("U1,U2", [(0.0, -0.08), (0.0, 0.08), (-0.01, -0.1)])
def test_an_abrupt_step_matches_its_closed_form_and_reflects(U1, U2):
    H, R = _abrupt_step(U1, U2)
    r = current_transition(W, D, U1, U2, 0.0)
    assert r["H_ratio"] == pytest.approx(H, rel=1e-10)
    assert r["reflection"] == pytest.approx(R, rel=1e-10)
    # the integrated equation over a very short transition tends to the jump conditions
    short = current_transition(W, D, U1, U2, 1e-3)
    assert short["H_ratio"] == pytest.approx(H, rel=1e-5)
    assert short["reflection"] == pytest.approx(R, rel=2e-3)
    assert 0.02 < R < 0.1  # a few per cent of the height goes back


def test_action_flux_is_conserved_and_the_reflection_takes_what_wkb_misses():
    # from still water the reflected wave carries action as the incident does, so the
    # transmitted action over the wave-action value is 1 - R^2, whatever the transition
    for ell in (0.0, 0.2, 0.424, 0.85):
        r = current_transition(W, D, 0.0, -0.08, ell)
        assert (r["H_ratio"] / r["wkb_ratio"]) ** 2 + r["reflection"] ** 2 == pytest.approx(
            1.0, abs=1e-7)
    R = [current_transition(W, D, 0.0, -0.08, ell)["reflection"] for ell in (0.0, 0.424, 0.85)]
    assert R[0] > R[1] > R[2]


def test_no_current_no_change_and_bad_length_refused():
    r = current_transition(W, D, 0.0, 0.0, 0.5)
    assert r["H_ratio"] == pytest.approx(1.0, abs=1e-9) and r["reflection"] < 1e-9
    with pytest.raises(ValueError, match="length"):
        current_transition(W, D, 0.0, -0.08, -1.0)


def test_a_measured_profile_is_the_half_cosine_when_it_is_one():
    x = np.linspace(0.8, 1.4, 61)
    U = -0.08 * 0.5 * (1 - np.cos(np.pi * (x - 0.8) / 0.6))
    a = transition_over_profile(W, D, x, U)
    b = current_transition(W, D, 0.0, -0.08, 0.6)
    assert a["H_ratio"] == pytest.approx(b["H_ratio"], rel=1e-5)
    assert a["reflection"] == pytest.approx(b["reflection"], rel=2e-2)
    with pytest.raises(ValueError, match="ascending"):
        transition_over_profile(W, D, [1.0, 0.5], [0.0, -0.08])
