# The standing-wave instrument (docs/method.md, the standing-wave instrument): a linear
# standing wave in a basin periodic in x, one wavelength long, with no side walls, its start
# disordered by +- 0.2 dp as the tank's particles are. Each scheme at its spacings (the
# decay's order in dp: the scene's at 0.02, 0.01, 0.005 m, shifting and the correction with
# shifting at 0.02 and 0.01 m, shifting every 4 steps and the correction from the pair pass's
# sums (θ = 0.5, 0.7) at both, and without shifting at 0.02 m), on the ordered start as the
# check for growth, and the hydrostatic residue's test: the depth at a fixed wavelength and
# the amplitude (docs/notes/standing-wave-decay.md).
# `snakemake --cores 2 publish --configfile config/standing.yaml`
results: results/standing
threads: 2
scenes:
  standing_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, set: [tank.periodic=true, fluid.jitter=0.2]}
  standing: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, set: [tank.periodic=true, fluid.jitter=0.2]}
  standing_ordered: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, term: ordered start, set: [tank.periodic=true]}
  standing_shift_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05]}
  standing_gc_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.5, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5]}
  standing_gcmean_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.5, mean pair form, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5, physics.correction_form=mean]}
  standing_gctaper_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.5, det taper, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5, physics.correction_weight=taper]}
  standing_split_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'hydrostatic split, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.hydrostatic_split=true]}
  standing_splitgc_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'hydrostatic split, correction θ = 0.5, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5, physics.hydrostatic_split=true]}
  standing_shift_d06_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'shifting', term: depth 0.6 m, set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, fluid.depth=0.6, tank.height=1.2]}
  standing_shift_d10_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'shifting', term: depth 1.0 m, set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, fluid.depth=1.0, tank.height=1.2]}
  standing_split_d06_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'hydrostatic split, shifting', term: depth 0.6 m, set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.hydrostatic_split=true, fluid.depth=0.6, tank.height=1.2]}
  standing_split_d10_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'hydrostatic split, shifting', term: depth 1.0 m, set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.hydrostatic_split=true, fluid.depth=1.0, tank.height=1.2]}
  standing_shift: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05]}
  standing_shift4_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'shifting every 4 steps', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.shifting_every=4]}
  standing_shift4: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'shifting every 4 steps', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.shifting_every=4]}
  standing_gc: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'correction θ = 0.5, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5]}
  standing_gc_ordered: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'correction θ = 0.5, shifting', term: ordered start, set: [tank.periodic=true, physics.shifting=0.05, physics.gradient_correction=0.5]}
  standing_gclag_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.5 from the pair pass, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5, physics.correction_lag=true]}
  standing_gclag: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'correction θ = 0.5 from the pair pass, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.5, physics.correction_lag=true]}
  standing_gc7lag_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.7 from the pair pass, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.7, physics.correction_lag=true]}
  standing_gc7lag: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'correction θ = 0.7 from the pair pass, shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, physics.gradient_correction=0.7, physics.correction_lag=true]}
  standing_gc7lag_ordered: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.01, scheme: 'correction θ = 0.7 from the pair pass, shifting', term: ordered start, set: [tank.periodic=true, physics.shifting=0.05, physics.gradient_correction=0.7, physics.correction_lag=true]}
  standing_gclag_noshift_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.5 from the pair pass, no shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.gradient_correction=0.5, physics.correction_lag=true]}
  standing_gc7lag_noshift_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'correction θ = 0.7 from the pair pass, no shifting', set: [tank.periodic=true, fluid.jitter=0.2, physics.gradient_correction=0.7, physics.correction_lag=true]}
  standing_dp0005: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.005, set: [tank.periodic=true, fluid.jitter=0.2]}
  standing_shift_a05_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'shifting', term: amplitude 0.585 cm, set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, parts.standing_wave.amplitude=0.00585]}
  standing_shift_a20_dp002: {scene: config/scenes/standing_wave.yaml, analysis: standing, dp: 0.02, scheme: 'shifting', term: amplitude 2.34 cm, set: [tank.periodic=true, fluid.jitter=0.2, physics.shifting=0.05, parts.standing_wave.amplitude=0.0234]}
effective_region: {H_tol: 0.1}
publish: docs/validation/standing
