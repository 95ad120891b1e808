rule analyse_wave:
    """Error metrics of one wave run against Fenton theory."""
    input:
        code=ANALYSIS_CODE,
        probes=f"{RESULTS}/runs/{{scene}}/probes.nc",
        summary=f"{RESULTS}/runs/{{scene}}/summary.json",
    output:
        json=f"{RESULTS}/metrics/wave_{{scene}}.json",
    log:
        f"{RESULTS}/logs/analyse_wave_{{scene}}.log",
    params:
        U=lambda wc: config["scenes"][wc.scene].get("U"),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/analyse_wave.py"


rule analyse_current:
    """Metrics of one current run: profile at x = 3L against U, flux, count, surface."""
    input:
        code=ANALYSIS_CODE,
        probes=f"{RESULTS}/runs/{{scene}}/probes.nc",
        summary=f"{RESULTS}/runs/{{scene}}/summary.json",
    output:
        json=f"{RESULTS}/metrics/current_{{scene}}.json",
    log:
        f"{RESULTS}/logs/analyse_current_{{scene}}.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/analyse_current.py"
