# Full reproduction of the engine validation (issue 2 scenes). Later stages add the
# Umeyama runs, convergence and sweeps.
results: results
threads: 2
scenes:
  still_water:
    scene: config/scenes/still_water.yaml
    dp: 0.01
    t_end: 10.0
  dam_break:
    scene: config/scenes/dam_break.yaml
    dp: 0.00365
    t_end: 1.0
    snapshot_every: 0.05
