import json
import sys

from sph.analysis import open_dataset

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.measured import load_measured, nrmse_against  # noqa: E402
from sph.analysis.along import along_tank  # noqa: E402
from sph.analysis.waves import scene_current, target_height, wave_metrics  # noqa: E402

ds = open_dataset(snakemake.input.probes)  # noqa: F821
cfg = json.loads(ds.attrs["scene_config_json"])
pc = cfg["parts"]["piston"]
U = scene_current(cfg, snakemake.params.U)  # noqa: F821
H = target_height(cfg, U)
m = wave_metrics(ds, H, pc["T"], cfg["fluid"]["depth"], U)
# the factors of H at 3L: the paddle, the change onto the current, the decay on it
# (sph/analysis/along.py; docs/method.md, height along the tank)
along = along_tank(ds, pc["T"], cfg["fluid"]["depth"], U, H)
m.update({k: v for k, v in along.items() if not isinstance(v, (list, dict))})
m.update({"T_s": pc["T"], "depth_m": cfg["fluid"]["depth"]})
m["along"] = {"gauges": along["gauges"], "stations": along["stations"],
              "x_still_m": along["x_still_m"]}
s = json.loads(open(snakemake.input.summary).read())  # noqa: F821
cur = (cfg.get("parts") or {}).get("current") or {}
m.update({"run": snakemake.wildcards.scene, "U_m_s": U, "dp_m": s["dp_m"],  # noqa: F821
          "theta_deg": cur.get("theta_deg"), "D_m": cur.get("D"),
          "H_over_dp": H / s["dp_m"], "particles": s["particles"],
          "wall_s": s["wall_seconds"], "particle_steps_per_s": s["particle_steps_per_s"],
          "wall_s_per_simulated_s": s["wall_seconds"] / s["simulated_time_s"]})
meas = load_measured(cfg["name"])
scale = max(m["u_crest_fenton_m_s"]) - min(m["u_trough_fenton_m_s"])
for key in ("u_crest", "u_trough"):
    m[f"{key}_nrmse_measured"] = (float("nan") if meas is None else
                                  nrmse_against(m["z_m"], m[f"{key}_m_s"], meas["z_m"],
                                                meas[f"{key}_m_s"], scale))
with open(snakemake.output.json, "w") as fh:  # noqa: F821
    json.dump({k: float(v) if hasattr(v, "dtype") else v for k, v in m.items()}, fh, indent=1,
              default=float)
