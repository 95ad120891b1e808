# The runs of config/config.yaml made for docs/validation in the session of 2026-12-15 (entries
# copied unchanged, so that Snakemake finds them up to date), after commit "Continuity with the
# XSPH drift velocity" (the current scenes changed; the wave-alone metrics did not), in order:
#   snakemake --cores 2 --configfile docs/validation/config_session4.yaml
results: results
threads: 2
scenes:
  current_alone_60s:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 60.0
    snapshot_every: 5.0
  current_alone_lid_dp002:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    snapshot_every: 1.0
  current_alone_nolid:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.02
    t_end: 20.0
    set:
    - parts.current.rigid_lid=false
    snapshot_every: 1.0
  current_alone:
    scene: config/scenes/current_alone.yaml
    analysis: current
    dp: 0.01
    t_end: 20.0
    snapshot_every: 2.0
  wave_following_current_dp002:
    scene: config/scenes/wave_following_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    snapshot_every: 2.5
  wave_opposing_current_dp002:
    scene: config/scenes/wave_opposing_current.yaml
    analysis: wave
    dp: 0.02
    t_end: 20.0
    snapshot_every: 2.5
