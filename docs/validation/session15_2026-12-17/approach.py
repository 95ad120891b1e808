"""Mean u over U in z bands against the distance s upstream of the outlet.

    python docs/validation/session15_2026-12-17/approach.py RUN T0 T1

From the snapshots (particles.nc) in [T0, T1]. U > 0: the outlet is the downstream opening
and s = x_downstream - x; U < 0: the outlet is the upstream opening, and
s = x - (x_upstream + width), the width being round(D / sin theta / dp) columns of dp.
Snapshots half a period apart (session 13's diag_U008: every 0.5 s, T = 1 s) sample the
wave at two phases only, so their mean in the top band is not the mean flow.
"""
import json
import math
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.core import kinds  # noqa: E402

run, t0, t1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
ds = xr.open_dataset(f"{run}/particles.nc")
pr = xr.open_dataset(f"{run}/probes.nc")
cfg = json.loads(pr.attrs["scene_config_json"])
c = cfg["parts"]["current"]
U = c["U"]
dp = float(json.load(open(f"{run}/summary.json"))["dp_m"])
width = round(c["D"] / math.sin(math.radians(c["theta_deg"])) / dp) * dp
tt = ds["time"].values
sel = np.where((tt >= t0) & (tt <= t1))[0]
se = np.arange(-0.4, 3.01, 0.2)
ze = np.array([0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.32])
S = np.zeros((len(ze) - 1, len(se) - 1))
N = np.zeros_like(S)
for it in sel:
    f = ds["kind"].isel(time=it).values == kinds.FLUID
    x, z, u = (ds[v].isel(time=it).values[f] for v in ("x", "z", "u"))
    s = c["x_downstream"] - x if U > 0 else x - (c["x_upstream"] + width)
    S += np.histogram2d(z, s, [ze, se], weights=u / U)[0]
    N += np.histogram2d(z, s, [ze, se])[0]
M = S / np.maximum(N, 1)
print(f"{run.rstrip('/').split('/')[-1]}: mean u / U over {len(sel)} snapshots in "
      f"[{t0:g}, {t1:g}] s (times {', '.join(f'{v:g}' for v in tt[sel])}); "
      f"s = distance upstream of the outlet's edge [m], outlet width {width:.3f} m")
print("s      " + " ".join(f"{v:5.1f}" for v in 0.5 * (se[1:] + se[:-1])))
for i in range(len(ze) - 2, -1, -1):
    print(f"z{ze[i]:.2f}  " + " ".join(f"{v:5.2f}" for v in M[i]))
