# Full reproduction on 2 cores (see README for the time each part takes).
results: results
threads: 2
scenes:
  still_water:
    scene: config/scenes/still_water.yaml
    analysis: still_water
    dp: 0.01
    t_end: 10.0
  dam_break:
    scene: config/scenes/dam_break.yaml
    analysis: dam_break
    dp: 0.00365
    t_end: 1.0
    snapshot_every: 0.05
  wave_alone:
    scene: config/scenes/wave_alone.yaml
    analysis: wave
    dp: 0.01
    t_end: 20.0
  wave_alone_dp002:
    scene: config/scenes/wave_alone.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
  absorb_seed:
    scene: config/scenes/absorbing_paddle.yaml
    analysis: absorption
    dp: 0.02
    t_end: 30.0
    set: [parts.piston.absorption=seed]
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
