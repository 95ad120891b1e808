# yaml-language-server: $schema=../../scene.schema.json
# Hard case: the dam break at physics.cfl = 0.5, the largest the schema allows.
# Generated from the scene named in 'description'; judged by workflow rule
# table_stability (config/config.yaml, scenes with analysis: stability).
name: hard_cfl_max
description: dam_break.yaml at the largest CFL the schema allows
reference: Koshizuka S., Oka Y. (1996) Nucl. Sci. Eng. 123, 421-434
resolution: {dp: 0.00365}
physics: {h_over_dp: 2.0, delta: 0.1, kappa: 10.0, alpha: 0.01, eps: 0.5, cfl: 0.5, shepard_every: 0}
tank: {length: 0.584, height: 1.168}
fluid: {x0: 0.0, x1: 0.146, depth: 0.292}
run: {t_end: 1.0, probe_every: 0.005, snapshot_every: 0.05}
probes:
  front: true
  gauges:
  - {id: g_0.5a, x: 0.073}
  - {id: g_3a, x: 0.438}
