# Finer resolutions, meant for a cluster (workflow/profiles/slurm):
#   snakemake --workflow-profile workflow/profiles/slurm --configfile config/cluster.yaml
# Estimated cost, scaled from the tier's dp = 0.01 m wave_alone run (24 700 particles,
# 27 841 steps at CFL 0.5, 6.9e8 particle-steps for 20 s; 237 s on 2 cores at 2.9 M particle-steps/s):
# particle-steps grow as dp^-3 (particles dp^-2, steps dp^-1).
#   dp = 0.005 m:  ~5.5e9 particle-steps per 20 s run: ~0.5 h on 2 cores, ~0.15 h at 10 M/s
#   dp = 0.0035 m: ~1.6e10 particle-steps per run:     ~1.5 h on 2 cores, ~0.45 h at 10 M/s
# the current scenes run their default 30 s, half as long again, with 40 % more particles; seven runs in all: ~12 core-hours at this machine's rate per core.
results: results/cluster
threads: 16
scenes:
  wave_alone_dp0050: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.005, t_end: 20.0}
  wave_following_current_dp0050: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.005}
  wave_opposing_current_dp0050: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.005}
  wave_alone_dp0035: {scene: config/scenes/wave_alone.yaml, analysis: wave, dp: 0.0035, t_end: 20.0}
  wave_following_current_dp0035: {scene: config/scenes/wave_following_current.yaml, analysis: wave, dp: 0.0035}
  wave_opposing_current_dp0035: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.0035}
  current_alone_dp0050: {scene: config/scenes/current_alone.yaml, analysis: current, dp: 0.005}
