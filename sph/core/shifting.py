"""Particle shifting (``physics.shifting`` > 0; off by default; docs/method.md, particle
shifting): each step the fluid particles move down the gradient of their kernel sum, toward
a more even arrangement, and their velocity and density are carried along by a first-order
Taylor step (Lind, Xu, Stansby and Rogers 2012, J. Comput. Phys. 231; Skillen et al. 2013).

    dr_i = -A h^2 grad C_i,   grad C_i = sum_j (m / rho_j) grad_i W_ij   (every kind counts)
    u_i += dr_i . grad u_i,   rho_i += dr_i . grad rho_i,
    grad f_i = sum_j (m / rho_j) (f_j - f_i) grad_i W_ij   (fluid and buffer neighbours)

with A = ``physics.shifting``, |dr_i| capped at ``SHIFT_MAX`` dp a step. Near the free surface
(a fluid particle with a particle of kernel sum under ``SURFACE_C`` within 2h, itself
included), the shift normal to the surface, n = grad C / |grad C|, is taken out, so the
surface is not pulled inward; a particle whose own kernel sum is under ``FREE_C`` (spray)
is not shifted.
"""
from __future__ import annotations

from .cpu import F64
from .physics import FREE_C, SHIFT_MAX, SURFACE_C  # noqa: F401

# the CPU loops over the one source's bodies (sph/core/physics.py):
# shift_sums: per fluid particle, a row of ``out``: C, grad C (2), grad u (2), grad w (2),
#   grad rho (2); other kinds: C = 2 (never surface), the rest 0. The step does not call
#   it: the pair pass takes the same sums (its ``ss``) for the next step's shift; this pass
#   is the reference the tests hold the pair pass's sums to.
# apply_shift: shift the fluid particles (see the module); ``shift`` (n, 2) gets each
#   particle's shift [m] (0 for the others). The particles under SURFACE_C first mark their
#   neighbours within 2h (a pass over the surface layer only, not a scan by every particle),
#   then the shifts are found, and applied after, so that no particle moves while another
#   reads its position.
shift_sums = F64.shift_sums
apply_shift = F64.apply_shift
