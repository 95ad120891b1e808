import sys, numpy as np, xarray as xr
U = 0.08
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + "/probes.nc")
    t = ds.time.values
    pids = [str(p) for p in ds.probe.values]
    sel = [i for i, p in enumerate(pids) if p.startswith("u_z")]
    u = ds["u"].values[:, sel]
    gids = [str(g) for g in ds.gauge.values]
    eta = ds["eta"].values
    g3 = gids.index("g_3L")
    print(d, "reflections", int(ds["wall_reflections"].values[-1]) if "wall_reflections" in ds else "")
    step = 10 if t[-1] > 30 else 5
    for a in np.arange(0, t[-1] - 1e-6, step):
        m = (t >= a) & (t < a + step)
        um = np.nanmean(u[m], axis=0)
        nrmse = np.sqrt(np.mean((um - U) ** 2)) / U
        print(f"{a:4.0f}-{a+step:3.0f} s: depth-mean {um.mean():.4f} NRMSE {100*nrmse:5.1f} %  "
              f"eta3L {1e3*np.nanmean(eta[m, g3]):+.2f} mm  eta all gauges {' '.join(f'{1e3*v:+.2f}' for v in np.nanmean(eta[m], axis=0))}")
