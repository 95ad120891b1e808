# The speed-against-error front of the wave scenes, each row against the scene's own run in
# the same publication on the same machine (docs/notes/scheme-front.md): the scheme (the
# plain scheme the wave scenes ran before, α = 0.001; shifting every 8 steps alone; the
# scenes' scheme, shifting every 8 steps with the correction θ = 0.7 from the pair pass's
# sums and α = 0.0002 (0.0005 on the following current), and the same with the sums every
# step and every 4 steps, and at other α), and the smoothing length h/dp at the tier's
# spacing and finer. The published front (docs/validation/front) ran this file; its
# MANIFEST.json names the engine and each run's scheme.
# `snakemake --cores 2 publish --configfile config/front.yaml`
results: results/front
threads: 2
scenes:
  # waves alone, dp = 0.01 m: the scheme's axis
  front_wave_alone: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01}
  front_wave_alone_plain: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.shifting=0, physics.shifting_every=1, physics.gradient_correction=0, physics.correction_lag=false, physics.alpha=0.001]}
  front_wave_alone_shift8: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.gradient_correction=0, physics.correction_lag=false]}
  front_wave_alone_every1: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.shifting_every=1]}
  front_wave_alone_every4: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.shifting_every=4]}
  front_wave_alone_a001: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.alpha=0.001]}
  front_wave_alone_a0005: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.alpha=0.0005]}
  # waves alone, the smoothing length's axis at dp = 0.01 and 0.0075 m
  front_wave_alone_h20: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.h_over_dp=2.0]}
  front_wave_alone_h17: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, set: [physics.h_over_dp=1.7]}
  front_wave_alone_dp0075: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.0075}
  front_wave_alone_h20_dp0075: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.0075, set: [physics.h_over_dp=2.0]}
  # the three wave scenes at dp = 0.02 m: the scenes' scheme and the plain one
  front_wave_alone_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02}
  front_wave_alone_plain_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0, physics.shifting_every=1, physics.gradient_correction=0, physics.correction_lag=false, physics.alpha=0.001]}
  front_wave_following_current_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02}
  front_wave_following_current_plain_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0, physics.shifting_every=1, physics.gradient_correction=0, physics.correction_lag=false, physics.alpha=0.001]}
  front_wave_opposing_current_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02}
  front_wave_opposing_current_plain_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02, set: [physics.shifting=0, physics.shifting_every=1, physics.gradient_correction=0, physics.correction_lag=false, physics.alpha=0.001]}
  # the currents at dp = 0.01 m with the plain scheme (the scenes' own are the tier's)
  front_wave_following_current_plain: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.01, set: [physics.shifting=0, physics.shifting_every=1, physics.gradient_correction=0, physics.correction_lag=false, physics.alpha=0.001]}
  front_wave_opposing_current_plain: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.01, set: [physics.shifting=0, physics.shifting_every=1, physics.gradient_correction=0, physics.correction_lag=false, physics.alpha=0.001]}
  # the currents at dp = 0.01 m at the other current's viscosity (the scenes' own are the tier's)
  front_wave_following_current_a0002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.01, set: [physics.alpha=0.0002]}
  front_wave_opposing_current_a0005: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.01, set: [physics.alpha=0.0005]}
effective_region: {H_tol: 0.1}
publish: docs/validation/front
