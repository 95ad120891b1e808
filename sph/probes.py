"""Probes: wave gauges, velocity/pressure probes, run diagnostics.

Wave gauge at x: the kernel-interpolated fluid fraction
    phi(x, z) = sum_{j fluid} (m_j / rho_j) W(|r - r_j|)
is scanned downward from the top of the domain in steps of ``gauge_dz_over_dp * dp``; the
surface is where phi first reaches 0.5, linearly interpolated between the two samples
around the crossing. eta = z_surface - d. A column with no fluid gives NaN.

Velocity/pressure probe at (x, z): Shepard-normalised interpolation over fluid neighbours,
    f(r) = sum_j (m_j/rho_j) f_j W / sum_j (m_j/rho_j) W,
NaN where sum_j (m_j/rho_j) W < 0.5 (the probe is not under water).
"""
from __future__ import annotations

import math

import numpy as np

from ._numba import njit
from .core.cpu import F64

_FLUID = 0


# the CPU loops over the one source's gauge_at and point_at (sph/core/physics.py):
# sample_gauges: free-surface height z_s [m] at each gauge x (NaN if dry);
# sample_points: Shepard-interpolated u, w [m/s] and p [Pa] at each probe (NaN if not
# under water)
sample_gauges = F64.sample_gauges
sample_points = F64.sample_points


@njit
def diagnostics(x, z, u, w, rho, kind, xmin, xmax, zmin, mass, rho0):
    """Fluid diagnostics: mean and max speed, min and max density, kinetic energy [J/m],
    potential energy m g z sum without g [kg m], count outside the tank box, largest x,
    whether any state value is not finite, mean density, and the fraction of fluid
    particles whose density is off rho0 by more than 3 %."""
    n_f = 0
    ssum = 0.0
    smax = 0.0
    rmin = 1e300
    rmax = -1e300
    ek = 0.0
    ez = 0.0
    nout = 0
    rsum = 0.0
    n3 = 0
    front = -1e300
    bad = False
    for i in range(x.shape[0]):
        if not (math.isfinite(x[i]) and math.isfinite(z[i]) and math.isfinite(u[i])
                and math.isfinite(w[i]) and math.isfinite(rho[i])):
            bad = True
        if kind[i] != _FLUID:
            continue
        n_f += 1
        v2 = u[i] * u[i] + w[i] * w[i]
        s = math.sqrt(v2)
        ssum += s
        if s > smax:
            smax = s
        rsum += rho[i]
        if abs(rho[i] - rho0) > 0.03 * rho0:
            n3 += 1
        if rho[i] < rmin:
            rmin = rho[i]
        if rho[i] > rmax:
            rmax = rho[i]
        ek += 0.5 * mass * v2
        ez += mass * z[i]
        if x[i] < xmin or x[i] > xmax or z[i] < zmin:
            nout += 1
        if x[i] > front:
            front = x[i]
    mean = ssum / n_f if n_f > 0 else 0.0
    rmean = rsum / n_f if n_f > 0 else 0.0
    f3 = n3 / n_f if n_f > 0 else 0.0
    return mean, smax, rmin, rmax, ek, ez, nout, front, bad, rmean, f3


DIAG_VARS = {
    # name: (long_name, units)
    "fluid_speed_mean": ("mean speed of fluid particles", "m s-1"),
    "fluid_speed_max": ("largest speed of a fluid particle", "m s-1"),
    "fluid_rho_min": ("smallest fluid density", "kg m-3"),
    "fluid_rho_max": ("largest fluid density", "kg m-3"),
    "fluid_rho_mean": ("mean fluid density", "kg m-3"),
    "fluid_rho_off_3pct": ("fraction of fluid particles with |rho/rho0 - 1| > 3 %", "1"),
    "kinetic_energy": ("kinetic energy of the fluid per unit width", "J m-1"),
    "potential_energy": ("potential energy m g z of the fluid per unit width", "J m-1"),
    "n_outside": ("fluid particles outside the tank (beyond the walls or below the bed)", "1"),
    "front_x": ("surge front: largest x of a fluid particle", "m"),
    "dt": ("time step at the sample", "s"),
    "wall_reflections": ("fluid particles mirrored back across a wall plane so far "
                         "(cumulative; physics.wall_reflection)", "1"),
}


def empty_series(n_time, n_g, n_p):
    return {
        "time": np.full(n_time, np.nan),
        "eta": np.full((n_time, n_g), np.nan),
        "u": np.full((n_time, n_p), np.nan),
        "w": np.full((n_time, n_p), np.nan),
        "p": np.full((n_time, n_p), np.nan),
        **{k: np.full(n_time, np.nan) for k in DIAG_VARS},
    }
