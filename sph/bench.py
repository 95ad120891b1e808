"""Throughput benchmark: whole steps of a still-water tank of about N particles.

Each size: build a closed tank 4 d long with water depth d at dp = 0.01 m (d chosen so that
fluid + walls is about N), run warm-up steps (compilation excluded), then time ``steps``
steps ``repeats`` times and report the median particle-steps per second. One force
evaluation per step (Verlet).
"""
from __future__ import annotations

import json
import math
import statistics
import sys
import time


def tank_config(n_target: int, h_over_dp: float, dp: float = 0.01) -> dict:
    from .config import validate
    # fluid (4 d/dp)(d/dp) plus walls ~ nl (6 d/dp): solve for d
    nl = math.ceil(2 * h_over_dp - 1e-9)
    a, b = 4.0, 6.0 * nl
    m = (-b + math.sqrt(b * b + 4 * a * n_target)) / (2 * a)  # d / dp
    d = max(4, round(m)) * dp
    return validate({
        "name": f"bench_{n_target}",
        "resolution": {"dp": dp},
        "physics": {"h_over_dp": h_over_dp},
        "tank": {"length": round(4 * d / dp) * dp, "height": d},
        "fluid": {"depth": d},
        "run": {"t_end": 1.0e3, "progress_every": 0.0},
    })


def time_steps(sim, steps: int) -> float:
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.sort()
        euler = sim.advance()
        sim.integrate(euler)
    return time.perf_counter() - t0


def main(a) -> int:
    from ._numba import set_threads
    from .solver import Simulation
    threads = set_threads(a.threads)
    sizes = [int(float(s)) for s in str(a.particles).split(",") if s.strip()]
    rows = []
    print(f"# sph bench: still-water tank, h/dp = {a.h_over_dp}, {threads} thread(s), "
          f"{a.steps} steps x {a.repeats} repeats (median)", flush=True)
    print(f"{'particles':>10} {'h/dp':>6} {'threads':>7} {'steps':>6} "
          f"{'M p-steps/s':>12} {'wall s':>8} {'bytes/particle':>15}", flush=True)
    for n in sizes:
        sim = Simulation(tank_config(n, a.h_over_dp))
        time_steps(sim, 5)  # compile and settle
        walls = [time_steps(sim, a.steps) for _ in range(a.repeats)]
        wall = statistics.median(walls)
        rate = sim.n * a.steps / wall
        mem = sum(v.nbytes for v in vars(sim).values() if hasattr(v, "nbytes"))
        row = {"particles": sim.n, "h_over_dp": a.h_over_dp, "threads": threads,
               "steps": a.steps, "particle_steps_per_s": rate,
               "force_evaluations_per_step": 1, "wall_s_median": wall,
               "wall_s_all": walls, "bytes_per_particle": mem / sim.n}
        rows.append(row)
        print(f"{sim.n:>10d} {a.h_over_dp:>6.3f} {threads:>7d} {a.steps:>6d} "
              f"{rate / 1e6:>12.3f} {wall:>8.3f} {mem / sim.n:>15.0f}", flush=True)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(rows, fh, indent=2)
    return 0


if __name__ == "__main__":
    from .cli import main as cli_main
    sys.exit(cli_main(["bench"] + sys.argv[1:]))
