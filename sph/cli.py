"""Command line: ``python -m sph run | bench | keys | schema | export | animate``."""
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
    make_sim = backend_class(getattr(a, "backend", "cpu"), cfg)   # refused before any output
    from .output import RUN_SOURCE_HASH, write_all
    from .solver import CHECKPOINT, Recorder, run
    out = Path(a.out)
    ck = out / CHECKPOINT
    ck_engine = out / CHECKPOINT_ENGINE
    r = cfg["run"]
    resume = a.resume or a.resume_or_restart
    sim = None
    if resume and ck.is_file():
        why, loaded = _checkpoint(ck, ck_engine, cfg)
        if why and a.resume:
            raise ConfigError(f"--resume: {ck} {why}; remove it or run without --resume")
        if why:
            print(f"[sph] --resume-or-restart: {ck} {why}: starting at t = 0",
                  file=sys.stderr, flush=True)
            ck.unlink()
        else:
            sim, rec = loaded
            sim = on_backend(sim, make_sim)
            sim.cfg["run"]["t_end"] = r["t_end"]
            print(f"[sph] resuming {cfg['name']} from t = {sim.t:.6g} s (step {sim.step}) "
                  f"in {ck}", file=sys.stderr, flush=True)
    elif resume:
        print(f"[sph] --resume: no checkpoint in {out}, starting at t = 0",
              file=sys.stderr, flush=True)
    if sim is None:
        sim = make_sim(cfg)
        rec = Recorder(sim, r["t_end"], r["probe_every"], r["snapshot_every"])
    print(f"[sph] scene {cfg['name']}: {sim.n} particles {sim.n_start}, dp = {sim.k.dp:g} m, "
          f"h = {sim.k.h:.4g} m, c0 = {sim.k.c0:.4g} m/s, t_end = {r['t_end']:g} s, "
          f"{threads} thread(s), backend {sim.backend}"
          + (f", precision {sim.precision}" if sim.precision != "float64" else ""),
          file=sys.stderr, flush=True)
    every = r["checkpoint_every"] if a.checkpoint_every is None else a.checkpoint_every
    if every > 0:
        out.mkdir(parents=True, exist_ok=True)
        # the engine that writes the checkpoints, so that no run resumes on another one
        ck_engine.write_text(RUN_SOURCE_HASH + "\n")
    run(sim, r["t_end"], rec, progress_every=r["progress_every"],
        checkpoint=ck if every > 0 else None, checkpoint_every=every)
    import time as _t
    c = _t.perf_counter()
    sim.timing["output"] = 0.0
    write_all(out, rec, sim, threads)
    sim.timing["output"] = _t.perf_counter() - c
    if a.profile:
        print(profile_table(sim), file=sys.stderr, flush=True)
        from .output import atomic_json, summary
        atomic_json(summary(sim, threads), out / "summary.json")
    for f in (ck, ck_engine):
        if f.is_file():
            f.unlink()
    print(f"[sph] done: {sim.step} steps, {sim.wall_seconds:.1f} s wall, "
          f"{sim.n * sim.step / sim.wall_seconds / 1e6:.2f} M particle-steps/s -> {a.out}",
          file=sys.stderr, flush=True)
    return 0


def backend_class(backend: str, cfg: dict):
    """The Simulation class of ``--backend``, after the checks that refuse it before any
    output is written: the cuda extra installed, a device (or the simulator), and no scene
    key the cuda backend does not run."""
    from .solver import Simulation
    if backend == "cpu":
        return Simulation
    from .gpu import BackendError, require
    try:
        require()
    except BackendError as e:
        raise ConfigError(str(e)) from None
    from .gpu.backend import CudaSimulation
    return CudaSimulation


def on_backend(sim, make_sim):
    """A checkpoint's simulation moved to the backend of ``make_sim``: a checkpoint holds
    the host state, whichever backend wrote it."""
    if type(sim) is make_sim:
        if hasattr(sim, "to_device"):
            sim.adopt()
        return sim
    if make_sim.backend == "cpu":
        return sim.as_cpu()
    return make_sim.from_cpu(sim)


def profile_table(sim) -> str:
    """Where the wall time went, by stage (the sum differs from the total by Python glue)."""
    tm = sim.timing
    total = sim.wall_seconds + tm.get("output", 0.0)
    lines = [f"[sph] cost by stage over {sim.step} steps, {sim.n} particles "
             f"({total:.2f} s wall in all):",
             f"  {'stage':<24} {'seconds':>9} {'share':>7} {'us/step':>9}"]
    for k, v in tm.items():
        lines.append(f"  {k:<24} {v:9.3f} {100 * v / max(total, 1e-12):6.1f}% "
                     f"{1e6 * v / max(sim.step, 1):9.1f}")
    rest = total - sum(tm.values())
    lines.append(f"  {'other (Python glue)':<24} {rest:9.3f} {100 * rest / max(total, 1e-12):6.1f}%")
    return "\n".join(lines)


CHECKPOINT_ENGINE = "checkpoint.engine"


def _checkpoint(ck, ck_engine, cfg):
    """(why not, None) when the checkpoint ``ck`` cannot continue the run of ``cfg`` with
    this engine, else (None, (sim, recorder)): it must come from the engine in the tree (the
    hash in ``ck_engine``, written beside it) and from the same scene config (t_end may
    grow)."""
    from .output import RUN_SOURCE_HASH
    from .solver import load_checkpoint
    engine = ck_engine.read_text().strip() if ck_engine.is_file() else None
    if engine != RUN_SOURCE_HASH:
        return (f"was written by engine {engine or '(unknown: no ' + ck_engine.name + ')'}, "
                f"this is {RUN_SOURCE_HASH}"), None
    sim, rec = load_checkpoint(ck)
    a, b = _resumable(sim.cfg), _resumable(cfg)
    if a != b:
        diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
        return f"was written with another scene config (keys that differ: {', '.join(diff)})", None
    return None, (sim, rec)


def _flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = json.dumps(v, sort_keys=True)
    return out


def _resumable(cfg):
    """What must match between a checkpoint and the run that resumes it (t_end may grow)."""
    f = _flat(cfg)
    f.pop("run.t_end", None)
    f.pop("run.checkpoint_every", None)
    f.pop("run.progress_every", None)
    return f


def _cmd_bench(a) -> int:
    from .bench import main as bench_main
    return bench_main(a)


def _cmd_keys(a) -> int:
    from .config import describe_keys
    print("\n".join(describe_keys()))
    return 0


def _cmd_schema(a) -> int:
    from .schema import dumps
    text = dumps()
    if a.out:
        Path(a.out).write_text(text)
    else:
        sys.stdout.write(text)
    return 0


def _cmd_export(a) -> int:
    from .export import export_vtk
    pvd = export_vtk(a.run, a.vtk)
    print(f"wrote {pvd} (open it in ParaView)")
    return 0


def _cmd_animate(a) -> int:
    from .export import animate
    out = animate(a.run, a.out or str(Path(a.run) / f"particles_{a.field}.gif"), a.field, a.fps,
                  xlim=a.xlim, zlim=a.zlim)
    print(f"wrote {out}")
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
    r.add_argument("--backend", choices=("cpu", "cuda"), default="cpu",
                   help="cpu (default: Numba's threads) or cuda (a GPU; needs the cuda extra, "
                        'pip install -e ".[cuda]"; docs/method.md, backends)')
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scene key, e.g. --set physics.alpha=0.02")
    r.add_argument("--profile", action="store_true",
                   help="print the wall time by stage (neighbour search, forces, "
                        "integration, probes, parts, output) at the end")
    rg = r.add_mutually_exclusive_group()
    rg.add_argument("--resume", action="store_true",
                    help="continue from OUT/checkpoint.pkl if there is one (same engine and "
                         "scene config, t_end may be larger; refused otherwise)")
    rg.add_argument("--resume-or-restart", action="store_true",
                    help="as --resume, but a checkpoint of another engine or scene config is "
                         "removed and the run starts at t = 0 (the workflow's simulate rule)")
    r.add_argument("--checkpoint-every", type=float, default=None, metavar="SECONDS",
                   help="checkpoint interval in wall seconds (run.checkpoint_every; 0: none)")
    r.set_defaults(func=_cmd_run)
    b = sub.add_parser("bench", help="throughput of whole steps on a still-water tank")
    b.add_argument("--particles", default="20000,100000",
                   help="comma-separated particle counts")
    b.add_argument("--h-over-dp", type=float, default=1.414)
    b.add_argument("--threads", type=int, default=None)
    b.add_argument("--backend", choices=("cpu", "cuda"), default="cpu",
                   help="time the cpu or the cuda backend (the reference loop stays on the "
                        "CPU)")
    b.add_argument("--precision", choices=("float64", "mixed"), default="float64",
                   help="physics.precision of the still-water tank")
    b.add_argument("--steps", type=int, default=200)
    b.add_argument("--repeats", type=int, default=3, help="timed repeats (median reported)")
    b.add_argument("--json", help="write the results to this JSON file")
    b.add_argument("--scene", help="time steps of this scene file (at --dp) in place of the "
                                   "still-water tank; --particles and --h-over-dp are ignored")
    b.add_argument("--dp", type=float, default=0.01, help="particle spacing for --scene [m]")
    b.add_argument("--gather", action="store_true",
                   help="also time the engine with physics.pair_pass = gather (each pair "
                        "twice) on the same tank, interleaved, and print the speed-up")
    b.add_argument("--scheme", action="append", default=[], metavar="KEY=VALUE",
                   help="with --scene: also time the scene with these overrides (repeat for "
                        "several), interleaved with the scene's own scheme, and print the "
                        "ratio of their step times")
    b.add_argument("--against", metavar="CHECKOUT",
                   help="with --scene: time this tree's engine and the one in another "
                        "checkout (e.g. a git worktree of the last release) back to back, "
                        "--repeats rounds, and print both medians and the speed-up")
    b.set_defaults(func=_cmd_bench)
    k = sub.add_parser("keys", help="list every scene key with its range and default")
    k.set_defaults(func=_cmd_keys)
    s = sub.add_parser("schema", help="print a JSON Schema of the scene keys (for editors)")
    s.add_argument("--out", help="write it to this file instead")
    s.set_defaults(func=_cmd_schema)
    e = sub.add_parser("export", help="particle snapshots as VTK files and a .pvd collection")
    e.add_argument("run", help="run folder with particles.nc")
    e.add_argument("--vtk", required=True, metavar="DIR", help="folder for the .vtu and .pvd")
    e.set_defaults(func=_cmd_export)
    m = sub.add_parser("animate", help="an animation of the particles (GIF, or MP4 with ffmpeg)")
    m.add_argument("run", help="run folder with particles.nc")
    m.add_argument("--out", help="output .gif or .mp4 (default RUN/particles_FIELD.gif)")
    m.add_argument("--field", default="u", help="colour by u, w, rho, p or kind (default u)")
    m.add_argument("--fps", type=int, default=8, help="frames per second")
    m.add_argument("--xlim", type=float, nargs=2, metavar=("X0", "X1"),
                   help="draw x in [X0, X1] m (default: the whole tank)")
    m.add_argument("--zlim", type=float, nargs=2, metavar=("Z0", "Z1"),
                   help="draw z in [Z0, Z1] m (default: the whole tank)")
    m.set_defaults(func=_cmd_animate)
    return ap


def main(argv=None) -> int:
    a = parser().parse_args(argv)
    try:
        return a.func(a)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - a failed run says why and writes nothing
        if a.cmd in ("export", "animate") and isinstance(e, (OSError, ValueError, RuntimeError)):
            print(f"error: {e}", file=sys.stderr)
            return 2
        from .solver import SimulationError
        if isinstance(e, SimulationError):
            print(f"error: simulation failed: {e}; no output was written", file=sys.stderr)
            return 1
        raise
