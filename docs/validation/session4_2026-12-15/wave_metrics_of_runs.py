import json, sys, xarray as xr
from sph.analysis.waves import wave_metrics
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + "/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"]); pc = cfg["parts"]["piston"]
    m = wave_metrics(ds, pc["H"], pc["T"], cfg["fluid"]["depth"], 0.0)
    print(d, {k: round(float(m[k]), 4) for k in ("H_rel_error", "L_rel_error", "Kr", "decay_per_wavelength", "u_crest_nrmse", "u_trough_nrmse")})
