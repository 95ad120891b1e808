# yaml-language-server: $schema=../scene.schema.json
# Waves following a current at the Umeyama (2011) conditions: U = +0.08 m/s, H = 2.34 cm on the current (docs/parts.md).
name: wave_following_current
description: Umeyama (2011) waves following a current, T = 1 s, H = 2.34 cm, U = +0.08 m/s
reference: Umeyama M. (2011) J. Waterw. Port Coast. Ocean Eng. 137(2) 85-94; He et al. (2017)

resolution:
  dp: 0.01

physics:
  h_over_dp: 2.5          # more neighbours, less wave decay (docs/method.md, smoothing length)
  cfl: 0.4               # twice the default step: 0.5 moves H at 3L by over 0.5 points; 0.2 coarser than dp 0.02 m (docs/notes/step-cost.md)
  delta: 0.1
  alpha: 0.0005           # half the plain scheme's viscosity: at 0.0002 the following waves decay faster on the current (docs/notes/scheme-front.md)
  wall_viscosity: 0.0     # free-slip walls: no boundary layer under the current (docs/method.md, viscosity and walls)
  eps: 0.0                # no XSPH: it compacts long runs (docs/method.md, XSPH)
  shifting: 0.05          # particle shifting evens the disordered particles out (docs/method.md, particle shifting)
  shifting_every: 8       # a shift every 8 steps: most of its gain at a fraction of its cost (docs/notes/scheme-front.md)
  gradient_correction: 0.7   # partial kernel gradient correction: the decay along the tank halved (docs/notes/scheme-front.md)
  correction_lag: true    # the correction's sums from shifting's pair pass, no pass of its own (docs/method.md, gradient correction)
  packing_tau: 1.0        # packing relaxation, interior (docs/method.md, packing relaxation)
  packing_surface_tau: 1.0   # packing relaxation, surface rows (docs/method.md, packing relaxation)

tank:
  length: 9.7             # the far opening 2.8 m past the probes at 3L (docs/parts.md, current generator)
  height: 0.40

fluid:
  depth: 0.30
  lattice: hydrostatic    # rows packed as the hydrostatic density says (docs/method.md, packing relaxation)

run:
  t_end: 30.0             # the analysis window starts after the 11.3 s seiche ramp (docs/parts.md, start-up)
  probe_every: 0.025

parts:
  piston:
    H: 0.0234
    H_at: current         # paddle height from wave action, so H arrives on the current (docs/parts.md, piston)
    T: 1.0
    absorption: seed
  current:
    U: 0.08
    D: 0.3
    theta_deg: 45.0
    x_upstream: 0.8
    x_downstream: 6.9
    n_b: 8
    rigid_lid: false
    ramp: seiche          # one sloshing period: no seiche left, no lid needed (docs/parts.md, start-up)
    buffer_pressure: wave # the buffers take the waves' pressure: the outlet's drain into the bed halved (docs/notes/wave-current-factors.md)
  sponge:
    x_start: 7.6
    length: 2.1
    alpha_s: 5.0

probes:
  # every 0.1 m to 1.5 m, then every 0.25 m: the height along the tank (docs/method.md, height along the tank)
  gauges:
    - {id: g_0.10m, x: 0.10}
    - {id: g_0.20m, x: 0.20}
    - {id: g_0.30m, x: 0.30}
    - {id: g_0.40m, x: 0.40}
    - {id: g_0.50m, x: 0.50}
    - {id: g_0.60m, x: 0.60}
    - {id: g_0.70m, x: 0.70}
    - {id: g_0.80m, x: 0.80}
    - {id: g_0.90m, x: 0.90}
    - {id: g_1.00m, x: 1.00}
    - {id: g_1.10m, x: 1.10}
    - {id: g_1.20m, x: 1.20}
    - {id: g_1.30m, x: 1.30}
    - {id: g_1.40m, x: 1.40}
    - {id: g_1.50m, x: 1.50}
    - {id: g_1.75m, x: 1.75}
    - {id: g_2.00m, x: 2.00}
    - {id: g_2.25m, x: 2.25}
    - {id: g_2.50m, x: 2.50}
    - {id: g_2.75m, x: 2.75}
    - {id: g_3.00m, x: 3.00}
    - {id: g_3.25m, x: 3.25}
    - {id: g_3.50m, x: 3.50}
    - {id: g_3.75m, x: 3.75}
    - {id: g_3L, x: 4.119}
    - {id: g_3L+L/10, x: 4.268}
    - {id: g_3L+L/4, x: 4.492}
    - {id: g_6.00m, x: 6.00}
  points:
    - {id: u_z0.03, x: 4.119, z: 0.03}
    - {id: u_z0.06, x: 4.119, z: 0.06}
    - {id: u_z0.09, x: 4.119, z: 0.09}
    - {id: u_z0.12, x: 4.119, z: 0.12}
    - {id: u_z0.15, x: 4.119, z: 0.15}
    - {id: u_z0.18, x: 4.119, z: 0.18}
    - {id: u_z0.21, x: 4.119, z: 0.21}
    - {id: u_z0.24, x: 4.119, z: 0.24}
    - {id: u_z0.27, x: 4.119, z: 0.27}
    # the current's profile along the tank, at the gauges (docs/method.md, height along the tank)
    - {id: s0.30_z0.03, x: 0.30, z: 0.03}
    - {id: s0.30_z0.06, x: 0.30, z: 0.06}
    - {id: s0.30_z0.09, x: 0.30, z: 0.09}
    - {id: s0.30_z0.12, x: 0.30, z: 0.12}
    - {id: s0.30_z0.15, x: 0.30, z: 0.15}
    - {id: s0.30_z0.18, x: 0.30, z: 0.18}
    - {id: s0.30_z0.21, x: 0.30, z: 0.21}
    - {id: s0.30_z0.24, x: 0.30, z: 0.24}
    - {id: s0.30_z0.27, x: 0.30, z: 0.27}
    - {id: s0.60_z0.03, x: 0.60, z: 0.03}
    - {id: s0.60_z0.06, x: 0.60, z: 0.06}
    - {id: s0.60_z0.09, x: 0.60, z: 0.09}
    - {id: s0.60_z0.12, x: 0.60, z: 0.12}
    - {id: s0.60_z0.15, x: 0.60, z: 0.15}
    - {id: s0.60_z0.18, x: 0.60, z: 0.18}
    - {id: s0.60_z0.21, x: 0.60, z: 0.21}
    - {id: s0.60_z0.24, x: 0.60, z: 0.24}
    - {id: s0.60_z0.27, x: 0.60, z: 0.27}
    - {id: s0.90_z0.03, x: 0.90, z: 0.03}
    - {id: s0.90_z0.06, x: 0.90, z: 0.06}
    - {id: s0.90_z0.09, x: 0.90, z: 0.09}
    - {id: s0.90_z0.12, x: 0.90, z: 0.12}
    - {id: s0.90_z0.15, x: 0.90, z: 0.15}
    - {id: s0.90_z0.18, x: 0.90, z: 0.18}
    - {id: s0.90_z0.21, x: 0.90, z: 0.21}
    - {id: s0.90_z0.24, x: 0.90, z: 0.24}
    - {id: s0.90_z0.27, x: 0.90, z: 0.27}
    - {id: s1.20_z0.03, x: 1.20, z: 0.03}
    - {id: s1.20_z0.06, x: 1.20, z: 0.06}
    - {id: s1.20_z0.09, x: 1.20, z: 0.09}
    - {id: s1.20_z0.12, x: 1.20, z: 0.12}
    - {id: s1.20_z0.15, x: 1.20, z: 0.15}
    - {id: s1.20_z0.18, x: 1.20, z: 0.18}
    - {id: s1.20_z0.21, x: 1.20, z: 0.21}
    - {id: s1.20_z0.24, x: 1.20, z: 0.24}
    - {id: s1.20_z0.27, x: 1.20, z: 0.27}
    - {id: s1.50_z0.03, x: 1.50, z: 0.03}
    - {id: s1.50_z0.06, x: 1.50, z: 0.06}
    - {id: s1.50_z0.09, x: 1.50, z: 0.09}
    - {id: s1.50_z0.12, x: 1.50, z: 0.12}
    - {id: s1.50_z0.15, x: 1.50, z: 0.15}
    - {id: s1.50_z0.18, x: 1.50, z: 0.18}
    - {id: s1.50_z0.21, x: 1.50, z: 0.21}
    - {id: s1.50_z0.24, x: 1.50, z: 0.24}
    - {id: s1.50_z0.27, x: 1.50, z: 0.27}
    - {id: s2.00_z0.03, x: 2.00, z: 0.03}
    - {id: s2.00_z0.06, x: 2.00, z: 0.06}
    - {id: s2.00_z0.09, x: 2.00, z: 0.09}
    - {id: s2.00_z0.12, x: 2.00, z: 0.12}
    - {id: s2.00_z0.15, x: 2.00, z: 0.15}
    - {id: s2.00_z0.18, x: 2.00, z: 0.18}
    - {id: s2.00_z0.21, x: 2.00, z: 0.21}
    - {id: s2.00_z0.24, x: 2.00, z: 0.24}
    - {id: s2.00_z0.27, x: 2.00, z: 0.27}
    - {id: s2.50_z0.03, x: 2.50, z: 0.03}
    - {id: s2.50_z0.06, x: 2.50, z: 0.06}
    - {id: s2.50_z0.09, x: 2.50, z: 0.09}
    - {id: s2.50_z0.12, x: 2.50, z: 0.12}
    - {id: s2.50_z0.15, x: 2.50, z: 0.15}
    - {id: s2.50_z0.18, x: 2.50, z: 0.18}
    - {id: s2.50_z0.21, x: 2.50, z: 0.21}
    - {id: s2.50_z0.24, x: 2.50, z: 0.24}
    - {id: s2.50_z0.27, x: 2.50, z: 0.27}
    - {id: s3.00_z0.03, x: 3.00, z: 0.03}
    - {id: s3.00_z0.06, x: 3.00, z: 0.06}
    - {id: s3.00_z0.09, x: 3.00, z: 0.09}
    - {id: s3.00_z0.12, x: 3.00, z: 0.12}
    - {id: s3.00_z0.15, x: 3.00, z: 0.15}
    - {id: s3.00_z0.18, x: 3.00, z: 0.18}
    - {id: s3.00_z0.21, x: 3.00, z: 0.21}
    - {id: s3.00_z0.24, x: 3.00, z: 0.24}
    - {id: s3.00_z0.27, x: 3.00, z: 0.27}
    - {id: s3.50_z0.03, x: 3.50, z: 0.03}
    - {id: s3.50_z0.06, x: 3.50, z: 0.06}
    - {id: s3.50_z0.09, x: 3.50, z: 0.09}
    - {id: s3.50_z0.12, x: 3.50, z: 0.12}
    - {id: s3.50_z0.15, x: 3.50, z: 0.15}
    - {id: s3.50_z0.18, x: 3.50, z: 0.18}
    - {id: s3.50_z0.21, x: 3.50, z: 0.21}
    - {id: s3.50_z0.24, x: 3.50, z: 0.24}
    - {id: s3.50_z0.27, x: 3.50, z: 0.27}
