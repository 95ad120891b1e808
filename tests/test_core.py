"""Kernel, neighbour search and equation of state: the core the rest stands on."""
import math

import numpy as np
import pytest
from scipy import integrate

from sph.core.kernel import alpha_d, wendland_f, wendland_w
from sph.core.neighbours import CELLS_PER_SUPPORT, Grid, neighbour_lists
from sph.core.rates import equation_of_state


def test_wendland_kernel_integrates_to_one():
    h = 0.017
    val, _ = integrate.quad(lambda r: 2 * math.pi * r * wendland_w(r / h, alpha_d(h)), 0, 2 * h)
    assert val == pytest.approx(1.0, abs=1e-10)


def test_wendland_gradient_matches_finite_difference():
    h = 0.02
    ad = alpha_d(h)
    for q in (0.1, 0.5, 1.0, 1.5, 1.9):
        r = q * h
        e = 1e-7 * h
        dwdr = (wendland_w((r + e) / h, ad) - wendland_w((r - e) / h, ad)) / (2 * e)
        # grad W = r_vec F  =>  dW/dr = r F
        assert r * wendland_f(q, ad, h) == pytest.approx(dwdr, rel=1e-6)
    assert wendland_w(2.0, ad) == 0.0 and wendland_f(2.0, ad, h) == 0.0


def test_lattice_sum_of_kernel_is_near_one():
    """On a square lattice sum_j W dp^2 = 1 within the kernel's discretisation error."""
    dp, h = 0.01, 0.017
    ad = alpha_d(h)
    idx = np.arange(-5, 6)
    X, Z = np.meshgrid(idx * dp, idx * dp)
    q = np.hypot(X, Z).ravel() / h
    s = sum(wendland_w(v, ad) for v in q) * dp * dp
    assert s == pytest.approx(1.0, abs=0.01)


@pytest.mark.parametrize("seed", [0, 1])
def test_cell_list_finds_exactly_the_brute_force_neighbours(seed):
    rng = np.random.default_rng(seed)
    n = 600
    x = rng.uniform(-0.1, 1.0, n)
    z = rng.uniform(-0.1, 0.5, n)
    # a few particles outside the grid, which the search clamps into edge cells
    x[:5] = [-0.5, 1.7, 0.3, 0.2, -0.3]
    z[:5] = [0.1, 0.2, 0.9, -0.4, 1.2]
    radius = 0.06
    grid = Grid(-0.1, -0.1, 1.0, 0.5, radius / CELLS_PER_SUPPORT)
    got = neighbour_lists(x, z, grid, radius)
    d2 = (x[:, None] - x[None, :]) ** 2 + (z[:, None] - z[None, :]) ** 2
    for i in range(n):
        want = set(np.flatnonzero((d2[i] < radius ** 2)).tolist()) - {i}
        assert got[i] == want, i


def test_tait_equation_of_state():
    rho0, c0 = 1000.0, 17.0
    rho = np.array([1000.0, 1001.0, 1010.0])
    p, cs, pr, irho, hq = (np.empty(3) for _ in range(5))
    equation_of_state(rho, rho0, c0, -9.81, p, cs, pr, irho, hq)
    b = rho0 * c0 ** 2 / 7
    np.testing.assert_allclose(p, b * ((rho / rho0) ** 7 - 1), rtol=1e-12)
    np.testing.assert_allclose(cs, c0 * (rho / rho0) ** 3, rtol=1e-12)
    np.testing.assert_allclose(pr, p / rho ** 2, rtol=1e-12)
    np.testing.assert_allclose(irho, 1 / rho, rtol=1e-12)
    # the local hydrostatic density gradient over rho: d rho / dz / rho = -g / c^2
    np.testing.assert_allclose(hq, -9.81 / cs ** 2, rtol=1e-12)
    # linearised: dp/drho = c0^2 at rho0
    assert (p[1] - p[0]) / 1.0 == pytest.approx(c0 ** 2, rel=0.01)


def test_collapsing_time_step_stops_the_run():
    from sph.config import load_scene
    from sph.solver import Simulation, SimulationError
    sim = Simulation(load_scene("config/scenes/still_water.yaml", **{"resolution.dp": 0.05}))
    sim.sort()
    sim.advance()
    sim.integrate(True)
    sim.dt_floor = 1.0  # any real step is now "collapsed"
    sim.sort()
    with pytest.raises(SimulationError, match="time step collapsed"):
        sim.integrate(sim.advance())


def test_wall_reflection_mirrors_crossings_and_leaves_openings_alone():
    from sph.core.integrator import reflect_at_walls
    # fluid: through the left wall, the right wall, the bed, the bed inside an opening;
    # a wall particle beyond the plane (never touched); a fluid particle inside the tank
    x = np.array([-0.007, 2.008, 0.7, 1.05, -0.02, 1.0])
    z = np.array([0.10, 0.10, -0.009, -0.009, 0.1, 0.1])
    u = np.array([-0.5, 0.4, 0.1, 0.1, 0.0, 0.3])
    w = np.array([0.0, 0.0, -0.6, -0.6, 0.0, -0.2])
    uh, wh = u.copy(), w.copy()
    kind = np.array([0, 0, 0, 0, 1, 0], np.int32)
    holes = np.array([[1.0, 1.1]])
    n = reflect_at_walls(x, z, u, w, uh, wh, kind, -0.005, 2.005, -0.005, holes)
    assert n == 3
    np.testing.assert_allclose(x[:2], [-0.003, 2.002])
    np.testing.assert_allclose(u[:2], [0.5, -0.4])
    np.testing.assert_allclose(uh[:2], [0.5, -0.4])
    np.testing.assert_allclose(z[2], -0.001)
    assert w[2] == 0.6 and wh[2] == 0.6
    # inside the opening: untouched (the current generator takes it over)
    assert z[3] == -0.009 and w[3] == -0.6
    assert x[4] == -0.02 and x[5] == 1.0 and w[5] == -0.2


@pytest.mark.parametrize("consistent", [True, False])
def test_continuity_follows_the_particles_xsph_drift(consistent):
    """With physics.xsph_continuity the density rate is the time derivative of the kernel sum
    sum_j m W_ij along the drift the integrator makes (u + XSPH): checked against a central
    difference of that sum, for a random velocity field (delta = 0). Continuity with u alone
    (the slides' form) misses the XSPH part of the drift and fails the same check."""
    from scipy.spatial import cKDTree
    from sph.config import load_scene
    from sph.solver import Simulation
    cfg = load_scene("config/scenes/still_water.yaml", **{
        "resolution.dp": 0.05, "physics.delta": 0.0,
        "physics.xsph_continuity": consistent})
    sim = Simulation(cfg)
    rng = np.random.default_rng(3)
    fl = sim.kind == 0
    sim.S[2][fl] = rng.normal(0.0, 0.2, fl.sum())
    sim.S[3][fl] = rng.normal(0.0, 0.2, fl.sum())
    sim.sort()
    sim.eos()
    sim.rates()                      # the XSPH velocity of the "last drift"
    xu, xw = sim.xu.copy(), sim.xw.copy()
    if sim.xsph_continuity:          # what integrate() keeps for the next rates
        sim.xs[0][:] = xu
        sim.xs[1][:] = xw
    sim.rates()
    fl = sim.kind == 0
    h, m = sim.k.h, sim.k.mass
    vx = np.where(fl, sim.S[2] + xu, 0.0)  # the drift; walls are at rest
    vz = np.where(fl, sim.S[3] + xw, 0.0)

    def kernel_sum(tau):
        pts = np.c_[sim.S[0] + tau * vx, sim.S[1] + tau * vz]
        tree = cKDTree(pts)
        out = np.zeros(len(pts))
        for i in np.flatnonzero(fl):
            j = tree.query_ball_point(pts[i], 2.0 * h)
            r = np.hypot(*(pts[j] - pts[i]).T)
            out[i] = m * sum(wendland_w(q, sim.alpha_d) for q in r / h)
        return out

    tau = 1e-5
    fd = (kernel_sum(tau) - kernel_sum(-tau)) / (2 * tau)
    err = np.abs(sim.drho[fl] - fd[fl]).max() / np.abs(fd[fl]).max()
    if consistent:
        assert err < 1e-5
    else:
        assert err > 0.1
