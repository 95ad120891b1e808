import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
from sph.analysis.dambreak import front_curve, front_errors, reference  # noqa: E402

A = 0.146
ds = open_dataset(snakemake.input.probes)  # noqa: F821
T, Z = front_curve(ds, A)
ref = reference(snakemake.input.reference)  # noqa: F821
fig, ax = plt.subplots(figsize=(6, 4.2))
ax.plot(T, Z, "-", lw=1.8,
        label=f"SPH (this code), a/dp = {A / ds.attrs['dp_m']:.0f}, h = {ds.attrs['h_m'] / ds.attrs['dp_m']:.2f} dp")
ax.plot(ref["T"], ref["Z"], "ko", mfc="none", label="measured: Koshizuka and Oka (1996)")
ax.fill_between(ref["T"], 0.9 * ref["Z"], 1.1 * ref["Z"], color="0.85", label="measured ±10 %")
ax.plot([0.0, 1.6], [1.0, 4.2], "b:", lw=1.2,
        label="theory: Ritter's frictionless front, Z = 1 + 2T")
ax.axvline(1.5, color="0.4", lw=0.8, ls="--")
ax.text(1.53, 1.15, "criterion: T <= 1.5\nlater: gate and bed friction\nnot modelled "
        "(docs/notes/dam-break-front.md)", fontsize=7, color="0.3")
ax.set_xlim(0, 3.5)
ax.set_ylim(1, 4.2)
ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
ax.set_ylabel(r"$Z = x_{front}/a$")
ax.set_title("Dam break: surge-front position")
ax.legend(loc="upper left", fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=130)  # noqa: F821
front_errors(ds, A, t_max=3.5).to_csv(snakemake.output.csv, index=False)  # noqa: F821
