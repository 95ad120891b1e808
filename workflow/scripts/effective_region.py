"""Wave height along the tank and the effective region of each wave run: the stretch of
contiguous gauges around x = 3L where the SPH height is within the configured tolerance of
the target (config: effective_region.H_tol)."""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.waves import gauge_harmonics, scene_current, target_height  # noqa: E402

tol = float(snakemake.params.tol)  # noqa: F821
rows = []
fig, ax = plt.subplots(figsize=(10, 5))
for run, p in zip(snakemake.params.runs, snakemake.input.probes):  # noqa: F821
    ds = open_dataset(p)
    cfg = json.loads(ds.attrs["scene_config_json"])
    U = scene_current(cfg)
    H = target_height(cfg)
    T, d = cfg["parts"]["piston"]["T"], cfg["fluid"]["depth"]
    g = [r for r in gauge_harmonics(ds, T, d, U) if np.isfinite(r["H1"])]
    x = np.array([r["x"] for r in g])
    ratio = np.array([r["H1"] for r in g]) / H
    ok = np.abs(ratio - 1) <= tol
    i3 = int(np.argmin(np.abs(x - 4.119)))
    lo = hi = i3
    if ok[i3]:
        while lo > 0 and ok[lo - 1]:
            lo -= 1
        while hi < len(x) - 1 and ok[hi + 1]:
            hi += 1
        region = (float(x[lo]), float(x[hi]))
    else:
        region = (math.nan, math.nan)
    rows.append({"run": run, "dp_m": float(ds.attrs["dp_m"]), "U_m_s": U, "H_target_m": H,
                 "H_tol": tol, "x_start_m": region[0], "x_end_m": region[1],
                 "length_m": region[1] - region[0], "H_ratio_at_3L": float(ratio[i3]),
                 "H_ratio_min": float(ratio.min()), "H_ratio_max": float(ratio.max())})
    n = len(rows) - 1   # ten colours, then the next line style and marker: no two curves alike
    ax.plot(x, ratio, ["-", "--", ":"][(n // 10) % 3], marker="osd"[(n // 10) % 3], ms=3,
            color=f"C{n % 10}", label=f"SPH {run} (dp = {ds.attrs['dp_m']:g} m, U = {U:+.2f})")
ax.axhspan(1 - tol, 1 + tol, color="g", alpha=0.12, label=f"target ±{100 * tol:g} %")
ax.axvline(4.119, color="k", ls=":", label="x = 3L (Umeyama gauge)")
ax.set_xlabel("x [m]")
ax.set_ylabel("H (first harmonic) / H_target")
ax.set_title("Wave height along the tank (SPH, this code) and the effective region")
ax.grid(alpha=0.3)
ax.legend(fontsize=6)
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=130)  # noqa: F821
df = pd.DataFrame(rows)
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
with open(snakemake.output.md, "w") as fh:  # noqa: F821
    fh.write(f"Effective region: contiguous gauges around 3L with |H/H_target - 1| <= {tol:g}\n\n")
    fh.write(df.to_markdown(index=False, floatfmt=".4g"))
