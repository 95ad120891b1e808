"""Issue 4, criterion 3: does a long current-alone run stay steady?

    python docs/validation/session14_2026-12-16/criterion3.py RUN [WINDOW_S]

From RUN/probes.nc: per window of WINDOW_S seconds (default 10) after the current's ramp
and 5 s more, the profile NRMSE at the nine probes at 3L against U, the depth mean, the top
probe, the largest mean |w| / U and the mean eta at 3L; and the drift, a straight-line fit
to the 1 s means of the depth-mean velocity and of the top probe over the same span.
From RUN/particles.nc (snapshots): near each opening (its columns and 0.2 m either side,
0 < z < d) the fluid particle count, the mean nearest-neighbour distance over dp, the kernel
sum C = sum_j (m / rho_j) W_ij of the fluid there, and the smallest density over rho0; with
their change from the first snapshot after the ramp to the last.
"""
import json
import sys

import numpy as np
import xarray as xr
from scipy.spatial import cKDTree

sys.path.insert(0, ".")
from sph.analysis.current import current_metrics, profile_ids  # noqa: E402

run = sys.argv[1]
width = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
ds = xr.open_dataset(f"{run}/probes.nc")
cfg = json.loads(ds.attrs["scene_config_json"])
U = cfg["parts"]["current"]["U"]
d = cfg["fluid"]["depth"]
t0 = float(ds.attrs["current_t0"])
t = ds["time"].values
t_end = float(t[-1])
ids = profile_ids(ds)
ids = sorted(ids, key=lambda i: float(ds["probe_z"].sel(probe=i)))
UP = ds["u"].sel(probe=ids).values  # (time, probe), bottom to top
start = t0 + 5.0
print(f"{run}: t0 = {t0:.3g} s, t_end = {t_end:.4g} s, U = {U:g} m/s")
edges = [start]
while edges[-1] + width <= t_end + 1e-6:
    edges.append(edges[-1] + width)
if t_end - edges[-1] > 1.0:
    edges.append(t_end)
print("| window [s] | NRMSE | depth mean | top probe [cm/s] | max mean |w|/U | mean eta 3L [mm] |")
print("|---|---:|---:|---:|---:|---:|")
for a, b in zip(edges[:-1], edges[1:]):
    m = current_metrics(ds, U, d, (a, b))
    sel = (t >= a) & (t <= b)
    u = UP[sel].mean(axis=0)
    print(f"| {a:.2f}-{b:.2f} | {100 * m['u_mean_nrmse']:.2f} % "
          f"| {100 * m['u_depth_mean_rel_error']:+.2f} % | {100 * u[-1]:.2f} "
          f"| {100 * m['w_mean_max_over_U']:.2f} % | {1e3 * m['eta_3L_mean_m']:+.2f} |")
# drift: straight line through the 1 s means
sel = t >= start
k = max(1, int(round(1.0 / (t[1] - t[0]))))
n = sel.sum() // k
tt = t[sel][: n * k].reshape(n, k).mean(axis=1)
uu = UP[sel][: n * k]
dm = uu.mean(axis=1).reshape(n, k).mean(axis=1)
top = uu[:, -1].reshape(n, k).mean(axis=1)
for name, y in (("depth mean", dm), ("top probe", top)):
    c = np.polyfit(tt, y, 1)
    res = y - np.polyval(c, tt)
    print(f"drift of the {name} over {tt[0]:.1f}-{tt[-1]:.1f} s: {100 * c[0] * 10:+.3f} cm/s per 10 s "
          f"({100 * c[0] * 10 / abs(U):+.2f} % of U per 10 s); mean {100 * y.mean():.3f} cm/s, "
          f"scatter about the line {100 * res.std():.3f} cm/s")
# the particles near the openings
try:
    ps = xr.open_dataset(f"{run}/particles.nc")
except FileNotFoundError:
    sys.exit(0)
dp = cfg["resolution"]["dp"]
h = cfg["physics"]["h_over_dp"] * dp
rho0 = cfg["physics"].get("rho0", 1000.0)
mass = rho0 * dp * dp
ad = 7.0 / (4 * np.pi * h * h)
W = round(cfg["parts"]["current"]["D"] / np.sin(np.radians(cfg["parts"]["current"]["theta_deg"])) / dp) * dp
boxes = {"inlet": float(ds.attrs["current_x_inlet"]), "outlet": float(ds.attrs["current_x_outlet"])}
T = ps["time"].values
X, Z, R, K = ps["x"].values, ps["z"].values, ps["rho"].values, ps["kind"].values
rows = {name: [] for name in boxes}
for j, tj in enumerate(T):
    x, z, r, kk = X[:, j], Z[:, j], R[:, j], K[:, j]
    ok = np.isfinite(x)
    tree = cKDTree(np.c_[x[ok], z[ok]])
    xo, zo, ro = x[ok], z[ok], r[ok]
    fl = kk[ok] == 0
    for name, xb in boxes.items():
        s = fl & (xo >= xb - 0.2) & (xo <= xb + W + 0.2) & (zo > 0) & (zo < d)
        idx = np.nonzero(s)[0]
        dist, _ = tree.query(np.c_[xo[idx], zo[idx]], k=2)
        C = np.empty(len(idx))
        for a, js in enumerate(tree.query_ball_point(np.c_[xo[idx], zo[idx]], 2 * h)):
            js = np.asarray(js)
            q = np.hypot(xo[idx[a]] - xo[js], zo[idx[a]] - zo[js]) / h
            C[a] = (mass / ro[js] * ad * (1 - q / 2) ** 4 * (2 * q + 1)).sum()
        interior = zo[idx] < d - 2 * h
        rows[name].append((tj, len(idx), dist[:, 1].mean() / dp, C[interior].mean(),
                           ro[idx].min() / rho0))
print("\nnear the openings (fluid within 0.2 m of each opening, 0 < z < d; C over the fluid "
      "more than 2h below the still level)")
print("| opening | t [s] | fluid particles | mean nearest distance / dp | mean C | min rho/rho0 |")
print("|---|---:|---:|---:|---:|---:|")
for name, rr in rows.items():
    for tj, n_, nn, C, rmin in rr:
        print(f"| {name} | {tj:.1f} | {n_} | {nn:.4f} | {C:.4f} | {rmin:.4f} |")
    after = [r_ for r_ in rr if r_[0] >= t0]
    if len(after) >= 2:
        a, b = after[0], after[-1]
        print(f"| {name}: change {a[0]:.0f} -> {b[0]:.0f} s | | {b[1] - a[1]:+d} "
              f"({100 * (b[1] - a[1]) / a[1]:+.2f} %) | {b[2] - a[2]:+.4f} | {b[3] - a[3]:+.4f} | |")
