"""netCDF output, written to a temporary name and renamed into place.

``probes.nc``     CF discrete sampling geometry ``timeSeries`` (CF 1.11), one collection of
                  stations, the gauges then the points: ``eta, u, w, p (station, time)``
                  with coordinates ``station_x, station_z``, ``station_kind`` telling
                  gauges from points, string ids with ``cf_role = timeseries_id``; run
                  diagnostics on ``time``. ``sph.analysis.open_dataset`` reads it back as
                  ``eta(time, gauge)`` and ``u, w, p (time, probe)``.
``particles.nc``  CF ``trajectory``: ``x, z, u, w, rho, p, kind (particle, time)``; ``kind``
                  carries ``flag_values`` / ``flag_meanings``.
``summary.json``  particle counts by kind at start and end, steps, time, wall seconds,
                  particle-steps per second, force evaluations per step, threads.

A file appears under its final name only once it is complete; a run that dies leaves at
most ``*.tmp`` files (and ``checkpoint.pkl``), and the outputs of an earlier run stay until
the new ones replace them. ``summary.json`` is written last: a run is complete when it exists
and its ``run_id`` equals the ``run_id`` attribute of the netCDF files beside it.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import numba
import numpy as np
import xarray as xr

from . import __version__
from ._numba import code_digest
from .core import kinds
from .probes import DIAG_VARS

_SRC = Path(__file__).resolve().parent


# what reads or presents a run but does not compute one: the analysis, the benchmark, the
# command line (it only builds the scene config, which every output records), and the tools
# that turn outputs into other formats or print the key schema
NOT_ENGINE = ("bench.py", "cli.py", "__main__.py", "export.py", "schema.py")


def _not_engine(rel: str) -> bool:
    return rel.startswith("analysis/") or rel in NOT_ENGINE


def _not_cpu_engine(rel: str) -> bool:
    return _not_engine(rel) or rel.startswith("gpu/")


def source_hash(root=None, backend: str = "cpu") -> str:
    """The engine hash: the code (not the comments) of the .py files that decide a
    simulation's result, so the workflow reruns the simulations when it changes. That is
    everything in ``sph/`` except the analysis (``sph/analysis/``, rerun through its own
    rules) and the modules of ``NOT_ENGINE``; for the CPU backend also except the cuda
    backend's own modules (``sph/gpu/``: its kernels' launches, which a CPU run never
    executes; the physics both run is ``sph/core/physics.py``, in both hashes)."""
    return code_digest(_not_cpu_engine if backend == "cpu" else _not_engine, root)


# taken when the package is imported, at the start of a run: the code that runs is the code
# loaded then, whatever is edited in sph/ before the run ends (a 72-min run's summary.json
# once carried the hash of sources edited while it ran)
RUN_SOURCE_HASH = source_hash()
RUN_SOURCE_HASH_CUDA = source_hash(backend="cuda")


def run_hash(sim) -> str:
    """The engine hash of the backend ``sim`` runs on."""
    return RUN_SOURCE_HASH_CUDA if getattr(sim, "backend", "cpu") == "cuda" else RUN_SOURCE_HASH


# CF asks a time coordinate for units "<unit> since <date>": time zero is the start of the
# run, and the date is only the placeholder CF needs. sph.analysis.open_dataset reads the
# files with time as simulated seconds (floats), as every reader in this package does.
TIME_UNITS = "seconds since 1970-01-01 00:00:00"
TIME_ATTRS = {"units": TIME_UNITS, "calendar": "standard", "units_metadata": "leap_seconds: none",
              "standard_name": "time",
              "axis": "T", "long_name": "simulated time from the start of the run",
              "comment": "time zero is the start of the run; the date is a placeholder "
                         "that CF's time units require"}


def _atomic_netcdf(ds: xr.Dataset, path: Path):
    tmp = path.with_name(path.name + ".tmp")
    for name in ds.coords:   # CF: no _FillValue on coordinates (xarray adds NaN to floats)
        ds[name].encoding["_FillValue"] = None
    ds.to_netcdf(tmp, engine="netcdf4")
    os.replace(tmp, path)


def atomic_json(obj, path: Path):
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w") as fh:
        json.dump(obj, fh, indent=2, default=float)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def provenance(sim, threads) -> dict:
    return {
        "history": f"written by python -m sph run (sph {__version__}, engine "
                   f"{run_hash(sim)}), scene {sim.cfg['name']}",
        "scene": sim.cfg["name"],
        "scene_config_json": json.dumps(sim.cfg, sort_keys=True),
        "run_id": sim.run_id,
        "sph_version": __version__,
        "sph_source_hash": run_hash(sim),
        "backend": getattr(sim, "backend", "cpu"),
        "precision": getattr(sim, "precision", "float64"),
        "numba_version": numba.__version__,
        "numba_threads": int(threads),
        "wall_seconds": float(sim.wall_seconds),
        "steps": int(sim.step),
        "simulated_time_s": float(sim.t),
        "particles": int(sim.n),
        "particle_steps_per_s": float(sim.n * sim.step / max(sim.wall_seconds, 1e-12)),
        "force_evaluations_per_step": 1,
        "integrator": sim.integrator,
    }


STATION_KINDS = {0: "surface_gauge", 1: "velocity_pressure_probe"}


def probes_dataset(rec, sim, threads) -> xr.Dataset:
    """The gauges and the points as one CF ``timeSeries`` collection of stations, instance
    dimension first (CF 1.11, section 9.3.1, orthogonal multidimensional array): the
    gauges' rows hold eta and no u, w, p; the points' rows the other way round.
    :func:`sph.analysis.open_dataset` hands them back as ``eta(time, gauge)`` and ``u, w,
    p (time, probe)``."""
    s = rec.trimmed()
    k = sim.k
    ng, npt = len(rec.gauge_ids), len(rec.point_ids)
    nt = s["time"].shape[0]
    ids = np.array(list(rec.gauge_ids) + list(rec.point_ids), dtype=object)
    ds = xr.Dataset(coords={"time": ("time", s["time"], dict(TIME_ATTRS))})
    # the ids as a variable of the station dimension, not its coordinate variable: CF asks a
    # coordinate variable to be numeric and monotonic
    ds["station_id"] = ("station", ids, {"long_name": "station id (gauge or probe)",
                                         "cf_role": "timeseries_id"})
    ds.coords["station_x"] = ("station", np.concatenate([rec.gx, rec.px]),
                              {"units": "m", "long_name": "station position x along the tank"})
    ds.coords["station_z"] = ("station", np.concatenate([np.full(ng, k.depth), rec.pz]),
                              {"units": "m", "positive": "up",
                               "long_name": "station height above the bed (a surface gauge: "
                                            "the still water level)"})
    ds["station_kind"] = ("station", np.array([0] * ng + [1] * npt, dtype=np.int8), {
        "long_name": "what the station measures",
        "flag_values": np.array(sorted(STATION_KINDS), dtype=np.int8),
        "flag_meanings": " ".join(STATION_KINDS[v] for v in sorted(STATION_KINDS))})

    def rows(gauge_part, point_part):
        out = np.full((ng + npt, nt), np.nan)
        if gauge_part is not None:
            out[:ng] = gauge_part.T
        if point_part is not None:
            out[ng:] = point_part.T
        return out

    dims = ("station", "time")
    coords = "station_x station_z"
    ds["eta"] = (dims, rows(s["eta"], None),
                 {"units": "m", "long_name": "free-surface elevation above still water level",
                  "standard_name": "sea_surface_height_above_mean_sea_level",
                  "coordinates": coords})
    for name, units, ln in (("u", "m s-1", "horizontal velocity (Shepard interp.)"),
                            ("w", "m s-1", "vertical velocity (Shepard interp.)"),
                            ("p", "Pa", "pressure (Shepard interp.)")):
        ds[name] = (dims, rows(None, s[name]), {"units": units, "long_name": ln,
                                                "coordinates": coords})
    for name, (ln, units) in DIAG_VARS.items():
        ds[name] = ("time", s[name], {"units": units, "long_name": ln})
    for p in sim.parts:
        for name, (ln, units) in getattr(p, "series_meta", {}).items():
            if name in s:
                ds[name] = ("time", s[name], {"units": units, "long_name": ln})
    ds.attrs.update({
        "Conventions": "CF-1.11",
        "featureType": "timeSeries",
        "title": f"SPH probes: {sim.cfg['name']}",
        "still_water_depth_m": k.depth,
        "dp_m": k.dp, "h_m": k.h, "c0_m_s": k.c0,
        "probe_every_s": rec.every,
        **{key: v for p in sim.parts for key, v in p.attrs().items()},
        **provenance(sim, threads),
    })
    return ds


def particles_dataset(rec, sim, threads) -> xr.Dataset:
    snaps = rec.snaps
    t = np.array([s["time"] for s in snaps])
    ds = xr.Dataset(coords={"time": ("time", t, dict(TIME_ATTRS))})
    ds["particle"] = ("particle", np.arange(sim.n, dtype=np.int64),
                      {"long_name": "particle id", "cf_role": "trajectory_id"})
    meta = {"x": ("m", "position x"), "z": ("m", "height above the bed"),
            "u": ("m s-1", "horizontal velocity"), "w": ("m s-1", "vertical velocity"),
            "rho": ("kg m-3", "density"), "p": ("Pa", "pressure")}
    for name, (units, ln) in meta.items():
        arr = np.stack([s[name] for s in snaps], axis=1)
        attrs = {"units": units, "long_name": ln}
        if name == "z":
            attrs["positive"] = "up"
        ds[name] = (("particle", "time"), arr, attrs)
    kind = np.stack([s["kind"] for s in snaps], axis=1)
    ds["kind"] = (("particle", "time"), kind, {
        "long_name": "particle kind",
        "flag_values": np.array(sorted(kinds.NAMES), dtype=np.int8),
        "flag_meanings": " ".join(kinds.NAMES[v] for v in sorted(kinds.NAMES))})
    ds.attrs.update({"Conventions": "CF-1.11", "featureType": "trajectory",
                     "title": f"SPH particle snapshots: {sim.cfg['name']}",
                     **provenance(sim, threads)})
    return ds


def summary(sim, threads) -> dict:
    return {
        "scene": sim.cfg["name"],
        "run_id": sim.run_id,
        "particles_start": sim.n_start,
        "particles_end": sim.count_kinds(),
        "particles": sim.n,
        "steps": sim.step,
        "simulated_time_s": sim.t,
        "wall_seconds": sim.wall_seconds,
        "particle_steps_per_s": sim.n * sim.step / max(sim.wall_seconds, 1e-12),
        "force_evaluations_per_step": 1,
        "wall_reflections": int(sim.n_reflected),
        "threads": int(threads),
        "wall_seconds_by_stage": {k: round(v, 4) for k, v in sim.timing.items()},
        "dp_m": sim.k.dp,
        "h_m": sim.k.h,
        "c0_m_s": sim.k.c0,
        "sph_version": __version__,
        "sph_source_hash": run_hash(sim),
        "backend": getattr(sim, "backend", "cpu"),
        "precision": getattr(sim, "precision", "float64"),
    }


def write_all(out: Path, rec, sim, threads):
    out.mkdir(parents=True, exist_ok=True)
    _atomic_netcdf(probes_dataset(rec, sim, threads), out / "probes.nc")
    if rec.snaps:
        _atomic_netcdf(particles_dataset(rec, sim, threads), out / "particles.nc")
    atomic_json(summary(sim, threads), out / "summary.json")
