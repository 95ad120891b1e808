# The speed-against-error front of the wave scenes: the schemes (shifting, the partial gradient
# correction with shifting, θ = 0.5 from its own pass and θ = 0.7 from the pair pass's sums) and
# the smoothing length h/dp at the tier's spacing and finer, each against the scene's own run
# in the same publication on the same machine
# (docs/notes/scheme-front.md). `snakemake --cores 2 publish --configfile config/front.yaml`
results: results/front
threads: 2
scenes:
  wave_alone_h25: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01}
  wave_alone_shift: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.shifting=0.05]}
  wave_alone_gc_shift: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.shifting=0.05, physics.gradient_correction=0.5]}
  wave_alone_gc7lag_shift: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.shifting=0.05, physics.gradient_correction=0.7, physics.correction_lag=true]}
  wave_alone_h20: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.h_over_dp=2.0]}
  wave_alone_h17: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.h_over_dp=1.7]}
  # the three wave scenes at dp = 0.02 m: the scene's scheme, shifting, the correction with shifting
  wave_alone_front_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02}
  wave_alone_shift_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0.05]}
  wave_alone_gc_shift_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0.05, physics.gradient_correction=0.5]}
  wave_following_current_front_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02}
  wave_following_current_shift_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0.05]}
  wave_following_current_gc_shift_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0.05, physics.gradient_correction=0.5]}
  wave_opposing_current_front_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02}
  wave_opposing_current_shift_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0.05]}
  wave_opposing_current_gc_shift_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0.05, physics.gradient_correction=0.5]}
effective_region: {H_tol: 0.1}
publish: docs/validation/front
