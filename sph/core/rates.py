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

from .cpu import F64, family_for  # noqa: F401
from .neighbours import CELLS_PER_SUPPORT  # noqa: F401

# columns per chunk of the symmetric pair pass (>= CELLS_PER_SUPPORT)
SYM_CHUNK_COLUMNS = 4

# the CPU backend's compiled loops (sph/core/cpu.py) over the one source's bodies
# (sph/core/physics.py); the prose of each is here, with the measurements behind it
equation_of_state = F64.equation_of_state
compute_rates = F64.compute_rates
compute_rates_sym = F64.compute_rates_sym
kernel_sums = F64.kernel_sums
shepard_filter = F64.shepard_filter
step_bounds = F64.step_bounds


# equation_of_state:
#   Tait EOS with gamma = 7: pressure p [Pa] and sound speed cs [m/s] from rho, and the
#   per-particle factors the pair pass reads instead of dividing per pair: pr = p / rho^2,
#   irho = 1 / rho and hq = g_z / cs^2 (the local hydrostatic density gradient over rho).

# compute_rates:
#   One fused pair pass.
#
#   Fluid i: pressure + viscous acceleration (ax, az, without gravity), continuity (drho),
#   XSPH correction velocity (xu, xw, over moving-fluid neighbours) and the largest
#   |h u_ij.r_ij/(r^2 + 0.01 h^2)| (mu_max) for the time-step bound.
#   Wall/paddle i (DBC): continuity from fluid and buffer neighbours only.
#   Other kinds: nothing (their state is imposed by their part).
#
#   ``xsu``, ``xsw``: the XSPH velocity of the last drift, added to u in continuity
#   (physics.xsph_continuity), or None. None is a type of its own to Numba, so the two cases
#   compile to two versions and the ``is None`` tests are pruned at compile time: with the
#   switch off the pair loop reads nothing more than the slides' scheme does.
#
#   ``pr``, ``irho``, ``hq`` come from ``equation_of_state`` (p/rho^2, 1/rho, g_z/c^2), so
#   that a pair costs one square root and at most two divisions. The self pair (r = 0)
#   contributes exactly zero to every sum, so it is not tested for.
#
#   ``alpha_wall`` is the viscosity coefficient between fluid and wall or paddle particles
#   (DualSPHysics' ViscoBoundFactor times alpha): alpha for the DBC default, 0 for a free-slip
#   wall. Buffer particles count as fluid.
#
#   ``delta`` > 0 adds density diffusion between fluid particles (Molteni and Colagrossi
#   2009) with the hydrostatic part removed (Fourtakas et al. 2019, Comput. Fluids 190):
#       d rho_i/dt += 2 delta h c0 sum_j (m/rho_j) [(rho_i - rho_j) - (rho_i - rho_j)^H] F_ij
#   with the hydrostatic difference of the Tait fluid, (rho_i - rho_j)^H = rho_j g_z
#   (z_i - z_j) (1/c_i^2 + 1/c_j^2) / 2 (g_z < 0; c the local sound speed; the pair mean
#   keeps the term antisymmetric). Still water, d = 0.30 m, dp = 0.01 m, 10 s: the form
#   linearised about the surface (c0 in place of c, 6 (rho/rho0 - 1) too steep at depth)
#   put the pressure 2.2 % above hydrostatic 1.5 h above the bed; c_j^2 alone (not
#   antisymmetric) 1.7 % there, 2.6 % at 2.5 h below the surface and a largest speed of
#   1.05 cm/s; the pair mean 1.4 %, 1.7 % and 0.51 cm/s. Only fluid-fluid pairs diffuse.

# compute_rates_sym:
#   The same rates as :func:`compute_rates`, each pair evaluated once (Newton's third law).
#
#   Particle i in cell (cx, cz) meets the half window: the particles after it in its own
#   cell and in cells (cx, cz+1..cz+2), and the five cells (cx+1..cx+2, cz-2..cz+2) of each
#   of the next two columns; every unordered pair of cells of the 5 x 5 window is met once.
#   In column-major cell order each column of that half window is one contiguous slice
#   (three slices per particle), and as cz climbs each slice only moves forward. The pair's terms go to i and, with the signs of the antisymmetric
#   forms, to j. A particle of columns [a, b) writes only to columns [a, b + 2), so chunks
#   of >= 2 columns (``chunks``, from :func:`column_chunks`) taken even ones first, then odd
#   ones, never write to the same particle at once: no atomics and no per-thread copies, and
#   the sums come out in the same order whatever the thread count.
#
#   Receivers as in the gather pass: fluid i from every neighbour; wall or paddle i
#   (continuity) from fluid and buffer neighbours; buffers and imposed-pressure walls from
#   none (their state is imposed). Results equal the gather pass's up to rounding.
#
#   ``acc`` (n x 6, work array): the sums, a row per particle, so that the terms sent to j
#   touch one cache line, not six arrays (2 threads, 10^5 particles: 17.1 ms against 19.3 ms
#   with six arrays, same call; the gather pass 18.9-22.7 ms).

# kernel_sums:
#   sum_j W_ij and sum_j W_ij / rho_j over every neighbour of particle i, self included
#   [1/m^2, m/kg]: the Shepard filter's numerator and denominator; times the particle mass,
#   the second is the kernel sum C of the packing relaxation (core/packing.py).

# shepard_filter:
#   Shepard-filtered density of fluid particles into ``out`` (others copied).
#
#   rho_i = sum_j W_ij / sum_j W_ij / rho_j over all neighbours, self included (equal masses).

# step_bounds:
#   Largest fluid acceleration |a + g| [m/s^2] and largest mu term [m/s] over fluid.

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
