import json, sys, xarray as xr, numpy as np
sys.path.insert(0,'.')
from sph.analysis.current import current_metrics, default_window
for r in sys.argv[1:]:
    ds=xr.open_dataset(f'results/runs/{r}/probes.nc')
    cfg=json.loads(ds.attrs['scene_config_json'])
    U, d, L = cfg['parts']['current']['U'], cfg['fluid']['depth'], cfg['tank']['length']
    t0, te = float(ds.attrs['current_t0']), float(ds.time[-1])
    # the default window (5 s after the ramp), and one seiche period 2 L_tank / sqrt(g d) after it
    for w in [(t0 + 5.0, te), (t0 + 2 * L / (cfg['physics']['g'] * d) ** 0.5, te)]:
        m=current_metrics(ds, U, d, window=w)
        print(f"{r:28s} window {m['window_s']:12s} nrmse {m['u_mean_nrmse']*100:5.2f} %  depth-mean {m['u_depth_mean_rel_error']*100:+5.2f} %  w/U {m['w_mean_max_over_U']*100:4.2f} %  eta {m['eta_3L_mean_m']*1000:+5.2f} mm  drift/10s {m['depth_mean_drift_per_10s']*100:+5.2f} %  u {' '.join(f'{v*100:.2f}' for v in m['u_m_s'])}")
