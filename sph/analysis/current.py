"""Current-alone metrics: the velocity profile at x = 3L against the
target U, the flux, the particle count, the density near the openings, the surface level.

Depth mean: the mean of the probes u_z0.03 ... u_z0.27 (nine equal slices of 0.03 m centred
on the probes, 0.015-0.285 m: the 1.5 cm next to the bed and to the surface are not sampled).
"""
from __future__ import annotations

import json

import numpy as np

PROFILE_PREFIX = "u_z"


def profile_ids(ds, x=None):
    ids = [str(p) for p in ds["probe"].values if str(p).startswith(PROFILE_PREFIX)]
    if x is not None:
        ids = [i for i in ids if abs(float(ds["probe_x"].sel(probe=i)) - x) < 1e-6]
    return ids


def default_window(ds, t_from=None, length=None):
    """From 5 s after the ramp to the end (or ``length`` s of it); never less than the last
    quarter of the run. The start-up seiche (period 2 L_tank / sqrt(g d), 11.3 s in the 9.7 m
    tank) is not over by then: a 20 s run's window holds about one of its periods."""
    t = ds["time"].values
    t0 = float(ds.attrs.get("current_t0", 0.0))
    a = t0 + 5.0 if t_from is None else t_from
    a = min(a, t[-1] - 0.25 * (t[-1] - t[0]))
    b = t[-1] if length is None else min(t[-1], a + length)
    return a, b


def current_metrics(ds, U, d, window=None, gauge="g_3L"):
    a, b = window or default_window(ds)
    late = ds.sel(time=slice(a, b))
    ids = profile_ids(ds)
    z = ds["probe_z"].sel(probe=ids).values
    u = late["u"].sel(probe=ids).mean("time").values
    w = late["w"].sel(probe=ids).mean("time").values
    u_std = late["u"].sel(probe=ids).std("time").values
    eta = late["eta"].sel(gauge=gauge).values
    n_moving = (ds["current_n_fluid"] + ds["current_n_inlet"] + ds["current_n_outlet"]).values
    # depth mean over time (drift): mean of the probes at each sample
    dm_t = ds["u"].sel(probe=ids).mean("probe").values
    t = ds["time"].values
    sel = (t >= a) & (t <= b)
    slope = np.polyfit(t[sel], dm_t[sel], 1)[0] if sel.sum() > 2 else np.nan
    rho0 = json.loads(ds.attrs["scene_config_json"])["physics"]["rho0"]
    after = ds["time"].values >= float(ds.attrs.get("current_t0", 0.0))
    return {
        "window_s": f"{a:.2f}-{b:.2f}",
        "u_mean_nrmse": float(np.sqrt(np.mean((u - U) ** 2)) / abs(U)),
        "u_depth_mean_m_s": float(u.mean()),
        "u_depth_mean_rel_error": float(u.mean() / U - 1.0),
        "u_profile_min_m_s": float(u.min()), "u_profile_max_m_s": float(u.max()),
        "u_fluctuation_rms_m_s": float(np.sqrt(np.mean(u_std ** 2))),
        "w_mean_max_over_U": float(np.max(np.abs(w)) / abs(U)),
        "depth_mean_drift_per_10s": float(slope * 10.0 / U),
        "particles_moving_min": int(n_moving.min()), "particles_moving_max": int(n_moving.max()),
        "fluid_rho_min_over_rho0": float(np.min(ds["fluid_rho_min"].values[after]) / rho0),
        "eta_3L_mean_m": float(np.mean(eta)),
        "eta_3L_max_abs_m": float(np.max(np.abs(eta))),
        "n_outside_max": int(np.max(ds["n_outside"].values)),
        "wall_reflections": (int(ds["wall_reflections"].values[-1])
                             if "wall_reflections" in ds else None),
        "z_m": z.tolist(), "u_m_s": u.tolist(), "w_m_s": w.tolist(),
    }
