"""Checks of the cuda backend that need no device (docs/notes/gpu.md).

:func:`signatures` runs a few steps of :class:`~sph.gpu.backend.CudaSimulation` with the
device replaced by host arrays and the kernels by recorders: nothing is computed, but every
kernel the backend launches is seen with the argument types it is launched with.

:func:`compile_table` compiles each of those kernels to PTX for each target
(``numba.cuda.compile_ptx``) and assembles it with ``ptxas -v`` from the
``nvidia-cuda-nvcc`` wheel: registers, spills, stack and the occupancy the registers allow
at the backend's block size. Numba asks the current device for its compute capability when
it compiles a device function; with no device, :func:`_no_device` answers with the target's.
"""
from __future__ import annotations

import contextlib
import glob
import os
import re
import subprocess
import sys
import tempfile
import types

import numpy as np

TARGETS = ((8, 0), (9, 0))
PRECISIONS = ("float64", "mixed")
# the scenes whose runs launch every kernel between them (dynamic and extrapolated walls,
# shifting, the Shepard filter, XSPH continuity, both integrators, piston, sponge, current
# generator and packing)
SCENES = (
    ("config/scenes/wave_alone.yaml", 0.02,
     ["physics.wall_boundary=extrapolated", "physics.shifting=0.05", "physics.shepard_every=1",
      "physics.xsph_continuity=true"]),
    ("config/scenes/still_water.yaml", 0.04, ["physics.integrator=verlet"]),
    # periodic in x, the correction and the split: the corrected pair pass, its pass, the wrap
    ("config/scenes/standing_wave.yaml", 0.0345,
     ["tank.length=0.69", "parts.standing_wave.wavelength=0.69", "tank.periodic=true",
      "physics.gradient_correction=0.5", "physics.hydrostatic_split=true",
      "probes.gauges=[]"]),
    # the correction from the pair pass's sums (correction_lag) with shifting
    ("config/scenes/standing_wave.yaml", 0.0345,
     ["tank.length=0.69", "parts.standing_wave.wavelength=0.69", "tank.periodic=true",
      "physics.gradient_correction=0.5", "physics.correction_lag=true",
      "physics.shifting=0.05", "probes.gauges=[]"]),
    # the current generator's hooks (buffer pressure, lid) and the packing relaxation
    ("config/scenes/current_alone.yaml", 0.04,
     ["parts.current.buffer_pressure=wave", "parts.current.rigid_lid=true",
      "parts.current.ramp_time=1.0", "physics.packing_every=1"]),
)
# a kernel's name in the table for its builds with the correction, with wrapping windows,
# with shifting's sums in the pair pass
CORRECTED_SUFFIX = "+correction"
PERIODIC_SUFFIX = "+periodic"
SHIFTED_SUFFIX = "+shifting"


def _name(kernel, corrected, periodic, shifted=False):
    """A kernel's name in the table: the builds differ only in the pair pass (corrected,
    shifted) and in the kernels with neighbour windows (periodic)."""
    from .kernels import PAIR_KERNELS, WINDOW_KERNELS
    return (kernel + (CORRECTED_SUFFIX if corrected and kernel in PAIR_KERNELS else "")
            + (SHIFTED_SUFFIX if shifted and kernel in PAIR_KERNELS else "")
            + (PERIODIC_SUFFIX if periodic and kernel in WINDOW_KERNELS else ""))
# per SM, for sm_80 and sm_90 alike: registers, threads, blocks; registers are allocated to
# a warp in units of 256
SM = {"registers": 65536, "threads": 2048, "blocks": 32, "reg_unit": 256}


class _HostArray(np.ndarray):
    """A host array standing in for a device array."""

    def copy_to_host(self, out=None):
        if out is not None:
            out[...] = self
            return out
        return np.array(self)

    def copy_to_device(self, a):
        self[...] = a


def _fake_cuda():
    def to_device(a):
        return np.array(a).view(_HostArray)

    def device_array(shape, dtype=np.float64):
        return np.zeros(shape, dtype).view(_HostArray)

    def device_array_like(a):
        return np.zeros_like(np.asarray(a)).view(_HostArray)
    return types.SimpleNamespace(to_device=to_device, device_array=device_array,
                                 device_array_like=device_array_like)


def _typeof(a):
    import numba
    if isinstance(a, np.ndarray):
        return numba.typeof(np.asarray(a))
    return numba.typeof(a)


class _Recorder:
    def __init__(self, fn, seen, log=None, corrected=False, periodic=False, shifted=False):
        self.fn = fn
        self.seen = seen
        self.log = log
        self.name = _name(fn.__name__, corrected, periodic, shifted)

    def __getitem__(self, config):
        def launch(*args):
            self.seen.setdefault(self.name, set()).add(tuple(_typeof(a) for a in args))
            if self.log is not None:
                self.log.append((self.fn.__name__, args))
        return launch


@contextlib.contextmanager
def _recording(seen, log=None, precisions=PRECISIONS):
    """The backend with host arrays for device arrays and recorders for kernels, for as
    long as the block runs; the real ones are put back after it."""
    from . import backend as B
    from . import kernels as K
    saved = B.cuda, dict(B._FAMILIES)
    B.cuda = _fake_cuda()
    B._FAMILIES.clear()
    for prec in precisions:
        for corrected in (False, True):
            for periodic in (False, True):
                for shifted in (False, True):
                    every = prec == "float64" and not corrected and not shifted
                    B._FAMILIES[(prec, corrected, periodic, shifted)] = K.build(
                        prec, kernel_jit=lambda fn, c=corrected, w=periodic, s=shifted:
                        _Recorder(fn, seen, log, c, w, s),
                        kernels=K.KERNELS if every else (K.k_rates,), corrected=corrected,
                        periodic=periodic, shifted=shifted)
    try:
        yield B.CudaSimulation
    finally:
        B.cuda = saved[0]
        B._FAMILIES.clear()
        B._FAMILIES.update(saved[1])


def _steps(sim, n):
    for _ in range(n):
        sim.sort()
        euler = sim.advance()
        sim.integrate(euler)


def step_launches(scene="config/scenes/wave_alone.yaml", dp=0.02, sets=(), root="."):
    """The kernels one step of a scene launches (after its first), with the bytes a
    particle each one's array arguments hold: (name, bytes a particle) per launch."""
    from ..config import load_scene
    log = []
    with _recording({}, log, ("float64",)) as CudaSimulation:
        sim = CudaSimulation(load_scene(os.path.join(root, scene), list(sets),
                                        **{"resolution.dp": dp, "run.progress_every": 0.0}))
        _steps(sim, 1)
        del log[:]
        _steps(sim, 1)
    out = []
    for name, args in log:
        b = 0
        for a in args:
            a = np.asarray(a) if isinstance(a, np.ndarray) else None
            if a is not None and a.shape and a.shape[-1] == sim.n:
                b += a.itemsize * (a.shape[0] if a.ndim == 2 else 1)
        out.append((name, b))
    return out


def signatures(root=".", steps=3):
    """{kernel name: {argument types, ...}} of every kernel the backend launches."""
    from ..config import load_scene
    seen = {}
    with _recording(seen) as CudaSimulation:
        for scene, dp, sets in SCENES:
            for prec in PRECISIONS:
                cfg = load_scene(os.path.join(root, scene),
                                 [*sets, f"physics.precision={prec}"],
                                 **{"resolution.dp": dp, "run.progress_every": 0.0})
                _steps(CudaSimulation(cfg), steps)
    return seen


@contextlib.contextmanager
def _no_device(cc):
    import numba.cuda.dispatcher as cd
    real = cd.get_current_device
    cd.get_current_device = lambda: types.SimpleNamespace(compute_capability=cc)
    try:
        yield
    finally:
        cd.get_current_device = real


def ptxas() -> str:
    """The ptxas of the nvidia-cuda-nvcc wheel (or on PATH)."""
    for base in sys.path:
        for p in glob.glob(os.path.join(base, "nvidia", "cuda_nvcc", "bin", "ptxas")):
            return p
    from shutil import which
    p = which("ptxas")
    if p is None:
        raise FileNotFoundError("ptxas not found: install the cuda extra (pip install -e "
                                "\".[cuda]\", which brings the nvidia-cuda-nvcc wheel)")
    return p


_RE = {
    "registers": re.compile(r"Used (\d+) registers"),
    "spill_stores": re.compile(r"(\d+) bytes spill stores"),
    "spill_loads": re.compile(r"(\d+) bytes spill loads"),
    "stack": re.compile(r"(\d+) bytes stack frame"),
}


def occupancy(registers: int, block: int) -> float:
    """Resident warps over the SM's most (64) that ``registers`` a thread allow at this
    block size (registers alone: shared memory is not what limits these kernels)."""
    warps_block = (block + 31) // 32
    per_warp = -(-registers * 32 // SM["reg_unit"]) * SM["reg_unit"]
    blocks = min(SM["registers"] // (per_warp * warps_block), SM["blocks"],
                 SM["threads"] // block)
    return blocks * warps_block / (SM["threads"] // 32)


def compile_table(seen=None, targets=TARGETS, root="."):
    """A row per (kernel, precision, target): registers, spills, stack, occupancy, and the
    PTX's float32 and float64 instruction counts."""
    from numba import cuda

    from . import kernels as K
    seen = seen if seen is not None else signatures(root)
    exe = ptxas()
    rows = []
    fams = {(p, c, w, s): K.build(p, kernel_jit=lambda fn: fn, corrected=c, periodic=w,
                                  shifted=s)
            for p in PRECISIONS for c in (False, True) for w in (False, True)
            for s in (False, True)}
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted(seen):
            corrected = CORRECTED_SUFFIX in name
            periodic = PERIODIC_SUFFIX in name
            shifted = SHIFTED_SUFFIX in name
            kernel = name.split("+")[0]
            for prec in PRECISIONS:
                if prec != "float64" and kernel not in K.PAIR_KERNELS:
                    continue
                for cc in targets:
                    for sig in sorted(seen[name], key=str):
                        with _no_device(cc):
                            ptx, _ = cuda.compile_ptx(
                                getattr(fams[(prec, corrected, periodic, shifted)], kernel),
                                sig, cc=cc)
                        f = os.path.join(tmp, f"{name}.ptx")
                        with open(f, "w") as fh:
                            fh.write(ptx)
                        arch = f"sm_{cc[0]}{cc[1]}"
                        res = subprocess.run([exe, "-v", f"-arch={arch}", f, "-o",
                                              f + ".cubin"], capture_output=True, text=True)
                        if res.returncode != 0:
                            raise RuntimeError(f"ptxas failed on {name} ({prec}, {arch}): "
                                               f"{res.stderr}")
                        info = {k: int(r.search(res.stderr).group(1)) if r.search(res.stderr)
                                else 0 for k, r in _RE.items()}
                        rows.append({"kernel": name, "precision": prec, "target": arch,
                                     "signature": str(sig), **info,
                                     "occupancy": occupancy(info["registers"], K.BLOCK),
                                     "ptx_f32_ops": len(re.findall(r"\.f32\b", ptx)),
                                     "ptx_f64_ops": len(re.findall(r"\.f64\b", ptx))})
    return rows
