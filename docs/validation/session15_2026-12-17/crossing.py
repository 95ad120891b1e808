"""Incident and reflected heights before, over and after the crossing onto the current.

    python docs/validation/session15_2026-12-17/crossing.py RUN T0 T1 [RUN T0 T1 ...]

First-harmonic complex amplitudes at every gauge over [T0, T1] (a quadratic slow term in the
fit), then least-squares incident and reflected waves (sph.analysis.waves.reflection) over
groups of gauges: in still water (0.15-0.75 m, wavenumbers at U = 0), just past the
outlet (1.25-1.85 m), and further along (1.95-2.75 m, 2.95-3.75 m, 3.9-4.5 m), on the
scene's current. Heights are over the target on the current (parts.piston.H where H_at is
'current'); the paddle's own height over the same target is printed as 'paddle'. A group
with fewer than two gauges is skipped.
"""
import json
import math
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.analysis.waves import (harmonic_fit, reflection, scene_current,  # noqa: E402
                                target_height)

GROUPS = [(0.15, 0.75, "still"), (1.25, 1.85, "current"), (1.95, 2.75, "current"),
          (2.95, 3.75, "current"), (3.9, 4.5, "current")]

args = sys.argv[1:]
for run, a, b in zip(args[0::3], map(float, args[1::3]), map(float, args[2::3])):
    ds = xr.open_dataset(f"{run}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    U = scene_current(cfg, None)
    H = target_height(cfg, U)
    omega = 2 * math.pi / pc["T"]
    d = cfg["fluid"]["depth"]
    t = ds["time"].values
    m = (t >= a) & (t <= b)
    x = ds["gauge_x"].values
    B = np.array([harmonic_fit(t[m], ds["eta"].values[m, i], omega, slow_degree=2)[1][0]
                  for i in range(len(x))])
    name = run.rstrip("/").split("/")[-1]
    print(f"{name} {a:g}-{b:g} s, U = {U:+.3f} m/s, paddle {float(ds.attrs['paddle_H']) / H:.4f} of the target")
    for lo, hi, where in GROUPS:
        s = (x >= lo) & (x <= hi)
        if s.sum() < 2:
            continue
        r = reflection(x[s], B[s], omega, d, 0.0 if where == "still" else U)
        print(f"  {lo:.2f}-{hi:.2f} m ({s.sum()} gauges, {where}): incident {r['H_incident'] / H:.4f}"
              f", K_r {r['Kr']:.4f}")
