"""The paddle's first-harmonic stroke and face elevation over 4 s windows.

    python docs/validation/session14_2026-12-16/paddle_stroke.py RUN [RUN ...]

Prints, per run and window, the height 2|B1| of paddle_x (the stroke's first harmonic,
peak to peak) and of paddle_eta (the gauge on the paddle face) at the wave frequency.
"""
import json
import math
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.analysis.waves import harmonic_fit  # noqa: E402

for run in sys.argv[1:]:
    ds = xr.open_dataset(f"{run}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    T = cfg["parts"]["piston"]["T"]
    omega = 2 * math.pi / T
    t = ds["time"].values
    cells = []
    for a in np.arange(4.0, t[-1] - 4.0 + 1e-9, 4.0):
        m = (t >= a) & (t <= a + 4.0)
        hx = 2 * abs(harmonic_fit(t[m], ds["paddle_x"].values[m], omega)[1][0])
        he = 2 * abs(harmonic_fit(t[m], ds["paddle_eta"].values[m], omega)[1][0])
        cells.append(f"{a:.0f}-{a + 4:.0f} s: {100 * hx:.3f} / {100 * he:.3f}")
    print(f"{run.rstrip('/').split('/')[-1]} (absorption {cfg['parts']['piston']['absorption']}, "
          f"paddle H {100 * float(ds.attrs['paddle_H']):.3f} cm): stroke / face eta [cm]: "
          + "; ".join(cells))
