import sys, xarray as xr, numpy as np
for f in sys.argv[1:]:
    ds=xr.open_dataset(f); t=ds.time.values
    for v in ['paddle_u','paddle_eta','paddle_eta_target','paddle_x_mean','paddle_eta_mean']:
        y=ds[v].values; out=[]
        for a in np.arange(0,20,1.0):
            m=(t>=a)&(t<a+1); tt=t[m]; yy=y[m]-y[m].mean()
            A=2*abs((yy*np.exp(-2j*np.pi*tt)).mean())
            out.append(f"{A*1000:.2f}" if 'mean' not in v else f"{y[m].mean()*1000:.1f}")
        print(f.split('/')[-2], v, ' '.join(out))
