"""How every jitted function in :mod:`sph` is compiled.

One place decides the Numba options, after fbpic's ``numba_utils``: all kernels import
``njit`` / ``njit_parallel`` / ``prange`` from here.

Environment switches
--------------------
``SPH_NUMBA_CACHE=0``     do not write or read Numba's on-disk cache (default: cache on).
``SPH_NUMBA_CACHE_DIR``   where the cache lives (default ``$XDG_CACHE_HOME/sph-numba`` or
                          ``~/.cache/sph-numba``); a subfolder per hash of the package's
                          source, because Numba checks only the file of the function it
                          caches: a kernel that inlines ``cell_window`` from another file
                          would otherwise keep a stale copy of it after that file changed
                          (seen here: a 3 x 3 window on cells of side h, half the neighbours).
``SPH_NUMBA_PARALLEL=0``  compile the particle loops serially (debugging, profiling).
``SPH_NUMBA_FASTMATH=1``  allow fast-math reassociation (off by default: results must be
                          reproducible across runs for the resume test).

Thread count: :func:`set_threads` (the CLI's ``--threads``, the workflow's ``threads:``).
"""
from __future__ import annotations

import ast
import hashlib
import os
from pathlib import Path


def _files(root, skip):
    for p in sorted(root.rglob("*.py")):
        rel = p.relative_to(root).as_posix()
        if not skip(rel):
            yield rel, p


def _digest(content, skip, root) -> str:
    h = hashlib.sha256()
    root = Path(root) if root else Path(__file__).resolve().parent
    for rel, p in _files(root, skip):
        h.update(rel.encode())
        h.update(content(p))
    return h.hexdigest()[:16]


def source_digest(skip=lambda rel: False, root=None) -> str:
    """SHA-256 (16 hex digits) over the package's .py files, byte for byte (their paths
    relative to ``sph/`` and contents), leaving out those for which ``skip(rel)`` is true.
    Names Numba's cache folder, which must change with any edit."""
    return _digest(lambda p: p.read_bytes(), skip, root)


def _code_of(src: str) -> str:
    """The parsed code of a module with its comments, docstrings and layout left out."""
    tree = ast.parse(src)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if (isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
                and body and isinstance(body[0], ast.Expr)
                and isinstance(body[0].value, ast.Constant)
                and isinstance(body[0].value.value, str)):
            node.body = body[1:] or [ast.Pass()]
        # the help text of a scene key (``doc=`` in sph/config.py and the parts' schemas)
        if isinstance(node, ast.keyword) and node.arg == "doc":
            node.value = ast.Constant("")
    return ast.dump(tree, include_attributes=False)


def code_digest(skip=lambda rel: False, root=None) -> str:
    """SHA-256 (16 hex digits) over the code of the package's .py files: their paths and
    parsed syntax trees, without comments, docstrings, the scene keys' help texts (``doc=``)
    or line numbers. Editing the prose of
    ``sph/`` leaves it unchanged; changing any statement, name or constant changes it. This
    is the engine hash that names a run (:func:`sph.output.source_hash`)."""
    return _digest(lambda p: _code_of(p.read_text()).encode(), skip, root)


_base = os.environ.get("SPH_NUMBA_CACHE_DIR") or os.path.join(
    os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"),
    "sph-numba")
CACHE_DIR = os.path.join(_base, source_digest())
os.environ["NUMBA_CACHE_DIR"] = CACHE_DIR

import numba  # noqa: E402  (after NUMBA_CACHE_DIR is set)

numba.config.CACHE_DIR = CACHE_DIR  # in case numba was imported before this module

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
