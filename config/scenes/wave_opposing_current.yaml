# Waves opposing a current at the Umeyama (2011) conditions (data/umeyama2011/conditions.yaml):
# d = 0.30 m, T = 1.0 s, H = 2.34 cm on the current, U = -0.08 m/s (Doppler-shifted Fenton
# L = 1.2549 m). Current channels (theta = 45 deg, D = 0.3 m): inlet downstream of the gauges, outlet near the paddle (the mirror image).
# The inlet is 2.9 m downstream of the probes at x = 4.119 m (tank 9.7 m): with it 0.68 m
# downstream (tank 7.5 m), the inlet's jet had not become a uniform current at the probes
# (dp = 0.02 m: velocity NRMSE 15-17 % against Fenton + U, wave height -19.9 %).
# The paddle and the sponge work in still water; the paddle height is set from the
# wave-action ratio (parts.piston.H_at: current) so that 2.34 cm arrives on the current.
name: wave_opposing_current
description: Umeyama (2011) waves opposing a current, T = 1 s, H = 2.34 cm, U = -0.08 m/s
reference: Umeyama M. (2011) J. Waterw. Port Coast. Ocean Eng. 137(2) 85-94; He et al. (2017)

resolution:
  dp: 0.01

physics:
  # h = 2.5 dp and no XSPH (eps = 0), as in the wave-alone scenes (measured, dp = 0.02 m,
  # 20 s, commit 773f189's engine; H at 3L, L, K_r, crest/trough/mean velocity NRMSE against
  # Fenton + U): waves following, h = 2.0 dp with eps = 0.5 in the 7.5 m tank -15.7 %,
  # -0.5 %, 1.1 %, 7.7/3.8/2.1 %; h = 2.5 dp, eps = 0, 9.7 m tank -6.2 %, -1.3 %, 1.0 %,
  # 5.2/2.6/2.1 %. Waves opposing, h = 2.0 dp, eps = 0.5 -25.8 %, -1.8 %, 3.2 %,
  # 12.2/5.3/4.4 %; h = 2.5 dp, eps = 0 -12.3 %, -1.0 %, 0.7 %, 7.1/3.4/2.1 %
  # (README "Why h = 2.5 dp and no XSPH in the wave and current scenes")
  h_over_dp: 2.5
  delta: 0.1
  # alpha 0.003 and free-slip walls (measured at h = 2.0 dp; wave_alone, dp = 0.02 m,
  # 20 s: H at 3L -21.1 % with alpha = 0.01, -13.5 % with 0.003,
  # -12.4 % adding free slip, -11.2 % with 0.001 and free slip); with the DBC no-slip bed the
  # current's profile at 3L shears to 0.049-0.099 m/s (README, "Currents")
  alpha: 0.003
  wall_viscosity: 0.0
  eps: 0.0
  # packing relaxation (README "Currents", "Why the current stratified"): without it the
  # inlet's fluid and the tank's fluid are packed differently, the sum form turns that into
  # a horizontal density gradient, and the current stratifies under a still surface layer
  # (current_alone, dp = 0.02 m, profile NRMSE over 28-32 s: 45.8 % without, 11.4 % with;
  # wave_alone, dp = 0.02 m, 20 s: H at 3L -2.86 % without, -2.62 % with)
  packing_tau: 1.0
  packing_surface_tau: 1.0

tank:
  length: 9.7
  height: 0.40

fluid:
  depth: 0.30
  # rows closer with depth, so that the initial fluid is packed as its hydrostatic density says
  lattice: hydrostatic

run:
  t_end: 20.0
  probe_every: 0.025

parts:
  piston:
    H: 0.0234
    H_at: current
    T: 1.0
    absorption: seed
  current:
    U: -0.08
    D: 0.3
    theta_deg: 45.0
    x_upstream: 0.8
    x_downstream: 7.0
    n_b: 8
    rigid_lid: true
  sponge:
    x_start: 7.6
    length: 2.1
    alpha_s: 5.0

probes:
  gauges:
    - {id: g_0.5m, x: 0.5}
    - {id: g_1.50m, x: 1.5}
    - {id: g_2.00m, x: 2.0}
    - {id: g_2.50m, x: 2.5}
    - {id: g_3.00m, x: 3.0}
    - {id: g_3.50m, x: 3.5}
    - {id: g_3L, x: 4.119}
    - {id: g_3L+L/10, x: 4.244}
    - {id: g_3L+L/4, x: 4.433}
    - {id: g_5.0m, x: 5.0}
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
