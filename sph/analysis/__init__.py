"""Analysis of probe output: dam-break front, still-water checks, waves.

Read a run's ``probes.nc`` and ``particles.nc`` with :func:`open_dataset`: time comes back as
simulated seconds from the start of the run (floats). The files carry CF time units with a
placeholder date (``seconds since 1970-01-01``), which plain ``xarray.open_dataset`` would
turn into dates.
"""
from __future__ import annotations


def open_dataset(path, **kw):
    """``xarray.open_dataset(path, decode_times=False, **kw)``: time in simulated seconds."""
    import xarray as xr
    kw.setdefault("decode_times", False)
    return xr.open_dataset(path, **kw)
