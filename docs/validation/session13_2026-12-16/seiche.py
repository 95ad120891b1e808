import sys, xarray as xr, numpy as np
from scipy.optimize import curve_fit
f=sys.argv[1]; g=sys.argv[2] if len(sys.argv)>2 else 'g_0.5m'; a0=float(sys.argv[3]) if len(sys.argv)>3 else 5
ds=xr.open_dataset(f); t=ds.time.values; y=ds.eta.sel(gauge=g).values*1000
# 1 s running mean
k=int(round(1.0/(t[1]-t[0]))); ym=np.convolve(y,np.ones(k)/k,mode='same')
m=(t>a0)&(t<t[-1]-1)
fn=lambda t,A,T,ph,c,tau: A*np.exp(-(t-a0)/tau)*np.cos(2*np.pi*t/T+ph)+c
best=None
for T0 in [9,10,11,12]:
    try:
        p,_=curve_fit(fn,t[m],ym[m],p0=[2,T0,0,0,20],maxfev=20000)
        r=np.sqrt(np.mean((fn(t[m],*p)-ym[m])**2))
        if best is None or r<best[1]: best=(p,r)
    except Exception as e: pass
p,r=best
print(f"{f} {g}: A={abs(p[0]):.2f} mm T={p[1]:.2f} s decay tau={p[4]:.1f} s mean={p[3]:.2f} rms resid={r:.2f}")
