"""The change of a wave's height over a current's transition, with its reflection: how far the
tank's opening, about 0.3 L long, is from the slowly varying transition that wave action
assumes (docs/notes/wave-current-factors.md).

The model is the linear mild-slope equation with a current (Kirby 1984, J. Geophys. Res.
89(C1) 745-747), one-dimensional and time-harmonic. It is the Euler-Lagrange equation of a
Lagrangian and so conserves wave action flux whatever U(x) does: over a slow transition it
gives the wave-action ratio, over an abrupt one it sends part of the incident action back as
a reflected wave. That part is the non-WKB effect this module measures.
"""
from __future__ import annotations

import math

import numpy as np

from .. import theory


def _local(omega, d, U, g):
    k = theory.wavenumber(omega, d, U, g)
    sigma = omega - k * U
    return k, sigma, (sigma / k) * theory.group_velocity_relative(k, d, g)


def _modes(omega, d, U, g):
    """The state (phi, q) of the waves travelling +x and -x on a uniform U, as columns. The
    -x wavenumber is the equation's other root, 2 omega U / P - k with P = U^2 - C c_g (the
    dispersion relation's to first order in U): with it the action flux Im(conj(phi) q) is
    exact."""
    kp, _, ccg = _local(omega, d, U, g)
    P = U * U - ccg
    km = 2 * omega * U / P - kp
    return (np.array([[1.0, 1.0], [1j * (P * kp - omega * U), 1j * (P * km - omega * U)]]),
            np.array([kp, km]))


def _solve(omega, d, slices, U1, U2, g):
    """Transmission and reflection across ``slices``, (width, U) pairs from U1 to U2."""
    # start on U2 with the transmitted wave alone (phi = 1), then step back to U1 across the
    # uniform slices, phi and q = P phi' - i omega U phi continuous between them
    s2 = omega - theory.wavenumber(omega, d, U2, g) * U2
    y = _modes(omega, d, U2, g)[0][:, 0].copy()
    for w, U in reversed(slices):
        V, k = _modes(omega, d, U, g)
        y = V @ (np.exp(-1j * k * w) * np.linalg.solve(V, y))
    V, k = _modes(omega, d, U1, g)
    s1 = omega - k[0] * U1
    a, b = np.linalg.solve(V, y)  # the incident and the reflected wave on U1
    sm = omega - k[1] * U1        # the reflected wave's intrinsic frequency
    wkb = theory.wave_action_ratio(omega, d, U2, g) / theory.wave_action_ratio(omega, d, U1, g)
    return {"H_ratio": float(s2 / (s1 * abs(a))),
            "reflection": float(sm * abs(b) / (s1 * abs(a))), "wkb_ratio": wkb}


def current_transition(omega: float, d: float, U1: float, U2: float, length: float,
                       g: float = theory.G, segments_per_wavelength: int = 100) -> dict:
    """A wave crossing from a uniform current U1 to U2 over ``length`` metres, in linear theory
    that keeps the reflection: the mild-slope equation with a current (Kirby 1984),

        D^2 phi/Dt^2 + (dU/dx) D phi/Dt - d/dx (C c_g d phi/dx) + (sigma^2 - k^2 C c_g) phi = 0,

    time-harmonic, U(x) a half-cosine from U1 to U2 (``length`` = 0: an abrupt step), taken
    as ``segments_per_wavelength`` uniform slices a wavelength, each solved exactly, with phi
    and the flux q = (U^2 - C c_g) phi' - i omega U phi continuous between them. It
    conserves wave action flux exactly, so a slow transition gives ``wave_action_ratio`` and
    an abrupt one loses to the reflected wave what WKB theory does not see. It keeps neither
    the evanescent modes an abrupt step excites nor the current's shear.

    Returns ``H_ratio`` (transmitted over incident height), ``reflection`` (reflected over
    incident height) and ``wkb_ratio`` (the wave-action ratio, no reflection).
    """
    if length < 0:
        raise ValueError(f"length = {length} m: must be >= 0")
    L2 = 2 * math.pi / theory.wavenumber(omega, d, U2, g)
    n = math.ceil(length / L2 * segments_per_wavelength) if length > 0 else 0
    s = (np.arange(n) + 0.5) / max(n, 1)
    U = U1 + (U2 - U1) * 0.5 * (1.0 - np.cos(np.pi * s))
    return _solve(omega, d, [(length / n, float(u)) for u in U], U1, U2, g)


def transition_over_profile(omega: float, d: float, x, U, g: float = theory.G,
                            segments_per_wavelength: int = 100) -> dict:
    """The same model over a measured current U(x), linear between the points ``x``
    (ascending), uniform at U[0] before them and at U[-1] after: the stations' current of a
    run. Returns what :func:`current_transition` does."""
    x, U = np.asarray(x, float), np.asarray(U, float)
    if x.ndim != 1 or x.size < 2 or x.size != U.size or np.any(np.diff(x) <= 0):
        raise ValueError("x must be ascending, with one U per x (two or more)")
    L = 2 * math.pi / theory.wavenumber(omega, d, float(U[-1]), g)
    n = math.ceil((x[-1] - x[0]) / L * segments_per_wavelength)
    xm = x[0] + (np.arange(n) + 0.5) * (x[-1] - x[0]) / n
    w = (x[-1] - x[0]) / n
    return _solve(omega, d, [(w, float(u)) for u in np.interp(xm, x, U)],
                  float(U[0]), float(U[-1]), g)
