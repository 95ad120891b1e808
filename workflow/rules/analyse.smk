rule analyse_wave:
    """Error metrics of one wave run against Fenton theory (DESIGN 5)."""
    input:
        probes=f"{RESULTS}/runs/{{scene}}/probes.nc",
        summary=f"{RESULTS}/runs/{{scene}}/summary.json",
    output:
        json=f"{RESULTS}/metrics/wave_{{scene}}.json",
    log:
        f"{RESULTS}/logs/analyse_wave_{{scene}}.log",
    params:
        U=lambda wc: config["scenes"][wc.scene].get("U", 0.0),
    script:
        "../scripts/analyse_wave.py"
