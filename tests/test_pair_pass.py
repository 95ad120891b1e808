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
    shifted = sim._shift_sums is not None
    ss = np.full((sim.n, 9), np.nan) if shifted else np.zeros((1, 9))
    tail = (k.h, k.mass, k.alpha, sim.alpha_wall, k.eps, sim.alpha_d, delta, k.c0, xsu, xsw,
            corr, gc, rho_g, *out, ss)
    # the build the scene takes (sph/core/cpu.py, family_for)
    fam = family_for("float64", sim._corr is not None, bool(sim.period), shifted)
    if symmetric:
        fam.compute_rates_sym(*head, g.cell_start, g.nx, g.nz, g.period, *tail, column_chunks(g.nx),
                          np.zeros((sim.n, 6)))
    else:
        fam.compute_rates(*head, sim.cell, g.cell_start, g.nx, g.nz, g.period, *tail)
    res = dict(zip(NAMES, out))
    if shifted:
        res["shift_sums"] = ss
    return res


@pytest.fixture(scope="module", params=[
    ("config/scenes/current_alone.yaml", ["resolution.dp=0.04", "physics.eps=0.5"]),
    # shifting's sums in the pair pass, every kind present
    ("config/scenes/current_alone.yaml", ["resolution.dp=0.04", "physics.eps=0.5",
                                          "physics.shifting=0.05"]),
    ("config/scenes/wave_alone.yaml", ["resolution.dp=0.02", "physics.eps=0.5",
                                       "physics.xsph_continuity=true",
                                       "physics.wall_viscosity=0.3"]),
    # periodic in x (the cell list wraps; an odd number of chunks: the last runs alone), the
    # reverse correction and the hydrostatic split on a disordered start
    ("config/scenes/standing_wave.yaml", ["resolution.dp=0.02", "tank.periodic=true",
                                          "fluid.jitter=0.2", "physics.eps=0.5", "physics.gradient_correction=0.5",
                                          "physics.hydrostatic_split=true",
                                          "physics.shifting=0.05"]),
    # the mean form, tapered
    ("config/scenes/standing_wave.yaml", ["resolution.dp=0.02", "tank.periodic=true",
                                          "fluid.jitter=0.2", "physics.eps=0.5", "physics.gradient_correction=0.7",
                                          "physics.correction_form=mean",
                                          "physics.correction_weight=taper"]),
], ids=["current_all_kinds", "current_shifting_sums", "waves_xsph_continuity",
        "periodic_reverse_split_shifting", "periodic_mean_taper"])
def state(request):
    return _state(*request.param)


def test_symmetric_equals_gather(state):
    a, b = _rates(state, False), _rates(state, True)
    for name in a:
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
    for name in one:
        assert np.array_equal(one[name], two[name]), name   # shifting's sums too


def test_column_chunks_are_wide_enough():
    for nx in (1, 2, 3, 5, 9, 450):
        b = column_chunks(nx)
        assert b[0] == 0 and b[-1] == nx and np.all(np.diff(b) >= 1)
        assert np.all(np.diff(b)[:-1] >= 2)   # the chunk between two of a phase takes its writes


def test_the_pair_pass_sums_shiftings_gradients_as_their_own_pass_does(state):
    """With shifting on, both pair passes write the sums that shifting's own neighbour pass
    (shift_sums) takes on the same state: C, grad C, grad u, grad w, grad rho, each within
    1e-11 of its column's largest value (C = 2 and zeros for the kinds that are not fluid)."""
    if state._shift_sums is None:
        pytest.skip("shifting off in this state")
    g, k, S = state.grid, state.k, state.S
    ref = np.full((state.n, 9), np.nan)
    state.loops.shift_sums(S[0], S[1], S[2], S[3], S[4], state.kind, state.cell, g.cell_start,
                           g.nx, g.nz, g.period, k.h, k.mass, state.alpha_d, ref)
    fluid = state.kind == kinds.FLUID
    assert 0.5 < np.median(ref[fluid, 0]) < 1.5 and np.all(ref[~fluid, 0] == 2.0)
    for symmetric in (False, True):
        ss = _rates(state, symmetric)["shift_sums"]
        for c in range(9):
            scale = np.abs(ref[:, c]).max()
            assert scale > 0, c
            np.testing.assert_allclose(ss[:, c], ref[:, c], rtol=0, atol=1e-11 * scale,
                                       err_msg=f"column {c}, symmetric={symmetric}")


@pytest.mark.parametrize("scene,sets", [
    # walls, paddle and the current's kinds within 2h of the fluid: the walls' flag
    ("config/scenes/current_alone.yaml", ["resolution.dp=0.04", "physics.gradient_correction=0.5",
                                          "physics.correction_lag=true"]),
    # periodic, disordered, the mean form tapered, with shifting
    ("config/scenes/standing_wave.yaml", ["resolution.dp=0.02", "tank.periodic=true",
                                          "fluid.jitter=0.2", "physics.gradient_correction=0.7",
                                          "physics.correction_form=mean",
                                          "physics.correction_weight=taper",
                                          "physics.shifting=0.05", "physics.correction_lag=true"]),
], ids=["walls_reverse_switch", "periodic_mean_taper_shifting"])
def test_the_lagged_correction_from_the_pair_pass_is_the_correction_pass(scene, sets):
    """physics.correction_lag: both pair passes sum M and the walls' flag, and the rows
    made from them (correction_from_sums) are the correction pass's rows on the same state
    to rounding; some fluid rows are corrected, some switched off beside a wall."""
    state = _state(scene, sets, steps=10)
    g, k, S = state.grid, state.k, state.S
    args = (state.gc_theta, state.gc == 2, state.gc_taper, state.rho_g, state.z_still)
    ref = np.full((state.n, 5), np.nan)
    state.loops.correction(S[0], S[1], S[4], state.kind, state.cell, g.cell_start, g.nx, g.nz,
                           g.period, k.h, k.mass, state.alpha_d, *args, ref)
    fluid = state.kind == kinds.FLUID
    corrected = fluid & (np.abs(ref[:, 0] - 1.0) > 1e-6)
    assert corrected.sum() > 100
    for symmetric in (False, True):
        ss = np.full((state.n, 13), np.nan)
        sim_ss = state._shift_sums
        state._shift_sums = ss
        try:
            _rates_with(state, symmetric, ss)
        finally:
            state._shift_sums = sim_ss
        rows = np.full((state.n, 5), np.nan)
        state.loops.correction_from_sums(S[1], S[4], state.kind, k.h, *args, ss, rows)
        np.testing.assert_allclose(rows, ref, rtol=0, atol=1e-11,
                                   err_msg=f"symmetric={symmetric}")
    if "current" in scene:   # rows left at I beside the walls, by the flag
        assert np.count_nonzero(fluid & ~corrected) > 10


def _rates_with(sim, symmetric, ss):
    g, k, S = sim.grid, sim.k, sim.S
    out = [np.full(sim.n, np.nan) for _ in NAMES]
    head = (S[0], S[1], S[2], S[3], S[4], sim.pr, sim.cs, sim.irho, sim.hq, sim.kind)
    tail = (k.h, k.mass, k.alpha, sim.alpha_wall, k.eps, sim.alpha_d, sim.delta, k.c0, None,
            None, sim._corr, sim.gc, sim.rho_g, *out, ss)
    fam = family_for("float64", True, bool(sim.period), True)
    if symmetric:
        fam.compute_rates_sym(*head, g.cell_start, g.nx, g.nz, g.period, *tail,
                              column_chunks(g.nx), np.zeros((sim.n, 6)))
    else:
        fam.compute_rates(*head, sim.cell, g.cell_start, g.nx, g.nz, g.period, *tail)
