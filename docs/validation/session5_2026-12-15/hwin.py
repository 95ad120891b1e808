"""First-harmonic wave height over sliding 3 s windows at four gauges: is the height at
3L steady in time (a spatial decay) or still growing (an unsettled window)?
Usage: python hwin.py RUN_DIR [RUN_DIR ...]"""
import json, math, sys, numpy as np, xarray as xr
from sph.analysis.waves import harmonic_fit
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + "/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"]); H = cfg["parts"]["piston"]["H"]
    t = ds.time.values; ids = [str(g) for g in ds.gauge.values]
    print(d)
    for gid in ("g_L0.25", "g_L1.00", "g_L2.00", "g_3L"):
        i = ids.index(gid); out = []
        for a in np.arange(2, t[-1] - 2.9, 2.0):
            m = (t >= a) & (t < a + 3)
            out.append(f"{a:.0f}:{2*abs(harmonic_fit(t[m], ds.eta.values[m, i], 2*math.pi)[1][0])/H:.3f}")
        print(" ", gid, " ".join(out))
