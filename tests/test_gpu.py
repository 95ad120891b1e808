"""The cuda backend without a device: its kernels compiled for sm_80 and sm_90 (no spill),
its results under Numba's CUDA simulator against the CPU's, and its refusals.

The simulator runs in a subprocess of its own (NUMBA_ENABLE_CUDASIM must be set before
numba.cuda is first imported, and it replaces numba.cuda for the whole process)."""
import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
HAVE_CUDA = importlib.util.find_spec("numba_cuda") is not None
needs_cuda = pytest.mark.skipif(not HAVE_CUDA, reason='the cuda extra: pip install -e ".[cuda]"')


def _run(code, env_extra=None, timeout=900):
    env = dict(os.environ, PYTHONPATH=str(ROOT), **(env_extra or {}))
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True,
                         text=True, timeout=timeout)
    return res


@pytest.fixture(scope="module")
def compile_rows():
    from sph.gpu.check import compile_table
    return compile_table(root=str(ROOT))


@needs_cuda
def test_every_kernel_compiles_for_sm80_and_sm90_without_spills(compile_rows):
    from sph.gpu.kernels import KERNELS
    seen = {(r["kernel"].split("+")[0], r["target"]) for r in compile_rows}
    for k in KERNELS:
        for t in ("sm_80", "sm_90"):
            assert (k.__name__, t) in seen, f"{k.__name__} was not compiled for {t}"
    for r in compile_rows:
        assert r["registers"] > 0, r
        assert r["spill_stores"] == 0 and r["spill_loads"] == 0, r
    # the mixed pair pass really is float32 arithmetic, the float64 one has none
    rates = {(r["precision"], r["target"]): r for r in compile_rows if r["kernel"] == "k_rates"}
    assert rates[("float64", "sm_90")]["ptx_f32_ops"] == 0
    assert rates[("mixed", "sm_90")]["ptx_f32_ops"] > 50
    assert rates[("mixed", "sm_90")]["registers"] < rates[("float64", "sm_90")]["registers"]


@needs_cuda
def test_the_published_register_table_is_the_compilers(compile_rows):
    """docs/notes/gpu.md's table is the one the script writes from these compiles."""
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import gpu_table
    text = (ROOT / "docs" / "notes" / "gpu.md").read_text()
    assert gpu_table.table(compile_rows) in text, \
        "run: python workflow/scripts/gpu_table.py docs/notes/gpu.md"


SIM_CHECK = r"""
import json, sys
import numpy as np
from sph.config import load_scene
from sph.solver import Simulation
from sph.gpu.backend import CudaSimulation
scene, dp, steps, sets = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
def cfg():
    return load_scene(scene, sets, **{"resolution.dp": dp, "run.progress_every": 0.0})
a, b = Simulation(cfg()), CudaSimulation(cfg())
for _ in range(steps):
    for sim in (a, b):
        sim.sort(); e = sim.advance(); sim.integrate(e)
h = b.for_probes()
oa, ob = np.argsort(a.pid), np.argsort(h.pid)
out = {"n": int(a.n), "t": [a.t, h.t], "kind_equal": bool(np.array_equal(a.kind[oa], h.kind[ob]))}
for r, name in enumerate(("x", "z", "u", "w", "rho")):
    x, y = a.S[r][oa], h.S[r][ob]
    out[name] = float(np.max(np.abs(x - y)) / max(np.ptp(x), 1e-300))
x, y = a.p[oa], h.p[ob]
out["p"] = float(np.max(np.abs(x - y)) / max(np.ptp(x), 1e-300))
print("RESULT " + json.dumps(out))
"""


def _simulate(scene, dp, steps, *sets):
    code = ("import sys; sys.argv = " + repr(["x", scene, str(dp), str(steps), *sets])
            + "\n" + SIM_CHECK)
    res = _run(code, {"NUMBA_ENABLE_CUDASIM": "1"})
    assert res.returncode == 0, res.stdout + res.stderr
    line = [ln for ln in res.stdout.splitlines() if ln.startswith("RESULT ")][-1]
    return json.loads(line[7:])


@needs_cuda
@pytest.mark.slow
@pytest.mark.parametrize("scene,dp,steps,sets", [
    ("config/scenes/still_water.yaml", 0.04, 12,
     ["tank.length=0.6", "probes.gauges=[]", "probes.points=[]"]),
    ("config/scenes/wave_alone.yaml", 0.023, 2,
     ["physics.wall_boundary=extrapolated", "physics.shifting=0.05"]),
    # a shift every second step: the pair pass without the sums, then with, then the shift
    ("config/scenes/wave_alone.yaml", 0.023, 3,
     ["physics.shifting=0.05", "physics.shifting_every=2"]),
    # the current generator (recycling, buffers) and the packing relaxation every step
    ("config/scenes/current_alone.yaml", 0.04, 3,
     ["parts.current.ramp_time=0.01", "physics.packing_every=1"]),
    # periodic in x, disordered, the reverse correction and the hydrostatic split
    ("config/scenes/standing_wave.yaml", 0.0345, 3,
     ["tank.length=0.69", "parts.standing_wave.wavelength=0.69", "tank.periodic=true",
      "fluid.jitter=0.2", "physics.gradient_correction=0.5",
      "physics.hydrostatic_split=true", "probes.gauges=[]"]),
    # the correction from the last pair pass's sums (correction_lag), with shifting every
    # second step: rows from new sums (steps 1, 2), then kept through the sort (step 3)
    ("config/scenes/standing_wave.yaml", 0.0345, 4,
     ["tank.length=0.69", "parts.standing_wave.wavelength=0.69", "tank.periodic=true",
      "fluid.jitter=0.2", "physics.gradient_correction=0.5", "physics.correction_lag=true",
      "physics.shifting=0.05", "physics.shifting_every=2", "probes.gauges=[]"]),
    # the same without shifting, on the current generator: kept rows and kind changes
    ("config/scenes/current_alone.yaml", 0.04, 4,
     ["parts.current.ramp_time=0.01", "physics.gradient_correction=0.5",
      "physics.correction_lag=true", "physics.shifting_every=2"]),
])
def test_cuda_simulator_agrees_with_the_cpu_field_by_field(scene, dp, steps, sets):
    """The cuda backend's kernels (gather pass) against the CPU's (symmetric pass), every
    field within 1e-9 of its range after the steps; the time and the kinds equal."""
    r = _simulate(scene, dp, steps, *sets)
    assert r["t"][0] == r["t"][1] > 0
    assert r["kind_equal"]
    for f in ("x", "z", "u", "w", "rho", "p"):
        assert r[f] < 1e-9, (f, r)


def test_backend_cuda_without_the_extra_is_refused_naming_the_install(tmp_path):
    code = r"""
import importlib.util, sys
real = importlib.util.find_spec
importlib.util.find_spec = lambda name, *a: None if name == "numba_cuda" else real(name, *a)
from sph.cli import main
sys.exit(main(["run", "config/scenes/still_water.yaml", "--out", sys.argv[1], "--dp", "0.04",
               "--t-end", "0.01", "--backend", "cuda"]))
"""
    out = tmp_path / "run"
    res = _run("import sys; sys.argv = ['x', %r]\n" % str(out) + code)
    assert res.returncode == 2, res.stdout + res.stderr
    assert 'pip install -e ".[cuda]"' in res.stderr
    assert not out.exists()


def _refused_cuda_run(tmp_path, scene, simulator):
    """``run SCENE --backend cuda`` in a subprocess: its stderr; it must exit 2 with no
    output folder made."""
    out = tmp_path / "run"
    res = _run("import sys\nfrom sph.cli import main\nsys.exit(main(['run', %r, '--out', %r, "
               "'--dp', '0.04', '--t-end', '0.01', '--backend', 'cuda']))" % (scene, str(out)),
               {"NUMBA_ENABLE_CUDASIM": "1" if simulator else "0"})
    assert res.returncode == 2, res.stdout + res.stderr
    assert not out.exists()
    return res.stderr


@needs_cuda
def test_backend_cuda_without_a_device_is_refused_before_any_output(tmp_path):
    assert "no CUDA device" in _refused_cuda_run(tmp_path, "config/scenes/still_water.yaml",
                                                 simulator=False)


HOOKS_CHECK = r"""
import json
import numpy as np
from numba import cuda
from sph.core import kinds
from sph.core.cpu import F64
from sph.gpu import kernels as K
from sph.gpu.backend import DeviceLoops
rng = np.random.default_rng(5)
n = 4000
kind = rng.choice([kinds.FLUID, kinds.FLUID, kinds.WALL, kinds.BUFFER_IN, kinds.BUFFER_OUT,
                   kinds.WALL_IMPOSED], n).astype(np.int32)
S = rng.uniform(-1.0, 1.0, (8, n))
S[0] = rng.uniform(0.0, 2.0, n)
S[1] = rng.uniform(-0.25, 0.35, n)
S[4] = S[7] = rng.uniform(990.0, 1010.0, n)
box = (0.3, 0.7, 1.2, 1.6, -0.2, 0.9)        # inlet, outlet, the buffers' bottom, the shift
hyd = (0.3, 1000.0, 9.81, 1.6e5)               # depth, rho0, g, B
vel = (0.05, 0.07, 0.05, -0.07)
bins = (0.2, 0.04, 20)                          # the bins' lo, width, count
dep = rng.uniform(-0.5, 0.5, bins[2])
def hooks(loops, S, kind, idx, counts, acc, cnt, to_dev):
    m = loops.current_collect(kind, S[1], idx)
    loops.current_impose(idx, m, *S, kind, *vel, 0.01, *hyd)
    loops.current_transitions(idx, m, S[0], S[1], S[4], S[7], kind, *box, *hyd, counts)
    loops.current_lid(S[1], S[3], S[6], kind, 0.27)
    loops.current_bed_departure(S[0], S[1], S[4], kind, *bins, 0.05, *hyd, acc, cnt)
    loops.current_add_departure(S[0], S[1], S[4], S[7], kind, kinds.BUFFER_OUT, *bins, to_dev(dep),
                                *hyd)
out = {}
res = {}
for name in ("cpu", "cuda"):
    s, k = S.copy(), kind.copy()
    counts, acc, cnt = np.zeros(4, np.int64), np.zeros(bins[2]), np.zeros(bins[2])
    if name == "cpu":
        hooks(F64, s, k, np.empty(n, np.int64), counts, acc, cnt, lambda a: a)
    else:
        ds, dk = cuda.to_device(s), cuda.to_device(k)
        hooks(DeviceLoops(K.build("float64")), ds, dk, None, counts, acc, cnt, lambda a: a)
        s, k = ds.copy_to_host(), dk.copy_to_host()
    res[name] = (s, k, counts, acc, cnt)
(s0, k0, c0, a0, n0), (s1, k1, c1, a1, n1) = res["cpu"], res["cuda"]
out["counts"] = [c0.tolist(), c1.tolist()]
out["kind_equal"] = bool(np.array_equal(k0, k1))
out["state"] = float(np.max(np.abs(s0 - s1)))
out["bins"] = float(max(np.max(np.abs(a0 - a1)), np.max(np.abs(n0 - n1))))
out["changed"] = int(np.count_nonzero(k0 != kind))
print("RESULT " + json.dumps(out))
"""


@needs_cuda
def test_the_current_generators_hooks_on_the_device_are_the_cpus():
    """The current's recycling, kind changes, buffer motion, lid and buffer pressure on the
    device (every particle a thread) against the CPU's loops (the listed indices), on
    particles scattered across both openings: every transition happens, and the two agree
    to the last bit (the bins' atomic sums to rounding)."""
    res = _run(HOOKS_CHECK, {"NUMBA_ENABLE_CUDASIM": "1"})
    assert res.returncode == 0, res.stdout + res.stderr
    r = json.loads([ln for ln in res.stdout.splitlines() if ln.startswith("RESULT ")][-1][7:])
    cpu, dev = r["counts"]
    assert cpu == dev and min(cpu) > 10, r    # released, absorbed, recycled, pushed back
    assert r["kind_equal"] and r["changed"] > 100, r
    assert r["state"] == 0.0, r
    assert r["bins"] < 1e-9, r


def test_the_cpu_engine_hash_leaves_the_cuda_backend_out(tmp_path):
    """An edit to sph/gpu/ changes the cuda backend's hash, not the CPU's; an edit to the
    one source changes both."""
    import shutil
    from sph.output import source_hash
    dst = tmp_path / "sph"
    shutil.copytree(ROOT / "sph", dst, ignore=shutil.ignore_patterns("__pycache__"))
    cpu, cuda = source_hash(dst), source_hash(dst, backend="cuda")
    f = dst / "gpu" / "kernels.py"
    f.write_text(f.read_text() + "\nEXTRA = 1\n")
    assert source_hash(dst) == cpu and source_hash(dst, backend="cuda") != cuda
    f = dst / "core" / "physics.py"
    f.write_text(f.read_text().replace("F(-5.0)", "F(-5.000001)"))
    assert source_hash(dst) != cpu


def test_mixed_precision_changes_the_pair_pass_only_by_float32_rounding():
    """One step of a wave tank in mixed against float64 (same state): the accelerations
    agree to float32's precision, not to float64's, and not worse."""
    from sph.config import load_scene
    from sph.solver import Simulation
    out = {}
    for prec in ("float64", "mixed"):
        sim = Simulation(load_scene(ROOT / "config/scenes/wave_alone.yaml",
                                    [f"physics.precision={prec}"],
                                    **{"resolution.dp": 0.02, "run.progress_every": 0.0}))
        sim.sort()
        sim.advance()
        sim.rates()
        out[prec] = (sim.az.copy(), sim.drho.copy())
    az, dr = out["float64"]
    az32, dr32 = out["mixed"]
    scale = np.max(np.abs(az))
    err = np.max(np.abs(az32 - az)) / scale
    assert 1e-9 < err < 1e-4, err
    assert np.max(np.abs(dr32 - dr)) / np.max(np.abs(dr)) < 1e-3


RESUME_CHECK = r"""
import json, sys, tempfile
from pathlib import Path
import numpy as np
from sph.cli import on_backend
from sph.config import load_scene
from sph.solver import Recorder, Simulation, load_checkpoint, save_checkpoint
from sph.gpu.backend import CudaSimulation
def cfg():
    return load_scene("config/scenes/still_water.yaml",
                      ["tank.length=0.6", "probes.gauges=[]", "probes.points=[]"],
                      **{"resolution.dp": 0.04, "run.progress_every": 0.0})
def steps(sim, n):
    for _ in range(n):
        sim.sort(); e = sim.advance(); sim.integrate(e)
ref = Simulation(cfg()); steps(ref, 8)
out = {}
for first, second in ((CudaSimulation, Simulation), (Simulation, CudaSimulation)):
    sim = first(cfg()); steps(sim, 4)
    with tempfile.TemporaryDirectory() as d:
        ck = Path(d) / "checkpoint.pkl"
        save_checkpoint(ck, sim, Recorder(sim, 1.0, 0.1))
        sim2, _ = load_checkpoint(ck)
    sim2 = on_backend(sim2, second)
    assert type(sim2) is second, type(sim2)
    steps(sim2, 4)
    h = sim2.for_probes()
    oa, ob = np.argsort(ref.pid), np.argsort(h.pid)
    out[first.backend + "->" + second.backend] = max(
        float(np.max(np.abs(ref.S[r][oa] - h.S[r][ob])) / max(np.ptp(ref.S[r]), 1e-300))
        for r in range(5))
    out["t " + first.backend] = [ref.t, h.t]
print("RESULT " + json.dumps(out))
"""


@needs_cuda
@pytest.mark.slow
def test_a_checkpoint_resumes_on_the_other_backend():
    res = _run(RESUME_CHECK, {"NUMBA_ENABLE_CUDASIM": "1"})
    assert res.returncode == 0, res.stdout + res.stderr
    r = json.loads([ln for ln in res.stdout.splitlines() if ln.startswith("RESULT ")][-1][7:])
    for key in ("cuda->cpu", "cpu->cuda"):
        assert r[key] < 1e-9, r
    assert r["t cuda"][0] == r["t cuda"][1] and r["t cpu"][0] == r["t cpu"][1]


@needs_cuda
@pytest.mark.slow
def test_the_device_check_runs_end_to_end_under_the_simulator(tmp_path):
    """workflow/scripts/device_check.py at its tiny size, so that its first run on a lent
    device does not fail on a typo: every stage's figures in its JSON."""
    out = tmp_path / "device.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT), NUMBA_ENABLE_CUDASIM="1")
    res = subprocess.run([sys.executable, "workflow/scripts/device_check.py", "--out", str(out),
                          "--tiny", "--threads", "1"], cwd=ROOT, env=env, capture_output=True,
                         text=True, timeout=1200)
    assert res.returncode == 0, res.stdout + res.stderr
    r = json.loads(out.read_text())
    assert r["mode"] == "simulator"
    kinds = {(b["backend"], b["precision"]) for b in r["bench"]}
    assert kinds == {("cpu", "float64"), ("cuda", "float64"), ("cuda", "mixed")}
    assert all(b["particle_steps_per_s"] > 0 for b in r["bench"])
    w = r["wave_alone"]
    assert w["device"]["backend"] == "cuda" and w["cpu"]["backend"] == "cpu"
    assert w["device"]["steps"] == w["cpu"]["steps"] > 0
    g = w["gauges"]
    assert len(g) > 3
    # same dp on both at the tiny size: the two surfaces agree
    assert max(v["eta_rms_difference_m"] for v in g.values() if v["eta_rms_difference_m"]
               == v["eta_rms_difference_m"]) < 1e-9
