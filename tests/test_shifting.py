"""Particle shifting (physics.shifting; sph/core/shifting.py) and the disordered start
(fluid.jitter): the shift evens the particles out, leaves the free surface where it is, and
carries the density along with the particle."""
import numpy as np
import pytest

from sph.config import load_scene
from sph.core import kinds
from sph.scene import hydrostatic_density
from sph.solver import Simulation

SCENE = "config/scenes/still_water.yaml"


def _sim(*sets):
    sim = Simulation(load_scene(SCENE, ["resolution.dp=0.02", *sets]))
    sim.sort()
    return sim


def _interior_c_spread(sim):
    sim._shift_sums[:] = 0.0
    from sph.core.shifting import shift_sums
    g, k, S = sim.grid, sim.k, sim.S
    shift_sums(S[0], S[1], S[2], S[3], S[4], sim.kind, sim.cell, g.cell_start, g.nx, g.nz, g.period,
               k.h, k.mass, sim.alpha_d, sim._shift_sums)
    fl = sim.kind == kinds.FLUID
    deep = fl & (S[1] < k.depth - 3 * k.h) & (S[1] > 3 * k.h) & (S[0] > 3 * k.h) & (
        S[0] < sim.cfg["tank"]["length"] - 3 * k.h)
    return np.std(sim._shift_sums[deep, 0])


def test_the_jitter_moves_each_site_within_its_bound_and_repeats():
    a = _sim("fluid.jitter=0.2")
    b = _sim("fluid.jitter=0.2")
    c = _sim()
    for s in (a, b, c):  # back to the start's order
        o = np.argsort(s.pid)
        s.S[:] = s.S[:, o]
        s.kind[:] = s.kind[o]
    fl = c.kind == kinds.FLUID
    d = np.abs(a.S[:2, fl] - c.S[:2, fl])
    assert np.array_equal(a.S, b.S)
    assert d.max() <= 0.2 * 0.02 + 1e-12 and d.mean() > 0.05 * 0.02
    # the density is the hydrostatic one at the particle's new depth
    assert np.allclose(a.S[4, fl], hydrostatic_density(a.S[1, fl], a.k.depth, a.k), rtol=1e-12)


def test_shifting_evens_out_a_disordered_start_and_keeps_the_surface():
    sim = _sim("fluid.jitter=0.2", "physics.shifting=0.05")
    spread0 = _interior_c_spread(sim)
    fl = sim.kind == kinds.FLUID
    top = fl & (sim.S[1] > sim.k.depth - 0.5 * sim.k.dp)
    z_top0 = sim.S[1][top].mean()
    pid_top = set(sim.pid[top])
    z_start = np.empty(sim.n)
    z_start[sim.pid] = sim.S[1]
    for _ in range(40):   # the shift takes the sums of the last pair pass
        sim.sort()
        sim.shift()
        sim.eos()
        sim.rates()
    spread = _interior_c_spread(sim)
    assert spread < 0.5 * spread0, (spread, spread0)
    fl = sim.kind == kinds.FLUID
    top = fl & np.isin(sim.pid, list(pid_top))
    # the surface row keeps its mean height: its normal shift is taken out
    assert abs(sim.S[1][top].mean() - z_top0) < 0.02 * sim.k.dp
    # the Taylor step carries the hydrostatic density with the particle (deep fluid, where
    # the density's gradient is the hydrostatic one)
    deep = fl & (sim.S[1] < sim.k.depth - 3 * sim.k.h)
    want = hydrostatic_density(sim.S[1][deep], sim.k.depth, sim.k)
    before = hydrostatic_density(z_start[sim.pid[deep]], sim.k.depth, sim.k)
    err = np.median(np.abs(sim.S[4][deep] - want))
    kept = np.median(np.abs(before - want))  # the error had the density stayed behind
    assert kept > 0 and err < 0.3 * kept, (err, kept)
    assert np.all(sim.S[2][fl] == 0.0) and np.all(sim.S[3][fl] == 0.0)


def test_shifting_is_off_by_default():
    sim = _sim("fluid.jitter=0.2")
    assert sim.shifting == 0.0 and sim._shift_sums is None


@pytest.mark.parametrize("key, value", [("physics.shifting", "1.5"), ("fluid.jitter", "0.4")])
def test_out_of_range_values_are_refused(key, value):
    from sph.config import ConfigError
    with pytest.raises(ConfigError, match=key.split(".")[1]):
        load_scene(SCENE, [f"{key}={value}"])


def test_the_shift_takes_the_normal_out_exactly_within_2h_of_the_surface_layer():
    """The surface test, by brute force over every pair: a fluid particle is near the
    surface when a particle of kernel sum under SURFACE_C lies within 2h of it; there its
    shift along grad C is taken out, elsewhere the shift is -A h^2 grad C, both capped."""
    from sph.core.shifting import FREE_C, SHIFT_MAX, SURFACE_C, apply_shift, shift_sums
    sim = _sim("fluid.jitter=0.2", "physics.shifting=0.05")
    g, k, S = sim.grid, sim.k, sim.S
    sums = sim._shift_sums
    shift_sums(S[0], S[1], S[2], S[3], S[4], sim.kind, sim.cell, g.cell_start, g.nx, g.nz,
               g.period, k.h, k.mass, sim.alpha_d, sums)
    x, z = S[0].copy(), S[1].copy()
    T = S.copy()
    apply_shift(T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7], sim.kind, sim.cell,
                g.cell_start, g.nx, g.nz, g.period, k.h, k.dp, sim.shifting, sums, sim._shift)
    low = np.flatnonzero(sums[:, 0] < SURFACE_C)
    near = np.zeros(sim.n, bool)
    for j in low:
        near |= (x - x[j]) ** 2 + (z - z[j]) ** 2 < 4 * k.h * k.h
    fl = (sim.kind == kinds.FLUID) & (sums[:, 0] >= FREE_C)
    want = np.zeros((sim.n, 2))
    gc = sums[:, 1:3]
    want[fl] = -sim.shifting * k.h ** 2 * gc[fl]
    nrm = gc / np.maximum(np.linalg.norm(gc, axis=1), 1e-300)[:, None]
    sn = np.sum(want * nrm, axis=1)
    s = fl & near
    want[s] -= sn[s, None] * nrm[s]
    mag = np.linalg.norm(want, axis=1)
    cap = mag > SHIFT_MAX * k.dp
    want[cap] *= (SHIFT_MAX * k.dp / mag[cap])[:, None]
    # both kinds of fluid particle are there, and the shift differs between the two forms
    assert 50 < np.count_nonzero(fl & near) < np.count_nonzero(fl) - 50
    assert np.abs(sn[s]).max() > 1e-3 * np.abs(want[fl]).max()
    np.testing.assert_allclose(sim._shift, want, rtol=0, atol=1e-12 * np.abs(want).max())
    np.testing.assert_allclose(T[0] - x, sim._shift[:, 0], rtol=0, atol=1e-15)


def test_shifting_every_n_steps_shifts_n_steps_worth_on_the_steps_due():
    """physics.shifting_every = N: the shift runs on steps N, 2N, ..., with the sums of the
    pair pass of the step before, and moves each particle N times the shift of one step
    (its cap too); the other steps' pair passes take no sums."""
    import sph.solver
    one = _sim("fluid.jitter=0.2", "physics.shifting=0.05")
    four = _sim("fluid.jitter=0.2", "physics.shifting=0.05", "physics.shifting_every=4")
    for s in (one, four):   # the same sums, from one pair pass on the same state
        s.eos()
        s.step = 3
        s.rates()
        s.step = 4
        assert s.shift_due()
    assert np.array_equal(one._shift_sums, four._shift_sums)
    one.shift()
    four.shift()
    np.testing.assert_allclose(four._shift, 4 * one._shift, rtol=1e-12, atol=1e-18)
    assert np.abs(one._shift).max() > 0
    # over whole steps: the shift on every fourth step only, the sums in the step before
    sim = _sim("fluid.jitter=0.2", "physics.shifting=0.05", "physics.shifting_every=4")
    shifted, summed = [], []
    sim.shift = lambda: shifted.append(sim.step)
    old = sph.solver.family_for

    def spy(*a):
        if a[3]:   # the build whose pair pass takes shifting's sums
            summed.append(sim.step)
        return old(*a)
    sph.solver.family_for = spy
    try:
        for _ in range(13):
            sim.sort()
            e = sim.advance()
            sim.integrate(e)
    finally:
        sph.solver.family_for = old
    assert shifted == [4, 8, 12] and summed == [3, 7, 11]


@pytest.mark.parametrize("value", ["0", "101", "2.5"])
def test_shifting_every_out_of_range_is_refused(value):
    from sph.config import ConfigError
    with pytest.raises(ConfigError, match="shifting_every"):
        load_scene(SCENE, ["physics.shifting=0.05", f"physics.shifting_every={value}"])


def test_the_lagged_correction_takes_its_sums_with_shiftings_and_keeps_them_between():
    """physics.correction_lag with physics.shifting_every = 4: the pair pass takes the sums
    (M_i with shifting's) on step 0 and on the steps before a shift only; every step's rows
    come from the last sums, so between them the rows drift from the fresh pass's: more than
    sums one step old (a median of 2.5e-5 at dp = 0.02 m), far less than a wrong row."""
    import sph.solver
    sets = ("fluid.jitter=0.2", "physics.shifting=0.05", "physics.shifting_every=4",
            "physics.gradient_correction=0.7", "physics.correction_lag=true")
    sim = Simulation(load_scene("config/scenes/standing_wave.yaml",
                                ["resolution.dp=0.02", "tank.periodic=true", *sets]))
    summed = []
    old = sph.solver.family_for

    def spy(*a):
        if a[3]:
            summed.append(sim.step)
        return old(*a)
    sph.solver.family_for = spy
    stale = []
    try:
        for _ in range(11):
            sim.sort()
            e = sim.advance()
            if sim.step in (3, 7):   # rows from sums 3 (and 4) steps old against fresh ones
                lagged = sim._corr.copy()
                sim.gc_lag = False
                sim.correct()
                sim.gc_lag = True
                eye = np.array([1.0, 0.0, 1.0])   # rows corrected in both (fluid, full kernel)
                on = ((sim.kind == kinds.FLUID) & (np.abs(lagged[:, :3] - eye).sum(1) > 0)
                      & (np.abs(sim._corr[:, :3] - eye).sum(1) > 0))
                assert on.sum() > 300
                stale.append(np.abs(lagged[on, :3] - sim._corr[on, :3]))
                sim._corr[:] = lagged
            sim.integrate(e)
    finally:
        sph.solver.family_for = old
    assert summed == [0, 3, 7]
    d = np.concatenate([s.ravel() for s in stale])
    assert 1e-4 < np.median(d) < 5e-3, np.median(d)   # sums one step old: 2.5e-5
    assert np.percentile(d, 99) < 0.05


def test_the_lagged_rows_kept_between_sums_are_the_rows_remade_each_step():
    """physics.correction_lag without the split: between new sums the rows are kept and
    follow their particles through the sort, in place of being remade each step from
    the same sums gathered through the sort. On a tank whose kinds never change the two
    give the same state to the bit; rows left unsorted would not. On the current
    generator every particle that is not fluid carries the identity row."""
    sets = ("fluid.jitter=0.2", "physics.shifting=0.05", "physics.shifting_every=4",
            "physics.gradient_correction=0.7", "physics.correction_lag=true")
    cfg = load_scene("config/scenes/standing_wave.yaml",
                     ["resolution.dp=0.02", "tank.periodic=true", *sets])
    kept, remade = Simulation(cfg), Simulation(cfg)
    remade.rows_due = lambda: True
    due = []
    for _ in range(10):
        due.append(kept.rows_due())
        for sim in (kept, remade):
            sim.sort()
            sim.integrate(sim.advance())
    assert due == [True, True, False, False, True, False, False, False, True, False]
    assert np.array_equal(kept.S, remade.S)
    assert np.array_equal(kept._corr[:, :3], remade._corr[:, :3])
    eye = np.array([1.0, 0.0, 1.0])
    assert (np.abs(kept._corr[kept.kind == kinds.FLUID, :3] - eye).sum(1) > 0).sum() > 300

    sim = Simulation(load_scene("config/scenes/current_alone.yaml",
                                ["resolution.dp=0.04", "parts.current.ramp_time=0.01",
                                 "physics.gradient_correction=0.5",
                                 "physics.correction_lag=true", "physics.shifting_every=4"]))
    for _ in range(12):
        sim.sort()
        sim.integrate(sim.advance())
    other = sim.kind != kinds.FLUID
    assert np.array_equal(sim._corr[other, :3], np.tile(eye, (other.sum(), 1)))
    assert (np.abs(sim._corr[~other, :3] - eye).sum(1) > 0).sum() > 100
