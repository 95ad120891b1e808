import sys, json, math, xarray as xr, numpy as np
sys.path.insert(0,'.')
from sph.analysis.waves import wave_metrics, target_height, scene_current
from sph import theory
for r in sys.argv[1:]:
    ds=xr.open_dataset(f'results/runs/{r}/probes.nc')
    cfg=json.loads(ds.attrs['scene_config_json'])
    U=scene_current(cfg); Ht=target_height(cfg,U); T=cfg['parts']['piston']['T']; d=cfg['fluid']['depth']
    m=wave_metrics(ds, Ht, T, d, U)
    print(r, {k:(round(v,5) if isinstance(v,float) else v) for k,v in m.items() if not isinstance(v,(list,dict))})
    for k,v in m.items():
        if isinstance(v,(list,dict)): print('  ',k, str(v)[:600])
    from sph.analysis.waves import gauge_harmonics
    gh=gauge_harmonics(ds, T, d, U)
    print('  gauges', gh if not hasattr(gh,'items') else {k:v for k,v in gh.items()})
