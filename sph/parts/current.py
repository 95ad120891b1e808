"""Current generator: inclined inlet/outlet channels under the bed with recycling (docs/parts.md;
slides "Current generation", after Federico et al. 2012).

Layout (s = sign U). Two openings in the bed, each ``n_col`` lattice columns wide (the width
D / sin(theta) rounded to whole spacings), with left edges ``x_upstream`` < ``x_downstream``.
For U > 0 (following) the upstream opening is the inlet; for U < 0 (opposing) the downstream
one is. Beneath each opening a channel of width D leans at theta to the bed; at depth a below
the bed its left edge lies at x_o + lam a, with lam = -s / tan(theta) for the inlet (water
rises out of it moving with the current) and +s / tan(theta) for the outlet.

Buffer particles fill the channels ``n_b`` lattice rows deep. They carry the imposed velocity
    inlet:  (s cos theta, +sin theta) |U_c| zeta,   outlet: (s cos theta, -sin theta) |U_c| zeta
and hydrostatic pressure p = rho0 g (d - z) (density from the inverse Tait EOS). With the flux
correction, U_c = U d / (n_col dp sin theta): the discrete flux n_col dp U_c sin theta is U d.
Ramp: zeta = t / t0 for t <= t0, t0 = (|U| / D) (c0 / g)^2 (``ramp: slides``) or one
long-wave sloshing period of the tank, 2 L_tank / sqrt(g d) (``ramp: seiche``, which leaves no
seiche behind: ``seiche_period``), unless ``ramp_time`` is given.

Recycling: real particles in both buffers; an outlet buffer
particle that leaves the buffer's bottom (z < -n_b dp) is moved to the inlet buffer's bottom
at the same depth, x' = x - (x_out - x_in + 2 s n_b dp / tan theta), z' = z. Chosen over the
periodic-image reading (a) because it keeps every particle a real particle that the cell
list, the probes and the output see, with no image bookkeeping, and the particle count is
exactly constant by construction (particles change kind and place, none is made or removed).
Transitions after each step: inlet buffer above the bed -> fluid; fluid below the bed within
+-1 dp of the outlet opening -> outlet buffer; fluid pushed below the bed within +-1 dp of the
inlet opening -> inlet buffer.

Walls: bed particles inside a channel are removed; wall particles within 2h of a buffer take
the imposed hydrostatic pressure (kind ``wall_imposed_pressure``) instead of integrating
continuity, since DBC wall particles beside an opening gain density without bound.

Rigid lid (switch): for t <= t0 the vertical velocity of fluid in the top ``lid_layers``
spacings of the still water depth is held at zero.
"""
from __future__ import annotations

import math

import numpy as np

from .. import theory
from ..keys import Bool, ConfigError, Dict, Num, Str
from ..core import kinds
from ..scene import Particles, hydrostatic_density
from .base import Part, register

SCHEMA = Dict({
    "U": Num(0.08, -2.0, 2.0, doc="depth-mean current in the tank [m/s]; > 0 following "
                                  "(inlet upstream), < 0 opposing (inlet downstream)"),
    "D": Num(0.3, 0.01, 5.0, doc="channel width across the channel [m]"),
    "theta_deg": Num(45.0, 15.0, 75.0, doc="channel angle to the bed [degrees]"),
    "x_upstream": Num(0.8, 0.0, 200.0, doc="left edge of the opening nearer the paddle [m]"),
    "x_downstream": Num(4.8, 0.0, 200.0, doc="left edge of the opening further from the "
                                             "paddle [m]"),
    "n_b": Num(8, 1, 40, integer=True, doc="buffer depth in lattice rows (>= 2h/dp)"),
    "ramp": Str("slides", choices=("slides", "seiche"),
                doc="start-up ramp length t0 when ramp_time is null. slides: "
                    "(|U|/D)(c0/g)^2; seiche: one long-wave sloshing period of the tank, "
                    "2 tank.length / sqrt(g d): a linear ramp that long leaves no seiche "
                    "behind (use with rigid_lid false; docs/parts.md, start-up)"),
    "ramp_time": Num(None, 0.0, 100.0, nullable=True,
                     doc="start-up ramp t0 [s]; null: as parts.current.ramp says"),
    "rigid_lid": Bool(True, doc="hold w = 0 in the top lid_layers during the ramp"),
    "lid_layers": Num(3, 1, 20, integer=True, doc="rigid lid thickness in dp"),
    "flux_correction": Bool(True, doc="U_c = U d / (n_col dp sin theta) (else U d / D)"),
    "buffer_pressure": Str("hydrostatic", choices=("hydrostatic", "fluid", "wave"),
                           doc="pressure of the buffers and of the walls beside them. "
                               "hydrostatic: rho0 g (d - z) (the slides); fluid: plus the "
                               "fluid's departure from hydrostatic just above the opening, "
                               "per column bin; wave: plus only that departure's part "
                               "faster than buffer_pressure_tau (the waves' pressure)"),
    "buffer_pressure_tau": Num(2.0, 0.01, 100.0,
                               doc="time constant [s] of the slow part that the wave "
                                   "buffer pressure takes out"),
}, optional=True, doc="current generator: inclined inlet/outlet channels under the bed")


def seiche_period(length, depth, g=9.81):
    """Fundamental long-wave sloshing period of a closed tank, 2 length / sqrt(g depth).

    The inlet and outlet force the tank's long-wave modes through the flux q(t) = U d zeta(t):
    mode n obeys a_n'' + omega_n^2 a_n = S_n q'(t). A linear ramp of length t0 leaves each mode
    ringing with amplitude proportional to |sin(omega_n t0 / 2)| / (omega_n t0 / 2); with
    omega_n = n omega_1 (long waves) and t0 = 2 pi / omega_1 every mode is left at rest."""
    return 2.0 * length / math.sqrt(g * depth)


def channel_rows(x_o, lam, n_col, n_rows, dp):
    """Lattice points of a channel: per row j (depth a = (j + 1/2) dp) the n_col columns
    whose centres lie from x_o + lam a on. Returns (x, z, row)."""
    xs, zs, rows = [], [], []
    for j in range(n_rows):
        a = (j + 0.5) * dp
        first = math.ceil((x_o + lam * a) / dp - 0.5 - 1e-9)  # first centre >= edge
        cols = (first + np.arange(n_col) + 0.5) * dp
        xs.append(cols)
        zs.append(np.full(n_col, -a))
        rows.append(np.full(n_col, j))
    return np.concatenate(xs), np.concatenate(zs), np.concatenate(rows)


@register
class Current(Part):
    name = "current"
    schema = SCHEMA
    series_meta = {
        "current_zeta": ("start-up ramp factor zeta of the imposed buffer velocity", "1"),
        "current_recycled": ("particles moved from the outlet to the inlet since t = 0", "1"),
        "current_released": ("inlet buffer particles turned fluid since t = 0", "1"),
        "current_absorbed": ("fluid particles turned outlet buffer since t = 0", "1"),
        "current_returned": ("fluid particles pushed back into the inlet buffer since t = 0",
                             "1"),
        "current_n_inlet": ("particles in the inlet buffer", "1"),
        "current_n_outlet": ("particles in the outlet buffer", "1"),
        "current_n_fluid": ("fluid particles", "1"),
    }

    def __init__(self, cfg, k):
        super().__init__(cfg, k)
        c = cfg["parts"]["current"]
        self.c = c
        U = c["U"]
        if U == 0.0:
            raise ConfigError("parts.current.U = 0: a current generator needs |U| > 0 "
                              "(leave parts.current out for no current)")
        dp, h, d = k.dp, k.h, k.depth
        self.s = s = 1.0 if U > 0 else -1.0
        th = math.radians(c["theta_deg"])
        self.theta = th
        if c["n_b"] * dp < 2 * h - 1e-12:
            raise ConfigError(
                f"parts.current.n_b = {c['n_b']} rows is shallower than the kernel support "
                f"2h = {2 * h / dp:g} dp; use n_b >= {math.ceil(2 * h / dp - 1e-9)}")
        W = c["D"] / math.sin(th)
        self.n_col = n_col = int(round(W / dp))
        if n_col < 2:
            raise ConfigError(
                f"parts.current.D = {c['D']:g} m gives an opening of {W / dp:.2f} dp at "
                f"resolution.dp = {dp:g} m; the opening needs >= 2 columns "
                f"(D >= {2 * dp * math.sin(th):.3g} m)")
        self.W = n_col * dp
        x_up, x_dn = c["x_upstream"], c["x_downstream"]
        if x_up + self.W + 2 * h > x_dn:
            raise ConfigError(
                f"parts.current.x_downstream = {x_dn:g} m overlaps the upstream opening "
                f"[{x_up:g}, {x_up + self.W:g}] m; it must be >= {x_up + self.W + 2 * h:.4g} m")
        self.x_in, self.x_out = (x_up, x_dn) if s > 0 else (x_dn, x_up)
        cot = 1.0 / math.tan(th)
        self.lam_in = -s * cot
        self.lam_out = s * cot
        nb = c["n_b"]
        self.z_bottom = -nb * dp
        self.shift = self.x_out - self.x_in + 2 * s * nb * dp * cot
        # the channels' lattice points, and how far they reach below the bed
        self._rows = {}
        for kind, x_o, lam in ((kinds.BUFFER_IN, self.x_in, self.lam_in),
                               (kinds.BUFFER_OUT, self.x_out, self.lam_out)):
            bx, bz, _ = channel_rows(x_o, lam, n_col, nb, dp)
            self._rows[kind] = (bx, bz)
        allx = np.concatenate([r[0] for r in self._rows.values()])
        lo, hi = float(allx.min()) - 0.5 * dp, float(allx.max()) + 0.5 * dp
        L = cfg["tank"]["length"]
        if hi > L - 2 * h:
            raise ConfigError(
                f"parts.current: the downstream channel reaches x = {hi:.4g} m, within 2h of "
                f"the right wall (tank.length = {L:g} m); parts.current.x_downstream "
                f"must be <= {x_dn - (hi - L + 2 * h):.4g} m")
        pist = (cfg.get("parts") or {}).get("piston")
        x_min = 2 * h
        if pist:
            x_min = (pist["stroke_limit"] or 0.5 * d) + 2 * h + 2 * dp
        if lo < x_min:
            raise ConfigError(
                f"parts.current.x_upstream = {x_up:g} m: the upstream channel reaches "
                f"x = {lo:.4g} m, inside the {'paddle travel' if pist else 'left wall'}; "
                f"x_upstream must be >= {x_up + x_min - lo:.4g} m")
        sp = (cfg.get("parts") or {}).get("sponge")
        if sp and x_dn + self.W + 2 * h > sp["x_start"]:
            raise ConfigError(
                f"parts.current.x_downstream = {x_dn:g} m: the opening [{x_dn:g}, "
                f"{x_dn + self.W:.4g}] m overlaps the sponge (parts.sponge.x_start = "
                f"{sp['x_start']:g} m); x_downstream must be <= "
                f"{sp['x_start'] - self.W - 2 * h:.4g} m")
        if pist and not pist["at_rest"]:
            # the waves must propagate on the current (blocking) and not break there
            try:
                omega = 2 * math.pi / pist["T"]
                H_cur = pist["H"] if pist["H_at"] == "current" else \
                    pist["H"] * theory.wave_action_ratio(omega, d, U, k.g)
                theory.check_wave(H_cur, pist["T"], d, U, k.g)
            except theory.WaveError as e:
                raise ConfigError(f"parts.current.U = {U:g} m/s with parts.piston: {e}") from e
        if c["flux_correction"]:
            self.Uc = abs(U) * d / (n_col * dp * math.sin(th))
        else:
            self.Uc = abs(U) * d / c["D"]
        if c["ramp_time"] is not None:
            self.t0 = c["ramp_time"]
        elif c["ramp"] == "seiche":
            self.t0 = seiche_period(L, d, k.g)
        else:
            self.t0 = abs(U) / c["D"] * (k.c0 / k.g) ** 2
        self.zeta = 0.0
        self.counts = np.zeros(4, np.int64)  # released, absorbed, recycled, pushed back
        ext = 1.0 * dp
        self.in_box = (self.x_in - ext, self.x_in + self.W + ext)
        self.out_box = (self.x_out - ext, self.x_out + self.W + ext)
        self.bed_holes = (self.in_box, self.out_box)
        # bins for buffer_pressure: the opening and 2h beyond each side, 2 dp wide
        self._pw = 2 * dp
        self._pbins = []
        for x_o in (self.x_in, self.x_out):
            lo = x_o - 2 * h
            self._pbins.append((lo, int(math.ceil((self.W + 4 * h) / self._pw))))
        self._pslow = [np.zeros(n) for _, n in self._pbins]

    # ---------------------------------------------------------------- particles
    def edit_particles(self, groups):
        k = self.k
        dp = k.dp
        self._buf = []
        cut = []
        for kind, (bx, bz) in self._rows.items():
            self._buf.append((bx, bz, kind))
            cut.append((bx, bz))
        out = []
        bx_all = np.concatenate([b[0] for b in self._buf])
        bz_all = np.concatenate([b[1] for b in self._buf])
        for g in groups:
            if not np.any(g.kind == kinds.WALL):
                out.append(g)
                continue
            keep = np.ones(len(g.x), bool)
            imposed = np.zeros(len(g.x), bool)
            for bx, bz in cut:
                # wall particles on a channel lattice point are removed
                key_b = set(zip(np.floor(bx / dp).astype(int), np.floor(bz / dp).astype(int)))
                gi = zip(np.floor(g.x / dp).astype(int), np.floor(g.z / dp).astype(int))
                keep &= np.array([p not in key_b for p in gi], bool)
            # walls within 2h of a buffer particle: imposed hydrostatic pressure
            for i in np.nonzero(keep & (g.kind == kinds.WALL))[0]:
                r2 = (bx_all - g.x[i]) ** 2 + (bz_all - g.z[i]) ** 2
                if r2.min() < (2 * k.h) ** 2:
                    imposed[i] = True
            kind = np.where(imposed, kinds.WALL_IMPOSED, g.kind).astype(np.int32)
            rho = np.where(imposed, hydrostatic_density(g.z, k.depth, k), g.rho)
            out.append(Particles(g.x[keep], g.z[keep], kind[keep], rho[keep], g.u[keep],
                                 g.w[keep]))
        return out

    def particles(self):
        k = self.k
        x = np.concatenate([b[0] for b in self._buf])
        z = np.concatenate([b[1] for b in self._buf])
        kind = np.concatenate([np.full(len(b[0]), b[2], np.int32) for b in self._buf])
        return Particles(x, z, kind, hydrostatic_density(z, k.depth, k), np.zeros(len(x)),
                         np.zeros(len(x)))

    # ---------------------------------------------------------------- hooks
    def velocities(self, t):
        zeta = 1.0 if self.t0 == 0 or t >= self.t0 else t / self.t0
        a = self.Uc * zeta
        ux = self.s * a * math.cos(self.theta)
        wz = a * math.sin(self.theta)
        return zeta, ux, wz

    def _candidates(self, sim):
        """idx, m: the buffer particles and the fluid below the bed (``current_collect``:
        on the CPU their indices, on the device every particle, each body testing its
        kind)."""
        idx = getattr(self, "_idx", None)
        if idx is None or idx.shape[0] != sim.n:
            idx = self._idx = np.empty(sim.n, np.int64)
        return idx, sim.loops.current_collect(sim.kind, sim.S[1], idx)

    def before_forces(self, sim, t):
        # buffer velocity at time t enters the rate pass (viscosity, XSPH, DBC continuity)
        self.zeta, ux, wz = self.velocities(t)
        k, S = self.k, sim.S
        idx, m = self._candidates(sim)
        sim.loops.current_impose(idx, m, S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7],
                                 sim.kind, ux, wz, ux, -wz, 0.0, k.depth, k.rho0, k.g, k.B)

    def after_step(self, sim, t, dt):
        k, S = self.k, sim.S
        # move buffers with the velocity at mid-step
        _, ux, wz = self.velocities(t + 0.5 * dt)
        idx, m = self._candidates(sim)
        sim.loops.current_impose(idx, m, S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7],
                                 sim.kind, ux, wz, ux, -wz, dt, k.depth, k.rho0, k.g, k.B)
        sim.loops.current_transitions(idx, m, S[0], S[1], S[4], S[7], sim.kind,
                                      self.in_box[0], self.in_box[1], self.out_box[0],
                                      self.out_box[1], self.z_bottom, self.shift, k.depth,
                                      k.rho0, k.g, k.B, self.counts)
        if self.c["rigid_lid"] and t + dt <= self.t0:
            sim.loops.current_lid(S[1], S[3], S[6], sim.kind,
                                  k.depth - self.c["lid_layers"] * k.dp)
        if self.c.get("buffer_pressure", "hydrostatic") != "hydrostatic":
            # .get: a checkpoint written before the key existed resumes hydrostatic
            self._buffer_pressure(sim, dt)

    def _buffer_pressure(self, sim, dt):
        """Buffers and the walls beside them take the pressure of the fluid just above
        their opening (``buffer_pressure``): the bed's hydrostatic pressure plus the mean
        departure from it of the fluid within 2h above the bed, in bins of 2 dp across the
        opening and 2h beyond each side. The EOS of the next step sees it."""
        k, S = self.k, sim.S
        for j, (lo, nbin) in enumerate(self._pbins):
            acc = np.zeros(nbin)
            cnt = np.zeros(nbin)
            sim.loops.current_bed_departure(S[0], S[1], S[4], sim.kind, lo, self._pw, nbin,
                                            2 * k.h, k.depth, k.rho0, k.g, k.B, acc, cnt)
            dep = np.where(cnt > 0, acc / np.maximum(cnt, 1.0), 0.0)
            if self.c["buffer_pressure"] == "wave":
                a = min(1.0, dt / self.c["buffer_pressure_tau"])
                self._pslow[j] += a * (dep - self._pslow[j])
                dep = dep - self._pslow[j]
            kb = kinds.BUFFER_IN if j == 0 else kinds.BUFFER_OUT
            sim.loops.current_add_departure(S[0], S[1], S[4], S[7], sim.kind, kb, lo,
                                            self._pw, nbin, dep, k.depth, k.rho0, k.g, k.B)

    def sample(self, sim):
        kk = sim.kind
        return {"current_zeta": self.zeta, "current_released": float(self.counts[0]),
                "current_absorbed": float(self.counts[1]),
                "current_recycled": float(self.counts[2]),
                "current_returned": float(self.counts[3]),
                "current_n_inlet": float(np.count_nonzero(kk == kinds.BUFFER_IN)),
                "current_n_outlet": float(np.count_nonzero(kk == kinds.BUFFER_OUT)),
                "current_n_fluid": float(np.count_nonzero(kk == kinds.FLUID))}

    def attrs(self):
        return {"current_Uc": self.Uc, "current_t0": self.t0, "current_n_col": self.n_col,
                "current_x_inlet": self.x_in, "current_x_outlet": self.x_out}
