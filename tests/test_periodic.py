"""The periodic domain (``tank.periodic``), the gradient correction's matrices and the
hydrostatic split.

A cell list that wraps wrongly (a pair across the ends missed, met twice, or met at the
wrong image) breaks the domain's translation invariance: the same particles moved along x
by a third of the period, and folded back in, must get the same rates particle by particle.
"""
import numpy as np
import pytest

from sph.config import ConfigError, load_scene
from sph.solver import Simulation

SCENE = "config/scenes/standing_wave.yaml"
PERIODIC = ["resolution.dp=0.02", "tank.periodic=true", "fluid.jitter=0.2"]


def _rates(sets, shift=0.0):
    """The rates by particle id of the periodic scene's start, moved by ``shift`` along x."""
    sim = Simulation(load_scene(SCENE, PERIODIC + sets))
    L = sim.period
    sim.S[0][:] = np.mod(sim.S[0] + shift, L)
    sim.sort()
    sim.advance()
    sim.rates()
    order = np.argsort(sim.pid)
    return sim, {n: getattr(sim, n)[order].copy() for n in ("ax", "az", "drho")}


@pytest.mark.parametrize("sets", [[], ["physics.gradient_correction=0.5",
                                       "physics.hydrostatic_split=true"]],
                         ids=["plain", "corrected_split"])
def test_rates_do_not_depend_on_where_the_period_starts(sets):
    sim, a = _rates(sets)
    _, b = _rates(sets, shift=sim.period / 3.0)
    fluid = sim.kind[np.argsort(sim.pid)] == 0
    for name in a:
        scale = np.abs(a[name][fluid]).max()
        assert scale > 0
        np.testing.assert_allclose(b[name][fluid], a[name][fluid], rtol=0,
                                   atol=1e-9 * scale, err_msg=name)


def test_no_side_walls_and_fluid_across_the_ends():
    sim = Simulation(load_scene(SCENE, PERIODIC))
    x = sim.S[0]
    walls = sim.kind == 1
    # the bed alone: every wall particle below the bed, and the wall lattice periodic
    assert np.all(sim.S[1][walls] < 0)
    assert x[walls].min() > 0 and x[walls].max() < sim.period
    assert sim.reflect_box[0] == -np.inf and sim.reflect_box[1] == np.inf
    # a particle at the left end has as many neighbours within 2h as one in the middle
    h = sim.k.h
    fl = np.where(sim.kind == 0)[0]
    z = sim.S[1]

    def count(i):
        dx = np.abs(x - x[i])
        dx = np.minimum(dx, sim.period - dx)
        return int(np.sum(dx ** 2 + (z - z[i]) ** 2 < 4 * h * h))
    deep = fl[np.abs(z[fl] - 0.15) < 0.01]
    left = deep[np.argmin(x[deep])]
    mid = deep[np.argmin(np.abs(x[deep] - sim.period / 2))]
    assert abs(count(left) - count(mid)) <= 3
    # the wrap: a particle pushed past either end comes back in
    sim.S[0][fl[0]] = -0.3 * sim.k.dp
    sim.S[0][fl[1]] = sim.period + 0.2 * sim.k.dp
    sim.loops.wrap_periodic(sim.S[0], sim.grid.x0, sim.period)
    assert 0 <= sim.S[0][fl[0]] < sim.period and 0 <= sim.S[0][fl[1]] < sim.period
    np.testing.assert_allclose(sim.S[0][fl[1]], 0.2 * sim.k.dp)


def test_correction_matrix_is_identity_on_the_lattice_and_not_off_it():
    """Interior particles of the ordered start: M = I to the kernel's quadrature and the
    lattice's number density (the uniform lattice carries the hydrostatic density, so V_j
    is up to 0.6 % small at depth), so B = I within 1 %; on the disordered start B departs
    from I by several per cent."""
    def corr(jitter):
        sim = Simulation(load_scene(SCENE, ["resolution.dp=0.02", "tank.periodic=true",
                                            f"fluid.jitter={jitter}",
                                            "physics.gradient_correction=1.0"]))
        sim.sort()
        sim.advance()
        z = sim.S[1]
        inner = (sim.kind == 0) & (z > 2.2 * sim.k.h) & (z < sim.k.depth - 2.2 * sim.k.h)
        return sim._corr[inner]
    lat = corr(0.0)
    assert np.abs(lat[:, 0] - 1).max() < 1e-2 and np.abs(lat[:, 1]).max() < 1e-3
    dis = corr(0.2)
    assert np.abs(dis[:, 0] - 1).max() > 0.03


def test_split_takes_out_the_hydrostatic_residue():
    """At rest on the disordered start (each particle's density hydrostatic at its own z)
    the plain pair sum leaves the hydrostatic pressure's zeroth-order residue as a
    horizontal acceleration; with the split, where it is on (below 3h from the still
    level), that residue goes."""
    def ax(sets):
        sim = Simulation(load_scene(SCENE, ["resolution.dp=0.01", "tank.periodic=true",
                                            "fluid.jitter=0.2",
                                            "parts.standing_wave.amplitude=1e-9"] + sets))
        sim.sort()
        sim.advance()
        sim.rates()
        z = sim.S[1]
        inner = (sim.kind == 0) & (z > 2.2 * sim.k.h) & (z < sim.k.depth - 3.0 * sim.k.h)
        return np.sqrt(np.mean(sim.ax[inner] ** 2))
    plain = ax([])
    split = ax(["physics.hydrostatic_split=true"])
    assert plain > 0.05                 # m/s^2: the residue on these particles
    assert split < 0.2 * plain


def test_periodic_refusals():
    with pytest.raises(ConfigError, match="tank.length"):
        load_scene(SCENE, ["resolution.dp=0.025", "tank.periodic=true"])
    with pytest.raises(ConfigError, match="parts.piston"):
        load_scene("config/scenes/wave_alone.yaml", ["tank.periodic=true"])
