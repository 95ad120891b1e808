"""WCSPH rates of change: the slides' scheme (He et al. 2017); docs/method.md.

Continuity   d rho_i/dt = sum_j m v_ij . grad_i W_ij,  v = u + XSPH velocity of the last
             drift (physics.xsph_continuity; u alone when off, the slides' form)
Momentum     d u_i/dt   = -sum_j m (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + g
Viscosity    Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij  if u_ij . r_ij < 0,
             mu_ij = h u_ij . r_ij / (r_ij^2 + 0.01 h^2)          (Monaghan 1992)
EOS          p = B [(rho/rho0)^gamma - 1],  B = rho0 c0^2 / gamma,  gamma = 7  (Tait)
             c  = c0 (rho/rho0)^((gamma-1)/2)
XSPH         d r_i/dt = u_i - eps sum_j m u_ij / rhobar_ij W_ij   (Monaghan 1989)
Shepard      rho_i <- sum_j m W_ij / sum_j (m/rho_j) W_ij, self included, fluid i only.

All particles have the same mass m = rho0 dp^2 [kg/m] (2-D). Units SI.

Everything here is one gather pass per particle (``prange`` over particles, no writes to j),
with every pair term of the step fused into it.
"""
from __future__ import annotations

import math

from .._numba import njit, njit_parallel, prange
from .kernel import wendland_f, wendland_w
from .neighbours import CELLS_PER_SUPPORT, cell_window, column_slice

# kinds as literals so that the jitted loops see compile-time constants
_FLUID = 0
_WALL = 1
_PADDLE = 2
_BUFFER_IN = 3
_BUFFER_OUT = 4

# columns per chunk of the symmetric pair pass (>= CELLS_PER_SUPPORT)
SYM_CHUNK_COLUMNS = 4


@njit_parallel
def equation_of_state(rho, rho0, c0, gz, p, cs, pr, irho, hq):
    """Tait EOS with gamma = 7: pressure p [Pa] and sound speed cs [m/s] from rho, and the
    per-particle factors the pair pass reads instead of dividing per pair: pr = p / rho^2,
    irho = 1 / rho and hq = g_z / cs^2 (the local hydrostatic density gradient over rho)."""
    n = rho.shape[0]
    b = rho0 * c0 * c0 / 7.0
    inv = 1.0 / rho0
    for i in prange(n):
        r = rho[i] * inv
        r3 = r * r * r
        pi = b * (r3 * r3 * r - 1.0)
        ci = c0 * r3
        ir = 1.0 / rho[i]
        p[i] = pi
        cs[i] = ci
        pr[i] = pi * ir * ir
        irho[i] = ir
        hq[i] = gz / (ci * ci)


@njit_parallel
def compute_rates(x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz,
                  h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw,
                  ax, az, drho, xu, xw, mu_max):
    """One fused pair pass.

    Fluid i: pressure + viscous acceleration (ax, az, without gravity), continuity (drho),
    XSPH correction velocity (xu, xw, over moving-fluid neighbours) and the largest
    |h u_ij.r_ij/(r^2 + 0.01 h^2)| (mu_max) for the time-step bound.
    Wall/paddle i (DBC): continuity from fluid and buffer neighbours only.
    Other kinds: nothing (their state is imposed by their part).

    ``xsu``, ``xsw``: the XSPH velocity of the last drift, added to u in continuity
    (physics.xsph_continuity), or None. None is a type of its own to Numba, so the two cases
    compile to two versions and the ``is None`` tests are pruned at compile time: with the
    switch off the pair loop reads nothing more than the slides' scheme does.

    ``pr``, ``irho``, ``hq`` come from ``equation_of_state`` (p/rho^2, 1/rho, g_z/c^2), so
    that a pair costs one square root and at most two divisions. The self pair (r = 0)
    contributes exactly zero to every sum, so it is not tested for.

    ``alpha_wall`` is the viscosity coefficient between fluid and wall or paddle particles
    (DualSPHysics' ViscoBoundFactor times alpha): alpha for the DBC default, 0 for a free-slip
    wall. Buffer particles count as fluid.

    ``delta`` > 0 adds density diffusion between fluid particles (Molteni and Colagrossi
    2009) with the hydrostatic part removed (Fourtakas et al. 2019, Comput. Fluids 190):
        d rho_i/dt += 2 delta h c0 sum_j (m/rho_j) [(rho_i - rho_j) - (rho_i - rho_j)^H] F_ij
    with the hydrostatic difference of the Tait fluid, (rho_i - rho_j)^H = rho_j g_z
    (z_i - z_j) (1/c_i^2 + 1/c_j^2) / 2 (g_z < 0; c the local sound speed; the pair mean
    keeps the term antisymmetric). Still water, d = 0.30 m, dp = 0.01 m, 10 s: the form
    linearised about the surface (c0 in place of c, 6 (rho/rho0 - 1) too steep at depth)
    put the pressure 2.2 % above hydrostatic 1.5 h above the bed; c_j^2 alone (not
    antisymmetric) 1.7 % there, 2.6 % at 2.5 h below the surface and a largest speed of
    1.05 cm/s; the pair mean 1.4 %, 1.7 % and 0.51 cm/s. Only fluid-fluid pairs diffuse.
    """
    n = x.shape[0]
    h2 = h * h
    r2max = 4.0 * h2
    eta2 = 0.01 * h2
    inv_h = 1.0 / h
    dd = 2.0 * delta * h * c0
    xsph = eps != 0.0   # with eps = 0 the XSPH sums are zero: skip them
    for i in prange(n):
        ki = kind[i]
        xa, xb, za, zb = cell_window(cell[i], nx, nz)
        xi = x[i]
        zi = z[i]
        ui = u[i]
        wi = w[i]
        if ki == _FLUID:
            # continuity with the velocity the particles drift with, u + the XSPH velocity of
            # the last drift (xsu, xsw; None when physics.xsph_continuity is off): then
            # d/dt sum_j m W_ij = sum_j m (dr_i/dt - dr_j/dt) . grad_i W_ij holds for rho too
            uci = ui
            wci = wi
            if xsu is not None:
                uci += xsu[i]
                wci += xsw[i]
            rhoi = rho[i]
            pri = pr[i]
            ci = cs[i]
            hqi = hq[i]
            sax = 0.0
            saz = 0.0
            sdr = 0.0
            sxu = 0.0
            sxw = 0.0
            smu = 0.0
            sdd = 0.0
            for rx in range(xa, xb + 1):
                j0, j1 = column_slice(cell_start, rx, za, zb, nz)
                for j in range(j0, j1):
                    dx = xi - x[j]
                    dz = zi - z[j]
                    r2 = dx * dx + dz * dz
                    if r2 >= r2max:
                        continue
                    q = math.sqrt(r2) * inv_h
                    f = wendland_f(q, alpha_d, h)
                    du = ui - u[j]
                    dw = wi - w[j]
                    vr = du * dx + dw * dz
                    if xsu is not None:
                        sdr += ((uci - u[j] - xsu[j]) * dx + (wci - w[j] - xsw[j]) * dz) * f
                    else:
                        sdr += vr * f
                    mu = h * vr / (r2 + eta2)
                    pij = pri + pr[j]
                    kj = kind[j]
                    moving = kj == _FLUID or kj == _BUFFER_IN or kj == _BUFFER_OUT
                    if vr < 0.0:
                        a_ij = alpha if moving else alpha_wall
                        pij -= a_ij * (ci + cs[j]) * mu / (rhoi + rho[j])
                        if -mu > smu:
                            smu = -mu
                    elif mu > smu:
                        smu = mu
                    sax -= pij * f * dx
                    saz -= pij * f * dz
                    if moving:
                        if xsph:
                            wk = wendland_w(q, alpha_d) * 2.0 / (rhoi + rho[j])
                            sxu -= du * wk
                            sxw -= dw * wk
                        if kj == _FLUID:
                            sdd += ((rhoi - rho[j]) * irho[j] - 0.5 * (hqi + hq[j]) * dz) * f
            ax[i] = mass * sax
            az[i] = mass * saz
            drho[i] = mass * (sdr + dd * sdd)
            xu[i] = eps * mass * sxu
            xw[i] = eps * mass * sxw
            mu_max[i] = smu
        elif ki == _WALL or ki == _PADDLE:
            sdr = 0.0
            for rx in range(xa, xb + 1):
                j0, j1 = column_slice(cell_start, rx, za, zb, nz)
                for j in range(j0, j1):
                    kj = kind[j]
                    if kj == _WALL or kj == _PADDLE or kj == 5:
                        continue
                    dx = xi - x[j]
                    dz = zi - z[j]
                    r2 = dx * dx + dz * dz
                    if r2 >= r2max:
                        continue
                    f = wendland_f(math.sqrt(r2) * inv_h, alpha_d, h)
                    if xsu is not None:
                        sdr += ((ui - u[j] - xsu[j]) * dx + (wi - w[j] - xsw[j]) * dz) * f
                    else:
                        sdr += ((ui - u[j]) * dx + (wi - w[j]) * dz) * f
            ax[i] = 0.0
            az[i] = 0.0
            drho[i] = mass * sdr
            xu[i] = 0.0
            xw[i] = 0.0
            mu_max[i] = 0.0
        else:
            ax[i] = 0.0
            az[i] = 0.0
            drho[i] = 0.0
            xu[i] = 0.0
            xw[i] = 0.0
            mu_max[i] = 0.0


@njit(inline="always")
def kernel_sums(i, x, z, rho, cell, cell_start, nx, nz, h, alpha_d):
    """sum_j W_ij and sum_j W_ij / rho_j over every neighbour of particle i, self included
    [1/m^2, m/kg]: the Shepard filter's numerator and denominator; times the particle mass,
    the second is the kernel sum C of the packing relaxation (core/packing.py)."""
    r2max = 4.0 * h * h
    xa, xb, za, zb = cell_window(cell[i], nx, nz)
    num = 0.0
    den = 0.0
    for rx in range(xa, xb + 1):
        j0, j1 = column_slice(cell_start, rx, za, zb, nz)
        for j in range(j0, j1):
            dx = x[i] - x[j]
            dz = z[i] - z[j]
            r2 = dx * dx + dz * dz
            if r2 < r2max:
                wk = wendland_w(math.sqrt(r2) / h, alpha_d)
                num += wk
                den += wk / rho[j]
    return num, den


@njit_parallel
def shepard_filter(x, z, rho, kind, cell, cell_start, nx, nz, h, alpha_d, out):
    """Shepard-filtered density of fluid particles into ``out`` (others copied).

    rho_i = sum_j W_ij / sum_j W_ij / rho_j over all neighbours, self included (equal masses).
    """
    n = x.shape[0]
    for i in prange(n):
        if kind[i] != _FLUID:
            out[i] = rho[i]
            continue
        num, den = kernel_sums(i, x, z, rho, cell, cell_start, nx, nz, h, alpha_d)
        out[i] = num / den


@njit
def step_bounds(ax, az, mu_max, kind, gx, gz):
    """Largest fluid acceleration |a + g| [m/s^2] and largest mu term [m/s] over fluid."""
    amax = 0.0
    mmax = 0.0
    for i in range(ax.shape[0]):
        if kind[i] == _FLUID:
            a = (ax[i] + gx) ** 2 + (az[i] + gz) ** 2
            if a > amax:
                amax = a
            if mu_max[i] > mmax:
                mmax = mu_max[i]
    return math.sqrt(amax), mmax


def column_chunks(nx, width=SYM_CHUNK_COLUMNS):
    """Bounds of the column chunks of the symmetric pair pass: [c_0, c_1, ..., nx], each
    chunk ``width`` (>= 2) columns wide but the last. Fixed by the grid alone, not by the
    thread count, so that results do not depend on the number of threads."""
    import numpy as np
    width = max(2, int(width))
    b = list(range(0, nx, width)) + [nx]
    if len(b) > 2 and b[-1] - b[-2] < 2:   # a last chunk of one column joins the one before
        b.pop(-2)
    return np.array(b, dtype=np.int64)


@njit_parallel
def compute_rates_sym(x, z, u, w, rho, pr, cs, irho, hq, kind, cell_start, nx, nz,
                      h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw,
                      ax, az, drho, xu, xw, mu_max, chunks, acc):
    """The same rates as :func:`compute_rates`, each pair evaluated once (Newton's third law).

    Particle i in cell (cx, cz) meets the half window: the particles after it in its own
    cell and in cells (cx, cz+1..cz+2), and the five cells (cx+1..cx+2, cz-2..cz+2) of each
    of the next two columns; every unordered pair of cells of the 5 x 5 window is met once.
    In column-major cell order each column of that half window is one contiguous slice
    (three slices per particle), and as cz climbs each slice only moves forward. The pair's terms go to i and, with the signs of the antisymmetric
    forms, to j. A particle of columns [a, b) writes only to columns [a, b + 2), so chunks
    of >= 2 columns (``chunks``, from :func:`column_chunks`) taken even ones first, then odd
    ones, never write to the same particle at once: no atomics and no per-thread copies, and
    the sums come out in the same order whatever the thread count.

    Receivers as in the gather pass: fluid i from every neighbour; wall or paddle i
    (continuity) from fluid and buffer neighbours; buffers and imposed-pressure walls from
    none (their state is imposed). Results equal the gather pass's up to rounding.

    ``acc`` (n x 6, work array): the sums, a row per particle, so that the terms sent to j
    touch one cache line, not six arrays (2 threads, 10^5 particles: 17.1 ms against 19.3 ms
    with six arrays, same call; the gather pass 18.9-22.7 ms).
    """
    n = x.shape[0]
    h2 = h * h
    r2max = 4.0 * h2
    eta2 = 0.01 * h2
    inv_h = 1.0 / h
    dd = 2.0 * delta * h * c0
    xsph = eps != 0.0   # with eps = 0 the XSPH sums are zero: skip them
    for i in prange(n):
        for m in range(6):
            acc[i, m] = 0.0
    nch = chunks.shape[0] - 1
    for phase in range(2):
        for cc in prange((nch - phase + 1) // 2):
            ch = 2 * cc + phase
            for cx in range(chunks[ch], chunks[ch + 1]):
                for cz in range(nz):
                    c = cx * nz + cz
                    # xr: last column of the half window; rows za..zb-1
                    _, xr, za, zb = cell_window(c, nx, nz)
                    for i in range(cell_start[c], cell_start[c + 1]):
                        ki = kind[i]
                        fi = ki == _FLUID
                        mi = fi or ki == _BUFFER_IN or ki == _BUFFER_OUT
                        wi = ki == _WALL or ki == _PADDLE
                        xi = x[i]
                        zi = z[i]
                        ui = u[i]
                        wvi = w[i]
                        uci = ui
                        wci = wvi
                        if xsu is not None:
                            uci += xsu[i]
                            wci += xsw[i]
                        rhoi = rho[i]
                        pri = pr[i]
                        ci = cs[i]
                        hqi = hq[i]
                        iri = irho[i]
                        sax = 0.0
                        saz = 0.0
                        sdr = 0.0
                        sxu = 0.0
                        sxw = 0.0
                        smu = 0.0
                        for rx in range(cx, xr + 1):
                            j0, j1 = column_slice(cell_start, rx, za, zb, nz)
                            if rx == cx:
                                j0 = i + 1
                            for j in range(j0, j1):
                                dx = xi - x[j]
                                dz = zi - z[j]
                                r2 = dx * dx + dz * dz
                                if r2 >= r2max:
                                    continue
                                kj = kind[j]
                                fj = kj == _FLUID
                                mj = fj or kj == _BUFFER_IN or kj == _BUFFER_OUT
                                wj = kj == _WALL or kj == _PADDLE
                                # who takes anything from this pair
                                ti = fi or (wi and mj)
                                tj = fj or (wj and mi)
                                if not (ti or tj):
                                    continue
                                q = math.sqrt(r2) * inv_h
                                f = wendland_f(q, alpha_d, h)
                                du = ui - u[j]
                                dw = wvi - w[j]
                                vr = du * dx + dw * dz
                                if xsu is not None:
                                    cont = ((uci - u[j] - xsu[j]) * dx
                                            + (wci - w[j] - xsw[j]) * dz) * f
                                else:
                                    cont = vr * f
                                if ti:
                                    sdr += cont
                                if tj:
                                    acc[j, 2] += cont
                                if not (fi or fj):
                                    continue    # a wall-buffer pair: continuity only
                                mu = h * vr / (r2 + eta2)
                                pij = pri + pr[j]
                                both = mi and mj
                                if vr < 0.0:
                                    a_ij = alpha if both else alpha_wall
                                    pij -= a_ij * (ci + cs[j]) * mu / (rhoi + rho[j])
                                amu = -mu if mu < 0.0 else mu
                                fx = pij * f * dx
                                fz = pij * f * dz
                                if fi:
                                    sax -= fx
                                    saz -= fz
                                    if amu > smu:
                                        smu = amu
                                if fj:
                                    acc[j, 0] += fx
                                    acc[j, 1] += fz
                                    if amu > acc[j, 5]:
                                        acc[j, 5] = amu
                                if both:
                                    if xsph:
                                        wk = wendland_w(q, alpha_d) * 2.0 / (rhoi + rho[j])
                                        if fi:
                                            sxu -= du * wk
                                            sxw -= dw * wk
                                        if fj:
                                            acc[j, 3] += du * wk
                                            acc[j, 4] += dw * wk
                                    if fi and fj:
                                        hm = 0.5 * (hqi + hq[j]) * dz
                                        sdr += dd * ((rhoi - rho[j]) * irho[j] - hm) * f
                                        acc[j, 2] += dd * ((rho[j] - rhoi) * iri + hm) * f
                        acc[i, 0] += sax
                        acc[i, 1] += saz
                        acc[i, 2] += sdr
                        acc[i, 3] += sxu
                        acc[i, 4] += sxw
                        if smu > acc[i, 5]:
                            acc[i, 5] = smu
    em = eps * mass
    for i in prange(n):
        ax[i] = mass * acc[i, 0]
        az[i] = mass * acc[i, 1]
        drho[i] = mass * acc[i, 2]
        xu[i] = em * acc[i, 3]
        xw[i] = em * acc[i, 4]
        mu_max[i] = acc[i, 5]
