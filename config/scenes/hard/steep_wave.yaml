# yaml-language-server: $schema=../../scene.schema.json
# Hard case: a steep wave, H/L = 0.08 at T = 1 s, d = 0.30 m (H = 0.11 m at the paddle).
# Generated from the scene named in 'description'; judged by workflow rule
# table_stability (config/config.yaml, scenes with analysis: stability).
name: hard_steep_wave
description: wave_alone.yaml with H/L = 0.08 (H = 0.11 m; Miche limit 0.171 m)
reference: Umeyama M. (2011) J. Waterw. Port Coast. Ocean Eng. 137(2) 85-94; He et al. (2017)
resolution: {dp: 0.02}
physics: {h_over_dp: 2.5, delta: 0.1, alpha: 0.0002, wall_viscosity: 0.0, eps: 0.0, cfl: 0.5, shifting: 0.05, shifting_every: 8, gradient_correction: 0.7, correction_lag: true}  # as wave_alone
tank: {length: 6.9, height: 0.4}
fluid: {depth: 0.3}
run: {t_end: 15.0, probe_every: 0.025}
parts:
  piston: {H: 0.11, T: 1.0, absorption: seed}
  sponge: {x_start: 4.8, length: 2.1, alpha_s: 5.0}
probes:
  gauges:
  - {id: g_L0.25, x: 0.343}
  - {id: g_L0.50, x: 0.686}
  - {id: g_L0.75, x: 1.03}
  - {id: g_L1.00, x: 1.373}
  - {id: g_L1.25, x: 1.716}
  - {id: g_L1.50, x: 2.059}
  - {id: g_L1.75, x: 2.403}
  - {id: g_L2.00, x: 2.746}
  - {id: g_L2.25, x: 3.089}
  - {id: g_L2.50, x: 3.432}
  - {id: g_L2.75, x: 3.776}
  - {id: g_3L, x: 4.119}
  - {id: g_3L+L/10, x: 4.256}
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
