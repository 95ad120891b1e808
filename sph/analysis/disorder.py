"""How disordered the particles are, along the tank, from a run's particle snapshots.

For each interior fluid particle (2h above z = 0 and 2h below the local free surface, so
that its kernel is complete), over the snapshots between t0 and t1:

- the kernel sum C_i = sum_j V_j W_ij (self included), V_j = m / rho_j;
- the zero-order gradient residue h |sum_j V_j grad_i W_ij| (h |grad C| of shifting's
  sums, sph/core/shifting.py), which is 0 on a lattice and
  what the pressure sum multiplies by p_i on disordered particles (docs/method.md,
  hydrostatic split).

Every particle within 2h counts as a neighbour, whatever its kind. Binned in x, these say
where the arrangement is worse than in the still reach (docs/notes/wave-current-factors.md).
"""
from __future__ import annotations

import json

import numpy as np
from scipy.spatial import cKDTree

from ..core import kinds
from ..core.kernel import alpha_d


def _kernel(q, h, ad):
    """The engine's Wendland C2 (sph/core/physics.py, kernel_w and kernel_f) on arrays of
    q < 2: W and F, grad_i W_ij = r_ij F."""
    a = 1.0 - q / 2.0
    return ad * a ** 4 * (2.0 * q + 1.0), -5.0 * ad / (h * h) * a ** 3


def snapshot_disorder(x, z, rho, fluid, dp, h, rho0):
    """C and the residue of the interior fluid of one snapshot: (index, C, residue)."""
    ad = alpha_d(h)
    ok = np.isfinite(x) & np.isfinite(z)
    V = np.where(ok, rho0 * dp * dp / np.where(ok, rho, 1.0), 0.0)
    idx = np.flatnonzero(ok)
    pts = np.c_[x[idx], z[idx]]
    pairs = cKDTree(pts).query_pairs(2.0 * h, output_type="ndarray")
    a, b = idx[pairs[:, 0]], idx[pairs[:, 1]]
    dx, dz = x[a] - x[b], z[a] - z[b]
    q = np.hypot(dx, dz) / h
    W, F = _kernel(q, h, ad)
    n = x.size
    C = V * ad + np.bincount(a, V[b] * W, n) + np.bincount(b, V[a] * W, n)
    gx = np.bincount(a, V[b] * F * dx, n) - np.bincount(b, V[a] * F * dx, n)
    gz = np.bincount(a, V[b] * F * dz, n) - np.bincount(b, V[a] * F * dz, n)
    # interior: 2h above z = 0, 2h below the lowest top of the fluid within 2h in x
    fl = np.flatnonzero(ok & fluid)
    col = np.floor((x[fl] - x[fl].min()) / dp).astype(int)
    top = np.full(col.max() + 1, -np.inf)
    np.maximum.at(top, col, z[fl])
    w = max(1, int(round(2.0 * h / dp)))
    padded = np.r_[np.full(w, np.inf), np.where(np.isfinite(top), top, np.inf),
                   np.full(w, np.inf)]
    low = np.min(np.lib.stride_tricks.sliding_window_view(padded, 2 * w + 1), axis=1)
    inside = (z[fl] > 2.0 * h) & (z[fl] < low[col] - 2.0 * h)
    sel = fl[inside]
    return sel, C[sel], h * np.hypot(gx[sel], gz[sel])


def particle_disorder(ds, t0, t1, edges):
    """C and the residue of the interior fluid in the x bins ``edges`` [m], over the
    snapshots of ``ds`` (a run's particles.nc, read with ``sph.analysis.open_dataset``: time
    in simulated seconds) from t0 to t1 [s]: one dict a bin with
    x0, x1, n (particle-snapshots), C_mean, C_std and residue_rms."""
    cfg = json.loads(ds.attrs["scene_config_json"])
    dp = float(cfg["resolution"]["dp"])
    h = float(cfg["physics"]["h_over_dp"]) * dp
    rho0 = float(cfg["physics"]["rho0"])
    edges = np.asarray(edges, dtype=float)
    Cs, Rs, bins = [], [], []
    for it, t in enumerate(np.asarray(ds.time.values, dtype=float)):
        if t < t0 or t > t1:
            continue
        x, z = ds.x.values[:, it], ds.z.values[:, it]
        sel, C, R = snapshot_disorder(x, z, ds.rho.values[:, it], ds.kind.values[:, it] == kinds.FLUID,
                                      dp, h, rho0)
        Cs.append(C)
        Rs.append(R)
        bins.append(np.searchsorted(edges, x[sel], side="right") - 1)
    if not Cs:
        raise ValueError(f"no snapshot between t = {t0:g} and {t1:g} s")
    C, R, b = np.concatenate(Cs), np.concatenate(Rs), np.concatenate(bins)
    out = []
    for i in range(len(edges) - 1):
        m = b == i
        if not m.any():
            continue
        out.append({"x0": float(edges[i]), "x1": float(edges[i + 1]), "n": int(m.sum()),
                    "C_mean": float(C[m].mean()), "C_std": float(C[m].std()),
                    "residue_rms": float(np.sqrt(np.mean(R[m] ** 2)))})
    return out
