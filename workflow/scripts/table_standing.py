"""The standing-wave table and figure (docs/method.md, the standing-wave instrument).

One row per run: the scheme it belongs to (``scheme`` in the config; the scene's own by
default), its term of the decay budget (``term``; ``scheme`` for the scheme's own rows), the
overrides it makes, dp, the period against linear dispersion, the
mode's decay per period (velocity projection and surface projection) against theory for the
viscosity the run has, and the mode's share of the kinetic energy at the last peak. For each
scheme the Markdown adds the decay's observed order in dp over its own rows and, where a
spacing has basins of several lengths, the walls' share: decay(n) = interior + walls / n for
a basin n wavelengths long, fitted by least squares.
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402
from sph.analysis.standing import envelope, standing_metrics  # noqa: E402

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
rows = []
envs = {}
cfgs = {}
r_wavelength = {}
SCENE_SCHEME = "the scene's"
for run, scheme, term, sets, p, sj in zip(
        snakemake.params.runs, snakemake.params.schemes, snakemake.params.terms,  # noqa: F821
        snakemake.params.sets, snakemake.input.probes, snakemake.input.summaries):  # noqa: F821
    ds = open_dataset(p)
    s = json.load(open(sj))
    cfg = json.loads(ds.attrs["scene_config_json"])
    m = standing_metrics(ds)
    n_wl = cfg["tank"]["length"] / float(ds.attrs["standing_wave_wavelength"])
    cfgs[run] = cfg
    r_wavelength[run] = float(ds.attrs["standing_wave_wavelength"])
    rows.append({
        "run": run, "scheme": scheme, "term": term, "change": " ".join(sets) or "(the scene's scheme)",
        "dp_m": s["dp_m"], "h_over_dp": cfg["physics"]["h_over_dp"],
        "wavelengths": round(n_wl), "T_s": m["T_s"], "T_linear_s": m["T_linear_s"],
        "period_error": m["period_error"], "decay_per_period": m["decay_per_period"],
        "surface_decay_per_period": m["surface_decay_per_period"],
        "theory_decay_per_period": m["theory_decay_per_period"], "nu_m2_s": m["nu_m2_s"],
        "mode_share_last": m["mode_share_last"], "last_peak_over_a": m["last_peak_over_a"],
        "t_end_s": m["t_end_s"], "particles": s["particles"], "steps": s["steps"],
        "wall_s": s["wall_seconds"], "threads": s["threads"],
    })
    envs[run] = (envelope(ds), m, s["dp_m"], term)
df = pd.DataFrame(rows)
# the scene's scheme first, then the others in the config's order; in each, its own rows
# coarse to fine, then its budget's
order = {k: i for i, k in enumerate(dict.fromkeys([SCENE_SCHEME] + list(df.scheme)))}
df["_scheme"] = df.scheme.map(order)
df["_first"] = df.term != "scheme"
df = df.sort_values(["_scheme", "_first", "term", "dp_m", "run"],
                    ascending=[True, True, True, False, True])
df = df.drop(columns=["_scheme", "_first"])
df.to_csv(snakemake.output.csv, index=False)  # noqa: F821



def pct(v, nd=2):
    return "" if not math.isfinite(v) else f"{100 * v:.{nd}f}"


lines = ["The standing wave (SPH runs of this code against linear theory; no measurement). "
         "Decay per period of the mode's velocity projection; theory is 2 nu k^2 for the "
         "viscosity the run has (alpha h c0 / 8), zero when inviscid.", "",
         "| run | scheme | term | change | dp [m] | basin [L] | period − linear [%] "
         "| decay per period [%] | surface's [%] | theory [%] | mode's share of KE at the end "
         "| wall [s] |",
         "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
for _, r in df.iterrows():
    lines.append(f"| `{r.run}` | {r.scheme} | {r.term} | `{r.change}` | {r.dp_m:g} | "
                 f"{r.wavelengths} | "
                 f"{pct(r.period_error)} | {pct(r.decay_per_period, 3)} | "
                 f"{pct(r.surface_decay_per_period, 3)} | {pct(r.theory_decay_per_period, 3)} | "
                 f"{r.mode_share_last:.3f} | {r.wall_s:.0f} |")
lines.append("")
for scheme in order:
    own = df[(df.scheme == scheme) & (df.term == "scheme")].sort_values("dp_m", ascending=False)
    name = "The scene's scheme" if scheme == SCENE_SCHEME else f"The scheme with {scheme}"
    own1 = own[own.wavelengths == 1]
    if len(own1) >= 2:
        ex = (own1.decay_per_period - own1.theory_decay_per_period).to_numpy()
        dps = own1.dp_m.to_numpy()
        ok = ex > 0
        if ok.sum() >= 2:
            p = np.polyfit(np.log(dps[ok]), np.log(ex[ok]), 1)[0]
            lines.append(f"{name}: decay less theory against dp, basin of one wavelength "
                         f"({', '.join(f'{d:g}' for d in dps)} m): "
                         f"{', '.join(pct(e, 3) for e in ex)} % a period, observed order "
                         f"{p:.2f} (least squares of log excess on log dp).")
            lines.append("")
    walls = df[(df.scheme == scheme) & ((df.term == "scheme") | (
        (df.term == "walls") & df.change.str.contains("tank.length")))]
    interior = []
    for dp, g in walls.groupby("dp_m"):
        if g.wavelengths.nunique() >= 2:
            A = np.stack([np.ones(len(g)), 1.0 / g.wavelengths.to_numpy(float)], axis=1)
            (d_in, d_wall), *_ = np.linalg.lstsq(A, g.decay_per_period.to_numpy(), rcond=None)
            (t_in, t_wall), *_ = np.linalg.lstsq(A, g.period_error.to_numpy(), rcond=None)
            theory = float(g.theory_decay_per_period.iloc[0])
            interior.append((dp, d_in, theory))
            lines.append(f"{name}, walls at dp = {dp:g} m, basins of "
                         f"{', '.join(str(n) for n in sorted(g.wavelengths))} wavelengths: decay "
                         f"per period = {pct(d_in, 3)} % (interior) + {pct(d_wall, 3)} % / n (the "
                         f"walls of a basin n wavelengths long); period − linear = "
                         f"{pct(t_in)} % + {pct(t_wall)} % / n; theory {pct(theory, 3)} %.")
            lines.append("")
    if len(interior) >= 2:
        dps = np.array([d for d, _, _ in interior])
        ex = np.array([i - t for _, i, t in interior])
        if np.all(ex > 0):
            p = np.polyfit(np.log(dps), np.log(ex), 1)[0]
            lines.append(f"{name}: the interior's decay less theory against dp "
                         f"({', '.join(f'{d:g}' for d in dps)} m): "
                         f"{', '.join(pct(e, 3) for e in ex)} % a period, observed order "
                         f"{p:.2f}.")
            lines.append("")
# the hydrostatic residue's test: each scheme's decay against the depth at the fixed
# wavelength and against the amplitude, with the ratio of the hydrostatic pressure at the
# bed to the wave's dynamic pressure there, rho g d / (rho g a / cosh kd)
for scheme in order:
    mine = df[df.scheme == scheme]
    name = "The scene's scheme" if scheme == SCENE_SCHEME else f"The scheme with {scheme}"
    for key, label in (("depth", "depth"), ("amplitude", "amplitude")):
        var = mine[mine.term.str.startswith(key)]
        if var.empty:
            continue
        base = mine[(mine.term == "scheme") & mine.dp_m.isin(var.dp_m.unique())]
        rows_ = pd.concat([base, var])
        out = []
        for _, r in rows_.iterrows():
            cfg_r = cfgs[r.run]
            d = cfg_r["fluid"]["depth"]
            a = cfg_r["parts"]["standing_wave"]["amplitude"]
            kw = 2 * math.pi / r_wavelength[r.run]
            ratio = d * math.cosh(kw * d) / a
            out.append((d if key == "depth" else a, r.decay_per_period,
                        r.theory_decay_per_period, ratio))
        out.sort()
        unit = "d" if key == "depth" else "a"
        lines.append(f"{name}, the residue against the {label} (dp = "
                     f"{', '.join(f'{v:g}' for v in sorted(rows_.dp_m.unique()))} m): "
                     + "; ".join(f"{unit} = {v:g} m: {pct(dec, 3)} % a period (theory "
                                 f"{pct(th, 3)} %), hydrostatic over dynamic pressure at the "
                                 f"bed {q:.0f}" for v, dec, th, q in out) + ".")
        lines.append("")
with open(snakemake.output.md, "w") as fh:  # noqa: F821
    fh.write("\n".join(lines))

fig, axs = plt.subplots(1, 2, figsize=(12, 4.5))
ax = axs[0]
own_rows = df[(df.term == "scheme") & (df.wavelengths == 1)].sort_values(
    "dp_m", ascending=False)
markers = {k: "osd^v<>ph*XPD8"[i % 14] for i, k in enumerate(order)}   # one a scheme, however many
dp_colour = {d: c for d, c in zip(sorted(df.dp_m.unique(), reverse=True),
                                  ["C0", "C1", "C2", "C3", "C4"])}
for _, r in own_rows.iterrows():
    (t, a), m, dp, _ = envs[r.run]
    T = m["T_linear_s"]
    ax.plot(t / T, a, marker=markers[r.scheme], ls="-", ms=3, lw=1, color=dp_colour[dp],
            label=f"SPH, {r.scheme} scheme, dp = {dp:g} m")
    if r.scheme == SCENE_SCHEME:
        sig = -math.log(1.0 - m["theory_decay_per_period"]) / T
        tt = np.linspace(0, t.max(), 50)
        ax.plot(tt / T, np.exp(-sig * tt), "--", color=dp_colour[dp], lw=0.8,
                label=f"theory, ν of dp = {dp:g} m")
ax.axhline(1.0, color="k", lw=0.5)
ax.set_xlabel("t / T (linear)")
ax.set_ylabel("|A| peaks / a (velocity projection on the mode)")
ax.set_title("The standing wave, one wavelength: envelope against theory")
ax.grid(alpha=0.3)
ax.legend(fontsize=7)
ax = axs[1]
labels, vals, cols = [], [], []
for _, r in df.iterrows():
    labels.append(f"{r.run}: {r.scheme}, {r.term}")
    vals.append(100 * r.decay_per_period)
    cols.append(dp_colour[r.dp_m])
y = np.arange(len(labels))
ax.barh(y, vals, color=cols)
ax.set_yticks(y, labels, fontsize=7)
ax.invert_yaxis()
ax.set_xlabel("decay per period [%] (SPH); colour: dp")
ax.set_title("The decay budget: one term at a time")
ax.grid(alpha=0.3, axis="x")
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=120)  # noqa: F821
