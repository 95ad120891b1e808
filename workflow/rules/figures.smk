rule figure_dam_break_front:
    input:
        code=ANALYSIS_CODE,
        probes=f"{RESULTS}/runs/dam_break/probes.nc",
        reference="data/dam_break_koshizuka_oka_1996.csv",
    output:
        png=report(f"{RESULTS}/figures/dam_break_front.png", category="figures"),
        csv=f"{RESULTS}/tables/dam_break_front.csv",
    log:
        f"{RESULTS}/logs/figure_dam_break_front.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_dam_break_front.py"


rule figure_wave_profiles:
    input:
        code=ANALYSIS_CODE,
        probes=f"{RESULTS}/runs/{{scene}}/probes.nc",
    output:
        png=report(f"{RESULTS}/figures/wave_profiles_{{scene}}.png", category="figures"),
    log:
        f"{RESULTS}/logs/figure_wave_profiles_{{scene}}.log",
    params:
        U=lambda wc: config["scenes"][wc.scene].get("U"),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_wave_profiles.py"


rule figure_along_tank:
    """H(x) / H_target with the factors of H at 3L, and the current along the tank."""
    input:
        code=ANALYSIS_CODE,
        metrics=f"{RESULTS}/metrics/wave_{{scene}}.json",
    output:
        png=report(f"{RESULTS}/figures/along_tank_{{scene}}.png", category="figures"),
    log:
        f"{RESULTS}/logs/figure_along_tank_{{scene}}.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_along_tank.py"


rule absorption:
    """Incident height at 3L from the three-gauge split, per absorption mode: table + figure."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=runs_of("absorption")),
    output:
        csv=f"{RESULTS}/tables/absorption.csv",
        md=f"{RESULTS}/tables/absorption.md",
        png=report(f"{RESULTS}/figures/absorption.png", category="figures"),
    log:
        f"{RESULTS}/logs/absorption.log",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/absorption.py"


rule figure_current:
    """Mean velocity profile at 3L against U, and start-up with and without the rigid lid."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=runs_of("current")),
    output:
        profile=report(f"{RESULTS}/figures/current_profiles.png", category="figures"),
        startup=report(f"{RESULTS}/figures/current_startup.png", category="figures"),
    log:
        f"{RESULTS}/logs/figure_current.log",
    params:
        runs=runs_of("current"),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_current.py"


rule figure_current_steady:
    """Long current runs: depth mean and top probe at 3L against time, profiles by 10 s
    window, and their drift."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=long_current_runs()),
    output:
        png=report(f"{RESULTS}/figures/current_steady.png", category="figures"),
        csv=report(f"{RESULTS}/tables/current_steady.csv", category="tables"),
        md=f"{RESULTS}/tables/current_steady.md",
    log:
        f"{RESULTS}/logs/figure_current_steady.log",
    params:
        runs=long_current_runs(),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_current_steady.py"


rule effective_region:
    """Wave height along the tank and the effective region of every wave run."""
    input:
        code=ANALYSIS_CODE,
        probes=expand("{res}/runs/{scene}/probes.nc", res=RESULTS, scene=runs_of("wave")),
    output:
        png=report(f"{RESULTS}/figures/wave_height_along_tank.png", category="figures"),
        csv=report(f"{RESULTS}/tables/effective_region.csv", category="tables"),
        md=f"{RESULTS}/tables/effective_region.md",
    log:
        f"{RESULTS}/logs/effective_region.log",
    params:
        runs=runs_of("wave"),
        tol=config.get("effective_region", {}).get("H_tol", 0.10),
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/effective_region.py"


rule figure_snapshots:
    """Particle snapshots coloured by u; particle counts over the current openings."""
    input:
        probes=f"{RESULTS}/runs/{{scene}}/probes.nc",
        summary=f"{RESULTS}/runs/{{scene}}/summary.json",
    output:
        png=report(f"{RESULTS}/figures/snapshots_{{scene}}.png", category="figures"),
        csv=f"{RESULTS}/tables/openings_{{scene}}.csv",
    log:
        f"{RESULTS}/logs/figure_snapshots_{{scene}}.log",
    params:
        # written by simulate when the run asks for snapshots (not a declared output, since
        # most runs have none)
        particles=lambda wc: f"{RESULTS}/runs/{wc.scene}/particles.nc",
    conda:
        "../envs/sph.yaml"
    script:
        "../scripts/figure_snapshots.py"
