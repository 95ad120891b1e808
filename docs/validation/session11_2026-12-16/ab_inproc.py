"""In-process A/B (session 11): whole steps of an older engine against this checkout's, on
the same scene or bench tank, in one process, alternating, median over the repeats.

The older engine is a copy of its ``sph/`` renamed ``sph_main`` in the folder $OLD_SPH_DIR:

    git worktree add /tmp/old b0b7489 && mkdir -p /tmp/oldpkg && cp -r /tmp/old/sph /tmp/oldpkg/sph_main
    OLD_SPH_DIR=/tmp/oldpkg python docs/validation/session11_2026-12-16/ab_inproc.py config/scenes/current_alone.yaml 10 50 0.01
    OLD_SPH_DIR=/tmp/oldpkg python docs/validation/session11_2026-12-16/ab_inproc.py 1e6 6 10

Arguments: a scene file and REPS STEPS DP, or a bench size and REPS STEPS. ("main" in the
output is the older engine, "colmajor" this checkout.)"""
import os, sys, time, statistics
sys.path.insert(0, os.environ.get('OLD_SPH_DIR', '/work/exp/s11'))
import sph, sph_main
from sph._numba import set_threads
set_threads(2); import sph_main._numba as m2; m2.set_threads(2)
from sph.solver import Simulation as SimNew
from sph_main.solver import Simulation as SimOld
what, reps, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def cfg(mod):
    if what.endswith('.yaml'):
        return mod.config.load_scene(what, [], **{"resolution.dp": float(sys.argv[4]), "run.progress_every": 0.0})
    return mod.bench.tank_config(int(float(what)), 1.414)
import sph.config, sph.bench, sph_main.config, sph_main.bench
sims = {'main': SimOld(cfg(sph_main)), 'colmajor': SimNew(cfg(sph))}
def run(s, k):
    t0 = time.perf_counter()
    for _ in range(k):
        s.sort(); e = s.advance(); s.integrate(e)
    return time.perf_counter() - t0
for s in sims.values():
    run(s, 5)
T = {k: [] for k in sims}
for r in range(reps):
    for k, s in (sims.items() if r % 2 == 0 else reversed(list(sims.items()))):
        T[k].append(run(s, steps))
n = sims['main'].n
med = {k: statistics.median(v) for k, v in T.items()}
print(f"{what} ({n} particles), {reps} alternations of {steps} steps:",
      "  ".join(f"{k} {n*steps/v/1e6:.3f} M p-steps/s" for k, v in med.items()),
      f"  colmajor/main {med['main']/med['colmajor']:.3f}")
