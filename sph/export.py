"""Particle snapshots for the tools users look with: ParaView files and animations.

``python -m sph export RUN --vtk DIR`` writes one VTK unstructured-grid file per snapshot of
``RUN/particles.nc`` (points at (x, 0, z) with the point data ``u``, ``w``, ``velocity``,
``rho``, ``p`` and ``kind``, one vertex cell a particle) through meshio, and a ``.pvd``
collection that gives ParaView each file's simulated time. Open ``DIR/particles.pvd`` in
ParaView and colour by any field; filter ``kind`` = 0 for the fluid.

``python -m sph animate RUN --out FILE.gif`` draws the particles coloured by a field
(``--field u|w|rho|p|kind``), one frame a snapshot, as a GIF through Pillow, or as MP4 where
``ffmpeg`` is on the path and FILE ends in ``.mp4``.
"""
from __future__ import annotations

import os
import shutil
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
import xarray as xr

from .analysis import open_dataset

FIELDS = ("u", "w", "rho", "p", "kind")


def _snapshots(run: Path) -> xr.Dataset:
    p = Path(run) / "particles.nc"
    if not p.is_file():
        raise FileNotFoundError(f"{p} does not exist: run the scene with --snapshot-every S")
    return open_dataset(p)


def export_vtk(run, out_dir) -> Path:
    """Write ``particles_NNNN.vtu`` per snapshot and ``particles.pvd``; return the .pvd path.
    Files are written under temporary names and renamed, the collection last."""
    import meshio

    ds = _snapshots(run)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    n = ds.sizes["particle"]
    cells = [("vertex", np.arange(n, dtype=np.int64).reshape(-1, 1))]
    entries = []
    for i, t in enumerate(ds["time"].values):
        snap = ds.isel(time=i)
        x, z = snap["x"].values, snap["z"].values
        pts = np.column_stack([x, np.zeros(n), z])
        u, w = snap["u"].values, snap["w"].values
        data = {"u": u, "w": w, "velocity": np.column_stack([u, np.zeros(n), w]),
                "rho": snap["rho"].values, "p": snap["p"].values,
                "kind": snap["kind"].values.astype(np.int32)}
        name = f"particles_{i:04d}.vtu"
        tmp = out / (name + ".tmp.vtu")
        meshio.write_points_cells(str(tmp), pts, cells, point_data=data, binary=True)
        os.replace(tmp, out / name)
        entries.append((float(t), name))
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             "  <Collection>"]
    lines += [f'    <DataSet timestep="{t:.9g}" group="" part="0" file={quoteattr(f)}/>'
              for t, f in entries]
    lines += ["  </Collection>", "</VTKFile>", ""]
    pvd = out / "particles.pvd"
    tmp = out / "particles.pvd.tmp"
    tmp.write_text("\n".join(lines))
    os.replace(tmp, pvd)
    return pvd


def read_pvd(pvd) -> list[tuple[float, Path]]:
    """The (time, file) entries of a .pvd collection, files resolved beside it."""
    import xml.etree.ElementTree as ET

    pvd = Path(pvd)
    root = ET.parse(pvd).getroot()
    return [(float(e.get("timestep")), pvd.parent / e.get("file"))
            for e in root.iter("DataSet")]


def animate(run, out, field="u", fps=8, dpi=100) -> Path:
    """An animation of the particles coloured by ``field``: GIF (Pillow), or MP4 (ffmpeg)."""
    if field not in FIELDS:
        raise ValueError(f"--field must be one of {', '.join(FIELDS)}, got {field!r}")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter

    ds = _snapshots(run)
    out = Path(out)
    mp4 = out.suffix.lower() == ".mp4"
    if mp4 and shutil.which("ffmpeg") is None:
        raise RuntimeError("an .mp4 needs ffmpeg on the path; write a .gif instead")
    vals = ds[field].values.astype(float)
    lo, hi = np.nanpercentile(vals, [1, 99]) if field != "kind" else (0, vals.max())
    if field in ("u", "w"):
        lim = max(abs(lo), abs(hi)) or 1.0
        lo, hi = -lim, lim
    x, z = ds["x"].values, ds["z"].values
    fig, ax = plt.subplots(figsize=(10, 3))
    sc = ax.scatter(x[:, 0], z[:, 0], c=vals[:, 0], s=1.5, cmap="coolwarm" if field in ("u", "w")
                    else "viridis", vmin=lo, vmax=hi, linewidths=0)
    units = ds[field].attrs.get("units", "")
    fig.colorbar(sc, ax=ax, label=f"{field} [{units}]" if units else field)
    ax.set_aspect("equal")
    ax.set_xlim(np.nanmin(x), np.nanmax(x))
    ax.set_ylim(np.nanmin(z), np.nanmax(z))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    title = ax.set_title("")
    name = ds.attrs.get("title", "SPH particles")

    def frame(i):
        sc.set_offsets(np.column_stack([x[:, i], z[:, i]]))
        sc.set_array(vals[:, i])
        title.set_text(f"{name}, t = {float(ds['time'].values[i]):.2f} s")
        return sc, title

    anim = FuncAnimation(fig, frame, frames=ds.sizes["time"], blit=False)
    tmp = out.with_name(out.stem + ".tmp" + out.suffix)
    anim.save(tmp, writer=FFMpegWriter(fps=fps) if mp4 else PillowWriter(fps=fps), dpi=dpi)
    plt.close(fig)
    os.replace(tmp, out)
    return out
