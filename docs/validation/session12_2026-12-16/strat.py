"""Is the current's stall a stratification? Map, by x and z bins, the fraction of fluid that has
passed through the buffers (renewed), the kernel sum phi and mean u, at given snapshot times."""
import sys, json, numpy as np, xarray as xr
from scipy.spatial import cKDTree
run = sys.argv[1]; ts = [float(t) for t in sys.argv[2].split(',')]
ds = xr.open_dataset(run + '/particles.nc')
cfg = json.loads(ds.attrs['scene_config_json'])
dp = cfg['resolution']['dp']; h = cfg['physics']['h_over_dp'] * dp
rho0 = cfg['physics'].get('rho0', 1000.0); m = rho0 * dp * dp
ad = 7.0 / (4 * np.pi * h * h)
T = ds.time.values; X = ds.x.values; Z = ds.z.values; U = ds.u.values; R = ds.rho.values; K = ds.kind.values
xe = np.arange(0.5, 7.01, 0.5); ze = np.arange(0.0, 0.301, 0.05)
for t in ts:
    k = int(np.argmin(abs(T - t)))
    ren = (np.isin(K[:, :k + 1], [3, 4])).any(axis=1)
    x, z, r = X[:, k], Z[:, k], R[:, k]
    tree = cKDTree(np.c_[x, z])
    fl = np.where(K[:, k] == 0)[0]
    pairs = tree.query_ball_point(np.c_[x[fl], z[fl]], 2 * h)
    phi = np.empty(len(fl))
    for a, js in enumerate(pairs):
        js = np.asarray(js); q = np.hypot(x[fl[a]] - x[js], z[fl[a]] - z[js]) / h
        W = ad * (1 - q / 2) ** 4 * (2 * q + 1)
        phi[a] = (m / r[js] * W).sum()
    print(f'{run} t = {T[k]:g} s: rows z bins (top first); columns x = {xe[0]}..{xe[-1]} m by 0.5')
    for name, val, fmt in (('renewed %', 100 * ren[fl], '{:5.0f}'), ('phi-1 e-3', 1e3 * (phi - 1), '{:5.1f}'), ('u cm/s', 100 * U[fl, k], '{:5.1f}')):
        print('  ' + name)
        for zb in range(len(ze) - 2, -1, -1):
            row = []
            for xb in range(len(xe) - 1):
                s = (x[fl] >= xe[xb]) & (x[fl] < xe[xb + 1]) & (z[fl] >= ze[zb]) & (z[fl] < ze[zb + 1])
                row.append(fmt.format(val[s].mean()) if s.sum() > 3 else '    .')
            print(f'   z {ze[zb]:.2f}-{ze[zb+1]:.2f} ' + ' '.join(row))
