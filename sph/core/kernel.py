"""Wendland C2 kernel in two dimensions.

W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4 (2 q + 1),  q = r / h <= 2   [1/m^2]

grad_i W_ij = r_ij F(r_ij),  F = -5 * 7 / (4 pi h^4) (1 - q/2)^3      [1/m^4]

so that a pair loop never divides by r. Reference: Wendland (1995), Adv. Comput. Math. 4;
the 2-D normalisation as in Dehnen and Aly (2012), MNRAS 425.
"""
from __future__ import annotations

import math

from .cpu import F64


# the compiled kernel of the one source (sph/core/physics.py: kernel_w, kernel_f)
wendland_w = F64.kernel_w
wendland_f = F64.kernel_f


def alpha_d(h: float) -> float:
    """2-D normalisation 7 / (4 pi h^2) of the Wendland C2 kernel [1/m^2]."""
    return 7.0 / (4.0 * math.pi * h * h)
