"""Sponge layer (the slides' "Wave absorbing"; docs/parts.md).

For fluid particles with x_s < x < x_s + l_s the momentum equation gains
    -mu_s (u_i - u_target),   mu_s = alpha_s (x - x_s) / l_s   [1/s]
with u_target = (``u_target``, 0): zero in still water (the slides' -mu_s u_i), the current
velocity where the sponge lies in a current.
"""
from __future__ import annotations

import math

from ..core.cpu import F64
from ..keys import ConfigError, Dict, Num
from .base import Part, register

SCHEMA = Dict({
    "x_start": Num(4.8, 0.0, 200.0, doc="sponge start x_s [m]"),
    "length": Num(2.1, 0.0, 200.0, lo_open=True, doc="sponge length l_s [m] (>= 1.5 L)"),
    "alpha_s": Num(5.0, 0.0, 1000.0, doc="damping coefficient at the far end [1/s]"),
    "u_target": Num(0.0, -5.0, 5.0, doc="horizontal velocity the sponge relaxes to [m/s]"),
}, optional=True, doc="sponge layer at the far end")


# the CPU loop over the one source's sponge_at (sph/core/physics.py)
sponge_forces = F64.sponge_forces


@register
class Sponge(Part):
    name = "sponge"
    schema = SCHEMA

    def __init__(self, cfg, k):
        super().__init__(cfg, k)
        c = cfg["parts"]["sponge"]
        self.c = c
        L = cfg["tank"]["length"]
        if c["x_start"] + c["length"] > L + 1e-9:
            raise ConfigError(
                f"parts.sponge: x_start + length = {c['x_start'] + c['length']:g} m exceeds "
                f"tank.length = {L:g} m")
        pist = (cfg.get("parts") or {}).get("piston")
        if pist and not pist["at_rest"]:
            from .. import theory
            wl = 2 * math.pi / theory.wavenumber(2 * math.pi / pist["T"], k.depth, 0.0, k.g)
            if c["length"] < wl:
                raise ConfigError(
                    f"parts.sponge.length = {c['length']:g} m is shorter than the wavelength "
                    f"L = {wl:.4g} m of parts.piston.T = {pist['T']:g} s; it must be >= L "
                    f"(1.5 L = {1.5 * wl:.4g} m recommended)")

    def add_forces(self, sim, t):
        c = self.c
        sim.loops.sponge_forces(sim.S[0], sim.S[2], sim.S[3], sim.kind, sim.ax, sim.az,
                                c["x_start"], c["length"], c["alpha_s"], c["u_target"])
