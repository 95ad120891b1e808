set -e
cd "$(git rev-parse --show-toplevel)"
for sc in current_alone wave_alone; do
  .venv/bin/python -m sph run config/scenes/$sc.yaml --out /tmp/sh_$1_$sc --dp 0.02 --t-end 0.15 --threads 2 --checkpoint-every 0 --snapshot-every 0.15 --set physics.shepard_every=30 > /dev/null 2>&1
  .venv/bin/python -c "
import xarray as xr, hashlib, sys
h = hashlib.sha256()
for f in ('probes.nc', 'particles.nc'):
    ds = xr.open_dataset('/tmp/sh_$1_$sc/' + f)
    for v in sorted(ds.data_vars): h.update(ds[v].values.tobytes())
print('$sc', h.hexdigest()[:16])"
done
