import sys, json, xarray as xr
sys.path.insert(0, ".")  # run from the repository root
from sph.solver import load_checkpoint
from sph.output import probes_dataset
from sph.analysis.waves import wave_metrics
keys = ("H_rel_error", "L_rel_error", "Kr", "decay_per_wavelength", "u_crest_nrmse", "u_trough_nrmse")
sim, rec = load_checkpoint(sys.argv[1])
ds = probes_dataset(rec, sim, 2)
tmax = float(ds.time[-1])
print("checkpoint t =", tmax)
def show(name, ds):
    cfg = json.loads(ds.attrs["scene_config_json"]); pc = cfg["parts"]["piston"]
    m = wave_metrics(ds, pc["H"], pc["T"], cfg["fluid"]["depth"], 0.0)
    print(name, {k: round(float(m[k]), 4) for k in keys}, {k: m[k] for k in m if "window" in k})
show("dp0.0075", ds)
for name, path in (("dp0.01", "results/runs/wave_alone/probes.nc"), ("dp0.02", "/work/exp/s4/wa_base/probes.nc")):
    d = xr.open_dataset(path)
    show(name + " full", d)
    show(name + f" to {tmax:.1f}", d.sel(time=slice(0, tmax)))
