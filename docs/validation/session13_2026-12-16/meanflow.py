"""Mean u of the fluid on a 0.1 m x 5 cm grid over x = 0-2.5 m, from the snapshots at and
after T0 (the opposing layout's outlet, x = 0.8-1.22 m, and the transition onto the current).

    python docs/validation/session13_2026-12-16/meanflow.py RUN T0
"""
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.core import kinds  # noqa: E402

run, t0 = sys.argv[1], float(sys.argv[2])
ds = xr.open_dataset(f"{run}/particles.nc")
sel = np.where(ds["time"].values >= t0)[0]
xe = np.arange(0.0, 2.6, 0.1)
ze = np.array([0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.32])
S = np.zeros((len(ze) - 1, len(xe) - 1))
N = np.zeros_like(S)
for it in sel:
    f = ds["kind"].isel(time=it).values == kinds.FLUID
    x, z, u = (ds[v].isel(time=it).values[f] for v in ("x", "z", "u"))
    S += np.histogram2d(z, x, [ze, xe], weights=u)[0]
    N += np.histogram2d(z, x, [ze, xe])[0]
M = 100 * S / np.maximum(N, 1)
print(f"{run}: mean u [cm/s] over {len(sel)} snapshots from t = {t0:g} s; rows: z band from")
print("x    " + " ".join(f"{v:5.1f}" for v in xe[:-1]))
for i in range(len(ze) - 2, -1, -1):
    print(f"z{ze[i]:.2f} " + " ".join(f"{v:5.1f}" for v in M[i]))
