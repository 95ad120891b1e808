"""The paddle's stroke and the gauges' heights read with and without slow terms in the fit.

    python docs/validation/session15_2026-12-17/slow_terms.py RUN [RUN ...]

Per run: the first-harmonic stroke 2|B1| of paddle_x over 4 s windows from 4 s on, with a
plain mean (slow_degree 0, what session 14's paddle_stroke.py printed) and with a quadratic
slow term (slow_degree 2); then the first-harmonic height over the target at every gauge
over the wave analysis's own window (sph.analysis.waves.gauge_harmonics), with slow
degrees 0, 1, 2 and 3. A plain mean over whole periods reads a trend b t as a first
harmonic of amplitude 2 b / omega; the slow terms take it out.
"""
import json
import math
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.analysis.waves import (gauge_harmonics, harmonic_fit, scene_current,  # noqa: E402
                                target_height)

for run in sys.argv[1:]:
    ds = xr.open_dataset(f"{run}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    U = scene_current(cfg, None)
    H = target_height(cfg, U)
    omega = 2 * math.pi / pc["T"]
    t = ds["time"].values
    name = run.rstrip("/").split("/")[-1]
    cells = []
    for a in np.arange(4.0, t[-1] - 4.0 + 1e-9, 4.0):
        m = (t >= a) & (t <= a + 4.0)
        s0, s2 = (2 * abs(harmonic_fit(t[m], ds["paddle_x"].values[m], omega,
                                       slow_degree=k)[1][0]) for k in (0, 2))
        cells.append(f"{a:.0f}-{a + 4:.0f} s {100 * s0:.3f} / {100 * s2:.3f}")
    print(f"{name} (absorption {pc['absorption']}, paddle H {100 * float(ds.attrs['paddle_H']):.3f} cm)")
    print("  stroke [cm], slow degree 0 / 2: " + "; ".join(cells))
    ids = list(map(str, ds["gauge"].values))
    print("  gauge x [m], window [s]: H1 / target with slow degree 0, 1, 2, 3")
    for r in gauge_harmonics(ds, pc["T"], cfg["fluid"]["depth"], U):
        if not np.isfinite(r["t0"]):
            continue
        m = (t >= r["t0"]) & (t <= r["t1"])
        y = ds["eta"].values[m, ids.index(r["gauge"])]
        h = [2 * abs(harmonic_fit(t[m], y, omega, slow_degree=k)[1][0]) / H for k in range(4)]
        print(f"  {r['x']:5.2f} [{r['t0']:.1f}-{r['t1']:.1f}]: " + " ".join(f"{v:.4f}" for v in h))
