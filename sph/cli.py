"""Command line: ``python -m sph run | bench | keys``."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .config import ConfigError


def _cmd_run(a) -> int:
    from ._numba import set_threads
    from .config import load_scene
    threads = set_threads(a.threads)
    cfg = load_scene(a.scene, a.set, **{"resolution.dp": a.dp, "run.t_end": a.t_end,
                                        "run.snapshot_every": a.snapshot_every})
    from .output import write_all
    from .solver import Recorder, Simulation, run
    sim = Simulation(cfg)
    r = cfg["run"]
    print(f"[sph] scene {cfg['name']}: {sim.n} particles {sim.n_start}, dp = {sim.k.dp:g} m, "
          f"h = {sim.k.h:.4g} m, c0 = {sim.k.c0:.4g} m/s, t_end = {r['t_end']:g} s, "
          f"{threads} thread(s)", file=sys.stderr, flush=True)
    rec = Recorder(sim, r["t_end"], r["probe_every"], r["snapshot_every"])
    run(sim, r["t_end"], rec, progress_every=r["progress_every"])
    write_all(Path(a.out), rec, sim, threads)
    print(f"[sph] done: {sim.step} steps, {sim.wall_seconds:.1f} s wall, "
          f"{sim.n * sim.step / sim.wall_seconds / 1e6:.2f} M particle-steps/s -> {a.out}",
          file=sys.stderr, flush=True)
    return 0


def _cmd_bench(a) -> int:
    from .bench import main as bench_main
    return bench_main(a)


def _cmd_keys(a) -> int:
    from .config import describe_keys
    print("\n".join(describe_keys()))
    return 0


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m sph", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run a scene")
    r.add_argument("scene", help="scene YAML file")
    r.add_argument("--out", required=True, help="output folder")
    r.add_argument("--dp", type=float, help="particle spacing [m] (resolution.dp)")
    r.add_argument("--t-end", type=float, help="simulated time [s] (run.t_end)")
    r.add_argument("--snapshot-every", type=float,
                   help="particle snapshot interval [s] (run.snapshot_every)")
    r.add_argument("--threads", type=int, help="Numba threads")
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scene key, e.g. --set physics.alpha=0.02")
    r.set_defaults(func=_cmd_run)
    b = sub.add_parser("bench", help="throughput of whole steps on a still-water tank")
    b.add_argument("--particles", default="20000,100000",
                   help="comma-separated particle counts")
    b.add_argument("--h-over-dp", type=float, default=1.414)
    b.add_argument("--threads", type=int, default=None)
    b.add_argument("--steps", type=int, default=200)
    b.add_argument("--repeats", type=int, default=3, help="timed repeats (median reported)")
    b.add_argument("--json", help="write the results to this JSON file")
    b.set_defaults(func=_cmd_bench)
    k = sub.add_parser("keys", help="list every scene key with its range and default")
    k.set_defaults(func=_cmd_keys)
    return ap


def main(argv=None) -> int:
    a = parser().parse_args(argv)
    try:
        return a.func(a)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - a failed run says why and writes nothing
        from .solver import SimulationError
        if isinstance(e, SimulationError):
            print(f"error: simulation failed: {e}; no output was written", file=sys.stderr)
            return 1
        raise
