rule table_still_water:
    input:
        code=ANALYSIS_CODE,
        probes=f"{RESULTS}/runs/still_water/probes.nc",
    output:
        csv=f"{RESULTS}/tables/still_water.csv",
    log:
        f"{RESULTS}/logs/table_still_water.log",
    script:
        "../scripts/table_still_water.py"


rule table_runs:
    """Cost of every run: particles, steps, wall seconds, particle-steps per second."""
    input:
        expand("{res}/runs/{scene}/summary.json", res=RESULTS, scene=list(config["scenes"])),
    output:
        csv=f"{RESULTS}/tables/runs.csv",
    log:
        f"{RESULTS}/logs/table_runs.log",
    script:
        "../scripts/table_runs.py"


rule table_waves:
    input:
        expand("{res}/metrics/wave_{scene}.json", res=RESULTS, scene=runs_of("wave")),
    output:
        csv=f"{RESULTS}/tables/waves.csv",
        md=f"{RESULTS}/tables/waves.md",
    log:
        f"{RESULTS}/logs/table_waves.log",
    script:
        "../scripts/table_waves.py"


rule table_currents:
    input:
        expand("{res}/metrics/current_{scene}.json", res=RESULTS, scene=runs_of("current")),
    output:
        csv=f"{RESULTS}/tables/currents.csv",
        md=f"{RESULTS}/tables/currents.md",
    log:
        f"{RESULTS}/logs/table_currents.log",
    script:
        "../scripts/table_currents.py"


rule table_stability:
    """Hard cases (issue 7): NaN, particle count, particles out, density, energy."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=runs_of("stability")),
        summaries=expand("{res}/runs/{scene}/summary.json", res=RESULTS,
                         scene=runs_of("stability")),
    output:
        csv=f"{RESULTS}/tables/stability.csv",
        md=f"{RESULTS}/tables/stability.md",
        png=f"{RESULTS}/figures/stability.png",
    log:
        f"{RESULTS}/logs/table_stability.log",
    params:
        runs=runs_of("stability"),
    script:
        "../scripts/table_stability.py"
