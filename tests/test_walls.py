"""Walls whose pressure is extrapolated from the fluid (physics.wall_boundary = extrapolated;
sph/core/walls.py): the formula itself, its exactness for a hydrostatic field, and what it
does to the standing wave's period."""
import math

import numpy as np
import pytest

from sph.analysis import open_dataset
from sph.analysis.standing import standing_metrics
from sph.cli import main
from sph.config import load_scene
from sph.core import kinds
from sph.solver import Simulation

WAVE = "config/scenes/wave_alone.yaml"
STANDING = "config/scenes/standing_wave.yaml"


def _sim(scene, *sets):
    sim = Simulation(load_scene(scene, ["resolution.dp=0.02",
                                        "physics.wall_boundary=extrapolated", *sets]))
    sim.sort()
    sim.eos()
    return sim


def _brute_force(sim, pax, paz):
    """p_w of every wall and paddle particle from the formula, over every fluid particle
    (the kernel is zero beyond 2h)."""
    S, k = sim.S, sim.k
    x, z, rho, p = S[0], S[1], S[4], sim.p.copy()
    fluid = np.isin(sim.kind, (kinds.FLUID, kinds.BUFFER_IN, kinds.BUFFER_OUT))
    out = {}
    for i in np.where(np.isin(sim.kind, (kinds.WALL, kinds.PADDLE)))[0]:
        bx, bz = sim.gx, sim.gz
        if sim.kind[i] == kinds.PADDLE:
            bx, bz = bx - pax, bz - paz
        dx, dz = x[i] - x[fluid], z[i] - z[fluid]
        q = np.sqrt(dx * dx + dz * dz) / k.h
        a = np.clip(1.0 - 0.5 * q, 0.0, None)
        wk = sim.alpha_d * a ** 4 * (2.0 * q + 1.0)
        sw = wk.sum()
        out[i] = (np.sum((p[fluid] + rho[fluid] * (bx * dx + bz * dz)) * wk) / sw
                  if sw > 0 else 0.0)
    return out


def test_the_wall_pressure_is_the_formula_paddle_acceleration_included():
    sim = _sim(WAVE)
    # a paddle that gained 0.02 m/s over a 0.01 s step: a = 2 m/s^2 toward the fluid
    sim.dt = 0.01
    sim._paddle_prev = (0.0, 0.0)
    sim.paddle_u = 0.02
    ref = _brute_force(sim, 2.0, 0.0)
    sim.wall_pressure()
    idx = np.array(sorted(ref))
    want = np.array([ref[i] for i in idx])
    assert np.allclose(sim.p[idx], want, rtol=1e-9, atol=1e-6)
    b = sim.k.rho0 * sim.k.c0 ** 2 / 7
    assert np.allclose(sim.S[4][idx], sim.k.rho0 * (1 + want / b) ** (1 / 7), rtol=1e-12)
    assert np.allclose(sim.pr[idx], sim.p[idx] / sim.S[4][idx] ** 2, rtol=1e-12)
    # the acceleration raises the paddle's pressure by rho a times the weighted distance to
    # its fluid neighbours, at least dp (the fluid starts dp/2 beyond the paddle's face)
    no_acc = _brute_force(sim, 0.0, 0.0)
    wet = [i for i in np.where(sim.kind == kinds.PADDLE)[0]
           if no_acc[i] != 0.0 and sim.S[1][i] < sim.k.depth]
    rise = np.array([ref[i] - no_acc[i] for i in wet])
    assert len(wet) > 10
    assert np.all(rise > sim.k.rho0 * 2.0 * sim.k.dp), rise.min()


def test_the_wall_carries_the_hydrostatic_pressure_of_still_water():
    """For a linear pressure field the extrapolation is exact whatever the support's shape:
    each neighbour's p_f + rho_f g (z_f - z_w) is the pressure at the wall's depth. A sign
    error on the hydrostatic term, or its omission, is off by rho g times the distance."""
    sim = _sim("config/scenes/still_water.yaml")
    sim.wall_pressure()
    k = sim.k
    wall = sim.kind == kinds.WALL
    z = sim.S[1]
    fl = sim.kind == kinds.FLUID
    near = np.array([np.min(np.hypot(sim.S[0][fl] - sim.S[0][i], z[fl] - z[i])) < 2 * k.h
                     for i in range(sim.n)])
    wet = wall & near & (z < k.depth - 0.5 * k.dp)
    p_hyd = k.rho0 * 9.81 * (k.depth - z[wet])
    err = np.abs(sim.p[wet] - p_hyd) / (k.rho0 * 9.81 * k.depth)
    assert wet.sum() > 100
    # 0.19 % of rho0 g d at most at dp = 0.02 m: the Tait density's variation with depth,
    # which makes the neighbours' rho_f g (z_f - z_w) differ slightly from rho0 g (z_f - z_w)
    assert err.max() < 0.005, err.max()
    dry = wall & (z > k.depth + 2.5 * k.h)
    assert np.all(sim.p[dry] == 0.0) and np.all(sim.S[4][dry] == k.rho0)
    far = wall & ~near
    assert far.sum() > 0 and np.all(sim.p[far] == 0.0)


@pytest.fixture(scope="module")
def standing_two_walls(tmp_path_factory):
    out = {}
    for wb in ("dynamic", "extrapolated"):
        d = tmp_path_factory.mktemp(f"sw_{wb}")
        rc = main(["run", STANDING, "--out", str(d), "--dp", "0.02", "--t-end", "3.0",
                   "--threads", "2", "--checkpoint-every", "0", "--set",
                   f"physics.wall_boundary={wb}"])
        assert rc == 0
        out[wb] = standing_metrics(open_dataset(d / "probes.nc"))
    return out


def test_extrapolated_walls_give_the_standing_wave_its_period(standing_two_walls):
    """dp = 0.02 m, 3 s: the dynamic boundary's gap shortens the basin (period -3 %);
    with the walls' pressure from the fluid the period is linear theory's within 0.5 % and
    the mode loses under half of what it loses between dynamic walls."""
    dyn, ext = standing_two_walls["dynamic"], standing_two_walls["extrapolated"]
    assert dyn["period_error"] < -0.02
    assert abs(ext["period_error"]) < 0.005
    assert ext["decay_per_period"] < 0.5 * dyn["decay_per_period"]
    assert ext["mode_share_last"] > 0.95
    assert not math.isnan(ext["decay_per_period"])
