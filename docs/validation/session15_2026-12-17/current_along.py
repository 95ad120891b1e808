"""Mean u / U along the tank from the snapshots (particles.nc) in [T0, T1]: per 0.25 m bin,
the top three 2.5 cm bands, the cosh(2 k z)-weighted mean (the current a wave of wavenumber
K sees) and the depth mean.

    python docs/validation/session15_2026-12-17/current_along.py RUN T0 T1 K

Snapshots half a period apart (session 13's diag_U008: every 0.5 s, T = 1 s) sample the wave
at two phases only, so their mean holds what is left of the wave, not the mean flow.
"""
import json
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.core import kinds  # noqa: E402

run, t0, t1, k = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
ds = xr.open_dataset(f"{run}/particles.nc")
U = json.loads(xr.open_dataset(f"{run}/probes.nc").attrs["scene_config_json"])["parts"]["current"]["U"]
tt = ds["time"].values
sel = np.where((tt >= t0) & (tt <= t1))[0]
xe = np.arange(0.0, 9.71, 0.25)
ze = np.arange(0, 0.3001, 0.025)
S = np.zeros((len(ze) - 1, len(xe) - 1))
N = np.zeros_like(S)
for it in sel:
    f = ds["kind"].isel(time=it).values == kinds.FLUID
    x, z, u = (ds[v].isel(time=it).values[f] for v in ("x", "z", "u"))
    S += np.histogram2d(z, x, [ze, xe], weights=u / U)[0]
    N += np.histogram2d(z, x, [ze, xe])[0]
M = S / np.maximum(N, 1)
w = np.cosh(2 * k * 0.5 * (ze[1:] + ze[:-1]))
print(f"{run.rstrip('/').split('/')[-1]} [{t0:g}, {t1:g}] s, {len(sel)} snapshots; u/U per x bin: "
      f"the bands from z = 0.275, 0.25, 0.225 m down, cosh(2kz)-weighted (k = {k:g}), depth mean")
for j in range(len(xe) - 1):
    col, ok = M[:, j], N[:, j] > 0
    if ok.sum() < len(w) - 1:
        continue
    eff = np.sum((col * w)[ok]) / np.sum(w[ok])
    print(f"x {0.5 * (xe[j] + xe[j + 1]):5.2f}: top {col[-1]:.3f} {col[-2]:.3f} {col[-3]:.3f}  "
          f"eff {eff:.3f}  mean {np.mean(col[ok]):.3f}")
