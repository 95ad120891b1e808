import json
import sys
from pathlib import Path

import pandas as pd

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
rows = []
for f in snakemake.input:  # noqa: F821
    s = json.loads(Path(f).read_text())
    rows.append({"run": Path(f).parent.name, "scene": s["scene"], "dp_m": s["dp_m"],
                 "particles": s["particles"], "steps": s["steps"],
                 "simulated_s": s["simulated_time_s"], "wall_s": s["wall_seconds"],
                 "particle_steps_per_s": s["particle_steps_per_s"], "threads": s["threads"],
                 "wall_s_per_simulated_s": s["wall_seconds"] / s["simulated_time_s"],
                 "engine": s.get("sph_source_hash"),
                 # where the wall time went, by stage (python -m sph run --profile)
                 **{f"share_{k}": v / s["wall_seconds"]
                    for k, v in (s.get("wall_seconds_by_stage") or {}).items()}})
pd.DataFrame(rows).to_csv(snakemake.output.csv, index=False)  # noqa: F821
