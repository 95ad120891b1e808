"""The symmetric pair pass gives the gather pass's rates.

Both passes run on the same particle state, taken after 40 steps of a scene, so that the
particles are off the lattice and every kind is present: fluid, wall, paddle, inlet and
outlet buffers and the imposed-pressure walls of the current generator. A pair met twice or
not at all, a sign error in a term sent to j, or a receiver rule wrong for one kind moves
the rates far more than rounding does.
"""
import numpy as np
import pytest

from sph._numba import set_threads
from sph.config import load_scene
from sph.core import kinds
from sph.core.cpu import family_for
from sph.core.rates import column_chunks
from sph.solver import Simulation

NAMES = ("ax", "az", "drho", "xu", "xw", "mu_max")


def _state(scene, sets, steps=40):
    sim = Simulation(load_scene(scene, sets))
    for _ in range(steps):
        sim.sort()
        sim.integrate(sim.advance())
    sim.sort()
    sim.advance()
    return sim


def _rates(sim, symmetric, delta=0.1):
    g, k, S = sim.grid, sim.k, sim.S
    xsu, xsw = (sim.xs[0], sim.xs[1]) if sim.xsph_continuity else (None, None)
    out = [np.full(sim.n, np.nan) for _ in NAMES]
    head = (S[0], S[1], S[2], S[3], S[4], sim.pr, sim.cs, sim.irho, sim.hq, sim.kind)
    corr = sim._corr if sim._corr is not None else np.zeros((1, 5))
    gc, rho_g = (sim.gc, sim.rho_g) if sim._corr is not None else (0, 0.0)
    tail = (k.h, k.mass, k.alpha, sim.alpha_wall, k.eps, sim.alpha_d, delta, k.c0, xsu, xsw,
            corr, gc, rho_g, *out)
    # the build the scene takes (sph/core/cpu.py, family_for)
    fam = family_for("float64", sim._corr is not None, bool(sim.period))
    if symmetric:
        fam.compute_rates_sym(*head, g.cell_start, g.nx, g.nz, g.period, *tail, column_chunks(g.nx),
                          np.zeros((sim.n, 6)))
    else:
        fam.compute_rates(*head, sim.cell, g.cell_start, g.nx, g.nz, g.period, *tail)
    return dict(zip(NAMES, out))


@pytest.fixture(scope="module", params=[
    ("config/scenes/current_alone.yaml", ["resolution.dp=0.04", "physics.eps=0.5"]),
    ("config/scenes/wave_alone.yaml", ["resolution.dp=0.02", "physics.eps=0.5",
                                       "physics.xsph_continuity=true",
                                       "physics.wall_viscosity=0.3"]),
    # periodic in x (the cell list wraps; an odd number of chunks: the last runs alone), the
    # reverse correction and the hydrostatic split on a disordered start
    ("config/scenes/standing_wave.yaml", ["resolution.dp=0.02", "tank.periodic=true",
                                          "fluid.jitter=0.2", "physics.eps=0.5", "physics.gradient_correction=0.5",
                                          "physics.hydrostatic_split=true"]),
    # the mean form, tapered
    ("config/scenes/standing_wave.yaml", ["resolution.dp=0.02", "tank.periodic=true",
                                          "fluid.jitter=0.2", "physics.eps=0.5", "physics.gradient_correction=0.7",
                                          "physics.correction_form=mean",
                                          "physics.correction_weight=taper"]),
], ids=["current_all_kinds", "waves_xsph_continuity", "periodic_reverse_split",
        "periodic_mean_taper"])
def state(request):
    return _state(*request.param)


def test_symmetric_equals_gather(state):
    a, b = _rates(state, False), _rates(state, True)
    for name in NAMES:
        scale = np.abs(a[name]).max()
        assert scale > 0, name
        assert np.all(np.isfinite(b[name])), name
        np.testing.assert_allclose(b[name], a[name], rtol=0, atol=1e-11 * scale, err_msg=name)


def test_symmetric_gives_imposed_kinds_nothing(state):
    b = _rates(state, True)
    imposed = np.isin(state.kind, [kinds.BUFFER_IN, kinds.BUFFER_OUT, kinds.WALL_IMPOSED])
    walls = np.isin(state.kind, [kinds.WALL, kinds.PADDLE])
    for name in NAMES:
        assert np.all(b[name][imposed] == 0.0), name
    for name in ("ax", "az", "xu", "xw"):
        assert np.all(b[name][walls] == 0.0), name
    assert np.abs(b["drho"][walls]).max() > 0          # the walls' continuity is there


def test_symmetric_result_does_not_depend_on_thread_count(state):
    prev = set_threads(None)
    try:
        set_threads(1)
        one = _rates(state, True)
        set_threads(2)
        two = _rates(state, True)
    finally:
        set_threads(prev)
    for name in NAMES:
        assert np.array_equal(one[name], two[name]), name


def test_column_chunks_are_wide_enough():
    for nx in (1, 2, 3, 5, 9, 450):
        b = column_chunks(nx)
        assert b[0] == 0 and b[-1] == nx and np.all(np.diff(b) >= 1)
        assert np.all(np.diff(b)[:-1] >= 2)   # the chunk between two of a phase takes its writes
