# Test of the paddle's active absorption: the wave-alone tank closed by a vertical wall at the
# far end and no sponge, so that everything the wall reflects comes back to the paddle, which
# must absorb it. Switch the law with --set parts.piston.absorption=seed|no_evanescent|
# shallow_water|off. Judge by the incident height from the three-gauge split.
name: absorbing_paddle
description: wave-alone tank closed by a wall at x = 6.9 m, no sponge; tests paddle absorption
reference: Umeyama M. (2011) J. Waterw. Port Coast. Ocean Eng. 137(2) 85-94; He et al. (2017)

resolution:
  dp: 0.01

physics:
  # h = 2.5 dp (measured, wave_alone, 20 s: H at 3L -2.5 % at dp = 0.02 m and +0.35 % at
  # 0.01 m, against -11.9 % and -8.0 % at h = 2.0 dp; README "Why h = 2.5 dp in the
  # wave-alone scenes"): more neighbours, less spurious vorticity damping the waves
  h_over_dp: 2.5
  delta: 0.1
  # alpha 0.003 and free-slip walls (measured at h = 2.0 dp; wave_alone, dp = 0.02 m,
  # 20 s: H at 3L -21.1 % with alpha = 0.01, -13.5 % with 0.003,
  # -12.4 % adding free slip, -11.2 % with 0.001 and free slip); with the DBC no-slip bed the
  # current's profile at 3L shears to 0.049-0.099 m/s (README, "Currents")
  alpha: 0.003
  wall_viscosity: 0.0
  # no XSPH (eps = 0; the engine default is 0.5). Measured at dp = 0.02 m with the
  # absorbing paddle closed by a wall over 60 s: with eps = 0.5 the particles compact (kernel
  # sum 1.14 rho0 and nearest neighbour 0.71 dp by 60 s while the continuity density stays at
  # 1.004 rho0), the level falls 25-30 mm and the incident height at 3L falls to 0.50-0.56 of
  # the target over 50-60 s; with eps = 0 the level holds within 2.6 mm and the incident
  # height stays at 0.925-1.003 of the target over 10-60 s. Wave alone at 20 s: H at 3L
  # -2.72 % against -2.39 %, L -0.09 % against -1.18 % (README "Why no XSPH in the wave scenes")
  eps: 0.0

tank:
  length: 6.9           # 3L to the gauges, 0.6 m of room, then the sponge
  height: 0.40

fluid:
  depth: 0.30

run:
  t_end: 30.0           # 20 periods after the reflected wave first returns to the paddle
  probe_every: 0.025    # T/40

parts:
  piston:
    H: 0.0234
    T: 1.0
    absorption: seed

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
