import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.waves import incident_envelope  # noqa: E402

rows = []
fig, axs = plt.subplots(1, 2, figsize=(11, 4))
for f in snakemake.input.probes:  # noqa: F821
    ds = open_dataset(f)
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    H, T, d = pc["H"], pc["T"], cfg["fluid"]["depth"]
    t_end = float(ds["time"].values[-1])
    env = incident_envelope(ds, H, T, d, periods=4, step_periods=2,
                            t_from=min(2 * T + 4.119 / 0.93 + 2 * T, t_end - 4 * T))
    e = pd.DataFrame(env)
    x = ds["paddle_x"].values
    xm = ds["paddle_x_mean"].values
    run = Path(f).parent.name
    late = e[e["t_mid"] >= e["t_mid"].iloc[-1] - 10 * T] if len(e) else e
    rows.append({
        "run": run, "mode": pc["absorption"], "slow_filter": pc.get("slow_filter", "first_order"),
        "dp_m": ds.attrs["dp_m"], "t_end_s": t_end,
        "H_inc_last_over_target": e["H_incident"].iloc[-1] / H,
        "H_inc_min_over_target": e["H_incident"].min() / H,
        "H_inc_max_over_target": e["H_incident"].max() / H,
        "H_inc_late_spread": (late["H_incident"].max() - late["H_incident"].min()) / H,
        "Kr_array_last": e["Kr"].iloc[-1],
        "paddle_x_mean_end_m": float(xm[-1]),
        "paddle_x_mean_max_abs_m": float(np.max(np.abs(xm))),
        "paddle_x_max_abs_m": float(np.max(np.abs(x))),
    })
    axs[0].plot(e["t_mid"], e["H_incident"] / H, "o-", ms=3, label=run)
    axs[1].plot(ds["time"].values, x * 1000, lw=0.8, label=run)
axs[0].axhline(1.0, color="k", lw=0.8)
axs[0].set_xlabel("window centre t [s]")
axs[0].set_ylabel("incident H at 3L / target (three-gauge split)")
axs[0].set_title("Closed tank, no sponge: paddle absorption (SPH)")
axs[1].set_xlabel("t [s]")
axs[1].set_ylabel("paddle position X_w [mm]")
for ax in axs:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=130)  # noqa: F821
df = pd.DataFrame(rows)
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
Path(snakemake.output.md).write_text(df.to_markdown(index=False, floatfmt=".4g"))  # noqa: F821
