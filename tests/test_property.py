"""Property-based check of input handling: every random scene is either refused
before it runs, with a message that names a scene key, or it runs a few steps without NaN.
"""
import math
import re

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sph.config import ConfigError, validate
from sph.solver import Simulation

KEY = re.compile(r"\b(resolution|physics|tank|fluid|run|parts|probes)(\.[a-z_0-9\[\]]+)+")


def maybe(strategy):
    return st.one_of(st.none(), strategy)


@st.composite
def scenes(draw, with_bad=True):
    def mostly(_, valid, invalid):
        """``valid`` most of the time; ``invalid`` one time in eight (if ``with_bad``)."""
        bad = with_bad and draw(st.sampled_from([False] * 7 + [True]))
        return draw(invalid) if bad else draw(valid)

    L = draw(st.floats(0.3, 1.6))
    raw = {
        "resolution": {"dp": mostly(draw, st.floats(0.02, 0.06),
                                    st.floats(-0.02, 0.0) | st.floats(0.1, 0.3))},
        "tank": {"length": L},
        "fluid": {"depth": mostly(draw, st.floats(0.25, 0.4), st.floats(-0.1, 0.05))},
        "physics": {"cfl": mostly(draw, st.floats(0.05, 0.5), st.floats(0.51, 0.8)),
                    "alpha": mostly(draw, st.floats(0.0, 0.3), st.floats(-0.05, -0.001)),
                    "h_over_dp": mostly(draw, st.floats(1.2, 2.5), st.floats(0.8, 1.19)),
                    "kappa": mostly(draw, st.floats(5.0, 40.0), st.floats(1.0, 4.9))},
        "run": {"t_end": 1.0, "probe_every": 0.01},
        "probes": {"gauges": [{"id": "g", "x": mostly(draw, st.floats(0.0, L),
                                                      st.floats(L + 0.01, L + 1.0))}],
                   "points": [{"id": "p", "x": 0.2, "z": 0.05}]},
    }
    raw["tank"]["height"] = max(0.05, raw["fluid"]["depth"]
                                + draw(st.floats(-0.05 if with_bad else 0.0, 0.4)))
    if draw(st.booleans()):
        raw["parts"] = {"piston": {"H": draw(st.floats(0.001, 0.3)),
                                   "T": draw(st.floats(0.1, 3.0))}}
    if with_bad and draw(st.sampled_from([False] * 9 + [True])):
        raw["physics"][draw(st.sampled_from(["kapa", "aplha", "cfl_max"]))] = 1.0
    return raw


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
def test_random_scene_is_refused_by_key_or_runs_finite(raw):
    try:
        cfg = validate(raw)
        sim = Simulation(cfg)
    except ConfigError as e:
        assert KEY.search(str(e)), f"refusal without a key name: {e}"
        return
    if sim.n > 15000:  # valid but too big to step here; building it was the check
        return
    steps = 0
    while steps < 8:
        sim.sort()
        euler = sim.advance()
        sim.integrate(euler)
        steps += 1
    assert np.all(np.isfinite(sim.S)), "NaN after a few steps"
    assert math.isfinite(sim.dt) and sim.dt > 0


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes(with_bad=False))
def test_in_range_scene_runs_unless_its_wave_is_refused(raw):
    """Every key in its range: the run goes, unless the wave itself is refused (breaking,
    blocked, or under one particle spacing high), which names parts.piston."""
    try:
        sim = Simulation(validate(raw))
    except ConfigError as e:
        assert "parts.piston" in str(e), str(e)
        return
    for _ in range(5):
        sim.sort()
        sim.integrate(sim.advance())
    assert np.all(np.isfinite(sim.S))
