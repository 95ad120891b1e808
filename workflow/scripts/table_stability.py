"""Stability table of the hard cases: every run went to its end (the table is built
from finished runs only; a run that blew up writes nothing and fails its rule)."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
rows = []
fig, axs = plt.subplots(3, 1, figsize=(10, 9), sharex=False)
for run, p, sj in zip(snakemake.params.runs, snakemake.input.probes,  # noqa: F821
                      snakemake.input.summaries):  # noqa: F821
    ds = open_dataset(p)
    s = json.load(open(sj))
    cfg = json.loads(ds.attrs["scene_config_json"])
    rho0 = cfg["physics"]["rho0"]
    t = ds["time"].values
    E = (ds["kinetic_energy"] + ds["potential_energy"]).values
    n0, n1 = sum(s["particles_start"].values()), sum(s["particles_end"].values())
    moving0 = sum(v for k, v in s["particles_start"].items()
                  if k in ("fluid", "inlet_buffer", "outlet_buffer"))
    moving1 = sum(v for k, v in s["particles_end"].items()
                  if k in ("fluid", "inlet_buffer", "outlet_buffer"))
    off = ds["fluid_rho_off_3pct"].values
    rows.append({
        "run": run, "scene": cfg["name"], "dp_m": s["dp_m"], "cfl": cfg["physics"]["cfl"],
        "t_end_s": round(s["simulated_time_s"], 4), "steps": s["steps"],
        "finite": bool(np.all(np.isfinite(ds["fluid_speed_max"].values))),
        "particles_start": n0, "particles_end": n1,
        "fluid_and_buffers_start": moving0, "fluid_and_buffers_end": moving1,
        "n_outside_max": int(np.nanmax(ds["n_outside"].values)),
        "wall_reflections": s.get("wall_reflections"),
        "fluid_speed_max_m_s": float(np.nanmax(ds["fluid_speed_max"].values)),
        "rho_min_over_rho0": float(np.nanmin(ds["fluid_rho_min"].values) / rho0),
        "rho_max_over_rho0": float(np.nanmax(ds["fluid_rho_max"].values) / rho0),
        "share_off_3pct_max": float(np.nanmax(off)),
        "share_off_3pct_median": float(np.nanmedian(off)),
        "mean_rho_drift": float(ds["fluid_rho_mean"].values[-1] / ds["fluid_rho_mean"].values[0] - 1),
        "energy_change_over_E0": float((E[-1] - E[0]) / E[0]),
        "wall_s": s["wall_seconds"],
    })
    axs[0].plot(t, ds["fluid_rho_min"] / rho0, lw=0.8, label=f"{run} min")
    axs[0].plot(t, ds["fluid_rho_max"] / rho0, lw=0.8, ls="--", label=f"{run} max")
    axs[1].plot(t, 100 * off, lw=0.8, label=run)
    axs[2].plot(t, (E - E[0]) / E[0], lw=0.8, label=run)
axs[0].axhspan(0.97, 1.03, color="g", alpha=0.1, label="±3 % of ρ0")
axs[0].set_ylabel("fluid ρ / ρ0 (SPH)")
axs[1].set_ylabel("% of fluid off ρ0 by > 3 %")
axs[2].set_ylabel("(E − E0) / E0 (kinetic + potential)")
axs[2].set_xlabel("t [s]")
for ax in axs:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=5, ncol=3)
axs[0].set_title("Hard cases: density range, share of fluid off by > 3 %, mechanical energy")
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=120)  # noqa: F821
df = pd.DataFrame(rows)
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
with open(snakemake.output.md, "w") as fh:  # noqa: F821
    fh.write("Hard cases: every run reached its end (SPH results of this code)\n\n")
    fh.write(df.to_markdown(index=False, floatfmt=".4g"))
