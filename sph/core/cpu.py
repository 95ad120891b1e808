"""The CPU backend's loops: ``prange`` over particles (or gauges), each iteration one body
of the one source (``sph/core/physics.py``), compiled with Numba by
:func:`sph.core.build.family`.

``F64`` is the float64 family, compiled at import (lazily, on first call, and cached on
disk); :func:`family_for` gives the family of a ``physics.precision`` (``mixed``: the pair
pass in float32). Only the pair pass differs between the two: the other loops are the
float64 family's in both.

The symmetric pair pass (``compute_rates_sym``) is the CPU's own loop order, evaluating each
pair once and sending its terms to both particles; its terms are the one source's.
"""
from __future__ import annotations

import math  # noqa: F401  (in the families' globals)

from .._numba import njit, njit_parallel, prange
from .build import family, physics_functions


# ---------------------------------------------------------------- the loops
def equation_of_state(rho, rho0, c0, gz, p, cs, pr, irho, hq):
    for i in prange(rho.shape[0]):
        eos_at(i, rho, rho0, c0, gz, p, cs, pr, irho, hq)  # noqa: F821


def compute_rates(x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz, period,
                  h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw, corr, gc, rho_g,
                  ax, az, drho, xu, xw, mu_max, ss):
    for i in prange(x.shape[0]):
        rates_at(i, x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz, period,  # noqa: F821
                 h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw, corr, gc, rho_g,
                 ax, az, drho, xu, xw, mu_max, ss)


def compute_rates_sym(x, z, u, w, rho, pr, cs, irho, hq, kind, cell_start, nx, nz, period,
                      h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw,
                      corr, gc, rho_g, ax, az, drho, xu, xw, mu_max, ss, chunks, acc):
    n = x.shape[0]
    hf, r2max, eta2, inv_h, adf, af, awf, dd = pair_constants(h, alpha_d, alpha, alpha_wall,  # noqa: F821
                                                               delta, c0)
    xsph = eps != 0.0   # with eps = 0 the XSPH sums are zero: skip them
    # corr is read only when not plain; a build without CORRECTED compiles the plain terms
    plain = not CORRECTED or (gc == 0 and rho_g == 0.0)  # noqa: F821
    split = rho_g > 0.0   # the hydrostatic split's rows read only with it on
    # shifting's sums (physics.shift_sums_at) in the same pass, each pair's both sides, the
    # particle's own term in C added at the end
    shifted = SHIFTED and ss.shape[0] > 1  # noqa: F821
    # and the correction matrix's (physics.correction_lag, a corrected build's), both sides of
    # each pair too
    lagm = CORRECTED and shifted and ss.shape[1] > 9  # noqa: F821
    for i in prange(n):
        for m in range(6):
            acc[i, m] = 0.0
        if shifted:
            for m in range(ss.shape[1]):
                ss[i, m] = 0.0
    nch = chunks.shape[0] - 1
    # periodic in x, the last chunk writes into the first: with an odd number of chunks it
    # would run beside it in phase 0, so it runs alone, in a third phase
    last_alone = period > 0.0 and nch % 2 == 1
    nph = nch - 1 if last_alone else nch
    for phase in range(3):
        if phase < 2:
            count = (nph - phase + 1) // 2
        else:
            count = 1 if last_alone else 0
        for cc in prange(count):
            ch = 2 * cc + phase if phase < 2 else nch - 1
            for cx in range(chunks[ch], chunks[ch + 1]):
                for cz in range(nz):
                    c = cx * nz + cz
                    # xr: last column of the half window; rows za..zb-1
                    _, xr, za, zb = cell_window(c, nx, nz, period)  # noqa: F821
                    for i in range(cell_start[c], cell_start[c + 1]):
                        ki = kind[i]
                        fi = ki == FLUID  # noqa: F821
                        mi = is_moving(ki)  # noqa: F821
                        wi = ki == WALL or ki == PADDLE  # noqa: F821
                        xi, zi, ui, wvi, uci, wci, rhoi, rhoif, pri, ci, hqi = receiver(  # noqa: F821
                            i, x, z, u, w, rho, pr, cs, hq, xsu, xsw)
                        if plain:
                            row_i = (F(0.0), F(0.0), F(0.0), F(0.0), F(0.0))  # noqa: F821
                        else:
                            row_i = corrected_row(i, corr, split)  # noqa: F821
                        iri = F(irho[i])  # noqa: F821
                        sax = 0.0
                        saz = 0.0
                        sdr = 0.0
                        sxu = 0.0
                        sxw = 0.0
                        smu = 0.0
                        sc = 0.0
                        scx = 0.0
                        scz = 0.0
                        smxx = 0.0
                        smxz = 0.0
                        smzz = 0.0
                        swl = 0.0
                        sux = 0.0
                        suz = 0.0
                        swx = 0.0
                        swz = 0.0
                        srx = 0.0
                        srz = 0.0
                        for rx in range(cx, xr + 1):
                            col, sh = column_wrap(rx, nx, period)  # noqa: F821
                            xs = xi - sh   # the receiver seen from this column's images
                            j0, j1 = column_slice(cell_start, col, za, zb, nz)  # noqa: F821
                            if rx == cx:
                                j0 = i + 1
                            for j in range(j0, j1):
                                dx = F(xs - x[j])  # noqa: F821
                                dz = F(zi - z[j])  # noqa: F821
                                r2 = dx * dx + dz * dz
                                if r2 >= r2max:
                                    continue
                                kj = kind[j]
                                fj = kj == FLUID  # noqa: F821
                                mj = is_moving(kj)  # noqa: F821
                                wj = kj == WALL or kj == PADDLE  # noqa: F821
                                # who takes anything from this pair
                                ti = fi or (wi and mj)
                                tj = fj or (wj and mi)
                                if not (ti or tj):
                                    continue
                                q = math.sqrt(r2) * inv_h
                                f = kernel_f(q, adf, hf)  # noqa: F821
                                du = F(ui - u[j])  # noqa: F821
                                dw = F(wvi - w[j])  # noqa: F821
                                vr = du * dx + dw * dz
                                if shifted and (fi or fj):
                                    wq = kernel_w(q, adf)  # noqa: F821
                                    drj = rho[j] - rhoi
                                    if fi:   # i receives: grad_i W = f (dx, dz), j's volume
                                        vj = mass / rho[j]
                                        gxs = vj * f * dx
                                        gzs = vj * f * dz
                                        sc += vj * wq
                                        scx += gxs
                                        scz += gzs
                                        if mj:
                                            sux -= du * gxs
                                            suz -= du * gzs
                                            swx -= dw * gxs
                                            swz -= dw * gzs
                                            srx += drj * gxs
                                            srz += drj * gzs
                                        elif lagm:
                                            swl = 1.0
                                        if lagm:
                                            smxx -= gxs * dx
                                            smxz -= gxs * dz
                                            smzz -= gzs * dz
                                    if fj:   # j receives: grad_j W = -f (dx, dz), i's volume
                                        vi = mass / rhoi
                                        gxs = vi * f * dx
                                        gzs = vi * f * dz
                                        ss[j, 0] += vi * wq
                                        ss[j, 1] -= gxs
                                        ss[j, 2] -= gzs
                                        if mi:
                                            ss[j, 3] -= du * gxs
                                            ss[j, 4] -= du * gzs
                                            ss[j, 5] -= dw * gxs
                                            ss[j, 6] -= dw * gzs
                                            ss[j, 7] += drj * gxs
                                            ss[j, 8] += drj * gzs
                                        elif lagm:
                                            ss[j, 12] = 1.0
                                        if lagm:   # grad_j W = -f (dx, dz), r_i - r_j = (dx, dz)
                                            ss[j, 9] -= gxs * dx
                                            ss[j, 10] -= gxs * dz
                                            ss[j, 11] -= gzs * dz
                                if plain:
                                    if xsu is not None:
                                        cont = (F(uci - u[j] - xsu[j]) * dx  # noqa: F821
                                                + F(wci - w[j] - xsw[j]) * dz) * f  # noqa: F821
                                    else:
                                        cont = vr * f
                                    if ti:
                                        sdr += cont
                                    if tj:
                                        acc[j, 2] += cont
                                    if not (fi or fj):
                                        continue    # a wall-buffer pair: continuity only
                                    mu = viscous_mu(vr, r2, hf, eta2)  # noqa: F821
                                    pij = pri + F(pr[j])  # noqa: F821
                                    both = mi and mj
                                    if vr < F(0.0):  # noqa: F821
                                        a_ij = af if both else awf
                                        pij -= viscous_pi(a_ij, ci, F(cs[j]), rhoif,  # noqa: F821
                                                          F(rho[j]), mu)  # noqa: F821
                                    fx = pij * f * dx
                                    fz = pij * f * dz
                                    fxj = fx
                                    fzj = fz
                                else:
                                    if xsu is not None:
                                        cu = F(uci - u[j] - xsu[j])  # noqa: F821
                                        cw = F(wci - w[j] - xsw[j])  # noqa: F821
                                    else:
                                        cu = du
                                        cw = dw
                                    if not (fi or fj):   # a wall-buffer pair: continuity only
                                        cont = (cu * dx + cw * dz) * f
                                        if ti:
                                            sdr += cont
                                        if tj:
                                            acc[j, 2] += cont
                                        continue
                                    mu = viscous_mu(vr, r2, hf, eta2)  # noqa: F821
                                    both = mi and mj
                                    vis = F(0.0)  # noqa: F821
                                    if vr < F(0.0):  # noqa: F821
                                        a_ij = af if both else awf
                                        vis = viscous_pi(a_ij, ci, F(cs[j]), rhoif,  # noqa: F821
                                                         F(rho[j]), mu)  # noqa: F821
                                    cont, contj, fx, fz, fxj, fzj = corrected_terms(  # noqa: F821
                                        row_i, j, pri, F(pr[j]), vis, cu, cw, f * dx,  # noqa: F821
                                        f * dz, corr, gc, split, fj)
                                    if ti:
                                        sdr += cont
                                    if tj:
                                        acc[j, 2] += contj
                                amu = -mu if mu < F(0.0) else mu  # noqa: F821
                                if fi:
                                    sax -= fx
                                    saz -= fz
                                    if amu > smu:
                                        smu = amu
                                if fj:
                                    acc[j, 0] += fxj
                                    acc[j, 1] += fzj
                                    if amu > acc[j, 5]:
                                        acc[j, 5] = amu
                                if both:
                                    if xsph:
                                        wk = xsph_weight(q, adf, rhoif, F(rho[j]))  # noqa: F821
                                        if fi:
                                            sxu -= du * wk
                                            sxw -= dw * wk
                                        if fj:
                                            acc[j, 3] += du * wk
                                            acc[j, 4] += dw * wk
                                    if fi and fj:
                                        hqj = F(hq[j])  # noqa: F821
                                        sdr += dd * diffusion(F(rhoi - rho[j]),  # noqa: F821
                                                              F(irho[j]), hqi, hqj, dz) * f  # noqa: F821
                                        acc[j, 2] += dd * diffusion(F(rho[j] - rhoi), iri,  # noqa: F821
                                                                    hqj, hqi, -dz) * f
                        acc[i, 0] += sax
                        acc[i, 1] += saz
                        acc[i, 2] += sdr
                        acc[i, 3] += sxu
                        acc[i, 4] += sxw
                        if smu > acc[i, 5]:
                            acc[i, 5] = smu
                        if shifted and fi:
                            ss[i, 0] += sc
                            ss[i, 1] += scx
                            ss[i, 2] += scz
                            ss[i, 3] += sux
                            ss[i, 4] += suz
                            ss[i, 5] += swx
                            ss[i, 6] += swz
                            ss[i, 7] += srx
                            ss[i, 8] += srz
                            if lagm:
                                ss[i, 9] += smxx
                                ss[i, 10] += smxz
                                ss[i, 11] += smzz
                                if swl > 0.0:
                                    ss[i, 12] = 1.0
    em = eps * mass
    if shifted:
        w0 = kernel_w(F(0.0), adf)  # noqa: F821
        for i in prange(n):
            if kind[i] == FLUID:  # noqa: F821
                ss[i, 0] += mass / rho[i] * w0   # the particle's own term
            else:
                no_shift_sums_at(i, ss)  # noqa: F821
    for i in prange(n):
        ax[i] = mass * acc[i, 0]
        az[i] = mass * acc[i, 1]
        if CORRECTED and rho_g > 0.0 and kind[i] == FLUID:  # noqa: F821
            az[i] += corr[i, 3] * rho_g * irho[i]   # the split's exact part, -grad p_h / rho_i
        drho[i] = mass * acc[i, 2]
        xu[i] = em * acc[i, 3]
        xw[i] = em * acc[i, 4]
        mu_max[i] = acc[i, 5]


def step_bounds(ax, az, mu_max, kind, gx, gz):
    amax = 0.0
    mmax = 0.0
    for i in range(ax.shape[0]):
        if kind[i] == FLUID:  # noqa: F821
            a = accel2(ax[i], az[i], gx, gz)  # noqa: F821
            if a > amax:
                amax = a
            if mu_max[i] > mmax:
                mmax = mu_max[i]
    return math.sqrt(amax), mmax


def shepard_filter(x, z, rho, kind, cell, cell_start, nx, nz, period, h, alpha_d, out):
    for i in prange(x.shape[0]):
        shepard_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, alpha_d, out)  # noqa: F821


def extrapolate_wall_pressure(x, z, rho, p, kind, cell, cell_start, nx, nz, period, h, alpha_d,
                              rho0, c0, gx, gz, paddle_ax, paddle_az, cs, pr, irho, hq):
    for i in prange(x.shape[0]):
        wall_pressure_at(i, x, z, rho, p, kind, cell, cell_start, nx, nz, period, h, alpha_d,  # noqa: F821
                         rho0, c0, gx, gz, paddle_ax, paddle_az, cs, pr, irho, hq)


def correction(x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, theta,
               mean_form, taper, rho_g, z_s, out):
    for i in prange(x.shape[0]):
        correction_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass,  # noqa: F821
                      alpha_d, theta, mean_form, taper, rho_g, z_s, out)


def correction_from_sums(z, rho, kind, h, theta, mean_form, taper, rho_g, z_s, ss, out):
    for i in prange(z.shape[0]):
        correction_from_sums_at(i, z, rho, kind, h, theta, mean_form, taper, rho_g, z_s, ss,  # noqa: F821
                                out)


def correction_keep(kind, out):
    for i in prange(kind.shape[0]):
        correction_keep_at(i, kind, out)  # noqa: F821


def wrap_periodic(x, x0, period):
    for i in prange(x.shape[0]):
        wrap_at(i, x, x0, period)  # noqa: F821


def shift_sums(x, z, u, w, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, out):
    for i in prange(x.shape[0]):
        shift_sums_at(i, x, z, u, w, rho, kind, cell, cell_start, nx, nz, period, h, mass,  # noqa: F821
                      alpha_d, out)


def apply_shift(x, z, u, w, rho, uh, wh, rhoh, kind, cell, cell_start, nx, nz, period, h, dp, a,
                sums, shift):
    n = x.shape[0]
    for i in prange(n):
        shift[i, 0] = 0.0
    for j in prange(n):   # the surface layer marks its neighbours: a pass over that layer only
        shift_mark_at(j, x, z, cell, cell_start, nx, nz, period, h, sums, shift)  # noqa: F821
    for i in prange(n):
        shift_of_at(i, kind, h, dp, a, sums, shift)  # noqa: F821
    for i in prange(n):
        shift_apply_at(i, x, z, u, w, rho, uh, wh, rhoh, sums, shift)  # noqa: F821


def verlet_step(x, z, u, w, rho, up, wp, rhop, kind, ax, az, drho, xu, xw,
                dt, euler, gx, gz, rho0, paddle_u, paddle_w):
    for i in prange(x.shape[0]):
        verlet_at(i, x, z, u, w, rho, up, wp, rhop, kind, ax, az, drho, xu, xw,  # noqa: F821
                  dt, euler, gx, gz, rho0, paddle_u, paddle_w)


def kdk_step(x, z, u, w, rho, uh, wh, rhoh, kind, ax, az, drho, xu, xw,
             dt, dt_prev, gx, gz, rho0, paddle_u, paddle_w):
    for i in prange(x.shape[0]):
        kdk_at(i, x, z, u, w, rho, uh, wh, rhoh, kind, ax, az, drho, xu, xw,  # noqa: F821
               dt, dt_prev, gx, gz, rho0, paddle_u, paddle_w)


def reflect_at_walls(x, z, u, w, uh, wh, kind, xlo, xhi, zlo, holes):
    count = 0
    for i in prange(x.shape[0]):
        count += reflect_at(i, x, z, u, w, uh, wh, kind, xlo, xhi, zlo, holes)  # noqa: F821
    return count


def sponge_forces(x, u, w, kind, ax, az, x_s, l_s, alpha_s, u_t):
    for i in prange(x.shape[0]):
        sponge_at(i, x, u, w, kind, ax, az, x_s, l_s, alpha_s, u_t)  # noqa: F821


def sample_gauges(gx, ztop, zbot, dz, x, z, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,
                  h, mass, alpha_d, out):
    for g in prange(gx.shape[0]):
        gauge_at(g, gx, ztop, zbot, dz, x, z, rho, kind, cell_start, x0, z0, inv_s, nx,  # noqa: F821
                 nz, period, h, mass, alpha_d, out)


def sample_points(px, pz, x, z, u, w, p, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,
                  h, mass, alpha_d, out_u, out_w, out_p):
    for k in prange(px.shape[0]):
        point_at(k, px, pz, x, z, u, w, p, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period,  # noqa: F821
                 h, mass, alpha_d, out_u, out_w, out_p)


def packing_concentration(x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d,
                          c):
    for i in prange(x.shape[0]):
        concentration_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass,  # noqa: F821
                         alpha_d, c)


def packing_interior(x, z, kind, cell, cell_start, nx, nz, period, h, c, c_surface, flag):
    for i in prange(x.shape[0]):
        interior_flag_at(i, x, z, kind, cell, cell_start, nx, nz, period, h, c, c_surface,  # noqa: F821
                         flag)


def packing_surface_sums(x, z, kind, c, flag, x0, s, nx, dp, width, nbin, ztop, cnt, sm, rcnt,
                         rsm):
    """The near-surface fluid's top of each column (``ztop``, from -inf), then its count
    and sum of C by (bin, row) key and by row, in the order of the particles."""
    n = x.shape[0]
    for i in range(n):
        if kind[i] == FLUID and flag[i] == 0:  # noqa: F821
            col = surface_column(x[i], x0, s, nx)  # noqa: F821
            if z[i] > ztop[col]:
                ztop[col] = z[i]
    for i in range(n):
        if kind[i] == FLUID and flag[i] == 0:  # noqa: F821
            key, row = surface_key(x[i], z[i], ztop[surface_column(x[i], x0, s, nx)], x0, dp,  # noqa: F821
                                   width, nbin)
            cnt[key] += 1.0
            sm[key] += c[i]
            rcnt[row] += 1.0
            rsm[row] += c[i]


def packing_apply(x, z, rho, rhoh, kind, c, flag, x0, s, nx, dp, width, nbin, ztop, cnt, sm,
                  rcnt, rsm, mean_c, f_in, f_s):
    for i in prange(x.shape[0]):
        packing_apply_at(i, x, z, rho, rhoh, kind, c, flag, x0, s, nx, dp, width, nbin, ztop,  # noqa: F821
                         cnt, sm, rcnt, rsm, mean_c, f_in, f_s)


def current_collect(kind, z, idx):
    """Indices of the buffer particles and of the fluid below the bed's plane z = 0 into
    ``idx``; returns how many. The current's hooks then touch these few hundred particles
    only. A loop over every particle that stores under a condition is what they were
    before, and Numba vectorises such a loop with masked stores, which run some 300 times
    slower than a plain loop on the AMD EPYC machine measured here (35 000 particles: 0.46
    ms a call against 0.03 ms; docs/notes/step-cost.md). This loop stores into ``idx`` at a
    running count, which keeps it scalar."""
    m = 0
    for i in range(kind.shape[0]):
        k = kind[i]
        if k == BUFFER_IN or k == BUFFER_OUT or (k == FLUID and z[i] < 0.0):  # noqa: F821
            idx[m] = i
            m += 1
    return m


def current_impose(idx, m, x, z, u, w, rho, uh, wh, rhoh, kind, ui, wi, uo, wo, dt, depth,
                   rho0, g, B):
    for a in range(m):
        buffer_impose_at(idx[a], x, z, u, w, rho, uh, wh, rhoh, kind, ui, wi, uo, wo, dt,  # noqa: F821
                         depth, rho0, g, B)


def current_transitions(idx, m, x, z, rho, rhoh, kind, in_a, in_b, out_a, out_b, z_bottom,
                        shift, depth, rho0, g, B, counts):
    """counts[c - 1] += 1 for each change c of buffer_transition_at."""
    for a in range(m):
        c = buffer_transition_at(idx[a], x, z, rho, rhoh, kind, in_a, in_b, out_a, out_b,  # noqa: F821
                                 z_bottom, shift, depth, rho0, g, B)
        if c > 0:
            counts[c - 1] += 1


def current_lid(z, w, wh, kind, z_lid):
    for i in range(z.shape[0]):
        lid_at(i, z, w, wh, kind, z_lid)  # noqa: F821


def current_bed_departure(x, z, rho, kind, lo, width, nbin, zmax, depth, rho0, g, B, acc, cnt):
    """Per bin: the sum and count of the fluid's density departure from hydrostatic."""
    for i in range(x.shape[0]):
        b = bed_bin(x[i], z[i], kind[i], lo, width, nbin, zmax)  # noqa: F821
        if b >= 0:
            acc[b] += rho[i] - hydrostatic_rho(z[i], depth, rho0, g, B)  # noqa: F821
            cnt[b] += 1.0


def current_add_departure(x, z, rho, rhoh, kind, k_a, lo, width, nbin, dep, depth, rho0, g, B):
    for i in range(x.shape[0]):
        b = departure_bin(x[i], kind[i], k_a, lo, width, nbin)  # noqa: F821
        if b >= 0:
            r = hydrostatic_rho(z[i], depth, rho0, g, B) + dep[b]  # noqa: F821
            rho[i] = r
            rhoh[i] = r


# loops that write one scalar result are serial (a reduction)
_SERIAL = ("step_bounds", "current_collect", "current_impose", "current_transitions",
           "current_lid", "current_bed_departure", "current_add_departure",
           "packing_surface_sums")
_PAIR_PASS = ("compute_rates", "compute_rates_sym")
_LOOPS = (equation_of_state, compute_rates, compute_rates_sym, step_bounds, shepard_filter,
          extrapolate_wall_pressure, correction, correction_from_sums, correction_keep, wrap_periodic, shift_sums, apply_shift, verlet_step, kdk_step,
          reflect_at_walls, sponge_forces, sample_gauges, sample_points, current_collect,
          current_impose, current_transitions, current_lid, current_bed_departure,
          current_add_departure, packing_concentration, packing_interior,
          packing_surface_sums, packing_apply)


def _inline(fn):
    return njit(inline="always")(fn)


def _body(fn):
    """The gather pass's bodies: compiled as functions of their own (Numba's inlining
    refuses a body that calls a body with this many arguments); one call a particle."""
    return njit(fn)


_BODIES = ("rates_at", "fluid_rates_at", "wall_rates_at")


def _build(precision: str, loops, corrected=False, periodic=False, shifted=False):
    funcs = [(fn, _body if fn.__name__ in _BODIES else _inline) for fn in physics_functions()]
    funcs += [(fn, njit if fn.__name__ in _SERIAL else njit_parallel) for fn in loops]
    tag = f"cpu_{precision}" + ("_corrected" if corrected else "") + \
        ("_periodic" if periodic else "") + ("_shifted" if shifted else "")
    return family(funcs, tag, precision,
                  extra={"CORRECTED": bool(corrected), "PERIODIC": bool(periodic),
                         "SHIFTED": bool(shifted)})


# the default build: the plain pair terms and clipped windows (a scene with the correction
# or the split, or periodic in x, takes a build of its own: family_for)
F64 = _build("float64", _LOOPS)
_FAMILIES = {("float64", False, False, False): F64}


def family_for(precision: str = "float64", corrected: bool = False, periodic: bool = False,
               shifted: bool = False):
    """The CPU family of ``physics.precision``, with the pair pass that takes the gradient
    correction and the hydrostatic split (``corrected``) and windows that wrap
    (``periodic``) and a pair pass that sums shifting's gradients (``shifted``): every
    loop for float64, the pair pass alone for mixed (its other loops are float64's). The
    builds without them compile none, so the default pair pass is the plain one (its speed
    is the engine's before them: docs/notes/pair-pass-performance.md)."""
    key = (precision, bool(corrected), bool(periodic), bool(shifted))
    if key not in _FAMILIES:
        loops = _LOOPS if precision == "float64" else [fn for fn in _LOOPS
                                                       if fn.__name__ in _PAIR_PASS]
        _FAMILIES[key] = _build(precision, loops, corrected, periodic, shifted)
    return _FAMILIES[key]
