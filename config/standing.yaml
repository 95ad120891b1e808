# The standing-wave instrument (docs/method.md, the standing-wave instrument): the scheme's
# own decay on a linear standing wave at three spacings, the walls' part from basins of one
# and two wavelengths, and the budget one term at a time at dp = 0.01 m; the same for the
# scheme with the walls' pressure extrapolated from the fluid (docs/method.md, walls).
# `snakemake --cores 2 publish --configfile config/standing.yaml`
results: results/standing
threads: 2
scenes:
  # the wave scenes' scheme at three spacings: the decay's order in dp
  standing_wave_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02}
  standing_wave: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01}
  standing_wave_dp0005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.005}
  # the budget at dp = 0.01 m, one term at a time (and the walls at 0.02 m)
  standing_alpha0: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: viscosity, set: [physics.alpha=0]}
  standing_delta005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: density diffusion, set: [physics.delta=0.05]}
  standing_h30: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: kernel, set: [physics.h_over_dp=3.0]}
  standing_two_wavelengths: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: walls, set: [tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  standing_two_wavelengths_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, term: walls, set: [tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  standing_cfl02: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: time step, set: [physics.cfl=0.2]}
  # the walls' pressure extrapolated from the fluid (Adami et al. 2012): its own rows at three
  # spacings, its walls' share, and its viscosity term
  standing_ext_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: extrapolated walls, set: [physics.wall_boundary=extrapolated]}
  standing_ext: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: extrapolated walls, set: [physics.wall_boundary=extrapolated]}
  standing_ext_dp0005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.005, scheme: extrapolated walls, set: [physics.wall_boundary=extrapolated]}
  standing_ext_two_wavelengths_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: extrapolated walls, term: walls, set: [physics.wall_boundary=extrapolated, tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  standing_ext_two_wavelengths: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: extrapolated walls, term: walls, set: [physics.wall_boundary=extrapolated, tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  standing_ext_alpha0: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: extrapolated walls, term: viscosity, set: [physics.wall_boundary=extrapolated, physics.alpha=0]}
  standing_ext_alpha0_two_wavelengths: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: extrapolated walls, term: viscosity, set: [physics.wall_boundary=extrapolated, physics.alpha=0, tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  # the particle order: a start disordered by +- 0.2 dp, and the same with particle shifting
  standing_jitter02: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: particle order, set: [fluid.jitter=0.2]}
  standing_ext_jitter02_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: extrapolated walls, term: particle order, set: [physics.wall_boundary=extrapolated, fluid.jitter=0.2]}
  standing_ext_jitter02: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: extrapolated walls, term: particle order, set: [physics.wall_boundary=extrapolated, fluid.jitter=0.2]}
  standing_ext_jitter02_shifting: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: extrapolated walls, term: particle order and shifting, set: [physics.wall_boundary=extrapolated, fluid.jitter=0.2, physics.shifting=0.05]}
effective_region: {H_tol: 0.1}
publish: docs/validation/standing
