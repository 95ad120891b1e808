"""The one source of the engine's physics: every pair term and every per-particle body,
written once as plain functions of scalars and arrays (docs/method.md, one source).

Nothing here is compiled where it is written. :func:`sph.core.build.family` compiles these
functions for a target: the CPU backend with Numba's ``njit`` (``sph/core/cpu.py``; the
``prange`` loops over particles call the bodies ``*_at(i, ...)``) and the CUDA backend with
``cuda.jit(device=True)`` (``sph/gpu/kernels.py``; one thread a particle calls the same
body). So an equation changed here changes both backends, and no equation exists twice.

``F`` is the pair arithmetic's float type, set by each build: ``float64`` for
``physics.precision: float64``, ``float32`` for ``mixed``. Positions and densities are
stored in float64; the pair pass takes differences in float64 and casts them (``F(xi -
x[j])``), does the pair arithmetic in F, and sums in float64. Every literal of the pair
terms is written ``F(...)``, since Numba types a bare literal as float64 and would promote
the float32 arithmetic back to float64. With F = float64 every cast is the identity and the
arithmetic is the float64 engine's, to the last bit.

The formulas, their references and the measurements behind each choice are in
``sph/core/rates.py`` (the rates), ``walls.py``, ``shifting.py``, ``integrator.py``,
``sph/probes.py`` and the parts; this module is their code.
"""
from __future__ import annotations

import math

F = float   # replaced by each build (sph/core/build.py)

# particle kinds as literals, so that the compiled loops see compile-time constants
# (sph/core/kinds.py gives them their names)
FLUID = 0
WALL = 1
PADDLE = 2
BUFFER_IN = 3
BUFFER_OUT = 4
WALL_IMPOSED = 5

CELLS_PER_SUPPORT = 2   # cells across the kernel support 2h; also the window half-width

# whether a build's pair pass can take the correction and the split (read at run time from
# its gc and rho_g arguments); a build without (the cuda backend's plain kernels) compiles
# the plain pair terms alone, which keeps its registers (sph/gpu/kernels.py)
CORRECTED = True
# likewise whether a build's windows can wrap (a periodic domain, read from ``period``); a
# build without compiles the clipped window alone
PERIODIC = True

# likewise whether a build's pair pass sums shifting's gradients (``ss``, read when it has a
# row a particle): a build without compiles the pair terms alone
SHIFTED = True

# particle shifting (sph/core/shifting.py)
SURFACE_C = 0.9
FREE_C = 0.5
SHIFT_MAX = 0.05

# the partial kernel gradient correction and the hydrostatic split (docs/method.md, gradient
# correction): the correction only where the kernel sum is at least GC_C and det M at least
# GC_DET (the switch), or tapered by det M / (det M + GC_TAPER); the split ramped in from
# SPLIT_H0 to SPLIT_H1 smoothing lengths below the still level (above, the kernel reaches
# the free surface, whose condition the plain sum carries)
GC_C = 0.98
GC_DET = 0.05
GC_TAPER = 0.3
SPLIT_H0 = 2.0
SPLIT_H1 = 3.0


# ---------------------------------------------------------------- cell list (neighbours.py)
def cell_window(c, nx, nz, period):
    """The (2 W + 1)^2 window of cell c: columns xa..xb, rows za..zb-1. Clipped to the grid;
    with ``period`` > 0 (a domain periodic in x, its length) the columns run past the grid's
    ends and :func:`column_wrap` folds them back."""
    cx = c // nz
    cz = c % nz
    if PERIODIC and period > 0.0:
        xa = cx - CELLS_PER_SUPPORT
        xb = cx + CELLS_PER_SUPPORT
    else:
        xa = max(cx - CELLS_PER_SUPPORT, 0)
        xb = min(cx + CELLS_PER_SUPPORT, nx - 1)
    za = max(cz - CELLS_PER_SUPPORT, 0)
    zb = min(cz + CELLS_PER_SUPPORT + 1, nz)
    return xa, xb, za, zb


def column_wrap(rx, nx, period):
    """The grid column of window column rx and the x offset of its particles' images: a
    neighbour j in it is met at x[j] + sh (sh = 0 inside the grid; +-period past its ends)."""
    if not PERIODIC:
        return rx, 0.0
    if rx < 0:
        return rx + nx, -period
    if rx >= nx:
        return rx - nx, period
    return rx, 0.0


def column_slice(cell_start, cx, za, zb, nz):
    return cell_start[cx * nz + za], cell_start[cx * nz + zb]


def point_cell(px, pz, x0, z0, inv_s, nx, nz):
    cx = min(max(int(math.floor((px - x0) * inv_s)), 0), nx - 1)
    cz = min(max(int(math.floor((pz - z0) * inv_s)), 0), nz - 1)
    return cx * nz + cz


# ---------------------------------------------------------------- kernel (kernel.py)
def kernel_w(q, alpha_d):
    if q >= F(2.0):
        return F(0.0)
    a = F(1.0) - F(0.5) * q
    a2 = a * a
    return alpha_d * a2 * a2 * (F(2.0) * q + F(1.0))


def kernel_f(q, alpha_d, h):
    if q >= F(2.0):
        return F(0.0)
    a = F(1.0) - F(0.5) * q
    return F(-5.0) * alpha_d * a * a * a / (h * h)


# ---------------------------------------------------------------- pair terms (rates.py)
def viscous_mu(vr, r2, h, eta2):
    """mu_ij = h u_ij . r_ij / (r_ij^2 + 0.01 h^2)."""
    return h * vr / (r2 + eta2)


def viscous_pi(alpha_ij, ci, cj, rhoi, rhoj, mu):
    """Monaghan's Pi_ij for an approaching pair (mu < 0), as added to p_i/rho_i^2 +
    p_j/rho_j^2 with a minus sign."""
    return alpha_ij * (ci + cj) * mu / (rhoi + rhoj)


def diffusion(drho_ij, irhoj, hqi, hqj, dz):
    """The density diffusion's pair factor [(rho_i - rho_j) - (rho_i - rho_j)^H] / rho_j,
    without 2 delta h c0 F_ij."""
    return drho_ij * irhoj - F(0.5) * (hqi + hqj) * dz


def xsph_weight(q, alpha_d, rhoi, rhoj):
    """W_ij / rhobar_ij of the XSPH correction."""
    return kernel_w(q, alpha_d) * F(2.0) / (rhoi + rhoj)


def is_moving(k):
    return k == FLUID or k == BUFFER_IN or k == BUFFER_OUT


def corrected_row(i, corr, split):
    """The receiver's side of the correction pass's rows, read once for all its pairs:
    (B_i xx, xz, zz, s_i, p_h,i); s_i and p_h,i zero without the hydrostatic split."""
    if split:
        return F(corr[i, 0]), F(corr[i, 1]), F(corr[i, 2]), F(corr[i, 3]), F(corr[i, 4])
    return F(corr[i, 0]), F(corr[i, 1]), F(corr[i, 2]), F(0.0), F(0.0)


def corrected_terms(row_i, j, pri, prj, vis, cu, cw, gxk, gzk, corr, gc, split, need_j):
    """A pair's continuity and pressure terms with the correction pass's rows ``corr``
    (``row_i``: the receiver's, corrected_row): (cont_i, cont_j, fx_i, fz_i, fx_j, fz_j),
    cont the continuity sum's term and f the pressure-plus-viscous vector subtracted from
    i's sum (added to j's). With ``split`` (the hydrostatic split on) the split's pressures
    are the receiver's: p - s p_h with s of the particle that takes the term.
    ``vis``: Monaghan's Pi_ij (0 for a receding pair); gxk, gzk: grad_i W_ij.
    The pair's pressure matrix is the reverse form P_i B_j + P_j B_i, its continuity B_j
    grad W for i and B_i grad W for j (Zhang, Adams and Hu 2024), or the mean form
    (P_i + P_j) L_ij with L_ij = ((A_i + A_j) / 2)^-1 for both (A the blended M, gc = 2).
    Either pairs its momentum with its continuity so that the pair's work is the fluid's
    elastic energy. The matrices are applied to grad W, never formed."""
    bi0, bi1, bi2, si, hi = row_i
    if split:
        sj = F(corr[j, 3])
        hj = F(corr[j, 4])
        pii = pri - si * hi
        pji = prj - si * hj
    else:
        sj = si
        hj = F(0.0)
        pii = pri
        pji = prj
    if gc == 0:
        cont = cu * gxk + cw * gzk
        a = pii + pji - vis
        fxi = a * gxk
        fzi = a * gzk
        if not need_j or sj == si:
            return cont, cont, fxi, fzi, fxi, fzi
        b = (pri - sj * hi) + (prj - sj * hj) - vis
        return cont, cont, fxi, fzi, b * gxk, b * gzk
    bj0 = F(corr[j, 0])
    bj1 = F(corr[j, 1])
    bj2 = F(corr[j, 2])
    if gc == 2:
        # the mean form: L_ij grad W once, for both continuities and both pressures
        lx, lz = mean_gradient(bi0, bi1, bi2, bj0, bj1, bj2, gxk, gzk)
        conti = cu * lx + cw * lz
        fxi = (pii + pji) * lx - vis * gxk
        fzi = (pii + pji) * lz - vis * gzk
        if not need_j or sj == si:
            return conti, conti, fxi, fzi, fxi, fzi
        b = (pri - sj * hi) + (prj - sj * hj)
        return conti, conti, fxi, fzi, b * lx - vis * gxk, b * lz - vis * gzk
    # the reverse form: B_j grad W takes i's continuity and i's pressure, B_i grad W j's
    # continuity and j's pressure (P_i B_j + P_j B_i applied to grad W)
    jx = bj0 * gxk + bj1 * gzk
    jz = bj1 * gxk + bj2 * gzk
    ix = bi0 * gxk + bi1 * gzk
    iz = bi1 * gxk + bi2 * gzk
    conti = cu * jx + cw * jz
    fxi = pii * jx + pji * ix - vis * gxk
    fzi = pii * jz + pji * iz - vis * gzk
    if not need_j:
        return conti, conti, fxi, fzi, fxi, fzi
    contj = cu * ix + cw * iz
    if sj == si:
        return conti, contj, fxi, fzi, fxi, fzi
    pij = pri - sj * hi
    pjj = prj - sj * hj
    return (conti, contj, fxi, fzi, pij * jx + pjj * ix - vis * gxk,
            pij * jz + pjj * iz - vis * gzk)


def mean_gradient(bi0, bi1, bi2, bj0, bj1, bj2, gxk, gzk):
    """L_ij grad W with L_ij = ((A_i + A_j) / 2)^-1 (the mean form)."""
    a0 = F(0.5) * (bi0 + bj0)
    a1 = F(0.5) * (bi1 + bj1)
    a2 = F(0.5) * (bi2 + bj2)
    idet = F(1.0) / (a0 * a2 - a1 * a1)
    return (a2 * gxk - a1 * gzk) * idet, (a0 * gzk - a1 * gxk) * idet

# ---------------------------------------------------------------- EOS (rates.py)
def eos_at(i, rho, rho0, c0, gz, p, cs, pr, irho, hq):
    b = rho0 * c0 * c0 / 7.0
    r = rho[i] * (1.0 / rho0)
    r3 = r * r * r
    pi = b * (r3 * r3 * r - 1.0)
    ci = c0 * r3
    ir = 1.0 / rho[i]
    p[i] = pi
    cs[i] = ci
    pr[i] = pi * ir * ir
    irho[i] = ir
    hq[i] = gz / (ci * ci)


# ---------------------------------------------------------------- what both pair passes read
def pair_constants(h, alpha_d, alpha, alpha_wall, delta, c0):
    """The pair terms' constants: h, (2h)^2, the viscosity's eta^2 = 0.01 h^2, 1/h, the
    kernel's alpha_d and the viscosities in F; the diffusion's 2 delta h c0 in float64."""
    h2 = h * h
    return (F(h), 4.0 * h2, F(0.01 * h2), F(1.0 / h), F(alpha_d), F(alpha), F(alpha_wall),
            2.0 * delta * h * c0)


def receiver(i, x, z, u, w, rho, pr, cs, hq, xsu, xsw):
    """Particle i as the pair terms read it: x, z, u, w, the velocity the pair terms carry
    (with the last drift's XSPH velocity where xsph_continuity keeps it), rho in float64 and
    in F, the pressure term, the sound speed and the diffusion's hydrostatic term in F."""
    ui = u[i]
    wi = w[i]
    uci = ui
    wci = wi
    if xsu is not None:
        uci += xsu[i]
        wci += xsw[i]
    rhoi = rho[i]
    return x[i], z[i], ui, wi, uci, wci, rhoi, F(rhoi), F(pr[i]), F(cs[i]), F(hq[i])


# ---------------------------------------------------------------- the gather pass (rates.py)
def fluid_rates_at(i, x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz, period,
                   h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw,
                   corr, gc, rho_g, ax, az, drho, xu, xw, mu_max, ss):
    """``corr``: the correction pass's rows (:func:`correction_at`), read only with ``gc``
    (0 off, 1 the reverse pair form, 2 the mean form) or ``rho_g`` (rho0 g of the
    hydrostatic split; 0 off) on: with both off, any array (the plain pair terms).
    ``ss``: shifting's sums of particle i (:func:`shift_sums_at`'s row), written when it has
    a row a particle (shifting on), in the same pass."""
    hf, r2max, eta2, inv_h, adf, af, awf, dd = pair_constants(h, alpha_d, alpha, alpha_wall,
                                                               delta, c0)
    xsph = eps != 0.0
    xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
    xi, zi, ui, wi, uci, wci, rhoi, rhoif, pri, ci, hqi = receiver(i, x, z, u, w, rho, pr, cs,
                                                                   hq, xsu, xsw)
    plain = not CORRECTED or (gc == 0 and rho_g == 0.0)
    split = rho_g > 0.0
    if plain:
        row_i = (F(0.0), F(0.0), F(0.0), F(0.0), F(0.0))
    else:
        row_i = corrected_row(i, corr, split)
    sax = 0.0
    saz = 0.0
    sdr = 0.0
    sxu = 0.0
    sxw = 0.0
    smu = 0.0
    sdd = 0.0
    shifted = SHIFTED and ss.shape[0] > 1
    # the correction matrix's sums too (physics.correction_lag): the next step's rows; only a
    # corrected build compiles them, so shifting's pair pass keeps its registers
    lagm = CORRECTED and shifted and ss.shape[1] > 9
    smxx = 0.0
    smxz = 0.0
    smzz = 0.0
    swl = 0.0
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
        col, sh = column_wrap(rx, nx, period)
        xs = xi - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            dx = F(xs - x[j])
            dz = F(zi - z[j])
            r2 = dx * dx + dz * dz
            if r2 >= r2max:
                continue
            q = math.sqrt(r2) * inv_h
            f = kernel_f(q, adf, hf)
            du = F(ui - u[j])
            dw = F(wi - w[j])
            vr = du * dx + dw * dz
            if shifted:   # shifting's sums (shift_sums_at), the receiver's side
                vj = mass / rho[j]
                sc += vj * kernel_w(q, adf)
                gxs = vj * f * dx
                gzs = vj * f * dz
                scx += gxs
                scz += gzs
                if is_moving(kind[j]):
                    sux -= du * gxs
                    suz -= du * gzs
                    swx -= dw * gxs
                    swz -= dw * gzs
                    srx += (rho[j] - rhoi) * gxs
                    srz += (rho[j] - rhoi) * gzs
                elif lagm:
                    swl = 1.0
                if lagm:   # M_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij (correction_at)
                    smxx -= gxs * dx
                    smxz -= gxs * dz
                    smzz -= gzs * dz
            if plain:
                if xsu is not None:
                    sdr += (F(uci - u[j] - xsu[j]) * dx + F(wci - w[j] - xsw[j]) * dz) * f
                else:
                    sdr += vr * f
            mu = viscous_mu(vr, r2, hf, eta2)
            pij = pri + F(pr[j])
            kj = kind[j]
            moving = is_moving(kj)
            vis = F(0.0)
            if vr < F(0.0):
                a_ij = af if moving else awf
                vis = viscous_pi(a_ij, ci, F(cs[j]), rhoif, F(rho[j]), mu)
                pij -= vis
                if -mu > smu:
                    smu = -mu
            elif mu > smu:
                smu = mu
            if plain:
                sax -= pij * f * dx
                saz -= pij * f * dz
            else:
                if xsu is not None:
                    cu = F(uci - u[j] - xsu[j])
                    cw = F(wci - w[j] - xsw[j])
                else:
                    cu = du
                    cw = dw
                cont, _, fx, fz, _, _ = corrected_terms(row_i, j, pri, F(pr[j]), vis, cu, cw,
                                                        f * dx, f * dz, corr, gc, split, False)
                sdr += cont
                sax -= fx
                saz -= fz
            if moving:
                if xsph:
                    wk = xsph_weight(q, adf, rhoif, F(rho[j]))
                    sxu -= du * wk
                    sxw -= dw * wk
                if kj == FLUID:
                    sdd += diffusion(F(rhoi - rho[j]), F(irho[j]), hqi, F(hq[j]), dz) * f
    ax[i] = mass * sax
    az[i] = mass * saz
    if CORRECTED and rho_g > 0.0:
        az[i] += corr[i, 3] * rho_g * irho[i]   # the split's exact part, -grad p_h / rho_i
    drho[i] = mass * (sdr + dd * sdd)
    xu[i] = eps * mass * sxu
    xw[i] = eps * mass * sxw
    mu_max[i] = smu
    if shifted:
        ss[i, 0] = sc
        ss[i, 1] = scx
        ss[i, 2] = scz
        ss[i, 3] = sux
        ss[i, 4] = suz
        ss[i, 5] = swx
        ss[i, 6] = swz
        ss[i, 7] = srx
        ss[i, 8] = srz
        if lagm:
            ss[i, 9] = smxx
            ss[i, 10] = smxz
            ss[i, 11] = smzz
            ss[i, 12] = swl


def no_shift_sums_at(i, ss):
    """Shifting's row of a particle that is not fluid: C = 2 (never surface), the rest 0."""
    if SHIFTED and ss.shape[0] > 1:
        ss[i, 0] = 2.0
        for c in range(1, ss.shape[1]):
            ss[i, c] = 0.0


def wall_rates_at(i, x, z, u, w, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, xsu, xsw,
                  ax, az, drho, xu, xw, mu_max):
    hf = F(h)
    r2max = 4.0 * h * h
    inv_h = F(1.0 / h)
    adf = F(alpha_d)
    xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
    xi = x[i]
    zi = z[i]
    ui = u[i]
    wi = w[i]
    sdr = 0.0
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = xi - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            kj = kind[j]
            if kj == WALL or kj == PADDLE or kj == WALL_IMPOSED:
                continue
            dx = F(xs - x[j])
            dz = F(zi - z[j])
            r2 = dx * dx + dz * dz
            if r2 >= r2max:
                continue
            f = kernel_f(math.sqrt(r2) * inv_h, adf, hf)
            if xsu is not None:
                sdr += (F(ui - u[j] - xsu[j]) * dx + F(wi - w[j] - xsw[j]) * dz) * f
            else:
                sdr += (F(ui - u[j]) * dx + F(wi - w[j]) * dz) * f
    ax[i] = 0.0
    az[i] = 0.0
    drho[i] = mass * sdr
    xu[i] = 0.0
    xw[i] = 0.0
    mu_max[i] = 0.0


def rates_at(i, x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz, period,
             h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw, corr, gc, rho_g,
             ax, az, drho, xu, xw, mu_max, ss):
    """Fluid i: pressure + viscous acceleration, continuity, XSPH, mu_max (and shifting's
    sums, with ``ss``); wall or paddle i: continuity from fluid and buffer neighbours; other
    kinds: nothing."""
    ki = kind[i]
    if ki == FLUID:
        fluid_rates_at(i, x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz,
                       period, h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw,
                       corr, gc, rho_g, ax, az, drho, xu, xw, mu_max, ss)
        return
    no_shift_sums_at(i, ss)
    if ki == WALL or ki == PADDLE:
        wall_rates_at(i, x, z, u, w, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d,
                      xsu, xsw, ax, az, drho, xu, xw, mu_max)
    else:
        ax[i] = 0.0
        az[i] = 0.0
        drho[i] = 0.0
        xu[i] = 0.0
        xw[i] = 0.0
        mu_max[i] = 0.0


def accel2(axi, azi, gx, gz):
    """|a + g|^2 of a fluid particle, for the time step's bound (fluid particles only)."""
    a_x = axi + gx
    a_z = azi + gz
    return a_x * a_x + a_z * a_z


# ---------------------------------------------------------------- kernel sums, Shepard
def kernel_sums(i, x, z, rho, cell, cell_start, nx, nz, period, h, alpha_d):
    r2max = 4.0 * h * h
    xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
    num = 0.0
    den = 0.0
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = x[i] - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            dx = xs - x[j]
            dz = z[i] - z[j]
            r2 = dx * dx + dz * dz
            if r2 < r2max:
                wk = kernel_w(math.sqrt(r2) / h, alpha_d)
                num += wk
                den += wk / rho[j]
    return num, den


def shepard_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, alpha_d, out):
    if kind[i] != FLUID:
        out[i] = rho[i]
        return
    num, den = kernel_sums(i, x, z, rho, cell, cell_start, nx, nz, period, h, alpha_d)
    out[i] = num / den


# ---------------------------------------------------------------- gradient correction
def correction_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d,
                  theta, mean_form, taper, rho_g, z_s, out):
    """Row i of the correction pass: out[i, 0:3] the blended correction (xx, xz, zz), out[i,
    3] the hydrostatic split's weight s_i, out[i, 4] p_h(z_i) / rho_i^2.

    M_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij over every neighbour; the weight t_i =
    theta w_i, with w_i = 1 where the kernel sum is at least GC_C and det M_i at least
    GC_DET (0 elsewhere), or w_i = det M_i / (det M_i + GC_TAPER) with ``taper``; t_i = 0 for
    a particle with a wall or paddle particle within 2h. The reverse form stores B_i = I +
    t_i (M_i^-1 - I), the mean form A_i = I + t_i (M_i - I). Other kinds: I, s = 0."""
    correction_init(i, z, rho, rho_g, z_s, out)
    if kind[i] != FLUID:
        return
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
    xi = x[i]
    zi = z[i]
    sc = 0.0
    mxx = 0.0
    mxz = 0.0
    mzz = 0.0
    walls = False
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = xi - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            dx = xs - x[j]
            dz = zi - z[j]
            r2 = dx * dx + dz * dz
            if r2 >= r2max:
                continue
            q = math.sqrt(r2) * inv_h
            vj = mass / rho[j]
            sc += vj * kernel_w(q, alpha_d)
            f = vj * kernel_f(q, alpha_d, h)
            mxx -= f * dx * dx
            mxz -= f * dx * dz
            mzz -= f * dz * dz
            if not is_moving(kind[j]):
                walls = True
    correction_rows(i, zi, h, theta, mean_form, taper, z_s, sc, mxx, mxz, mzz, walls, out)


def identity_row(i, out):
    """Row i as the identity: B = I, no split, no hydrostatic term."""
    out[i, 0] = 1.0
    out[i, 1] = 0.0
    out[i, 2] = 1.0
    out[i, 3] = 0.0
    out[i, 4] = 0.0


def correction_init(i, z, rho, rho_g, z_s, out):
    """Row i before its sums: the identity, no split, p_h(z_i) / rho_i^2."""
    identity_row(i, out)
    out[i, 4] = rho_g * (z_s - z[i]) / (rho[i] * rho[i])


def correction_from_sums_at(i, z, rho, kind, h, theta, mean_form, taper, rho_g, z_s, ss, out):
    """Row i of the correction from the last pair pass's sums (``physics.correction_lag``:
    C in ss[i, 0], M_i in ss[i, 9:12], a wall or paddle neighbour in ss[i, 12]), in place of
    the correction pass's neighbour loop; the sums are one drift old."""
    correction_init(i, z, rho, rho_g, z_s, out)
    if kind[i] != FLUID:
        return
    correction_rows(i, z[i], h, theta, mean_form, taper, z_s, ss[i, 0], ss[i, 9], ss[i, 10],
                    ss[i, 11], ss[i, 12] > 0.0, out)


def correction_keep_at(i, kind, out):
    """Row i kept from the last sums (physics.correction_lag between new sums): the
    identity once the particle is no longer fluid (a buffer's, as its sums would give; the
    rows are kept only without the hydrostatic split, so its term is 0)."""
    if kind[i] != FLUID:
        identity_row(i, out)


def correction_rows(i, zi, h, theta, mean_form, taper, z_s, sc, mxx, mxz, mzz, walls, out):
    """Row i of a fluid particle from its kernel sum sc, its M_i and whether a wall or
    paddle particle lies within 2h (correction_at)."""
    s = ((z_s - zi) * (1.0 / h) - SPLIT_H0) / (SPLIT_H1 - SPLIT_H0)
    out[i, 3] = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)
    if theta == 0.0 or walls:
        return
    det = mxx * mzz - mxz * mxz
    if det <= 0.0:
        return
    if taper:
        t = theta * det / (det + GC_TAPER)
    elif sc >= GC_C and det >= GC_DET:
        t = theta
    else:
        return
    if mean_form:
        out[i, 0] = 1.0 + t * (mxx - 1.0)
        out[i, 1] = t * mxz
        out[i, 2] = 1.0 + t * (mzz - 1.0)
    else:
        out[i, 0] = 1.0 + t * (mzz / det - 1.0)
        out[i, 1] = -t * mxz / det
        out[i, 2] = 1.0 + t * (mxx / det - 1.0)


# ---------------------------------------------------------------- extrapolated walls (walls.py)
def wall_pressure_at(i, x, z, rho, p, kind, cell, cell_start, nx, nz, period, h, alpha_d,
                     rho0, c0, gx, gz, paddle_ax, paddle_az, cs, pr, irho, hq):
    ki = kind[i]
    if ki != WALL and ki != PADDLE:
        return
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    b = rho0 * c0 * c0 / 7.0
    p_floor = -0.999 * b
    if ki == PADDLE:
        bx = gx - paddle_ax
        bz = gz - paddle_az
    else:
        bx = gx
        bz = gz
    xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
    xi = x[i]
    zi = z[i]
    sw = 0.0
    sp = 0.0
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = xi - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            kj = kind[j]
            if not is_moving(kj):
                continue
            dx = xs - x[j]
            dz = zi - z[j]
            r2 = dx * dx + dz * dz
            if r2 >= r2max:
                continue
            wk = kernel_w(math.sqrt(r2) * inv_h, alpha_d)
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


# ---------------------------------------------------------------- shifting (shifting.py)
def shift_sums_at(i, x, z, u, w, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, out):
    if kind[i] != FLUID:
        out[i, 0] = 2.0
        for c in range(1, 9):
            out[i, c] = 0.0
        return
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    xa, xb, za, zb = cell_window(cell[i], nx, nz, period)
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
        col, sh = column_wrap(rx, nx, period)
        xs = xi - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            dx = xs - x[j]
            dz = zi - z[j]
            r2 = dx * dx + dz * dz
            if r2 >= r2max:
                continue
            q = math.sqrt(r2) * inv_h
            vj = mass / rho[j]
            sc += vj * kernel_w(q, alpha_d)
            f = vj * kernel_f(q, alpha_d, h)
            gx = f * dx
            gz = f * dz
            scx += gx
            scz += gz
            if is_moving(kind[j]):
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


def shift_mark_at(j, x, z, cell, cell_start, nx, nz, period, h, sums, shift):
    """A particle of kernel sum under SURFACE_C marks every particle within 2h of it (itself
    included) as near the surface: shift[i, 0] = 1. The marks only ever write 1, so two
    threads marking one particle agree; shift_of_at reads them after every mark is made."""
    if sums[j, 0] >= SURFACE_C:
        return
    r2max = 4.0 * h * h
    xa, xb, za, zb = cell_window(cell[j], nx, nz, period)
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = x[j] - sh   # the marker seen from this column's images
        i0, i1 = column_slice(cell_start, col, za, zb, nz)
        for i in range(i0, i1):
            dx = xs - x[i]
            dz = z[j] - z[i]
            if dx * dx + dz * dz < r2max:
                shift[i, 0] = 1.0


def shift_of_at(i, kind, h, dp, a, sums, shift):
    """The shift of fluid particle i, its component along grad C taken out where it is
    marked near the surface (shift_mark_at, after shift[:, 0] = 0). A shift made every N
    steps takes N A for ``a`` and N dp for ``dp`` (the cap)."""
    surface = shift[i, 0] != 0.0
    shift[i, 0] = 0.0
    shift[i, 1] = 0.0
    if kind[i] != FLUID or sums[i, 0] < FREE_C:
        return
    coef = a * h * h
    cap = SHIFT_MAX * dp
    gcx = sums[i, 1]
    gcz = sums[i, 2]
    sx = -coef * gcx
    sz = -coef * gcz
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


def shift_apply_at(i, x, z, u, w, rho, uh, wh, rhoh, sums, shift):
    sx = shift[i, 0]
    sz = shift[i, 1]
    if sx == 0.0 and sz == 0.0:
        return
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


# ---------------------------------------------------------------- integrators (integrator.py)
def verlet_at(i, x, z, u, w, rho, up, wp, rhop, kind, ax, az, drho, xu, xw,
              dt, euler, gx, gz, rho0, paddle_u, paddle_w):
    k = kind[i]
    dt2 = 0.5 * dt * dt
    if k == FLUID:
        a_x = ax[i] + gx
        a_z = az[i] + gz
        x[i] += dt * (u[i] + xu[i]) + dt2 * a_x
        z[i] += dt * (w[i] + xw[i]) + dt2 * a_z
        if euler:
            un = u[i] + dt * a_x
            wn = w[i] + dt * a_z
            rn = rho[i] + dt * drho[i]
        else:
            un = up[i] + 2.0 * dt * a_x
            wn = wp[i] + 2.0 * dt * a_z
            rn = rhop[i] + 2.0 * dt * drho[i]
        up[i] = u[i]
        wp[i] = w[i]
        rhop[i] = rho[i]
        u[i] = un
        w[i] = wn
        rho[i] = rn
    elif k == WALL or k == PADDLE:
        if euler:
            rn = rho[i] + dt * drho[i]
        else:
            rn = rhop[i] + 2.0 * dt * drho[i]
        if rn < rho0:
            rn = rho0
        rhop[i] = rho[i] if rho[i] >= rho0 else rho0
        rho[i] = rn
        if k == PADDLE:
            x[i] += dt * paddle_u
            z[i] += dt * paddle_w
            u[i] = paddle_u
            w[i] = paddle_w


def kdk_at(i, x, z, u, w, rho, uh, wh, rhoh, kind, ax, az, drho, xu, xw,
           dt, dt_prev, gx, gz, rho0, paddle_u, paddle_w):
    k = kind[i]
    if k == FLUID:
        a_x = ax[i] + gx
        a_z = az[i] + gz
        kick = 0.5 * (dt_prev + dt)
        un = uh[i] + kick * a_x
        wn = wh[i] + kick * a_z
        rn = rhoh[i] + kick * drho[i]
        x[i] += dt * (un + xu[i])
        z[i] += dt * (wn + xw[i])
        uh[i] = un
        wh[i] = wn
        rhoh[i] = rn
        u[i] = un + 0.5 * dt * a_x
        w[i] = wn + 0.5 * dt * a_z
        rho[i] = rn + 0.5 * dt * drho[i]
    elif k == WALL or k == PADDLE:
        rn = rhoh[i] + 0.5 * (dt_prev + dt) * drho[i]
        if rn < rho0:
            rn = rho0
        rhoh[i] = rn
        rp = rn + 0.5 * dt * drho[i]
        rho[i] = rp if rp >= rho0 else rho0
        if k == PADDLE:
            x[i] += dt * paddle_u
            z[i] += dt * paddle_w
            u[i] = paddle_u
            w[i] = paddle_w


def mirror(pos, vel, velh, plane, inward):
    if vel * inward < 0.0:
        vel = -vel
    if velh * inward < 0.0:
        velh = -velh
    return 2.0 * plane - pos, vel, velh


def reflect_at(i, x, z, u, w, uh, wh, kind, xlo, xhi, zlo, holes):
    """Mirror fluid particle i back inside; returns the number of crossings undone."""
    if kind[i] != FLUID:
        return 0
    count = 0
    if x[i] < xlo:
        x[i], u[i], uh[i] = mirror(x[i], u[i], uh[i], xlo, 1.0)
        count += 1
    elif x[i] > xhi:
        x[i], u[i], uh[i] = mirror(x[i], u[i], uh[i], xhi, -1.0)
        count += 1
    if z[i] < zlo:
        open_bed = False
        for k in range(holes.shape[0]):
            if holes[k, 0] <= x[i] <= holes[k, 1]:
                open_bed = True
        if not open_bed:
            z[i], w[i], wh[i] = mirror(z[i], w[i], wh[i], zlo, 1.0)
            count += 1
    return count


def wrap_at(i, x, x0, period):
    """A particle that left a periodic domain [x0, x0 + period) comes back in at the other
    end."""
    if x[i] < x0:
        x[i] += period
    elif x[i] >= x0 + period:
        x[i] -= period


# ---------------------------------------------------------------- sponge (parts/sponge.py)
def sponge_at(i, x, u, w, kind, ax, az, x_s, l_s, alpha_s, u_t):
    if kind[i] == FLUID and x[i] > x_s and x[i] < x_s + l_s:
        mu = alpha_s * (x[i] - x_s) / l_s
        ax[i] -= mu * (u[i] - u_t)
        az[i] -= mu * w[i]


# ---------------------------------------------------------------- packing (core/packing.py)
PACKING_ROWS = 16   # rows below the local top that the near-surface relaxation keeps apart


def concentration_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, c):
    """Kernel sum C = sum_j (m / rho_j) W_ij of a fluid particle, self included (C = 2 for
    the other kinds, which are never relaxed)."""
    if kind[i] != FLUID:
        c[i] = 2.0
        return
    c[i] = mass * kernel_sums(i, x, z, rho, cell, cell_start, nx, nz, period, h, alpha_d)[1]


def interior_flag_at(i, x, z, kind, cell, cell_start, nx, nz, period, h, c, c_surface, flag):
    """flag[i] = 1 for a fluid particle with no particle of kernel sum under c_surface
    within 2h (itself included), else 0."""
    flag[i] = 0
    if kind[i] != FLUID or c[i] < c_surface:
        return
    r2max = 4.0 * h * h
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
                return
    flag[i] = 1


def surface_column(xi, x0, s, nx):
    """The cell column of x (clipped into the grid)."""
    col = int(math.floor((xi - x0) / s))
    if col < 0:
        col = 0
    if col > nx - 1:
        col = nx - 1
    return col


def surface_key(xi, zi, ztop_col, x0, dp, width, nbin):
    """(key, row) of a near-surface particle: its row below the highest fluid particle of
    its column (rows dp apart, the last one open below) and its x bin of ``width``; key =
    bin * PACKING_ROWS + row."""
    row = int(math.floor((ztop_col - zi) / dp + 0.5))
    if row > PACKING_ROWS - 1:
        row = PACKING_ROWS - 1
    b = int(math.floor((xi - x0) / width))
    if b < 0:
        b = 0
    if b > nbin - 1:
        b = nbin - 1
    return b * PACKING_ROWS + row, row


def packing_apply_at(i, x, z, rho, rhoh, kind, c, flag, x0, s, nx, dp, width, nbin, ztop,
                     cnt, sm, rcnt, rsm, mean_c, f_in, f_s):
    """rho_i (and the half-step density) *= the relaxation's factor: interior fluid 1 + (C_i
    - mean C) f_in; near-surface fluid 1 + (mean C of its row in its bin - mean C of its
    row) f_s, where its bin holds at least 8 particles of the row; 1 elsewhere."""
    fac = 1.0
    if flag[i] == 1:
        if f_in > 0.0:
            fac = 1.0 + (c[i] - mean_c) * f_in
    elif kind[i] == FLUID and f_s > 0.0:
        key, row = surface_key(x[i], z[i], ztop[surface_column(x[i], x0, s, nx)], x0, dp,
                               width, nbin)
        if cnt[key] >= 8.0:
            fac = 1.0 + (sm[key] / cnt[key] - rsm[row] / max(rcnt[row], 1.0)) * f_s
    rho[i] *= fac
    rhoh[i] *= fac


# ---------------------------------------------------------------- current (parts/current.py)
def hydrostatic_rho(z, depth, rho0, g, B):
    """Inverse Tait EOS of p = rho0 g (depth - z) (``scene.hydrostatic_density`` without
    its clip at p >= 0: the buffers lie under water)."""
    return rho0 * (1.0 + rho0 * g * (depth - z) / B) ** (1.0 / 7.0)


def buffer_impose_at(i, x, z, u, w, rho, uh, wh, rhoh, kind, ui, wi, uo, wo, dt, depth,
                     rho0, g, B):
    """A buffer particle moves dt with its imposed velocity (inlet ui, wi; outlet uo, wo)
    and takes the hydrostatic density; any other particle is left alone."""
    k = kind[i]
    if k == BUFFER_IN or k == BUFFER_OUT:
        if k == BUFFER_IN:
            uu, ww = ui, wi
        else:
            uu, ww = uo, wo
        x[i] += dt * uu
        z[i] += dt * ww
        u[i] = uu
        w[i] = ww
        uh[i] = uu
        wh[i] = ww
        r = hydrostatic_rho(z[i], depth, rho0, g, B)
        rho[i] = r
        rhoh[i] = r


def buffer_transition_at(i, x, z, rho, rhoh, kind, in_a, in_b, out_a, out_b, z_bottom, shift,
                         depth, rho0, g, B):
    """Particle i's change of kind after a step; returns which (0 none, 1 inlet buffer to
    fluid above the bed, 2 fluid to outlet buffer, 3 outlet recycled to the inlet's
    bottom by -shift in x, 4 fluid pushed back into the inlet buffer). A fluid particle
    that becomes a buffer particle takes the hydrostatic density."""
    k = kind[i]
    if k == BUFFER_IN:
        if z[i] > 0.0:
            kind[i] = FLUID
            return 1
        return 0
    if k == BUFFER_OUT:
        if z[i] < z_bottom:
            x[i] -= shift
            kind[i] = BUFFER_IN
            return 3
        return 0
    if k == FLUID and z[i] < 0.0:
        code = 0
        if out_a <= x[i] <= out_b:
            kind[i] = BUFFER_OUT
            code = 2
        elif in_a <= x[i] <= in_b:
            kind[i] = BUFFER_IN
            code = 4
        if code > 0:
            r = hydrostatic_rho(z[i], depth, rho0, g, B)
            rho[i] = r
            rhoh[i] = r
        return code
    return 0


def lid_at(i, z, w, wh, kind, z_lid):
    """The rigid lid: fluid above z_lid has no vertical velocity."""
    if kind[i] == FLUID and z[i] > z_lid:
        w[i] = 0.0
        wh[i] = 0.0


def bed_bin(xi, zi, ki, lo, width, nbin, zmax):
    """The bin (of width ``width`` from x = lo) of a fluid particle at (xi, zi) with
    0 < z < zmax, or -1: the bins in which the fluid's departure from hydrostatic is
    averaged. Scalars in, since a body inlined into a loop over every particle pays the
    reference counts of each array it takes (docs/notes/step-cost.md)."""
    if ki == FLUID and zi > 0.0 and zi < zmax:
        b = int(math.floor((xi - lo) / width))
        if 0 <= b < nbin:
            return b
    return -1


def departure_bin(xi, ki, k_a, lo, width, nbin):
    """The bin whose departure from hydrostatic a particle of kind ki at xi takes, or -1:
    buffer particles of kind k_a (x clipped into the bins' range: the channel leans beyond
    them) and imposed-pressure walls whose x lies in the bins. They take rho = rho_h(z) +
    the departure of their bin."""
    if ki == k_a or ki == WALL_IMPOSED:
        b = int(math.floor((xi - lo) / width))
        if ki != k_a and (b < 0 or b >= nbin):
            return -1
        if b < 0:
            return 0
        if b >= nbin:
            return nbin - 1
        return b
    return -1


# ---------------------------------------------------------------- probes (probes.py)
def fluid_fraction(px, pz, x, z, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period, h, mass,
                   alpha_d):
    xa, xb, za, zb = cell_window(point_cell(px, pz, x0, z0, inv_s, nx, nz), nx, nz, period)
    r2max = 4.0 * h * h
    s = 0.0
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = px - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            if kind[j] != FLUID:
                continue
            dx = xs - x[j]
            dz = pz - z[j]
            r2 = dx * dx + dz * dz
            if r2 < r2max:
                s += mass / rho[j] * kernel_w(math.sqrt(r2) / h, alpha_d)
    return s


def gauge_at(g, gx, ztop, zbot, dz, x, z, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,
             h, mass, alpha_d, out):
    prev = fluid_fraction(gx[g], ztop, x, z, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,
                          h, mass, alpha_d)
    zs = math.nan
    zc = ztop
    while zc > zbot:
        zn = zc - dz
        fn = fluid_fraction(gx[g], zn, x, z, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,
                            h, mass, alpha_d)
        if fn >= 0.5:
            if prev >= 0.5:
                zs = zc
            else:
                zs = zn + dz * (fn - 0.5) / (fn - prev)
            break
        prev = fn
        zc = zn
    out[g] = zs


def point_at(k, px, pz, x, z, u, w, p, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,
             h, mass, alpha_d, out_u, out_w, out_p):
    r2max = 4.0 * h * h
    xa, xb, za, zb = cell_window(point_cell(px[k], pz[k], x0, z0, inv_s, nx, nz), nx, nz, period)
    su = 0.0
    sw = 0.0
    sp = 0.0
    s = 0.0
    for rx in range(xa, xb + 1):
        col, sh = column_wrap(rx, nx, period)
        xs = px[k] - sh   # the receiver seen from this column's images
        j0, j1 = column_slice(cell_start, col, za, zb, nz)
        for j in range(j0, j1):
            if kind[j] != FLUID:
                continue
            dx = xs - x[j]
            dz = pz[k] - z[j]
            r2 = dx * dx + dz * dz
            if r2 < r2max:
                wv = mass / rho[j] * kernel_w(math.sqrt(r2) / h, alpha_d)
                s += wv
                su += wv * u[j]
                sw += wv * w[j]
                sp += wv * p[j]
    if s < 0.5:
        out_u[k] = math.nan
        out_w[k] = math.nan
        out_p[k] = math.nan
    else:
        out_u[k] = su / s
        out_w[k] = sw / s
        out_p[k] = sp / s
