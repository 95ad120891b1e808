"""Wall pressure extrapolated from the fluid (Adami, Hu and Adams 2012, J. Comput. Phys. 231,
7057-7075; physics.wall_boundary = extrapolated; docs/method.md, walls).

For each wall or paddle particle w, over its fluid and buffer neighbours f,

    p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f (r_w - r_f) W_wf] / sum_f W_wf

(a_w the wall's acceleration: zero for a fixed wall, the paddle's for the paddle), and the
wall's density is the EOS inverted at p_w, rho_w = rho0 (1 + p_w / B)^(1/7). A wall particle
with no fluid neighbour gets p = 0, rho = rho0. The pair pass then reads the wall's p / rho^2
as it reads a fluid particle's: the wall carries the pressure the fluid would have there, so
a fluid particle next to it sees a full, nearly linear pressure field instead of the dynamic
boundary's, whose density has to be compressed by the approaching fluid before it pushes
back. Walls of kind WALL_IMPOSED keep their imposed pressure. It runs after each step's EOS
(sph/solver.py), so the probes and snapshots see the walls' state that the pair pass uses.
"""
from __future__ import annotations

import math

from .._numba import njit_parallel, prange
from .kernel import wendland_w
from .neighbours import cell_window, column_slice

_FLUID = 0
_WALL = 1
_PADDLE = 2
_BUFFER_IN = 3
_BUFFER_OUT = 4


@njit_parallel
def extrapolate_wall_pressure(x, z, rho, p, kind, cell, cell_start, nx, nz, h, alpha_d,
                              rho0, c0, gx, gz, paddle_ax, paddle_az, cs, pr, irho, hq):
    """Overwrites rho, p, cs, pr, irho, hq of the wall and paddle particles (the EOS's
    per-particle factors: p / rho^2, 1 / rho, g_z / c^2)."""
    n = x.shape[0]
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    b = rho0 * c0 * c0 / 7.0
    p_floor = -0.999 * b
    for i in prange(n):
        ki = kind[i]
        if ki != _WALL and ki != _PADDLE:
            continue
        if ki == _PADDLE:
            bx = gx - paddle_ax
            bz = gz - paddle_az
        else:
            bx = gx
            bz = gz
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        xi = x[i]
        zi = z[i]
        sw = 0.0
        sp = 0.0
        for rx in range(xa, xb + 1):
            j0, j1 = column_slice(cell_start, rx, za, zb, nz)
            for j in range(j0, j1):
                kj = kind[j]
                if kj != _FLUID and kj != _BUFFER_IN and kj != _BUFFER_OUT:
                    continue
                dx = xi - x[j]
                dz = zi - z[j]
                r2 = dx * dx + dz * dz
                if r2 >= r2max:
                    continue
                wk = wendland_w(math.sqrt(r2) * inv_h, alpha_d)
                sw += wk
                sp += (p[j] + rho[j] * (bx * dx + bz * dz)) * wk
        pw = sp / sw if sw > 0.0 else 0.0
        if pw < p_floor:
            pw = p_floor
        r = (1.0 + pw / b) ** (1.0 / 7.0)
        rw = rho0 * r
        r3 = r * r * r
        ci = c0 * r3
        ir = 1.0 / rw
        rho[i] = rw
        p[i] = pw
        cs[i] = ci
        pr[i] = pw * ir * ir
        irho[i] = ir
        hq[i] = gz / (ci * ci)
