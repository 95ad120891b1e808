"""Wave profile at the x = 3L gauge and crest/trough velocity profiles there, against
Stokes 2 and Fenton theory (labelled as theory; Umeyama's measured profiles are not
available unless supplied under data/umeyama2011/measured/)."""
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from sph.analysis import open_dataset  # noqa: E402

from sph import theory  # noqa: E402
from sph.analysis.current import profile_ids  # noqa: E402
from sph.analysis.measured import load_measured  # noqa: E402
from sph.analysis.waves import (gauge_harmonics, phase_profile, scene_current,  # noqa: E402
                                target_height,
                                velocity_stats)


def main(probes, out_png, U=None, gauge="g_3L"):
    ds = open_dataset(probes)
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    U = scene_current(cfg, U)
    H, T, d = target_height(cfg, U), pc["T"], cfg["fluid"]["depth"]
    omega = 2 * math.pi / T
    rows = {r["gauge"]: r for r in gauge_harmonics(ds, T, d, U)}
    g = list(map(str, ds["gauge"].values)).index(gauge)
    t0, t1 = rows[gauge]["t0"], rows[gauge]["t1"]
    x_g = float(ds["gauge_x"].values[g])
    ph, eta = phase_profile(ds["time"].values, ds["eta"].values[:, g], ds["eta"].values[:, g],
                            omega, t0, t1)
    fen = theory.FentonCurrent(H, T, d, U)
    st = theory.Stokes2(H, T, d, U)
    th = np.linspace(0, 2 * math.pi, 200)
    mean = rows[gauge]["mean"]
    eta = eta - mean
    label_sph = (f"SPH (this code), dp = {ds.attrs['dp_m']:g} m, phase-averaged {t0:.1f}-{t1:.1f} s,"
                 f"\nwindow mean {mean * 1000:+.1f} mm removed")
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axs[0]
    ax.plot(ph / (2 * math.pi), eta * 100, "o-", ms=3, label=label_sph)
    ax.plot(th / (2 * math.pi), fen.eta(-th / fen.k, 0.0) * 100, "k-",
            label="theory: Fenton stream function (raschii, N = 12)")
    ax.plot(th / (2 * math.pi), st.eta(-th / st.k, 0.0) * 100, "k--", label="theory: Stokes 2")
    ax.set_xlabel("phase / 2π (0 = crest)")
    ax.set_ylabel("η [cm]")
    ax.set_title(f"Surface elevation at x = {x_g:.3f} m (3L), target H = {H * 100:.2f} cm")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax = axs[1]
    ids = list(map(str, ds["probe"].values))
    cols = [ids.index(p) for p in profile_ids(ds)]
    z = ds["probe_z"].values[cols]
    stats = [velocity_stats(ds["time"].values, ds["u"].values[:, i], ds["eta"].values[:, g],
                            omega, t0, t1) for i in cols]
    uc, ut = fen.crest_trough_u(z)
    sc = st.velocity(0.0, z, 0.0)[0]
    stt = st.velocity(st.L / 2, z, 0.0)[0]
    ax.plot([s["crest"] for s in stats], z, "ro", label="SPH crest")
    ax.plot([s["trough"] for s in stats], z, "bo", label="SPH trough")
    ax.plot([s["mean"] for s in stats], z, "go", label="SPH mean")
    ax.plot(uc, z, "r-", label="theory: Fenton crest")
    ax.plot(ut, z, "b-", label="theory: Fenton trough")
    ax.plot(sc, z, "r--", label="theory: Stokes 2 crest")
    ax.plot(stt, z, "b--", label="theory: Stokes 2 trough")
    ax.axvline(U, color="g", lw=0.8, label=f"current U = {U:+.2f} m/s (target)")
    meas = load_measured(cfg["name"])
    if meas is not None:
        src = Path(meas.attrs["source"]).name
        for col, mk, what in (("u_crest_m_s", "rs", "crest"), ("u_trough_m_s", "bs", "trough"),
                              ("u_mean_m_s", "gs", "mean")):
            if meas[col].notna().any():
                ax.plot(meas[col], meas["z_m"], mk, mfc="none", ms=7,
                        label=f"measured: Umeyama (2011) {what}, user-supplied ({src})")
    ax.set_title("Velocity at x = 3L" + ("" if meas is not None else
                                         "  (no Umeyama measurements supplied)"))
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("z above bed [m]")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)


if __name__ == "__main__" and "snakemake" not in globals():
    main(sys.argv[1], sys.argv[2], *(float(v) for v in sys.argv[3:4]))
elif "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
    main(snakemake.input.probes, snakemake.output.png, snakemake.params.U)  # noqa: F821
