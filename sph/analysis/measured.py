"""User-supplied Umeyama (2011) measurements (schema: data/umeyama2011/README.md)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

COLUMNS = ("z_m", "u_mean_m_s", "u_crest_m_s", "u_trough_m_s")
FOLDER = Path("data/umeyama2011/measured")


class MeasuredDataError(ValueError):
    pass


def load_measured(case: str, folder: Path | str = FOLDER):
    """The measured profile of ``case`` as a DataFrame, or None if none was supplied."""
    path = Path(folder) / f"{case}.csv"
    if not path.is_file():
        return None
    df = pd.read_csv(path, comment="#")
    extra = [c for c in df.columns if c not in COLUMNS]
    if extra:
        raise MeasuredDataError(f"{path}: unknown column(s) {extra}; allowed: {list(COLUMNS)}")
    if "z_m" not in df:
        raise MeasuredDataError(f"{path}: the column 'z_m' is required")
    for c in COLUMNS:
        if c not in df:
            df[c] = np.nan
    df.attrs["source"] = str(path)
    return df.sort_values("z_m").reset_index(drop=True)


def nrmse_against(z_sph, u_sph, z_meas, u_meas, scale):
    """NRMSE of the SPH profile interpolated to the measured heights, over ``scale``."""
    ok = np.isfinite(u_meas)
    if not ok.any():
        return float("nan")
    u_i = np.interp(np.asarray(z_meas)[ok], z_sph, u_sph)
    return float(np.sqrt(np.mean((u_i - np.asarray(u_meas)[ok]) ** 2)) / scale)
