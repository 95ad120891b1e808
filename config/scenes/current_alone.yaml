# yaml-language-server: $schema=../scene.schema.json
# A current alone at the Umeyama (2011) conditions: d = 0.30 m, U = 0.08 m/s; the paddle stands still (docs/parts.md).
name: current_alone
description: Umeyama (2011) current alone, U = 0.08 m/s, d = 0.30 m
reference: Umeyama M. (2011) J. Waterw. Port Coast. Ocean Eng. 137(2) 85-94; He et al. (2017)

resolution:
  dp: 0.01

physics:
  h_over_dp: 2.5          # more neighbours, less wave decay (docs/method.md, smoothing length)
  cfl: 0.5               # 2.5 times the default step, same metrics at dp <= 0.02 m; 0.2 coarser (docs/notes/step-cost.md)
  delta: 0.1
  alpha: 0.003            # a flatter profile than at 0.001 (docs/method.md, viscosity and walls)
  wall_viscosity: 0.0     # free-slip walls: no boundary layer under the current (docs/method.md, viscosity and walls)
  eps: 0.0                # no XSPH: it compacts long runs (docs/method.md, XSPH)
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
    T: 1.0
    at_rest: true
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
  gauges:
    - {id: g_0.5m, x: 0.5}
    - {id: g_L1.00, x: 1.373}
    - {id: g_L2.00, x: 2.746}
    - {id: g_3L, x: 4.119}
    - {id: g_6.0m, x: 6.0}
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
    - {id: mid_z0.15, x: 2.746, z: 0.15}
