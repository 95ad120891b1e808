"""The cuda backend's kernels: one thread a particle (or a cell, or a gauge), each calling a
body of the one source (``sph/core/physics.py``), compiled by
:func:`sph.core.build.family` with ``cuda.jit``.

The cell list is a counting sort on the device: the cells' counts by atomic adds, their
prefix sum in one block, the particles scattered into their cells by atomic offsets, then
each cell's few particles put back in the order of their index, so that the order is the
CPU's stable counting sort's, whatever order the atomics ran in (the pair sums then come
out in the CPU gather pass's order).
"""
from __future__ import annotations

from numba import cuda, float64, int64

from ..core.build import family, physics_functions

BLOCK = 256        # threads a block of every particle kernel
SCAN_THREADS = 1024


def k_fill(a, v):
    i = cuda.grid(1)
    if i < a.shape[0]:
        a[i] = v


def k_cells(x, z, x0, z0, inv_s, nx, nz, cell, count):
    i = cuda.grid(1)
    if i < x.shape[0]:
        c = point_cell(x[i], z[i], x0, z0, inv_s, nx, nz)  # noqa: F821
        cell[i] = c
        cuda.atomic.add(count, c + 1, 1)


def k_scan(count, cell_start):
    """cell_start[c] = sum of count[0..c] (count[0] = 0): the inclusive prefix sum, in one
    block of SCAN_THREADS threads, each over a contiguous chunk."""
    part = cuda.shared.array(SCAN_THREADS, dtype=int64)
    t = cuda.threadIdx.x
    m = count.shape[0]
    chunk = (m + SCAN_THREADS - 1) // SCAN_THREADS
    a = t * chunk
    b = min(a + chunk, m)
    s = 0
    for c in range(a, b):
        s += count[c]
    part[t] = s
    cuda.syncthreads()
    if t == 0:
        acc = 0
        for k in range(SCAN_THREADS):
            v = part[k]
            part[k] = acc
            acc += v
    cuda.syncthreads()
    s = part[t]
    for c in range(a, b):
        s += count[c]
        cell_start[c] = s


def k_scatter(cell, cell_start, fill, perm):
    i = cuda.grid(1)
    if i < cell.shape[0]:
        c = cell[i]
        k = cuda.atomic.add(fill, c, 1)
        perm[cell_start[c] + k] = i


def k_order_cells(perm, cell_start):
    """Each cell's particles in the order of their index (insertion sort; a cell holds a
    few), so that perm is the stable counting sort's."""
    c = cuda.grid(1)
    if c < cell_start.shape[0] - 1:
        a = cell_start[c]
        b = cell_start[c + 1]
        for k in range(a + 1, b):
            v = perm[k]
            j = k - 1
            while j >= a and perm[j] > v:
                perm[j + 1] = perm[j]
                j -= 1
            perm[j + 1] = v


def k_gather_rows(src, perm, dst):
    k = cuda.grid(1)
    if k < perm.shape[0]:
        j = perm[k]
        for f in range(src.shape[0]):
            dst[f, k] = src[f, j]


def k_gather_particles(src, perm, dst):
    """dst[k, :] = src[perm[k], :]: a particle-major array (n, m) in the sorted order."""
    k = cuda.grid(1)
    if k < perm.shape[0]:
        j = perm[k]
        for c in range(src.shape[1]):
            dst[k, c] = src[j, c]


def k_gather_int(src, perm, dst):
    k = cuda.grid(1)
    if k < perm.shape[0]:
        dst[k] = src[perm[k]]


def k_eos(rho, rho0, c0, gz, p, cs, pr, irho, hq):
    i = cuda.grid(1)
    if i < rho.shape[0]:
        eos_at(i, rho, rho0, c0, gz, p, cs, pr, irho, hq)  # noqa: F821


def k_wall_pressure(x, z, rho, p, kind, cell, cell_start, nx, nz, period, h, alpha_d, rho0, c0, gx,
                    gz, paddle_ax, paddle_az, cs, pr, irho, hq):
    i = cuda.grid(1)
    if i < x.shape[0]:
        wall_pressure_at(i, x, z, rho, p, kind, cell, cell_start, nx, nz, period, h, alpha_d,  # noqa: F821
                         rho0, c0, gx, gz, paddle_ax, paddle_az, cs, pr, irho, hq)


def k_shepard(x, z, rho, kind, cell, cell_start, nx, nz, period, h, alpha_d, out):
    i = cuda.grid(1)
    if i < x.shape[0]:
        shepard_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, alpha_d, out)  # noqa: F821


def k_take_density(rho, rhoh, rho_f, kdk):
    """rho <- the filtered density; the kdk half-step density shifted by as much."""
    i = cuda.grid(1)
    if i < rho.shape[0]:
        if kdk:
            rhoh[i] += rho_f[i] - rho[i]
        rho[i] = rho_f[i]


def k_shift_mark(x, z, cell, cell_start, nx, nz, period, h, sums, shift):
    j = cuda.grid(1)
    if j < x.shape[0]:
        shift_mark_at(j, x, z, cell, cell_start, nx, nz, period, h, sums, shift)  # noqa: F821


def k_shift_of(kind, h, dp, a, sums, shift):
    i = cuda.grid(1)
    if i < kind.shape[0]:
        shift_of_at(i, kind, h, dp, a, sums, shift)  # noqa: F821


def k_shift_apply(x, z, u, w, rho, uh, wh, rhoh, sums, shift):
    i = cuda.grid(1)
    if i < x.shape[0]:
        shift_apply_at(i, x, z, u, w, rho, uh, wh, rhoh, sums, shift)  # noqa: F821


def k_rates(x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz, period, h, mass,
            alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw, corr, gc, rho_g, ax, az, drho,
            xu, xw, mu_max, ss):
    i = cuda.grid(1)
    if i < x.shape[0]:
        rates_at(i, x, z, u, w, rho, pr, cs, irho, hq, kind, cell, cell_start, nx, nz, period,  # noqa: F821
                 h, mass, alpha, alpha_wall, eps, alpha_d, delta, c0, xsu, xsw, corr, gc, rho_g,
                 ax, az, drho, xu, xw, mu_max, ss)


def k_correction(x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d, theta,
                 mean_form, taper, rho_g, z_s, out):
    i = cuda.grid(1)
    if i < x.shape[0]:
        correction_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass,  # noqa: F821
                      alpha_d, theta, mean_form, taper, rho_g, z_s, out)


def k_correction_from_sums(z, rho, kind, h, theta, mean_form, taper, rho_g, z_s, ss, out):
    i = cuda.grid(1)
    if i < z.shape[0]:
        correction_from_sums_at(i, z, rho, kind, h, theta, mean_form, taper, rho_g, z_s, ss,  # noqa: F821
                                out)


def k_correction_keep(kind, out):
    i = cuda.grid(1)
    if i < kind.shape[0]:
        correction_keep_at(i, kind, out)  # noqa: F821


def k_wrap(x, x0, period):
    i = cuda.grid(1)
    if i < x.shape[0]:
        wrap_at(i, x, x0, period)  # noqa: F821


def k_bounds(ax, az, mu_max, kind, gx, gz, out):
    """out[0] = max |a + g|^2, out[1] = max mu over fluid: a block's maximum in shared
    memory, then one atomic max a block."""
    sa = cuda.shared.array(BLOCK, dtype=float64)
    sm = cuda.shared.array(BLOCK, dtype=float64)
    t = cuda.threadIdx.x
    i = cuda.grid(1)
    a = 0.0
    m = 0.0
    if i < ax.shape[0] and kind[i] == FLUID:  # noqa: F821
        a = accel2(ax[i], az[i], gx, gz)  # noqa: F821
        m = mu_max[i]
    sa[t] = a
    sm[t] = m
    cuda.syncthreads()
    s = BLOCK // 2
    while s > 0:
        if t < s:
            if sa[t + s] > sa[t]:
                sa[t] = sa[t + s]
            if sm[t + s] > sm[t]:
                sm[t] = sm[t + s]
        cuda.syncthreads()
        s //= 2
    if t == 0:
        cuda.atomic.max(out, 0, sa[0])
        cuda.atomic.max(out, 1, sm[0])


def k_kdk(x, z, u, w, rho, uh, wh, rhoh, kind, ax, az, drho, xu, xw, dt, dt_prev, gx, gz,
          rho0, paddle_u, paddle_w):
    i = cuda.grid(1)
    if i < x.shape[0]:
        kdk_at(i, x, z, u, w, rho, uh, wh, rhoh, kind, ax, az, drho, xu, xw,  # noqa: F821
               dt, dt_prev, gx, gz, rho0, paddle_u, paddle_w)


def k_verlet(x, z, u, w, rho, up, wp, rhop, kind, ax, az, drho, xu, xw, dt, euler, gx, gz,
             rho0, paddle_u, paddle_w):
    i = cuda.grid(1)
    if i < x.shape[0]:
        verlet_at(i, x, z, u, w, rho, up, wp, rhop, kind, ax, az, drho, xu, xw,  # noqa: F821
                  dt, euler, gx, gz, rho0, paddle_u, paddle_w)


def k_copy(src, dst):
    i = cuda.grid(1)
    if i < src.shape[0]:
        dst[i] = src[i]


def k_reflect(x, z, u, w, uh, wh, kind, xlo, xhi, zlo, holes, count):
    i = cuda.grid(1)
    if i < x.shape[0]:
        c = reflect_at(i, x, z, u, w, uh, wh, kind, xlo, xhi, zlo, holes)  # noqa: F821
        if c > 0:
            cuda.atomic.add(count, 0, c)


def k_sponge(x, u, w, kind, ax, az, x_s, l_s, alpha_s, u_t):
    i = cuda.grid(1)
    if i < x.shape[0]:
        sponge_at(i, x, u, w, kind, ax, az, x_s, l_s, alpha_s, u_t)  # noqa: F821


def k_gauges(gx, ztop, zbot, dz, x, z, rho, kind, cell_start, x0, z0, inv_s, nx, nz, period, h,
             mass, alpha_d, out):
    g = cuda.grid(1)
    if g < gx.shape[0]:
        gauge_at(g, gx, ztop, zbot, dz, x, z, rho, kind, cell_start, x0, z0, inv_s, nx,  # noqa: F821
                 nz, period, h, mass, alpha_d, out)


def k_packing_concentration(x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass, alpha_d,
                            c):
    i = cuda.grid(1)
    if i < x.shape[0]:
        concentration_at(i, x, z, rho, kind, cell, cell_start, nx, nz, period, h, mass,  # noqa: F821
                         alpha_d, c)


def k_packing_interior(x, z, kind, cell, cell_start, nx, nz, period, h, c, c_surface, flag):
    i = cuda.grid(1)
    if i < x.shape[0]:
        interior_flag_at(i, x, z, kind, cell, cell_start, nx, nz, period, h, c, c_surface,  # noqa: F821
                         flag)


def k_packing_interior_sum(c, flag, out):
    """out[0] += the sum of C over the interior fluid, out[1] += its count: a block's sums
    in shared memory, then one atomic add a block."""
    sc = cuda.shared.array(BLOCK, dtype=float64)
    sn = cuda.shared.array(BLOCK, dtype=float64)
    t = cuda.threadIdx.x
    i = cuda.grid(1)
    a = 0.0
    m = 0.0
    if i < c.shape[0] and flag[i] == 1:
        a = c[i]
        m = 1.0
    sc[t] = a
    sn[t] = m
    cuda.syncthreads()
    s = BLOCK // 2
    while s > 0:
        if t < s:
            sc[t] += sc[t + s]
            sn[t] += sn[t + s]
        cuda.syncthreads()
        s //= 2
    if t == 0:
        cuda.atomic.add(out, 0, sc[0])
        cuda.atomic.add(out, 1, sn[0])


def k_packing_ztop(x, z, kind, flag, x0, s, nx, ztop):
    i = cuda.grid(1)
    if i < x.shape[0] and kind[i] == FLUID and flag[i] == 0:  # noqa: F821
        cuda.atomic.max(ztop, surface_column(x[i], x0, s, nx), z[i])  # noqa: F821


def k_packing_surface_sums(x, z, kind, c, flag, x0, s, nx, dp, width, nbin, ztop, cnt, sm,
                           rcnt, rsm):
    i = cuda.grid(1)
    if i < x.shape[0] and kind[i] == FLUID and flag[i] == 0:  # noqa: F821
        key, row = surface_key(x[i], z[i], ztop[surface_column(x[i], x0, s, nx)], x0, dp,  # noqa: F821
                               width, nbin)
        cuda.atomic.add(cnt, key, 1.0)
        cuda.atomic.add(sm, key, c[i])
        cuda.atomic.add(rcnt, row, 1.0)
        cuda.atomic.add(rsm, row, c[i])


def k_packing_apply(x, z, rho, rhoh, kind, c, flag, x0, s, nx, dp, width, nbin, ztop, cnt, sm,
                    rcnt, rsm, mean_c, f_in, f_s):
    i = cuda.grid(1)
    if i < x.shape[0]:
        packing_apply_at(i, x, z, rho, rhoh, kind, c, flag, x0, s, nx, dp, width, nbin, ztop,  # noqa: F821
                         cnt, sm, rcnt, rsm, mean_c, f_in, f_s)


def k_current_impose(x, z, u, w, rho, uh, wh, rhoh, kind, ui, wi, uo, wo, dt, depth, rho0, g,
                     B):
    i = cuda.grid(1)
    if i < x.shape[0]:
        buffer_impose_at(i, x, z, u, w, rho, uh, wh, rhoh, kind, ui, wi, uo, wo, dt, depth,  # noqa: F821
                         rho0, g, B)


def k_current_transitions(x, z, rho, rhoh, kind, in_a, in_b, out_a, out_b, z_bottom, shift,
                          depth, rho0, g, B, counts):
    i = cuda.grid(1)
    if i < x.shape[0]:
        c = buffer_transition_at(i, x, z, rho, rhoh, kind, in_a, in_b, out_a, out_b,  # noqa: F821
                                 z_bottom, shift, depth, rho0, g, B)
        if c > 0:
            cuda.atomic.add(counts, c - 1, 1)


def k_current_lid(z, w, wh, kind, z_lid):
    i = cuda.grid(1)
    if i < z.shape[0]:
        lid_at(i, z, w, wh, kind, z_lid)  # noqa: F821


def k_current_bed_departure(x, z, rho, kind, lo, width, nbin, zmax, depth, rho0, g, B, acc,
                            cnt):
    i = cuda.grid(1)
    if i < x.shape[0]:
        b = bed_bin(x[i], z[i], kind[i], lo, width, nbin, zmax)  # noqa: F821
        if b >= 0:
            cuda.atomic.add(acc, b, rho[i] - hydrostatic_rho(z[i], depth, rho0, g, B))  # noqa: F821
            cuda.atomic.add(cnt, b, 1.0)


def k_current_add_departure(x, z, rho, rhoh, kind, k_a, lo, width, nbin, dep, depth, rho0, g,
                            B):
    i = cuda.grid(1)
    if i < x.shape[0]:
        b = departure_bin(x[i], kind[i], k_a, lo, width, nbin)  # noqa: F821
        if b >= 0:
            r = hydrostatic_rho(z[i], depth, rho0, g, B) + dep[b]  # noqa: F821
            rho[i] = r
            rhoh[i] = r


KERNELS = (k_fill, k_cells, k_scan, k_scatter, k_order_cells, k_gather_rows,
           k_gather_particles, k_gather_int,
           k_eos, k_wall_pressure, k_shepard, k_take_density, k_shift_mark, k_shift_of,
           k_shift_apply, k_rates, k_correction, k_correction_from_sums, k_correction_keep, k_wrap, k_bounds, k_kdk, k_verlet, k_copy, k_reflect, k_sponge,
           k_gauges, k_packing_concentration, k_packing_interior, k_packing_interior_sum,
           k_packing_ztop, k_packing_surface_sums, k_packing_apply, k_current_impose, k_current_transitions, k_current_lid,
           k_current_bed_departure, k_current_add_departure)
PAIR_KERNELS = ("k_rates",)
# the kernels whose neighbour windows wrap in a periodic domain
WINDOW_KERNELS = ("k_wall_pressure", "k_shepard", "k_shift_mark", "k_rates",
                  "k_correction", "k_gauges", "k_packing_concentration", "k_packing_interior")


def _device(fn):
    return cuda.jit(device=True)(fn)


def build(precision: str = "float64", kernel_jit=None, kernels=KERNELS, corrected=False,
          periodic=False, shifted=False):
    """The cuda family: the one source as device functions, the kernels as kernels.
    ``kernel_jit``: how a kernel is compiled (default ``cuda.jit``; the compile check
    passes its own, to get each kernel's PTX without a device). ``corrected``: the pair
    pass with the gradient correction and the hydrostatic split (a scene with either on);
    ``periodic``: windows that wrap (``tank.periodic``); ``shifted``: the pair pass that
    sums shifting's gradients for the next step's shift (``physics.shifting`` > 0). Without,
    the plain pair terms and the clipped windows alone, which keeps the kernels' registers."""
    kj = kernel_jit or cuda.jit
    funcs = [(fn, _device) for fn in physics_functions()]
    funcs += [(fn, kj) for fn in kernels]
    tag = f"cuda_{precision}" + ("_corrected" if corrected else "") + \
        ("_periodic" if periodic else "") + ("_shifted" if shifted else "")
    return family(funcs, tag, precision,
                  extra={"CORRECTED": bool(corrected), "PERIODIC": bool(periodic),
                         "SHIFTED": bool(shifted)})
