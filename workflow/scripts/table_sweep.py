"""theta x D sweep of the current generator: table and maps (current alone: NRMSE of the mean
profile at 3L and depth-mean error; waves following: height and wavelength errors)."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
rows = []
for f in snakemake.input.metrics:  # noqa: F821
    x = json.load(open(f))
    p = f.split("/")[-1]
    if p.startswith("current_"):
        rows.append({"run": x["run"], "scene": "current_alone", "theta_deg": x["theta_deg"],
                     "D_m": x["D_m"], "u_mean_nrmse": x["u_mean_nrmse"],
                     "u_depth_mean_rel_error": x["u_depth_mean_rel_error"],
                     "fluid_rho_min_over_rho0": x["fluid_rho_min_over_rho0"],
                     "wall_s": x["wall_s"]})
    else:
        rows.append({"run": x["run"], "scene": "wave_following_current",
                     "theta_deg": x.get("theta_deg"), "D_m": x.get("D_m"),
                     "H_rel_error": x["H_rel_error"], "L_rel_error": x["L_rel_error"],
                     "Kr": x["Kr"], "u_crest_nrmse": x["u_crest_nrmse"], "wall_s": x["wall_s"]})
df = pd.DataFrame(rows).sort_values(["scene", "theta_deg", "D_m"])
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821
with open(snakemake.output.md, "w") as fh:  # noqa: F821
    fh.write("theta x D sweep of the current generator (SPH against the target U / Fenton)\n\n")
    fh.write(df.to_markdown(index=False, floatfmt=".4g"))
panels = [("current_alone", "u_mean_nrmse", "current alone: NRMSE of mean u at 3L vs U"),
          ("current_alone", "u_depth_mean_rel_error", "current alone: depth-mean u / U − 1"),
          ("wave_following_current", "H_rel_error", "following: H at 3L / target − 1"),
          ("wave_following_current", "L_rel_error", "following: L / L_Fenton − 1")]
fig, axs = plt.subplots(1, 4, figsize=(18, 4))
for ax, (scene, key, title) in zip(axs, panels):
    d = df[df.scene == scene]
    if not len(d) or key not in d:
        ax.set_visible(False)
        continue
    th = sorted(d.theta_deg.unique())
    Ds = sorted(d.D_m.unique())
    M = np.full((len(th), len(Ds)), np.nan)
    for _, r in d.iterrows():
        M[th.index(r.theta_deg), Ds.index(r.D_m)] = r[key]
    im = ax.imshow(M, origin="lower", cmap="coolwarm", aspect="auto")
    for i in range(len(th)):
        for j in range(len(Ds)):
            ax.text(j, i, f"{M[i, j]:+.3f}", ha="center", va="center", fontsize=8)
    ax.set_xticks(range(len(Ds)), [f"{v:g}" for v in Ds])
    ax.set_yticks(range(len(th)), [f"{v:g}" for v in th])
    ax.set_xlabel("D [m]")
    ax.set_ylabel("θ [deg]")
    ax.set_title(title, fontsize=8)
    fig.colorbar(im, ax=ax)
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=120)  # noqa: F821
