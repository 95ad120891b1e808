"""Issue 4 criterion 2 metrics (sph.analysis.waves.wave_metrics) over the scene's own gauges
(ids starting x_ left out), one markdown row per run.

    python docs/validation/session15_2026-12-17/criterion2.py RUN [RUN ...]
"""
import json, sys
import xarray as xr
sys.path.insert(0, ".")
from sph.analysis.waves import scene_current, target_height, wave_metrics
print("| run | window at 3L [s] | H at 3L | L | K_r | crest / trough / mean u NRMSE | decay per L | depth-mean u at 3L [cm/s] |")
print("|---|---|---:|---:|---:|---|---:|---:|")
for r in sys.argv[1:]:
    ds = xr.open_dataset(f"{r}/probes.nc")
    keep = [g for g in ds["gauge"].values if not str(g).startswith("x_")]
    cfg = json.loads(ds.attrs["scene_config_json"]); U = scene_current(cfg, None); H = target_height(cfg, U)
    m = wave_metrics(ds.sel(gauge=keep), H, cfg["parts"]["piston"]["T"], cfg["fluid"]["depth"], U)
    um = 100 * sum(m["u_mean_m_s"]) / len(m["u_mean_m_s"])
    print(f"| {r.rstrip('/').split('/')[-1]} | {m['window_s']} | {100*m['H_rel_error']:+.2f} % | {100*m['L_rel_error']:+.2f} % | {100*m['Kr']:.2f} % "
          f"| {100*m['u_crest_nrmse']:.2f} / {100*m['u_trough_nrmse']:.2f} / {100*m['u_mean_nrmse']:.2f} % | {100*m['decay_per_wavelength']:.2f} % | {um:+.2f} |")
