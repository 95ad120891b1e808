"""The paddle's slow-part filter (the drift guard).

The absorbing laws need the slow part of X_w (the D_ev term acts on X_w less it) and of the
gauge signal (its mean is not a wave). Taken with a first-order high-pass over 2.5 T, a slow
ramp of X_w is fed back as velocity with a loop gain gain * D_ev * tau_hp over 1 at the
workflow's resolutions, and the paddle's slow motion grows. The period mean passes the wave
untouched and keeps that loop stable. These tests run the paddle's own control law with a
quiet tank (no fluid), so nothing but the law moves the paddle.
"""
import math
import types

import numpy as np
import pytest

from sph.config import load_scene
from sph.parts.piston import PeriodMean, Piston, SlowMean
from sph.scene import constants


def test_period_mean_removes_the_wave_and_follows_a_ramp():
    rng = np.random.default_rng(7)
    w = 2 * math.pi
    m = PeriodMean(1.0)
    t, errs = 0.0, []
    while t < 6.0:
        y = 0.3 + 0.01 * t + 0.02 * math.cos(w * t + 0.4) + 0.005 * math.sin(2 * w * t)
        v = m.value(t, y)
        if t > 1.0:
            errs.append(v - (0.3 + 0.01 * (t - 0.5)))   # a ramp's mean lags by T/2
        m.add(t, y)
        t += rng.uniform(2e-4, 3e-3)                       # uneven steps, as the solver's
    assert max(abs(e) for e in errs) < 1e-6
    # and it keeps only about one period of samples
    assert len(m._t) < 1.0 / 2e-4 + 3


def _quiet_paddle(dp, slow_filter, t_end=40.0, dt=1e-3, kick=0.005, extra=()):
    cfg = load_scene("config/scenes/absorbing_paddle.yaml",
                     [f"resolution.dp={dp}", f"parts.piston.slow_filter={slow_filter}",
                      "parts.piston.absorption=seed", *extra])
    p = Piston(cfg, constants(cfg))
    p.measure = lambda sim: 0.0      # still water at the gauge
    p.target = lambda t: 0.0         # no wave asked for, at the face
    p.target_at_gauge = lambda t: 0.0  # nor at the gauge
    sim = types.SimpleNamespace(paddle_u=0.0)
    xs, t = [], 0.0
    for i in range(int(round(t_end / dt))):
        p.before_forces(sim, t)
        if i == 0:
            p.V += kick / dt         # displace the paddle by `kick` in the first step
        p.after_step(sim, t, dt)
        t += dt
        xs.append(p.X)
    return np.array(xs)


@pytest.mark.parametrize("dp", [0.02, 0.01])
def test_seed_law_returns_a_displaced_paddle_to_rest(dp):
    x = _quiet_paddle(dp, "period")
    n = len(x)
    assert np.max(np.abs(x)) < 0.006                 # no overshoot past the kick
    assert np.max(np.abs(x[n // 2:])) < 1e-4         # back at rest (within 0.1 mm) by 20 s


@pytest.mark.parametrize("dp", [0.02, 0.01])
def test_first_order_high_pass_makes_the_slow_loop_grow(dp):
    # the earlier first-order scheme with the earlier gauge 3 dp from the face: loop gain
    # 1.03 (dp 0.02) and 1.39 (dp 0.01)
    x = _quiet_paddle(dp, "first_order", extra=("parts.piston.gauge_offset_dp=3",))
    assert np.max(np.abs(x[len(x) // 2:])) > 0.03    # a 5 mm kick grows past 30 mm


def test_trend_corrected_period_mean_follows_a_ramp_without_lag():
    rng = np.random.default_rng(11)
    w = 2 * math.pi
    m = SlowMean(1.0, trend=True)   # what slow_filter period_trend uses
    t, errs = 0.0, []
    while t < 8.0:
        y = 0.3 + 0.01 * t + 0.02 * math.cos(w * t + 0.4) + 0.005 * math.sin(2 * w * t)
        v = m.value(t, y)
        if t > 2.0:
            errs.append(v - (0.3 + 0.01 * t))             # no lag on a linear trend
        m.add(t, y)
        t += rng.uniform(2e-4, 3e-3)
    assert max(abs(e) for e in errs) < 1e-6


@pytest.mark.parametrize("dp", [0.02, 0.01])
def test_trend_filter_returns_a_displaced_paddle_to_rest(dp):
    x = _quiet_paddle(dp, "period_trend")
    n = len(x)
    assert np.max(np.abs(x)) < 0.006
    assert np.max(np.abs(x[n // 2:])) < 1e-4

