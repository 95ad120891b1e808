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

Variable step: dt = CFL min( sqrt(h / |a|max), h / (c0 + max_ij |h u_ij.r_ij/(r_ij^2+0.01h^2)|) ).
"""
from __future__ import annotations

from .._numba import njit_parallel, prange

_FLUID = 0
_WALL = 1
_PADDLE = 2
_WALL_IMPOSED = 5


@njit_parallel
def verlet_step(x, z, u, w, rho, up, wp, rhop, kind, ax, az, drho, xu, xw,
                dt, euler, gx, gz, rho0, paddle_u, paddle_w):
    n = x.shape[0]
    dt2 = 0.5 * dt * dt
    for i in prange(n):
        k = kind[i]
        if k == _FLUID:
            a_x = ax[i] + gx
            a_z = az[i] + gz
            x[i] += dt * (u[i] + xu[i]) + dt2 * a_x
            z[i] += dt * (w[i] + xw[i]) + dt2 * a_z
            if euler:
                un = u[i] + dt * a_x
                wn = w[i] + dt * a_z
                rn = rho[i] + dt * drho[i]
            else:
                un = up[i] + 2.0 * dt * a_x
                wn = wp[i] + 2.0 * dt * a_z
                rn = rhop[i] + 2.0 * dt * drho[i]
            up[i] = u[i]
            wp[i] = w[i]
            rhop[i] = rho[i]
            u[i] = un
            w[i] = wn
            rho[i] = rn
        elif k == _WALL or k == _PADDLE:
            if euler:
                rn = rho[i] + dt * drho[i]
            else:
                rn = rhop[i] + 2.0 * dt * drho[i]
            if rn < rho0:
                rn = rho0
            rhop[i] = rho[i] if rho[i] >= rho0 else rho0
            rho[i] = rn
            if k == _PADDLE:
                x[i] += dt * paddle_u
                z[i] += dt * paddle_w
                u[i] = paddle_u
                w[i] = paddle_w


@njit_parallel
def kdk_step(x, z, u, w, rho, uh, wh, rhoh, kind, ax, az, drho, xu, xw,
             dt, dt_prev, gx, gz, rho0, paddle_u, paddle_w):
    """Kick-drift-kick leapfrog, one force evaluation per step.

    Stored: half-step values uh = u^{n-1/2}, rhoh = rho^{n-1/2}; the rates a^n, drho^n were
    evaluated at x^n with the predicted u^n, rho^n (u, rho). Then
        u^{n+1/2} = u^{n-1/2} + (dt_prev + dt)/2 a^n        (closing kick + opening kick)
        x^{n+1}   = x^n + dt (u^{n+1/2} + xsph^n)          (drift)
        u^{n+1}*  = u^{n+1/2} + dt/2 a^n                   (prediction for the next rates)
    and the same for rho. The first step has dt_prev = 0.
    """
    n = x.shape[0]
    for i in prange(n):
        k = kind[i]
        if k == _FLUID:
            a_x = ax[i] + gx
            a_z = az[i] + gz
            kick = 0.5 * (dt_prev + dt)
            un = uh[i] + kick * a_x
            wn = wh[i] + kick * a_z
            rn = rhoh[i] + kick * drho[i]
            x[i] += dt * (un + xu[i])
            z[i] += dt * (wn + xw[i])
            uh[i] = un
            wh[i] = wn
            rhoh[i] = rn
            u[i] = un + 0.5 * dt * a_x
            w[i] = wn + 0.5 * dt * a_z
            rho[i] = rn + 0.5 * dt * drho[i]
        elif k == _WALL or k == _PADDLE:
            rn = rhoh[i] + 0.5 * (dt_prev + dt) * drho[i]
            if rn < rho0:
                rn = rho0
            rhoh[i] = rn
            rp = rn + 0.5 * dt * drho[i]
            rho[i] = rp if rp >= rho0 else rho0
            if k == _PADDLE:
                x[i] += dt * paddle_u
                z[i] += dt * paddle_w
                u[i] = paddle_u
                w[i] = paddle_w
