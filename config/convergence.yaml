# The resolution convergence of the Umeyama scenes at their own defaults: waves alone and on
# both currents at dp = 0.02, 0.015 and 0.0075 m (dp = 0.01 m is the tier's).
# `snakemake --cores 2 publish --configfile config/convergence.yaml` (docs/workflow.md).
results: results/convergence
threads: 2
scenes:
  wave_alone_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02, t_end: 20.0}
  wave_alone_dp015: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.015, t_end: 20.0}
  wave_alone_dp0075: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.0075, t_end: 20.0}
  wave_following_current_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02}
  wave_following_current_dp015: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.015}
  wave_following_current_dp0075: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.0075}
  wave_opposing_current_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02}
  wave_opposing_current_dp015: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.015}
  wave_opposing_current_dp0075: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.0075}
# refinement ratios 1.33 and 2 (Celik et al. 2008 ask for more than 1.3)
convergence:
  wave_alone: [wave_alone_dp002, wave_alone_dp015, wave_alone_dp0075]
  wave_following_current: [wave_following_current_dp002, wave_following_current_dp015, wave_following_current_dp0075]
  wave_opposing_current: [wave_opposing_current_dp002, wave_opposing_current_dp015, wave_opposing_current_dp0075]
effective_region: {H_tol: 0.1}
publish: docs/validation/convergence
