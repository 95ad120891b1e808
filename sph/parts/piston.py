"""Piston wavemaker with active absorption (the slides' "Wave making"; docs/parts.md).

A column of wall particles (kind ``paddle``) with its face at x = X_w(t) moves with

    seed:           V_w = (omega/Q) [eta + eta_g - eta_w + D_ev(x_g) X_hp] - Xbar / tau_d
    no_evanescent:  V_w = (omega/Q) [eta + eta_g - eta_w]                   - Xbar / tau_d
    shallow_water:  V_w = sqrt(g/d) [eta + eta_g - eta_w]                   - Xbar / tau_d
    off:            V_w = (omega/Q) eta                 (no absorption, no drift control)

eta(t) = (H/2) cos(omega t) r(t) is the target at the paddle, r a half-cosine ramp over
``ramp_periods`` periods; eta_w is the elevation measured by a gauge moving with the paddle,
x_g = ``gauge_offset_dp`` spacings in front of its face, and eta_g(t) = (H/2)
cos(omega t - k x_g) r(t - x_g / c) the target wave where that gauge is, so that the wave's
travel from the face to the gauge is not read as a reflected wave. The gauge sits by default
at 2h + dp, where its kernel no longer reaches the paddle's particles: at 3 dp (h = 2.5 dp) it
read the outgoing wave about 11 % low, and the law answered with a stroke 6-7 % too long
(docs/notes/paddle-face-gauge.md). Q = 4 sinh^2(kd) / (2kd + sinh 2kd).

Guard against drift (why the slides' law needs it): the D_ev X_w term feeds back a steady
offset that makes no evanescent wave, so taken literally X_w grows exponentially. Here the
term acts on X_w less its slow part, and D_ev is evaluated at the gauge distance,
D_ev(x_g) = sum_n c_n exp(-k_n x_g). The absorbing laws also creep with the Stokes-drift flux,
the set-down under the returning wave group and any gauge bias; a slow restoring term
-Xbar/tau_d (tau_d = ``drift_periods`` T) and a hard stroke limit bound X_w. The gauge's own
slow mean is taken out of eta_w (the tank's still-water level creeps: docs/parts.md). The mean
paddle position is written to probes.nc (``paddle_x_mean``).

``slow_filter`` says how "slow part" and "slow mean" are taken:
  period (default): the running mean over exactly the last wave period. It passes the wave
      (the mean of a harmonic of omega over one period is zero) and follows a slow change
      with a lag of T/2.
  period_trend: 2 m_T - m_2T, with m_T and m_2T the running means over the last one and
      two periods. Both pass no harmonic of omega, and on a linear trend a + b t the pair
      gives a + b t exactly, where m_T alone gives a + b (t - T/2). Without the lag a slow
      change of the level at the paddle (the set-down a current's start-up leaves near an
      opening) no longer leaks into 2 eta - eta_w as b T / 2, which the gain turns into a
      slow paddle velocity.
  first_order: first-order low-passes, over ``highpass_periods`` T for the D_ev term, over
      ``gauge_mean_periods`` T for the gauge and over tau_d for Xbar (the earlier scheme,
      kept for comparison). A slow ramp X' then gives a high-passed offset X' tau_hp, fed
      back as the paddle velocity gain D_ev tau_hp X': with tau_hp = 2.5 T and the gauge 3 dp from
      the face that loop gain is 1.03 at
      dp = 0.02 m and 1.39 at dp = 0.01 m (D_ev grows as the gauge nears the face), over 1,
      so the slow motion is unstable and only the restoring term and the stroke limit hold it.
      With the period mean the loop gain is gain D_ev T/2: 0.21 and 0.28.
"""
from __future__ import annotations

import math
from collections import deque

import numpy as np

from .. import theory
from ..keys import Bool, ConfigError, Dict, Num, Str
from ..core import kinds
from ..scene import hydrostatic_density, lattice, make
from .base import Part, register

SCHEMA = Dict({
    "H": Num(0.0234, 0.0, 1.0, lo_open=True, doc="target wave height [m] (where: H_at)"),
    "H_at": Str("paddle", choices=("paddle", "current"),
                doc="where H is the target: at the paddle, or on the current of "
                    "parts.current (the paddle then makes H / (wave-action ratio))"),
    "T": Num(1.0, 0.2, 20.0, doc="wave period [s]"),
    "ramp_periods": Num(2.0, 0.0, 20.0, doc="start-up ramp length in periods"),
    "absorption": Str("seed", choices=("seed", "no_evanescent", "shallow_water", "off"),
                      doc="active absorption law"),
    "gauge_offset_dp": Num(None, 1.0, 20.0, nullable=True,
                           doc="paddle gauge distance from the face, in dp; null: 2h/dp + 1, "
                               "where the gauge's kernel clears the paddle"),
    "evanescent_terms": Num(20, 1, 200, integer=True, doc="terms of the evanescent sum"),
    "slow_filter": Str("period", choices=("period", "period_trend", "first_order"),
                       doc="how the slow part of X_w and eta_w is taken: the running mean "
                           "over one period; that with its lag taken out (2 m_T - m_2T, exact "
                           "on a linear trend); or first-order low-passes (the keys below)"),
    "highpass_periods": Num(2.5, 0.5, 20.0, doc="slow_filter first_order: high-pass time "
                                                  "constant of X_w in the D_ev term, in periods"),
    "drift_periods": Num(5.0, 2.0, 200.0, doc="drift restoring time constant, in periods"),
    "gauge_mean_periods": Num(5.0, 1.0, 200.0,
                              doc="slow_filter first_order: time constant of the paddle "
                                  "gauge's slow mean, in periods"),
    "stroke_limit": Num(None, 0.0, 5.0, lo_open=True, nullable=True,
                        doc="largest |X_w| [m]; null: half the water depth"),
    "at_rest": Bool(False, doc="keep the paddle still (current-alone scenes)"),
}, optional=True, doc="piston wavemaker at x = 0")


class PeriodMean:
    """Running mean of a signal over the last ``T`` seconds, from samples at uneven times.

    ``add(t, y)`` appends a sample (times increasing); ``value(t, y)`` is the mean over
    [t - T, t] of the piecewise-linear signal through the samples and (t, y), for t at or
    after the last sample and never decreasing from one call to the next. Before T has
    passed it is the mean over what there is (0 before any sample). The cumulative trapezoid
    integral is kept at each sample, so a query costs O(1) amortised.
    """

    def __init__(self, T):
        self.T = float(T)
        self._t = deque()
        self._y = deque()
        self._I = deque()   # integral from the first sample to each sample

    def add(self, t, y):
        if self._t:
            if t <= self._t[-1]:
                return
            I = self._I[-1] + 0.5 * (t - self._t[-1]) * (y + self._y[-1])
        else:
            I = 0.0
        self._t.append(t)
        self._y.append(y)
        self._I.append(I)
        # keep one sample at or before t - T (the left end of the next window)
        while len(self._t) > 2 and self._t[1] <= t - self.T:
            self._t.popleft()
            self._y.popleft()
            self._I.popleft()

    def value(self, t, y):
        if not self._t:
            return 0.0
        tn, yn, In = self._t[-1], self._y[-1], self._I[-1]
        I_end = In + 0.5 * max(t - tn, 0.0) * (y + yn)
        t0 = t - self.T
        if t0 <= self._t[0]:
            span = t - self._t[0]
            return I_end / span if span > 0 else yn
        # the left end lies between the first two samples (query times only increase)
        while len(self._t) > 2 and self._t[1] <= t0:
            self._t.popleft()
            self._y.popleft()
            self._I.popleft()
        ta, ya, Ia = self._t[0], self._y[0], self._I[0]
        tb, yb = self._t[1], self._y[1]
        f = (t0 - ta) / (tb - ta)
        y0 = ya + f * (yb - ya)
        I0 = Ia + 0.5 * (t0 - ta) * (ya + y0)
        return (I_end - I0) / self.T


class SlowMean:
    """The slow part of a signal for ``slow_filter`` period (the mean over the last period,
    m_T) or period_trend (2 m_T - m_2T, without m_T's lag of T/2 on a trend)."""

    def __init__(self, T, trend=False):
        self._T = PeriodMean(T)
        self._2T = PeriodMean(2 * T) if trend else None

    def add(self, t, y):
        self._T.add(t, y)
        if self._2T is not None:
            self._2T.add(t, y)

    def value(self, t, y):
        m = self._T.value(t, y)
        return m if self._2T is None else 2 * m - self._2T.value(t, y)


@register
class Piston(Part):
    name = "piston"
    schema = SCHEMA
    replaces_left_wall = True
    series_meta = {
        "paddle_x": ("paddle face position X_w", "m"),
        "paddle_x_mean": ("slow paddle position Xbar in the restoring term", "m"),
        "paddle_u": ("paddle velocity V_w", "m s-1"),
        "paddle_eta": ("elevation at the paddle-face gauge eta_w", "m"),
        "paddle_eta_mean": ("slow mean of eta_w removed from the absorption law", "m"),
        "paddle_eta_target": ("target elevation eta at the paddle (ramped)", "m"),
    }

    def __init__(self, cfg, k):
        super().__init__(cfg, k)
        c = cfg["parts"]["piston"]
        self.c = c
        d = k.depth
        self.d = d
        self.omega = 2 * math.pi / c["T"]
        self.H = c["H"]
        if c["H_at"] == "current":
            cur = (cfg.get("parts") or {}).get("current")
            if not cur:
                raise ConfigError("parts.piston.H_at = 'current' needs parts.current")
            try:
                self.H = c["H"] / theory.wave_action_ratio(self.omega, d, cur["U"], k.g)
            except theory.WaveError as e:
                raise ConfigError(f"parts.current.U = {cur['U']:g} m/s: {e}") from e
        try:
            self.kw = theory.check_wave(self.H, c["T"], d, 0.0, k.g)
        except theory.WaveError as e:
            raise ConfigError(f"parts.piston.H = {c['H']:g} m, parts.piston.T = {c['T']:g} s: "
                              f"{e}") from e
        if not c["at_rest"] and self.H < k.dp:
            raise ConfigError(
                f"parts.piston.H = {self.H:g} m at the paddle is under one particle spacing "
                f"(resolution.dp = {k.dp:g} m): too coarse to carry the wave; use "
                f"resolution.dp <= {self.H:g} m (H/dp >= 5 for a 5 % height error)")
        self.Q = theory.piston_transfer(self.kw, d)
        self.stroke_limit = c["stroke_limit"] or 0.5 * d
        off = c["gauge_offset_dp"]
        self.x_gauge = (2 * k.h + k.dp) if off is None else off * k.dp
        self.k_lag = self.kw * self.x_gauge                  # k x_g: the travel to the gauge
        self.t_lag = self.k_lag / self.omega                 # x_g / c
        self.D_ev = theory.evanescent_sum(self.omega, d, c["evanescent_terms"], self.x_gauge,
                                          k.g)
        self.gain = math.sqrt(k.g / d) if c["absorption"] == "shallow_water" else self.omega / self.Q
        self.tau_hp = c["highpass_periods"] * c["T"]
        self.tau_d = c["drift_periods"] * c["T"]
        self.tau_m = c["gauge_mean_periods"] * c["T"]
        nl = k.wall_layers
        # the bed must reach under the paddle's travel
        self.bed_x0 = -nl * k.dp - math.ceil((self.stroke_limit + 2 * k.h) / k.dp) * k.dp
        self.X = 0.0        # face position
        self.X_lp_hp = 0.0  # low-pass state for the high-pass filter
        self.X_mean = 0.0   # drift low-pass
        self.V = 0.0
        self.eta_w = 0.0
        self.eta_w_mean = 0.0
        self.eta_t = 0.0
        self.period_filter = c["slow_filter"] in ("period", "period_trend")
        trend = c["slow_filter"] == "period_trend"
        self._X_T = SlowMean(c["T"], trend)
        self._eta_T = SlowMean(c["T"], trend)
        self._g = np.zeros(1)
        self._eta = np.zeros(1)

    def particles(self):
        k = self.k
        nl = k.wall_layers
        x, z = lattice(-nl * k.dp, 0.0, 0.0, self.cfg["tank"]["height"], k.dp)
        return make(x, z, kinds.PADDLE, hydrostatic_density(z, self.d, k))

    def _ramp(self, t):
        tr = self.c["ramp_periods"] * self.c["T"]
        if t <= 0.0:
            return 0.0 if tr > 0 else 1.0
        return 1.0 if t >= tr or tr == 0 else 0.5 * (1 - math.cos(math.pi * t / tr))

    def target(self, t):
        """The target elevation at the face."""
        return 0.5 * self.H * math.cos(self.omega * t) * self._ramp(t)

    def target_at_gauge(self, t):
        """The target wave where the paddle's gauge is: the face's, x_g / c later."""
        return (0.5 * self.H * math.cos(self.omega * t - self.k_lag)
                * self._ramp(t - self.t_lag))

    def measure(self, sim):
        g, k = sim.grid, sim.k
        self._g[0] = self.X + self.x_gauge
        ztop = self.d + 4 * self.c["H"] + 2 * k.h
        sim.loops.sample_gauges(self._g, ztop, -0.5 * k.dp, 0.25 * k.dp, sim.S[0], sim.S[1],
                                sim.S[4], sim.kind, sim.cell_start, g.x0, g.z0, 1.0 / g.s,
                                g.nx, g.nz, g.period, k.h, k.mass, sim.alpha_d, self._eta)
        e = self._eta[0] - self.d
        return 0.0 if not math.isfinite(e) else e

    def before_forces(self, sim, t):
        c = self.c
        if c["at_rest"]:
            self.V = 0.0
            sim.paddle_u = 0.0
            return
        self.eta_t = eta = self.target(t)
        mode = c["absorption"]
        if mode == "off":
            V = self.omega / self.Q * eta
        else:
            self.eta_w = self.measure(sim)
            if self.period_filter:
                self.eta_w_mean = self._eta_T.value(t, self.eta_w)
                X_slow = self.X_mean = self._X_T.value(t, self.X)
            else:
                X_slow = self.X_lp_hp
            V = self.gain * (eta + self.target_at_gauge(t) - (self.eta_w - self.eta_w_mean))
            if mode == "seed":
                V += self.gain * self.D_ev * (self.X - X_slow)
            V -= self.X_mean / self.tau_d
        # hard stroke limit: never drive further out
        if (self.X >= self.stroke_limit and V > 0) or (self.X <= -self.stroke_limit and V < 0):
            V = 0.0
        self.V = V
        sim.paddle_u = V

    def after_step(self, sim, t, dt):
        self.X += dt * self.V
        if self.period_filter:
            if self.c["absorption"] != "off":
                self._X_T.add(t + dt, self.X)
                self._eta_T.add(t, self.eta_w)
            return
        self.X_lp_hp += dt / self.tau_hp * (self.X - self.X_lp_hp)
        self.X_mean += dt / self.tau_d * (self.X - self.X_mean)
        if self.c["absorption"] != "off":
            self.eta_w_mean += dt / self.tau_m * (self.eta_w - self.eta_w_mean)

    def sample(self, sim):
        return {"paddle_x": self.X, "paddle_x_mean": self.X_mean, "paddle_u": self.V,
                "paddle_eta": self.eta_w, "paddle_eta_mean": self.eta_w_mean,
                "paddle_eta_target": self.eta_t}

    def attrs(self):
        return {"paddle_H": self.H}
