import json
import sys

import pandas as pd

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
df = pd.DataFrame([json.load(open(f)) for f in snakemake.input])  # noqa: F821
if "U_m_s" not in df:
    df["U_m_s"] = 0.0
df = df[["run", "U_m_s", "dp_m", "H_over_dp", "H_gauge_m", "H_rel_error", "L_phases_m", "L_fenton_m",
         "L_rel_error", "Kr", "decay_per_wavelength", "u_crest_nrmse", "u_trough_nrmse",
         "u_mean_nrmse", "mean_level_m", "window_s", "particles", "wall_s",
         "wall_s_per_simulated_s", "particle_steps_per_s"]]
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
with open(snakemake.output.md, "w") as fh:  # noqa: F821
    fh.write("Wave runs against Fenton stream-function theory (theory, not measurement)\n\n")
    fh.write(df.to_markdown(index=False, floatfmt=".4g"))
