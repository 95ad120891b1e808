import sys, xarray as xr, numpy as np
for f in sys.argv[1:]:
    ds=xr.open_dataset(f)
    print(f, 'paddle_H', float(ds.attrs.get('paddle_H',np.nan)))
    for a,b in [(10,14),(14,18),(16,20)]:
        row=[]
        for g in ds.gauge.values:
            e=ds.eta.sel(gauge=g).sel(time=slice(a,b))
            t=e.time.values; y=e.values-e.values.mean()
            c=np.exp(-2j*np.pi*t/1.0)
            A=2*abs((y*c).mean())
            row.append(f"{g}:{2*A*100:.3f}")
        print(f"  {a}-{b}s H1[cm]", ' '.join(row))
