"""Long current runs: does the current stay steady?

Figure: per run, the 1 s means of the depth-mean velocity and of the top probe at the nine
probes at x = 3L against time, and the mean profile there over successive 10 s windows from
5 s after the current's ramp. Table: per run and window, the profile NRMSE against U, the
depth-mean error, the bottom and top probes, the largest mean |w| / U and the mean level at
3L; and per run the drift (a straight line through the 1 s means after the ramp + 5 s) of
the depth mean and of the top probe, in % of U per 10 s. Every curve is SPH; U is the
target, not a measurement. The particle distribution near the openings is in the
snapshots rule's openings_<run>.csv.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

from sph.analysis.current import current_metrics, profile_ids  # noqa: E402

CMAPS = ["Blues", "Oranges", "Greens", "Purples", "Reds"]


def one_second_means(t, y):
    k = max(1, int(round(1.0 / (t[1] - t[0]))))
    n = len(t) // k
    return t[: n * k].reshape(n, k).mean(axis=1), y[: n * k].reshape(n, k, -1).mean(axis=1)


def analyse(run, ds, width=10.0):
    cfg = json.loads(ds.attrs["scene_config_json"])
    U, d = cfg["parts"]["current"]["U"], cfg["fluid"]["depth"]
    t0 = float(ds.attrs["current_t0"])
    ids = sorted(profile_ids(ds), key=lambda i: float(ds["probe_z"].sel(probe=i)))
    z = np.array([float(ds["probe_z"].sel(probe=i)) for i in ids])
    u = ds["u"].sel(probe=ids).values
    t = ds["time"].values
    start = t0 + 5.0
    edges = np.arange(start, t[-1] + 1e-6, width)
    rows = []
    for a, b in zip(edges[:-1], edges[1:]):
        m = current_metrics(ds, U, d, (a, b))
        sel = (t >= a) & (t <= b)
        um = u[sel].mean(axis=0)
        rows.append({"run": run, "window_s": f"{a:.2f}-{b:.2f}", "t_mid_s": 0.5 * (a + b),
                     "u_nrmse": m["u_mean_nrmse"],
                     "u_depth_mean_rel_error": m["u_depth_mean_rel_error"],
                     "u_bottom_m_s": um[0], "u_top_m_s": um[-1],
                     "w_mean_max_over_U": m["w_mean_max_over_U"],
                     "eta_3L_mean_m": m["eta_3L_mean_m"],
                     "particles_moving_min": m["particles_moving_min"],
                     "particles_moving_max": m["particles_moving_max"]})
    tm, um1 = one_second_means(t, u)
    after = tm >= start
    drift = {}
    for name, y in (("depth_mean", um1[after].mean(axis=1)), ("top", um1[after, -1])):
        drift[name] = np.polyfit(tm[after], y, 1)[0] * 10.0 / abs(U)
    for r in rows:
        r["depth_mean_drift_per_10s_over_U"] = drift["depth_mean"]
        r["top_drift_per_10s_over_U"] = drift["top"]
    return rows, (tm, um1, z, U, t0, edges, u, t)


def main(runs, probes, out_png, out_csv, out_md):
    sets = [(r, open_dataset(p)) for r, p in zip(runs, probes)]
    fig, axs = plt.subplots(1, 1 + len(sets), figsize=(5.5 + 4.2 * len(sets), 4.4),
                            squeeze=False)
    axs = axs[0]
    table = []
    for j, (run, ds) in enumerate(sets):
        rows, (tm, um1, z, U, t0, edges, u, t) = analyse(run, ds)
        table += rows
        lid = json.loads(ds.attrs["scene_config_json"])["parts"]["current"]["rigid_lid"]
        col = plt.get_cmap(CMAPS[j % len(CMAPS)])(0.75)
        lab = f"SPH {run}: dp = {ds.attrs['dp_m']:g} m, ramp {t0:.2f} s, lid {'on' if lid else 'off'}"
        axs[0].plot(tm, 100 * um1.mean(axis=1), "-", color=col, label=f"{lab}, depth mean")
        axs[0].plot(tm, 100 * um1[:, -1], "--", color=col, label=f"top probe (z = {z[-1]:.2f} m)")
        ax = axs[1 + j]
        cm = plt.get_cmap(CMAPS[j % len(CMAPS)])
        for i, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
            sel = (t >= a) & (t <= b)
            ax.plot(100 * u[sel].mean(axis=0), z, "o-", ms=3,
                    color=cm(0.35 + 0.6 * i / max(1, len(edges) - 2)),
                    label=f"SPH mean {a:.1f}-{b:.1f} s")
        ax.axvline(100 * U, color="k", ls="--", lw=0.8, label="target U (not a measurement)")
        ax.set_xlabel("u [cm/s]")
        ax.set_ylabel("z above bed [m]")
        ax.set_title(f"{run}:\nmean profile at x = 3L, 10 s windows", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    if len(sets) > 1:  # one velocity scale for every profile panel
        lo = min(a.get_xlim()[0] for a in axs[1:])
        hi = max(a.get_xlim()[1] for a in axs[1:])
        for a in axs[1:]:
            a.set_xlim(lo, hi)
    if sets:
        axs[0].axhline(100 * U, color="k", ls=":", lw=0.8, label="target U (not a measurement)")
    axs[0].set_xlabel("t [s]")
    axs[0].set_ylabel("u at x = 3L, 1 s means [cm/s]")
    axs[0].set_title("depth mean and top probe at x = 3L", fontsize=9)
    axs[0].legend(fontsize=6)
    axs[0].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)
    df = pd.DataFrame(table)
    df.to_csv(out_csv, index=False)
    with open(out_md, "w") as fh:
        fh.write("| run | window [s] | NRMSE | depth mean | bottom / top probe [cm/s] | max mean |w|/U "
                 "| mean η at 3L [mm] | drift per 10 s, depth mean / top (of U) |\n")
        fh.write("|---|---|---:|---:|---|---:|---:|---|\n")
        for r in table:
            fh.write(f"| {r['run']} | {r['window_s']} | {100 * r['u_nrmse']:.2f} % "
                     f"| {100 * r['u_depth_mean_rel_error']:+.2f} % "
                     f"| {100 * r['u_bottom_m_s']:.2f} / {100 * r['u_top_m_s']:.2f} "
                     f"| {100 * r['w_mean_max_over_U']:.2f} % | {1e3 * r['eta_3L_mean_m']:+.2f} "
                     f"| {100 * r['depth_mean_drift_per_10s_over_U']:+.2f} / "
                     f"{100 * r['top_drift_per_10s_over_U']:+.2f} % |\n")


if __name__ == "__main__" and "snakemake" not in globals():
    # python workflow/scripts/figure_current_steady.py OUT_PREFIX RUN_DIR [RUN_DIR ...]
    prefix, dirs = sys.argv[1], sys.argv[2:]
    main([d.rstrip("/").split("/")[-1] for d in dirs], [f"{d}/probes.nc" for d in dirs],
         f"{prefix}.png", f"{prefix}.csv", f"{prefix}.md")
elif "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
    main(snakemake.params.runs, snakemake.input.probes, snakemake.output.png,  # noqa: F821
         snakemake.output.csv, snakemake.output.md)  # noqa: F821
