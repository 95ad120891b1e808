"""First-harmonic u amplitude at the probes at 3L over the gauge's steady window, against
linear theory at the target height: tells a wave that is really lower from a gauge that
reads low.
Usage: python uamp.py RUN_DIR [RUN_DIR ...]"""
import json, math, sys, numpy as np, xarray as xr
from sph.analysis.waves import gauge_harmonics, harmonic_fit
from sph import theory
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + "/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"]); pc = cfg["parts"]["piston"]
    H, T, dep = pc["H"], pc["T"], cfg["fluid"]["depth"]
    om = 2*math.pi/T
    rows = {r["gauge"]: r for r in gauge_harmonics(ds, T, dep, 0.0)}
    g = rows["g_3L"]; t = ds.time.values; m = (t >= g["t0"]) & (t <= g["t1"])
    k = theory.wavenumber(om, dep)
    k = k if isinstance(k, float) else float(np.atleast_1d(k)[0])
    z = ds.probe_z.values
    u1 = np.array([abs(harmonic_fit(t[m], ds.u.values[m, i], om)[1][0]) for i in range(len(z))])
    lin = 0.5*H*om*np.cosh(k*z)/np.sinh(k*dep)
    print(d, "H1/H", round(g["H1"]/H, 4), "u1/linear(H target)", np.round(u1/lin, 3), "median", round(float(np.median(u1/lin)),4))
