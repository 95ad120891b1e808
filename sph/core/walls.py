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

from .cpu import F64

# the CPU loop over the one source's wall_pressure_at (sph/core/physics.py); it overwrites
# rho, p, cs, pr, irho, hq of the wall and paddle particles (the EOS's per-particle factors:
# p / rho^2, 1 / rho, g_z / c^2)
extrapolate_wall_pressure = F64.extrapolate_wall_pressure
