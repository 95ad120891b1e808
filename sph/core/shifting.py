"""Particle shifting with the delta+-SPH free-surface rule (``physics.shifting`` > 0; off by
default). Experimental (issue 4: the current's surface row that keeps its particles).

Each step, after the cell sort, a fluid particle moves by

    delta r_i = -A h U dt grad C_i,   grad C_i = sum_j (m / rho_j) grad_i W_ij,

(Sun et al. 2017, Comput. Phys. Commun. 215: delta r = -CFL Ma (2h)^2 grad C, that is
A = 4 with U the largest fluid speed of the step), down the gradient of the particle
concentration. Every particle kind counts in C; only fluid moves.

Free surface: a fluid particle whose kernel sum C_i = sum_j (m / rho_j) W_ij is under
``physics.shifting_surface_c`` is a surface particle. A surface particle, and every fluid
particle with a surface particle within 2h, is shifted only along the surface: the
component along the outward normal n = -grad C / |grad C| of the most truncated surface
particle in reach (itself if it is one) is removed. The shift is capped at
``physics.shifting_cap`` h.
"""
from __future__ import annotations

import math

from .._numba import njit_parallel, prange
from .kernel import wendland_f, wendland_w
from .neighbours import cell_window

_FLUID = 0


@njit_parallel
def concentration(x, z, rho, kind, cell, cell_start, nx, nz, h, mass, alpha_d, c, gx, gz):
    """Kernel sum C and its gradient for every fluid particle (C = 2 for the others)."""
    n = x.shape[0]
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    for i in prange(n):
        if kind[i] != _FLUID:
            c[i] = 2.0
            gx[i] = 0.0
            gz[i] = 0.0
            continue
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        xi = x[i]
        zi = z[i]
        s = 0.0
        sx = 0.0
        sz = 0.0
        for rx in range(xa, xb + 1):
            for j in range(cell_start[rx * nz + za], cell_start[rx * nz + zb]):
                dx = xi - x[j]
                dz = zi - z[j]
                r2 = dx * dx + dz * dz
                if r2 >= r2max:
                    continue
                q = math.sqrt(r2) * inv_h
                v = mass / rho[j]
                s += v * wendland_w(q, alpha_d)
                f = v * wendland_f(q, alpha_d, h)
                sx += f * dx
                sz += f * dz
        c[i] = s
        gx[i] = sx
        gz[i] = sz


@njit_parallel
def shift_positions(x, z, kind, cell, cell_start, nx, nz, h, c, gx, gz, c_surface, d, cap,
                    sx, sz):
    """Shift of every fluid particle into (sx, sz) [m] (zero for the others), then applied
    to x, z. d = A h U dt [m^2]."""
    n = x.shape[0]
    r2max = 4.0 * h * h
    capd = cap * h
    for i in prange(n):
        sx[i] = 0.0
        sz[i] = 0.0
        if kind[i] != _FLUID:
            continue
        ddx = -d * gx[i]
        ddz = -d * gz[i]
        # the most truncated surface particle within 2h (itself included)
        kmin = -1
        cmin = c_surface
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        for rx in range(xa, xb + 1):
            for j in range(cell_start[rx * nz + za], cell_start[rx * nz + zb]):
                if c[j] >= cmin:
                    continue
                dx = x[i] - x[j]
                dz = z[i] - z[j]
                if dx * dx + dz * dz < r2max:
                    cmin = c[j]
                    kmin = j
        if kmin >= 0:
            g = math.sqrt(gx[kmin] * gx[kmin] + gz[kmin] * gz[kmin])
            if g > 0.0:
                nxv = -gx[kmin] / g
                nzv = -gz[kmin] / g
                dn = ddx * nxv + ddz * nzv
                ddx -= dn * nxv
                ddz -= dn * nzv
            else:
                ddx = 0.0
                ddz = 0.0
        s = math.sqrt(ddx * ddx + ddz * ddz)
        if s > capd:
            ddx *= capd / s
            ddz *= capd / s
        sx[i] = ddx
        sz[i] = ddz


@njit_parallel
def apply_shift(x, z, sx, sz):
    for i in prange(x.shape[0]):
        x[i] += sx[i]
        z[i] += sz[i]
