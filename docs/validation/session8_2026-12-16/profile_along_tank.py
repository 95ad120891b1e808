import sys, xarray as xr, numpy as np
ds=xr.open_dataset(sys.argv[1])
t=ds.time.values; idx=np.where(t>=float(sys.argv[2]) if len(sys.argv)>2 else t>=11.9)[0]
x=ds.x.values[:,idx]; z=ds.z.values[:,idx]; u=ds.u.values[:,idx]; w=ds.w.values[:,idx]; k=ds.kind.values[:,idx]
m=(k==0)
zb=np.arange(0,0.331,0.03)
print('times', t[idx])
print('z centres  ', ' '.join(f'{v:5.3f}' for v in 0.5*(zb[1:]+zb[:-1])))
for xc in [0.5,0.8,1.2,1.6,2.0,2.7,3.4,4.12,4.8,5.5,6.2,6.9]:
    mm=m&(np.abs(x-xc)<0.1)
    prof=[]
    for i in range(len(zb)-1):
        s=mm&(z>=zb[i])&(z<zb[i+1])
        prof.append(u[s].mean() if s.sum()>5 else np.nan)
    print(f'{xc:5.2f} u[cm/s]', ' '.join(f'{v*100:5.2f}' for v in prof), f' colmean {u[mm&(z>0)].mean()*100:5.2f}')
