"""Packing relaxation (``physics.packing_tau`` > 0; off by default): the kernels behind
``Simulation.relax_packing``.

Why (docs/method.md, packing relaxation): continuity keeps rho_i - sum_j m W_ij of a particle
constant only up to the density diffusion and the time integration; over tens of seconds
the particles' packing drifts away from what their density says (dp = 0.02 m, 25 s: the
kernel sum moved 4.6 kg/m^3 against the density with the diffusion off). The fluid that
comes out of the inlet is packed differently from the fluid that was in the tank. The
sum form of the pressure gradient then adds -2 (p_i / rho_i) grad C, with
C = sum_j (m / rho_j) W_ij, a push that grows with the hydrostatic pressure: a horizontal
gradient of C acts as a horizontal density gradient of 2 grad C. The current stratifies,
the bed outlet withdraws the lower layer and the surface stops.

``concentration`` gives C of every fluid particle (every kind counts in the sum).
``interior_flags`` marks the fluid particles with no particle of C under a threshold within
2h, that is, clear of the truncated kernels of the free surface.
"""
from __future__ import annotations

from .._numba import njit_parallel, prange
from .neighbours import cell_window, column_slice, column_wrap
from .rates import kernel_sums

_FLUID = 0


@njit_parallel
def concentration(x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, c):
    """Kernel sum C = sum_j (m / rho_j) W_ij of every fluid particle, self included (C = 2
    for the other kinds, which are never relaxed)."""
    for i in prange(x.shape[0]):
        if kind[i] != _FLUID:
            c[i] = 2.0
            continue
        c[i] = mass * kernel_sums(i, x, z, rho, cell, cell_start, nx, nz, period, h, alpha_d)[1]


@njit_parallel
def interior_flags(x, z, kind, cell, cell_start, nx, nz, period, h, c, c_surface, flag):
    """flag[i] = 1 for a fluid particle with no particle of kernel sum under c_surface within
    2h (itself included), else 0."""
    n = x.shape[0]
    r2max = 4.0 * h * h
    for i in prange(n):
        flag[i] = 0
        if kind[i] != _FLUID or c[i] < c_surface:
            continue
        ok = 1
        xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
        for rx in range(xa, xb + 1):
            col, sh = column_wrap(rx, nx, period)
            xs = x[i] - sh   # the receiver seen from this column's images
            j0, j1 = column_slice(cell_start, col, za, zb, nz)
            for j in range(j0, j1):
                if c[j] >= c_surface:
                    continue
                dx = xs - x[j]
                dz = z[i] - z[j]
                if dx * dx + dz * dz < r2max:
                    ok = 0
                    break
            if ok == 0:
                break
        flag[i] = ok
