"""Issue 4, criterion 1: the current-alone metrics at x = 3L over stated windows.

    python docs/validation/session13_2026-12-16/criterion1.py RUN[:A-B[,A-B...]] [...]

For each run directory (probes.nc), and each window A-B in seconds (default: 5 s after the
ramp to the end, sph.analysis.current.default_window): profile NRMSE of the nine probes
against U, depth-mean error, largest mean |w| / U, smallest fluid density after the ramp,
eta at 3L (mean and largest |eta| over the window), the moving particle count over the run,
and the seiche: the standard deviation of the 1 s running mean of eta at x = 0.5 m over the
window (the tank's first mode has its antinode at the ends and its node near 3L).
"""
import json
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.analysis.current import current_metrics, default_window  # noqa: E402


def seiche_std(ds, a, b, gauge):
    t = ds["time"].values
    y = ds["eta"].sel(gauge=gauge).values
    k = max(1, int(round(1.0 / (t[1] - t[0]))))
    ym = np.convolve(y, np.ones(k) / k, mode="same")
    m = (t >= a) & (t <= b)
    return float(np.std(ym[m]))


for arg in sys.argv[1:]:
    run, _, wins = arg.partition(":")
    ds = xr.open_dataset(f"{run}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    c = cfg["parts"]["current"]
    U, d = c["U"], cfg["fluid"]["depth"]
    windows = [tuple(map(float, w.split("-"))) for w in wins.split(",")] if wins else \
        [default_window(ds)]
    g0 = [str(g) for g in ds["gauge"].values][0]
    head = (f"{run.rstrip('/').split('/')[-1]} (dp {ds.attrs['dp_m']:g} m, lid "
            f"{'on' if c['rigid_lid'] else 'off'}, ramp t0 = {ds.attrs['current_t0']:.2f} s, "
            f"engine {ds.attrs['sph_source_hash']})")
    print(head)
    for a, b in windows:
        m = current_metrics(ds, U, d, window=(a, b))
        print(f"  {a:5.2f}-{b:5.2f} s: NRMSE {100 * m['u_mean_nrmse']:.2f} %, depth mean "
              f"{100 * m['u_depth_mean_rel_error']:+.2f} %, max mean |w|/U "
              f"{100 * m['w_mean_max_over_U']:.2f} %, min fluid rho/rho0 "
              f"{m['fluid_rho_min_over_rho0']:.4f}, eta 3L mean {1e3 * m['eta_3L_mean_m']:+.2f} mm "
              f"max |eta| {1e3 * m['eta_3L_max_abs_m']:.2f} mm, seiche std at {g0} "
              f"{1e3 * seiche_std(ds, a, b, g0):.2f} mm, moving particles "
              f"{m['particles_moving_min']}-{m['particles_moving_max']}, u [cm/s] "
              + " ".join(f"{100 * v:.2f}" for v in m["u_m_s"]))
