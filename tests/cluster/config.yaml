# A slice of the smoke workflow for the SLURM step (tests/cluster/slurm_smoke.sh): it covers
# the simulate, analyse, table and figure rules in a few minutes on one 2-CPU node.
results: results/cluster_ci
threads: 2
scenes:
  still_water:
    scene: config/scenes/still_water.yaml
    analysis: still_water
    dp: 0.02
    t_end: 2.0
  wave_alone:
    scene: config/scenes/wave_alone.yaml
    analysis: wave
    dp: 0.02
    t_end: 12.0          # the window at 3L needs 11.4 s
effective_region: {H_tol: 0.25}
