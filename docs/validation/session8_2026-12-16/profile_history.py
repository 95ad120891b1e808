import sys, xarray as xr, numpy as np
ds=xr.open_dataset(sys.argv[1]); xs=[float(v) for v in sys.argv[2].split(',')]
t=ds.time.values
zb=np.arange(0,0.331,0.03)
print('z centres      ', ' '.join(f'{v:5.3f}' for v in 0.5*(zb[1:]+zb[:-1])))
for xc in xs:
  for j in range(len(t)):
    x=ds.x.values[:,j]; z=ds.z.values[:,j]; u=ds.u.values[:,j]; k=ds.kind.values[:,j]
    mm=(k==0)&(np.abs(x-xc)<0.15)
    prof=[]
    for i in range(len(zb)-1):
        s=mm&(z>=zb[i])&(z<zb[i+1])
        prof.append(u[s].mean() if s.sum()>5 else np.nan)
    print(f'x {xc:4.2f} t {t[j]:4.1f}', ' '.join(f'{v*100:5.2f}' for v in prof))
