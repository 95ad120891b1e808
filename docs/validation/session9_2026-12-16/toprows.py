import sys, xarray as xr, numpy as np
run=sys.argv[1]; dpp=float(sys.argv[2]); x0,x1=[float(v) for v in sys.argv[3].split(',')]
d=xr.open_dataset(f'{run}/particles.nc')
for it in range(d.sizes['time']):
    x=d.x[:,it].values; z=d.z[:,it].values; k=d.kind[:,it].values; p=d.p[:,it].values; u=d.u[:,it].values
    m=(k==0)&(x>x0)&(x<x1)
    top=np.sort(z[m])[-5:].mean()
    out=[]
    for j in range(4):
        s=m&(z<=top-j*dpp+dpp/2)&(z>top-(j+1)*dpp+dpp/2)
        out.append('%3d p%5.0f u%5.2f'%(s.sum(),p[s].mean(),100*u[s].mean()))
    print('%5.1f top %.4f | '%(float(d.time[it]),top)+' | '.join(out))
