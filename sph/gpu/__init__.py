"""The cuda backend (``python -m sph run SCENE --backend cuda``; docs/method.md, backends;
docs/notes/gpu.md).

Every stage of a step runs on the device, one thread a particle, each calling the same body
of the one source as the CPU's loops (``sph/core/physics.py``): the cell list by a device
sort, the EOS, the extrapolated walls, the Shepard filter, shifting, the pair pass, the
time step's bounds, the integrator and the wall reflection; the parts' hooks through
``sim.loops`` (the piston's gauge, the sponge). The state stays on the device; it comes back
when the probes or the snapshots are due (``for_probes``).

It needs the optional extra: ``pip install -e ".[cuda]"`` (numba-cuda with the CUDA
runtime and nvcc wheels), and a CUDA device, or Numba's CUDA simulator
(``NUMBA_ENABLE_CUDASIM=1``), which runs the kernels' Python on the CPU, one thread at a
time: that is how the tests check the backend against the CPU without a device.
"""
from __future__ import annotations

import importlib.util
import os

INSTALL = 'pip install -e ".[cuda]"'


class BackendError(RuntimeError):
    """The cuda backend cannot run here; raised before anything is built or written."""


def simulator() -> bool:
    return os.environ.get("NUMBA_ENABLE_CUDASIM", "0") == "1"


def require() -> str:
    """'device' or 'simulator' where the cuda backend can run; a BackendError naming what
    is missing otherwise. Checks before any output is written."""
    if importlib.util.find_spec("numba_cuda") is None:
        raise BackendError(f"--backend cuda needs the cuda extra (numba-cuda and the CUDA "
                           f"wheels), which is not installed: {INSTALL}")
    if simulator():
        return "simulator"
    from numba import cuda
    try:
        ok = cuda.is_available()
    except Exception:  # noqa: BLE001  (a missing driver raises on some versions)
        ok = False
    if not ok:
        raise BackendError("--backend cuda: no CUDA device (the CUDA driver or a GPU is not "
                           "found); run on the cpu backend, or set NUMBA_ENABLE_CUDASIM=1 "
                           "for Numba's CUDA simulator (slow: for checks only)")
    return "device"
