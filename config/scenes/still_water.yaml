# yaml-language-server: $schema=../scene.schema.json
# Still water in a closed tank: the hydrostatic test of the WCSPH core and DBC walls.
# Sections: identity, resolution, physics, tank, fluid, run, probes.
name: still_water
description: closed tank 2 m long, water depth d = 0.30 m, at rest; must stay at rest
reference: hydrostatic pressure p = rho0 g (d - z)

resolution:
  dp: 0.01

physics:
  h_over_dp: 2.0      # the slides use 1.7; 2.0 with delta keeps still water at rest (docs/method.md, smoothing length)
  delta: 0.1          # density diffusion (Fourtakas et al. 2019); 0 is the slides' scheme
  kappa: 10.0
  alpha: 0.01
  eps: 0.5
  cfl: 0.2
  shepard_every: 0     # density diffusion replaces the slides' Shepard filter (docs/method.md, density diffusion)

tank:
  length: 2.0
  height: 0.4

fluid:
  x0: 0.0
  depth: 0.30

run:
  t_end: 10.0
  probe_every: 0.02

probes:
  gauges:
    - {id: g_0.5, x: 0.5}
    - {id: g_1.0, x: 1.0}
    - {id: g_1.5, x: 1.5}
  points:   # pressure and velocity at mid tank, from near the bed to near the surface
    - {id: p_z0.03, x: 1.0, z: 0.03}
    - {id: p_z0.06, x: 1.0, z: 0.06}
    - {id: p_z0.10, x: 1.0, z: 0.10}
    - {id: p_z0.15, x: 1.0, z: 0.15}
    - {id: p_z0.20, x: 1.0, z: 0.20}
    - {id: p_z0.25, x: 1.0, z: 0.25}
    - {id: p_z0.28, x: 1.0, z: 0.28}
    - {id: p_wall_z0.10, x: 0.05, z: 0.10}
