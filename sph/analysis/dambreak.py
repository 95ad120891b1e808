"""Dam-break surge front against Koshizuka and Oka (1996).

Non-dimensional time T = t sqrt(2 g / a) and front position Z = x_front / a, with a the
column width and x measured from the wall behind the column.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

DATA = Path(__file__).resolve().parents[2] / "data" / "dam_break_koshizuka_oka_1996.csv"


def reference(path=DATA) -> pd.DataFrame:
    """The digitised experiment: columns T, Z."""
    return pd.read_csv(path, comment="#")


def front_curve(ds, a: float, g: float = 9.81):
    """(T, Z) of the simulated front from a probes dataset with ``front_x``."""
    t = ds["time"].values
    return t * np.sqrt(2 * g / a), ds["front_x"].values / a


def front_errors(ds, a: float, g: float = 9.81, t_max: float = 3.0) -> pd.DataFrame:
    """Relative error of Z at each experimental T <= t_max (T > 0), by interpolation."""
    ref = reference()
    T, Z = front_curve(ds, a, g)
    ref = ref[(ref["T"] > 0) & (ref["T"] <= t_max)].copy()
    ref["Z_sph"] = np.interp(ref["T"], T, Z)
    ref["rel_error"] = (ref["Z_sph"] - ref["Z"]) / ref["Z"]
    return ref.reset_index(drop=True)
