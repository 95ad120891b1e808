# Coarse, short: every rule of the DAG in a few minutes (CI).
results: results/smoke
threads: 2
scenes:
  still_water:
    scene: config/scenes/still_water.yaml
    analysis: still_water
    dp: 0.02
    t_end: 3.0
  standing_wave:         # three periods: the standing-wave table's rule, the instrument's form
    scene: config/scenes/standing_wave.yaml
    analysis: standing
    dp: 0.02
    t_end: 3.0
    set: [tank.periodic=true, fluid.jitter=0.2]
  standing_split_d06:    # a second scheme (the correction and the split) and a residue row
    scene: config/scenes/standing_wave.yaml
    analysis: standing
    dp: 0.02
    t_end: 3.0
    scheme: hydrostatic split, correction
    term: depth 0.6 m
    set: [tank.periodic=true, fluid.jitter=0.2, physics.gradient_correction=0.5, physics.hydrostatic_split=true, fluid.depth=0.6, tank.height=0.8]
  dam_break:
    scene: config/scenes/dam_break.yaml
    analysis: dam_break
    dp: 0.0073
    t_end: 0.3
    snapshot_every: 0.1
  wave_alone:
    scene: config/scenes/wave_alone.yaml
    analysis: wave
    dp: 0.02
    t_end: 12.0          # the window at 3L needs 11.4 s
  absorb_seed:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 8.0
    set: [parts.piston.absorption=seed]
  absorb_off:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 8.0
    set: [parts.piston.absorption=off]
  # the current runs are seconds long, so they take the slides' 0.82 s start (docs/parts.md)
  current_alone:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 4.0
    snapshot_every: 1.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true]
  current_alone_nolid:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 4.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=false]
  wave_following_current:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 11.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true]
  hard_coarsest:
    scene: config/scenes/hard/coarsest.yaml
    analysis: stability
    t_end: 5.0
  hard_cfl_max:
    scene: config/scenes/hard/cfl_max.yaml
    analysis: stability
    dp: 0.0073
    t_end: 0.3
  conv_steep_dp0025:
    scene: config/scenes/hard/steep_wave.yaml
    analysis: wave
    dp: 0.025
    t_end: 12.0
  conv_steep_dp003:
    scene: config/scenes/hard/steep_wave.yaml
    analysis: wave
    dp: 0.03
    t_end: 12.0
  conv_steep_dp004:
    scene: config/scenes/hard/steep_wave.yaml
    analysis: wave
    dp: 0.04
    t_end: 12.0
  sweep_current_th30_D20:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 3.0
    set: [parts.current.ramp=slides, parts.current.rigid_lid=true, parts.current.theta_deg=30, parts.current.D=0.2,
          parts.current.x_downstream=6.9]
convergence:
  steep_wave: [conv_steep_dp0025, conv_steep_dp003, conv_steep_dp004]
effective_region:
  H_tol: 0.25
