"""Wave metrics of runs (sph.analysis.waves.wave_metrics) on the scene's own current and
target height, as the workflow's analyse_wave does.
Usage: python wm.py RUN_DIR [RUN_DIR ...]"""
import json, sys, xarray as xr
from sph.analysis.waves import wave_metrics, scene_current, target_height
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + "/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"]); pc = cfg["parts"]["piston"]
    U = scene_current(cfg); H = target_height(cfg, U)
    m = wave_metrics(ds, H, pc["T"], cfg["fluid"]["depth"], U)
    print(d, f"U={U}", {k: round(float(m[k]), 4) for k in ("H_rel_error", "L_rel_error", "Kr", "decay_per_wavelength", "u_crest_nrmse", "u_trough_nrmse", "u_mean_nrmse")})
