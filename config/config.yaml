# Full reproduction on 2 cores: `snakemake --cores 2` (README: the time each part takes).
# Run labels are [A-Za-z0-9_]+; each names a scene file, the analysis it gets, and overrides.
results: results
threads: 2
scenes:
  still_water: {scene: config/scenes/still_water.yaml, analysis: still_water, dp: 0.01, t_end: 10.0}
  dam_break: {scene: config/scenes/dam_break.yaml, analysis: dam_break, dp: 0.00365, t_end: 1.0, snapshot_every: 0.05}
  wave_alone: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.01, t_end: 20.0}
  current_alone: {scene: config/scenes/current_alone.yaml, analysis: current, dp: 0.01, t_end: 20.0, snapshot_every: 2.0}
  wave_following_current: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.01,
    t_end: 20.0, snapshot_every: 2.5}
  wave_opposing_current: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.01, t_end: 20.0,
    snapshot_every: 2.5}
  wave_alone_dp002: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.02, t_end: 20.0}
  wave_following_current_dp002: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.02,
    t_end: 20.0, snapshot_every: 2.5}
  wave_opposing_current_dp002: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.02,
    t_end: 20.0, snapshot_every: 2.5}
  wave_alone_dp015: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.015, t_end: 20.0}
  wave_following_current_dp015: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.015,
    t_end: 20.0}
  current_alone_nolid:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.rigid_lid=false]
    snapshot_every: 1.0
  current_alone_lid_dp002: {scene: config/scenes/current_alone.yaml, analysis: current, dp: 0.02, t_end: 20.0,
    snapshot_every: 1.0}
  # the seiche ramp without the lid (README "The start-up seiche"): a linear ramp one
  # sloshing period long (11.31 s), so the runs are longer to leave a window after it
  current_alone_seiche:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.01
    t_end: 28.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
    snapshot_every: 4.0
  current_alone_seiche_dp002:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 30.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
    snapshot_every: 1.0
  # the waves on the current with the start that needs no lid (the seiche ramp, 11.31 s),
  # 30 s so that the analysis window at 3L (from the ramp's end + travel + 3 T, 19.6 s) holds
  # 10 periods (README "Currents", "The opposing waves' height: resolution, the paddle, and the
  # start-up"; about 34 min
  # each on 2 threads at dp = 0.01 m)
  wave_following_current_seiche:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.01
    t_end: 30.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
  wave_opposing_current_seiche:
    scene: config/scenes/wave_opposing_current.yaml
    analysis: wave
    dp: 0.01
    t_end: 30.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
  wave_following_current_seiche_dp002:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 30.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
  wave_opposing_current_seiche_dp002:
    scene: config/scenes/wave_opposing_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 30.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
  # the long-run steadiness test (current_alone.yaml's 9.7 m tank, outlet 2.9 m past the
  # probes: README "Currents")
  current_alone_60s:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 60.0
    snapshot_every: 5.0
  # the same at the scenes' resolution, with the start that needs no lid (README "Currents",
  # "A 60 s current at dp = 0.01 m"; about 65 min on 2 threads)
  current_alone_60s_seiche:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.01
    t_end: 60.0
    snapshot_every: 5.0
    set: [parts.current.ramp=seiche, parts.current.rigid_lid=false]
  sweep_current_th30_D10:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=30, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_following_th30_D10:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=30, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_current_th30_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=30, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_following_th30_D20:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=30, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_current_th30_D30:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=30, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_following_th30_D30:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=30, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_current_th45_D10:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=45, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_following_th45_D10:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=45, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_current_th45_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=45, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_following_th45_D20:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=45, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_current_th45_D30:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=45, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_following_th45_D30:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=45, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_current_th60_D10:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=60, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_following_th60_D10:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=60, parts.current.D=0.1, parts.current.x_downstream=6.9]
  sweep_current_th60_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=60, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_following_th60_D20:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=60, parts.current.D=0.2, parts.current.x_downstream=6.9]
  sweep_current_th60_D30:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=60, parts.current.D=0.3, parts.current.x_downstream=6.9]
  sweep_following_th60_D30:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    set: [parts.current.theta_deg=60, parts.current.D=0.3, parts.current.x_downstream=6.9]
  # seed over 60 s (40 periods after the reflection first returns): the drift guard's test;
  # and the same with the first-order filters used before 2026-12-15 (README "Waves")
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
convergence:
  wave_alone: [wave_alone_dp002, wave_alone_dp015, wave_alone]
  wave_following_current: [wave_following_current_dp002, wave_following_current_dp015, wave_following_current]
effective_region: {H_tol: 0.1}
