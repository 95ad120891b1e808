"""sph.analysis.disorder: the kernel sum and the zero-order gradient residue of the interior
fluid, from particle snapshots."""
import json

import numpy as np
import pytest
import xarray as xr

from sph.analysis.disorder import particle_disorder

DP, H_OVER_DP = 0.02, 2.5


def _snapshots(jitter, n_t=2, seed=1):
    xs, zs = np.meshgrid(np.arange(0.5, 50) * DP, np.arange(0.5, 15) * DP)   # 1.0 m x 0.3 m
    x0, z0 = xs.ravel(), zs.ravel()
    rng = np.random.default_rng(seed)
    x = np.stack([x0 + jitter * DP * rng.uniform(-1, 1, x0.size) for _ in range(n_t)], axis=1)
    z = np.stack([z0 + jitter * DP * rng.uniform(-1, 1, z0.size) for _ in range(n_t)], axis=1)
    cfg = {"resolution": {"dp": DP}, "physics": {"h_over_dp": H_OVER_DP, "rho0": 1000.0}}
    return xr.Dataset(
        {"x": (("particle", "time"), x), "z": (("particle", "time"), z),
         "rho": (("particle", "time"), np.full_like(x, 1000.0)),
         "kind": (("particle", "time"), np.zeros(x.shape, dtype=np.int8))},
        coords={"time": np.arange(n_t, dtype=float)},
        attrs={"scene_config_json": json.dumps(cfg)})


def test_a_lattice_has_no_residue_and_a_kernel_sum_near_one():
    rows = particle_disorder(_snapshots(0.0), 0.0, 1.0, [0.2, 0.5, 0.8])
    # 15 columns a bin; the rows at z = 0.11-0.17 m, more than 2h from the bed and the top
    assert [r["n"] for r in rows] == [2 * 15 * 4, 2 * 15 * 4]
    for r in rows:
        assert r["residue_rms"] < 1e-12
        assert r["C_std"] < 1e-12
        assert abs(r["C_mean"] - 1.0) < 2e-3


def test_jitter_raises_the_residue_with_its_size():
    small = particle_disorder(_snapshots(0.1), 0.0, 1.0, [0.2, 0.8])[0]
    large = particle_disorder(_snapshots(0.2), 0.0, 1.0, [0.2, 0.8])[0]
    assert 1e-3 < small["residue_rms"] < large["residue_rms"]
    # the residue is linear in a small displacement
    assert large["residue_rms"] / small["residue_rms"] == pytest.approx(2.0, rel=0.1)
    assert large["C_std"] > small["C_std"] > 1e-4


def test_no_snapshot_in_the_window_is_refused():
    with pytest.raises(ValueError, match="no snapshot"):
        particle_disorder(_snapshots(0.0), 5.0, 6.0, [0.2, 0.8])


def test_the_kernel_is_the_engines():
    from sph.analysis.disorder import _kernel
    from sph.core.kernel import alpha_d, wendland_f, wendland_w
    h = 0.025
    q = np.linspace(0.0, 1.999, 41)
    W, F = _kernel(q, h, alpha_d(h))
    np.testing.assert_allclose(W, [wendland_w(v, alpha_d(h)) for v in q], rtol=1e-14, atol=0)
    np.testing.assert_allclose(F, [wendland_f(v, alpha_d(h), h) for v in q], rtol=1e-14, atol=0)
