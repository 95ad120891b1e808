"""Start-up of the current with and without the rigid lid (issue 4, criterion 1).

    python docs/validation/session13_2026-12-16/figure_startup.py OUT.png RUN [RUN ...]

Three panels against time: eta at x = 0.5 m (the first seiche mode's antinode), eta at
x = 3L (near its node), and the depth mean of the nine probes at 3L. Every curve is SPH; the
dashed line is the target U (a target, not a measurement).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import xarray as xr  # noqa: E402

sys.path.insert(0, ".")
from sph.analysis.current import profile_ids  # noqa: E402

out, runs = sys.argv[1], sys.argv[2:]
fig, axs = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
U = None
for run in runs:
    ds = xr.open_dataset(f"{run}/probes.nc")
    c = json.loads(ds.attrs["scene_config_json"])["parts"]["current"]
    U = c["U"]
    t0 = float(ds.attrs["current_t0"])
    lab = (f"SPH, dp = {ds.attrs['dp_m']:g} m: lid {'on' if c['rigid_lid'] else 'off'}, "
           f"linear ramp t0 = {t0:.2f} s")
    g0 = [str(g) for g in ds["gauge"].values][0]
    x0 = float(ds["gauge_x"].sel(gauge=g0))
    line, = axs[0].plot(ds["time"], 1e3 * ds["eta"].sel(gauge=g0), lw=0.8, label=lab)
    axs[1].plot(ds["time"], 1e3 * ds["eta"].sel(gauge="g_3L"), lw=0.8, color=line.get_color())
    axs[2].plot(ds["time"], ds["u"].sel(probe=profile_ids(ds)).mean("probe"), lw=0.8,
                color=line.get_color())
    for ax in axs:
        ax.axvline(t0, color=line.get_color(), ls=":", lw=0.8)
axs[0].set_ylabel(f"η at x = {x0:g} m [mm]")
axs[1].set_ylabel("η at x = 3L [mm]")
axs[2].set_ylabel("depth mean of the\nnine probes at 3L [m/s]")
axs[2].axhline(U, color="k", ls="--", lw=0.8, label=f"target U = {U:+.2f} m/s")
axs[2].set_xlabel("t [s]  (dotted: the end of each run's ramp)")
axs[0].set_title("Current alone: start-up with and without the rigid lid")
axs[0].legend(fontsize=7)
axs[2].legend(fontsize=7)
for ax in axs:
    ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=130)
print(out)
