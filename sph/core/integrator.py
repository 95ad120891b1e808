"""Time integration, one force evaluation per step: ``kdk_step`` (the default, kick-drift-kick
leapfrog) and ``verlet_step`` (Verlet with a periodic Euler step; Monaghan 1989; Crespo et al.
2015, DualSPHysics).

Verlet step n -> n+1 (fluid):
    r^{n+1}   = r^n + dt (u^n + xsph^n) + dt^2/2 a^n
    u^{n+1}   = u^{n-1} + 2 dt a^n
    rho^{n+1} = rho^{n-1} + 2 dt drho^n
Every ``sync_every`` steps (the step right after a Shepard filter) an Euler step
    u^{n+1} = u^n + dt a^n,  rho^{n+1} = rho^n + dt drho^n
decouples the odd and even sequences of the leapfrog.

Wall and paddle particles (DBC) integrate density the same way, clipped at rho >= rho0 so that
fluid is not sucked into the wall; walls do not move, paddle particles move with the paddle
velocity given as two scalars. Buffer particles are moved by their part.

Wall reflection (``reflect_at_walls``, after the update): a fluid particle that has crossed
the plane of a fixed wall's innermost layer (x = -dp/2, x = L + dp/2, z = -dp/2 outside the
bed's openings) is mirrored back across it with its normal velocity reversed, and counted.
DBC walls stop a particle by the pressure of their density rise, which a fast or isolated
particle can outrun; without this, 2-18 particles stayed inside the bed or walls in four of
the seven hard cases (dam-break return flow, steep wave, strong currents). The count is
recorded (``wall_reflections``), so that a run shows how often it was needed.

Variable step: dt = CFL min( sqrt(h / |a|max), h / (c0 + max_ij |h u_ij.r_ij/(r_ij^2+0.01h^2)|) ).
"""
from __future__ import annotations

from .cpu import F64

# the CPU loops over the one source's bodies (sph/core/physics.py: verlet_at, kdk_at,
# reflect_at)
#
# kdk_step: kick-drift-kick leapfrog, one force evaluation per step. Stored: half-step
# values uh = u^{n-1/2}, rhoh = rho^{n-1/2}; the rates a^n, drho^n were evaluated at x^n
# with the predicted u^n, rho^n (u, rho). Then
#     u^{n+1/2} = u^{n-1/2} + (dt_prev + dt)/2 a^n        (closing kick + opening kick)
#     x^{n+1}   = x^n + dt (u^{n+1/2} + xsph^n)          (drift)
#     u^{n+1}*  = u^{n+1/2} + dt/2 a^n                   (prediction for the next rates)
# and the same for rho. The first step has dt_prev = 0.
#
# reflect_at_walls: mirror fluid particles that crossed x = xlo, x = xhi or z = zlo
# (outside the x ranges holes[k, 0] .. holes[k, 1]) back inside, reversing the normal
# velocity (u, w and the half-step uh, wh). Returns how many crossings were undone.
verlet_step = F64.verlet_step
kdk_step = F64.kdk_step
reflect_at_walls = F64.reflect_at_walls
