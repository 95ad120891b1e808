"""Issue 4, criterion 3: is a long current-alone run steady? Two panels per run set.

    python docs/validation/session14_2026-12-16/figure_steady.py OUT.png RUN [RUN ...]

Left: the 1 s means of the depth-mean velocity (solid) and of the top probe (dashed) at the
nine probes at x = 3L against time, with the target U. Right: the mean profile there over
successive 10 s windows from 5 s after the ramp, one colour shade per window. Every curve
is SPH; the dashed vertical line is the target U, not a measurement.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

sys.path.insert(0, ".")
from sph.analysis.current import profile_ids  # noqa: E402

out, runs = sys.argv[1], sys.argv[2:]
fig, axs = plt.subplots(1, 1 + len(runs), figsize=(5.5 + 4.2 * len(runs), 4.4))
cmaps = ["Blues", "Oranges", "Greens", "Purples"]
for j, run in enumerate(runs):
    ds = xr.open_dataset(f"{run}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    c = cfg["parts"]["current"]
    U = c["U"]
    t0 = float(ds.attrs["current_t0"])
    ids = sorted(profile_ids(ds), key=lambda i: float(ds["probe_z"].sel(probe=i)))
    z = np.array([float(ds["probe_z"].sel(probe=i)) for i in ids])
    u = ds["u"].sel(probe=ids).values
    t = ds["time"].values
    k = max(1, int(round(1.0 / (t[1] - t[0]))))
    n = len(t) // k
    tm = t[: n * k].reshape(n, k).mean(axis=1)
    dm = u.mean(axis=1)[: n * k].reshape(n, k).mean(axis=1)
    top = u[: n * k, -1].reshape(n, k).mean(axis=1)
    name = run.rstrip("/").split("/")[-1]
    lab = (f"{name}: dp = {ds.attrs['dp_m']:g} m, ramp t0 = {t0:.2f} s, "
           f"lid {'on' if c['rigid_lid'] else 'off'}")
    col = plt.get_cmap(cmaps[j % 4])(0.75)
    axs[0].plot(tm, 100 * dm, "-", color=col, label=f"SPH depth mean, {lab}")
    axs[0].plot(tm, 100 * top, "--", color=col, label=f"SPH top probe (z = {z[-1]:.2f} m)")
    ax = axs[1 + j]
    a = t0 + 5.0
    edges = np.arange(a, t[-1] + 1e-6, 10.0)
    cm = plt.get_cmap(cmaps[j % 4])
    for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        sel = (t >= lo) & (t <= hi)
        ax.plot(100 * u[sel].mean(axis=0), z, "o-", ms=3,
                color=cm(0.35 + 0.6 * i / max(1, len(edges) - 2)),
                label=f"SPH mean {lo:.1f}-{hi:.1f} s")
    ax.axvline(100 * U, color="k", ls="--", lw=0.8, label="target U (not a measurement)")
    ax.set_xlabel("u [cm/s]")
    ax.set_ylabel("z above bed [m]")
    ax.set_title(f"{name}: profile at x = 3L, 10 s windows", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
axs[0].axhline(100 * U, color="k", ls=":", lw=0.8, label="target U (not a measurement)")
axs[0].set_xlabel("t [s]")
axs[0].set_ylabel("u at x = 3L, 1 s means [cm/s]")
axs[0].set_title("depth mean and top probe at x = 3L", fontsize=9)
axs[0].legend(fontsize=6)
axs[0].grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=120)
print(out)
