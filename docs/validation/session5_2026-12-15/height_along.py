"""First-harmonic wave height along the tank (steady windows of sph.analysis.waves) of
several wave_alone runs, over the target height: the figure of the h/dp finding.
Usage: python height_along.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import xarray as xr  # noqa: E402

from sph.analysis.waves import gauge_harmonics  # noqa: E402

fig, ax = plt.subplots(figsize=(7, 4))
for arg in sys.argv[2:]:
    label, d = arg.split("=", 1)
    ds = xr.open_dataset(d + "/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    rows = [r for r in gauge_harmonics(ds, pc["T"], cfg["fluid"]["depth"]) if r["H1"] == r["H1"]]
    ax.plot([r["x"] for r in rows], [r["H1"] / pc["H"] for r in rows], "o-", label=f"SPH: {label}")
ax.axhline(1.0, color="k", lw=1, label="target H = 2.34 cm (input, not a measurement)")
ax.axhspan(0.95, 1.05, color="0.9", label="±5 %")
ax.axvline(4.119, color="0.5", ls=":", label="x = 3L (Umeyama gauge)")
ax.set_xlabel("x [m]")
ax.set_ylabel("first-harmonic H / target")
ax.set_title("wave_alone, 20 s: wave height along the tank")
ax.legend(fontsize=7)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
