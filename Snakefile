# SPH numerical wave-current tank: validation workflow (thin top level).
#   snakemake --cores 2                                  full reproduction (config/config.yaml)
#   snakemake --cores 2 --configfile config/smoke.yaml   coarse smoke run (CI)
#   snakemake --report results/report.html              figures and tables in one page
#   snakemake --workflow-profile workflow/profiles/slurm --configfile config/cluster.yaml
from snakemake.utils import validate

# the full config unless one is named on the command line (Snakemake would merge the two)
if not config:

    configfile: "config/config.yaml"

validate(config, "workflow/schemas/config.schema.json")

report: "workflow/report/workflow.rst"

include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/publish.smk"


rule all:
    input:
        expand("{res}/runs/{scene}/summary.json", res=RESULTS, scene=list(config["scenes"])),
        all_targets(),
