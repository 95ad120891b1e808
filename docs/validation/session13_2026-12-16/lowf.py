import sys, xarray as xr, numpy as np
f=sys.argv[1]; T=float(sys.argv[2]) if len(sys.argv)>2 else 20
ds=xr.open_dataset(f); t=ds.time.values
print(f, ds.attrs.get('current_t0'))
for g in ds.gauge.values:
    y=ds.eta.sel(gauge=g).values; out=[]
    for a in np.arange(0,T,1.0):
        m=(t>=a)&(t<a+1); out.append(f"{y[m].mean()*1000:5.1f}")
    print(f"{g:10s}", ' '.join(out))
if 'paddle_x_mean' in ds:
    y=ds.paddle_x_mean.values; print('paddle_xm ', ' '.join(f"{y[(t>=a)&(t<a+1)].mean()*1000:5.1f}" for a in np.arange(0,T,1.0)))
