"""First-harmonic wave height along the tank over a window, over the target on the current.

    python docs/validation/session13_2026-12-16/along.py RUN:A-B [RUN:A-B ...]

H1 = 2 |B_1| of the two-harmonic fit (sph.analysis.waves.harmonic_fit) over [A, B] at
every gauge, divided by
parts.piston.H (the target height on the current where H_at is 'current', at the paddle
otherwise). The paddle's own height (paddle_H) is printed with it.
"""
import json
import math
import sys

import xarray as xr

sys.path.insert(0, ".")
from sph.analysis.waves import harmonic_fit  # noqa: E402

for arg in sys.argv[1:]:
    run, _, win = arg.partition(":")
    a, b = map(float, win.split("-"))
    ds = xr.open_dataset(f"{run}/probes.nc")
    pc = json.loads(ds.attrs["scene_config_json"])["parts"]["piston"]
    om = 2 * math.pi / pc["T"]
    row = []
    for g in ds["gauge"].values:
        e = ds["eta"].sel(gauge=g).sel(time=slice(a, b))
        H1 = 2 * abs(harmonic_fit(e["time"].values, e.values, om)[1][0])
        row.append(f"{float(ds['gauge_x'].sel(gauge=g)):.2f}:{H1 / pc['H']:.3f}")
    print(f"{run.rstrip('/').split('/')[-1]} {a:g}-{b:g} s, paddle_H "
          f"{100 * float(ds.attrs.get('paddle_H', pc['H'])):.3f} cm, target {100 * pc['H']:.2f} cm: "
          + " ".join(row))
