"""Profile metrics at 3L over 20 s windows (the steadiness of a long current run).

    python docs/validation/session12_2026-12-16/windows20.py RUN [RUN ...]
"""
import json
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.analysis.current import current_metrics  # noqa: E402

for r in sys.argv[1:]:
    ds = xr.open_dataset(f"{r}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    U, d = cfg["parts"]["current"]["U"], cfg["fluid"]["depth"]
    te = float(ds.time[-1])
    print(r)
    for a in (5.82, 20.0, 40.0):
        b = min(a + 20.0 if a > 6 else 20.0, te)
        if b <= a + 1:
            continue
        m = current_metrics(ds, U, d, window=(a, b))
        print(f"  {a:5.2f}-{b:5.2f} s  NRMSE {100 * m['u_mean_nrmse']:5.2f} %  depth mean "
              f"{100 * m['u_depth_mean_rel_error']:+5.2f} %  max |w|/U {100 * m['w_mean_max_over_U']:4.2f} %"
              f"  eta 3L {1e3 * m['eta_3L_mean_m']:+5.2f} mm  u [cm/s] "
              + " ".join(f"{100 * v:5.2f}" for v in m["u_m_s"]))
