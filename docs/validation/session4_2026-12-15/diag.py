"""Where does the current tank's water go? Per snapshot: tank fluid count, sum m/rho (area by
density), summation density over interior fluid, surface height by column."""
import sys, json
import numpy as np, xarray as xr
from scipy.spatial import cKDTree
ds = xr.open_dataset(sys.argv[1] + "/particles.nc")
cfg = json.loads(ds.attrs["scene_config_json"])
dp = cfg["resolution"]["dp"]; h = cfg["physics"]["h_over_dp"] * dp; rho0 = 1000.0
m = rho0 * dp * dp
ad = 7.0 / (4 * np.pi * h * h)
def W(r):
    q = r / h; a = np.clip(1 - 0.5 * q, 0, None)
    return ad * a**4 * (2 * q + 1)
FLUID = 0
for it in range(ds.sizes["time"]):
    x = ds.x[:, it].values; z = ds.z[:, it].values; rho = ds.rho[:, it].values
    k = ds.kind[:, it].values
    f = k == FLUID
    tree = cKDTree(np.c_[x, z])
    pts = np.c_[x[f], z[f]]
    # interior: fluid with z in 0.06..0.2 and x in 1.5..4.5
    sel = (pts[:, 1] > 0.06) & (pts[:, 1] < 0.18) & (pts[:, 0] > 1.6) & (pts[:, 0] < 4.4)
    idx = tree.query_ball_point(pts[sel], 2 * h)
    rs = np.array([np.sum(m * W(np.hypot(x[j] - p[0], z[j] - p[1]))) for p, j in zip(pts[sel], idx)])
    # surface by columns
    bins = np.arange(0.2, 7.4, 0.2)
    top = []
    for a, b in zip(bins[:-1], bins[1:]):
        c = f & (x >= a) & (x < b)
        top.append(np.sort(z[c])[-3:].mean() if c.sum() > 3 else np.nan)
    top = np.array(top)
    area_rho = np.sum(m / rho[f])
    below = np.sum(f & (z < 0))
    nn = tree.query(pts[sel], k=2)[0][:, 1]
    print(f"t={float(ds.time[it]):5.1f} Nf={f.sum()} area_m/rho={area_rho:.4f} below0={below} "
          f"rho_int={rho[f][sel].mean()/rho0:.4f} sumrho_int={rs.mean()/rho0:.4f} nn/dp={nn.mean()/dp:.3f} "
          f"top(mean 0.2-5.4)={np.nanmean(top[:26])+dp/2:.4f} zmin_f={z[f].min():.4f}")
