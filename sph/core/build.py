"""Compile the one source (``sph/core/physics.py``) for a target and a precision.

:func:`family` takes plain functions and, for each, a compiler (Numba's ``njit`` for the
CPU, ``cuda.jit`` for the GPU), and makes new function objects from the same code with one
shared globals table, in which every name of the family stands for its compiled version.
So a body that calls ``kernel_f`` calls the CPU's compiled ``kernel_f`` in the CPU family
and the device function in the CUDA family, and ``F`` (the pair arithmetic's float type)
is the family's. The functions are not copied as text: they are the same code objects.

Each family has a tag (``cpu_float64``, ``cpu_mixed``, ``cuda_float64``, ...) that goes into
the compiled functions' qualified names, so that Numba's on-disk cache, keyed by the name
and the argument types, keeps the float64 and the mixed versions apart (their argument
types are the same).
"""
from __future__ import annotations

import sys
import types

import numpy as np

PRECISIONS = {"float64": np.float64, "mixed": np.float32}


def family(funcs, tag: str, precision: str = "float64", extra=None) -> types.SimpleNamespace:
    """``funcs``: (function, compiler) pairs, callees before or after their callers (names
    are looked up when the compiler first compiles a caller, after the table is full).
    Returns a namespace of the compiled functions by name."""
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {sorted(PRECISIONS)}, got {precision!r}")
    # the table is a module's namespace, registered in sys.modules, since Numba looks
    # the defining module up by name (when it inlines, and for its cache)
    mod = types.ModuleType(f"sph.core.built_{tag}", f"the {tag} family of sph.core.physics")
    sys.modules[mod.__name__] = mod
    g = mod.__dict__
    for fn, _ in funcs:   # the modules' own globals (math, prange, constants), then ours
        for name, val in fn.__globals__.items():
            if not name.startswith("__") or name == "__builtins__":
                g.setdefault(name, val)
    g["F"] = PRECISIONS[precision]
    out = {}
    for fn, compiler in funcs:
        new = types.FunctionType(fn.__code__, g, fn.__name__, fn.__defaults__, fn.__closure__)
        new.__qualname__ = f"{fn.__name__}__{tag}"
        new.__module__ = g["__name__"]
        new.__doc__ = fn.__doc__
        out[fn.__name__] = compiler(new)
    g.update(out)
    if extra:
        g.update(extra)
    return types.SimpleNamespace(**out)


def physics_functions():
    """Every function of ``sph/core/physics.py``, in the order written."""
    from . import physics
    return [v for v in vars(physics).values()
            if isinstance(v, types.FunctionType) and v.__module__ == physics.__name__]
