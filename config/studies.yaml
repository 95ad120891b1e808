# The studies of the full reproduction: the start-ups, the 60 s current, the theta x D sweeps,
# the absorption modes and the hard cases, each entry as config/config.yaml has it (a test keeps
# the two equal). `snakemake --cores 2 publish --configfile config/studies.yaml` (docs/workflow.md).
results: results/studies
threads: 2
scenes:
  # the slides' start (0.82 s ramp under a rigid lid) against the default (docs/parts.md, start-up)
  wave_opposing_current_slides_start:
    scene: config/scenes/wave_opposing_current.yaml
    analysis: wave
    dp: 0.01
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true]
  current_alone_dp002: {scene: config/scenes/current_alone.yaml, analysis: current, dp: 0.02, snapshot_every: 1.0}
  current_alone_slides_dp002:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    snapshot_every: 1.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true]
  current_alone_slides_nolid_dp002:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    snapshot_every: 1.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=false]
  # does the current stay steady for 60 s (docs/notes/current-long-runs.md)
  current_alone_60s_dp002:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 60.0
    snapshot_every: 5.0
  current_alone_60s:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.01
    t_end: 60.0
    snapshot_every: 5.0
  # theta x D at dp = 0.02 m; the openings are compared with each other, so the sweep keeps the
  # slides' short start and 20 s runs (a third less time); the far opening at 6.9 m clears the sponge
  sweep_current_th30_D10:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_following_th30_D10:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_current_th30_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_following_th30_D20:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_current_th30_D30:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_following_th30_D30:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_current_th45_D10:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=45, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_following_th45_D10:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=45, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_current_th45_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=45, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_following_th45_D20:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=45, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_current_th45_D30:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=45, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_following_th45_D30:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=45, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_current_th60_D10:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=60, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_following_th60_D10:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=60, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_current_th60_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=60, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_following_th60_D20:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=60, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_current_th60_D30:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=60, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_following_th60_D30:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=60, parts.current.D=0.3, parts.current.x_downstream=6.9]
  # the absorbing paddle in a closed tank; seed over 60 s, and with the first-order filters
  # that ran away (docs/notes/paddle-slow-filter.md)
  absorb_seed:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 60.0
    set: [parts.piston.absorption=seed]
  absorb_seed_first_order:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 60.0
    set: [parts.piston.absorption=seed, parts.piston.slow_filter=first_order]
  absorb_no_evanescent:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 30.0
    set: [parts.piston.absorption=no_evanescent]
  absorb_shallow_water:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 30.0
    set: [parts.piston.absorption=shallow_water]
  absorb_off:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 30.0
    set: [parts.piston.absorption=off]
  hard_still_water_60s: {scene: config/scenes/hard/still_water_60s.yaml, analysis: stability}
  hard_dam_break_return: {scene: config/scenes/hard/dam_break_return.yaml, analysis: stability}
  hard_steep_wave: {scene: config/scenes/hard/steep_wave.yaml, analysis: stability}
  hard_opposing_near_blocking: {scene: config/scenes/hard/opposing_near_blocking.yaml, analysis: stability}
  hard_following_strong: {scene: config/scenes/hard/following_strong.yaml, analysis: stability}
  hard_coarsest: {scene: config/scenes/hard/coarsest.yaml, analysis: stability}
  hard_cfl_max: {scene: config/scenes/hard/cfl_max.yaml, analysis: stability}
effective_region: {H_tol: 0.1}
publish: docs/validation/studies
