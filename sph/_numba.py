"""How every jitted function in :mod:`sph` is compiled.

One place decides the Numba options, after fbpic's ``numba_utils``: all kernels import
``njit`` / ``njit_parallel`` / ``prange`` from here.

Environment switches
--------------------
``SPH_NUMBA_CACHE=0``     do not write or read Numba's on-disk cache (default: cache on).
``SPH_NUMBA_PARALLEL=0``  compile the particle loops serially (debugging, profiling).
``SPH_NUMBA_FASTMATH=1``  allow fast-math reassociation (off by default: results must be
                          reproducible across runs for the resume test).

Thread count: :func:`set_threads` (the CLI's ``--threads``, the workflow's ``threads:``).
"""
from __future__ import annotations

import os

import numba

CACHE = os.environ.get("SPH_NUMBA_CACHE", "1") != "0"
PARALLEL = os.environ.get("SPH_NUMBA_PARALLEL", "1") != "0"
FASTMATH = os.environ.get("SPH_NUMBA_FASTMATH", "0") == "1"

prange = numba.prange if PARALLEL else range


def njit(*args, **kw):
    """Serial jitted function (``cache=True``, no Python objects)."""
    kw.setdefault("cache", CACHE)
    kw.setdefault("fastmath", FASTMATH)
    kw.setdefault("error_model", "numpy")
    return numba.njit(*args, **kw)


def njit_parallel(*args, **kw):
    """Jitted function whose ``prange`` loops run on Numba's thread pool."""
    kw.setdefault("cache", CACHE)
    kw.setdefault("fastmath", FASTMATH)
    kw.setdefault("error_model", "numpy")
    kw.setdefault("parallel", PARALLEL)
    return numba.njit(*args, **kw)


def set_threads(n: int | None) -> int:
    """Set Numba's thread count (``None``: leave it) and return the count in use."""
    if n is not None:
        n = int(n)
        if n < 1:
            raise ValueError(f"threads must be >= 1, got {n}")
        n = min(n, numba.config.NUMBA_NUM_THREADS)
        numba.set_num_threads(n)
    return numba.get_num_threads()
