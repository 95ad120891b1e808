"""The wave height along the tank over its target, with the factors of H at 3L, and the current
the waves ride on, from a wave run's metrics (sph/analysis/along.py)."""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sph.analysis.along import theory_curve  # noqa: E402


def main(metrics_json, out_png):
    m = json.load(open(metrics_json))
    a = m["along"]
    H = m["H_target_m"]
    g = [r for r in a["gauges"] if r["x"] <= 6.5]
    x = np.array([r["x"] for r in g])
    fig, axs = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True,
                            gridspec_kw={"height_ratios": [2, 1]})
    ax = axs[0]
    ax.plot(x, np.array([r["H1"] for r in g]) / H, "o", ms=4, mfc="none",
            label="SPH: first-harmonic height at the gauge")
    Hi = np.array([r["H_incident"] for r in g], float)
    ax.plot([r["x_incident"] for r in g], Hi / H, "s-", ms=3, lw=0.8,
            label="SPH: incident height, three-gauge split (at the middle gauge)")
    xs = a["x_still_m"]
    ax.axhline(m["H_linear_for_stroke_m"] / H, color="0.4", ls=":",
               label=f"theory: linear piston law for the stroke driven "
                     f"({m['stroke_m'] * 1000:.1f} mm)")
    if np.isfinite(m.get("paddle_H_m", np.nan)) and abs(m["paddle_H_m"] / H - 1) > 1e-6:
        ax.axhline(m["paddle_H_m"] / H, color="C3", ls="-.", lw=0.8,
                   label="the paddle law's still-water height (wave action from H_target)")
    ax.axvspan(xs[0], xs[1], color="0.9", zorder=0, label="still-water gauges (the paddle's height)")
    st = a["stations"]
    omega = 2 * math.pi / float(m.get("T_s", 1.0))
    d = float(m.get("depth_m", 0.3))
    if st:
        sx = np.array([s["x"] for s in st])
        sU = np.array([s["U_weighted"] for s in st])
        xt = np.linspace(x.min(), min(x.max(), 4.5), 200)
        Ht = theory_curve(xt, st, m["H_still_m"], m.get("U_still_weighted_m_s", 0.0), omega, d)
        ax.plot(xt, Ht / H, "k-",
                label="theory: wave action from the measured still height, measured local "
                      "current (no decay)")
    ax.axhline(1.0, color="k", lw=0.6)
    ax.axvline(4.119, color="k", ls="--", lw=0.6)
    txt = [f"H at 3L {m['H_rel_error'] * 100:+.2f} %",
           f"paddle: H_still {m['H_still_rel_error'] * 100:+.2f} % against linear for its stroke, "
           f"stroke {m['stroke_rel_to_law'] * 100:+.2f} % against the law"]
    if "growth_onto_current" in m:
        txt.append(f"onto the current {m['growth_onto_current'] * 100:+.2f} % "
                   f"(wave action {m['growth_theory'] * 100:+.2f} %, over an abrupt step "
                   f"{m['growth_theory_abrupt_step'] * 100:+.2f} %)")
        txt.append(f"decay on the current {m['decay_on_current_per_wavelength'] * 100:.2f} % "
                   f"a wavelength")
    else:
        txt.append(f"decay {m['decay_per_wavelength'] * 100:.2f} % a wavelength")
    ax.text(0.01, 0.97, "\n".join(txt), transform=ax.transAxes, ha="left", va="top",
            fontsize=7, bbox={"fc": "w", "ec": "0.7"})
    ax.set_ylabel("H / H_target")
    ax.set_title(f"{m['run']}: dp = {m['dp_m']:g} m, H_target = {H * 100:.2f} cm (SPH and theory)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo - 0.45 * (hi - lo), hi + 0.35 * (hi - lo))
    ax.legend(fontsize=6.5, loc="lower right")
    ax.grid(alpha=0.3)
    ax = axs[1]
    if st:
        ax.plot(sx, [s["U_depth_mean"] for s in st], "o-", ms=3, label="SPH: depth mean of the time-mean u")
        ax.plot(sx, sU, "s-", ms=3, label="SPH: cosh 2kz-weighted mean (what the waves feel)")
        ax.axhline(m["U_m_s"], color="k", lw=0.6, label=f"target U = {m['U_m_s']:+.2f} m/s")
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no current", transform=ax.transAxes, ha="center")
    ax.set_xlabel("x [m] (3L dashed)")
    ax.set_ylabel("current [m/s]")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)


if __name__ == "__main__" and "snakemake" not in globals():
    main(*sys.argv[1:3])
else:
    sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
    main(snakemake.input.metrics, snakemake.output.png)  # noqa: F821
