import sys, xarray as xr, numpy as np
for d in sys.argv[1:]:
    ds = xr.open_dataset(d + '/probes.nc')
    t = ds['time'].values; m = t > 2.0
    zz = ds['probe_z'].values
    pm = ds['p'].values[m].mean(axis=0)
    eta = ds['eta'].values
    print(d)
    print('  z:', zz)
    print('  p mean (t > 2 s) / rho0 g (d - z):', np.round(pm / (1000 * 9.81 * (0.3 - zz)), 4))
    print('  eta mean over gauges at t<0.5, 2-2.5, t>T-0.5 [mm]:', [round(1e3 * float(eta[sel].mean()), 2) for sel in (t < 0.5, (t > 2) & (t < 2.5), t > t[-1] - 0.5)])
    print('  fluid speed mean max (t > 2 s) %.2e, max %.2e; PE change %.2e' % (float(ds['fluid_speed_mean'].values[m].max()), float(ds['fluid_speed_max'].values[m].max()), float(ds['potential_energy'].values[-1] / ds['potential_energy'].values[0] - 1)))
