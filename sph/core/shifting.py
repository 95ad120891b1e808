"""Particle shifting (``physics.shifting`` > 0; off by default; docs/method.md, particle
shifting): each step the fluid particles move down the gradient of their kernel sum, toward
a more even arrangement, and their velocity and density are carried along by a first-order
Taylor step (Lind, Xu, Stansby and Rogers 2012, J. Comput. Phys. 231; Skillen et al. 2013).

    dr_i = -A h^2 grad C_i,   grad C_i = sum_j (m / rho_j) grad_i W_ij   (every kind counts)
    u_i += dr_i . grad u_i,   rho_i += dr_i . grad rho_i,
    grad f_i = sum_j (m / rho_j) (f_j - f_i) grad_i W_ij   (fluid and buffer neighbours)

with A = ``physics.shifting``, |dr_i| capped at ``SHIFT_MAX`` dp a step. Near the free surface
(a fluid particle with a particle of kernel sum under ``SURFACE_C`` within 2h, itself
included), the shift normal to the surface, n = grad C / |grad C|, is taken out, so the
surface is not pulled inward; a particle whose own kernel sum is under ``FREE_C`` (spray)
is not shifted.
"""
from __future__ import annotations

import math

from .._numba import njit_parallel, prange
from .kernel import wendland_f, wendland_w
from .neighbours import cell_window, column_slice

_FLUID = 0
_BUFFER_IN = 3
_BUFFER_OUT = 4

SURFACE_C = 0.9   # kernel sum under which a particle marks its 2h neighbourhood as surface
FREE_C = 0.5      # kernel sum under which a particle is not shifted
SHIFT_MAX = 0.05  # largest shift a step, in dp


@njit_parallel
def shift_sums(x, z, u, w, rho, kind, cell, cell_start, nx, nz, h, mass, alpha_d, out):
    """Per fluid particle, a row of ``out``: C, grad C (2), grad u (2), grad w (2),
    grad rho (2). Other kinds: C = 2 (never surface), the rest 0."""
    n = x.shape[0]
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    for i in prange(n):
        if kind[i] != _FLUID:
            out[i, 0] = 2.0
            for c in range(1, 9):
                out[i, c] = 0.0
            continue
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        xi = x[i]
        zi = z[i]
        ui = u[i]
        wi = w[i]
        ri = rho[i]
        sc = 0.0
        scx = 0.0
        scz = 0.0
        sux = 0.0
        suz = 0.0
        swx = 0.0
        swz = 0.0
        srx = 0.0
        srz = 0.0
        for rx in range(xa, xb + 1):
            j0, j1 = column_slice(cell_start, rx, za, zb, nz)
            for j in range(j0, j1):
                dx = xi - x[j]
                dz = zi - z[j]
                r2 = dx * dx + dz * dz
                if r2 >= r2max:
                    continue
                q = math.sqrt(r2) * inv_h
                vj = mass / rho[j]
                sc += vj * wendland_w(q, alpha_d)
                f = vj * wendland_f(q, alpha_d, h)
                gx = f * dx
                gz = f * dz
                scx += gx
                scz += gz
                kj = kind[j]
                if kj == _FLUID or kj == _BUFFER_IN or kj == _BUFFER_OUT:
                    du = u[j] - ui
                    dw = w[j] - wi
                    dr = rho[j] - ri
                    sux += du * gx
                    suz += du * gz
                    swx += dw * gx
                    swz += dw * gz
                    srx += dr * gx
                    srz += dr * gz
        out[i, 0] = sc
        out[i, 1] = scx
        out[i, 2] = scz
        out[i, 3] = sux
        out[i, 4] = suz
        out[i, 5] = swx
        out[i, 6] = swz
        out[i, 7] = srx
        out[i, 8] = srz


@njit_parallel
def apply_shift(x, z, u, w, rho, uh, wh, rhoh, kind, cell, cell_start, nx, nz, h, dp, a,
                sums, shift):
    """Shift the fluid particles (see the module); ``shift`` (n, 2) gets each particle's
    shift [m] (0 for the others). The shifts are found first and applied after, so that no
    particle moves while another reads its position."""
    n = x.shape[0]
    r2max = 4.0 * h * h
    coef = a * h * h
    cap = SHIFT_MAX * dp
    for i in prange(n):
        shift[i, 0] = 0.0
        shift[i, 1] = 0.0
        if kind[i] != _FLUID or sums[i, 0] < FREE_C:
            continue
        gcx = sums[i, 1]
        gcz = sums[i, 2]
        sx = -coef * gcx
        sz = -coef * gcz
        surface = sums[i, 0] < SURFACE_C
        if not surface:
            xa, xb, za, zb = cell_window(cell[i], nx, nz)
            for rx in range(xa, xb + 1):
                j0, j1 = column_slice(cell_start, rx, za, zb, nz)
                for j in range(j0, j1):
                    if sums[j, 0] >= SURFACE_C:
                        continue
                    dx = x[i] - x[j]
                    dz = z[i] - z[j]
                    if dx * dx + dz * dz < r2max:
                        surface = True
                        break
                if surface:
                    break
        if surface:
            g = math.sqrt(gcx * gcx + gcz * gcz)
            if g > 0.0:
                nxs = gcx / g
                nzs = gcz / g
                sn = sx * nxs + sz * nzs
                sx -= sn * nxs
                sz -= sn * nzs
        s = math.sqrt(sx * sx + sz * sz)
        if s > cap:
            sx *= cap / s
            sz *= cap / s
        shift[i, 0] = sx
        shift[i, 1] = sz
    for i in prange(n):
        sx = shift[i, 0]
        sz = shift[i, 1]
        if sx == 0.0 and sz == 0.0:
            continue
        du = sx * sums[i, 3] + sz * sums[i, 4]
        dw = sx * sums[i, 5] + sz * sums[i, 6]
        drho = sx * sums[i, 7] + sz * sums[i, 8]
        u[i] += du
        uh[i] += du
        w[i] += dw
        wh[i] += dw
        rho[i] += drho
        rhoh[i] += drho
        x[i] += sx
        z[i] += sz
