# Coarse, short: every rule of the DAG in a minute or two (CI).
results: results/smoke
threads: 2
scenes:
  still_water:
    scene: config/scenes/still_water.yaml
    dp: 0.02
    t_end: 3.0
  dam_break:
    scene: config/scenes/dam_break.yaml
    dp: 0.0073
    t_end: 0.3
    snapshot_every: 0.1
