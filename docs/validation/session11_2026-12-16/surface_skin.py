"""Stagnant-cap test (scratch): surface-row particles by x bin over time; do they pile up
downstream and stay at the surface?"""
import sys, json, numpy as np, xarray as xr
run = sys.argv[1]; dp = float(sys.argv[2])
ds = xr.open_dataset(run + '/particles.nc')
cfg = json.loads(ds.attrs['scene_config_json'])
d = cfg['fluid']['depth']; L = cfg['tank']['length']
t = ds['time'].values
X = ds['x'].values; Z = ds['z'].values; U = ds['u'].values; P = ds['p'].values; K = ds['kind'].values
edges = np.arange(0.0, L + 1e-9, 0.5)
print('run', run, 'tank', L, 'm; current', {k: cfg['parts']['current'][k] for k in ('x_upstream', 'x_downstream')} if 'current' in cfg.get('parts', {}) else '')
def top_mask(k):
    x, z, kd = X[:, k], Z[:, k], K[:, k]
    fl = kd == 0
    top = np.zeros(len(x), bool)
    for a, b in zip(edges[:-1], edges[1:]):
        sel = fl & (x >= a) & (x < b)
        if sel.sum() < 20: continue
        zt = np.sort(z[sel])[-10:].mean()
        top |= sel & (z > zt - 0.6 * dp)
    return top
print('top-row particles (within 0.6 dp of the 10 highest) per 0.5 m bin; their mean u [cm/s] and p - rho0 g (zt+dp/2-z) [Pa]')
print('t     ' + ' '.join(f'{a:5.1f}' for a in edges[:-1]))
for k in [int(np.argmin(abs(t - tt))) for tt in (2, 5, 10, 15, 20, 25, 30)]:
    top = top_mask(k)
    cnt, us, ps = [], [], []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = top & (X[:, k] >= a) & (X[:, k] < b)
        cnt.append(sel.sum()); us.append(100 * U[sel, k].mean() if sel.any() else np.nan)
        ps.append(P[sel, k].mean() if sel.any() else np.nan)
    print(f'{t[k]:4.0f} n ' + ' '.join(f'{c:5d}' for c in cnt))
    print(f'     u ' + ' '.join(f'{c:5.1f}' for c in us))
    print(f'     p ' + ' '.join(f'{c:5.0f}' for c in ps))
# persistence: particles in the top row at t=5 s: where are they and are they still on top later?
k5 = int(np.argmin(abs(t - 5)))
print('x quartiles of the top row at 5 s', np.round(np.percentile(X[top_mask(k5), k5], [5, 25, 50, 75, 95]), 2))
top5 = top_mask(k5)
for tt in (10, 15, 20, 25, 30):
    k = int(np.argmin(abs(t - tt)))
    topk = top_mask(k)
    still = top5 & topk
    print(f't={tt}: of {top5.sum()} top-row particles at 5 s, {still.sum()} still in the top row; their x quartiles now',
          np.round(np.percentile(X[top5, k], [5, 25, 50, 75, 95]), 2), ' depth below surface of the others (mean, cm):',
          round(100 * float(np.mean(d - Z[top5 & ~topk, k])), 1) if (top5 & ~topk).any() else None)
