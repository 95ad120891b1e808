"""Metrics of one current run: velocity profile at x = 3L against the target U."""
import json
import sys

from sph.analysis import open_dataset

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.current import current_metrics  # noqa: E402
from sph.analysis.measured import load_measured, nrmse_against  # noqa: E402

ds = open_dataset(snakemake.input.probes)  # noqa: F821
cfg = json.loads(ds.attrs["scene_config_json"])
c = cfg["parts"]["current"]
m = current_metrics(ds, c["U"], cfg["fluid"]["depth"])
s = json.loads(open(snakemake.input.summary).read())  # noqa: F821
m.update({"run": snakemake.wildcards.scene, "U_m_s": c["U"], "theta_deg": c["theta_deg"],  # noqa: F821
          "D_m": c["D"], "rigid_lid": c["rigid_lid"], "dp_m": s["dp_m"],
          "particles": s["particles"], "wall_s": s["wall_seconds"],
          "particle_steps_per_s": s["particle_steps_per_s"],
          "wall_s_per_simulated_s": s["wall_seconds"] / s["simulated_time_s"]})
meas = load_measured(cfg["name"])
m["u_mean_nrmse_measured"] = (float("nan") if meas is None else
                              nrmse_against(m["z_m"], m["u_m_s"], meas["z_m"],
                                            meas["u_mean_m_s"], abs(c["U"])))
with open(snakemake.output.json, "w") as fh:  # noqa: F821
    json.dump(m, fh, indent=1)
