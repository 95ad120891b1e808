"""Mean u at the nine probes at x = 3L: SPH runs before and after the packing relaxation,
against the target 0.08 m/s (the Umeyama measured profiles are not available).

    python docs/validation/session12_2026-12-16/figure_profiles.py OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import xarray as xr  # noqa: E402

sys.path.insert(0, ".")
from sph.analysis.current import current_metrics  # noqa: E402

D = "docs/validation/session12_2026-12-16/runs"
A = "docs/validation/full_reproduction/run_archive/runs"
B = "docs/validation/reproduction_54f243cea18941f2/run_archive/runs"
panels = [
    ("dp = 0.01 m, 5.82-20 s", [(f"{B}/current_alone", "SPH, engine 54f243ce (no relaxation)", (5.82, 20)),
                                (f"{D}/current_alone_dp001_24s", "SPH, packing relaxation", (5.82, 20))]),
    ("dp = 0.02 m, 60 s run, 20 s windows", [
        (f"{A}/current_alone_60s", "SPH, no relaxation, 20-40 s", (20, 40)),
        (f"{A}/current_alone_60s", "SPH, no relaxation, 40-60 s", (40, 60)),
        (f"{D}/current_alone_dp002_60s", "SPH, packing relaxation, 20-40 s", (20, 40)),
        (f"{D}/current_alone_dp002_60s", "SPH, packing relaxation, 40-60 s", (40, 60))]),
]
fig, axes = plt.subplots(1, 2, figsize=(10, 4.5), sharey=True)
for ax, (title, runs) in zip(axes, panels):
    for path, label, w in runs:
        ds = xr.open_dataset(f"{path}/probes.nc")
        cfg = json.loads(ds.attrs["scene_config_json"])
        m = current_metrics(ds, cfg["parts"]["current"]["U"], cfg["fluid"]["depth"], window=w)
        ls = "-" if "relaxation" in label and "no" not in label else "--"
        ax.plot([100 * v for v in m["u_m_s"]], m["z_m"], ls, marker="o", ms=3,
                label=f"{label} (NRMSE {100 * m['u_mean_nrmse']:.1f} %)")
    ax.axvline(8.0, color="k", lw=0.8, label="target U = 8 cm/s (not a measurement)")
    ax.set_title(title)
    ax.set_xlabel("mean u at x = 3L [cm/s]")
    ax.set_xlim(0, 16)
    ax.legend(fontsize=7, loc="lower right")
axes[0].set_ylabel("z [m]")
fig.suptitle("current_alone, Umeyama conditions (d = 0.30 m, U = 0.08 m/s): SPH probes")
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=110)
