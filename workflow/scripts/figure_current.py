"""Current runs: the mean velocity profile at x = 3L against the target U, and the free
surface at x = 3L during start-up (rigid lid on and off). Targets are targets: Umeyama's
measured profiles are not available unless supplied under data/umeyama2011/measured/."""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

from sph.analysis.current import default_window, profile_ids  # noqa: E402
from sph.analysis.measured import load_measured  # noqa: E402


def label(run, ds):
    c = json.loads(ds.attrs["scene_config_json"])["parts"]["current"]
    return (f"SPH {run}: dp = {ds.attrs['dp_m']:g} m, θ = {c['theta_deg']:g}°, "
            f"D = {c['D']:g} m, lid {'on' if c['rigid_lid'] else 'off'}")


def main(runs, probes, out_profile, out_startup):
    sets = [(r, open_dataset(p)) for r, p in zip(runs, probes)]
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    U = None
    for run, ds in sets:
        a, b = default_window(ds)
        ids = profile_ids(ds)
        late = ds.sel(time=slice(a, b))
        z = ds["probe_z"].sel(probe=ids).values
        axs[0].plot(late["u"].sel(probe=ids).mean("time"), z, "o-", ms=3,
                    label=label(run, ds) + f", mean {a:.0f}-{b:.0f} s")
        axs[1].plot(late["w"].sel(probe=ids).mean("time"), z, "o-", ms=3, label=run)
        U = json.loads(ds.attrs["scene_config_json"])["parts"]["current"]["U"]
    if U is not None:
        axs[0].axvline(U, color="k", ls="--", label=f"target U = {U:+.2f} m/s (Umeyama condition)")
    axs[1].axvline(0.0, color="k", ls="--", label="target w = 0")
    meas = load_measured("current_alone")
    if meas is not None and meas["u_mean_m_s"].notna().any():
        axs[0].plot(meas["u_mean_m_s"], meas["z_m"], "ks", mfc="none", ms=7,
                    label=f"measured: Umeyama (2011), user-supplied "
                          f"({Path(meas.attrs['source']).name})")
    axs[0].set_title("Mean u at x = 3L" + ("" if meas is not None else
                                           " (no Umeyama measurements supplied)"))
    axs[1].set_title("Mean w at x = 3L")
    axs[0].set_xlabel("u [m/s]")
    axs[1].set_xlabel("w [m/s]")
    axs[0].set_ylabel("z above bed [m]")
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out_profile, dpi=130)

    fig, axs = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    x0 = None
    for run, ds in sets:
        t0 = float(ds.attrs.get("current_t0", 0.0))
        g0 = str(ds["gauge"].values[0])   # the first gauge: near the paddle end, where the
        x0 = float(ds["gauge_x"].sel(gauge=g0))  # tank's first sloshing mode has its antinode
        line, = axs[0].plot(ds["time"], ds["eta"].sel(gauge=g0) * 1000, lw=0.8,
                            label=label(run, ds) + f", ramp t0 = {t0:.2f} s")
        axs[1].plot(ds["time"], ds["eta"].sel(gauge="g_3L") * 1000, lw=0.8,
                    color=line.get_color())
        dm = ds["u"].sel(probe=profile_ids(ds)).mean("probe")
        axs[2].plot(ds["time"], dm, lw=0.8, color=line.get_color())
        for ax in axs:
            ax.axvline(t0, color=line.get_color(), ls=":", lw=0.8)
    if x0 is not None:
        axs[0].set_ylabel(f"η at x = {x0:g} m [mm]")
    axs[1].set_ylabel("η at x = 3L [mm]")
    axs[2].set_ylabel("depth mean of the\nnine probes at 3L [m/s]")
    if U is not None:
        axs[2].axhline(U, color="k", ls="--", label=f"target U = {U:+.2f} m/s")
    axs[2].set_xlabel("t [s]  (dotted: the end of each run's ramp)")
    axs[0].set_title("Start-up of the current: rigid lid on and off, slides' and seiche ramps "
                     "(all curves SPH)")
    for ax in axs:
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=6)
    axs[2].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out_startup, dpi=130)


if "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
    main(snakemake.params.runs, snakemake.input.probes, snakemake.output.profile,  # noqa: F821
         snakemake.output.startup)  # noqa: F821
