# The time-step lever on the current scenes: waves opposing the current and the current alone at
# the schema's default CFL 0.2, against their scenes' 0.4 and 0.5 (the tier's runs; wave alone at
# 0.2 is in the tier). Entries as config/config.yaml has them (a test keeps the two equal).
# `snakemake --cores 2 publish --configfile config/cfl.yaml` (docs/notes/step-cost.md).
results: results/cfl
threads: 2
scenes:
  wave_opposing_current_cfl02: {scene: config/scenes/wave_opposing_current.yaml, analysis: wave, dp: 0.01, set: [physics.cfl=0.2]}
  current_alone_cfl02: {scene: config/scenes/current_alone.yaml, analysis: current, dp: 0.01, set: [physics.cfl=0.2]}
effective_region: {H_tol: 0.1}
publish: docs/validation/cfl
