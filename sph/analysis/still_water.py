"""Still-water checks: hydrostatic pressure, residual motion, free-surface level."""
from __future__ import annotations

import numpy as np
import pandas as pd


def metrics(ds, t_from: float = 2.0, rho0: float = 1000.0, g: float = 9.81) -> pd.DataFrame:
    """One row per pressure probe deeper than 2h below the surface, plus run-wide numbers.

    Columns: probe, z, p_theory = rho0 g (d - z), p_mean, p_rms_rel (RMS of p - p_theory over
    t > t_from divided by p_theory), and the run-wide speed_mean_max, speed_max,
    surface_dev_max (largest |eta| at any gauge) and n_outside_max.
    """
    d = float(ds.attrs["still_water_depth_m"])
    h = float(ds.attrs["h_m"])
    late = ds["time"].values > t_from
    z = ds["probe_z"].values
    deep = (d - z) > 2 * h
    p = ds["p"].values[late][:, deep]
    pt = rho0 * g * (d - z[deep])
    df = pd.DataFrame({
        "probe": ds["probe"].values[deep].astype(str), "z_m": z[deep], "p_theory_Pa": pt,
        "p_mean_Pa": p.mean(axis=0),
        "p_rms_rel": np.sqrt(np.mean((p - pt) ** 2, axis=0)) / pt,
    })
    df["speed_mean_max_m_s"] = float(ds["fluid_speed_mean"].values[late].max())
    df["speed_max_m_s"] = float(ds["fluid_speed_max"].values[late].max())
    df["surface_dev_max_m"] = float(np.nanmax(np.abs(ds["eta"].values[late])))
    df["n_outside_max"] = int(ds["n_outside"].values.max())
    return df
