"""Per-particle drift of rho and of the kernel sum rho_s = sum_j m W_ij between two snapshots,
for fluid particles that are fluid at both times and never renewed, binned by z at the end."""
import sys, json, numpy as np, xarray as xr
from scipy.spatial import cKDTree
run = sys.argv[1]; t0, t1 = [float(t) for t in sys.argv[2].split(',')]; xa, xb = [float(v) for v in sys.argv[3].split(',')]
ds = xr.open_dataset(run + '/particles.nc')
cfg = json.loads(ds.attrs['scene_config_json'])
dp = cfg['resolution']['dp']; h = cfg['physics']['h_over_dp'] * dp
m = 1000.0 * dp * dp; ad = 7.0 / (4 * np.pi * h * h)
T = ds.time.values; X = ds.x.values; Z = ds.z.values; R = ds.rho.values; K = ds.kind.values
def sums(k, idx):
    x, z, r = X[:, k], Z[:, k], R[:, k]
    tree = cKDTree(np.c_[x, z])
    out = np.empty((len(idx), 2))
    for a, js in enumerate(tree.query_ball_point(np.c_[x[idx], z[idx]], 2 * h)):
        js = np.asarray(js); q = np.hypot(x[idx[a]] - x[js], z[idx[a]] - z[js]) / h
        W = ad * (1 - q / 2) ** 4 * (2 * q + 1)
        out[a] = (m * W).sum(), (m / r[js] * W).sum()
    return out
k0, k1 = int(np.argmin(abs(T - t0))), int(np.argmin(abs(T - t1)))
ren = np.isin(K[:, :k1 + 1], [3, 4]).any(axis=1)
idx = np.where((K[:, k0] == 0) & (K[:, k1] == 0) & ~ren & (X[:, k1] >= xa) & (X[:, k1] < xb))[0]
s0, s1 = sums(k0, idx), sums(k1, idx)
print(f'{run}: {len(idx)} never-renewed fluid particles at x = {xa}-{xb} m at t = {T[k1]:g}; change from t = {T[k0]:g}')
print('   z bin       n  d rho   d rho_s  d(rho_s-rho)  phi0-1 e-3  phi1-1 e-3   [kg/m^3]')
for za in np.arange(0.0, 0.30, 0.025):
    s = (Z[idx, k1] >= za) & (Z[idx, k1] < za + 0.025)
    if s.sum() < 5: continue
    dr = R[idx[s], k1] - R[idx[s], k0]; ds_ = s1[s, 0] - s0[s, 0]
    print(f'  {za:.3f}-{za+0.025:.3f} {s.sum():5d} {dr.mean():+7.3f} {ds_.mean():+8.3f} {np.mean(ds_ - dr):+10.3f}   {1e3*np.mean(s0[s,1]-1):+8.2f}   {1e3*np.mean(s1[s,1]-1):+8.2f}')
