# yaml-language-server: $schema=../scene.schema.json
# Regular waves alone at the Umeyama (2011) conditions: d = 0.30 m, T = 1 s, H = 2.34 cm (data/umeyama2011/).
name: wave_alone
description: Umeyama (2011) waves alone, T = 1 s, H = 2.34 cm, d = 0.30 m
reference: Umeyama M. (2011) J. Waterw. Port Coast. Ocean Eng. 137(2) 85-94; He et al. (2017)

resolution:
  dp: 0.01

physics:
  h_over_dp: 2.5          # more neighbours, less wave decay (docs/method.md, smoothing length)
  cfl: 0.5               # 2.5 times the default step, same wave and current metrics (docs/notes/step-cost.md)
  delta: 0.1
  alpha: 0.0002           # a fifth of the plain scheme's viscosity: the correction keeps the particles stable (docs/notes/scheme-front.md)
  wall_viscosity: 0.0     # free-slip walls: no boundary layer under the current (docs/method.md, viscosity and walls)
  eps: 0.0                # no XSPH: it compacts long runs (docs/method.md, XSPH)
  shifting: 0.05          # particle shifting evens the disordered particles out (docs/method.md, particle shifting)
  shifting_every: 8       # a shift every 8 steps: most of its gain at a fraction of its cost (docs/notes/scheme-front.md)
  gradient_correction: 0.7   # partial kernel gradient correction: the decay along the tank halved (docs/notes/scheme-front.md)
  correction_lag: true    # the correction's sums from shifting's pair pass, no pass of its own (docs/method.md, gradient correction)

tank:
  length: 6.9             # 3L to the gauges, room, then the sponge
  height: 0.40

fluid:
  depth: 0.30

run:
  t_end: 20.0
  probe_every: 0.025    # T/40

parts:
  piston:
    H: 0.0234
    T: 1.0
    absorption: seed
  sponge:
    x_start: 4.8
    length: 2.1         # 1.53 L
    alpha_s: 5.0

probes:
  gauges:
    - {id: g_L0.25, x: 0.343}
    - {id: g_L0.50, x: 0.686}
    - {id: g_L0.75, x: 1.030}
    - {id: g_L1.00, x: 1.373}
    - {id: g_L1.25, x: 1.716}
    - {id: g_L1.50, x: 2.059}
    - {id: g_L1.75, x: 2.403}
    - {id: g_L2.00, x: 2.746}
    - {id: g_L2.25, x: 3.089}
    - {id: g_L2.50, x: 3.432}
    - {id: g_L2.75, x: 3.776}
    - {id: g_3L, x: 4.119}          # the Umeyama gauge
    - {id: g_3L+L/10, x: 4.256}     # reflection array (Mansard and Funke spacing)
    - {id: g_3L+L/4, x: 4.462}
    - {id: g_L3.50, x: 4.806}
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
