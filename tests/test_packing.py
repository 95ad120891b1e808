"""Packing relaxation and the hydrostatic lattice (docs/method.md, packing relaxation).

Unit tests on a still tank (dp = 0.02 m, h = 2.5 dp): the relaxation must move density toward
a uniform kernel sum C = sum_j (m / rho_j) W_ij with the right sign, keep the interior's mean
density, and act near the surface only on the along-tank trend of each row. Then a coarse
current-alone run whose surface must keep moving: without the relaxation and the hydrostatic
lattice the same run (dp = 0.04 m, 24 s) had u(z = 0.27 m) / u(z = 0.03 m) = 0.22 over
16-20 s and 0.01 over 20-24 s (0.11 over 16-24 s); with it 0.64 and 0.71 (0.67).
"""
import json

import numpy as np
import pytest

from sph.analysis import open_dataset
from sph.cli import main
from sph.config import load_scene
from sph.core import kinds
from sph.core.packing import concentration
from sph.solver import Simulation

STILL = "config/scenes/still_water.yaml"


def _still(**sets):
    base = {"resolution.dp": 0.02, "physics.h_over_dp": 2.5, "physics.packing_tau": 1.0,
            "fluid.lattice": "hydrostatic"}
    base.update(sets)
    sim = Simulation(load_scene(STILL, **base))
    sim.sort()
    return sim


def _conc(sim):
    g, k = sim.grid, sim.k
    c = np.empty(sim.n)
    concentration(sim.S[0], sim.S[1], sim.S[4], sim.kind, sim.cell, g.cell_start, g.nx, g.nz, g.period,
                  k.h, k.mass, sim.alpha_d, c)
    return c


def test_hydrostatic_lattice_packs_as_its_density_says():
    """Uniform lattice: C falls with depth as rho_h / rho0 rises (about 1 % at the bed);
    hydrostatic lattice: the same within 1e-3 at every depth."""
    spread = {}
    for lat in ("uniform", "hydrostatic"):
        sim = _still(**{"fluid.lattice": lat})
        c = _conc(sim)
        fl = sim.kind == kinds.FLUID
        z = sim.S[1]
        mid = fl & (z > 0.1) & (z < 0.18) & (sim.S[0] > 0.3) & (sim.S[0] < 1.7)
        bed = fl & (z < 0.06) & (sim.S[0] > 0.3) & (sim.S[0] < 1.7)
        spread[lat] = abs(c[mid].mean() - c[bed].mean())
    assert spread["uniform"] > 3e-3
    assert spread["hydrostatic"] < 1e-3


def test_interior_relaxation_halves_a_density_step_with_the_right_sign():
    sim = _still()
    fl = sim.kind == kinds.FLUID
    x, z = sim.S[0], sim.S[1]
    left = fl & (x < 1.0)
    sim.S[4][left] *= 1.0 - 2e-3          # left half: lighter than its packing says
    sim.S[7][left] *= 1.0 - 2e-3
    probe_l = fl & (x > 0.3) & (x < 0.7) & (z > 0.05) & (z < 0.15)
    probe_r = fl & (x > 1.3) & (x < 1.7) & (z > 0.05) & (z < 0.15)
    interior = fl & (z < 0.15)
    before = sim.S[4].copy()
    step0 = before[probe_r].mean() / before[probe_l].mean() - 1.0
    sim.relax_packing(0.5 * sim.packing_tau)     # half a relaxation time
    after = sim.S[4]
    step1 = after[probe_r].mean() / after[probe_l].mean() - 1.0
    assert step0 == pytest.approx(2e-3, rel=0.02)
    # C is 2e-3 higher on the left (C ~ 1 / rho), C - mean C is +-1e-3 on the two sides, so
    # half a relaxation time takes half the step off; a wrong sign would leave 1.5 times it
    assert 0.4 * step0 < step1 < 0.6 * step0
    assert after[probe_l].mean() > before[probe_l].mean()
    # the relative changes average to zero over the relaxed particles (the mean of C is the
    # reference), so the interior's mean density moves only by the covariance of rho and C
    flagged = sim._flag == 1
    assert z[flagged].max() < 0.30 - 0.02 - 2 * sim.k.h + 0.02   # clear of the surface rows
    assert flagged.sum() > 0.5 * fl.sum()
    assert np.mean(after[flagged] / before[flagged] - 1.0) == pytest.approx(0.0, abs=1e-12)
    assert after[interior].mean() == pytest.approx(before[interior].mean(), rel=1e-4)


def test_surface_rows_are_left_alone_without_the_surface_relaxation():
    sim = _still()
    fl = sim.kind == kinds.FLUID
    before = sim.S[4].copy()
    sim.relax_packing(sim.packing_tau)
    c = sim._conc
    top = fl & (sim.S[1] > 0.3 - 0.02)
    assert c[top].max() < sim.packing_surface_c      # the top row is a surface row
    assert np.array_equal(sim.S[4][top], before[top])
    assert np.array_equal(sim.S[4][~fl], before[~fl])


def test_surface_relaxation_takes_out_the_along_tank_trend_only():
    sim = _still(**{"physics.packing_tau": 0.0, "physics.packing_surface_tau": 1.0,
                    "physics.packing_surface_bin": 0.25})
    fl = sim.kind == kinds.FLUID
    x, z = sim.S[0], sim.S[1]
    near = fl & (z > 0.18)
    left = near & (x < 1.0)
    sim.S[4][left] *= 1.0 - 2e-3
    sim.S[7][left] *= 1.0 - 2e-3
    before = sim.S[4].copy()
    sim.relax_packing(0.5)
    d = sim.S[4] / before - 1.0
    row = fl & (z > 0.3 - 0.02)                      # the top row
    far_l = row & (x > 0.3) & (x < 0.7)
    far_r = row & (x > 1.3) & (x < 1.7)
    # the lighter left half gains density against the right half: C of the top row is
    # 1.3e-3 higher there, and half a relaxation time takes about half of that off. (The
    # rows' tank-wide mean also holds the two bins at the side walls, whose C is 0.014
    # higher, so every bin between them is shifted by the same offset.)
    assert 4e-4 < d[far_l].mean() - d[far_r].mean() < 9e-4
    # one factor per row and bin: the particles of a row in one bin move together
    b = row & (x > 0.5) & (x < 0.75)
    assert np.ptp(d[b]) < 1e-12
    # the interior is not touched with packing_tau = 0
    deep = fl & (z < 0.08)
    assert np.array_equal(sim.S[4][deep], before[deep])


@pytest.fixture(scope="module")
def coarse_current(tmp_path_factory):
    out = tmp_path_factory.mktemp("current_packing")
    rc = main(["run", "config/scenes/current_alone.yaml", "--out", str(out), "--dp", "0.04",
               "--t-end", "24", "--threads", "2", "--checkpoint-every", "0",
               "--set", "parts.current.ramp=slides", "--set", "parts.current.rigid_lid=true",
               # at 7 particles over the depth the scene's CFL 0.5 lets the surface stall
               # (top/bed 0.33 against 0.70 at 0.2; dp = 0.02 m: 0.81 against 0.87):
               # docs/notes/step-cost.md. The packing is what this checks, at CFL 0.2.
               "--set", "physics.cfl=0.2"])
    assert rc == 0
    return open_dataset(out / "probes.nc"), json.loads((out / "summary.json").read_text())


def test_coarse_current_keeps_its_surface_moving(coarse_current):
    ds, summary = coarse_current
    t = ds["time"].values
    sel = (t >= 16.0) & (t <= 24.0)
    top = float(ds["u"].sel(probe="u_z0.27").values[sel].mean())
    bed = float(ds["u"].sel(probe="u_z0.03").values[sel].mean())
    assert bed > 0.05
    assert top / bed > 0.5
    assert summary["sph_source_hash"]
