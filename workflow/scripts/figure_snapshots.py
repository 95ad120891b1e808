"""Snapshots of the tank coloured by horizontal velocity (SPH particles), and for current
runs the particle counts in boxes over the openings in every snapshot (the particle
distribution near the openings: a void or a pile-up shows as a drift of the count)."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402


def main(particles, probes, out_png, out_csv, run):
    ds = open_dataset(particles)
    pr = open_dataset(probes)
    cfg = json.loads(pr.attrs["scene_config_json"])
    dp = cfg["resolution"]["dp"]
    t = ds["time"].values
    picks = sorted(set([0, len(t) // 2, len(t) - 1]))
    fig, axs = plt.subplots(len(picks), 1, figsize=(13, 2.3 * len(picks)), squeeze=False)
    for ax, i in zip(axs[:, 0], picks):
        s = ds.isel(time=i)
        k = s["kind"].values
        moving = np.isin(k, (0, 3, 4))  # fluid and buffers; walls and paddle grey
        sc = ax.scatter(s["x"].values[moving], s["z"].values[moving], c=s["u"].values[moving],
                        s=0.3 if dp < 0.015 else 1.0, cmap="RdBu_r", vmin=-0.25, vmax=0.25,
                        rasterized=True)
        ax.scatter(s["x"].values[~moving], s["z"].values[~moving], s=0.2, c="0.6",
                   rasterized=True)
        ax.set_aspect("equal")
        ax.set_title(f"{run}: SPH particles at t = {t[i]:.1f} s (walls and paddle grey)", fontsize=8)
        ax.set_ylabel("z [m]")
        fig.colorbar(sc, ax=ax, label="u [m/s]", fraction=0.02)
    axs[-1, 0].set_xlabel("x [m]")
    fig.tight_layout()
    fig.savefig(out_png, dpi=140)
    rows = []
    if "current_x_inlet" in pr.attrs:
        W = pr.attrs["current_n_col"] * dp
        boxes = {"inlet": pr.attrs["current_x_inlet"], "outlet": pr.attrs["current_x_outlet"]}
        for i, ti in enumerate(t):
            s = ds.isel(time=i)
            x, z, k = s["x"].values, s["z"].values, s["kind"].values
            row = {"run": run, "time_s": float(ti)}
            for name, x0 in boxes.items():
                box = (x > x0 - 0.1) & (x < x0 + W + 0.1) & (z > 0) & (z < 0.1) & (k == 0)
                row[f"fluid_over_{name}"] = int(box.sum())
            rows.append(row)
    df = pd.DataFrame(rows)
    for name in ("inlet", "outlet"):
        col = f"fluid_over_{name}"
        if col in df:
            # relative to the lattice at t = 0 (the box holds (W + 0.2 m) x 0.1 m of water)
            df[f"{col}_over_t0"] = df[col] / df[col].iloc[0]
    df.to_csv(out_csv, index=False)


if "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
    main(snakemake.params.particles, snakemake.input.probes, snakemake.output.png,  # noqa: F821
         snakemake.output.csv, snakemake.wildcards.scene)  # noqa: F821
