rule table_still_water:
    input:
        code=ANALYSIS_CODE,
        probes=f"{RESULTS}/runs/still_water/probes.nc",
    output:
        csv=report(f"{RESULTS}/tables/still_water.csv", category="tables"),
    log:
        f"{RESULTS}/logs/table_still_water.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_still_water.py"


rule table_runs:
    """Cost of every run: particles, steps, wall seconds, particle-steps per second."""
    input:
        expand("{res}/runs/{scene}/summary.json", res=RESULTS, scene=list(config["scenes"])),
    output:
        csv=report(f"{RESULTS}/tables/runs.csv", category="tables"),
    log:
        f"{RESULTS}/logs/table_runs.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_runs.py"


rule table_waves:
    input:
        expand("{res}/metrics/wave_{scene}.json", res=RESULTS, scene=runs_of("wave")),
    output:
        csv=report(f"{RESULTS}/tables/waves.csv", category="tables"),
        md=f"{RESULTS}/tables/waves.md",
    log:
        f"{RESULTS}/logs/table_waves.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_waves.py"


rule table_currents:
    input:
        expand("{res}/metrics/current_{scene}.json", res=RESULTS, scene=runs_of("current")),
    output:
        csv=report(f"{RESULTS}/tables/currents.csv", category="tables"),
        md=f"{RESULTS}/tables/currents.md",
    log:
        f"{RESULTS}/logs/table_currents.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_currents.py"


rule table_stability:
    """Hard cases: NaN, particle count, particles out, density, energy."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=runs_of("stability")),
        summaries=expand("{res}/runs/{scene}/summary.json", res=RESULTS,
                         scene=runs_of("stability")),
    output:
        csv=report(f"{RESULTS}/tables/stability.csv", category="tables"),
        md=f"{RESULTS}/tables/stability.md",
        png=report(f"{RESULTS}/figures/stability.png", category="figures"),
    log:
        f"{RESULTS}/logs/table_stability.log",
    params:
        runs=runs_of("stability"),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_stability.py"


rule table_convergence:
    """Observed order and GCI per metric for each series of config['convergence']."""
    input:
        code=ANALYSIS_CODE,
        metrics=lambda wc: sorted({f"{RESULTS}/metrics/wave_{r}.json"
                                   for runs in config.get("convergence", {}).values()
                                   for r in runs}),
    output:
        csv=report(f"{RESULTS}/tables/convergence.csv", category="tables"),
        md=f"{RESULTS}/tables/convergence.md",
        png=report(f"{RESULTS}/figures/error_vs_dp.png", category="figures"),
    log:
        f"{RESULTS}/logs/table_convergence.log",
    params:
        series=config.get("convergence", {}),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_convergence.py"


rule figure_speed_error:
    """Speed against error over every wave and current run."""
    input:
        metrics=expand("{res}/metrics/wave_{s}.json", res=RESULTS, s=runs_of("wave"))
        + expand("{res}/metrics/current_{s}.json", res=RESULTS, s=runs_of("current")),
    output:
        csv=report(f"{RESULTS}/tables/speed_error.csv", category="tables"),
        png=report(f"{RESULTS}/figures/speed_vs_error.png", category="figures"),
    log:
        f"{RESULTS}/logs/figure_speed_error.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_speed_error.py"


rule table_sweep:
    """theta x D sweep (runs labelled sweep_current_* and sweep_following_*): table and maps."""
    input:
        metrics=expand("{res}/metrics/current_{s}.json", res=RESULTS,
                       s=[r for r in runs_of("current") if r.startswith("sweep_")])
        + expand("{res}/metrics/wave_{s}.json", res=RESULTS,
                 s=[r for r in runs_of("wave") if r.startswith("sweep_")]),
    output:
        csv=report(f"{RESULTS}/tables/sweep.csv", category="tables"),
        md=f"{RESULTS}/tables/sweep.md",
        png=report(f"{RESULTS}/figures/sweep_theta_D.png", category="figures"),
    log:
        f"{RESULTS}/logs/table_sweep.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_sweep.py"


rule table_refusals:
    """Every refusal before a run, with the message it gives (no simulation)."""
    input:
        code=ANALYSIS_CODE,
    output:
        csv=report(f"{RESULTS}/tables/refusals.csv", category="tables"),
        md=f"{RESULTS}/tables/refusals.md",
    log:
        f"{RESULTS}/logs/table_refusals.log",
    params:
        sph_hash=SPH_HASH,
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/refusals.py"


rule table_standing:
    """The standing-wave instrument: period, decay per period and the mode's share of the
    kinetic energy of every standing-wave run, against linear theory; the envelopes."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=runs_of("standing")),
        summaries=expand("{res}/runs/{scene}/summary.json", res=RESULTS,
                         scene=runs_of("standing")),
    output:
        csv=report(f"{RESULTS}/tables/standing_wave.csv", category="tables"),
        md=f"{RESULTS}/tables/standing_wave.md",
        png=report(f"{RESULTS}/figures/standing_wave.png", category="figures"),
    log:
        f"{RESULTS}/logs/table_standing.log",
    params:
        runs=runs_of("standing"),
        terms=[config["scenes"][r].get("term", "scheme") for r in runs_of("standing")],
        sets=[config["scenes"][r].get("set", []) for r in runs_of("standing")],
        schemes=[config["scenes"][r].get("scheme", "the scene's") for r in runs_of("standing")],
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/table_standing.py"
