"""Wave-alone metrics at each resolution, from the runs' probes.nc and summary.json.

    python docs/validation/session9_2026-12-16/wave_resolutions.py RUN_DIR [RUN_DIR ...]

Prints one markdown row per run: dp, H/dp, particles, wall time, and the issue-3 metrics at
x = 3L (sph.analysis.waves.wave_metrics against Fenton's theory, with the scene's current and
target height as the workflow's analyse_wave.py takes them).
"""
import json
import sys

import xarray as xr

from sph.analysis.waves import scene_current, target_height, wave_metrics

print("| run | dp [m] | H/dp | particles | wall [s] | H at 3L [cm] | H err | L err | K_r "
      "| crest / trough / mean NRMSE | decay per L |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
for run in sys.argv[1:]:
    ds = xr.open_dataset(f"{run}/probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    U = scene_current(cfg, None)  # as workflow/scripts/analyse_wave.py: 0 in wave_alone
    H = target_height(cfg, U)
    m = wave_metrics(ds, H, pc["T"], cfg["fluid"]["depth"], U)
    s = json.load(open(f"{run}/summary.json"))
    print(f"| {run.rstrip('/').split('/')[-1]} | {s['dp_m']:g} | {H / s['dp_m']:.2f} "
          f"| {s['particles']} | {s['wall_seconds']:.0f} | {100 * m['H_gauge_m']:.3f} "
          f"| {100 * m['H_rel_error']:+.2f} % | {100 * m['L_rel_error']:+.3f} % "
          f"| {100 * m['Kr']:.2f} % | {100 * m['u_crest_nrmse']:.2f} / "
          f"{100 * m['u_trough_nrmse']:.2f} / {100 * m['u_mean_nrmse']:.2f} % "
          f"| {100 * m['decay_per_wavelength']:.2f} % |")
