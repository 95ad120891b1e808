"""Packing relaxation (``physics.packing_tau`` > 0; off by default): the kernels behind
``Simulation.relax_packing``.

Why (docs/method.md, packing relaxation): continuity keeps rho_i - sum_j m W_ij of a particle
constant only up to the density diffusion and the time integration; over tens of seconds
the particles' packing drifts away from what their density says (dp = 0.02 m, 25 s: the
kernel sum moved 4.6 kg/m^3 against the density with the diffusion off). The fluid that
comes out of the inlet is packed differently from the fluid that was in the tank. The
sum form of the pressure gradient then adds -2 (p_i / rho_i) grad C, with
C = sum_j (m / rho_j) W_ij, a push that grows with the hydrostatic pressure: a horizontal
gradient of C acts as a horizontal density gradient of 2 grad C. The current stratifies,
the bed outlet withdraws the lower layer and the surface stops.

``concentration`` gives C of every fluid particle (every kind counts in the sum).
``interior_flags`` marks the fluid particles with no particle of C under a threshold within
2h, that is, clear of the truncated kernels of the free surface. ``surface_sums`` and
``apply`` are the near-surface rows' sums and the factor each particle takes
(``Simulation.relax_packing``). Their bodies are the one source's (sph/core/physics.py:
``concentration_at``, ``interior_flag_at``, ``surface_key``, ``packing_apply_at``), which the
cuda backend's kernels call too.
"""
from __future__ import annotations

from .cpu import F64
from .physics import PACKING_ROWS  # noqa: F401

concentration = F64.packing_concentration
interior_flags = F64.packing_interior
surface_sums = F64.packing_surface_sums
apply = F64.packing_apply
