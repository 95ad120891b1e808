"""Property-based check of input handling (issue 7): every random scene is either refused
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
def scenes(draw):
    raw = {
        "resolution": {"dp": draw(st.floats(-0.02, 0.12))},
        "tank": {"length": draw(st.floats(0.3, 1.6)), "height": draw(st.floats(0.1, 0.8))},
        "fluid": {"depth": draw(st.floats(-0.1, 0.5))},
        "physics": {"cfl": draw(st.floats(-0.1, 0.5)), "alpha": draw(st.floats(-0.05, 0.3)),
                    "h_over_dp": draw(st.floats(0.8, 3.5)),
                    "kappa": draw(st.floats(3.0, 45.0))},
        "run": {"t_end": 1.0, "probe_every": 0.01},
        "probes": {"gauges": [{"id": "g", "x": draw(st.floats(-0.2, 1.8))}],
                   "points": [{"id": "p", "x": 0.2, "z": 0.05}]},
    }
    if draw(st.booleans()):
        raw["parts"] = {"piston": {"H": draw(st.floats(0.001, 0.3)),
                                   "T": draw(st.floats(0.1, 3.0))}}
    if draw(st.integers(0, 9)) == 0:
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
