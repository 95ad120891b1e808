"""Per-stage wall time of the bench tank's step (scratch, session 11)."""
import sys, time, statistics
import numpy as np
from sph._numba import set_threads
set_threads(int(sys.argv[2]) if len(sys.argv) > 2 else 2)
from sph.bench import tank_config, time_reference
from sph.solver import Simulation
from sph.core.neighbours import compute_cells, counting_sort, gather_rows, gather_int
from sph.core.integrator import verlet_step
from sph.core.rates import step_bounds

n = int(float(sys.argv[1]))
steps = int(sys.argv[3]) if len(sys.argv) > 3 else 50
sim = Simulation(tank_config(n, 1.414))
for _ in range(5):
    sim.sort(); e = sim.advance(); sim.integrate(e)
T = {k: [] for k in ("cells", "csort", "gather_S", "gather_int3", "advance", "rates", "bounds", "integrate_rest", "total")}
for _ in range(steps):
    g = sim.grid
    t0 = time.perf_counter()
    compute_cells(sim.S[0], sim.S[1], g.x0, g.z0, 1.0 / g.s, g.nx, g.nz, sim.cell)
    t1 = time.perf_counter()
    counting_sort(sim.cell, g.ncell, sim.perm, g.cell_start, sim._count)
    t2 = time.perf_counter()
    gather_rows(sim.S, sim.perm, sim._S2); sim.S, sim._S2 = sim._S2, sim.S
    t3 = time.perf_counter()
    gather_int(sim.kind, sim.perm, sim._kind2); sim.kind, sim._kind2 = sim._kind2, sim.kind
    gather_int(sim.pid, sim.perm, sim._pid2); sim.pid, sim._pid2 = sim._pid2, sim.pid
    gather_int(sim.cell, sim.perm, sim._cell2); sim.cell, sim._cell2 = sim._cell2, sim.cell
    t4 = time.perf_counter()
    e = sim.advance()
    t5 = time.perf_counter()
    sim.rates()
    t6 = time.perf_counter()
    step_bounds(sim.ax, sim.az, sim.mu, sim.kind, sim.gx, sim.gz)
    t7 = time.perf_counter()
    # integrate() redoes rates; time the whole of it and subtract
    sim.integrate(e)
    t8 = time.perf_counter()
    for k, v in zip(T, (t1-t0, t2-t1, t3-t2, t4-t3, t5-t4, t6-t5, t7-t6, (t8-t7)-(t6-t5)-(t7-t6), (t8-t0)-(t6-t5)-(t7-t6))):
        T[k].append(v)
tot = statistics.median(T["total"])
print(f"n = {sim.n}, grid {sim.grid.nx} x {sim.grid.nz}, step median {tot*1e3:.2f} ms, {sim.n/tot/1e6:.2f} M p-steps/s")
for k, v in T.items():
    m = statistics.median(v)
    print(f"  {k:16s} {m*1e3:8.2f} ms  {100*m/tot:5.1f} %  {m*1e9/sim.n:6.2f} ns/particle")
