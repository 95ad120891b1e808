# Scratch experiment of session 10 (README in this folder). Run from the repository root.
# Density diffusion (the engine's, Fourtakas-corrected) applied only between fluid pairs whose
# kernel sums phi are both >= PHI_MIN, i.e. away from the truncated free surface: the engine
# runs with physics.delta = 0 and this script adds the masked term to drho after each pair pass.
#   python docs/validation/session10_2026-12-16/delta_mask_run.py OUT T_END PHI_MIN [KEY=VALUE ...]
import math, sys
from pathlib import Path
import numpy as np
sys.path.insert(0, ".")
from sph._numba import njit, set_threads
from sph.config import load_scene
from sph.core.kernel import wendland_f, wendland_w
from sph.core.neighbours import cell_window
from sph.output import write_all
from sph.solver import Recorder, Simulation, run

out, t_end, phi_min = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
set_threads(1)


@njit(cache=False)
def kernel_sum(x, z, rho, kind, cell, cell_start, nx, nz, h, mass, alpha_d, phi):
    r2max = 4 * h * h
    for i in range(x.shape[0]):
        phi[i] = 0.0
        if kind[i] != 0:
            continue
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        for rx in range(xa, xb + 1):
            for j in range(cell_start[rx * nz + za], cell_start[rx * nz + zb]):
                dx = x[i] - x[j]
                dz = z[i] - z[j]
                r2 = dx * dx + dz * dz
                if r2 < r2max:
                    phi[i] += mass / rho[j] * wendland_w(math.sqrt(r2) / h, alpha_d)


@njit(cache=False)
def masked_diffusion(x, z, rho, irho, hq, kind, cell, cell_start, nx, nz, h, mass, alpha_d,
                     dd, phi, phi_min, drho):
    r2max = 4 * h * h
    for i in range(x.shape[0]):
        if kind[i] != 0 or phi[i] < phi_min:
            continue
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        s = 0.0
        for rx in range(xa, xb + 1):
            for j in range(cell_start[rx * nz + za], cell_start[rx * nz + zb]):
                if kind[j] != 0 or phi[j] < phi_min:
                    continue
                dx = x[i] - x[j]
                dz = z[i] - z[j]
                r2 = dx * dx + dz * dz
                if r2 >= r2max:
                    continue
                f = wendland_f(math.sqrt(r2) / h, alpha_d, h)
                s += ((rho[i] - rho[j]) * irho[j] - 0.5 * (hq[i] + hq[j]) * dz) * f
        drho[i] += mass * dd * s


cfg = load_scene("config/scenes/current_alone.yaml",
                 ["resolution.dp=0.02", f"run.t_end={t_end}", "run.snapshot_every=1.0"]
                 + sys.argv[4:])
delta = cfg["physics"]["delta"]
sim = Simulation(cfg)
sim.delta = 0.0
k = sim.k
dd = 2.0 * delta * k.h * k.c0
phi = np.zeros(sim.n)
orig = sim.rates


def rates():
    orig()
    g, S = sim.grid, sim.S
    kernel_sum(S[0], S[1], S[4], sim.kind, sim.cell, g.cell_start, g.nx, g.nz, k.h, k.mass,
               sim.alpha_d, phi)
    masked_diffusion(S[0], S[1], S[4], sim.irho, sim.hq, sim.kind, sim.cell, g.cell_start,
                     g.nx, g.nz, k.h, k.mass, sim.alpha_d, dd, phi, phi_min, sim.drho)


sim.rates = rates
rec = Recorder(sim, t_end, cfg["run"]["probe_every"], cfg["run"]["snapshot_every"])
run(sim, t_end, rec, progress_every=30.0)
write_all(Path(out), rec, sim, 1)
print("done", out)
