import sys, xarray as xr, numpy as np
g=sys.argv[1]; 
for f in sys.argv[2:]:
    ds=xr.open_dataset(f)
    e=ds.eta.sel(gauge=g); t=e.time.values; y=e.values
    out=[]
    for a in np.arange(4,float(e.time[-1])-1,1.0):
        m=(t>=a)&(t<a+1); tt=t[m]; yy=y[m]-y[m].mean()
        A=2*abs((yy*np.exp(-2j*np.pi*tt)).mean())
        out.append(f"{a:.0f}:{2*A*100:.2f}")
    print(f.split('/')[-2], g, ' '.join(out))
