"""Mean velocity at the nine probes at 3L in 3 s windows, its NRMSE against 0.08 m/s, the
largest mean |w|, and the straightener's series where present.
Usage: python prof.py RUN_DIR [RUN_DIR ...]  (RUN_DIR: a `python -m sph run` output)"""
import sys, numpy as np, xarray as xr
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + "/probes.nc")
    t = ds.time.values
    pids = [str(p) for p in ds.probe.values]; sel = [i for i,p in enumerate(pids) if p.startswith("u_z")]
    u = ds.u.values[:, sel]; w = ds.w.values[:, sel]
    print(d, "t_end", round(float(t[-1]),2))
    for a in range(0, int(t[-1]+1e-6)-2, 3):
        m = (t >= a) & (t < a+3)
        um = np.nanmean(u[m],axis=0)
        extra = f" dev {np.nanmean(ds['straightener_deviation'].values[m]):.4f} on {ds['straightener_on'].values[m].mean():.2f}" if "straightener_deviation" in ds else ""
        print(f"{a:3d} u(z) {' '.join(f'{v:.3f}' for v in um)} nrmse {100*np.sqrt(np.mean((um-0.08)**2))/0.08:4.1f}% wmax {np.abs(np.nanmean(w[m],axis=0)).max():.4f}{extra}")
