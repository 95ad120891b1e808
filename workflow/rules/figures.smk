rule figure_dam_break_front:
    input:
        probes=f"{RESULTS}/runs/dam_break/probes.nc",
        reference="data/dam_break_koshizuka_oka_1996.csv",
    output:
        png=f"{RESULTS}/figures/dam_break_front.png",
        csv=f"{RESULTS}/tables/dam_break_front.csv",
    log:
        f"{RESULTS}/logs/figure_dam_break_front.log",
    script:
        "../scripts/figure_dam_break_front.py"
