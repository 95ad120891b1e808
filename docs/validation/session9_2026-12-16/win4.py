import json, sys, xarray as xr, numpy as np
sys.path.insert(0,'.')
from sph.analysis.current import current_metrics
for r in sys.argv[1:]:
    ds=xr.open_dataset(f'{r}/probes.nc')
    cfg=json.loads(ds.attrs['scene_config_json'])
    U, d = cfg['parts']['current']['U'], cfg['fluid']['depth']  # the run's own, as analyse_current.py
    te=float(ds.time[-1])
    print(r)
    for a in np.arange(4.0, te-1e-6, 4.0):
        m=current_metrics(ds, U, d, window=(a, min(a+4, te)))
        print(f"  {a:4.0f}-{a+4:<4.0f} nrmse {m['u_mean_nrmse']*100:5.2f} %  dm {m['u_depth_mean_rel_error']*100:+5.2f} %  w/U {m['w_mean_max_over_U']*100:4.2f} %  eta {m['eta_3L_mean_m']*1000:+5.2f} mm  u {' '.join(f'{v*100:5.2f}' for v in m['u_m_s'])}")
