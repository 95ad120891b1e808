# yaml-language-server: $schema=../../scene.schema.json
# Hard case: still water at dp = d/4 = 0.075 m, the coarsest the checks allow.
# Generated from the scene named in 'description'; judged by workflow rule
# table_stability (config/config.yaml, scenes with analysis: stability).
name: hard_coarsest
description: still_water.yaml at the coarsest dp the checks allow (4 particles over the depth)
reference: hydrostatic pressure p = rho0 g (d - z)
resolution: {dp: 0.075}
physics: {h_over_dp: 2.0, delta: 0.1, kappa: 10.0, alpha: 0.01, eps: 0.5, cfl: 0.2, shepard_every: 0}
tank: {length: 2.0, height: 0.4}
fluid: {x0: 0.0, depth: 0.3}
run: {t_end: 20.0, probe_every: 0.02}
probes:
  gauges:
  - {id: g_0.5, x: 0.5}
  - {id: g_1.0, x: 1.0}
  - {id: g_1.5, x: 1.5}
  points:
  - {id: p_z0.03, x: 1.0, z: 0.03}
  - {id: p_z0.06, x: 1.0, z: 0.06}
  - {id: p_z0.10, x: 1.0, z: 0.1}
  - {id: p_z0.15, x: 1.0, z: 0.15}
  - {id: p_z0.20, x: 1.0, z: 0.2}
  - {id: p_z0.25, x: 1.0, z: 0.25}
  - {id: p_z0.28, x: 1.0, z: 0.28}
  - {id: p_wall_z0.10, x: 0.05, z: 0.1}
