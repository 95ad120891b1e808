"""Throughput benchmark: whole steps of a still-water tank of about N particles.

Each size: build a closed tank 4 d long with water depth d at dp = 0.01 m (d chosen so that
fluid + walls is about N), run warm-up steps (compilation excluded), then time ``steps``
steps ``repeats`` times and report the median particle-steps per second. One force
evaluation per step. In the same call, interleaved with ours, a bare reference loop (cell-list
rebuild + one WCSPH force pass with density diffusion, nothing else) is timed on the same
particles; the ratio of the two is the figure that the machine's noise moves least.
"""
from __future__ import annotations

import json
import math
import statistics
import sys
import time

from ._numba import njit_parallel, prange


def tank_config(n_target: int, h_over_dp: float, dp: float = 0.01,
                pair_pass: str = "symmetric", precision: str = "float64") -> dict:
    from .config import validate
    # fluid (4 d/dp)(d/dp) plus walls ~ nl (6 d/dp): solve for d
    nl = math.ceil(2 * h_over_dp - 1e-9)
    a, b = 4.0, 6.0 * nl
    m = (-b + math.sqrt(b * b + 4 * a * n_target)) / (2 * a)  # d / dp
    d = max(4, round(m)) * dp
    return validate({
        "name": f"bench_{n_target}",
        "resolution": {"dp": dp},
        "physics": {"h_over_dp": h_over_dp, "pair_pass": pair_pass, "precision": precision},
        "tank": {"length": round(4 * d / dp) * dp, "height": d},
        "fluid": {"depth": d},
        "run": {"t_end": 1.0e3, "progress_every": 0.0},
    })


@njit_parallel
def _reference_forces(x, z, u, w, rho, cell, cell_start, nx, nz, h, mass, alpha, c0, rho0,
                      alpha_d, delta, ax, az, drho):
    """The bare reference: one WCSPH gather pass (pressure, Monaghan viscosity, continuity,
    density diffusion) over all particles alike, nothing else: no particle kinds, no XSPH,
    no time-step bound, no boundary treatment. What the engine's step is compared with."""
    b = rho0 * c0 * c0 / 7.0
    r2max = 4.0 * h * h
    eta2 = 0.01 * h * h
    dd = 2.0 * delta * h * c0
    for i in prange(x.shape[0]):
        c = cell[i]
        cx = c % nx
        cz = c // nx
        xa = max(cx - 1, 0)
        xb = min(cx + 1, nx - 1)
        ri = rho[i] / rho0
        pi = b * (ri ** 7 - 1.0) / (rho[i] * rho[i])
        sax = 0.0
        saz = 0.0
        sdr = 0.0
        for rz in range(max(cz - 1, 0), min(cz + 2, nz)):
            for j in range(cell_start[rz * nx + xa], cell_start[rz * nx + xb + 1]):
                dx = x[i] - x[j]
                dz = z[i] - z[j]
                r2 = dx * dx + dz * dz
                if r2 >= r2max or j == i:
                    continue
                q = math.sqrt(r2) / h
                t = 1.0 - 0.5 * q
                f = -5.0 * alpha_d * q * t * t * t / (h * h)  # Wendland C2 dW/dr / r
                du = u[i] - u[j]
                dw = w[i] - w[j]
                vr = du * dx + dw * dz
                rj = rho[j] / rho0
                pij = pi + b * (rj ** 7 - 1.0) / (rho[j] * rho[j])
                if vr < 0.0:
                    pij -= alpha * 2.0 * c0 * (h * vr / (r2 + eta2)) / (rho[i] + rho[j])
                sax -= pij * f * dx
                saz -= pij * f * dz
                sdr += vr * f + dd * (rho[i] - rho[j]) * f / rho[j]
        ax[i] = mass * sax
        az[i] = mass * saz
        drho[i] = mass * sdr


@njit_parallel
def _reference_cells(x, z, x0, z0, inv_s, nx, nz, cell):
    """Row-major cell index (``cz * nx + cx``) of every particle, clamped into the grid: the
    reference keeps the textbook row-major cell list whatever order the engine uses, so
    that its figure stays comparable from one commit to the next."""
    for i in prange(x.shape[0]):
        cx = min(max(int(math.floor((x[i] - x0) * inv_s)), 0), nx - 1)
        cz = min(max(int(math.floor((z[i] - z0) * inv_s)), 0), nz - 1)
        cell[i] = cz * nx + cx


def time_reference(sim, steps: int) -> float:
    """Wall time of ``steps`` bare reference steps (cell-list rebuild + one force pass) on
    the particles of ``sim``."""
    import numpy as np
    from .core.neighbours import Grid, counting_sort, gather_rows
    k, sg = sim.k, sim.grid
    # the reference's own grid: cells of side 2h, 3 x 3 window (the textbook cell list)
    g = Grid(sg.x0, sg.z0, sg.x0 + sg.nx * sg.s, sg.z0 + sg.nz * sg.s, 2.0 * k.h)
    S = (sim.for_probes().S if sim.backend != "cpu" else sim.S)[:5].copy()
    S2 = np.empty_like(S)
    cell = np.empty(sim.n, np.int64)
    perm = np.empty(sim.n, np.int64)
    count = np.empty(g.ncell + 1, np.int64)
    start = np.empty(g.ncell + 1, np.int64)
    ax, az, drho = np.zeros(sim.n), np.zeros(sim.n), np.zeros(sim.n)
    t0 = time.perf_counter()
    for _ in range(steps):
        _reference_cells(S[0], S[1], g.x0, g.z0, 1.0 / g.s, g.nx, g.nz, cell)
        counting_sort(cell, g.ncell, perm, start, count)
        gather_rows(S, perm, S2)
        S, S2 = S2, S
        _reference_cells(S[0], S[1], g.x0, g.z0, 1.0 / g.s, g.nx, g.nz, cell)
        _reference_forces(S[0], S[1], S[2], S[3], S[4], cell, start, g.nx, g.nz, k.h,
                          k.mass, k.alpha, k.c0, k.rho0, sim.alpha_d, sim.delta, ax, az, drho)
    return time.perf_counter() - t0


def _scene_config(a, pair_pass, sets=()):
    """A scene file at ``a.dp`` with the given pair pass and ``--scheme`` overrides."""
    from .config import load_scene
    return load_scene(a.scene, [f"physics.pair_pass={pair_pass}", *sets],
                      **{"resolution.dp": a.dp, "run.progress_every": 0.0})


STAGES = ("sort", "before the pair pass", "pair pass", "rest")


def time_steps(sim, steps: int, stages=None) -> float:
    """Wall time of ``steps`` whole steps. ``stages``: a dict that gets each stage's time
    added (STAGES: the cell list and sort; the filters, shifting, EOS, walls' pressure and
    correction; the pair pass; the parts, time step and update); on the CPU backend only,
    where a stage's clock is not a device's queue."""
    t0 = time.perf_counter()
    if stages is None:
        for _ in range(steps):
            sim.sort()
            euler = sim.advance()
            sim.integrate(euler)
    else:
        forces0 = sim.timing["forces"]
        ts = [0.0, 0.0, 0.0]
        for _ in range(steps):
            a = time.perf_counter()
            sim.sort()
            b = time.perf_counter()
            euler = sim.advance()
            c = time.perf_counter()
            sim.integrate(euler)
            ts[0] += b - a
            ts[1] += c - b
            ts[2] += time.perf_counter() - c
        pair = sim.timing["forces"] - forces0
        for k, v in zip(STAGES, (ts[0], ts[1], pair, ts[2] - pair)):
            stages.setdefault(k, []).append(v)
    sync = getattr(sim, "synchronize", None)
    if sync is not None:   # the cuda backend: wait for the device's last kernels
        sync()
    return time.perf_counter() - t0


def stage_line(name: str, stages: dict, steps: int) -> str:
    """Each stage's median time a step [ms] (time_steps' ``stages``)."""
    return f"#   {name}: " + ", ".join(
        f"{k} {1e3 * statistics.median(stages[k]) / steps:.2f}" for k in STAGES) + " ms a step"


def simulation_class(backend: str):
    """The Simulation class of ``bench --backend``, refused as ``run --backend`` refuses it."""
    from .solver import Simulation
    if backend == "cpu":
        return Simulation
    from .gpu import BackendError, require
    try:
        require()
    except BackendError as e:
        raise SystemExit(f"bench: {e}") from None
    from .gpu.backend import CudaSimulation
    return CudaSimulation


def against(a) -> int:
    """This tree's engine against the one in the checkout ``a.against``, back to back.

    ``a.repeats`` rounds; each round runs ``python -m sph bench --scene`` once in the other
    checkout, then once in this one (each in its own process, from its own folder, so each
    reads its own scene file with its own defaults and its own Numba cache), and the medians
    over the rounds are compared: wall seconds per simulated second and particle-steps/s."""
    import os
    import subprocess
    import tempfile
    from pathlib import Path
    here = Path(__file__).resolve().parents[1]
    trees = {"reference": Path(a.against).resolve(), "this": here}
    for name, root in trees.items():
        if not (root / "sph" / "__init__.py").is_file():
            raise SystemExit(f"bench --against: {root} holds no sph/ package")
        if not (root / a.scene).is_file():
            raise SystemExit(f"bench --against: {root / a.scene} does not exist (give --scene "
                             f"relative to the checkouts' roots)")
    got = {name: [] for name in trees}
    print(f"# sph bench --against {trees['reference']}: {a.scene} at dp = {a.dp} m, "
          f"{a.steps} steps, {a.repeats} rounds (median)", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeats):
            for name, root in trees.items():
                out = Path(tmp) / f"{name}_{r}.json"
                cmd = [sys.executable, "-m", "sph", "bench", "--scene", a.scene, "--dp",
                       str(a.dp), "--steps", str(a.steps), "--repeats", "1", "--json", str(out)]
                if a.threads:
                    cmd += ["--threads", str(a.threads)]
                env = dict(os.environ, PYTHONPATH=str(root))
                res = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
                if res.returncode != 0:
                    sys.stderr.write(res.stdout + res.stderr)
                    raise SystemExit(f"bench --against: the {name} engine failed ({root})")
                row = json.loads(out.read_text())[0]
                got[name].append(row)
                print(f"round {r + 1}  {name:>9}: {row['wall_s_per_simulated_s']:7.2f} wall s "
                      f"per simulated s, {row['particle_steps_per_s'] / 1e6:6.3f} M "
                      f"particle-steps/s, dt {row['dt_s']:.3e} s", flush=True)
    med = {name: {key: statistics.median(r[key] for r in rows)
                  for key in ("wall_s_per_simulated_s", "particle_steps_per_s", "dt_s")}
           for name, rows in got.items()}
    speedup = (med["reference"]["wall_s_per_simulated_s"]
               / med["this"]["wall_s_per_simulated_s"])
    print(f"median: reference {med['reference']['wall_s_per_simulated_s']:.2f}, this "
          f"{med['this']['wall_s_per_simulated_s']:.2f} wall s per simulated s: "
          f"{speedup:.2f} times faster", flush=True)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"scene": a.scene, "dp": a.dp, "steps": a.steps,
                       "reference_tree": str(trees["reference"]), "rounds": got,
                       "median": med, "speedup": speedup}, fh, indent=2)
    return 0


def main(a) -> int:
    schemes = list(getattr(a, "scheme", None) or [])
    scheme_cfg = None
    if schemes:   # bad input is refused before anything is built or compiled
        if not a.scene:
            raise SystemExit("bench --scheme needs --scene")
        if getattr(a, "against", None):
            raise SystemExit("bench --scheme and --against do not combine: --against times "
                             "the scene's own scheme in two trees")
        scheme_cfg = _scene_config(a, "symmetric", schemes)   # a bad KEY=VALUE fails here
    if getattr(a, "against", None):
        if not a.scene:
            raise SystemExit("bench --against needs --scene")
        return against(a)
    from ._numba import set_threads
    Simulation = simulation_class(getattr(a, "backend", "cpu"))
    threads = set_threads(a.threads)
    sizes = [int(float(s)) for s in str(a.particles).split(",") if s.strip()]
    if a.scene:
        sizes = [0]   # one row: the scene's own particles
    rows = []
    what = (f"scene {a.scene} at dp = {a.dp} m (its own h/dp)" if a.scene
            else f"still-water tank, h/dp = {a.h_over_dp}")
    what += f", backend {Simulation.backend}"
    print(f"# sph bench: {what}, {threads} thread(s), "
          f"{a.steps} steps x {a.repeats} repeats (median)", flush=True)
    print(f"{'particles':>10} {'h/dp':>6} {'threads':>7} {'steps':>6} "
          f"{'M p-steps/s':>12} {'wall s':>8} {'bytes/particle':>15} "
          f"{'reference M/s':>14} {'ratio':>6}"
          + (f" {'gather M/s':>11} {'speed-up':>8}" if a.gather else ""), flush=True)
    for n in sizes:
        if a.scene:
            sim = Simulation(_scene_config(a, "symmetric"))
        else:
            sim = Simulation(tank_config(n, a.h_over_dp, precision=getattr(a, "precision",
                                                                         "float64")))
        time_steps(sim, 5)  # compile and settle
        time_reference(sim, 2)
        sim_s = None
        if scheme_cfg is not None:
            sim_s = Simulation(scheme_cfg)
            time_steps(sim_s, 5)
        sim_g = None
        if a.gather:
            sim_g = Simulation(_scene_config(a, "gather") if a.scene
                               else tank_config(n, a.h_over_dp, pair_pass="gather"))
            time_steps(sim_g, 5)
        walls, refs, gath, sch = [], [], [], []
        # with --scheme on the CPU, each stage's time too (both runs' stages)
        staged = sim_s is not None and sim.backend == "cpu"
        st, st_s = ({}, {}) if staged else (None, None)
        for _ in range(a.repeats):  # interleaved, so that all see the same machine load
            walls.append(time_steps(sim, a.steps, st))
            refs.append(time_reference(sim, a.steps))
            if sim_g is not None:
                gath.append(time_steps(sim_g, a.steps))
            if sim_s is not None:
                sch.append(time_steps(sim_s, a.steps, st_s))
        wall = statistics.median(walls)
        rate = sim.n * a.steps / wall
        ref_rate = sim.n * a.steps / statistics.median(refs)
        mem = sum(v.nbytes for v in vars(sim).values() if hasattr(v, "nbytes"))
        row = {"particles": sim.n, "h_over_dp": a.h_over_dp, "threads": threads,
               "backend": sim.backend, "precision": sim.precision,
               "steps": a.steps, "particle_steps_per_s": rate,
               "force_evaluations_per_step": 1, "wall_s_median": wall,
               "wall_s_all": walls, "bytes_per_particle": mem / sim.n,
               "reference_particle_steps_per_s": ref_rate,
               "ratio_to_reference": rate / ref_rate}
        extra = ""
        if sim_g is not None:
            g_rate = sim_g.n * a.steps / statistics.median(gath)
            row.update({"gather_particle_steps_per_s": g_rate,
                        "speedup_over_gather": rate / g_rate})
            extra = f" {g_rate / 1e6:>11.3f} {rate / g_rate:>8.2f}"
            del sim_g
        if sim_s is not None:
            s_wall = statistics.median(sch)
            row.update({"scheme": list(schemes), "scheme_wall_s_median": s_wall,
                        "scheme_wall_s_all": sch, "scheme_step_ratio": s_wall / wall,
                        "scheme_dt_s": sim_s.dt,
                        "scheme_wall_s_per_simulated_s": s_wall / a.steps / sim_s.dt})
            extra += (f"   {' '.join(schemes)}: {s_wall / wall:.2f} times the step, "
                      f"{s_wall / a.steps / sim_s.dt:.1f} wall s per simulated s")
            if staged:
                row.update({"stages_ms_per_step": {
                    k: 1e3 * statistics.median(st[k]) / a.steps for k in STAGES},
                    "scheme_stages_ms_per_step": {
                    k: 1e3 * statistics.median(st_s[k]) / a.steps for k in STAGES}})
            del sim_s
        if a.scene:
            row.update({"scene": a.scene, "dp": a.dp, "h_over_dp": sim.k.h / sim.k.dp,
                        "dt_s": sim.dt,
                        "wall_s_per_simulated_s": wall / a.steps / sim.dt})
            extra += (f"   dt {sim.dt:.3e} s: {wall / a.steps / sim.dt:.1f} wall s per "
                      f"simulated s")
        rows.append(row)
        print(f"{sim.n:>10d} {sim.k.h / sim.k.dp:>6.3f} {threads:>7d} {a.steps:>6d} "
              f"{rate / 1e6:>12.3f} {wall:>8.3f} {mem / sim.n:>15.0f} "
              f"{ref_rate / 1e6:>14.3f} {rate / ref_rate:>6.2f}{extra}", flush=True)
        if staged:
            print("# stages (medians):", flush=True)
            print(stage_line("the scene's scheme", st, a.steps), flush=True)
            print(stage_line(" ".join(schemes), st_s, a.steps), flush=True)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(rows, fh, indent=2)
    return 0
