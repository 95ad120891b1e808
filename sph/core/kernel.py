"""Wendland C2 kernel in two dimensions.

W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4 (2 q + 1),  q = r / h <= 2   [1/m^2]

grad_i W_ij = r_ij F(r_ij),  F = -5 * 7 / (4 pi h^4) (1 - q/2)^3      [1/m^4]

so that a pair loop never divides by r. Reference: Wendland (1995), Adv. Comput. Math. 4;
the 2-D normalisation as in Dehnen and Aly (2012), MNRAS 425.
"""
from __future__ import annotations

import math

from .._numba import njit


@njit(inline="always")
def wendland_w(q, alpha_d):
    """Kernel value for q = r/h; alpha_d = 7 / (4 pi h^2)."""
    if q >= 2.0:
        return 0.0
    a = 1.0 - 0.5 * q
    a2 = a * a
    return alpha_d * a2 * a2 * (2.0 * q + 1.0)


@njit(inline="always")
def wendland_f(q, alpha_d, h):
    """Gradient factor F with grad_i W = r_ij F; zero for q >= 2."""
    if q >= 2.0:
        return 0.0
    a = 1.0 - 0.5 * q
    return -5.0 * alpha_d * a * a * a / (h * h)


def alpha_d(h: float) -> float:
    """2-D normalisation 7 / (4 pi h^2) of the Wendland C2 kernel [1/m^2]."""
    return 7.0 / (4.0 * math.pi * h * h)
