# The standing-wave instrument (docs/method.md, the standing-wave instrument): the scheme's
# own decay on a linear standing wave, at three spacings, and its budget one term at a time
# at dp = 0.01 and 0.005 m. `snakemake --cores 2 publish --configfile config/standing.yaml`
results: results/standing
threads: 2
scenes:
  # the wave scenes' scheme at three spacings: the decay's order in dp
  standing_wave_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02}
  standing_wave: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01}
  standing_wave_dp0005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.005}
  # the budget at dp = 0.01 m: one term at a time
  standing_alpha0: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: viscosity, set: [physics.alpha=0]}
  standing_delta005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: density diffusion, set: [physics.delta=0.05]}
  standing_delta02: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: density diffusion, set: [physics.delta=0.2]}
  standing_h20: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: kernel, set: [physics.h_over_dp=2.0]}
  standing_h30: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: kernel, set: [physics.h_over_dp=3.0]}
  standing_noslip: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: walls, set: [physics.wall_viscosity=1]}
  standing_two_wavelengths: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: walls, set: [tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  standing_two_wavelengths_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, term: walls, set: [tank.length=2.76, parts.standing_wave.wavelength=1.38]}
  standing_cfl02: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: time step, set: [physics.cfl=0.2]}
  standing_hydrostatic: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: particle order, set: [fluid.lattice=hydrostatic]}
  # the walls at dp = 0.005 m: the interior's decay at the finer spacing
  standing_two_wavelengths_dp0005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.005, term: walls, set: [tank.length=2.76, parts.standing_wave.wavelength=1.38]}
effective_region: {H_tol: 0.1}
publish: docs/validation/standing
