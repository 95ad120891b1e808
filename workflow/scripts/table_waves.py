import json
import sys

import pandas as pd

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.along import less_still_decay, still_decay_by_dp  # noqa: E402

df = pd.DataFrame([json.load(open(f)) for f in snakemake.input])  # noqa: F821
if "U_m_s" not in df:
    df["U_m_s"] = 0.0
# the factors of H at 3L (sph/analysis/along.py): the paddle's height against linear theory
# for the stroke it drove, that stroke against the paddle's law, the change onto the current
# against wave action with the measured current, the decay on the current against the decay
# in still water at the same dp (a run without a current in the same table)
df["decay_still_same_dp"] = df["dp_m"].map(still_decay_by_dp(df.to_dict("records")))
# the change onto the current less the still-water decay between the still gauges and the
# middle of the opening (a third of a wavelength, about 0.4 % at dp = 0.01 m), which is decay,
# not change: the still height carried to the opening by the decay of the same dp
if "still_to_opening_L" in df:
    df["growth_less_still_decay"] = less_still_decay(
        df["growth_onto_current"], df["decay_still_same_dp"], df["still_to_opening_L"])
df = df.reindex(columns=[
    "run", "U_m_s", "dp_m", "H_over_dp", "H_gauge_m", "H_rel_error", "L_phases_m", "L_fenton_m",
    "L_rel_error", "Kr", "decay_per_wavelength", "H_gauge_max_rel_error_05L_3L",
    "u_crest_nrmse", "u_trough_nrmse",
    "u_mean_nrmse", "mean_level_m", "window_s",
    "H_still_rel_error", "stroke_rel_to_law", "growth_onto_current",
    "still_to_opening_L", "growth_less_still_decay", "growth_theory",
    "growth_theory_abrupt_step", "outlet_kinetic_share", "growth_theory_less_outlet",
    "Kr_before_opening", "Kr_theory_transition",
    "U_weighted_m_s", "decay_on_current_per_wavelength", "decay_still_same_dp",
    "particles", "wall_s", "wall_s_per_simulated_s", "particle_steps_per_s"])
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
with open(snakemake.output.md, "w") as fh:  # noqa: F821
    fh.write("Wave runs against Fenton stream-function theory (theory, not measurement)\n\n")
    fh.write(df.to_markdown(index=False, floatfmt=".4g"))
