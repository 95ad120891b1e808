# The runs of config/config.yaml that were run for docs/validation in this session
# (entries copied unchanged, so that Snakemake finds them up to date):
#   snakemake --cores 2 --configfile docs/validation/config_session.yaml
results: results
threads: 2
scenes:
  wave_alone: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, t_end: 20.0}
  current_alone_nolid:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.rigid_lid=false]
    snapshot_every: 1.0
  current_alone_lid_dp002: {scene: config/scenes/current_alone.yaml, analysis: current, dp: 0.02, t_end: 20.0,
    snapshot_every: 1.0}
  wave_following_current_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02,
    t_end: 20.0, snapshot_every: 2.5}
  wave_opposing_current_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02,
    t_end: 20.0, snapshot_every: 2.5}
  hard_still_water_60s: {scene: config/scenes/hard/still_water_60s.yaml, analysis: stability}
  hard_dam_break_return: {scene: config/scenes/hard/dam_break_return.yaml, analysis: stability}
  hard_steep_wave: {scene: config/scenes/hard/steep_wave.yaml, analysis: stability}
  hard_opposing_near_blocking: {scene: config/scenes/hard/opposing_near_blocking.yaml, analysis: stability}
  hard_following_strong: {scene: config/scenes/hard/following_strong.yaml, analysis: stability}
  hard_coarsest: {scene: config/scenes/hard/coarsest.yaml, analysis: stability}
  hard_cfl_max: {scene: config/scenes/hard/cfl_max.yaml, analysis: stability}
  absorb_seed:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 30.0
    set: [parts.piston.absorption=seed]
  absorb_off:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 30.0
    set: [parts.piston.absorption=off]
effective_region: {H_tol: 0.1}
