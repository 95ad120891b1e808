"""Build a scene's particles from its validated configuration.

Lattice: fluid particles at ((i + 1/2) dp, (j + 1/2) dp), so the bed (z = 0) and the walls'
inner faces lie half a spacing outside the outermost fluid particles. Wall particles (DBC)
continue that lattice outward in ``wall_layers`` layers (default ceil(2h/dp), the kernel
support). Initial density is hydrostatic through the inverse Tait EOS,
rho = rho0 (1 + rho0 g (d - z) / B)^(1/7), in the fluid and in the walls beneath and beside it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .core import kinds


@dataclass
class Constants:
    dp: float
    h: float
    mass: float
    rho0: float
    c0: float
    g: float
    alpha: float
    eps: float
    cfl: float
    depth: float
    wall_layers: int

    @property
    def B(self):
        return self.rho0 * self.c0 ** 2 / 7.0


def constants(cfg) -> Constants:
    ph = cfg["physics"]
    dp = cfg["resolution"]["dp"]
    h = ph["h_over_dp"] * dp
    depth = cfg["fluid"]["depth"]
    dref = ph["depth_ref"] or depth
    layers = cfg["tank"]["wall_layers"] or int(math.ceil(2.0 * h / dp - 1e-9))
    return Constants(dp=dp, h=h, mass=ph["rho0"] * dp * dp, rho0=ph["rho0"],
                     c0=ph["kappa"] * math.sqrt(ph["g"] * dref), g=ph["g"],
                     alpha=ph["alpha"], eps=ph["eps"], cfl=ph["cfl"], depth=depth,
                     wall_layers=layers)


def hydrostatic_density(z, surface, k: Constants):
    """rho from p = rho0 g (surface - z) (clipped at p >= 0) through the inverse Tait EOS."""
    p = np.maximum(k.rho0 * k.g * (surface - z), 0.0)
    return k.rho0 * (1.0 + p / k.B) ** (1.0 / 7.0)


def lattice(x0, x1, z0, z1, dp):
    """Cell-centred lattice points of the box [x0, x1] x [z0, z1] (dp-aligned at x0, z0)."""
    nx = int(round((x1 - x0) / dp))
    nz = int(round((z1 - z0) / dp))
    xs = x0 + (np.arange(nx) + 0.5) * dp
    zs = z0 + (np.arange(nz) + 0.5) * dp
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    return X.ravel(), Z.ravel()


@dataclass
class Particles:
    x: np.ndarray
    z: np.ndarray
    kind: np.ndarray
    rho: np.ndarray
    u: np.ndarray
    w: np.ndarray

    @staticmethod
    def concat(items):
        return Particles(*(np.concatenate([getattr(p, f) for p in items])
                           for f in ("x", "z", "kind", "rho", "u", "w")))


def make(x, z, kind, rho):
    n = len(x)
    return Particles(np.asarray(x, float), np.asarray(z, float),
                     np.full(n, kind, np.int32), np.asarray(rho, float),
                     np.zeros(n), np.zeros(n))


def build_tank(cfg, k: Constants, left_wall=True, bed_x0=None):
    """Walls of the rectangular tank: bed, right wall and (unless replaced) the left wall.

    ``bed_x0``: where the bed starts on the left (a piston needs the bed to reach under its
    travel); default: under the left wall.
    """
    dp, nl = k.dp, k.wall_layers
    L, Ht = cfg["tank"]["length"], cfg["tank"]["height"]
    f = cfg["fluid"]
    fx0, fx1 = f["x0"], (L if f["x1"] is None else f["x1"])
    xl = -nl * dp if bed_x0 is None else bed_x0
    parts = []
    if cfg["tank"].get("periodic"):
        # periodic in x: the bed alone, over one period (docs/method.md, periodic domain)
        xb, zb = lattice(0.0, L, -nl * dp, 0.0, dp)
        return make(xb, zb, kinds.WALL, hydrostatic_density(zb, f["depth"], k))
    # bed: from the left edge to beyond the right wall, nl layers below z = 0
    xb, zb = lattice(xl, L + nl * dp, -nl * dp, 0.0, dp)
    parts.append((xb, zb))
    # right wall: columns x in [L, L + nl dp], z in [0, Ht]
    xr, zr = lattice(L, L + nl * dp, 0.0, Ht, dp)
    parts.append((xr, zr))
    if left_wall:
        xw, zw = lattice(-nl * dp, 0.0, 0.0, Ht, dp)
        parts.append((xw, zw))
    x = np.concatenate([p[0] for p in parts])
    z = np.concatenate([p[1] for p in parts])
    # hydrostatic density where the wall touches (or lies under) the fluid block
    near = (x >= fx0 - (nl + 2) * dp) & (x <= fx1 + (nl + 2) * dp)
    rho = np.where(near, hydrostatic_density(z, f["depth"], k), k.rho0)
    return make(x, z, kinds.WALL, rho)


def hydrostatic_lattice(x0, x1, d, k: Constants):
    """Fluid block [x0, x1] x [0, d] whose particle number density matches the hydrostatic
    density: round(d / dp) rows and columns dx = dp / s apart, s = mean rho_h / rho0 over
    the depth (so the rows, spaced m / (rho_h dx), fill d exactly), row k at
    R(z_k) = (k + 1/2) with R(z) = int_0^z rho_h dx / (rho0 dp^2) dz' scaled to R(d) = N.
    On the uniform lattice the number density is rho0 / m everywhere, under the density
    rho_h / m that the particles carry (1 % under it at the bed with c0 = 10 sqrt(g d))."""
    dp = k.dp
    zf = np.linspace(0.0, d, 4001)
    rho = hydrostatic_density(zf, d, k) / k.rho0
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(zf))])
    s = cum[-1] / d
    ncol = max(1, int(round((x1 - x0) * s / dp)))
    nrow = max(1, int(round(d / dp)))
    dx = (x1 - x0) / ncol
    xs = x0 + (np.arange(ncol) + 0.5) * dx
    zs = np.interp((np.arange(nrow) + 0.5) / nrow * cum[-1], cum, zf)
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    return X.ravel(), Z.ravel()


def build_fluid(cfg, k: Constants):
    f = cfg["fluid"]
    x1 = cfg["tank"]["length"] if f["x1"] is None else f["x1"]
    if f["lattice"] == "hydrostatic":
        x, z = hydrostatic_lattice(f["x0"], x1, f["depth"], k)
    else:
        x, z = lattice(f["x0"], x1, 0.0, f["depth"], k.dp)
    if f["jitter"] > 0:
        # a disordered start: each site moved within +- jitter dp, kept dp/4 off the walls
        rng = np.random.default_rng(20170)
        amp = f["jitter"] * k.dp
        x = x + rng.uniform(-amp, amp, x.size)
        if cfg["tank"].get("periodic"):
            x = np.mod(x, cfg["tank"]["length"])
        else:
            x = np.clip(x, f["x0"] + 0.25 * k.dp, x1 - 0.25 * k.dp)
        z = np.maximum(z + rng.uniform(-amp, amp, z.size), 0.25 * k.dp)
    return make(x, z, kinds.FLUID, hydrostatic_density(z, f["depth"], k))


def domain_box(cfg, k: Constants, x_left=None):
    """Bounding box for the cell grid: walls plus room above for splashes."""
    nl = k.wall_layers
    L, Ht = cfg["tank"]["length"], cfg["tank"]["height"]
    x0 = (-nl * k.dp if x_left is None else x_left) - 2 * k.h
    return x0, -nl * k.dp - 2 * k.h, L + nl * k.dp + 2 * k.h, Ht + 4 * k.h
